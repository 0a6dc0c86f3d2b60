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
    <stageNum>10</stageNum>
    <stages>
      <!-- stage 0 -->
      <_>
        <maxWeakCount>14</maxWeakCount>
        <stageThreshold>-1.44411147</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.266946197</internalNodes>
            <leafValues>-0.648804605 0.850277662</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 210 -0.0235416573</internalNodes>
            <leafValues>0.51611203 -0.330610901</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 165 0.257044643</internalNodes>
            <leafValues>-0.244705021 0.549628079</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 -0.225911424</internalNodes>
            <leafValues>0.825094759 -0.101167306</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 334 -0.0514976978</internalNodes>
            <leafValues>0.541710198 -0.204106793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 306 -0.0223639458</internalNodes>
            <leafValues>0.564608395 -0.108269691</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 278 -0.0160243437</internalNodes>
            <leafValues>0.522666752 -0.115808517</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 92 0.0647941455</internalNodes>
            <leafValues>-0.20196861 0.468787044</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 240 0.0461313315</internalNodes>
            <leafValues>-0.084294714 0.646419525</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 143 -0.0431640744</internalNodes>
            <leafValues>0.580266058 -0.104071617</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 182 0.0529139191</internalNodes>
            <leafValues>-0.143068999 0.516238451</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 130 -0.049295973</internalNodes>
            <leafValues>0.533541322 -0.0706329346</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 78 0.105688415</internalNodes>
            <leafValues>-0.228833944 0.32491684</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 176 -0.132872134</internalNodes>
            <leafValues>0.567031085 -0.0822742358</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 1 -->
      <_>
        <maxWeakCount>20</maxWeakCount>
        <stageThreshold>-1.43253851</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.358227462</internalNodes>
            <leafValues>-0.539880395 0.842754483</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 247 -0.0780043676</internalNodes>
            <leafValues>0.45738855 -0.292096913</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 259 0.0658973902</internalNodes>
            <leafValues>-0.165360123 0.500902414</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 354 -0.0396341532</internalNodes>
            <leafValues>0.397723049 -0.234452158</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 254 0.0331003517</internalNodes>
            <leafValues>-0.172232181 0.412772924</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 179 0.219620585</internalNodes>
            <leafValues>-0.10201849 0.633508801</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 101 0.118072972</internalNodes>
            <leafValues>-0.173376992 0.441850156</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 -0.0448038168</internalNodes>
            <leafValues>0.633704007 -0.083931677</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.0363847017</internalNodes>
            <leafValues>-0.16036123 0.382378131</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.0465121791</internalNodes>
            <leafValues>0.382735878 -0.116817132</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 231 -0.0488544367</internalNodes>
            <leafValues>0.532700539 -0.0788339823</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 239 0.0675134957</internalNodes>
            <leafValues>-0.0685157254 0.555950284</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 123 0.0525879897</internalNodes>
            <leafValues>-0.174955353 0.364570796</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 236 0.0563794337</internalNodes>
            <leafValues>-0.0920795053 0.449910998</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 307 -0.133411214</internalNodes>
            <leafValues>0.731749415 -0.0469119363</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 184 -0.0797996148</internalNodes>
            <leafValues>0.66701299 -0.046918761</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 221 0.0513764061</internalNodes>
            <leafValues>-0.218562141 0.290669799</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 0.0131497746</internalNodes>
            <leafValues>0.116012879 -0.379177839</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 -0.0122202262</internalNodes>
            <leafValues>-0.379215658 0.102207199</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 167 -0.0618546009</internalNodes>
            <leafValues>0.384126514 -0.0770782828</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 2 -->
      <_>
        <maxWeakCount>34</maxWeakCount>
        <stageThreshold>-1.48806298</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.383457035</internalNodes>
            <leafValues>-0.501579165 0.793893516</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.129417747</internalNodes>
            <leafValues>-0.282436073 0.45307219</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 279 0.0403411053</internalNodes>
            <leafValues>-0.216991603 0.367588282</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 53 0.0132290414</internalNodes>
            <leafValues>-0.240096852 0.315244079</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 -0.262791038</internalNodes>
            <leafValues>0.71018219 -0.073020488</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 344 -0.0200093593</internalNodes>
            <leafValues>0.374572247 -0.211000979</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 189 -0.0480342098</internalNodes>
            <leafValues>0.418482006 -0.094587639</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 241 -0.0743816942</internalNodes>
            <leafValues>0.537659943 -0.0864863545</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 0.0281008612</internalNodes>
            <leafValues>0.092705071 -0.503733397</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 228 0.0083157029</internalNodes>
            <leafValues>-0.178877339 0.280240536</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 134 0.120951869</internalNodes>
            <leafValues>-0.097013697 0.339933068</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 148 -0.0720125809</internalNodes>
            <leafValues>0.591493547 -0.052677568</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 151 -0.0641334429</internalNodes>
            <leafValues>0.21621871 -0.231843248</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 137 -0.069277674</internalNodes>
            <leafValues>0.41786918 -0.054736279</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 40 0.0691534206</internalNodes>
            <leafValues>-0.0972890481 0.538455546</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 234 -0.0545332916</internalNodes>
            <leafValues>0.426455796 -0.0600054264</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 188 0.0344994105</internalNodes>
            <leafValues>-0.122278489 0.261957794</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 104 0.0628565922</internalNodes>
            <leafValues>-0.19057259 0.254912704</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 218 0.00322516379</internalNodes>
            <leafValues>0.0946616679 -0.378344595</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 192 -0.0621877387</internalNodes>
            <leafValues>0.369973093 -0.0669812113</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 65 0.0036752997</internalNodes>
            <leafValues>0.0683378354 -0.40117237</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 0.019304432</internalNodes>
            <leafValues>0.0519945361 -0.495562404</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 31 0.0539199524</internalNodes>
            <leafValues>-0.134015366 0.252149552</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 33 -0.0654818639</internalNodes>
            <leafValues>0.338281214 -0.0696247891</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 22 -0.0740687102</internalNodes>
            <leafValues>0.308568567 -0.102836281</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 388 0.00173307117</internalNodes>
            <leafValues>0.0626636222 -0.449336976</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 333 0.0220404118</internalNodes>
            <leafValues>-0.0760457069 0.278355747</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 28 -0.0102915606</internalNodes>
            <leafValues>-0.330614001 0.0784413144</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 383 -0.00802806672</internalNodes>
            <leafValues>-0.666536927 0.0335502177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 266 -0.0465270355</internalNodes>
            <leafValues>0.254056752 -0.0798051134</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 262 0.0682195425</internalNodes>
            <leafValues>-0.114330083 0.237769336</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.383457035</internalNodes>
            <leafValues>0.043793533 -0.127540186</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 102 0.0204220545</internalNodes>
            <leafValues>-0.106162928 0.233617201</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 163 0.0537289232</internalNodes>
            <leafValues>-0.108106486 0.302884996</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 3 -->
      <_>
        <maxWeakCount>54</maxWeakCount>
        <stageThreshold>-1.43710077</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.452117264</internalNodes>
            <leafValues>-0.407170147 0.799640536</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 225 0.0865412578</internalNodes>
            <leafValues>-0.246103883 0.456484675</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 54 0.0480752252</internalNodes>
            <leafValues>-0.290138662 0.267941028</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 -0.199030936</internalNodes>
            <leafValues>0.516576052 -0.0679011047</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 249 -0.0900354609</internalNodes>
            <leafValues>0.255117565 -0.286200762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 239 -0.0396824293</internalNodes>
            <leafValues>0.367673725 -0.0794765651</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 305 -0.0918336883</internalNodes>
            <leafValues>0.256186634 -0.222873122</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.0626299828</internalNodes>
            <leafValues>0.330278009 -0.0962564349</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 271 -0.0446703583</internalNodes>
            <leafValues>0.372998863 -0.075406529</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 0.010578068</internalNodes>
            <leafValues>0.109002434 -0.335782349</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 171 0.0635972098</internalNodes>
            <leafValues>-0.090414688 0.456002861</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.050630331</internalNodes>
            <leafValues>-0.113109782 0.32075128</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 148 -0.0774923339</internalNodes>
            <leafValues>0.51598984 -0.0357229225</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 280 0.0591991879</internalNodes>
            <leafValues>-0.0462173931 0.426511168</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 315 -0.00634417916</internalNodes>
            <leafValues>0.236518174 -0.158837304</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 159 -0.0347432494</internalNodes>
            <leafValues>-0.414345831 0.089590624</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 244 -0.0644808412</internalNodes>
            <leafValues>0.278982699 -0.0687189698</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 281 0.0897629037</internalNodes>
            <leafValues>-0.101995677 0.227760017</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 355 -0.0498287678</internalNodes>
            <leafValues>0.208049655 -0.132127866</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 284 -0.0168653335</internalNodes>
            <leafValues>0.293970853 -0.0799245089</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 385 -0.00776170474</internalNodes>
            <leafValues>-0.632439077 0.0381238125</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 270 0.0167821404</internalNodes>
            <leafValues>-0.0535122193 0.41370669</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 219 0.0458248854</internalNodes>
            <leafValues>-0.130700782 0.218468219</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.452117264</internalNodes>
            <leafValues>0.0443339683 -0.167916864</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 231 -0.0375784859</internalNodes>
            <leafValues>0.295316488 -0.0629396886</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 368 -0.00289401738</internalNodes>
            <leafValues>-0.334824443 0.0637623966</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 162 0.146117508</internalNodes>
            <leafValues>-0.113503776 0.278370261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 142 -0.0151757309</internalNodes>
            <leafValues>0.279800415 -0.0641595051</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 250 -0.0960934758</internalNodes>
            <leafValues>0.251684874 -0.0660738051</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 0.0421823598</internalNodes>
            <leafValues>-0.107713006 0.295297384</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 121 -0.160598278</internalNodes>
            <leafValues>0.303077906 -0.0523255095</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 88 0.0717458352</internalNodes>
            <leafValues>-0.0972369313 0.192777485</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 66 0.00298270746</internalNodes>
            <leafValues>0.0947013944 -0.24827382</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 60 -0.00952036772</internalNodes>
            <leafValues>-0.430898428 0.0417267457</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.00298018637</internalNodes>
            <leafValues>0.0652202964 -0.261354238</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 123 -0.0545246117</internalNodes>
            <leafValues>0.277847737 -0.0448287949</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 86 0.0749024376</internalNodes>
            <leafValues>-0.0942546576 0.229183942</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 49 -0.0145179974</internalNodes>
            <leafValues>0.218934804 -0.0967480242</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 298 -0.0101325242</internalNodes>
            <leafValues>-0.646180928 0.0280130226</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 0.0105141327</internalNodes>
            <leafValues>-0.0576019473 0.348514318</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 398 -0.00587902125</internalNodes>
            <leafValues>-0.680258811 0.0264576767</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 251 0.00280978251</internalNodes>
            <leafValues>-0.0519133285 0.275938302</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 321 -0.0461947322</internalNodes>
            <leafValues>0.228378832 -0.0762517303</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 -0.0297969747</internalNodes>
            <leafValues>0.274134994 -0.0433471128</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 100 -0.0213181786</internalNodes>
            <leafValues>0.149740711 -0.0978074521</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 -0.0142189665</internalNodes>
            <leafValues>-0.21643813 0.0749009997</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 300 -0.0276068319</internalNodes>
            <leafValues>0.17544663 -0.145502299</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.452117264</internalNodes>
            <leafValues>0.0236730371 -0.098193951</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 190 0.0572663099</internalNodes>
            <leafValues>-0.0268272031 0.50629586</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 153 -0.0113237789</internalNodes>
            <leafValues>0.192423657 -0.119165793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 216 -0.00526006892</internalNodes>
            <leafValues>-0.439589381 0.0417856388</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 48 -0.0054627778</internalNodes>
            <leafValues>-0.352537572 0.0506159812</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 379 0.00414717989</internalNodes>
            <leafValues>0.0455534495 -0.3375175</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 381 -0.0029002456</internalNodes>
            <leafValues>-0.201837286 0.0756870732</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 4 -->
      <_>
        <maxWeakCount>67</maxWeakCount>
        <stageThreshold>-1.4653281</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.49386397</internalNodes>
            <leafValues>-0.351521313 0.814279199</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 14 0.249756888</internalNodes>
            <leafValues>-0.350403696 0.308793366</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.190884262</internalNodes>
            <leafValues>-0.197224826 0.355388224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 196 0.112071998</internalNodes>
            <leafValues>-0.154906675 0.303196073</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 226 0.565606952</internalNodes>
            <leafValues>-0.0628733486 0.612271309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 186 -0.0657958984</internalNodes>
            <leafValues>0.433297187 -0.0571179688</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 72 -0.0171077233</internalNodes>
            <leafValues>-0.383721948 0.102251552</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 338 -0.00729040662</internalNodes>
            <leafValues>0.243477941 -0.144301146</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 195 0.0838443413</internalNodes>
            <leafValues>-0.0577061661 0.399210542</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 0.00222159293</internalNodes>
            <leafValues>0.0829670131 -0.390952468</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 138 -0.0438446589</internalNodes>
            <leafValues>0.29729414 -0.0689691603</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 205 -0.0651702881</internalNodes>
            <leafValues>0.216798365 -0.152069449</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 259 0.0845998004</internalNodes>
            <leafValues>-0.0850399137 0.346186668</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 394 0.0387447923</internalNodes>
            <leafValues>0.076069653 -0.405086815</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 327 0.059733443</internalNodes>
            <leafValues>-0.110625438 0.175001696</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 311 0.0127097126</internalNodes>
            <leafValues>-0.0489023738 0.322820455</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 161 0.0497919247</internalNodes>
            <leafValues>-0.188094571 0.196690753</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 84 -0.122601815</internalNodes>
            <leafValues>0.439179271 -0.0463849604</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 75 0.00850202888</internalNodes>
            <leafValues>0.0790231079 -0.306008935</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 93 0.089318268</internalNodes>
            <leafValues>-0.127612501 0.292883098</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 269 -0.0310235769</internalNodes>
            <leafValues>0.421941966 -0.041698657</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 268 0.109690383</internalNodes>
            <leafValues>-0.077132687 0.346910417</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 187 0.144670784</internalNodes>
            <leafValues>-0.0443607494 0.393023938</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 291 -0.0210016258</internalNodes>
            <leafValues>0.1960648 -0.145004615</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 207 -0.0345142856</internalNodes>
            <leafValues>0.329106182 -0.0473546572</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 189 -0.0629487187</internalNodes>
            <leafValues>0.283931047 -0.0520587005</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 304 -0.0294087455</internalNodes>
            <leafValues>0.207193017 -0.118479691</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 197 -0.0736083314</internalNodes>
            <leafValues>0.226876035 -0.0823127404</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 380 0.00409854203</internalNodes>
            <leafValues>0.0656517074 -0.31322208</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 -0.00443690689</internalNodes>
            <leafValues>-0.625008166 0.0275500081</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 376 0.00386384549</internalNodes>
            <leafValues>0.0617998019 -0.291403204</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 353 0.0503873825</internalNodes>
            <leafValues>-0.0563695803 0.276583284</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 358 0.0323695652</internalNodes>
            <leafValues>-0.0372548737 0.366187423</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 -0.369245946</internalNodes>
            <leafValues>-0.493098021 0.0377735496</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 386 -0.0307178348</internalNodes>
            <leafValues>-0.585597336 0.0267487708</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 147 0.0548150614</internalNodes>
            <leafValues>-0.101923645 0.212933391</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 114 0.00700203096</internalNodes>
            <leafValues>0.0477454402 -0.428052038</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 256 0.00534775155</internalNodes>
            <leafValues>0.065185219 -0.264533192</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 36 0.00821456499</internalNodes>
            <leafValues>0.0174583215 -0.876140237</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 50 0.0313358679</internalNodes>
            <leafValues>-0.0571640879 0.185027346</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 102 -0.0300777331</internalNodes>
            <leafValues>0.264383554 -0.0466983207</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 70 0.00139862229</internalNodes>
            <leafValues>0.0807137787 -0.199935704</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 0.0831600651</internalNodes>
            <leafValues>-0.177075326 0.0984700695</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 128 -0.213791341</internalNodes>
            <leafValues>0.31619978 -0.0480483025</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 362 -0.00253751804</internalNodes>
            <leafValues>0.202599496 -0.0955841467</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 -0.0587647632</internalNodes>
            <leafValues>0.231498688 -0.0448912084</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 116 0.0416684225</internalNodes>
            <leafValues>-0.144227192 0.193067506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 239 0.0673149973</internalNodes>
            <leafValues>-0.0539124273 0.300209522</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 0 -0.00260037975</internalNodes>
            <leafValues>-0.313794643 0.0501783453</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 363 -0.00771375</internalNodes>
            <leafValues>-0.508116484 0.0263310969</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 261 -0.023228338</internalNodes>
            <leafValues>0.206905872 -0.0766124576</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.124227241</internalNodes>
            <leafValues>0.288401574 -0.0424089618</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 139 -0.00467437366</internalNodes>
            <leafValues>0.276661843 -0.0412310734</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 61 0.00336309848</internalNodes>
            <leafValues>-0.164709449 0.115094863</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 237 0.0154074365</internalNodes>
            <leafValues>-0.131356001 0.164705634</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 183 -0.0701286718</internalNodes>
            <leafValues>0.231234923 -0.0450318307</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 220 0.0331993587</internalNodes>
            <leafValues>-0.0622594506 0.269230485</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 272 0.0503788553</internalNodes>
            <leafValues>-0.0528594404 0.258903295</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 382 0.00829177722</internalNodes>
            <leafValues>0.0288106203 -0.512545705</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 382 -0.00992175285</internalNodes>
            <leafValues>-0.647690296 0.0201325342</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 181 -0.00526361074</internalNodes>
            <leafValues>0.146178856 -0.076250039</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 204 0.0163551047</internalNodes>
            <leafValues>-0.112583399 0.161567539</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 335 0.0165987723</internalNodes>
            <leafValues>-0.0403173305 0.302697986</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 299 -0.302209437</internalNodes>
            <leafValues>-0.734608293 0.0143715004</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 -0.00739295036</internalNodes>
            <leafValues>-0.547532141 0.0210117511</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 295 -0.025423523</internalNodes>
            <leafValues>0.198833421 -0.0590792969</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 312 -0.0399981141</internalNodes>
            <leafValues>0.185597166 -0.055955898</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 5 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.41260886</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.436844856</internalNodes>
            <leafValues>-0.389376432 0.586829722</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.1397219</internalNodes>
            <leafValues>-0.290086031 0.32365483</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 314 -0.0221744888</internalNodes>
            <leafValues>0.293881625 -0.195241198</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 200 0.122904196</internalNodes>
            <leafValues>-0.0472517982 0.486149073</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.751425683</internalNodes>
            <leafValues>-0.0686769485 0.759411275</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 238 0.131100357</internalNodes>
            <leafValues>-0.0632968619 0.292147279</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 115 0.00703177229</internalNodes>
            <leafValues>0.0669825748 -0.398606747</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 394 0.0365770757</internalNodes>
            <leafValues>0.0660153553 -0.409736514</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 71 0.013170341</internalNodes>
            <leafValues>0.0521060154 -0.471148312</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 140 0.0121777542</internalNodes>
            <leafValues>-0.152477354 0.229138836</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 302 0.062407013</internalNodes>
            <leafValues>-0.0610575937 0.359151542</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 5 -0.00979427248</internalNodes>
            <leafValues>-0.293774664 0.0858601555</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 168 0.265985817</internalNodes>
            <leafValues>-0.0574970394 0.419338048</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 141 -0.0138222286</internalNodes>
            <leafValues>0.354480267 -0.0463589616</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 301 0.00652232207</internalNodes>
            <leafValues>-0.0884933695 0.252326488</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 389 0.00300830533</internalNodes>
            <leafValues>0.0697697923 -0.314049423</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 331 -0.0622918196</internalNodes>
            <leafValues>0.329586446 -0.0408318453</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 159 0.0300339554</internalNodes>
            <leafValues>0.0590571873 -0.334024459</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 85 0.00538976816</internalNodes>
            <leafValues>0.0225499943 -0.720144272</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 95 0.0202470906</internalNodes>
            <leafValues>0.0468144789 -0.304211378</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 19 0.177438244</internalNodes>
            <leafValues>-0.197476462 0.128228292</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.436844856</internalNodes>
            <leafValues>0.0470151566 -0.125771478</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 282 0.00545238657</internalNodes>
            <leafValues>-0.044364959 0.358499855</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 383 0.00548536656</internalNodes>
            <leafValues>0.0408034176 -0.407829642</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 252 -0.0261557121</internalNodes>
            <leafValues>0.255037934 -0.0393614247</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 74 0.0347241908</internalNodes>
            <leafValues>-0.117519937 0.209521204</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 83 -0.0493677221</internalNodes>
            <leafValues>0.233908236 -0.0685948357</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 356 -0.0170844793</internalNodes>
            <leafValues>0.181601256 -0.124319009</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 357 0.00465668878</internalNodes>
            <leafValues>-0.05527585 0.227199793</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 184 -0.0739841163</internalNodes>
            <leafValues>0.354405433 -0.0313789994</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 323 0.0254367366</internalNodes>
            <leafValues>-0.0983122587 0.190627903</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 352 0.0289457906</internalNodes>
            <leafValues>-0.067426376 0.18895711</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 254 0.060604997</internalNodes>
            <leafValues>-0.0537705012 0.24335894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 116 0.0828777477</internalNodes>
            <leafValues>-0.0987061784 0.234107018</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 18 0.0670961663</internalNodes>
            <leafValues>-0.0570701361 0.200686857</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 -0.0235181022</internalNodes>
            <leafValues>-0.341845095 0.0417896658</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 285 0.0103230206</internalNodes>
            <leafValues>-0.0867844 0.146129608</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 336 -0.00706136739</internalNodes>
            <leafValues>0.181755915 -0.053791225</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 214 0.000921960454</internalNodes>
            <leafValues>-0.102112934 0.133573875</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 -0.0284552835</internalNodes>
            <leafValues>0.222604379 -0.0414137393</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 378 -0.00365291326</internalNodes>
            <leafValues>-0.303194821 0.0492730215</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 63 0.00835301261</internalNodes>
            <leafValues>0.0234521888 -0.598192275</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 202 0.0534381717</internalNodes>
            <leafValues>-0.117426693 0.163914636</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 265 0.0324548297</internalNodes>
            <leafValues>-0.0453368165 0.178331241</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 126 0.0217616595</internalNodes>
            <leafValues>-0.0995433405 0.124091685</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 330 -0.00269268476</internalNodes>
            <leafValues>0.203230843 -0.10097599</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 317 -0.102129161</internalNodes>
            <leafValues>-0.812158465 0.0143307224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 263 0.00925432425</internalNodes>
            <leafValues>-0.0470913425 0.286165476</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 113 -0.00507287309</internalNodes>
            <leafValues>-0.564207494 0.0220865309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 377 0.00175037771</internalNodes>
            <leafValues>0.0705819726 -0.135211438</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 218 0.00318006007</internalNodes>
            <leafValues>0.0531860553 -0.222376838</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 64 -0.0331102274</internalNodes>
            <leafValues>-0.798144579 0.0130373714</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 194 -0.0126209958</internalNodes>
            <leafValues>0.194469437 -0.0454995185</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 372 -0.00685518468</internalNodes>
            <leafValues>0.128021032 -0.111921914</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 365 -0.0859734565</internalNodes>
            <leafValues>-0.486050904 0.0255549829</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 383 -0.00818642974</internalNodes>
            <leafValues>-0.553223789 0.0177896339</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 97 -0.025049543</internalNodes>
            <leafValues>0.18008548 -0.048513256</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 27 -0.0264835786</internalNodes>
            <leafValues>-0.47231701 0.0232276544</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 212 -0.0867554918</internalNodes>
            <leafValues>-0.433774829 0.0235189646</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 96 0.0342701748</internalNodes>
            <leafValues>-0.123238511 0.132373855</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 59 0.00683192536</internalNodes>
            <leafValues>-0.063562572 0.164281562</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 319 0.0335235186</internalNodes>
            <leafValues>-0.112839036 0.107835762</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 131 -0.070393987</internalNodes>
            <leafValues>0.341194183 -0.0269515198</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 87 -0.0277942736</internalNodes>
            <leafValues>0.188643157 -0.0408008657</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 198 0.00647540903</internalNodes>
            <leafValues>-0.127424613 0.123353966</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.436844856</internalNodes>
            <leafValues>0.0222433712 -0.0631217137</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 329 0.0434592962</internalNodes>
            <leafValues>-0.0776516125 0.112699352</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 293 0.0149770537</internalNodes>
            <leafValues>-0.106891222 0.13310352</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 255 -0.0563218109</internalNodes>
            <leafValues>0.294627368 -0.0303337406</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 185 0.0399391279</internalNodes>
            <leafValues>-0.0469607413 0.182687432</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 271 -0.0974310711</internalNodes>
            <leafValues>0.357592613 -0.0230893008</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 219 0.0545987859</internalNodes>
            <leafValues>-0.0871961415 0.164919838</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 43 -0.0175428279</internalNodes>
            <leafValues>-0.452642977 0.0233702101</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 183 -0.0559439212</internalNodes>
            <leafValues>0.154302076 -0.0372810252</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 341 0.0101004001</internalNodes>
            <leafValues>0.0239759013 -0.432980299</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 117 -0.0269978568</internalNodes>
            <leafValues>-0.541964054 0.0171963461</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 109 0.0262440108</internalNodes>
            <leafValues>-0.0244693439 0.335510969</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 211 -0.0235591829</internalNodes>
            <leafValues>-0.738625288 0.0148479352</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 234 -0.10514801</internalNodes>
            <leafValues>0.37952283 -0.0215841196</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 324 0.203256965</internalNodes>
            <leafValues>0.0200432893 -0.548436821</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 175 -0.0832868442</internalNodes>
            <leafValues>0.305128843 -0.0300231706</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 0.0441231579</internalNodes>
            <leafValues>-0.0741547272 0.207302943</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.14791967</internalNodes>
            <leafValues>0.0602710955 -0.0755586848</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 308 0.0859248042</internalNodes>
            <leafValues>-0.0352739431 0.194239959</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 395 -0.0108599877</internalNodes>
            <leafValues>-0.157576084 0.0625947043</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 56 0.033031445</internalNodes>
            <leafValues>-0.144239962 0.101135261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 360 0.00208164426</internalNodes>
            <leafValues>-0.0404402055 0.222229958</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 375 0.0133297024</internalNodes>
            <leafValues>0.0176186245 -0.536906481</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 147 -0.0119324867</internalNodes>
            <leafValues>0.121308133 -0.0469197966</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 107 0.0306807123</internalNodes>
            <leafValues>-0.0567086153 0.144306883</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 58 0.114702761</internalNodes>
            <leafValues>0.0174985398 -0.511202693</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 -0.0115228221</internalNodes>
            <leafValues>-0.239760026 0.0395287424</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 235 0.0899157226</internalNodes>
            <leafValues>-0.100499399 0.0950608775</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 90 0.0194516946</internalNodes>
            <leafValues>-0.0930336416 0.118239857</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 8 0.0787680149</internalNodes>
            <leafValues>-0.0348911993 0.207551643</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 348 -0.00706590759</internalNodes>
            <leafValues>0.12766397 -0.0906473175</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 3 0.00662476476</internalNodes>
            <leafValues>0.0592544265 -0.174406677</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 345 0.00748072052</internalNodes>
            <leafValues>0.017724799 -0.488150418</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 146 0.0171133894</internalNodes>
            <leafValues>-0.0342431106 0.193008229</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 136 0.173855528</internalNodes>
            <leafValues>0.0092711607 -0.484719813</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 6 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.40115392</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 34 0.539635479</internalNodes>
            <leafValues>-0.280587047 0.735041261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 118 0.115707174</internalNodes>
            <leafValues>-0.30476585 0.284190953</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 105 -0.0747627839</internalNodes>
            <leafValues>0.222254679 -0.266790181</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.389552504</internalNodes>
            <leafValues>-0.209804609 0.223539606</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 174 -0.237056673</internalNodes>
            <leafValues>0.438893557 -0.0599582754</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 80 0.0117646754</internalNodes>
            <leafValues>0.0862492397 -0.370469689</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 264 -0.0970372707</internalNodes>
            <leafValues>0.365733415 -0.0510648564</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 393 0.0284832548</internalNodes>
            <leafValues>0.0538146831 -0.456273139</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 125 0.0434563681</internalNodes>
            <leafValues>-0.0770416781 0.388983041</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 0.0116293617</internalNodes>
            <leafValues>0.0685302392 -0.331861377</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 30 0.0182827469</internalNodes>
            <leafValues>0.0691568181 -0.303645194</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 38 0.0458846651</internalNodes>
            <leafValues>-0.122288279 0.229811281</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 246 -0.0310914908</internalNodes>
            <leafValues>0.227013737 -0.0661499426</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 278 0.027912898</internalNodes>
            <leafValues>-0.0443525054 0.352614015</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 258 -0.00982519891</internalNodes>
            <leafValues>-0.297403067 0.0624223389</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 217 0.00883240812</internalNodes>
            <leafValues>-0.131815478 0.156791717</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 287 0.0765613094</internalNodes>
            <leafValues>-0.0300874226 0.310540318</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 332 -0.0773127228</internalNodes>
            <leafValues>0.198598951 -0.138503119</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.539635479</internalNodes>
            <leafValues>0.0141778672 -0.070062317</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 303 -0.460951924</internalNodes>
            <leafValues>-0.516793489 0.0232902262</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 160 -0.00703142583</internalNodes>
            <leafValues>-0.246832862 0.0645455196</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 4 -0.0225176252</internalNodes>
            <leafValues>-0.293275714 0.0528087504</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 133 -0.0278174747</internalNodes>
            <leafValues>0.266788393 -0.0331455506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 129 0.0117975818</internalNodes>
            <leafValues>-0.154839396 0.147230059</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 358 0.0228742771</internalNodes>
            <leafValues>-0.0352787487 0.244845271</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 351 0.0204974227</internalNodes>
            <leafValues>-0.0362727679 0.323726177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 286 0.0169282574</internalNodes>
            <leafValues>-0.112146705 0.150113896</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 144 -0.0391215794</internalNodes>
            <leafValues>0.199697822 -0.0630865768</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 257 0.0115632797</internalNodes>
            <leafValues>-0.108757578 0.157660022</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 367 0.00581080001</internalNodes>
            <leafValues>0.0582484379 -0.244933218</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 149 -0.0269737802</internalNodes>
            <leafValues>0.178952292 -0.0516781732</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 124 0.0735458136</internalNodes>
            <leafValues>0.0157923773 -0.764728665</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 9 -0.12206611</internalNodes>
            <leafValues>-0.198604375 0.0639969707</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 231 -0.0746175572</internalNodes>
            <leafValues>0.291861594 -0.0261054989</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 26 0.0484333187</internalNodes>
            <leafValues>-0.0679096878 0.176751122</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 89 0.00525168655</internalNodes>
            <leafValues>0.0200053565 -0.603227317</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 98 0.0159334838</internalNodes>
            <leafValues>0.0123111 -0.726418138</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 390 0.00615950488</internalNodes>
            <leafValues>0.0465021357 -0.246055827</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 337 0.0469905585</internalNodes>
            <leafValues>-0.0209539123 0.327476919</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 99 -0.00585185224</internalNodes>
            <leafValues>0.142197698 -0.0995878428</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.539635479</internalNodes>
            <leafValues>0.00429385342 -0.022515377</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 150 -0.0184085742</internalNodes>
            <leafValues>0.172981262 -0.0402203389</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 224 0.00982450135</internalNodes>
            <leafValues>-0.046612978 0.24507302</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 276 0.0330084004</internalNodes>
            <leafValues>-0.0364212766 0.221204728</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 261 -0.0167836007</internalNodes>
            <leafValues>0.15918918 -0.0800105929</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 380 0.00370477606</internalNodes>
            <leafValues>0.0490686521 -0.228755653</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 94 0.0156553015</internalNodes>
            <leafValues>-0.0339301825 0.253064334</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 62 0.012557921</internalNodes>
            <leafValues>0.0231645759 -0.427943915</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 297 0.0174383111</internalNodes>
            <leafValues>0.0333408564 -0.301246315</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 155 0.0482120477</internalNodes>
            <leafValues>-0.0751395449 0.181383148</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 -0.0152875781</internalNodes>
            <leafValues>0.14857088 -0.0409371965</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 275 0.0104594622</internalNodes>
            <leafValues>-0.11338792 0.110650815</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 232 0.102054231</internalNodes>
            <leafValues>-0.0278700348 0.426063597</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 310 0.0507445745</internalNodes>
            <leafValues>-0.0358657464 0.169360206</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 370 -0.0490906611</internalNodes>
            <leafValues>-0.526170015 0.0177970268</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 373 -0.0135075971</internalNodes>
            <leafValues>0.19282867 -0.0569585897</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 369 0.0104022995</internalNodes>
            <leafValues>-0.0322017111 0.206357181</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 346 -0.01086378</internalNodes>
            <leafValues>-0.413784653 0.0232683029</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 374 0.0433715284</internalNodes>
            <leafValues>0.0115410108 -0.685040593</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 296 0.00958136003</internalNodes>
            <leafValues>0.0162738785 -0.514662743</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 326 0.0302200243</internalNodes>
            <leafValues>0.0100121368 -0.76057446</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 387 0.00606876379</internalNodes>
            <leafValues>0.0206147414 -0.380734414</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00505065266</internalNodes>
            <leafValues>-0.345125288 0.0248833913</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 46 0.16469714</internalNodes>
            <leafValues>0.047974024 -0.183738515</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 13 0.00981136411</internalNodes>
            <leafValues>-0.154133856 0.083002381</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 77 -0.320003003</internalNodes>
            <leafValues>-0.350797325 0.031483274</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 316 -0.0381845571</internalNodes>
            <leafValues>-0.436470389 0.0217451379</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 -0.0290725268</internalNodes>
            <leafValues>0.126103416 -0.0421757363</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 322 -0.00123081135</internalNodes>
            <leafValues>0.117708854 -0.0795593411</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 11 -0.00674707489</internalNodes>
            <leafValues>-0.695163548 0.0127632199</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 91 -0.00543720741</internalNodes>
            <leafValues>0.139447197 -0.0804687962</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 34 0.539635479</internalNodes>
            <leafValues>0.00805498101 -0.0486540459</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 178 0.073270373</internalNodes>
            <leafValues>0.0149410469 -0.520637572</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 215 0.00019599279</internalNodes>
            <leafValues>0.0724364966 -0.119947173</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 110 -0.00105438265</internalNodes>
            <leafValues>-0.174093172 0.0586356744</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 57 -0.0268264227</internalNodes>
            <leafValues>-0.386317074 0.0202828534</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 191 -0.127204567</internalNodes>
            <leafValues>0.367774457 -0.0192696247</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 10 0.185340479</internalNodes>
            <leafValues>0.0522848107 -0.186494425</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 340 -0.00187502929</internalNodes>
            <leafValues>0.142882526 -0.0553846024</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 313 -0.0785155818</internalNodes>
            <leafValues>-0.375440627 0.0173475035</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 206 -0.0199604761</internalNodes>
            <leafValues>0.170625195 -0.056391567</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 52 -0.00464532943</internalNodes>
            <leafValues>0.11988312 -0.0821235999</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 147 -0.0112921856</internalNodes>
            <leafValues>0.113893941 -0.0444178469</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 213 0.000567458279</internalNodes>
            <leafValues>-0.0974456295 0.0924696177</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 286 -0.0300186686</internalNodes>
            <leafValues>0.15181306 -0.0444552973</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 294 -0.000615499855</internalNodes>
            <leafValues>0.118579365 -0.077681683</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 112 0.00212938292</internalNodes>
            <leafValues>0.0609539747 -0.160182551</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 282 -0.00258686789</internalNodes>
            <leafValues>0.152888626 -0.0400611758</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 47 -0.00592578435</internalNodes>
            <leafValues>-0.707954049 0.0117542828</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 304 0.0395575538</internalNodes>
            <leafValues>-0.0381265804 0.152103528</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 6 -0.0104651768</internalNodes>
            <leafValues>-0.421556026 0.0204614643</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 325 -0.054085128</internalNodes>
            <leafValues>0.168538526 -0.032598123</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 44 -0.0104551222</internalNodes>
            <leafValues>-0.644248605 0.0122653097</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 339 0.0143316602</internalNodes>
            <leafValues>0.0141529366 -0.484105766</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 290 -0.00754783722</internalNodes>
            <leafValues>-0.662817895 0.00928506907</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 274 0.0129773607</internalNodes>
            <leafValues>-0.0416391231 0.159927458</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 384 0.0102331694</internalNodes>
            <leafValues>0.0120564448 -0.627117097</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 366 -0.0247332957</internalNodes>
            <leafValues>-0.681449294 0.00962082203</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 342 -0.0158314202</internalNodes>
            <leafValues>0.140108556 -0.0816565603</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 253 -0.0193360597</internalNodes>
            <leafValues>0.130780801 -0.0337413028</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 7 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.37830281</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>-0.256346047 0.668192506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 260 0.110256135</internalNodes>
            <leafValues>-0.217053622 0.412436068</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 247 -0.0912721008</internalNodes>
            <leafValues>0.24792403 -0.264960945</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0.0609967224</internalNodes>
            <leafValues>-0.0974951759 0.300813109</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 16 -0.0471877195</internalNodes>
            <leafValues>-0.318353951 0.0821407437</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 76 0.0183447413</internalNodes>
            <leafValues>0.0786086172 -0.300630093</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 73 0.0194208398</internalNodes>
            <leafValues>0.0434232578 -0.441637576</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 397 -0.0118580256</internalNodes>
            <leafValues>-0.310132682 0.0751374438</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 68 -0.0039314772</internalNodes>
            <leafValues>-0.247627273 0.0915167183</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 207 -0.0270939954</internalNodes>
            <leafValues>0.23897244 -0.0426288545</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 309 -0.0243560132</internalNodes>
            <leafValues>0.191025913 -0.0531049632</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 42 0.0419307351</internalNodes>
            <leafValues>-0.148593515 0.214977279</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0.00364033179 -0.0136345243</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 267 0.351865619</internalNodes>
            <leafValues>-0.0345931016 0.358613551</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 279 0.0363858156</internalNodes>
            <leafValues>-0.128954455 0.180813313</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>-0.00227890257 0.0143414475</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>-3.86443144e-09 9.83037012e-07</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>6.62808443e-17 4.19359473e-14</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 -8.5409257e-17</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.736846685</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 8 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.36569262</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 25 0.65324682</internalNodes>
            <leafValues>-0.31608808 0.616880894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 260 0.107723162</internalNodes>
            <leafValues>-0.212192222 0.374695033</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 145 -0.0902757943</internalNodes>
            <leafValues>0.175500438 -0.28429082</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 230 -0.186678588</internalNodes>
            <leafValues>0.385395139 -0.0515812002</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.926777542</internalNodes>
            <leafValues>-0.0509860851 0.743311942</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 169 0.692207575</internalNodes>
            <leafValues>-0.0352472663 0.476596564</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 0.0504518077</internalNodes>
            <leafValues>0.0597851463 -0.375652224</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 7 -0.0252827108</internalNodes>
            <leafValues>-0.34077248 0.0663976371</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 301 0.00530986162</internalNodes>
            <leafValues>-0.0927138552 0.219299689</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 112 0.00700219115</internalNodes>
            <leafValues>0.0525730178 -0.368911564</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 135 0.00749096414</internalNodes>
            <leafValues>-0.102940872 0.226207584</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 243 0.00736222789</internalNodes>
            <leafValues>-0.0606859885 0.251639009</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 361 -0.031645406</internalNodes>
            <leafValues>0.147580892 -0.0949617699</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 277 -0.0335566886</internalNodes>
            <leafValues>0.3055664 -0.0329794884</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 380 -0.00432498613</internalNodes>
            <leafValues>-0.249121338 0.06121438</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 199 0.0102412263</internalNodes>
            <leafValues>-0.0579131022 0.156859472</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 102 0.0229120553</internalNodes>
            <leafValues>-0.0740798041 0.153620869</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 227 0.0088084694</internalNodes>
            <leafValues>-0.0941399187 0.157506898</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.65324682</internalNodes>
            <leafValues>0.0101343729 -0.0328502506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 69 0.00863854401</internalNodes>
            <leafValues>0.0388968475 -0.344027847</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 379 0.00335218851</internalNodes>
            <leafValues>0.038991861 -0.295448273</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 37 0.0383511633</internalNodes>
            <leafValues>0.0231384188 -0.456883878</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 55 0.254629642</internalNodes>
            <leafValues>0.0206224546 -0.393806338</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 21 -0.014910806</internalNodes>
            <leafValues>-0.194553837 0.0519068949</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 335 -0.00957244169</internalNodes>
            <leafValues>0.116948999 -0.14174518</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.65324682</internalNodes>
            <leafValues>0.0146941366 -0.0512149185</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 252 -0.0226476248</internalNodes>
            <leafValues>0.20409821 -0.0340091959</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 396 -0.0191998202</internalNodes>
            <leafValues>-0.230956659 0.0591962859</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 166 0.0170338787</internalNodes>
            <leafValues>-0.0832301453 0.14879173</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 173 -0.137112156</internalNodes>
            <leafValues>0.230960354 -0.0308452286</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 279 0.0341596417</internalNodes>
            <leafValues>-0.102370262 0.127892658</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 289 -0.014286058</internalNodes>
            <leafValues>0.176679775 -0.0504839122</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 177 0.0136354938</internalNodes>
            <leafValues>-0.122522429 0.16838634</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.65324682</internalNodes>
            <leafValues>0.0183724891 -0.0635519847</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 103 -0.0405089222</internalNodes>
            <leafValues>0.248543322 -0.027605962</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 94 0.0132334847</internalNodes>
            <leafValues>-0.0411574766 0.214079246</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 32 -0.0303343572</internalNodes>
            <leafValues>0.140748546 -0.0408534147</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 15 -0.418028563</internalNodes>
            <leafValues>-0.655892849 0.0153256943</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 122 0.0337432288</internalNodes>
            <leafValues>0.00992597267 -0.777981997</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 180 0.326116502</internalNodes>
            <leafValues>0.0216418598 -0.400995702</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 154 0.109508604</internalNodes>
            <leafValues>0.0297825709 -0.326194227</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 132 -0.00622974057</internalNodes>
            <leafValues>-0.726518571 0.010271159</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 242 0.00425151829</internalNodes>
            <leafValues>-0.0288482662 0.195172191</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 156 -0.0158770625</internalNodes>
            <leafValues>0.108543165 -0.105042741</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 327 0.0363527872</internalNodes>
            <leafValues>-0.0775228217 0.0906853601</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 328 -0.0398876667</internalNodes>
            <leafValues>0.25843823 -0.0256111603</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 23 0.050644774</internalNodes>
            <leafValues>-0.141454577 0.0989473984</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 45 -0.0443436988</internalNodes>
            <leafValues>0.317883253 -0.0223756377</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 0.00328102405</internalNodes>
            <leafValues>0.0451640114 -0.2214607</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 12 -0.0034124977</internalNodes>
            <leafValues>-0.25703007 0.0414420888</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 125 -0.0126619684</internalNodes>
            <leafValues>0.211316198 -0.0297377706</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 81 0.0173923075</internalNodes>
            <leafValues>-0.029658217 0.229424968</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 359 -0.0131816501</internalNodes>
            <leafValues>0.119701378 -0.101473406</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 350 -0.0205831211</internalNodes>
            <leafValues>0.193663552 -0.0481748171</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 273 -0.0259194579</internalNodes>
            <leafValues>0.167749152 -0.0405757539</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 239 0.0628207624</internalNodes>
            <leafValues>-0.0330788083 0.164078653</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 349 -0.00476134336</internalNodes>
            <leafValues>0.140414909 -0.0962536335</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 25 0.65324682</internalNodes>
            <leafValues>0.0145571493 -0.0505883917</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 318 -0.00334417517</internalNodes>
            <leafValues>-0.11002899 0.06570521</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 67 -0.00423286296</internalNodes>
            <leafValues>-0.315472066 0.0269847978</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 108 0.000956922595</internalNodes>
            <leafValues>-0.0817952752 0.0884885713</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 392 -0.026497975</internalNodes>
            <leafValues>-0.476583749 0.0183550455</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 371 0.0119415196</internalNodes>
            <leafValues>-0.0548777878 0.0880555585</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 152 0.0119521637</internalNodes>
            <leafValues>0.0100331791 -0.696540117</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 17 0.337732583</internalNodes>
            <leafValues>0.010898157 -0.570549071</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 209 -0.0446711518</internalNodes>
            <leafValues>0.209618792 -0.0219243877</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 364 0.0120334905</internalNodes>
            <leafValues>0.0160988215 -0.447911739</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 208 0.00266503217</internalNodes>
            <leafValues>-0.0787297636 0.150493398</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 51 0.519841611</internalNodes>
            <leafValues>0.023378104 -0.118048541</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 248 -0.018979758</internalNodes>
            <leafValues>0.193778843 -0.0256154966</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 170 0.0698092878</internalNodes>
            <leafValues>0.0152929761 -0.426144987</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 1 0.00161011354</internalNodes>
            <leafValues>0.0568474978 -0.129794419</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 172 0.0233905055</internalNodes>
            <leafValues>-0.0654384792 0.143165648</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 229 0.000348336442</internalNodes>
            <leafValues>0.104560256 -0.0487978309</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 79 0.0720987841</internalNodes>
            <leafValues>-0.153782785 0.0664528832</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 193 0.0731667429</internalNodes>
            <leafValues>-0.0246856213 0.202379063</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 347 -0.0135012968</internalNodes>
            <leafValues>-0.364867955 0.0186915789</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 304 -0.0331043378</internalNodes>
            <leafValues>0.112033047 -0.0685857683</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 233 -0.0576160438</internalNodes>
            <leafValues>-0.160600215 0.0574175566</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 20 0.0452162065</internalNodes>
            <leafValues>-0.0916962028 0.110352412</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 120 0.00183061464</internalNodes>
            <leafValues>0.0884907097 -0.0474801846</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 41 -0.0320195816</internalNodes>
            <leafValues>0.132268354 -0.0519376509</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 35 0.0485354327</internalNodes>
            <leafValues>0.0127186514 -0.561123133</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 391 0.0140569052</internalNodes>
            <leafValues>0.0160218589 -0.39948687</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 343 -0.00121585641</internalNodes>
            <leafValues>0.14113605 -0.0523816906</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 258 -0.0137588866</internalNodes>
            <leafValues>-0.245181918 0.0327615216</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 320 -0.0100225946</internalNodes>
            <leafValues>-0.692950785 0.00903339684</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 29 -0.0221110899</internalNodes>
            <leafValues>-0.258111179 0.0250719935</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 157 0.000134056958</internalNodes>
            <leafValues>-0.0972226337 0.0687454417</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 111 0.0152860871</internalNodes>
            <leafValues>0.0303468723 -0.239806324</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 39 -0.0147493146</internalNodes>
            <leafValues>-0.598459005 0.00957454275</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 288 -0.0138605451</internalNodes>
            <leafValues>0.131088182 -0.0329265557</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 283 0.000609259354</internalNodes>
            <leafValues>0.0588508174 -0.104690574</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 127 -0.102592304</internalNodes>
            <leafValues>0.186356723 -0.0289935898</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 82 -0.0377825648</internalNodes>
            <leafValues>0.142315403 -0.0467983782</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 260 0.107723162</internalNodes>
            <leafValues>0.0335157551 -0.0637886599</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 222 -0.00168305996</internalNodes>
            <leafValues>0.114810832 -0.0729279071</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 201 0.0014154599</internalNodes>
            <leafValues>-0.0727298036 0.102237619</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 245 0.0258030705</internalNodes>
            <leafValues>-0.0465736501 0.130447894</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 292 -0.016074853</internalNodes>
            <leafValues>0.142745391 -0.0425956845</leafValues>
          </_>
        </weakClassifiers>
      </_>
      <!-- stage 9 -->
      <_>
        <maxWeakCount>100</maxWeakCount>
        <stageThreshold>-1.24800897</stageThreshold>
        <weakClassifiers>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>-0.261496514 0.66748172</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 223 0.0601204894</internalNodes>
            <leafValues>-0.253209382 0.310410261</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 106 -0.0287264604</internalNodes>
            <leafValues>0.143101752 -0.338233501</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 258 0.0104432805</internalNodes>
            <leafValues>0.0580691323 -0.386022359</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 358 -0.0548868366</internalNodes>
            <leafValues>0.228051081 -0.0872472301</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 164 0.058418531</internalNodes>
            <leafValues>-0.0814192742 0.227357402</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 119 0.0138763776</internalNodes>
            <leafValues>-0.103600614 0.181607082</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 203 0.0596430041</internalNodes>
            <leafValues>-0.033736065 0.332633823</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 318 0.00628582528</internalNodes>
            <leafValues>0.0637200847 -0.268613011</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 2 0.0149081619</internalNodes>
            <leafValues>0.0515581258 -0.304170072</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 158 0.0242371485</internalNodes>
            <leafValues>0.0517792404 -0.295387357</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 202 0.0825330839</internalNodes>
            <leafValues>-0.120206483 0.233694673</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0.00417793216 -0.012671506</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>2.44412721e-08 -6.77854246e-07</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 9.84810479e-15</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>-6.80786849e-17 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>6.80786849e-17 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>-6.80786849e-17 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>6.80786849e-17 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
          </_>
          <_>
            <internalNodes>0 -1 24 0.647853911</internalNodes>
            <leafValues>0 0</leafValues>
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
          <_>0 0 2 6 -1</_>
          <_>0 0 1 3 2</_>
          <_>1 3 1 3 2</_>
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
          <_>0 0 2 6 -1</_>
          <_>0 3 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 2 9 -1</_>
          <_>0 3 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 12 1 -1</_>
          <_>4 0 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 8 2 -1</_>
          <_>0 0 4 1 2</_>
          <_>4 1 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 12 2 -1</_>
          <_>4 0 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 0 6 9 -1</_>
          <_>0 3 6 3 3</_>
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
          <_>0 0 12 12 -1</_>
          <_>6 0 6 12 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 3 1 -1</_>
          <_>1 1 1 1 3</_>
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
          <_>0 1 8 6 -1</_>
          <_>4 1 4 6 2</_>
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
          <_>0 1 10 18 -1</_>
          <_>0 1 5 9 2</_>
          <_>5 10 5 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 12 3 -1</_>
          <_>6 1 6 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 1 6 12 -1</_>
          <_>0 7 6 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 6 18 -1</_>
          <_>2 2 2 18 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 12 9 -1</_>
          <_>4 2 4 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 2 11 9 -1</_>
          <_>0 5 11 3 3</_>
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
          <_>0 4 6 14 -1</_>
          <_>2 4 2 14 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 6 6 -1</_>
          <_>3 4 3 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 4 12 10 -1</_>
          <_>4 4 4 10 3</_>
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
          <_>0 4 9 6 -1</_>
          <_>0 6 9 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 9 -1</_>
          <_>0 8 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 8 -1</_>
          <_>0 9 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 10 -1</_>
          <_>0 10 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 1 14 -1</_>
          <_>0 12 1 7 2</_>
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
          <_>0 5 9 4 -1</_>
          <_>3 5 3 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 9 5 -1</_>
          <_>3 5 3 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 12 8 -1</_>
          <_>4 5 4 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 5 12 3 -1</_>
          <_>0 6 12 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 1 3 -1</_>
          <_>0 7 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 6 1 12 -1</_>
          <_>0 10 1 4 3</_>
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
          <_>0 6 12 1 -1</_>
          <_>4 6 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 4 10 -1</_>
          <_>0 7 2 5 2</_>
          <_>2 12 2 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 6 2 -1</_>
          <_>3 7 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 7 5 3 -1</_>
          <_>0 8 5 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 3 1 -1</_>
          <_>1 8 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 4 8 -1</_>
          <_>2 8 2 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 8 12 11 -1</_>
          <_>6 8 6 11 2</_>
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
          <_>0 9 1 4 -1</_>
          <_>0 11 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 6 2 -1</_>
          <_>2 9 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 6 3 -1</_>
          <_>2 9 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 9 12 11 -1</_>
          <_>4 9 4 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 3 6 -1</_>
          <_>1 10 1 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 6 1 -1</_>
          <_>3 10 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 6 7 -1</_>
          <_>3 10 3 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 10 6 10 -1</_>
          <_>3 10 3 10 2</_>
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
          <_>0 11 3 8 -1</_>
          <_>1 11 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 11 4 7 -1</_>
          <_>2 11 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 11 11 2 -1</_>
          <_>0 12 11 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 12 1 6 -1</_>
          <_>0 14 1 2 3</_>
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
          <_>0 13 4 3 -1</_>
          <_>0 14 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 14 2 3 -1</_>
          <_>0 15 2 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 15 9 3 -1</_>
          <_>0 16 9 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 16 1 4 -1</_>
          <_>0 18 1 2 2</_>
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
          <_>0 17 12 1 -1</_>
          <_>4 17 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 9 3 -1</_>
          <_>0 18 9 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 17 12 2 -1</_>
          <_>0 18 12 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>0 18 4 2 -1</_>
          <_>2 18 2 2 2</_>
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
          <_>0 19 8 1 -1</_>
          <_>4 19 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 4 10 -1</_>
          <_>1 0 2 5 2</_>
          <_>3 5 2 5 2</_>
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
          <_>1 0 10 2 -1</_>
          <_>6 0 5 2 2</_>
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
          <_>1 0 11 10 -1</_>
          <_>1 5 11 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 0 11 18 -1</_>
          <_>1 6 11 6 3</_>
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
          <_>1 1 8 2 -1</_>
          <_>1 2 8 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 1 8 6 -1</_>
          <_>1 3 8 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 6 10 -1</_>
          <_>3 2 2 10 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 2 9 8 -1</_>
          <_>4 2 3 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 3 1 3 -1</_>
          <_>1 4 1 1 3</_>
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
          <_>1 4 4 8 -1</_>
          <_>1 4 2 4 2</_>
          <_>3 8 2 4 2</_>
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
          <_>1 5 1 3 -1</_>
          <_>1 6 1 1 3</_>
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
          <_>1 6 3 4 -1</_>
          <_>2 6 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 6 4 11 -1</_>
          <_>3 6 2 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 7 4 12 -1</_>
          <_>3 7 2 12 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 8 2 3 -1</_>
          <_>2 8 1 3 2</_>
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
          <_>1 9 4 6 -1</_>
          <_>1 11 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 10 1 4 -1</_>
          <_>1 12 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 10 3 8 -1</_>
          <_>2 10 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 10 4 6 -1</_>
          <_>1 13 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 11 9 6 -1</_>
          <_>4 11 3 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 6 3 -1</_>
          <_>3 12 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 9 2 -1</_>
          <_>4 12 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 12 9 8 -1</_>
          <_>4 12 3 8 3</_>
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
          <_>1 12 10 8 -1</_>
          <_>1 16 10 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 13 6 5 -1</_>
          <_>3 13 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 15 2 4 -1</_>
          <_>2 15 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 16 11 3 -1</_>
          <_>1 17 11 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 18 2 2 -1</_>
          <_>2 18 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 18 6 2 -1</_>
          <_>3 18 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 18 11 2 -1</_>
          <_>1 19 11 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 19 3 1 -1</_>
          <_>2 19 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>1 19 4 1 -1</_>
          <_>3 19 2 1 2</_>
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
          <_>2 1 2 12 -1</_>
          <_>2 1 1 6 2</_>
          <_>3 7 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 7 4 -1</_>
          <_>2 4 7 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 7 12 -1</_>
          <_>2 6 7 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 2 8 3 -1</_>
          <_>2 3 8 1 3</_>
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
          <_>2 4 3 11 -1</_>
          <_>3 4 1 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 9 1 -1</_>
          <_>5 4 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 3 8 -1</_>
          <_>2 8 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 4 5 9 -1</_>
          <_>2 7 5 3 3</_>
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
          <_>2 5 2 8 -1</_>
          <_>3 5 1 8 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 5 6 5 -1</_>
          <_>4 5 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 5 9 3 -1</_>
          <_>5 5 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 2 2 -1</_>
          <_>2 6 1 1 2</_>
          <_>3 7 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 6 6 2 -1</_>
          <_>4 6 2 2 3</_>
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
          <_>3 7 1 2 2</_>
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
          <_>2 7 6 8 -1</_>
          <_>4 7 2 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 9 6 6 -1</_>
          <_>2 11 6 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 2 2 -1</_>
          <_>3 10 1 2 2</_>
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
          <_>2 10 6 1 -1</_>
          <_>4 10 2 1 3</_>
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
          <_>2 10 9 2 -1</_>
          <_>5 10 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 4 9 -1</_>
          <_>2 13 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 10 7 10 -1</_>
          <_>2 15 7 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 4 4 -1</_>
          <_>2 11 2 2 2</_>
          <_>4 13 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 6 7 -1</_>
          <_>4 11 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 9 2 -1</_>
          <_>5 11 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 11 8 4 -1</_>
          <_>2 11 4 2 2</_>
          <_>6 13 4 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 12 6 4 -1</_>
          <_>4 12 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 12 9 8 -1</_>
          <_>2 16 9 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 13 3 1 -1</_>
          <_>3 13 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 13 4 6 -1</_>
          <_>2 13 2 3 2</_>
          <_>4 16 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 14 10 6 -1</_>
          <_>7 14 5 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 15 9 3 -1</_>
          <_>5 15 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 15 6 4 -1</_>
          <_>2 17 6 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 16 2 4 -1</_>
          <_>3 16 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 18 9 2 -1</_>
          <_>5 18 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>2 18 10 2 -1</_>
          <_>7 18 5 2 2</_>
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
          <_>3 0 6 11 -1</_>
          <_>5 0 2 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 6 17 -1</_>
          <_>5 0 2 17 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 0 5 6 -1</_>
          <_>3 3 5 3 2</_>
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
          <_>3 0 6 18 -1</_>
          <_>3 6 6 6 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 1 12 -1</_>
          <_>3 5 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 6 13 -1</_>
          <_>5 1 2 13 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 1 6 10 -1</_>
          <_>3 6 6 5 2</_>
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
          <_>3 2 3 15 -1</_>
          <_>4 2 1 15 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 6 4 -1</_>
          <_>5 2 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 5 6 -1</_>
          <_>3 4 5 2 3</_>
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
          <_>3 2 7 15 -1</_>
          <_>3 7 7 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 2 8 6 -1</_>
          <_>3 4 8 2 3</_>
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
          <_>3 3 2 7 -1</_>
          <_>4 3 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 3 14 -1</_>
          <_>4 3 1 14 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 5 12 -1</_>
          <_>3 7 5 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 3 9 12 -1</_>
          <_>3 9 9 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 4 4 -1</_>
          <_>3 4 2 2 2</_>
          <_>5 6 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 6 4 -1</_>
          <_>5 4 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 4 9 6 -1</_>
          <_>6 4 3 6 3</_>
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
          <_>3 5 1 12 -1</_>
          <_>3 9 1 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 6 12 -1</_>
          <_>5 5 2 12 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 4 9 -1</_>
          <_>3 8 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 5 7 6 -1</_>
          <_>3 7 7 2 3</_>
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
          <_>3 7 2 6 -1</_>
          <_>3 9 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 7 6 8 -1</_>
          <_>3 7 3 4 2</_>
          <_>6 11 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 9 3 -1</_>
          <_>6 8 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 3 12 -1</_>
          <_>3 14 3 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 5 3 -1</_>
          <_>3 9 5 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 6 6 -1</_>
          <_>3 10 6 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 7 12 -1</_>
          <_>3 12 7 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 8 9 6 -1</_>
          <_>3 11 9 3 2</_>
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
          <_>3 9 5 10 -1</_>
          <_>3 14 5 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 3 1 -1</_>
          <_>4 10 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 6 9 -1</_>
          <_>5 10 2 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 10 3 8 -1</_>
          <_>3 14 3 4 2</_>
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
          <_>3 11 4 8 -1</_>
          <_>3 15 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 12 4 6 -1</_>
          <_>3 12 2 3 2</_>
          <_>5 15 2 3 2</_>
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
          <_>3 13 2 1 -1</_>
          <_>4 13 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 13 6 5 -1</_>
          <_>5 13 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 13 4 6 -1</_>
          <_>3 16 4 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 14 4 3 -1</_>
          <_>3 15 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 15 6 5 -1</_>
          <_>6 15 3 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 16 2 4 -1</_>
          <_>4 16 1 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 17 4 1 -1</_>
          <_>5 17 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 17 3 3 -1</_>
          <_>3 18 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>3 18 3 2 -1</_>
          <_>4 18 1 2 3</_>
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
          <_>4 0 4 1 -1</_>
          <_>6 0 2 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 0 6 9 -1</_>
          <_>6 0 2 9 3</_>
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
          <_>4 1 6 13 -1</_>
          <_>6 1 2 13 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 3 3 -1</_>
          <_>4 2 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 3 8 -1</_>
          <_>4 5 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 4 2 -1</_>
          <_>4 2 4 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 1 5 8 -1</_>
          <_>4 5 5 4 2</_>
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
          <_>4 2 3 7 -1</_>
          <_>5 2 1 7 3</_>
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
          <_>4 3 4 15 -1</_>
          <_>4 8 4 5 3</_>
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
          <_>4 4 3 6 -1</_>
          <_>4 7 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 3 12 -1</_>
          <_>4 10 3 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 4 6 6 -1</_>
          <_>4 6 6 2 3</_>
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
          <_>4 5 6 6 -1</_>
          <_>4 7 6 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 6 6 2 -1</_>
          <_>6 6 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 6 7 9 -1</_>
          <_>4 9 7 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 7 2 9 -1</_>
          <_>4 10 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 8 3 6 -1</_>
          <_>4 10 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 8 4 6 -1</_>
          <_>4 11 4 3 2</_>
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
          <_>4 9 1 4 -1</_>
          <_>4 11 1 2 2</_>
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
          <_>4 10 4 6 -1</_>
          <_>6 10 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 6 8 -1</_>
          <_>4 10 3 4 2</_>
          <_>7 14 3 4 2</_>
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
          <_>4 10 5 2 -1</_>
          <_>4 11 5 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 6 10 -1</_>
          <_>4 15 6 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 10 8 6 -1</_>
          <_>4 13 8 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 11 1 2 -1</_>
          <_>4 12 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 11 6 2 -1</_>
          <_>6 11 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 11 6 4 -1</_>
          <_>6 11 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 11 3 9 -1</_>
          <_>4 14 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 12 8 8 -1</_>
          <_>4 12 4 4 2</_>
          <_>8 16 4 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>4 19 6 1 -1</_>
          <_>7 19 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 0 3 11 -1</_>
          <_>6 0 1 11 3</_>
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
          <_>5 0 2 12 -1</_>
          <_>5 4 2 4 3</_>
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
          <_>5 0 4 6 -1</_>
          <_>5 2 4 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 1 6 17 -1</_>
          <_>7 1 2 17 3</_>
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
          <_>5 1 4 9 -1</_>
          <_>5 4 4 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 2 4 18 -1</_>
          <_>7 2 2 18 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 3 6 9 -1</_>
          <_>7 3 2 9 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 3 4 15 -1</_>
          <_>5 8 4 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 6 11 -1</_>
          <_>7 4 2 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 4 3 4 -1</_>
          <_>5 6 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 5 1 4 -1</_>
          <_>5 7 1 2 2</_>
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
          <_>5 6 6 3 -1</_>
          <_>7 6 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 6 6 2 -1</_>
          <_>5 7 6 1 2</_>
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
          <_>5 7 3 4 -1</_>
          <_>5 9 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 1 9 -1</_>
          <_>5 11 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 2 4 -1</_>
          <_>5 10 2 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 2 12 -1</_>
          <_>5 12 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 3 6 -1</_>
          <_>5 10 3 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 8 4 12 -1</_>
          <_>5 12 4 4 3</_>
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
          <_>5 9 1 6 -1</_>
          <_>5 12 1 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 10 6 2 -1</_>
          <_>7 10 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 10 2 6 -1</_>
          <_>5 12 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 10 2 9 -1</_>
          <_>5 13 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 10 3 10 -1</_>
          <_>5 15 3 5 2</_>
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
          <_>5 12 2 6 -1</_>
          <_>5 14 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 13 2 2 -1</_>
          <_>5 13 1 1 2</_>
          <_>6 14 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 13 2 6 -1</_>
          <_>5 16 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 13 6 3 -1</_>
          <_>7 13 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 14 6 6 -1</_>
          <_>5 14 3 3 2</_>
          <_>8 17 3 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 16 1 3 -1</_>
          <_>5 17 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>5 16 4 4 -1</_>
          <_>5 18 4 2 2</_>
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
          <_>7 18 2 2 3</_>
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
          <_>6 0 4 20 -1</_>
          <_>8 0 2 20 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 0 6 8 -1</_>
          <_>6 0 3 4 2</_>
          <_>9 4 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 1 6 -1</_>
          <_>6 3 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 2 9 -1</_>
          <_>6 4 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 1 6 17 -1</_>
          <_>9 1 3 17 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 2 6 7 -1</_>
          <_>8 2 2 7 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 3 6 9 -1</_>
          <_>9 3 3 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 1 9 -1</_>
          <_>6 7 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 2 12 -1</_>
          <_>6 8 2 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 4 6 14 -1</_>
          <_>8 4 2 14 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 8 4 8 -1</_>
          <_>6 8 2 4 2</_>
          <_>8 12 2 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 9 6 5 -1</_>
          <_>8 9 2 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 10 6 1 -1</_>
          <_>9 10 3 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 10 3 9 -1</_>
          <_>6 13 3 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 11 6 2 -1</_>
          <_>9 11 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>6 12 1 8 -1</_>
          <_>6 16 1 4 2</_>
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
          <_>7 0 3 10 -1</_>
          <_>8 0 1 10 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 2 20 -1</_>
          <_>8 0 1 20 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 4 3 -1</_>
          <_>9 0 2 3 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 0 4 15 -1</_>
          <_>7 5 4 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 2 1 3 -1</_>
          <_>7 3 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 2 4 12 -1</_>
          <_>7 2 2 6 2</_>
          <_>9 8 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 3 3 2 -1</_>
          <_>8 3 1 2 3</_>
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
          <_>7 3 5 10 -1</_>
          <_>7 8 5 5 2</_>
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
          <_>7 4 5 3 -1</_>
          <_>7 5 5 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 4 5 12 -1</_>
          <_>7 8 5 4 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 5 1 9 -1</_>
          <_>7 8 1 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 5 3 12 -1</_>
          <_>7 9 3 4 3</_>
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
          <_>7 6 4 12 -1</_>
          <_>7 6 2 6 2</_>
          <_>9 12 2 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 6 4 9 -1</_>
          <_>9 6 2 9 2</_>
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
          <_>7 8 4 7 -1</_>
          <_>9 8 2 7 2</_>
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
          <_>7 10 1 6 -1</_>
          <_>7 12 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 11 4 7 -1</_>
          <_>9 11 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 13 2 6 -1</_>
          <_>8 13 1 6 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 14 3 3 -1</_>
          <_>7 15 3 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>7 17 2 2 -1</_>
          <_>8 17 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 0 4 3 -1</_>
          <_>8 1 4 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 2 3 17 -1</_>
          <_>9 2 1 17 3</_>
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
          <_>8 3 2 12 -1</_>
          <_>9 3 1 12 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 4 4 2 -1</_>
          <_>8 4 2 1 2</_>
          <_>10 5 2 1 2</_>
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
          <_>8 5 3 2 -1</_>
          <_>9 5 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 5 3 8 -1</_>
          <_>9 5 1 8 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 6 2 2 -1</_>
          <_>9 6 1 2 2</_>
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
          <_>8 7 1 6 -1</_>
          <_>8 9 1 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 7 2 9 -1</_>
          <_>8 10 2 3 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 7 4 10 -1</_>
          <_>8 7 2 5 2</_>
          <_>10 12 2 5 2</_>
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
          <_>8 7 4 11 -1</_>
          <_>10 7 2 11 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 8 2 9 -1</_>
          <_>9 8 1 9 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 8 4 2 -1</_>
          <_>10 8 2 2 2</_>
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
          <_>8 9 2 7 -1</_>
          <_>9 9 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 10 2 1 -1</_>
          <_>9 10 1 1 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 10 4 5 -1</_>
          <_>10 10 2 5 2</_>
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
          <_>8 12 3 1 -1</_>
          <_>9 12 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 13 2 4 -1</_>
          <_>8 13 1 2 2</_>
          <_>9 15 1 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 13 4 7 -1</_>
          <_>10 13 2 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>8 16 3 4 -1</_>
          <_>9 16 1 4 3</_>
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
          <_>9 3 2 10 -1</_>
          <_>10 3 1 10 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 5 3 11 -1</_>
          <_>10 5 1 11 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 5 3 8 -1</_>
          <_>9 9 3 4 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 6 3 13 -1</_>
          <_>10 6 1 13 3</_>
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
          <_>9 10 3 4 -1</_>
          <_>9 12 3 2 2</_>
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
          <_>9 15 2 5 -1</_>
          <_>10 15 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 16 3 4 -1</_>
          <_>9 18 3 2 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>9 17 3 2 -1</_>
          <_>10 17 1 2 3</_>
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
          <_>10 0 2 5 -1</_>
          <_>11 0 1 5 2</_>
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
          <_>10 3 2 3 -1</_>
          <_>10 4 2 1 3</_>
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
          <_>10 7 2 2 -1</_>
          <_>10 8 2 1 2</_>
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
          <_>10 9 2 6 -1</_>
          <_>10 11 2 2 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>10 14 2 4 -1</_>
          <_>10 14 1 2 2</_>
          <_>11 16 1 2 2</_>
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
          <_>11 0 1 4 -1</_>
          <_>11 2 1 2 2</_>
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
          <_>11 2 1 12 -1</_>
          <_>11 8 1 6 2</_>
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
          <_>11 5 1 15 -1</_>
          <_>11 10 1 5 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 5 1 14 -1</_>
          <_>11 12 1 7 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 7 1 10 -1</_>
          <_>11 12 1 5 2</_>
        </rects>
        <tilted>0</tilted>
      </_>
      <_>
        <rects>
          <_>11 8 1 3 -1</_>
          <_>11 9 1 1 3</_>
        </rects>
        <tilted>0</tilted>
      </_>
    </features>
  </cascade>
</opencv_storage>
