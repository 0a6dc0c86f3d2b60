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
      <maxWeakCount>10</maxWeakCount>
    </stageParams>
    <featureParams>
      <maxCatCount>0</maxCatCount>
      <featSize>1</featSize>
      <mode>BASIC</mode>
    </featureParams>
    <stageNum>6</stageNum>
    <stages>
      <!-- stage 0 -->
      <_>
        <maxWeakCount>4</maxWeakCount>
        <stageThreshold>-1.4174403</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 12 0.0120561561</internalNodes>
            <leafValues>-0.922494709 0.795735836</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.0117656831</internalNodes>
            <leafValues>-0.769401312 0.760592103</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 35 -0.00539184781</internalNodes>
            <leafValues>0.758875847 -0.487577349</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.00332147768</internalNodes>
            <leafValues>-0.39706704 0.762033105</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>5</maxWeakCount>
        <stageThreshold>-1.1529727</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 24 -0.00994722638</internalNodes>
            <leafValues>0.779099882 -0.851178825</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 0.0517224409</internalNodes>
            <leafValues>-0.806790471 0.696207464</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 0.00208724267</internalNodes>
            <leafValues>-0.629648745 0.529729664</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 -0.00169384107</internalNodes>
            <leafValues>0.494494587 -0.616627455</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.00237905723</internalNodes>
            <leafValues>-0.314471692 0.640150726</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>8</maxWeakCount>
        <stageThreshold>-1.2396903</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 9 0.0106882285</internalNodes>
            <leafValues>-0.729690969 0.783622086</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 0.0313903317</internalNodes>
            <leafValues>-0.72083497 0.567356706</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 35 -0.00520420028</internalNodes>
            <leafValues>0.555958807 -0.559986353</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 19 -0.0116034588</internalNodes>
            <leafValues>0.827110052 -0.273915678</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 0.0122566009</internalNodes>
            <leafValues>-0.476647407 0.532735229</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 0.00979762245</internalNodes>
            <leafValues>-0.508766651 0.491279989</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 -0.0728626251</internalNodes>
            <leafValues>-0.979609251 0.201823637</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 -0.137195021</internalNodes>
            <leafValues>0.727302372 -0.26189214</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>7</maxWeakCount>
        <stageThreshold>-1.59743381</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 1 0.0910244808</internalNodes>
            <leafValues>-0.76763916 0.726250887</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.0249354057</internalNodes>
            <leafValues>-0.722053409 0.544928849</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 0.00351709151</internalNodes>
            <leafValues>-0.475840569 0.419380724</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 0.00204409542</internalNodes>
            <leafValues>-0.290684104 0.628934622</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 0.154713914</internalNodes>
            <leafValues>-0.490695864 0.438608527</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.00742602907</internalNodes>
            <leafValues>0.808472753 -0.212398201</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 0.0103205936</internalNodes>
            <leafValues>-0.410885632 0.43257302</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>7</maxWeakCount>
        <stageThreshold>-1.46200097</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 2 0.151079491</internalNodes>
            <leafValues>-0.849084198 0.600952208</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 0.00512425881</internalNodes>
            <leafValues>-0.729770184 0.433706492</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 -0.00180802657</internalNodes>
            <leafValues>0.491797149 -0.436264813</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.0024689401</internalNodes>
            <leafValues>-0.308423877 0.624362946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.00173763803</internalNodes>
            <leafValues>-0.538458884 0.409038991</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 -0.000680677709</internalNodes>
            <leafValues>0.325792164 -0.445225894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 0.126125768</internalNodes>
            <leafValues>0.14142178 -0.940428138</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>10</maxWeakCount>
        <stageThreshold>-1.68188763</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 3 0.227606714</internalNodes>
            <leafValues>-0.874314904 0.479664505</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.290771037</internalNodes>
            <leafValues>-0.700012445 0.424666554</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 -0.0029477668</internalNodes>
            <leafValues>0.492300451 -0.52401197</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 0.000780708157</internalNodes>
            <leafValues>-0.282475531 0.653786659</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.00127877702</internalNodes>
            <leafValues>-0.573360384 0.356170475</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.00199000025</internalNodes>
            <leafValues>-0.406289101 0.356803298</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.00182614138</internalNodes>
            <leafValues>-0.218878567 0.624732494</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 0.0957097784</internalNodes>
            <leafValues>0.146625802 -0.88811779</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 0.00305952691</internalNodes>
            <leafValues>-0.556098223 0.282086521</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 27 0.000708042237</internalNodes>
            <leafValues>-0.284442127 0.527054548</leafValues>
          </_>
        </weakClassifiers>
      </_>
    </stages>
    <features>
      <_>
        <rects>
          <_>0 2 4 2 -1</_>
          <_>0 3 4 1 2</_>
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
          <_>1 2 9 4 -1</_>
          <_>4 2 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 9 7 -1</_>
          <_>4 2 3 7 3</_>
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
          <_>1 3 9 6 -1</_>
          <_>1 6 9 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 10 2 -1</_>
          <_>1 4 10 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 10 4 -1</_>
          <_>1 5 10 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 2 1 -1</_>
          <_>2 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 2 3 -1</_>
          <_>2 5 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 2 2 -1</_>
          <_>1 8 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 9 9 -1</_>
          <_>5 2 3 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 5 2 -1</_>
          <_>2 3 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 8 2 -1</_>
          <_>2 3 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 2 5 -1</_>
          <_>3 3 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 8 9 -1</_>
          <_>2 6 8 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 8 2 2 -1</_>
          <_>3 8 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 4 2 -1</_>
          <_>2 11 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 6 2 -1</_>
          <_>2 11 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 5 2 -1</_>
          <_>3 1 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 4 2 -1</_>
          <_>3 1 2 1 2</_>
          <_>5 2 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 6 5 -1</_>
          <_>5 3 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 2 3 -1</_>
          <_>4 6 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 4 4 -1</_>
          <_>5 8 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 8 2 -1</_>
          <_>4 1 4 1 2</_>
          <_>8 2 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 2 2 -1</_>
          <_>5 2 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 4 6 -1</_>
          <_>4 4 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 1 2 -1</_>
          <_>4 11 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 3 2 -1</_>
          <_>4 11 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 3 2 -1</_>
          <_>5 2 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 1 2 -1</_>
          <_>5 3 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 4 2 -1</_>
          <_>6 2 2 1 2</_>
          <_>8 3 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 7 2 1 -1</_>
          <_>8 7 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 10 1 2 -1</_>
          <_>7 11 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 10 2 2 -1</_>
          <_>7 11 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 7 2 3 -1</_>
          <_>9 7 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 2 1 4 -1</_>
          <_>9 4 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 6 2 1 -1</_>
          <_>10 6 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 7 2 2 -1</_>
          <_>11 7 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
