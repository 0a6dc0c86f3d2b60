<?xml version="1.0"?>
<opencv_storage>
  <!-- thermscout hand cascade; trained by `thermscout cascade build-models` -->
  <cascade type_id="opencv-cascade-classifier">
    <stageType>BOOST</stageType>
    <featureType>HAAR</featureType>
    <height>10</height>
    <width>10</width>
    <stageParams>
      <boostType>GAB</boostType>
      <minHitRate>0.995000005</minHitRate>
      <maxFalseAlarm>0.5</maxFalseAlarm>
      <weightTrimRate>0.949999988</weightTrimRate>
      <maxDepth>1</maxDepth>
      <maxWeakCount>27</maxWeakCount>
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
        <maxWeakCount>4</maxWeakCount>
        <stageThreshold>-1.3737421</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 65 -0.00652317796</internalNodes>
            <leafValues>0.806925952 -0.855067611</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 0.0048246868</internalNodes>
            <leafValues>-0.675671875 0.62324971</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.0130041456</internalNodes>
            <leafValues>-0.451585561 0.608220458</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 0.00266900286</internalNodes>
            <leafValues>-0.325514883 0.608582973</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>5</maxWeakCount>
        <stageThreshold>-1.47909236</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 65 -0.00724776322</internalNodes>
            <leafValues>0.612308323 -0.834951878</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 -0.00836603623</internalNodes>
            <leafValues>0.567544758 -0.729624331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 0.00411378313</internalNodes>
            <leafValues>-0.480790585 0.579490364</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 66 0.00814529881</internalNodes>
            <leafValues>-0.652450264 0.434206277</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 65 0.00573162548</internalNodes>
            <leafValues>-0.228535458 0.820914745</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>11</maxWeakCount>
        <stageThreshold>-1.49237287</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 55 0.0154888835</internalNodes>
            <leafValues>-0.648225367 0.587574482</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 -0.00473988382</internalNodes>
            <leafValues>0.577712178 -0.545709491</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 -0.0154558048</internalNodes>
            <leafValues>0.395162523 -0.573985815</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.00404010108</internalNodes>
            <leafValues>-0.477900803 0.342990249</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 -0.101076037</internalNodes>
            <leafValues>0.767380357 -0.163925052</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 75 -0.00348780723</internalNodes>
            <leafValues>0.366606265 -0.422154546</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 3 -0.174380243</internalNodes>
            <leafValues>-0.769998729 0.132336661</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 88 0.00364569505</internalNodes>
            <leafValues>-0.274916887 0.500376523</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00193961989</internalNodes>
            <leafValues>0.439014822 -0.312389255</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 69 0.00922262017</internalNodes>
            <leafValues>-0.160582304 0.572690427</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 62 -0.00235138764</internalNodes>
            <leafValues>0.31597206 -0.337429553</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>14</maxWeakCount>
        <stageThreshold>-1.43248343</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 54 0.00912929419</internalNodes>
            <leafValues>-0.831172585 0.355274171</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 76 0.00528741488</internalNodes>
            <leafValues>-0.531235278 0.448460966</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 0.0017248668</internalNodes>
            <leafValues>-0.433611989 0.371525615</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 -0.00215752563</internalNodes>
            <leafValues>0.41766867 -0.325887889</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 0.00682606874</internalNodes>
            <leafValues>-0.194686547 0.587864399</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 -0.0231387876</internalNodes>
            <leafValues>-0.893511474 0.121421278</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 35 -0.00795796327</internalNodes>
            <leafValues>0.523823619 -0.169674665</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 52 -0.0196816549</internalNodes>
            <leafValues>0.245487064 -0.372054845</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 0.0419109464</internalNodes>
            <leafValues>0.0901633725 -0.816598654</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 86 0.00722751673</internalNodes>
            <leafValues>-0.14705269 0.549908757</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 72 0.00172054104</internalNodes>
            <leafValues>-0.218568251 0.448593378</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 -0.0331153795</internalNodes>
            <leafValues>-0.877298772 0.090243794</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 74 -0.00429018261</internalNodes>
            <leafValues>0.254008383 -0.277425766</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 90 -0.0322260149</internalNodes>
            <leafValues>0.521406054 -0.154835179</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>18</maxWeakCount>
        <stageThreshold>-1.38947797</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 32 0.0196007825</internalNodes>
            <leafValues>-0.589123487 0.447107524</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 51 -0.0180021282</internalNodes>
            <leafValues>0.334572673 -0.620825887</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 0.00476148631</internalNodes>
            <leafValues>-0.547128201 0.221173808</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 3 -0.121462673</internalNodes>
            <leafValues>-0.676634133 0.104278482</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 0.00274491962</internalNodes>
            <leafValues>-0.226522416 0.392033041</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 82 -0.00353104202</internalNodes>
            <leafValues>0.303562224 -0.314711213</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 -0.00549041852</internalNodes>
            <leafValues>0.500183821 -0.151400238</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 59 -0.00400689244</internalNodes>
            <leafValues>0.203320622 -0.401668191</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 27 0.273290396</internalNodes>
            <leafValues>0.0738697127 -0.826346695</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 86 0.00307357055</internalNodes>
            <leafValues>-0.156474113 0.431784838</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 -0.00217482308</internalNodes>
            <leafValues>0.391665995 -0.171324015</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 0.00631219661</internalNodes>
            <leafValues>-0.212211192 0.25892967</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 -0.00299343513</internalNodes>
            <leafValues>0.483133703 -0.169214651</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 68 -0.00340128317</internalNodes>
            <leafValues>0.328291893 -0.235242009</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.360749632</internalNodes>
            <leafValues>-0.0765139386 0.8650527</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 0.00130401668</internalNodes>
            <leafValues>-0.243258774 0.262180209</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 -0.000778310525</internalNodes>
            <leafValues>0.402664214 -0.152575001</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 -0.0366073996</internalNodes>
            <leafValues>-0.889309525 0.0707559586</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>21</maxWeakCount>
        <stageThreshold>-1.30750799</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 19 0.112485096</internalNodes>
            <leafValues>-0.379200518 0.493133128</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 54 0.0087330984</internalNodes>
            <leafValues>-0.733663499 0.232538566</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 75 -0.00355222984</internalNodes>
            <leafValues>0.206636697 -0.529947519</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.00491182925</internalNodes>
            <leafValues>-0.194052249 0.399898946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 -0.00638570078</internalNodes>
            <leafValues>0.477733731 -0.14191705</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 0.00239116838</internalNodes>
            <leafValues>-0.167293578 0.395920753</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 -0.00296489266</internalNodes>
            <leafValues>0.319101453 -0.261355221</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 0.333994061</internalNodes>
            <leafValues>-0.0809397548 0.843265772</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 -0.00213620602</internalNodes>
            <leafValues>0.430333257 -0.147457793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 0.054950662</internalNodes>
            <leafValues>-0.168105349 0.362003177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 0.00147214427</internalNodes>
            <leafValues>-0.164444119 0.375541806</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 -0.0023280317</internalNodes>
            <leafValues>0.198551074 -0.343288571</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 51 0.0250002686</internalNodes>
            <leafValues>-0.0911704451 0.909530461</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 66 0.00831003487</internalNodes>
            <leafValues>-0.560049951 0.169147775</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.236132562</internalNodes>
            <leafValues>0.132103667 -0.405897975</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 0.436373651</internalNodes>
            <leafValues>-0.0817010552 0.853333235</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 49 0.00226155273</internalNodes>
            <leafValues>-0.223660365 0.258128017</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 -0.0544608757</internalNodes>
            <leafValues>-0.691306591 0.0747933686</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.0011431328</internalNodes>
            <leafValues>-0.270002902 0.182882547</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 0.00291377096</internalNodes>
            <leafValues>-0.292223454 0.243238285</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 -0.000687514199</internalNodes>
            <leafValues>0.473100632 -0.125260919</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 6 -->
      <_>
        <maxWeakCount>24</maxWeakCount>
        <stageThreshold>-1.32150042</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 19 0.0858048648</internalNodes>
            <leafValues>-0.482061595 0.428761452</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 -0.0231831446</internalNodes>
            <leafValues>0.179156169 -0.611782014</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.00154321035</internalNodes>
            <leafValues>-0.180885166 0.484132141</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00318852579</internalNodes>
            <leafValues>0.365724146 -0.291756272</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 -0.00152818148</internalNodes>
            <leafValues>-0.634038329 0.115190931</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 41 0.0339935534</internalNodes>
            <leafValues>0.0718602687 -0.758385301</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 0.00467591593</internalNodes>
            <leafValues>-0.250043839 0.224187315</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 46 0.100577779</internalNodes>
            <leafValues>-0.128591999 0.602350593</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 45 -0.00442820974</internalNodes>
            <leafValues>0.461666077 -0.16503337</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 64 -0.00437250035</internalNodes>
            <leafValues>0.187254116 -0.364028811</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 88 0.0047588977</internalNodes>
            <leafValues>-0.17518647 0.34053731</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 0.00105181895</internalNodes>
            <leafValues>-0.318600029 0.162740052</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 0.191005066</internalNodes>
            <leafValues>0.137337446 -0.44677332</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 0.00247152522</internalNodes>
            <leafValues>-0.158546284 0.358392</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 -0.00147606991</internalNodes>
            <leafValues>0.233010188 -0.298455507</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 0.00171693182</internalNodes>
            <leafValues>-0.158316225 0.386341095</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 58 0.0844124034</internalNodes>
            <leafValues>0.0681578517 -0.734961331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 92 -0.00325554237</internalNodes>
            <leafValues>0.350868732 -0.139049649</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.0046440349</internalNodes>
            <leafValues>0.502133906 -0.112490259</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.711951733</internalNodes>
            <leafValues>-0.042732019 0.931933463</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.0321829841</internalNodes>
            <leafValues>0.13988325 -0.457499087</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.327795982</internalNodes>
            <leafValues>0.0498350896 -0.80676055</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 9 0.0766556412</internalNodes>
            <leafValues>0.0652361214 -0.605211079</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 -0.282256722</internalNodes>
            <leafValues>-0.819625497 0.0460529104</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 7 -->
      <_>
        <maxWeakCount>27</maxWeakCount>
        <stageThreshold>-1.25588274</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 62 -0.00431068661</internalNodes>
            <leafValues>0.284816146 -0.47096464</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 39 0.0257917959</internalNodes>
            <leafValues>-0.482146174 0.250467718</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 -0.162338749</internalNodes>
            <leafValues>-0.7932567 0.113799334</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 -0.00415692758</internalNodes>
            <leafValues>0.192319125 -0.422015607</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 43 0.116114095</internalNodes>
            <leafValues>0.114688024 -0.506485343</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 0.00284536672</internalNodes>
            <leafValues>-0.325698137 0.22546339</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 0.00124020153</internalNodes>
            <leafValues>-0.659235775 0.103514217</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 91 0.00294478051</internalNodes>
            <leafValues>-0.149818197 0.407703608</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 -0.0541047491</internalNodes>
            <leafValues>-0.615908623 0.0947979242</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 -0.0192134473</internalNodes>
            <leafValues>-0.753522694 0.0637296513</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 -0.00199085614</internalNodes>
            <leafValues>0.377796233 -0.164228946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.00376871321</internalNodes>
            <leafValues>-0.124168918 0.369531006</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 61 -0.325613737</internalNodes>
            <leafValues>0.87482512 -0.0657121018</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 50 0.101852424</internalNodes>
            <leafValues>0.0827825665 -0.731594622</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 0.0014849914</internalNodes>
            <leafValues>-0.134990886 0.368705273</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.0140951779</internalNodes>
            <leafValues>-0.204898834 0.233618483</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.107422978</internalNodes>
            <leafValues>0.0659654737 -0.812047243</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 0.0590970144</internalNodes>
            <leafValues>-0.122841157 0.471169651</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.758285463</internalNodes>
            <leafValues>-0.07766179 0.641978264</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.0565067753</internalNodes>
            <leafValues>0.101255782 -0.577607572</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 57 0.0014506242</internalNodes>
            <leafValues>-0.188460335 0.257472187</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 -0.004402705</internalNodes>
            <leafValues>0.315267801 -0.180692866</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 -0.00165894418</internalNodes>
            <leafValues>0.281071812 -0.154591978</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 81 -0.00247515854</internalNodes>
            <leafValues>0.319450676 -0.129689321</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 0.439472109</internalNodes>
            <leafValues>-0.0529480428 0.785228848</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.063628085</internalNodes>
            <leafValues>0.412762433 -0.133263126</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 0.00220146985</internalNodes>
            <leafValues>-0.183578148 0.316987336</leafValues>
          </_>
        </weakClassifiers>
      </_>
    </stages>
    <features>
      <_>
        <rects>
          <_>0 0 10 1 -1</_>
          <_>5 0 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 7 2 -1</_>
          <_>0 1 7 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 8 6 -1</_>
          <_>0 3 8 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 10 8 -1</_>
          <_>0 4 10 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 6 8 -1</_>
          <_>3 1 3 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 9 1 -1</_>
          <_>3 2 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 6 4 -1</_>
          <_>0 2 3 2 2</_>
          <_>3 4 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 5 6 -1</_>
          <_>0 4 5 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 9 4 -1</_>
          <_>0 4 9 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 6 2 -1</_>
          <_>2 3 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 9 3 -1</_>
          <_>3 3 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 9 3 -1</_>
          <_>0 4 9 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 10 2 -1</_>
          <_>0 4 10 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 2 1 -1</_>
          <_>1 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 1 2 -1</_>
          <_>0 5 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 3 2 -1</_>
          <_>1 4 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 8 3 -1</_>
          <_>0 5 8 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 3 1 -1</_>
          <_>1 5 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 4 1 -1</_>
          <_>2 5 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 9 1 -1</_>
          <_>3 5 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 10 2 -1</_>
          <_>5 7 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 4 2 -1</_>
          <_>2 8 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 3 2 -1</_>
          <_>2 0 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 9 6 -1</_>
          <_>1 2 9 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 9 2 -1</_>
          <_>4 1 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 9 6 -1</_>
          <_>1 4 9 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 7 4 -1</_>
          <_>1 4 7 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 7 6 -1</_>
          <_>1 6 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 2 2 -1</_>
          <_>1 5 1 1 2</_>
          <_>2 6 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 4 1 -1</_>
          <_>3 5 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 4 2 -1</_>
          <_>1 8 2 1 2</_>
          <_>3 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 1 2 -1</_>
          <_>2 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 4 2 -1</_>
          <_>2 1 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 1 2 -1</_>
          <_>2 3 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 3 7 -1</_>
          <_>3 2 1 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 6 1 -1</_>
          <_>4 3 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 8 2 2 -1</_>
          <_>2 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 4 3 -1</_>
          <_>3 1 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 4 8 -1</_>
          <_>3 4 4 4 2</_>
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
          <_>3 1 2 2 -1</_>
          <_>4 1 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 2 2 -1</_>
          <_>3 2 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 4 6 -1</_>
          <_>3 1 2 3 2</_>
          <_>5 4 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 4 9 -1</_>
          <_>5 1 2 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 5 6 -1</_>
          <_>3 4 5 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 1 4 -1</_>
          <_>3 4 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 4 8 -1</_>
          <_>3 6 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 2 1 -1</_>
          <_>4 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 1 2 -1</_>
          <_>3 5 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 3 1 -1</_>
          <_>4 8 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 6 2 -1</_>
          <_>6 8 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 4 2 -1</_>
          <_>3 9 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 5 2 -1</_>
          <_>3 9 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 2 1 -1</_>
          <_>5 0 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 1 4 -1</_>
          <_>4 2 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 3 2 -1</_>
          <_>4 1 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 2 1 -1</_>
          <_>5 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 1 2 -1</_>
          <_>4 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 6 4 -1</_>
          <_>4 3 3 2 2</_>
          <_>7 5 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 5 1 4 -1</_>
          <_>4 7 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 5 6 1 -1</_>
          <_>7 5 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 5 6 3 -1</_>
          <_>7 5 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 1 2 -1</_>
          <_>4 8 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 3 3 -1</_>
          <_>4 8 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 8 1 2 -1</_>
          <_>4 9 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 8 2 2 -1</_>
          <_>4 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 4 4 -1</_>
          <_>5 2 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 2 1 -1</_>
          <_>6 2 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 2 4 -1</_>
          <_>5 2 1 2 2</_>
          <_>6 4 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 4 3 -1</_>
          <_>7 2 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 3 2 1 -1</_>
          <_>6 3 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 4 2 -1</_>
          <_>7 4 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 2 2 -1</_>
          <_>5 5 1 1 2</_>
          <_>6 6 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 6 3 4 -1</_>
          <_>5 8 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 7 2 2 -1</_>
          <_>6 7 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 1 2 -1</_>
          <_>5 9 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 4 2 -1</_>
          <_>5 8 2 1 2</_>
          <_>7 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 1 2 -1</_>
          <_>6 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 4 4 -1</_>
          <_>6 0 2 2 2</_>
          <_>8 2 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 2 1 -1</_>
          <_>7 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 1 2 -1</_>
          <_>6 2 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 3 2 2 -1</_>
          <_>6 4 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 2 1 -1</_>
          <_>7 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 1 2 -1</_>
          <_>6 5 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 2 2 -1</_>
          <_>7 1 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 3 6 -1</_>
          <_>7 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 8 2 2 -1</_>
          <_>8 8 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 9 2 1 -1</_>
          <_>8 9 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 4 2 4 -1</_>
          <_>8 4 1 2 2</_>
          <_>9 6 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 5 2 4 -1</_>
          <_>8 5 1 2 2</_>
          <_>9 7 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 5 2 5 -1</_>
          <_>9 5 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 2 2 -1</_>
          <_>8 6 1 1 2</_>
          <_>9 7 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 8 2 1 -1</_>
          <_>9 8 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 2 1 2 -1</_>
          <_>9 3 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
