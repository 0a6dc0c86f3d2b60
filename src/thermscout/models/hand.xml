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
      <maxWeakCount>61</maxWeakCount>
    </stageParams>
    <featureParams>
      <maxCatCount>0</maxCatCount>
      <featSize>1</featSize>
      <mode>BASIC</mode>
    </featureParams>
    <stageNum>10</stageNum>
    <stages>
      <!-- stage 0 -->
      <_>
        <maxWeakCount>5</maxWeakCount>
        <stageThreshold>-1.00206542</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 27 0.0227803662</internalNodes>
            <leafValues>-0.83166045 0.418334633</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 122 0</internalNodes>
            <leafValues>-0.948673368 0.276607126</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 0.140717775</internalNodes>
            <leafValues>-0.424471766 0.541860163</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 0.974537134</internalNodes>
            <leafValues>-0.297711313 0.801787794</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 0.00139292702</internalNodes>
            <leafValues>0.275171071 -0.838747501</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>8</maxWeakCount>
        <stageThreshold>-1.12601554</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 124 -0.00131502922</internalNodes>
            <leafValues>-0.813447893 0.323219329</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 0.136751845</internalNodes>
            <leafValues>-0.4512133 0.585228443</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 159 -0.00563177513</internalNodes>
            <leafValues>-0.739949107 0.201315224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 88 0.671550214</internalNodes>
            <leafValues>-0.224210352 0.698507071</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.511025906</internalNodes>
            <leafValues>-0.274837881 0.554025888</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 169 0</internalNodes>
            <leafValues>-0.852303565 0.14711687</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 154 0</internalNodes>
            <leafValues>-0.595433354 0.199406952</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 184 -0.00958367158</internalNodes>
            <leafValues>-0.849031925 0.0898547024</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>13</maxWeakCount>
        <stageThreshold>-1.23762846</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 4 0.498315364</internalNodes>
            <leafValues>-0.32539925 0.4766424</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.628316522</internalNodes>
            <leafValues>-0.240471497 0.658546388</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 195 -0.0153659796</internalNodes>
            <leafValues>0.485669762 -0.270958871</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 167 0</internalNodes>
            <leafValues>-0.874249399 0.134916902</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 72 0.0145668909</internalNodes>
            <leafValues>-0.79818207 0.113226004</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 107 0.173202068</internalNodes>
            <leafValues>0.0759454817 -0.914571345</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 142 0</internalNodes>
            <leafValues>-0.63793838 0.12981233</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 59 0.0727860034</internalNodes>
            <leafValues>-0.246897683 0.317485631</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 131 0.423135221</internalNodes>
            <leafValues>-0.125688806 0.775532782</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 57 0.00655778078</internalNodes>
            <leafValues>-0.401359618 0.22364594</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 39 -0.0922514573</internalNodes>
            <leafValues>-0.702481449 0.100490369</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 0.000469366321</internalNodes>
            <leafValues>0.10356091 -0.584154487</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 116 -0.00119496358</internalNodes>
            <leafValues>-0.436615944 0.127049699</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>20</maxWeakCount>
        <stageThreshold>-1.14855039</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 155 0.00135457818</internalNodes>
            <leafValues>0.146171525 -0.633074284</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 -0.0195392296</internalNodes>
            <leafValues>-0.733848035 0.117589511</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 147 0</internalNodes>
            <leafValues>-0.535104573 0.126066983</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 124 0</internalNodes>
            <leafValues>-0.632306159 0.108170353</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 0.230975434</internalNodes>
            <leafValues>-0.266830236 0.318846226</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 214 -0.00266712089</internalNodes>
            <leafValues>-0.656512558 0.0963362604</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 0.84373647</internalNodes>
            <leafValues>-0.168926969 0.427278906</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 194 -0.00610111095</internalNodes>
            <leafValues>0.366531968 -0.282647312</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 153 0.0147557724</internalNodes>
            <leafValues>0.0993864387 -0.83322221</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.795695543</internalNodes>
            <leafValues>0.0463549085 -0.858084857</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 -0.0335701481</internalNodes>
            <leafValues>-0.945512712 0.0456610359</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 151 0.000333793112</internalNodes>
            <leafValues>0.086334452 -0.47296381</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.370847315</internalNodes>
            <leafValues>-0.121530257 0.494892061</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.678633511</internalNodes>
            <leafValues>-0.113228358 0.635345757</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 -0.00148468651</internalNodes>
            <leafValues>0.383279264 -0.164842755</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 -0.484266639</internalNodes>
            <leafValues>0.537869334 -0.111090258</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.0184321981</internalNodes>
            <leafValues>-0.176050782 0.330767184</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 203 -0.00659118826</internalNodes>
            <leafValues>0.344526827 -0.161885649</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 169 0</internalNodes>
            <leafValues>-0.838820636 0.068126902</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 68 -0.0592586137</internalNodes>
            <leafValues>-0.955708623 0.0366586596</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>27</maxWeakCount>
        <stageThreshold>-1.17148089</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 141 0.00528352801</internalNodes>
            <leafValues>-0.480276525 0.146872282</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 0.0230332855</internalNodes>
            <leafValues>0.0949525312 -0.778971612</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 149 -0.000383772567</internalNodes>
            <leafValues>-0.504491508 0.103906006</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0</internalNodes>
            <leafValues>-0.764473259 0.0661879033</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 121 -0.0158806555</internalNodes>
            <leafValues>-0.53244549 0.105011962</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 0.866495192</internalNodes>
            <leafValues>-0.156657517 0.420177162</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 161 -0.0173295662</internalNodes>
            <leafValues>0.271268904 -0.24064216</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 130 0.418892294</internalNodes>
            <leafValues>0.0629269481 -0.986805379</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 -0.0675086826</internalNodes>
            <leafValues>-0.83613044 0.0497085527</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 0.0364132524</internalNodes>
            <leafValues>0.059106715 -0.628845751</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.00393836806</internalNodes>
            <leafValues>-0.27328667 0.183707774</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 213 0.000376125856</internalNodes>
            <leafValues>0.0980071425 -0.461073965</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00445356872</internalNodes>
            <leafValues>0.322903484 -0.144724697</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 143 0.0191058777</internalNodes>
            <leafValues>-0.108776763 0.4476493</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 -0.00134889525</internalNodes>
            <leafValues>-0.637519777 0.0830402225</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 208 0.00163691887</internalNodes>
            <leafValues>0.100255236 -0.446185589</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.380696863</internalNodes>
            <leafValues>-0.11355307 0.450240225</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 210 0.000399747078</internalNodes>
            <leafValues>0.115433544 -0.452453047</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 0.00366249541</internalNodes>
            <leafValues>0.413784117 -0.119608015</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 172 -0.645234287</internalNodes>
            <leafValues>0.6201213 -0.0848141313</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.00367232552</internalNodes>
            <leafValues>-0.24072744 0.165867135</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 0.0173445549</internalNodes>
            <leafValues>-0.162738875 0.215496615</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 108 -0.0491471291</internalNodes>
            <leafValues>-0.821387231 0.0461260714</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.801633</internalNodes>
            <leafValues>0.0355418548 -0.861547232</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 61 0.407624781</internalNodes>
            <leafValues>-0.0922582746 0.528522789</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 183 0.00138984504</internalNodes>
            <leafValues>0.269384682 -0.156872973</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 128 0.0227506366</internalNodes>
            <leafValues>-0.126764953 0.325792342</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>31</maxWeakCount>
        <stageThreshold>-1.06704843</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 196 0.0103851166</internalNodes>
            <leafValues>-0.225549489 0.264372796</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 135 -0.0729447082</internalNodes>
            <leafValues>-0.748441756 0.0830416381</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 129 -0.166787729</internalNodes>
            <leafValues>0.466428995 -0.121837094</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 -0.0193388909</internalNodes>
            <leafValues>0.358030558 -0.166933164</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 135 0.0679210052</internalNodes>
            <leafValues>0.0836063474 -0.680499434</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 0</internalNodes>
            <leafValues>-0.552314997 0.0818814561</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 -0.024059603</internalNodes>
            <leafValues>-0.548359156 0.0982956514</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 0.010315543</internalNodes>
            <leafValues>0.161455527 -0.294404894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 186 0.0519188792</internalNodes>
            <leafValues>0.0451738834 -0.984120786</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 131 0.425738811</internalNodes>
            <leafValues>-0.101392798 0.617391109</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 123 0</internalNodes>
            <leafValues>-0.398328394 0.13703528</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 160 -0.00460616453</internalNodes>
            <leafValues>-0.457093894 0.0955957025</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 176 0.0276188459</internalNodes>
            <leafValues>0.0511617176 -0.716962218</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 1.00724638</internalNodes>
            <leafValues>-0.145450026 0.360546142</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 189 0.0196551159</internalNodes>
            <leafValues>-0.215549082 0.25561136</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 -0.150530413</internalNodes>
            <leafValues>-0.960382104 0.0432084389</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 166 -0.0208369493</internalNodes>
            <leafValues>-0.946050286 0.0328540094</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 -0.0705121681</internalNodes>
            <leafValues>-0.943471253 0.0244782865</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.318403393</internalNodes>
            <leafValues>-0.100709207 0.365790129</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 0.00965514965</internalNodes>
            <leafValues>0.238182366 -0.21385628</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 -0.000856601808</internalNodes>
            <leafValues>-0.462832272 0.074165076</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 140 0.00536408974</internalNodes>
            <leafValues>-0.219228402 0.166203067</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 111 0.0275548287</internalNodes>
            <leafValues>0.0464156419 -0.782246172</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 207 0</internalNodes>
            <leafValues>-0.185830414 0.174587294</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 174 -1.01034153</internalNodes>
            <leafValues>0.612056792 -0.0566907302</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.373646289</internalNodes>
            <leafValues>-0.103127919 0.371608615</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 0.021521939</internalNodes>
            <leafValues>-0.111600712 0.302899092</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 182 -0.0136369625</internalNodes>
            <leafValues>0.285309523 -0.127852246</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 167 0</internalNodes>
            <leafValues>-0.789757729 0.0428436585</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 138 0.000620808627</internalNodes>
            <leafValues>0.258514941 -0.135677472</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.629602849</internalNodes>
            <leafValues>-0.113713786 0.313643366</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 6 -->
      <_>
        <maxWeakCount>37</maxWeakCount>
        <stageThreshold>-1.02231908</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 155 0.000274263904</internalNodes>
            <leafValues>0.112250626 -0.5289343</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 134 0.00703392876</internalNodes>
            <leafValues>-0.248935193 0.187660322</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 124 0</internalNodes>
            <leafValues>-0.605841994 0.0786629692</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 187 -0.0465434901</internalNodes>
            <leafValues>-0.643542171 0.0616097413</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 65 0.00055653631</internalNodes>
            <leafValues>0.267320544 -0.153410584</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 0.00555310166</internalNodes>
            <leafValues>0.395903081 -0.110476226</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.591224015</internalNodes>
            <leafValues>-0.0980392396 0.408385128</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 218 -0.0122137591</internalNodes>
            <leafValues>0.190081462 -0.246624857</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 146 0.0755343735</internalNodes>
            <leafValues>-0.0784943178 0.568473339</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 -0.00889343023</internalNodes>
            <leafValues>0.308336437 -0.161929399</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 119 -0.0147100827</internalNodes>
            <leafValues>-0.711576939 0.0562260374</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 197 -0.0507408753</internalNodes>
            <leafValues>-0.854388237 0.0285134129</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 62 0.671864212</internalNodes>
            <leafValues>0.0226588026 -0.991878152</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.626295865</internalNodes>
            <leafValues>-0.132513836 0.279187292</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 170 0.0152419843</internalNodes>
            <leafValues>0.183995947 -0.208719954</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 -0.04719669</internalNodes>
            <leafValues>-0.866965532 0.0379227772</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 58 0.0261824671</internalNodes>
            <leafValues>0.0253339596 -0.853988528</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 -0.0222889241</internalNodes>
            <leafValues>0.332720429 -0.0955704674</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 206 -0.00315762451</internalNodes>
            <leafValues>0.253747702 -0.154210314</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 199 -0.000698206946</internalNodes>
            <leafValues>-0.47220704 0.069068566</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 -0.00367683754</internalNodes>
            <leafValues>0.297027051 -0.146091506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 108 -0.0416295528</internalNodes>
            <leafValues>-0.734821439 0.0422363579</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 165 0</internalNodes>
            <leafValues>-0.448338121 0.06167062</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 105 0.0180420354</internalNodes>
            <leafValues>-0.0801785514 0.352105618</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.0787861347</internalNodes>
            <leafValues>-0.681115389 0.0470023453</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 -0.142325252</internalNodes>
            <leafValues>0.384602606 -0.0787416622</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 94 0.0330050662</internalNodes>
            <leafValues>-0.139850587 0.268634439</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 113 0.0740965903</internalNodes>
            <leafValues>0.0339501463 -0.884447098</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 114 0.000495151675</internalNodes>
            <leafValues>0.058149118 -0.440010071</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.0281517897</internalNodes>
            <leafValues>-0.851083994 0.0286983512</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.00679795351</internalNodes>
            <leafValues>0.307099938 -0.0912998468</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 205 0.00025657675</internalNodes>
            <leafValues>0.238540292 -0.151074946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 0.0238741599</internalNodes>
            <leafValues>0.0466193371 -0.653637886</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 229 -0.0504049771</internalNodes>
            <leafValues>0.329356104 -0.104246818</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 188 0</internalNodes>
            <leafValues>-0.381033629 0.0717188716</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 139 0.0240835771</internalNodes>
            <leafValues>0.0260093585 -0.818637013</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 0.401858211</internalNodes>
            <leafValues>-0.081497997 0.31606549</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 7 -->
      <_>
        <maxWeakCount>53</maxWeakCount>
        <stageThreshold>-1.20069134</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 35 -0.0285038818</internalNodes>
            <leafValues>0.201316148 -0.254151642</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 125 0.433994621</internalNodes>
            <leafValues>-0.117375612 0.382206917</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 225 -0.00146847824</internalNodes>
            <leafValues>0.324464917 -0.174859568</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 191 0.000306831906</internalNodes>
            <leafValues>0.0711901113 -0.538044035</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 215 -0.000595009187</internalNodes>
            <leafValues>-0.403968781 0.0730893537</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 0.293272465</internalNodes>
            <leafValues>-0.093952328 0.474547029</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 9 0.057452485</internalNodes>
            <leafValues>0.0970095322 -0.345359117</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 121 0.00443027448</internalNodes>
            <leafValues>-0.182640687 0.195593938</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 100 0.027965812</internalNodes>
            <leafValues>0.326391608 -0.125062779</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 -0.255156726</internalNodes>
            <leafValues>0.342759937 -0.0908279866</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 0.136490524</internalNodes>
            <leafValues>-0.0871323645 0.337051332</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 97 0.0256050266</internalNodes>
            <leafValues>-0.0938385352 0.349158734</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 203 -0.0071000969</internalNodes>
            <leafValues>0.29811129 -0.120671384</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 145 0.115279116</internalNodes>
            <leafValues>0.0400836393 -0.775941312</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 148 0</internalNodes>
            <leafValues>-0.354607254 0.0624581426</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 136 0.220144823</internalNodes>
            <leafValues>-0.0502016395 0.601396322</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 0.0105928089</internalNodes>
            <leafValues>-0.639754474 0.0572477207</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 51 -0.0525237881</internalNodes>
            <leafValues>-0.76066196 0.0259528346</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.121385768</internalNodes>
            <leafValues>0.0215209294 -0.858843982</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 168 0</internalNodes>
            <leafValues>-0.685275435 0.034059193</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 101 -0.0037165191</internalNodes>
            <leafValues>0.28603974 -0.121553496</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 54 0.0605936311</internalNodes>
            <leafValues>0.105289504 -0.322973281</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 162 0.0599018857</internalNodes>
            <leafValues>-0.0461595356 0.757975399</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 156 0.000556056912</internalNodes>
            <leafValues>0.100887358 -0.340529591</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 0.00453155534</internalNodes>
            <leafValues>-0.237270162 0.172062367</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 214 0</internalNodes>
            <leafValues>-0.333918869 0.0786084682</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 117 0.0148183443</internalNodes>
            <leafValues>-0.124006554 0.209320053</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 -0.0119927432</internalNodes>
            <leafValues>-0.532067239 0.0406314656</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 193 0.0322801061</internalNodes>
            <leafValues>0.0364397801 -0.601643801</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 153 0.0113740107</internalNodes>
            <leafValues>0.039671924 -0.536702633</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 -0.0709659979</internalNodes>
            <leafValues>-0.683890641 0.0289513711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 49 -0.0140525075</internalNodes>
            <leafValues>0.205761015 -0.138275877</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 50 0</internalNodes>
            <leafValues>-0.0898580998 0.257962555</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 -0.514261305</internalNodes>
            <leafValues>0.811702192 -0.0292951204</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 81 -0.00476224022</internalNodes>
            <leafValues>-0.311341912 0.0795018375</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 0.0153030818</internalNodes>
            <leafValues>-0.16574648 0.157554179</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 0.00441727182</internalNodes>
            <leafValues>0.180826426 -0.140386373</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 0</internalNodes>
            <leafValues>-0.244610488 0.0859308317</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 75 0.00828668009</internalNodes>
            <leafValues>-0.0825814232 0.314800203</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 0.00744284783</internalNodes>
            <leafValues>-0.105409883 0.231057197</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 0.0307988524</internalNodes>
            <leafValues>0.0629659891 -0.467833847</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 19 -0.0230624303</internalNodes>
            <leafValues>0.417553425 -0.0532906428</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 0.162623018</internalNodes>
            <leafValues>-0.163877502 0.156169936</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 216 -0.0242007654</internalNodes>
            <leafValues>-0.605118215 0.0353188477</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 192 0.000209306003</internalNodes>
            <leafValues>0.062225394 -0.371579289</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 95 -0.0192580055</internalNodes>
            <leafValues>0.479917973 -0.0594472177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 208 0.000252697675</internalNodes>
            <leafValues>0.101243094 -0.24245356</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 200 -0.0260974709</internalNodes>
            <leafValues>-0.719655454 0.0293091256</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 -0.612548947</internalNodes>
            <leafValues>-0.655421495 0.0257901624</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 204 -0.00929030124</internalNodes>
            <leafValues>0.15186134 -0.140986934</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 110 -0.00945753045</internalNodes>
            <leafValues>-0.257981509 0.0977378711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 181 0.0588123128</internalNodes>
            <leafValues>0.0209479183 -0.880404711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 132 -0.00499898056</internalNodes>
            <leafValues>0.316307575 -0.0720434338</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 8 -->
      <_>
        <maxWeakCount>54</maxWeakCount>
        <stageThreshold>-1.09063554</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 99 0.388364404</internalNodes>
            <leafValues>-0.074041307 0.588425815</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 137 0.193531796</internalNodes>
            <leafValues>-0.0678847656 0.580047786</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 0.000492068997</internalNodes>
            <leafValues>0.259462446 -0.148434237</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 122 0.00828869734</internalNodes>
            <leafValues>-0.521676362 0.0830700547</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 170 0.000700506906</internalNodes>
            <leafValues>0.194134876 -0.18545416</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 0.0153620094</internalNodes>
            <leafValues>0.0786149055 -0.513866603</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 -0.0114589129</internalNodes>
            <leafValues>-0.43112427 0.0722185224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 -0.147860482</internalNodes>
            <leafValues>-0.739130378 0.0364967883</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 0.0928971097</internalNodes>
            <leafValues>0.0498678349 -0.499232441</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 0.0171716828</internalNodes>
            <leafValues>-0.179031849 0.192126051</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 0.000275110971</internalNodes>
            <leafValues>0.395402521 -0.0789490342</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 0.0219534803</internalNodes>
            <leafValues>-0.557454884 0.056058038</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 179 -0.142389685</internalNodes>
            <leafValues>-0.627741575 0.0414768271</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 219 -0.0716093853</internalNodes>
            <leafValues>0.673125148 -0.0490026511</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 223 -0.00539436936</internalNodes>
            <leafValues>-0.498196453 0.0548394732</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 41 0.0065402966</internalNodes>
            <leafValues>-0.126906544 0.203531235</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 69 -0.0246063098</internalNodes>
            <leafValues>0.214568168 -0.102202266</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 -0.00933708902</internalNodes>
            <leafValues>-0.52296406 0.0466527678</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 190 0.000520820031</internalNodes>
            <leafValues>0.0481694676 -0.458356291</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 226 0.00657573016</internalNodes>
            <leafValues>-0.118216433 0.250392258</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 192 -0.0413975157</internalNodes>
            <leafValues>-0.868617296 0.0280532259</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 157 0.00495520234</internalNodes>
            <leafValues>-0.130828917 0.180979684</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 45 0.00522116525</internalNodes>
            <leafValues>0.159113184 -0.137349024</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.655657887</internalNodes>
            <leafValues>-0.0709939823 0.44655925</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.62937963</internalNodes>
            <leafValues>-0.0931259245 0.259598911</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.0977258086</internalNodes>
            <leafValues>-0.225112662 0.178416148</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 98 0.0170753691</internalNodes>
            <leafValues>0.278462201 -0.0864575133</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 0</internalNodes>
            <leafValues>-0.416131586 0.0672404245</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 -0.584725142</internalNodes>
            <leafValues>0.288846135 -0.0845856369</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 91 0.0336536877</internalNodes>
            <leafValues>-0.189879835 0.125276104</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 222 0.00666880095</internalNodes>
            <leafValues>0.0582945272 -0.46503225</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 64 0.138586983</internalNodes>
            <leafValues>0.271013767 -0.0934411958</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.788938224</internalNodes>
            <leafValues>0.0384537764 -0.728466213</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 217 0.000254452898</internalNodes>
            <leafValues>0.181621492 -0.115870491</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.321903139</internalNodes>
            <leafValues>-0.0655340254 0.350336075</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 92 0</internalNodes>
            <leafValues>-0.24371174 0.119983181</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 82 0.0749322325</internalNodes>
            <leafValues>0.0448431857 -0.523931205</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 163 0.00538687455</internalNodes>
            <leafValues>-0.155510575 0.169741213</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 198 -0.000392922957</internalNodes>
            <leafValues>-0.361340463 0.0647782609</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 175 0.00850934722</internalNodes>
            <leafValues>0.0493695214 -0.408545762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 212 0.0923143476</internalNodes>
            <leafValues>0.0209294371 -0.866674185</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 220 0.000602208602</internalNodes>
            <leafValues>0.0846659765 -0.209708691</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.847086966</internalNodes>
            <leafValues>0.378200859 -0.0598097332</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 0.272013098</internalNodes>
            <leafValues>-0.0302266739 0.627282143</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 144 0</internalNodes>
            <leafValues>-0.150885493 0.144567937</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 -0.00838350505</internalNodes>
            <leafValues>0.144914672 -0.153932452</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 -0.226632401</internalNodes>
            <leafValues>0.498149365 -0.0438864678</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 133 0.0339719392</internalNodes>
            <leafValues>0.0330862515 -0.664614856</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 74 0.0273722131</internalNodes>
            <leafValues>0.0207710713 -0.722455561</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.0154037811</internalNodes>
            <leafValues>-0.10571152 0.176905319</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.296268463</internalNodes>
            <leafValues>0.0257196333 -0.757527113</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.143154085</internalNodes>
            <leafValues>0.0173773579 -0.81569016</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 52 0.0301265921</internalNodes>
            <leafValues>0.0294699892 -0.51263696</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.000260932487</internalNodes>
            <leafValues>0.140104041 -0.117881559</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 9 -->
      <_>
        <maxWeakCount>61</maxWeakCount>
        <stageThreshold>-0.953923047</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 195 -0.0155366147</internalNodes>
            <leafValues>0.301563531 -0.220077693</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.0352571793</internalNodes>
            <leafValues>-0.088003628 0.708854914</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 152 0.00137748139</internalNodes>
            <leafValues>0.10349413 -0.439630806</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00878214091</internalNodes>
            <leafValues>0.314645648 -0.138222322</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 -0.0780566186</internalNodes>
            <leafValues>-0.661957681 0.0490976311</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 112 0.261899441</internalNodes>
            <leafValues>0.0342228003 -0.659630418</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.0369616263</internalNodes>
            <leafValues>-0.376186401 0.0735562965</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 50 0.00234762835</internalNodes>
            <leafValues>-0.0861594304 0.301473677</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 177 0.000674065202</internalNodes>
            <leafValues>0.180470347 -0.156448931</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 124 -0.000457211485</internalNodes>
            <leafValues>-0.542080104 0.0566634461</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 186 0.0449623726</internalNodes>
            <leafValues>0.0214553662 -0.77894032</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 90 0.0102966446</internalNodes>
            <leafValues>0.330772668 -0.0827987418</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.0280774832</internalNodes>
            <leafValues>0.176235005 -0.169785708</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 171 0.144333109</internalNodes>
            <leafValues>0.080268383 -0.260169834</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 0.00314219389</internalNodes>
            <leafValues>0.180182844 -0.15522331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 127 0.00628608279</internalNodes>
            <leafValues>-0.242469624 0.127045736</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 -0.0789397955</internalNodes>
            <leafValues>0.216107681 -0.0986242071</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 -0.0202405564</internalNodes>
            <leafValues>0.200634971 -0.107762404</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 97 -0.0599702075</internalNodes>
            <leafValues>-0.267214805 0.0816778317</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 0.0848071352</internalNodes>
            <leafValues>-0.0314931422 0.759739578</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.114340484</internalNodes>
            <leafValues>0.0317562521 -0.744898915</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 0.0101105412</internalNodes>
            <leafValues>-0.172749668 0.12090382</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 0.106196001</internalNodes>
            <leafValues>-0.0853172094 0.297849327</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 0</internalNodes>
            <leafValues>-0.420937717 0.0564780943</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 86 0.00483364752</internalNodes>
            <leafValues>-0.252984583 0.0930457413</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 9 0.0550611429</internalNodes>
            <leafValues>0.074230127 -0.26356715</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 162 0.0498939902</internalNodes>
            <leafValues>-0.050094001 0.61566931</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.108834893</internalNodes>
            <leafValues>0.0543795303 -0.419722378</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 3 0.189621761</internalNodes>
            <leafValues>0.0337269232 -0.562061787</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 0.222119987</internalNodes>
            <leafValues>-0.0431285724 0.551884294</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 158 -0.000397201627</internalNodes>
            <leafValues>-0.106625102 0.171781972</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 221 0.000271204917</internalNodes>
            <leafValues>0.0954652354 -0.250547796</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 0.00876489561</internalNodes>
            <leafValues>-0.109987527 0.185549408</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 183 0.000259136548</internalNodes>
            <leafValues>0.193892971 -0.123620726</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.0025190101</internalNodes>
            <leafValues>-0.219942614 0.102042563</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0</internalNodes>
            <leafValues>-0.600822926 0.0298200902</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 -0.144802392</internalNodes>
            <leafValues>0.282548487 -0.062422201</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 -0.023733303</internalNodes>
            <leafValues>0.231527343 -0.0690184236</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 227 0.0205785315</internalNodes>
            <leafValues>0.0894284919 -0.226839811</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 43 -0.15364857</internalNodes>
            <leafValues>0.545866609 -0.0323737524</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 -0.0100570479</internalNodes>
            <leafValues>-0.200445473 0.0822814628</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 0.381354958</internalNodes>
            <leafValues>0.0154944817 -1</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 66 0.000200264083</internalNodes>
            <leafValues>0.171354458 -0.10408368</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 1.02534199</internalNodes>
            <leafValues>-0.0743721798 0.224141434</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 76 0.00851653516</internalNodes>
            <leafValues>-0.112872094 0.176395655</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 102 -0.0642300919</internalNodes>
            <leafValues>-1 0.0163448751</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 201 0.00681356946</internalNodes>
            <leafValues>-0.290807217 0.0530452915</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 -0.0597469956</internalNodes>
            <leafValues>0.263600528 -0.0635386035</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 174 -0.853305697</internalNodes>
            <leafValues>0.299977362 -0.0641515777</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 126 0.0108539974</internalNodes>
            <leafValues>-0.126036435 0.144392505</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 0.270873904</internalNodes>
            <leafValues>-0.0339772105 0.510778069</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.790964484</internalNodes>
            <leafValues>0.0285033528 -0.645142794</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 0</internalNodes>
            <leafValues>-0.170124173 0.0785024911</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 104 -0.0249623749</internalNodes>
            <leafValues>-0.721523762 0.023151949</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 115 0.14914301</internalNodes>
            <leafValues>-0.0288536623 0.629780233</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 109 -0.0491427854</internalNodes>
            <leafValues>-0.657572865 0.0267835986</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 231 -0.00851209462</internalNodes>
            <leafValues>-0.585497797 0.0227140076</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 202 -0.286192954</internalNodes>
            <leafValues>0.737283349 -0.0239690505</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 211 0.00042687016</internalNodes>
            <leafValues>0.0451346003 -0.370426953</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 46 -0.0338852853</internalNodes>
            <leafValues>-0.563471556 0.0242597163</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 178 0.00050093286</internalNodes>
            <leafValues>0.213128656 -0.0663880631</leafValues>
          </_>
        </weakClassifiers>
      </_>
    </stages>
    <features>
      <_>
        <rects>
          <_>0 0 2 8 -1</_>
          <_>0 0 1 4 2</_>
          <_>1 4 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 4 6 -1</_>
          <_>0 0 2 3 2</_>
          <_>2 3 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 3 2 -1</_>
          <_>0 1 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 6 10 -1</_>
          <_>0 0 3 5 2</_>
          <_>3 5 3 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 9 7 -1</_>
          <_>3 0 3 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 8 4 -1</_>
          <_>0 0 4 2 2</_>
          <_>4 2 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 8 3 -1</_>
          <_>4 0 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 10 1 -1</_>
          <_>5 0 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 10 5 -1</_>
          <_>5 0 5 5 2</_>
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
          <_>0 0 7 4 -1</_>
          <_>0 2 7 2 2</_>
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
          <_>0 1 6 4 -1</_>
          <_>0 1 3 2 2</_>
          <_>3 3 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 9 3 -1</_>
          <_>3 1 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 6 6 -1</_>
          <_>3 1 3 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 7 9 -1</_>
          <_>0 4 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 8 3 -1</_>
          <_>0 2 8 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 9 6 -1</_>
          <_>0 4 9 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 9 9 -1</_>
          <_>0 4 9 3 3</_>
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
          <_>0 2 9 6 -1</_>
          <_>0 5 9 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 10 2 -1</_>
          <_>0 3 10 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 10 3 -1</_>
          <_>0 3 10 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 10 6 -1</_>
          <_>0 4 10 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 2 2 -1</_>
          <_>1 3 1 2 2</_>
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
          <_>0 3 9 5 -1</_>
          <_>3 3 3 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 10 1 -1</_>
          <_>5 3 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 10 5 -1</_>
          <_>5 3 5 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 10 6 -1</_>
          <_>0 5 10 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 6 1 -1</_>
          <_>3 4 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 6 2 -1</_>
          <_>3 4 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 3 4 -1</_>
          <_>0 6 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 6 6 -1</_>
          <_>0 4 3 3 2</_>
          <_>3 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 4 6 -1</_>
          <_>0 7 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 10 6 -1</_>
          <_>0 4 5 3 2</_>
          <_>5 7 5 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 9 2 -1</_>
          <_>0 5 9 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 9 4 -1</_>
          <_>0 6 9 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 8 3 -1</_>
          <_>4 5 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 10 2 -1</_>
          <_>0 5 5 1 2</_>
          <_>5 6 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 9 3 -1</_>
          <_>0 6 9 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 6 3 -1</_>
          <_>2 6 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 10 2 -1</_>
          <_>0 6 5 1 2</_>
          <_>5 7 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 4 3 -1</_>
          <_>2 7 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 6 2 -1</_>
          <_>0 7 3 1 2</_>
          <_>3 8 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 10 3 -1</_>
          <_>0 8 10 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 6 2 -1</_>
          <_>3 8 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 8 2 -1</_>
          <_>0 8 4 1 2</_>
          <_>4 9 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 10 2 -1</_>
          <_>0 9 10 1 2</_>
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
          <_>1 0 2 4 -1</_>
          <_>1 0 1 2 2</_>
          <_>2 2 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 9 2 -1</_>
          <_>4 0 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 8 2 -1</_>
          <_>1 1 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 8 6 -1</_>
          <_>1 3 8 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 8 10 -1</_>
          <_>1 5 8 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 9 2 -1</_>
          <_>1 1 9 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 4 2 -1</_>
          <_>1 1 2 1 2</_>
          <_>3 2 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 9 1 -1</_>
          <_>4 1 3 1 3</_>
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
          <_>1 1 5 6 -1</_>
          <_>1 4 5 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 7 9 -1</_>
          <_>1 4 7 3 3</_>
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
          <_>1 2 9 5 -1</_>
          <_>4 2 3 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 5 2 -1</_>
          <_>1 3 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 5 4 -1</_>
          <_>1 4 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 7 6 -1</_>
          <_>1 4 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 8 3 -1</_>
          <_>1 3 8 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 6 4 -1</_>
          <_>1 3 3 2 2</_>
          <_>4 5 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 8 2 -1</_>
          <_>1 3 4 1 2</_>
          <_>5 4 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 6 6 -1</_>
          <_>3 4 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 9 4 -1</_>
          <_>4 4 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 9 2 -1</_>
          <_>1 5 9 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 2 3 -1</_>
          <_>1 6 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 4 2 -1</_>
          <_>1 6 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 2 3 -1</_>
          <_>2 7 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 7 3 -1</_>
          <_>1 8 7 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 8 3 -1</_>
          <_>1 8 8 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 6 1 -1</_>
          <_>3 8 2 1 3</_>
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
          <_>1 8 6 1 -1</_>
          <_>4 8 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 6 1 -1</_>
          <_>4 0 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 6 10 -1</_>
          <_>4 0 2 10 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 6 10 -1</_>
          <_>2 0 3 5 2</_>
          <_>5 5 3 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 8 1 -1</_>
          <_>6 0 4 1 2</_>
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
          <_>2 0 8 4 -1</_>
          <_>6 0 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 6 8 -1</_>
          <_>2 4 6 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 6 4 -1</_>
          <_>4 1 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 6 6 -1</_>
          <_>4 1 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 4 7 -1</_>
          <_>4 1 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 4 3 -1</_>
          <_>2 2 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 8 2 -1</_>
          <_>6 1 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 8 3 -1</_>
          <_>6 1 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 4 4 -1</_>
          <_>4 2 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 6 4 -1</_>
          <_>4 2 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 4 8 -1</_>
          <_>2 2 2 4 2</_>
          <_>4 6 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 6 5 -1</_>
          <_>4 2 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 6 6 -1</_>
          <_>4 2 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 6 7 -1</_>
          <_>4 2 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 3 4 -1</_>
          <_>2 4 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 6 3 -1</_>
          <_>2 3 6 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 7 6 -1</_>
          <_>2 4 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 4 2 -1</_>
          <_>2 3 2 1 2</_>
          <_>4 4 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 6 2 -1</_>
          <_>2 3 3 1 2</_>
          <_>5 4 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 6 4 -1</_>
          <_>2 3 3 2 2</_>
          <_>5 5 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 6 6 -1</_>
          <_>2 5 6 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 7 6 -1</_>
          <_>2 5 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 3 4 -1</_>
          <_>3 4 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 4 4 -1</_>
          <_>2 6 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 6 2 -1</_>
          <_>2 5 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 7 6 -1</_>
          <_>2 6 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 3 4 -1</_>
          <_>3 6 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 4 4 -1</_>
          <_>2 8 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 6 2 -1</_>
          <_>5 7 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 5 3 -1</_>
          <_>2 8 5 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 8 8 2 -1</_>
          <_>2 8 4 1 2</_>
          <_>6 9 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 1 9 -1</_>
          <_>3 3 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 3 6 -1</_>
          <_>4 0 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 4 10 -1</_>
          <_>3 0 2 5 2</_>
          <_>5 5 2 5 2</_>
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
          <_>3 0 4 4 -1</_>
          <_>3 2 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 4 6 -1</_>
          <_>3 2 4 2 3</_>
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
          <_>3 0 4 10 -1</_>
          <_>3 5 4 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 3 4 -1</_>
          <_>4 1 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 2 7 -1</_>
          <_>4 1 1 7 2</_>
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
          <_>3 1 6 2 -1</_>
          <_>6 1 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 4 9 -1</_>
          <_>3 4 4 3 3</_>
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
          <_>3 2 3 2 -1</_>
          <_>4 2 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 2 5 -1</_>
          <_>4 2 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 4 6 -1</_>
          <_>5 2 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 4 4 -1</_>
          <_>3 4 4 2 2</_>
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
          <_>3 2 5 2 -1</_>
          <_>3 3 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 3 1 -1</_>
          <_>4 3 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 2 5 -1</_>
          <_>4 3 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 6 2 -1</_>
          <_>5 3 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 2 6 -1</_>
          <_>3 5 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 4 4 -1</_>
          <_>3 3 2 2 2</_>
          <_>5 5 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 2 6 -1</_>
          <_>3 6 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 4 6 -1</_>
          <_>3 5 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 5 2 -1</_>
          <_>3 4 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 3 1 -1</_>
          <_>4 4 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 3 3 -1</_>
          <_>4 4 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 2 4 -1</_>
          <_>4 4 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 2 -1</_>
          <_>5 4 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 3 6 -1</_>
          <_>3 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 6 4 -1</_>
          <_>6 4 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 2 -1</_>
          <_>3 5 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 6 -1</_>
          <_>3 6 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 6 1 -1</_>
          <_>6 5 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 5 4 -1</_>
          <_>3 7 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 3 2 -1</_>
          <_>4 6 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 4 2 -1</_>
          <_>3 7 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 7 4 3 -1</_>
          <_>3 8 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 7 6 3 -1</_>
          <_>3 8 6 1 3</_>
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
          <_>4 0 1 3 -1</_>
          <_>4 1 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 3 2 -1</_>
          <_>5 0 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 1 6 -1</_>
          <_>4 3 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 1 8 -1</_>
          <_>4 4 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 3 9 -1</_>
          <_>5 0 1 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 2 4 -1</_>
          <_>4 2 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 2 6 -1</_>
          <_>4 3 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 2 9 -1</_>
          <_>4 3 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 2 10 -1</_>
          <_>4 5 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 6 8 -1</_>
          <_>6 0 2 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 6 6 -1</_>
          <_>7 0 3 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 6 8 -1</_>
          <_>7 0 3 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 6 9 -1</_>
          <_>7 0 3 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 1 3 -1</_>
          <_>4 2 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 2 3 -1</_>
          <_>4 2 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 2 8 -1</_>
          <_>4 5 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 3 4 -1</_>
          <_>4 3 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 6 8 -1</_>
          <_>4 1 3 4 2</_>
          <_>7 5 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 1 6 -1</_>
          <_>4 5 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 3 3 -1</_>
          <_>5 2 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 4 8 -1</_>
          <_>4 2 2 4 2</_>
          <_>6 6 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 4 4 -1</_>
          <_>4 4 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 3 6 -1</_>
          <_>5 3 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 2 3 -1</_>
          <_>4 4 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 2 6 -1</_>
          <_>4 6 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 6 6 -1</_>
          <_>4 3 3 3 2</_>
          <_>7 6 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 3 3 -1</_>
          <_>5 4 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 2 6 -1</_>
          <_>4 6 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 2 6 -1</_>
          <_>4 7 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 6 3 -1</_>
          <_>7 4 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 3 2 -1</_>
          <_>4 8 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 6 2 -1</_>
          <_>4 7 3 1 2</_>
          <_>7 8 3 1 2</_>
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
          <_>4 8 6 2 -1</_>
          <_>4 8 3 1 2</_>
          <_>7 9 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 3 3 -1</_>
          <_>6 0 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 1 8 -1</_>
          <_>5 4 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 3 9 -1</_>
          <_>5 3 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 4 2 -1</_>
          <_>5 1 2 1 2</_>
          <_>7 2 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 3 9 -1</_>
          <_>5 4 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 3 8 -1</_>
          <_>5 5 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 2 8 -1</_>
          <_>5 2 1 4 2</_>
          <_>6 6 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 2 5 -1</_>
          <_>6 2 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 3 2 -1</_>
          <_>5 3 3 1 2</_>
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
          <_>5 3 2 6 -1</_>
          <_>5 6 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 1 4 -1</_>
          <_>5 6 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 1 6 -1</_>
          <_>5 7 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 2 4 -1</_>
          <_>6 4 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 4 1 -1</_>
          <_>7 4 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 3 5 -1</_>
          <_>6 5 1 5 3</_>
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
          <_>6 0 2 2 -1</_>
          <_>6 1 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 3 4 -1</_>
          <_>6 2 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 3 1 -1</_>
          <_>7 1 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 1 4 -1</_>
          <_>6 3 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 2 7 -1</_>
          <_>7 1 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 3 1 6 -1</_>
          <_>6 6 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 3 6 -1</_>
          <_>6 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 5 2 4 -1</_>
          <_>6 7 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 3 1 -1</_>
          <_>8 0 1 1 3</_>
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
          <_>7 2 3 2 -1</_>
          <_>8 2 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 2 1 6 -1</_>
          <_>7 4 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 3 3 -1</_>
          <_>8 4 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 0 2 6 -1</_>
          <_>8 2 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 1 2 6 -1</_>
          <_>8 3 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 3 2 6 -1</_>
          <_>9 3 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 1 4 -1</_>
          <_>8 8 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 0 1 2 -1</_>
          <_>9 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
