<?xml version="1.0"?>
<opencv_storage>
  <!-- thermscout person cascade; trained by `thermscout cascade build-models` -->
  <cascade type_id="opencv-cascade-classifier">
    <stageType>BOOST</stageType>
    <featureType>HAAR</featureType>
    <height>20</height>
    <width>12</width>
    <stageParams>
      <boostType>GAB</boostType>
      <minHitRate>0.995000005</minHitRate>
      <maxFalseAlarm>0.5</maxFalseAlarm>
      <weightTrimRate>0.949999988</weightTrimRate>
      <maxDepth>1</maxDepth>
      <maxWeakCount>100</maxWeakCount>
    </stageParams>
    <featureParams>
      <maxCatCount>0</maxCatCount>
      <featSize>1</featSize>
      <mode>BASIC</mode>
    </featureParams>
    <stageNum>9</stageNum>
    <stages>
      <!-- stage 0 -->
      <_>
        <maxWeakCount>17</maxWeakCount>
        <stageThreshold>-1.63236892</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.221019581</internalNodes>
            <leafValues>-0.680950701 0.806468606</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 267 -0.0799317956</internalNodes>
            <leafValues>0.528703988 -0.319004089</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 330 -0.0405957811</internalNodes>
            <leafValues>0.713376641 -0.112092048</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 282 0.0696879402</internalNodes>
            <leafValues>-0.232655331 0.524727106</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 -0.0176453013</internalNodes>
            <leafValues>0.581571519 -0.131639495</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 62 0.0640837029</internalNodes>
            <leafValues>-0.157356173 0.727186084</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 213 -0.00740280421</internalNodes>
            <leafValues>0.45385471 -0.115304068</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 127 0.0818026811</internalNodes>
            <leafValues>-0.16294308 0.396351546</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 155 0.143119261</internalNodes>
            <leafValues>-0.109501489 0.514946282</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 -0.0297601968</internalNodes>
            <leafValues>0.447880268 -0.125357389</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 245 0.131722659</internalNodes>
            <leafValues>-0.116502121 0.511047602</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 286 -0.015822947</internalNodes>
            <leafValues>0.409416884 -0.0982640833</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 101 0.0449913405</internalNodes>
            <leafValues>-0.190026715 0.318358541</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 208 -0.0471693613</internalNodes>
            <leafValues>0.416664809 -0.1040034</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 104 0.0637492388</internalNodes>
            <leafValues>-0.113692485 0.513262093</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 68 -0.0569766052</internalNodes>
            <leafValues>0.744699836 -0.0526548401</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 132 0.00211425289</internalNodes>
            <leafValues>0.160525054 -0.343524367</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>30</maxWeakCount>
        <stageThreshold>-1.59845912</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.311035037</internalNodes>
            <leafValues>-0.570590317 0.727087319</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 267 -0.0905215964</internalNodes>
            <leafValues>0.493973732 -0.309805185</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 245 0.0981863737</internalNodes>
            <leafValues>-0.173601672 0.423998356</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 155 0.120920844</internalNodes>
            <leafValues>-0.133391857 0.418283999</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 330 -0.0589157455</internalNodes>
            <leafValues>0.773649156 -0.0836614594</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 59 0.297994822</internalNodes>
            <leafValues>-0.123712242 0.685306311</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 -0.019327987</internalNodes>
            <leafValues>0.4132002 -0.0911470503</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 -0.23990117</internalNodes>
            <leafValues>-0.443386793 0.111048825</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 -0.00660711341</internalNodes>
            <leafValues>-0.384751111 0.098278679</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 287 -0.0110993795</internalNodes>
            <leafValues>0.295570195 -0.113380037</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 284 0.0341136232</internalNodes>
            <leafValues>-0.161960363 0.309860319</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 393 -0.0322958939</internalNodes>
            <leafValues>0.270554781 -0.17951484</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 430 -0.0498955995</internalNodes>
            <leafValues>-0.662685335 0.0670362711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 163 -0.0497214831</internalNodes>
            <leafValues>0.432698876 -0.091697298</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 304 0.0390547626</internalNodes>
            <leafValues>-0.0570429787 0.5279423</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 324 -0.00874942355</internalNodes>
            <leafValues>0.298432916 -0.148736998</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 105 -0.0630877092</internalNodes>
            <leafValues>0.466361821 -0.074037075</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 157 0.0163178388</internalNodes>
            <leafValues>-0.151432499 0.300986439</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 -0.0494531728</internalNodes>
            <leafValues>0.325869918 -0.106305428</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 220 -0.0228990261</internalNodes>
            <leafValues>0.288637549 -0.103976786</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 270 -0.00769835198</internalNodes>
            <leafValues>0.219287455 -0.204027787</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 372 0.00686868001</internalNodes>
            <leafValues>-0.063502118 0.393679798</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 -0.0750913769</internalNodes>
            <leafValues>0.32625562 -0.0905709714</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 0.0269008484</internalNodes>
            <leafValues>-0.121368594 0.244199023</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 136 -0.0079637561</internalNodes>
            <leafValues>-0.533604681 0.0633101538</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 294 0.0685475394</internalNodes>
            <leafValues>-0.101450123 0.31889385</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 134 0.031570863</internalNodes>
            <leafValues>0.0907744616 -0.318003625</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 0.0458126068</internalNodes>
            <leafValues>-0.138418302 0.235658735</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 -0.0531604625</internalNodes>
            <leafValues>0.280781239 -0.127523273</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.311035037</internalNodes>
            <leafValues>0.0928433165 -0.188717425</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>45</maxWeakCount>
        <stageThreshold>-1.47400439</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.370540261</internalNodes>
            <leafValues>-0.490448117 0.708583653</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 267 -0.0775862336</internalNodes>
            <leafValues>0.384910315 -0.329162538</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 0.141917333</internalNodes>
            <leafValues>-0.111765712 0.67433852</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 195 0.289885879</internalNodes>
            <leafValues>-0.0797332972 0.663455606</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 215 0.0243080277</internalNodes>
            <leafValues>-0.132925108 0.459935755</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 394 -0.0495614558</internalNodes>
            <leafValues>0.392524064 -0.103600793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 155 -0.0978124589</internalNodes>
            <leafValues>0.425738722 -0.100548267</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 58 0.0919997171</internalNodes>
            <leafValues>-0.190754727 0.349559158</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 158 -0.0443752743</internalNodes>
            <leafValues>0.50683403 -0.0793069303</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 250 0.0316422619</internalNodes>
            <leafValues>-0.120233253 0.397288352</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 289 -0.0156726819</internalNodes>
            <leafValues>0.351041555 -0.132138312</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 92 -0.0740928277</internalNodes>
            <leafValues>0.415667206 -0.0766169727</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 338 0.0226350129</internalNodes>
            <leafValues>-0.0758120567 0.374940276</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 254 0.00411171978</internalNodes>
            <leafValues>-0.164366528 0.230365261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 356 0.0346937254</internalNodes>
            <leafValues>-0.12047831 0.256529719</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 261 -0.0740059987</internalNodes>
            <leafValues>0.425948232 -0.0590776876</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 370 -0.0198880788</internalNodes>
            <leafValues>0.239280641 -0.234280705</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 0.00935491268</internalNodes>
            <leafValues>0.0984824225 -0.350181907</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 430 -0.0353790708</internalNodes>
            <leafValues>-0.455435365 0.0644900203</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 205 -0.144781515</internalNodes>
            <leafValues>0.400535762 -0.0698210821</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 219 -0.0250027403</internalNodes>
            <leafValues>0.255095333 -0.110432878</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 279 -0.00177528022</internalNodes>
            <leafValues>0.176091567 -0.171209618</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 331 0.0537202805</internalNodes>
            <leafValues>-0.0678091124 0.375607073</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 -0.00965873618</internalNodes>
            <leafValues>-0.378608674 0.0722841993</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 -0.01170325</internalNodes>
            <leafValues>-0.364440918 0.0770442337</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 -0.0197364409</internalNodes>
            <leafValues>-0.334839076 0.0723634586</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 281 0.0133884382</internalNodes>
            <leafValues>0.0558799841 -0.409460694</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 337 -0.0463433936</internalNodes>
            <leafValues>0.272295028 -0.104125045</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 333 0.0123859346</internalNodes>
            <leafValues>-0.103059709 0.231107414</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 0.0498008355</internalNodes>
            <leafValues>-0.0884621367 0.295782626</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 112 -0.0245942697</internalNodes>
            <leafValues>0.319788575 -0.0559843034</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 -0.0118923578</internalNodes>
            <leafValues>-0.290899903 0.0854446366</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 348 0.00370047055</internalNodes>
            <leafValues>0.0600117818 -0.367794365</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 419 -0.00650418317</internalNodes>
            <leafValues>-0.308820695 0.0711450726</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 -0.595044136</internalNodes>
            <leafValues>-0.811131001 0.0249063186</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 272 -0.00331491535</internalNodes>
            <leafValues>0.239221781 -0.101359501</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 358 -0.0246935934</internalNodes>
            <leafValues>0.215585664 -0.141430154</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.370540261</internalNodes>
            <leafValues>0.073794812 -0.184466749</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 202 0.0121390894</internalNodes>
            <leafValues>-0.128206894 0.268176705</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.370540261</internalNodes>
            <leafValues>0.0527478829 -0.131321251</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 426 0.00569921359</internalNodes>
            <leafValues>0.0399885587 -0.54115653</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 424 0.0085716825</internalNodes>
            <leafValues>0.0188580882 -0.878635645</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 378 0.0106915524</internalNodes>
            <leafValues>0.0530679375 -0.353767693</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 319 0.0023464195</internalNodes>
            <leafValues>-0.070918344 0.27769509</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 181 -0.102848351</internalNodes>
            <leafValues>0.254975498 -0.0693045482</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>58</maxWeakCount>
        <stageThreshold>-1.48950863</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.479119241</internalNodes>
            <leafValues>-0.35174194 0.750549018</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 182 0.228892341</internalNodes>
            <leafValues>-0.277028412 0.441901058</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 278 -0.0161884893</internalNodes>
            <leafValues>0.339982837 -0.203037083</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.631093323</internalNodes>
            <leafValues>-0.0744283497 0.55666256</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 207 -0.0449531525</internalNodes>
            <leafValues>0.381368816 -0.0799243078</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 366 -0.0442793891</internalNodes>
            <leafValues>0.311193705 -0.195743024</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 364 0.00492842216</internalNodes>
            <leafValues>-0.0796874091 0.34766975</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 108 0.0627578422</internalNodes>
            <leafValues>-0.196386084 0.272768259</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 199 -0.0568365082</internalNodes>
            <leafValues>0.33972463 -0.0814913288</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 178 -0.0129108792</internalNodes>
            <leafValues>-0.415466577 0.0749264583</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 285 0.0114744529</internalNodes>
            <leafValues>-0.161854893 0.23584418</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 165 -0.0334086195</internalNodes>
            <leafValues>0.406252831 -0.0567596182</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 -0.13836807</internalNodes>
            <leafValues>0.332144588 -0.0694006979</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 188 0.0658251047</internalNodes>
            <leafValues>-0.132610947 0.245884076</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 154 0.0517704226</internalNodes>
            <leafValues>-0.106411874 0.221315831</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 434 0.0210931432</internalNodes>
            <leafValues>0.0742943063 -0.365747184</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 196 0.0154503183</internalNodes>
            <leafValues>-0.096995078 0.318039477</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.0162476953</internalNodes>
            <leafValues>0.0699672475 -0.435725302</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 -0.0204630885</internalNodes>
            <leafValues>-0.418720126 0.0561868884</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 235 -0.00826311763</internalNodes>
            <leafValues>-0.554437935 0.0383840278</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 432 0.00692172255</internalNodes>
            <leafValues>0.0786918998 -0.273828864</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.479119241</internalNodes>
            <leafValues>0.0326715745 -0.138262913</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 43 -0.0270255134</internalNodes>
            <leafValues>-0.628332794 0.0316158794</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 316 -0.00555333775</internalNodes>
            <leafValues>-0.49312228 0.0371517055</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 0.0945507884</internalNodes>
            <leafValues>0.0312683731 -0.541557133</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 0.0803329349</internalNodes>
            <leafValues>-0.0909290761 0.246933922</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 252 0.0174983367</internalNodes>
            <leafValues>-0.0952827036 0.30613929</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 159 -0.0555707142</internalNodes>
            <leafValues>0.406439543 -0.03872554</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 -0.0535508245</internalNodes>
            <leafValues>0.225016594 -0.0923779309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 0.0350221246</internalNodes>
            <leafValues>-0.111139432 0.238394156</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.0122741563</internalNodes>
            <leafValues>0.247326553 -0.0857688189</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.0039906078</internalNodes>
            <leafValues>-0.505244017 0.036151316</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 138 0.0749343112</internalNodes>
            <leafValues>-0.0673100948 0.250651658</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 396 0.0226830728</internalNodes>
            <leafValues>-0.0797428712 0.216749772</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 407 0.00550720701</internalNodes>
            <leafValues>-0.0474048853 0.302066535</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 312 -0.0117410431</internalNodes>
            <leafValues>0.122932263 -0.153946608</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 110 -0.300147772</internalNodes>
            <leafValues>0.512640238 -0.0301348735</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 0.224308476</internalNodes>
            <leafValues>-0.182005763 0.146938398</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 264 0.00209118729</internalNodes>
            <leafValues>-0.0770564005 0.240404129</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 264 -0.00320487004</internalNodes>
            <leafValues>0.325114459 -0.0559136495</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 316 0.00458514597</internalNodes>
            <leafValues>0.0493751839 -0.413219571</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 321 -0.0378569774</internalNodes>
            <leafValues>0.534068286 -0.0364679284</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 146 -0.0460235886</internalNodes>
            <leafValues>0.253873616 -0.0492339507</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 427 0.00249835523</internalNodes>
            <leafValues>0.0334205776 -0.451469332</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 354 0.00495549105</internalNodes>
            <leafValues>-0.0718976483 0.187949359</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 339 -0.0040226453</internalNodes>
            <leafValues>0.141517699 -0.150135636</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 371 0.00729170255</internalNodes>
            <leafValues>-0.0551061146 0.287362158</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 263 0.149552494</internalNodes>
            <leafValues>-0.0488929451 0.28276518</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 436 -0.0277228132</internalNodes>
            <leafValues>-0.532309473 0.0279220864</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 142 0.00650820462</internalNodes>
            <leafValues>0.0164055061 -0.781802475</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 376 -0.0100159012</internalNodes>
            <leafValues>-0.426678956 0.0286625866</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 139 -0.00235823332</internalNodes>
            <leafValues>0.133966714 -0.101967163</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 -0.00445748586</internalNodes>
            <leafValues>-0.534647584 0.0262797028</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 151 0.0500264615</internalNodes>
            <leafValues>-0.117825836 0.126053974</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 213 -0.0067079193</internalNodes>
            <leafValues>0.175903931 -0.0554954149</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 236 0.0019399923</internalNodes>
            <leafValues>-0.160439804 0.110182054</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 288 0.0184786189</internalNodes>
            <leafValues>-0.0604611672 0.163064405</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 227 0.00302694575</internalNodes>
            <leafValues>-0.0950702354 0.169012144</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>72</maxWeakCount>
        <stageThreshold>-1.39892614</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 48 0.380106747</internalNodes>
            <leafValues>-0.466876805 0.484203339</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 182 0.186083227</internalNodes>
            <leafValues>-0.352305651 0.327081263</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 284 0.0572255887</internalNodes>
            <leafValues>-0.146205872 0.345628858</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 128 -0.0560589135</internalNodes>
            <leafValues>0.21292457 -0.271517396</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 217 0.124614537</internalNodes>
            <leafValues>-0.0582752675 0.501255691</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 62 0.0757496357</internalNodes>
            <leafValues>-0.115891874 0.49462086</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 340 0.0197355226</internalNodes>
            <leafValues>-0.103922345 0.25281477</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 420 -0.00480321888</internalNodes>
            <leafValues>-0.381938905 0.0876769423</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.0128417173</internalNodes>
            <leafValues>0.0844699517 -0.350782961</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 0.0106679071</internalNodes>
            <leafValues>0.0723444 -0.333641052</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 -0.315788299</internalNodes>
            <leafValues>-0.574422061 0.0401268005</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 -0.0128830913</internalNodes>
            <leafValues>-0.340287477 0.0727354437</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 190 0.0383918472</internalNodes>
            <leafValues>-0.0691598356 0.392813385</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 102 -0.0855989233</internalNodes>
            <leafValues>0.397381455 -0.0435068421</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 293 0.0292000938</internalNodes>
            <leafValues>-0.106577501 0.231161177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 61 0.0166756324</internalNodes>
            <leafValues>-0.17879428 0.163442969</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 0.0102593806</internalNodes>
            <leafValues>0.073050797 -0.305377364</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 201 0.00236635283</internalNodes>
            <leafValues>-0.109601818 0.237883657</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 363 0.0242155027</internalNodes>
            <leafValues>-0.0751657039 0.30104813</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 307 0.0328556858</internalNodes>
            <leafValues>-0.0451684147 0.335952371</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 297 -0.0186733343</internalNodes>
            <leafValues>0.238691285 -0.0716577396</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 210 -0.0324047618</internalNodes>
            <leafValues>0.268632561 -0.0623492934</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 387 -0.0169278029</internalNodes>
            <leafValues>0.208441302 -0.135715455</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 296 -0.0181122944</internalNodes>
            <leafValues>0.248647898 -0.0639523044</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 418 0.00352060935</internalNodes>
            <leafValues>0.0559243858 -0.365666598</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 160 -0.1337412</internalNodes>
            <leafValues>0.639228344 -0.0265082046</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 0.0164570268</internalNodes>
            <leafValues>-0.0605023131 0.213091955</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 0.00422548875</internalNodes>
            <leafValues>0.0786105245 -0.219692767</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 -0.00608844636</internalNodes>
            <leafValues>-0.471383929 0.0302981287</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 178 -0.00913736504</internalNodes>
            <leafValues>-0.282600671 0.0528079085</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 347 -0.00109551242</internalNodes>
            <leafValues>0.158311456 -0.096252203</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 344 0.00163310824</internalNodes>
            <leafValues>-0.0587642193 0.217518598</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 46 -0.0905590057</internalNodes>
            <leafValues>0.208316848 -0.104714438</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 -0.0376399085</internalNodes>
            <leafValues>0.227060065 -0.0613995306</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 283 0.01075227</internalNodes>
            <leafValues>0.0259505045 -0.543996155</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 191 -0.00650695944</internalNodes>
            <leafValues>0.202092677 -0.07012894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 -0.0464601889</internalNodes>
            <leafValues>-0.75255549 0.0214069244</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 328 -0.285743266</internalNodes>
            <leafValues>-0.343587995 0.0383577049</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 315 0.00781777035</internalNodes>
            <leafValues>0.0608038306 -0.244297221</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 346 0.0168702528</internalNodes>
            <leafValues>-0.0893445611 0.205979288</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 266 -0.0888148472</internalNodes>
            <leafValues>0.284270495 -0.0526451282</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 287 0.0116630299</internalNodes>
            <leafValues>-0.089393504 0.189302787</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 391 -0.00950636715</internalNodes>
            <leafValues>-0.466637731 0.0317519829</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 90 0.052592922</internalNodes>
            <leafValues>-0.0526298806 0.238263085</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 -0.118100494</internalNodes>
            <leafValues>0.294661552 -0.0436793268</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 0.00741359824</internalNodes>
            <leafValues>0.0332359448 -0.467579573</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 385 -0.0120306797</internalNodes>
            <leafValues>-0.630580485 0.0193480328</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 -0.0423544981</internalNodes>
            <leafValues>0.359295934 -0.0306910928</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 295 0.00443753181</internalNodes>
            <leafValues>-0.149102181 0.1184076</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 424 -0.00711870193</internalNodes>
            <leafValues>-0.719315767 0.0191306584</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 373 0.00935447402</internalNodes>
            <leafValues>-0.0487962663 0.203998387</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 411 -0.00699230423</internalNodes>
            <leafValues>0.155555934 -0.107042834</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 329 -0.00327439979</internalNodes>
            <leafValues>0.118120469 -0.144977465</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 362 -0.0686949193</internalNodes>
            <leafValues>0.285283059 -0.0582376346</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 238 0.0716952756</internalNodes>
            <leafValues>-0.0214966908 0.445365429</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 -0.613249898</internalNodes>
            <leafValues>-0.744219184 0.0171002392</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 65 0.0192909129</internalNodes>
            <leafValues>0.0194340572 -0.513094008</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 412 -0.0281306431</internalNodes>
            <leafValues>-0.592981517 0.0155180609</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 0.0231325347</internalNodes>
            <leafValues>0.0316026062 -0.348651201</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 81 0.0205906201</internalNodes>
            <leafValues>-0.151307583 0.130810097</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 152 -0.00645559281</internalNodes>
            <leafValues>0.208258793 -0.0503401272</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 413 -0.00865731761</internalNodes>
            <leafValues>-0.370054573 0.0297324117</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 430 -0.0908107832</internalNodes>
            <leafValues>-0.824080527 0.0121676167</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 350 -0.000603279623</internalNodes>
            <leafValues>0.130745158 -0.082260929</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 404 -0.00257731252</internalNodes>
            <leafValues>-0.251457781 0.0531156994</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 -0.00446002837</internalNodes>
            <leafValues>-0.383222491 0.0292100944</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 301 0.0376499929</internalNodes>
            <leafValues>-0.0439674184 0.204092681</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 109 0.02906847</internalNodes>
            <leafValues>-0.025311362 0.378796548</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 0.358391166</internalNodes>
            <leafValues>0.0204938967 -0.553213716</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 0.0205413029</internalNodes>
            <leafValues>0.0312099997 -0.341264039</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 57 0.157324329</internalNodes>
            <leafValues>0.0145172942 -0.511888981</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 0.089478299</internalNodes>
            <leafValues>-0.0660788119 0.198883608</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>96</maxWeakCount>
        <stageThreshold>-1.36486709</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 48 0.487927347</internalNodes>
            <leafValues>-0.369716138 0.580182254</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 211 -0.170932606</internalNodes>
            <leafValues>0.381833553 -0.239667282</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 250 0.0363498367</internalNodes>
            <leafValues>-0.153158531 0.427683383</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 195 0.330614954</internalNodes>
            <leafValues>-0.0606620274 0.522739112</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 0.875477374</internalNodes>
            <leafValues>-0.0601434074 0.856331766</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 265 0.141928479</internalNodes>
            <leafValues>-0.0272378623 0.598106325</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 396 0.0319142938</internalNodes>
            <leafValues>-0.089005731 0.283724129</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 -0.00707086874</internalNodes>
            <leafValues>-0.29043296 0.102790192</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 0.00678923912</internalNodes>
            <leafValues>0.0856194869 -0.298086941</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 41 -0.0123468852</internalNodes>
            <leafValues>-0.318509698 0.0756703392</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 72 -0.0191708226</internalNodes>
            <leafValues>-0.293362856 0.0784244016</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 278 -0.0241583083</internalNodes>
            <leafValues>0.248522118 -0.108716637</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.0239638481</internalNodes>
            <leafValues>0.263138235 -0.0618245751</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 403 0.00401296373</internalNodes>
            <leafValues>0.0861285478 -0.262028337</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 299 0.129107431</internalNodes>
            <leafValues>-0.0469306409 0.347585946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 190 0.0667352378</internalNodes>
            <leafValues>-0.0321907811 0.597920895</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 200 0.0442489386</internalNodes>
            <leafValues>-0.0729387254 0.247903109</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 187 -0.0747177824</internalNodes>
            <leafValues>0.235306814 -0.0727076903</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 437 -0.00804440584</internalNodes>
            <leafValues>-0.216896176 0.0916143507</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 430 -0.0454759039</internalNodes>
            <leafValues>-0.457864463 0.0392289087</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 235 0.00977494475</internalNodes>
            <leafValues>0.0334995016 -0.50643146</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0.00698525039</internalNodes>
            <leafValues>-0.152270079 0.141683847</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 167 -0.0124100866</internalNodes>
            <leafValues>0.211247057 -0.0641297251</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 249 0.00522287097</internalNodes>
            <leafValues>-0.125335887 0.152964145</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 -0.0470500067</internalNodes>
            <leafValues>-0.587766349 0.0282524787</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 198 -0.101713471</internalNodes>
            <leafValues>0.414054364 -0.0304809231</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 382 -0.00800128374</internalNodes>
            <leafValues>-0.420079947 0.0357917659</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 353 0.0597363524</internalNodes>
            <leafValues>-0.0486968122 0.278048187</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 131 -0.0222628862</internalNodes>
            <leafValues>-0.600365102 0.0248738807</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 320 -0.0134117603</internalNodes>
            <leafValues>0.178406581 -0.0859343186</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 287 -0.013403588</internalNodes>
            <leafValues>0.183538765 -0.0714888722</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 195 -0.260673791</internalNodes>
            <leafValues>0.399497896 -0.0320920497</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 49 0.180878282</internalNodes>
            <leafValues>-0.186635017 0.112137027</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 0.487927347</internalNodes>
            <leafValues>0.0498937741 -0.122789271</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 372 0.00497547071</internalNodes>
            <leafValues>-0.0409657136 0.211096421</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 410 -0.0127664087</internalNodes>
            <leafValues>-0.621059299 0.0244370308</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 257 0.0952761844</internalNodes>
            <leafValues>-0.13394773 0.11810603</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 95 0.0782079101</internalNodes>
            <leafValues>-0.106214061 0.17302157</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 0.0489343256</internalNodes>
            <leafValues>-0.0652281791 0.180012017</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 226 -0.0158676691</internalNodes>
            <leafValues>0.238443375 -0.054035224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 415 0.0113516524</internalNodes>
            <leafValues>0.0206155647 -0.643101156</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 -0.115735151</internalNodes>
            <leafValues>0.248793855 -0.0344562344</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 -0.00139188324</internalNodes>
            <leafValues>0.161636591 -0.093743965</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 3 -0.006326403</internalNodes>
            <leafValues>-0.249934703 0.0510487035</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 342 -0.00999789033</internalNodes>
            <leafValues>0.204099059 -0.0648019537</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 343 0.0126421209</internalNodes>
            <leafValues>-0.0721077323 0.15119946</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 427 -0.0019790309</internalNodes>
            <leafValues>-0.335741252 0.0410383567</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 318 -0.0736767426</internalNodes>
            <leafValues>0.192060187 -0.0993340015</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 388 0.0290552117</internalNodes>
            <leafValues>-0.0343153998 0.30380103</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 0.00610752171</internalNodes>
            <leafValues>0.0343010202 -0.361954093</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 243 0.66174525</internalNodes>
            <leafValues>0.023585638 -0.342502028</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 314 0.0104718292</internalNodes>
            <leafValues>0.0181289744 -0.610863924</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 212 -0.00176857109</internalNodes>
            <leafValues>0.176698416 -0.0581431873</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 212 0.00110239792</internalNodes>
            <leafValues>-0.0711999983 0.15507251</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 145 -0.0064760833</internalNodes>
            <leafValues>-0.67490232 0.0169499069</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 130 -0.00430625957</internalNodes>
            <leafValues>-0.57597369 0.01586527</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 316 -0.0101077929</internalNodes>
            <leafValues>-0.619815826 0.015540191</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 280 -0.0011590895</internalNodes>
            <leafValues>0.162442997 -0.0670539066</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 136 -0.00358954095</internalNodes>
            <leafValues>-0.238227502 0.0542757697</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 94 0.021007143</internalNodes>
            <leafValues>0.0270977188 -0.366615504</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 91 -0.438917726</internalNodes>
            <leafValues>-0.754226983 0.0115293711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 162 -0.10153354</internalNodes>
            <leafValues>0.540904701 -0.0169901997</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 35 -0.0443769805</internalNodes>
            <leafValues>0.173811138 -0.0590909533</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.0184505582</internalNodes>
            <leafValues>0.122002237 -0.105578244</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 210 -0.0330713913</internalNodes>
            <leafValues>0.190198466 -0.045670189</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 308 -0.00814203825</internalNodes>
            <leafValues>0.249207631 -0.0333363749</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 290 0.129155129</internalNodes>
            <leafValues>-0.0127208903 0.592470288</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 397 -0.0025105949</internalNodes>
            <leafValues>0.163957357 -0.0790809765</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 284 0.0992991552</internalNodes>
            <leafValues>-0.0379200615 0.235729486</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 360 -0.0576902255</internalNodes>
            <leafValues>0.177774519 -0.064111352</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 233 0.00138701941</internalNodes>
            <leafValues>-0.0805572271 0.1530938</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 0.0401981771</internalNodes>
            <leafValues>-0.056745559 0.152415395</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 -0.00761111965</internalNodes>
            <leafValues>-0.285824537 0.0365134403</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 107 -0.082782574</internalNodes>
            <leafValues>0.227615461 -0.0351687446</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 0.00974743254</internalNodes>
            <leafValues>0.0497544594 -0.202952385</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 146 0.0470425747</internalNodes>
            <leafValues>-0.0949057713 0.134859711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 0.487927347</internalNodes>
            <leafValues>0.0313975215 -0.0831066594</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 123 -0.0688911974</internalNodes>
            <leafValues>0.318803877 -0.0245017204</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 166 0.0170229133</internalNodes>
            <leafValues>-0.0395992249 0.204184592</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 242 -0.088558346</internalNodes>
            <leafValues>0.599368334 -0.0127329901</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 388 -0.0410567857</internalNodes>
            <leafValues>0.17722781 -0.0627259687</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 327 -0.0485015102</internalNodes>
            <leafValues>0.156334326 -0.0937261209</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 351 -0.0589368418</internalNodes>
            <leafValues>-0.378979117 0.0225868374</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 -0.255086929</internalNodes>
            <leafValues>-0.233767092 0.0484940037</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 418 0.0102145672</internalNodes>
            <leafValues>0.0187295768 -0.531065524</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 223 -0.0162033904</internalNodes>
            <leafValues>0.187113136 -0.0355349593</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 246 -0.0244797263</internalNodes>
            <leafValues>-0.161206082 0.070825249</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 203 0.0665680543</internalNodes>
            <leafValues>0.0101796016 -0.720281184</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 431 -0.0146918241</internalNodes>
            <leafValues>-0.455111504 0.0185499005</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 352 -0.0110180443</internalNodes>
            <leafValues>0.121658966 -0.0839968398</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 255 -0.0357450172</internalNodes>
            <leafValues>0.176374912 -0.0362808295</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 216 -0.0271242447</internalNodes>
            <leafValues>0.119746268 -0.0697535276</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 368 -0.00230506458</internalNodes>
            <leafValues>0.150778472 -0.0544927567</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 336 0.00756735448</internalNodes>
            <leafValues>-0.0609940104 0.122000434</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 54 0.00655948231</internalNodes>
            <leafValues>0.0106690535 -0.816475332</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 133 -0.000677488162</internalNodes>
            <leafValues>0.113329962 -0.0632015094</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 6 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.39756322</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.398714513</internalNodes>
            <leafValues>-0.387376994 0.444599897</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 140 0.141497687</internalNodes>
            <leafValues>-0.265849262 0.262469649</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 0.810222208</internalNodes>
            <leafValues>-0.0890929028 0.638176858</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 0.335596502</internalNodes>
            <leafValues>-0.0897907019 0.321755141</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 149 -0.244546264</internalNodes>
            <leafValues>0.50733304 -0.0544729494</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 124 -0.0695021451</internalNodes>
            <leafValues>0.140052587 -0.183582708</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 -0.0188330151</internalNodes>
            <leafValues>0.275607169 -0.0629348084</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 214 0.0167209059</internalNodes>
            <leafValues>-0.0544104055 0.276686996</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 361 -0.0708492771</internalNodes>
            <leafValues>0.193256781 -0.153908804</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 0.0136263557</internalNodes>
            <leafValues>0.0612909943 -0.373846918</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 286 -0.0105827609</internalNodes>
            <leafValues>0.270953536 -0.0547748953</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 245 0.158453003</internalNodes>
            <leafValues>-0.0759312883 0.293581098</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0.0129750008</internalNodes>
            <leafValues>-0.132657319 0.220668092</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 292 0.0888575613</internalNodes>
            <leafValues>-0.0463548116 0.341581523</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 196 0.0202423893</internalNodes>
            <leafValues>-0.068810463 0.29547599</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 372 0.00780663546</internalNodes>
            <leafValues>-0.038974259 0.310321331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 -0.0123965992</internalNodes>
            <leafValues>-0.274191797 0.0647825301</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 298 -0.00389455189</internalNodes>
            <leafValues>0.12968576 -0.0986358374</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 428 -0.00730179949</internalNodes>
            <leafValues>-0.335809827 0.0424039029</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 428 0.00403821096</internalNodes>
            <leafValues>0.077281788 -0.271803975</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 76 0.0282619093</internalNodes>
            <leafValues>0.0449240282 -0.346289992</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 177 -0.0231987275</internalNodes>
            <leafValues>0.180173472 -0.085265778</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 0.00921300426</internalNodes>
            <leafValues>0.0466074347 -0.329051793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 -0.108918779</internalNodes>
            <leafValues>0.239287332 -0.0460875258</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 126 -0.0264153071</internalNodes>
            <leafValues>0.204017028 -0.0544673838</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 0.0126370732</internalNodes>
            <leafValues>0.0585139357 -0.229912564</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 -0.0210519079</internalNodes>
            <leafValues>-0.324836791 0.0343736447</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 137 0.045375213</internalNodes>
            <leafValues>-0.0436040871 0.298359245</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.0155800264</internalNodes>
            <leafValues>0.152546912 -0.0471579209</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 0.00154582178</internalNodes>
            <leafValues>-0.110613838 0.151572123</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 359 0.018051777</internalNodes>
            <leafValues>-0.0449492037 0.188645795</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 289 0.0288383346</internalNodes>
            <leafValues>-0.0668744296 0.195695341</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 423 -0.00798037555</internalNodes>
            <leafValues>-0.548384011 0.0233566463</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.00349698542</internalNodes>
            <leafValues>-0.392415017 0.0277724415</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 125 -0.0280335657</internalNodes>
            <leafValues>-0.534256518 0.016145952</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.0150996409</internalNodes>
            <leafValues>-0.103280276 0.100672252</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 193 -0.0454297289</internalNodes>
            <leafValues>0.183675766 -0.0442482717</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 425 0.0102012679</internalNodes>
            <leafValues>0.0170118846 -0.623805881</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 425 -0.00694572879</internalNodes>
            <leafValues>-0.494661927 0.0189316068</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 -0.385123104</internalNodes>
            <leafValues>-0.539357364 0.0170679372</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 229 -0.00393939577</internalNodes>
            <leafValues>0.121063136 -0.0586985834</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 -0.00368793891</internalNodes>
            <leafValues>0.114528209 -0.118348651</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 259 -0.0148986494</internalNodes>
            <leafValues>0.188562244 -0.0401660949</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.00908227451</internalNodes>
            <leafValues>0.0186895318 -0.575851202</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 97 0.025082754</internalNodes>
            <leafValues>0.0103106238 -0.754935324</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 174 -0.0339169353</internalNodes>
            <leafValues>-0.892570317 0.00835920405</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 305 0.134681895</internalNodes>
            <leafValues>-0.0340532698 0.251292169</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 171 -0.0076876767</internalNodes>
            <leafValues>0.115058981 -0.0717456862</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 258 -0.508291423</internalNodes>
            <leafValues>-0.653344452 0.0145361256</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 105 0.0520192496</internalNodes>
            <leafValues>-0.131655917 0.10419099</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.398714513</internalNodes>
            <leafValues>0.0583547764 -0.0956232995</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 297 -0.0490399748</internalNodes>
            <leafValues>0.32068339 -0.0248093251</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 139 -0.00134729769</internalNodes>
            <leafValues>0.105172262 -0.0951900855</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.0059832735</internalNodes>
            <leafValues>-0.203959301 0.0483147576</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 121 9.8191158e-05</internalNodes>
            <leafValues>-0.0759387836 0.0996558219</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 377 -0.00649817055</internalNodes>
            <leafValues>-0.412864327 0.0221060477</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 69 -0.0518720113</internalNodes>
            <leafValues>-0.79928112 0.00940534752</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 394 -0.0484319218</internalNodes>
            <leafValues>0.143060029 -0.0615119338</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 408 -0.0279242005</internalNodes>
            <leafValues>-0.388536781 0.0249523427</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 388 0.0494024865</internalNodes>
            <leafValues>-0.0202422608 0.385149688</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 422 -0.0142078018</internalNodes>
            <leafValues>-0.752298355 0.0124502331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 210 -0.0438331552</internalNodes>
            <leafValues>0.181749746 -0.0336045846</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 204 0.0550200865</internalNodes>
            <leafValues>-0.114010774 0.0843445584</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 201 0.0015975131</internalNodes>
            <leafValues>-0.0946850106 0.141221374</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 374 0.0102152461</internalNodes>
            <leafValues>-0.0302633066 0.271651655</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 41 0.0168341585</internalNodes>
            <leafValues>0.0404040217 -0.264334142</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 325 -0.0212019552</internalNodes>
            <leafValues>0.179760501 -0.0417239591</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 194 0.0087510962</internalNodes>
            <leafValues>-0.0773075223 0.163687378</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 140 0.148884773</internalNodes>
            <leafValues>0.0621143468 -0.0742338747</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 256 0.0525868423</internalNodes>
            <leafValues>-0.0390559249 0.232305974</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 222 -0.00589974225</internalNodes>
            <leafValues>0.210538432 -0.0301014837</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 345 -0.00274968124</internalNodes>
            <leafValues>0.107424773 -0.129906401</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 344 0.00223401235</internalNodes>
            <leafValues>-0.0371605791 0.169502571</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 300 -0.129981071</internalNodes>
            <leafValues>0.210647434 -0.0375393815</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 0.39349246</internalNodes>
            <leafValues>0.0112135308 -0.752038062</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 142 -0.00598624162</internalNodes>
            <leafValues>-0.567417264 0.0130771575</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.0544322692</internalNodes>
            <leafValues>-0.0644059107 0.162855372</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 82 -0.0348859839</internalNodes>
            <leafValues>0.136785999 -0.0580563508</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 66 -0.0251736343</internalNodes>
            <leafValues>-0.384682417 0.0210391711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 9 -0.148930833</internalNodes>
            <leafValues>-0.185182601 0.0486596264</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 206 -0.0115337642</internalNodes>
            <leafValues>0.154001877 -0.0532140359</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 231 0.00380674377</internalNodes>
            <leafValues>-0.0571427271 0.140693247</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 348 0.00811545178</internalNodes>
            <leafValues>0.0228934605 -0.380732715</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 367 0.0139915524</internalNodes>
            <leafValues>-0.0735536367 0.0997283161</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 401 0.00971651077</internalNodes>
            <leafValues>0.023183573 -0.367194414</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 88 0.0036836036</internalNodes>
            <leafValues>0.0512480363 -0.152244121</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 111 0.0242602695</internalNodes>
            <leafValues>0.0322046876 -0.25402689</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 45 0.0138583044</internalNodes>
            <leafValues>0.0137729729 -0.572050214</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 355 -0.263939977</internalNodes>
            <leafValues>-0.569893897 0.00909390394</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 251 -0.00482284045</internalNodes>
            <leafValues>0.0641366914 -0.180120513</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 335 0.0106058167</internalNodes>
            <leafValues>-0.0376500413 0.205345929</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 129 -0.0327291787</internalNodes>
            <leafValues>-0.508200347 0.0162083302</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 -0.0539137982</internalNodes>
            <leafValues>-0.166597337 0.0472935066</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.0260571949</internalNodes>
            <leafValues>-0.0194429997 0.395994008</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 52 0.119947784</internalNodes>
            <leafValues>0.0164620969 -0.333475113</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 369 -0.0415431373</internalNodes>
            <leafValues>-0.672893405 0.0100990813</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 322 -0.0889581218</internalNodes>
            <leafValues>0.164406598 -0.0643492788</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 317 -0.0809578747</internalNodes>
            <leafValues>-0.575332344 0.0159571469</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 357 -0.00958204828</internalNodes>
            <leafValues>-0.449485093 0.0122915385</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 404 0.00320790801</internalNodes>
            <leafValues>0.032737907 -0.232101202</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 7 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.33319831</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 31 0.540406525</internalNodes>
            <leafValues>-0.261312515 0.613152325</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 239 0.150857121</internalNodes>
            <leafValues>-0.221224263 0.330020308</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 273 -0.0159295574</internalNodes>
            <leafValues>0.203974292 -0.20509325</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.731613159</internalNodes>
            <leafValues>-0.0436126851 0.536053181</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 0.0659101531</internalNodes>
            <leafValues>-0.0857361704 0.28335169</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 387 -0.0183240809</internalNodes>
            <leafValues>0.190970853 -0.150528044</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 267 0.110245943</internalNodes>
            <leafValues>-0.0356594957 0.444618821</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 135 0.0108083338</internalNodes>
            <leafValues>-0.142898723 0.185418308</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 161 -0.00505361054</internalNodes>
            <leafValues>0.242736101 -0.0510285385</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 421 -0.0354621336</internalNodes>
            <leafValues>-0.285127848 0.0611357465</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 381 -0.00276843202</internalNodes>
            <leafValues>-0.238610178 0.067678377</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.13864848</internalNodes>
            <leafValues>-0.198498666 0.107148938</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 339 0.00294947345</internalNodes>
            <leafValues>-0.0550615042 0.188696876</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 99 0.0282807648</internalNodes>
            <leafValues>0.0473665297 -0.369571149</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 -0.00124089315</internalNodes>
            <leafValues>0.0863280222 -0.174755991</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 429 -0.0139153982</internalNodes>
            <leafValues>-0.337466449 0.0411679298</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.00470385421</internalNodes>
            <leafValues>0.054883685 -0.224460676</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 -0.0112107014</internalNodes>
            <leafValues>-0.299907476 0.0440393724</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 144 0.0206184983</internalNodes>
            <leafValues>-0.0676792711 0.230021253</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 168 -0.0536114052</internalNodes>
            <leafValues>0.163869947 -0.074544102</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 155 -0.0947560444</internalNodes>
            <leafValues>0.213632792 -0.0481740274</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 269 -0.0141426409</internalNodes>
            <leafValues>0.21537064 -0.0430206545</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 313 0.00269001652</internalNodes>
            <leafValues>-0.0977160558 0.146758661</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 0.0127145238</internalNodes>
            <leafValues>0.0598808974 -0.23811543</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 -0.0130101079</internalNodes>
            <leafValues>-0.345098406 0.0393754877</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 232 -0.01557671</internalNodes>
            <leafValues>0.21162121 -0.0469232276</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 323 0.0358148143</internalNodes>
            <leafValues>-0.135145843 0.0931916609</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 148 -0.0180713683</internalNodes>
            <leafValues>0.245371878 -0.0332425572</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 238 -0.0538982935</internalNodes>
            <leafValues>0.214514419 -0.0749620721</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.540406525</internalNodes>
            <leafValues>0.0187618863 -0.0672102869</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.00687776972</internalNodes>
            <leafValues>-0.23470296 0.045387309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 334 -0.124810189</internalNodes>
            <leafValues>0.351203769 -0.0223956015</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 -0.00785683095</internalNodes>
            <leafValues>0.138612553 -0.0874017179</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 19 -0.0535872541</internalNodes>
            <leafValues>-0.484720588 0.0181428343</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 247 -0.0228423923</internalNodes>
            <leafValues>-0.514900982 0.0149850054</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 435 0.0291738696</internalNodes>
            <leafValues>0.0381980725 -0.2584095</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 309 -0.0426552966</internalNodes>
            <leafValues>0.255134642 -0.0267095193</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 349 -0.00603862898</internalNodes>
            <leafValues>-0.256505579 0.0386308953</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 116 0.0570835434</internalNodes>
            <leafValues>-0.148071483 0.0973975658</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.540406525</internalNodes>
            <leafValues>0.0220769998 -0.0851150379</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 -0.00677071884</internalNodes>
            <leafValues>0.2429768 -0.0253046975</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 244 0.00970006268</internalNodes>
            <leafValues>-0.0954017341 0.126220286</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 406 0.0100767557</internalNodes>
            <leafValues>-0.0724884197 0.140676916</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 263 0.144470558</internalNodes>
            <leafValues>-0.0373991169 0.18178843</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 386 0.0137967672</internalNodes>
            <leafValues>0.0165894143 -0.543718398</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 399 0.00134126155</internalNodes>
            <leafValues>-0.0806730464 0.0940009505</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 64 0.0066021746</internalNodes>
            <leafValues>0.0247292742 -0.354338408</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 380 0.0249237381</internalNodes>
            <leafValues>-0.0168539174 0.407042384</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 0.0209633857</internalNodes>
            <leafValues>-0.0861912668 0.108988605</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 113 0.00315178046</internalNodes>
            <leafValues>-0.0715209767 0.101045586</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 311 -0.0191317238</internalNodes>
            <leafValues>0.157515585 -0.0681299716</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 170 -0.0276103336</internalNodes>
            <leafValues>0.176533133 -0.0405005328</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 176 0.00890590437</internalNodes>
            <leafValues>0.0289713386 -0.311174691</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 319 0.0024671806</internalNodes>
            <leafValues>-0.0467259698 0.201640844</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 321 -0.0108264694</internalNodes>
            <leafValues>0.138454854 -0.0592921227</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 187 -0.0910443887</internalNodes>
            <leafValues>0.161744043 -0.0466733798</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 402 0.00600307574</internalNodes>
            <leafValues>0.0113872448 -0.761961639</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 0.00703883264</internalNodes>
            <leafValues>-0.0858029798 0.13649331</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 147 0.0104639623</internalNodes>
            <leafValues>0.0210438557 -0.419972092</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 146 -0.0377443321</internalNodes>
            <leafValues>0.164590061 -0.0345772989</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.00413341355</internalNodes>
            <leafValues>-0.365700513 0.0214962009</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 51 0.0306904595</internalNodes>
            <leafValues>0.00854286645 -0.854071438</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 0.288986981</internalNodes>
            <leafValues>0.0314663872 -0.258534044</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 -0.0111600906</internalNodes>
            <leafValues>-0.158158451 0.0581009202</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 405 -0.00940862391</internalNodes>
            <leafValues>-0.528081417 0.0151180876</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 389 0.0232840851</internalNodes>
            <leafValues>-0.0562866144 0.10750585</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 253 0.698568165</internalNodes>
            <leafValues>0.0122940941 -0.645413399</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 86 0.270598799</internalNodes>
            <leafValues>0.0333285145 -0.22526744</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 281 -0.00842341408</internalNodes>
            <leafValues>-0.201816887 0.0448395424</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 143 -0.021542294</internalNodes>
            <leafValues>0.0990973264 -0.0447563492</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 368 -0.00245969975</internalNodes>
            <leafValues>0.131482765 -0.0490068868</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.540406525</internalNodes>
            <leafValues>0.010292884 -0.0389482901</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 140 -0.0138829108</internalNodes>
            <leafValues>-0.206568345 0.0474601649</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 218 0.0126756644</internalNodes>
            <leafValues>-0.0312383398 0.203957587</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 400 -0.0284158699</internalNodes>
            <leafValues>-0.459224612 0.0163454749</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 314 -0.00838549808</internalNodes>
            <leafValues>-0.490927219 0.0137963155</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 175 -0.00112070306</internalNodes>
            <leafValues>0.108342253 -0.0625676736</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 365 0.021635212</internalNodes>
            <leafValues>-0.0216769427 0.224541128</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.00692086108</internalNodes>
            <leafValues>0.0763294697 -0.130321681</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 277 0.00836064667</internalNodes>
            <leafValues>-0.0189279523 0.342546582</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 275 -0.0224918928</internalNodes>
            <leafValues>-0.622538984 0.0144121861</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 -0.0146321217</internalNodes>
            <leafValues>-0.149273023 0.0490062013</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 284 -0.0996461287</internalNodes>
            <leafValues>0.191599727 -0.0309947878</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 0.354409099</internalNodes>
            <leafValues>0.0156611931 -0.444052309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 417 -0.00886573363</internalNodes>
            <leafValues>-0.48046279 0.0135920588</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 0.00587487733</internalNodes>
            <leafValues>0.0172856897 -0.402836114</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 280 -0.00108878873</internalNodes>
            <leafValues>0.125286117 -0.0578873865</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 179 0.00355307385</internalNodes>
            <leafValues>0.0151403854 -0.432546377</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.540406525</internalNodes>
            <leafValues>0.00966600422 -0.0433412641</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 214 0.00443899352</internalNodes>
            <leafValues>-0.0573911816 0.0910061449</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 257 0.467867315</internalNodes>
            <leafValues>0.0119428644 -0.537222147</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 302 0.00399238849</internalNodes>
            <leafValues>-0.0266755819 0.167632341</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 271 -0.00811311509</internalNodes>
            <leafValues>-0.629074872 0.00996448752</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 375 0.0206418131</internalNodes>
            <leafValues>0.0108429883 -0.468823045</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 341 -0.00551234931</internalNodes>
            <leafValues>0.144510746 -0.0334836394</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 414 -0.0115619637</internalNodes>
            <leafValues>-0.470331728 0.0150642861</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 50 -0.000168805913</internalNodes>
            <leafValues>0.0985820293 -0.0619910546</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 345 -0.00678950269</internalNodes>
            <leafValues>0.115388244 -0.0841072649</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 114 -0.0841463506</internalNodes>
            <leafValues>0.167601228 -0.0442806371</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 305 0.0954736173</internalNodes>
            <leafValues>-0.0345060118 0.154331341</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 8 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.31882286</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 21 0.469067484</internalNodes>
            <leafValues>-0.35918355 0.396557629</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 0.899114609</internalNodes>
            <leafValues>-0.0768254027 0.755766392</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.573237836</internalNodes>
            <leafValues>-0.0923876986 0.412404805</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.00945545919</internalNodes>
            <leafValues>0.079803966 -0.360354871</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 278 -0.0156855267</internalNodes>
            <leafValues>0.204657272 -0.16363585</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 -0.00530403154</internalNodes>
            <leafValues>-0.224776968 0.0805067122</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 192 -0.0379555337</internalNodes>
            <leafValues>0.238171488 -0.0477648899</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 379 -0.0108469492</internalNodes>
            <leafValues>0.180783898 -0.121988505</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.0281425919</internalNodes>
            <leafValues>0.223408818 -0.0424663275</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 0.00679994049</internalNodes>
            <leafValues>0.0406888798 -0.365743846</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 0.0502427891</internalNodes>
            <leafValues>-0.0926586837 0.175103292</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 260 -0.0254877843</internalNodes>
            <leafValues>0.242048904 -0.043390803</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 325 0.0124813961</internalNodes>
            <leafValues>-0.0811975822 0.195855156</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 189 0.229741484</internalNodes>
            <leafValues>-0.143664971 0.105225965</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 438 -0.00778414216</internalNodes>
            <leafValues>-0.226658389 0.0624908917</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 433 -0.0150384242</internalNodes>
            <leafValues>-0.195739254 0.062302731</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 39 -0.506848395</internalNodes>
            <leafValues>-0.4851982 0.0234450437</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 -0.00715511572</internalNodes>
            <leafValues>-0.207632795 0.0536640622</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 310 0.00312840496</internalNodes>
            <leafValues>-0.0534678772 0.163048074</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 306 -0.00642624404</internalNodes>
            <leafValues>0.128799677 -0.0583910644</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 186 0.0177808702</internalNodes>
            <leafValues>-0.110307954 0.139048979</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 0.469067484</internalNodes>
            <leafValues>0.0521066822 -0.0740643144</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 194 -0.00214870996</internalNodes>
            <leafValues>0.138151392 -0.0416154154</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 188 0.0585913844</internalNodes>
            <leafValues>-0.096462056 0.137517914</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 153 0.0869759694</internalNodes>
            <leafValues>-0.0793915913 0.127105892</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.0164118912</internalNodes>
            <leafValues>0.0439306125 -0.24788028</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 112 -0.0149625409</internalNodes>
            <leafValues>0.183149517 -0.0320758596</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 409 -0.0038641172</internalNodes>
            <leafValues>0.104630731 -0.115895681</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 416 -0.0125787035</internalNodes>
            <leafValues>-0.378577828 0.0254529528</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 395 0.0446930341</internalNodes>
            <leafValues>-0.0187429972 0.408323556</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 169 0.00345526473</internalNodes>
            <leafValues>-0.122827478 0.103743315</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 300 -0.131313995</internalNodes>
            <leafValues>0.187593594 -0.0377192162</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 197 -0.00112459797</internalNodes>
            <leafValues>0.126851007 -0.0639959797</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 402 0.000562817324</internalNodes>
            <leafValues>-0.075012356 0.133195311</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 170 -0.0194394793</internalNodes>
            <leafValues>0.140582547 -0.0383402333</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 0.00171378348</internalNodes>
            <leafValues>-0.103408858 0.13679032</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 0.00960311759</internalNodes>
            <leafValues>0.0157931484 -0.48518011</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 75 0.0375209041</internalNodes>
            <leafValues>0.035557203 -0.231555358</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 -0.0204211529</internalNodes>
            <leafValues>-0.224495754 0.0356678031</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 332 -0.0150329331</internalNodes>
            <leafValues>0.11832086 -0.107892081</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 262 0.0123073217</internalNodes>
            <leafValues>-0.039472539 0.140877038</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 144 -0.0328157395</internalNodes>
            <leafValues>0.40630284 -0.0163283795</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 428 -0.00792231038</internalNodes>
            <leafValues>-0.277890921 0.0314030796</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 303 -0.0408781096</internalNodes>
            <leafValues>0.303853184 -0.023125099</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 172 -0.0129232109</internalNodes>
            <leafValues>0.110211499 -0.0584208779</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 74 -0.000506937446</internalNodes>
            <leafValues>0.0817440078 -0.088900283</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 254 0.00410674745</internalNodes>
            <leafValues>-0.10240829 0.0992272124</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 148 -0.031705156</internalNodes>
            <leafValues>0.315229654 -0.0196981933</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 -0.00406520301</internalNodes>
            <leafValues>-0.309998631 0.0255090762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 390 0.00890774932</internalNodes>
            <leafValues>-0.0374261513 0.128916264</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 398 0.0031501872</internalNodes>
            <leafValues>-0.0542420894 0.115549587</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 363 0.0458299443</internalNodes>
            <leafValues>-0.0269553866 0.277808666</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 274 0.00233313185</internalNodes>
            <leafValues>-0.0720721409 0.12508899</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 248 0.69807446</internalNodes>
            <leafValues>-0.0188649595 0.415054888</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 392 0.180746779</internalNodes>
            <leafValues>0.0120311221 -0.588203728</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 -0.000562817324</internalNodes>
            <leafValues>0.0812197179 -0.0929220617</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 -0.00367192598</internalNodes>
            <leafValues>0.0882262513 -0.0410719551</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 291 0.00952367112</internalNodes>
            <leafValues>0.0147018619 -0.434295267</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 -0.0357333906</internalNodes>
            <leafValues>-0.194326311 0.025247585</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 268 -0.0534313172</internalNodes>
            <leafValues>0.0759231746 -0.131818831</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 372 0.00546202995</internalNodes>
            <leafValues>-0.0321960859 0.183503613</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 326 0.043518357</internalNodes>
            <leafValues>-0.0516061932 0.162809461</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 95 -0.0954189822</internalNodes>
            <leafValues>0.169577569 -0.0391319878</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 240 0.0490465574</internalNodes>
            <leafValues>-0.0301753674 0.272731274</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 98 0.0534861349</internalNodes>
            <leafValues>-0.0781430304 0.0910078138</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 -0.00444005616</internalNodes>
            <leafValues>0.175775424 -0.0265217256</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 0.00306433206</internalNodes>
            <leafValues>0.0201733019 -0.398030847</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 357 -0.00975120533</internalNodes>
            <leafValues>-0.434617639 0.01361991</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 237 0</internalNodes>
            <leafValues>-0.17490378 0.0473047607</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 221 0.159297556</internalNodes>
            <leafValues>-0.029168658 0.216605842</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 212 0.00343947252</internalNodes>
            <leafValues>-0.0296306498 0.187066987</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 241 -0.0919588357</internalNodes>
            <leafValues>0.364104152 -0.0136045851</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 126 -0.0263405181</internalNodes>
            <leafValues>0.149337456 -0.0386297703</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 225 -0.0297040399</internalNodes>
            <leafValues>0.253246605 -0.0214815177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 183 -0.470446795</internalNodes>
            <leafValues>0.472178489 -0.00927764829</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.00604456104</internalNodes>
            <leafValues>-0.0788104609 0.0875738114</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 184 -0.177074447</internalNodes>
            <leafValues>0.323862076 -0.0144790486</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 -0.194860354</internalNodes>
            <leafValues>-0.603071153 0.0112217963</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 115 -0.00552386558</internalNodes>
            <leafValues>0.125158221 -0.0697261244</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 119 -0.00877818093</internalNodes>
            <leafValues>-0.368379146 0.0158979762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 383 0.00519459788</internalNodes>
            <leafValues>0.0130089791 -0.392019868</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 384 -0.00107887434</internalNodes>
            <leafValues>0.137415931 -0.0499469973</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 122 -0.0190302189</internalNodes>
            <leafValues>0.13830477 -0.0339109264</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 117 0.00704169413</internalNodes>
            <leafValues>0.0108067803 -0.594978809</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 384 0.000540838111</internalNodes>
            <leafValues>-0.0361371338 0.114488095</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 404 -0.00345452852</internalNodes>
            <leafValues>-0.233029082 0.0299830567</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 243 0.769440472</internalNodes>
            <leafValues>0.0110199712 -0.416162252</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 176 -0.0151541792</internalNodes>
            <leafValues>-0.427648038 0.0126776919</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 141 0.182804644</internalNodes>
            <leafValues>0.014087691 -0.296315521</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 139 -0.00187408319</internalNodes>
            <leafValues>0.0919352099 -0.0821101367</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.00132559286</internalNodes>
            <leafValues>-0.154876024 0.0346218646</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 0.00314470707</internalNodes>
            <leafValues>0.0351680852 -0.192510933</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 100 0.0234170612</internalNodes>
            <leafValues>-0.0548404567 0.131839171</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 -0.0160513502</internalNodes>
            <leafValues>0.113744028 -0.0599663146</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 156 -0.00728496909</internalNodes>
            <leafValues>-0.676676929 0.00866171531</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.127777204</internalNodes>
            <leafValues>0.0350601226 -0.1618644</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 27 -0.0786645785</internalNodes>
            <leafValues>-0.102933504 0.0579732992</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 276 -0.00155906542</internalNodes>
            <leafValues>0.120251603 -0.059525568</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 234 -0.0112977857</internalNodes>
            <leafValues>-0.198393464 0.0357751511</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 246 0.235801876</internalNodes>
            <leafValues>0.0242790654 -0.269640744</leafValues>
          </_>
        </weakClassifiers>
      </_>
    </stages>
    <features>
      <_>
        <rects>
          <_>0 0 2 2 -1</_>
          <_>1 0 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 1 12 -1</_>
          <_>0 4 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 3 19 -1</_>
          <_>1 0 1 19 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 2 4 -1</_>
          <_>0 2 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 3 3 -1</_>
          <_>0 1 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 3 6 -1</_>
          <_>0 2 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 9 4 -1</_>
          <_>3 0 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 4 2 -1</_>
          <_>0 1 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 12 8 -1</_>
          <_>6 0 6 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 6 20 -1</_>
          <_>0 10 6 10 2</_>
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
          <_>0 1 2 3 -1</_>
          <_>1 1 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 1 12 -1</_>
          <_>0 5 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 3 18 -1</_>
          <_>0 7 3 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 12 9 -1</_>
          <_>4 1 4 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 12 13 -1</_>
          <_>4 1 4 13 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 12 4 -1</_>
          <_>6 1 6 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 8 2 -1</_>
          <_>0 2 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 11 9 -1</_>
          <_>0 4 11 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 3 17 -1</_>
          <_>1 2 1 17 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 2 4 -1</_>
          <_>0 4 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 12 12 -1</_>
          <_>4 2 4 12 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 8 10 -1</_>
          <_>0 7 8 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 1 12 -1</_>
          <_>0 7 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 1 15 -1</_>
          <_>0 8 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 4 8 -1</_>
          <_>2 3 2 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 9 7 -1</_>
          <_>3 3 3 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 12 11 -1</_>
          <_>6 3 6 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 3 8 2 -1</_>
          <_>0 4 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 1 6 -1</_>
          <_>0 7 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 6 14 -1</_>
          <_>2 4 2 14 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 12 9 -1</_>
          <_>4 4 4 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 12 12 -1</_>
          <_>4 4 4 12 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 2 -1</_>
          <_>0 6 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 12 -1</_>
          <_>0 9 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 6 5 -1</_>
          <_>2 5 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 4 11 -1</_>
          <_>2 5 2 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 12 12 -1</_>
          <_>6 5 6 12 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 11 6 -1</_>
          <_>0 7 11 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 11 14 -1</_>
          <_>0 12 11 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 12 14 -1</_>
          <_>0 12 12 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 1 10 -1</_>
          <_>0 11 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 3 7 -1</_>
          <_>1 6 1 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 2 6 -1</_>
          <_>0 8 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 4 6 -1</_>
          <_>2 6 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 3 3 -1</_>
          <_>0 7 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 6 14 -1</_>
          <_>0 6 3 7 2</_>
          <_>3 13 3 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 12 2 -1</_>
          <_>4 6 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 12 11 -1</_>
          <_>4 6 4 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 12 13 -1</_>
          <_>4 7 4 13 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 2 1 -1</_>
          <_>1 8 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 2 4 -1</_>
          <_>0 10 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 6 3 -1</_>
          <_>3 8 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 3 1 -1</_>
          <_>1 9 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 2 2 -1</_>
          <_>0 9 1 1 2</_>
          <_>1 10 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 2 3 -1</_>
          <_>0 10 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 6 4 -1</_>
          <_>0 9 3 2 2</_>
          <_>3 11 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 6 4 -1</_>
          <_>3 9 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 6 7 -1</_>
          <_>3 9 3 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 12 5 -1</_>
          <_>4 9 4 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 1 8 -1</_>
          <_>0 14 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 4 10 -1</_>
          <_>2 10 2 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 12 1 -1</_>
          <_>4 10 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 11 2 8 -1</_>
          <_>0 15 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 1 4 -1</_>
          <_>0 14 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 2 6 -1</_>
          <_>1 12 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 3 8 -1</_>
          <_>1 12 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 4 8 -1</_>
          <_>2 12 2 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 12 1 -1</_>
          <_>4 12 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 13 12 3 -1</_>
          <_>0 14 12 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 16 11 4 -1</_>
          <_>0 18 11 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 2 3 -1</_>
          <_>0 18 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 9 3 -1</_>
          <_>3 17 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 12 1 -1</_>
          <_>4 17 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 5 2 -1</_>
          <_>0 18 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 10 2 -1</_>
          <_>5 17 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 18 12 1 -1</_>
          <_>4 18 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 18 8 2 -1</_>
          <_>4 18 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 18 12 1 -1</_>
          <_>6 18 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 19 6 1 -1</_>
          <_>2 19 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 19 8 1 -1</_>
          <_>4 19 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 4 10 -1</_>
          <_>3 0 2 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 6 10 -1</_>
          <_>3 0 2 10 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 9 1 -1</_>
          <_>4 0 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 10 1 -1</_>
          <_>6 0 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 10 20 -1</_>
          <_>1 0 5 10 2</_>
          <_>6 10 5 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 6 18 -1</_>
          <_>1 9 6 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 7 20 -1</_>
          <_>1 10 7 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 2 4 -1</_>
          <_>1 3 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 8 1 -1</_>
          <_>5 1 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 11 6 -1</_>
          <_>1 3 11 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 10 18 -1</_>
          <_>1 2 5 9 2</_>
          <_>6 11 5 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 6 9 -1</_>
          <_>3 3 2 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 6 12 -1</_>
          <_>3 3 2 12 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 10 3 -1</_>
          <_>1 4 10 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 10 9 -1</_>
          <_>1 6 10 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 6 5 -1</_>
          <_>3 4 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 6 2 -1</_>
          <_>1 4 3 1 2</_>
          <_>4 5 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 4 7 9 -1</_>
          <_>1 7 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 1 14 -1</_>
          <_>1 12 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 6 3 -1</_>
          <_>3 5 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 4 11 -1</_>
          <_>3 5 2 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 9 4 -1</_>
          <_>4 5 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 8 6 -1</_>
          <_>1 7 8 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 5 11 4 -1</_>
          <_>1 7 11 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 6 9 3 -1</_>
          <_>4 6 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 6 5 -1</_>
          <_>3 7 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 6 11 -1</_>
          <_>3 7 2 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 4 13 -1</_>
          <_>3 7 2 13 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 6 2 -1</_>
          <_>1 8 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 9 12 -1</_>
          <_>1 11 9 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 1 12 -1</_>
          <_>1 14 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 4 5 -1</_>
          <_>3 8 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 3 4 -1</_>
          <_>1 10 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 7 6 -1</_>
          <_>1 11 7 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 9 3 3 -1</_>
          <_>2 9 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 9 6 10 -1</_>
          <_>4 9 3 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 10 1 3 -1</_>
          <_>1 11 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 10 2 10 -1</_>
          <_>2 10 1 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 3 1 -1</_>
          <_>2 11 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 1 3 -1</_>
          <_>1 12 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 2 2 -1</_>
          <_>1 11 1 1 2</_>
          <_>2 12 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 3 4 -1</_>
          <_>1 13 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 6 6 -1</_>
          <_>1 13 6 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 11 8 -1</_>
          <_>1 15 11 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 3 5 -1</_>
          <_>2 12 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 6 5 -1</_>
          <_>3 12 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 9 7 -1</_>
          <_>4 12 3 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 9 8 -1</_>
          <_>1 16 9 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 14 10 3 -1</_>
          <_>1 15 10 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 15 1 2 -1</_>
          <_>1 16 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 15 3 5 -1</_>
          <_>2 15 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 16 8 4 -1</_>
          <_>1 18 8 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 17 3 1 -1</_>
          <_>2 17 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 17 10 3 -1</_>
          <_>6 17 5 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 2 12 -1</_>
          <_>2 0 1 6 2</_>
          <_>3 6 1 6 2</_>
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
          <_>2 0 6 4 -1</_>
          <_>2 2 6 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 7 9 -1</_>
          <_>2 3 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 8 3 -1</_>
          <_>2 1 8 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 8 10 -1</_>
          <_>2 5 8 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 0 9 6 -1</_>
          <_>2 3 9 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 3 1 -1</_>
          <_>3 1 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 2 12 -1</_>
          <_>2 5 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 1 6 4 -1</_>
          <_>2 1 3 2 2</_>
          <_>5 3 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 1 3 -1</_>
          <_>2 4 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 6 7 -1</_>
          <_>4 3 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 3 3 3 -1</_>
          <_>2 4 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 6 2 -1</_>
          <_>4 4 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 7 12 -1</_>
          <_>2 8 7 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 7 15 -1</_>
          <_>2 9 7 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 9 9 -1</_>
          <_>2 7 9 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 5 2 7 -1</_>
          <_>3 5 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 5 4 12 -1</_>
          <_>2 9 4 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 8 6 -1</_>
          <_>2 9 8 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 8 9 -1</_>
          <_>2 9 8 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 2 2 -1</_>
          <_>2 7 1 1 2</_>
          <_>3 8 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 2 12 -1</_>
          <_>3 7 1 12 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 4 8 -1</_>
          <_>4 7 2 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 9 2 -1</_>
          <_>5 7 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 7 6 8 -1</_>
          <_>2 7 3 4 2</_>
          <_>5 11 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 9 4 1 -1</_>
          <_>4 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 9 4 7 -1</_>
          <_>4 9 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 9 7 6 -1</_>
          <_>2 11 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 2 6 -1</_>
          <_>3 10 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 4 4 -1</_>
          <_>4 10 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 3 4 -1</_>
          <_>2 12 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 6 3 -1</_>
          <_>4 11 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 7 9 -1</_>
          <_>2 14 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 12 2 8 -1</_>
          <_>3 12 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 12 6 6 -1</_>
          <_>4 12 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 12 10 2 -1</_>
          <_>2 13 10 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 13 5 6 -1</_>
          <_>2 15 5 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 13 6 4 -1</_>
          <_>2 15 6 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 15 7 3 -1</_>
          <_>2 16 7 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 16 2 4 -1</_>
          <_>2 16 1 2 2</_>
          <_>3 18 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 16 3 4 -1</_>
          <_>3 16 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 16 7 4 -1</_>
          <_>2 18 7 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 19 8 1 -1</_>
          <_>6 19 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 1 2 -1</_>
          <_>3 1 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 5 9 -1</_>
          <_>3 3 5 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 5 12 -1</_>
          <_>3 4 5 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 5 18 -1</_>
          <_>3 6 5 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 6 20 -1</_>
          <_>3 10 6 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 2 18 -1</_>
          <_>3 7 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 7 18 -1</_>
          <_>3 7 7 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 2 10 -1</_>
          <_>4 2 1 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 7 9 -1</_>
          <_>3 5 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 8 9 -1</_>
          <_>3 5 8 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 8 18 -1</_>
          <_>3 8 8 6 3</_>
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
          <_>3 3 4 4 -1</_>
          <_>3 3 2 2 2</_>
          <_>5 5 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 4 8 -1</_>
          <_>3 3 2 4 2</_>
          <_>5 7 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 3 9 -1</_>
          <_>3 6 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 6 2 -1</_>
          <_>3 4 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 6 12 -1</_>
          <_>3 7 6 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 6 1 -1</_>
          <_>5 4 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 2 -1</_>
          <_>3 4 2 1 2</_>
          <_>5 5 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 6 7 -1</_>
          <_>5 4 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 9 -1</_>
          <_>3 7 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 5 6 -1</_>
          <_>3 6 5 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 2 1 -1</_>
          <_>4 5 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 2 6 -1</_>
          <_>4 5 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 2 8 -1</_>
          <_>4 5 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 4 15 -1</_>
          <_>3 10 4 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 9 9 -1</_>
          <_>3 8 9 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 1 12 -1</_>
          <_>3 10 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 3 9 -1</_>
          <_>3 9 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 6 7 6 -1</_>
          <_>3 8 7 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 7 2 2 -1</_>
          <_>4 7 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 2 9 -1</_>
          <_>3 11 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 5 12 -1</_>
          <_>3 14 5 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 1 2 -1</_>
          <_>3 10 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 6 1 -1</_>
          <_>5 9 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 4 4 -1</_>
          <_>3 9 2 2 2</_>
          <_>5 11 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 4 8 -1</_>
          <_>3 9 2 4 2</_>
          <_>5 13 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 3 6 -1</_>
          <_>3 12 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 9 5 10 -1</_>
          <_>3 14 5 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 1 6 -1</_>
          <_>3 13 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 5 4 -1</_>
          <_>3 12 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 5 6 -1</_>
          <_>3 12 5 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 7 9 -1</_>
          <_>3 13 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 11 2 2 -1</_>
          <_>4 11 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 11 4 2 -1</_>
          <_>5 11 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 11 6 2 -1</_>
          <_>5 11 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 11 4 4 -1</_>
          <_>3 11 2 2 2</_>
          <_>5 13 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 11 6 2 -1</_>
          <_>3 12 6 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 12 3 2 -1</_>
          <_>4 12 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 12 6 4 -1</_>
          <_>5 12 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 12 8 2 -1</_>
          <_>3 12 4 1 2</_>
          <_>7 13 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 13 2 1 -1</_>
          <_>4 13 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 13 6 2 -1</_>
          <_>3 13 3 1 2</_>
          <_>6 14 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 14 6 3 -1</_>
          <_>5 14 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 15 2 1 -1</_>
          <_>4 15 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 16 9 3 -1</_>
          <_>3 17 9 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 17 3 3 -1</_>
          <_>4 17 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 3 10 -1</_>
          <_>5 0 1 10 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 3 8 -1</_>
          <_>4 4 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 8 6 -1</_>
          <_>4 0 4 3 2</_>
          <_>8 3 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 4 12 -1</_>
          <_>4 6 4 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 5 4 -1</_>
          <_>4 2 5 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 7 6 -1</_>
          <_>4 3 7 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 8 4 -1</_>
          <_>4 2 8 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 8 18 -1</_>
          <_>4 6 8 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 3 8 -1</_>
          <_>5 1 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 4 12 -1</_>
          <_>4 5 4 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 4 16 -1</_>
          <_>4 9 4 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 6 3 -1</_>
          <_>4 2 6 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 6 18 -1</_>
          <_>4 7 6 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 2 2 6 -1</_>
          <_>5 2 1 6 2</_>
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
          <_>4 2 8 7 -1</_>
          <_>8 2 4 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 2 7 -1</_>
          <_>5 3 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 3 8 15 -1</_>
          <_>4 8 8 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 3 4 -1</_>
          <_>5 4 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 6 6 -1</_>
          <_>6 4 2 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 5 2 6 -1</_>
          <_>4 8 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 5 5 15 -1</_>
          <_>4 10 5 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 6 8 14 -1</_>
          <_>4 13 8 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 2 8 -1</_>
          <_>4 7 1 4 2</_>
          <_>5 11 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 2 6 -1</_>
          <_>4 9 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 6 9 -1</_>
          <_>6 7 2 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 6 2 -1</_>
          <_>7 7 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 8 8 9 -1</_>
          <_>4 11 8 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 9 1 2 -1</_>
          <_>4 10 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 9 4 8 -1</_>
          <_>4 13 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 9 5 9 -1</_>
          <_>4 12 5 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 4 10 -1</_>
          <_>4 15 4 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 8 9 -1</_>
          <_>8 10 4 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 5 2 -1</_>
          <_>4 11 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 12 1 8 -1</_>
          <_>4 16 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 13 2 2 -1</_>
          <_>4 13 1 1 2</_>
          <_>5 14 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 13 2 2 -1</_>
          <_>4 14 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 13 2 6 -1</_>
          <_>4 16 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 14 3 2 -1</_>
          <_>5 14 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 14 4 3 -1</_>
          <_>4 15 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 15 1 2 -1</_>
          <_>4 16 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 15 3 2 -1</_>
          <_>4 16 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 15 4 4 -1</_>
          <_>4 17 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 16 4 2 -1</_>
          <_>4 17 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 1 3 -1</_>
          <_>5 1 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 6 2 -1</_>
          <_>7 0 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 3 10 -1</_>
          <_>5 5 3 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 3 2 -1</_>
          <_>6 1 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 4 9 -1</_>
          <_>5 4 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 3 10 -1</_>
          <_>6 2 1 10 3</_>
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
          <_>5 3 2 6 -1</_>
          <_>5 5 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 3 4 11 -1</_>
          <_>7 3 2 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 3 3 6 -1</_>
          <_>5 5 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 6 5 -1</_>
          <_>8 4 3 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 1 3 -1</_>
          <_>5 6 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 2 9 -1</_>
          <_>5 8 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 4 6 -1</_>
          <_>5 7 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 6 6 7 -1</_>
          <_>7 6 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 7 1 12 -1</_>
          <_>5 11 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 7 6 2 -1</_>
          <_>7 7 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 7 4 6 -1</_>
          <_>5 7 2 3 2</_>
          <_>7 10 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 4 6 -1</_>
          <_>5 8 2 3 2</_>
          <_>7 11 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 4 9 -1</_>
          <_>5 11 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 4 8 -1</_>
          <_>5 12 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 7 4 -1</_>
          <_>5 10 7 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 9 1 2 -1</_>
          <_>5 10 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 9 1 9 -1</_>
          <_>5 12 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 9 3 4 -1</_>
          <_>5 11 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 10 6 9 -1</_>
          <_>5 13 6 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 11 4 4 -1</_>
          <_>5 11 2 2 2</_>
          <_>7 13 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 11 4 4 -1</_>
          <_>5 13 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 12 2 2 -1</_>
          <_>6 12 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 12 6 6 -1</_>
          <_>5 12 3 3 2</_>
          <_>8 15 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 13 2 2 -1</_>
          <_>6 13 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 14 4 6 -1</_>
          <_>7 14 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 14 7 6 -1</_>
          <_>5 17 7 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 16 6 2 -1</_>
          <_>5 16 3 1 2</_>
          <_>8 17 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 18 3 2 -1</_>
          <_>6 18 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 18 6 2 -1</_>
          <_>8 18 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 3 2 -1</_>
          <_>7 0 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 2 20 -1</_>
          <_>7 0 1 20 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 6 10 -1</_>
          <_>6 0 3 5 2</_>
          <_>9 5 3 5 2</_>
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
          <_>6 1 2 8 -1</_>
          <_>7 1 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 2 6 -1</_>
          <_>6 3 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 6 15 -1</_>
          <_>8 1 2 15 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 3 14 -1</_>
          <_>6 8 3 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 2 8 -1</_>
          <_>7 2 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 2 6 -1</_>
          <_>6 4 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 2 6 -1</_>
          <_>6 5 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 6 13 -1</_>
          <_>8 2 2 13 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 6 18 -1</_>
          <_>6 11 6 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 3 2 8 -1</_>
          <_>7 3 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 1 12 -1</_>
          <_>6 8 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 4 10 -1</_>
          <_>6 4 2 5 2</_>
          <_>8 9 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 6 4 2 -1</_>
          <_>8 6 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 6 6 3 -1</_>
          <_>8 6 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 6 3 9 -1</_>
          <_>6 9 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 7 4 2 -1</_>
          <_>8 7 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 7 4 4 -1</_>
          <_>6 7 2 2 2</_>
          <_>8 9 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 7 6 8 -1</_>
          <_>8 7 2 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 8 3 4 -1</_>
          <_>6 10 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 9 4 1 -1</_>
          <_>8 9 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 9 6 3 -1</_>
          <_>8 9 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 11 2 4 -1</_>
          <_>6 11 1 2 2</_>
          <_>7 13 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 12 2 4 -1</_>
          <_>7 12 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 12 6 4 -1</_>
          <_>8 12 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 13 2 1 -1</_>
          <_>7 13 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 13 4 1 -1</_>
          <_>8 13 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 13 4 6 -1</_>
          <_>6 13 2 3 2</_>
          <_>8 16 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 16 2 2 -1</_>
          <_>7 16 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 17 2 3 -1</_>
          <_>7 17 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 19 6 1 -1</_>
          <_>8 19 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 1 3 -1</_>
          <_>7 1 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 2 13 -1</_>
          <_>8 0 1 13 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 1 4 5 -1</_>
          <_>9 1 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 3 2 9 -1</_>
          <_>7 6 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 2 6 -1</_>
          <_>7 4 1 3 2</_>
          <_>8 7 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 4 16 -1</_>
          <_>9 4 2 16 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 3 9 -1</_>
          <_>7 7 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 6 2 1 -1</_>
          <_>8 6 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 6 4 4 -1</_>
          <_>9 6 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 7 2 4 -1</_>
          <_>7 9 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 7 2 10 -1</_>
          <_>7 12 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 7 4 10 -1</_>
          <_>9 7 2 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 7 3 8 -1</_>
          <_>7 11 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 8 2 6 -1</_>
          <_>7 10 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 9 2 3 -1</_>
          <_>8 9 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 9 2 11 -1</_>
          <_>8 9 1 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 9 4 6 -1</_>
          <_>9 9 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 9 3 9 -1</_>
          <_>7 12 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 10 3 1 -1</_>
          <_>8 10 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 10 3 5 -1</_>
          <_>8 10 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 10 4 7 -1</_>
          <_>9 10 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 11 1 4 -1</_>
          <_>7 13 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 11 4 1 -1</_>
          <_>9 11 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 11 4 3 -1</_>
          <_>9 11 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 12 2 4 -1</_>
          <_>8 12 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 13 2 6 -1</_>
          <_>7 13 1 3 2</_>
          <_>8 16 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 17 5 3 -1</_>
          <_>7 18 5 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 0 3 2 -1</_>
          <_>9 0 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 0 4 3 -1</_>
          <_>10 0 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 1 2 10 -1</_>
          <_>8 1 1 5 2</_>
          <_>9 6 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 1 2 8 -1</_>
          <_>9 1 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 2 4 1 -1</_>
          <_>10 2 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 2 3 3 -1</_>
          <_>8 3 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 3 3 1 -1</_>
          <_>9 3 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 3 2 2 -1</_>
          <_>8 3 1 1 2</_>
          <_>9 4 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 4 2 3 -1</_>
          <_>8 5 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 4 3 3 -1</_>
          <_>8 5 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 5 2 8 -1</_>
          <_>9 5 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 5 4 5 -1</_>
          <_>10 5 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 1 12 -1</_>
          <_>8 10 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 3 8 -1</_>
          <_>9 6 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 4 2 -1</_>
          <_>8 7 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 4 9 -1</_>
          <_>8 9 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 7 4 9 -1</_>
          <_>10 7 2 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 8 4 5 -1</_>
          <_>10 8 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 9 4 4 -1</_>
          <_>10 9 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 9 4 8 -1</_>
          <_>8 9 2 4 2</_>
          <_>10 13 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 12 2 1 -1</_>
          <_>9 12 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 12 3 4 -1</_>
          <_>8 14 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 12 3 6 -1</_>
          <_>8 14 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 13 3 7 -1</_>
          <_>9 13 1 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 13 3 3 -1</_>
          <_>8 14 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 15 2 2 -1</_>
          <_>8 15 1 1 2</_>
          <_>9 16 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 16 4 3 -1</_>
          <_>10 16 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 0 3 2 -1</_>
          <_>9 1 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 3 2 3 -1</_>
          <_>9 4 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 4 2 16 -1</_>
          <_>9 4 1 8 2</_>
          <_>10 12 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 7 2 4 -1</_>
          <_>10 7 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 7 3 6 -1</_>
          <_>10 7 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 8 3 12 -1</_>
          <_>10 8 1 12 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 8 3 3 -1</_>
          <_>9 9 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 10 2 7 -1</_>
          <_>10 10 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 11 2 4 -1</_>
          <_>10 11 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 11 3 2 -1</_>
          <_>9 12 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 12 3 3 -1</_>
          <_>9 13 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 14 3 3 -1</_>
          <_>9 15 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 15 3 5 -1</_>
          <_>10 15 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 15 2 2 -1</_>
          <_>9 16 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 0 2 3 -1</_>
          <_>11 0 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 0 2 7 -1</_>
          <_>11 0 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 1 2 5 -1</_>
          <_>11 1 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 2 2 15 -1</_>
          <_>10 7 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 6 2 3 -1</_>
          <_>10 7 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 7 2 3 -1</_>
          <_>10 8 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 9 1 3 -1</_>
          <_>10 10 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 12 2 3 -1</_>
          <_>10 13 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 14 2 3 -1</_>
          <_>10 15 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 19 2 1 -1</_>
          <_>11 19 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 0 1 6 -1</_>
          <_>11 3 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 0 1 9 -1</_>
          <_>11 3 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 0 1 18 -1</_>
          <_>11 6 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 2 1 6 -1</_>
          <_>11 4 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 2 1 9 -1</_>
          <_>11 5 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 2 1 18 -1</_>
          <_>11 8 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 3 1 12 -1</_>
          <_>11 9 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 5 1 15 -1</_>
          <_>11 10 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 7 1 9 -1</_>
          <_>11 10 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 8 1 10 -1</_>
          <_>11 13 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 11 1 8 -1</_>
          <_>11 15 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
