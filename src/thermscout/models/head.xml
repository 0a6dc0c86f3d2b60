<?xml version="1.0"?>
<opencv_storage>
  <!-- thermscout head cascade; trained by `thermscout cascade build-models` -->
  <cascade type_id="opencv-cascade-classifier">
    <stageType>BOOST</stageType>
    <featureType>HAAR</featureType>
    <height>12</height>
    <width>12</width>
    <stageParams>
      <boostType>GAB</boostType>
      <minHitRate>0.995000005</minHitRate>
      <maxFalseAlarm>0.5</maxFalseAlarm>
      <weightTrimRate>0.949999988</weightTrimRate>
      <maxDepth>1</maxDepth>
      <maxWeakCount>9</maxWeakCount>
    </stageParams>
    <featureParams>
      <maxCatCount>0</maxCatCount>
      <featSize>1</featSize>
      <mode>BASIC</mode>
    </featureParams>
    <stageNum>8</stageNum>
    <stages>
      <!-- stage 0 -->
      <_>
        <maxWeakCount>3</maxWeakCount>
        <stageThreshold>-1.12475109</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 7 0.0807538927</internalNodes>
            <leafValues>-0.911511779 0.841644228</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 0.317549407</internalNodes>
            <leafValues>-0.751962841 0.811296523</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.0338922217</internalNodes>
            <leafValues>-0.877020299 0.538723469</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>5</maxWeakCount>
        <stageThreshold>-1.76216269</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 7 0.0914799944</internalNodes>
            <leafValues>-0.846697927 0.707523465</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 0.183476016</internalNodes>
            <leafValues>-0.887992978 0.59162277</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.0269096792</internalNodes>
            <leafValues>-0.751048803 0.504330516</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.0485575087</internalNodes>
            <leafValues>-0.81379652 0.438143909</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.00780681008</internalNodes>
            <leafValues>-0.928303421 0.281994283</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>4</maxWeakCount>
        <stageThreshold>-1.56072688</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 4 0.198578894</internalNodes>
            <leafValues>-0.91615659 0.529702604</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.653678596</internalNodes>
            <leafValues>-0.768024325 0.523875535</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 0.0535381474</internalNodes>
            <leafValues>-0.65485853 0.563629627</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 -0.0307352487</internalNodes>
            <leafValues>0.529811323 -0.66754663</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>4</maxWeakCount>
        <stageThreshold>-0.57580018</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 2 0.480839401</internalNodes>
            <leafValues>-0.737106204 0.660583019</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 -0.0291324351</internalNodes>
            <leafValues>0.63040179 -0.61622715</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.0134756919</internalNodes>
            <leafValues>-0.701534629 0.461647242</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 0.187123358</internalNodes>
            <leafValues>-0.851299405 0.315885931</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>4</maxWeakCount>
        <stageThreshold>-0.620977879</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 20 0.0381817184</internalNodes>
            <leafValues>-0.717809618 0.589585245</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 0.2253488</internalNodes>
            <leafValues>-0.588388324 0.615393281</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 0.0105856126</internalNodes>
            <leafValues>-0.679905474 0.429320663</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 -0.0152470097</internalNodes>
            <leafValues>-0.97688216 0.25589928</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>7</maxWeakCount>
        <stageThreshold>-1.03259051</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 3 0.0356397294</internalNodes>
            <leafValues>-0.478753358 0.595940411</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.695660472</internalNodes>
            <leafValues>-0.645955145 0.433966875</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 19 0.112909101</internalNodes>
            <leafValues>-0.823689103 0.364137679</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.0149207804</internalNodes>
            <leafValues>-0.755522668 0.312967092</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 -0.000186135469</internalNodes>
            <leafValues>-0.933237731 0.147822261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 27 0.00313731655</internalNodes>
            <leafValues>0.264084071 -0.733436942</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 0.0932068676</internalNodes>
            <leafValues>-0.83809936 0.184729561</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 6 -->
      <_>
        <maxWeakCount>7</maxWeakCount>
        <stageThreshold>-1.10773516</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 18 -0.0167039782</internalNodes>
            <leafValues>0.28969714 -0.806960762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 -0.0184582844</internalNodes>
            <leafValues>-0.845306814 0.258545041</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 0.0433527976</internalNodes>
            <leafValues>-0.651584685 0.287561089</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.270436585</internalNodes>
            <leafValues>-0.657320142 0.333320946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 0.0123217497</internalNodes>
            <leafValues>-0.467891157 0.358576417</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 -0.000148109801</internalNodes>
            <leafValues>-0.965354145 0.171777323</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 0.145509049</internalNodes>
            <leafValues>0.113747522 -0.936265647</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 7 -->
      <_>
        <maxWeakCount>9</maxWeakCount>
        <stageThreshold>-1.51234663</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 9 -0.0158806667</internalNodes>
            <leafValues>0.271525115 -0.881991982</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.333065838</internalNodes>
            <leafValues>-0.492755502 0.417737037</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.0287198033</internalNodes>
            <leafValues>-0.754675567 0.328232646</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.0591553301</internalNodes>
            <leafValues>-0.373508364 0.423442185</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 0.00597290276</internalNodes>
            <leafValues>0.210256994 -0.70618856</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 0.0146108307</internalNodes>
            <leafValues>-0.675156355 0.203602344</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 -0.0637295842</internalNodes>
            <leafValues>0.444442481 -0.343704164</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 -0.007076093</internalNodes>
            <leafValues>-0.744805336 0.197431684</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.0348909535</internalNodes>
            <leafValues>-0.571190357 0.20273903</leafValues>
          </_>
        </weakClassifiers>
      </_>
    </stages>
    <features>
      <_>
        <rects>
          <_>0 0 11 6 -1</_>
          <_>0 3 11 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 11 12 -1</_>
          <_>0 4 11 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 12 10 -1</_>
          <_>0 5 12 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 2 5 -1</_>
          <_>1 2 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 12 3 -1</_>
          <_>4 2 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 12 2 -1</_>
          <_>0 3 12 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 2 7 -1</_>
          <_>1 3 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 12 1 -1</_>
          <_>4 3 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 11 2 -1</_>
          <_>0 4 11 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 10 6 -1</_>
          <_>0 8 10 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 8 4 -1</_>
          <_>0 6 4 2 2</_>
          <_>4 8 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 4 4 -1</_>
          <_>2 7 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 12 1 -1</_>
          <_>4 9 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 12 3 -1</_>
          <_>4 9 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 2 5 -1</_>
          <_>2 1 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 9 4 -1</_>
          <_>4 2 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 10 9 -1</_>
          <_>1 5 10 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 10 6 -1</_>
          <_>1 7 10 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 6 10 4 -1</_>
          <_>1 8 10 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 9 4 -1</_>
          <_>5 1 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 8 2 -1</_>
          <_>2 2 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 6 1 -1</_>
          <_>5 2 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 6 2 -1</_>
          <_>5 2 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 6 3 -1</_>
          <_>6 5 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 5 4 -1</_>
          <_>3 8 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 9 1 -1</_>
          <_>6 10 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 4 9 -1</_>
          <_>4 4 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 5 6 -1</_>
          <_>4 7 5 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 2 10 -1</_>
          <_>5 6 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 2 6 -1</_>
          <_>5 5 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 3 6 -1</_>
          <_>5 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 0 2 11 -1</_>
          <_>9 0 1 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 3 2 9 -1</_>
          <_>11 3 1 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 5 2 7 -1</_>
          <_>11 5 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
