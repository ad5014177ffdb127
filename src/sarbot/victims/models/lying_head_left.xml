<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>12</height>
  <width>40</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995000005</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>1</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>150</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>23</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.20024514</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.18385902</internalNodes>
          <leafValues>-0.941098034 0.469423413</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.0843176842</internalNodes>
          <leafValues>-0.446875662 0.72525996</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.475047529</internalNodes>
          <leafValues>-0.941379011 0.188718572</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.37926435</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 -0.0218441747</internalNodes>
          <leafValues>0.492275715 -0.443044722</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.886678755</internalNodes>
          <leafValues>-0.843006074 0.240027562</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.0292432103</internalNodes>
          <leafValues>-0.390753269 0.486714661</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.0536759384</internalNodes>
          <leafValues>-0.947178721 0.119670562</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.0198934898</internalNodes>
          <leafValues>-0.282772779 0.479498386</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.00475110579</internalNodes>
          <leafValues>0.496839434 -0.183080822</leafValues></_>
        <_>
          <internalNodes>0 -1 9 0.00840533897</internalNodes>
          <leafValues>-0.193888947 0.559353173</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.00301091745</internalNodes>
          <leafValues>0.351436675 -0.255617857</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.0144985765</internalNodes>
          <leafValues>0.272300363 -0.312665313</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.0108299488</internalNodes>
          <leafValues>0.591781557 -0.144850075</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.557783544</internalNodes>
          <leafValues>-0.904931784 0.100957468</leafValues></_>
        <_>
          <internalNodes>0 -1 14 0.0144316982</internalNodes>
          <leafValues>-0.229266241 0.446309388</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.36219215</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 15 0.015485038</internalNodes>
          <leafValues>-0.339937031 0.462078333</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0253392383</internalNodes>
          <leafValues>-0.868548691 0.129996777</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.00155706983</internalNodes>
          <leafValues>0.353999972 -0.342932194</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.00150410726</internalNodes>
          <leafValues>0.451072574 -0.218469441</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.000912680815</internalNodes>
          <leafValues>0.339489222 -0.291790187</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.287458181</internalNodes>
          <leafValues>-0.699354291 0.114378348</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.210954264</internalNodes>
          <leafValues>0.105674908 -0.680131018</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0125730354</internalNodes>
          <leafValues>-0.759277523 0.0933584943</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0102436775</internalNodes>
          <leafValues>0.349302202 -0.2335262</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.0116272261</internalNodes>
          <leafValues>-0.158891737 0.410294414</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.0025379234</internalNodes>
          <leafValues>0.417991638 -0.142482281</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.00940994546</internalNodes>
          <leafValues>0.313967526 -0.241796121</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.0266493671</internalNodes>
          <leafValues>-0.10252668 0.585991502</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.135986954</internalNodes>
          <leafValues>-0.394169301 0.166337565</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00058150792</internalNodes>
          <leafValues>-0.184542418 0.347657681</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.553220868</internalNodes>
          <leafValues>-0.795722604 0.069001548</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00669873226</internalNodes>
          <leafValues>0.303472191 -0.189051405</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.00441734726</internalNodes>
          <leafValues>0.360674679 -0.168060645</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.740284145</internalNodes>
          <leafValues>-0.93606478 0.0659605265</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00053823716</internalNodes>
          <leafValues>-0.16594252 0.343159109</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.14525497</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 35 0.00735227019</internalNodes>
          <leafValues>-0.330698073 0.397939533</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.138720036</internalNodes>
          <leafValues>0.137370735 -0.766630232</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.0668512508</internalNodes>
          <leafValues>-0.244203791 0.378421456</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0126102995</internalNodes>
          <leafValues>-0.806188107 0.111047037</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.0188999176</internalNodes>
          <leafValues>0.316836953 -0.245388657</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0104007032</internalNodes>
          <leafValues>0.516127706 -0.128157839</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.00911850855</internalNodes>
          <leafValues>0.320368856 -0.213556692</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.013827106</internalNodes>
          <leafValues>0.293817043 -0.189030066</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.0058549447</internalNodes>
          <leafValues>0.413773537 -0.152896166</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.0544246137</internalNodes>
          <leafValues>-0.821330369 0.0681122392</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.00609672349</internalNodes>
          <leafValues>-0.165457368 0.342446566</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00225746399</internalNodes>
          <leafValues>0.43924433 -0.129147679</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.018502634</internalNodes>
          <leafValues>-0.112949565 0.466114253</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.000655862328</internalNodes>
          <leafValues>0.403593481 -0.176728055</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.0157741886</internalNodes>
          <leafValues>0.361457914 -0.144564867</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.025809478</internalNodes>
          <leafValues>-0.120208248 0.470295131</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00193187874</internalNodes>
          <leafValues>0.248418823 -0.213735417</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.0166663192</internalNodes>
          <leafValues>-0.509864569 0.0911821574</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.216422379</internalNodes>
          <leafValues>-0.843905807 0.0505251251</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0266543683</internalNodes>
          <leafValues>0.357570827 -0.128694132</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.101244345</internalNodes>
          <leafValues>0.0949841142 -0.481480658</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.274649262</internalNodes>
          <leafValues>-0.412527353 0.106019668</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.0163983516</internalNodes>
          <leafValues>0.558627248 -0.0913921967</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.21337032</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 58 0.136540383</internalNodes>
          <leafValues>-0.274933934 0.476560712</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0375973694</internalNodes>
          <leafValues>-0.719533145 0.0941813961</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.000534614082</internalNodes>
          <leafValues>0.279900491 -0.251990348</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.00587996887</internalNodes>
          <leafValues>0.37438789 -0.171618804</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.179840863</internalNodes>
          <leafValues>0.0809994563 -0.744889677</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.3568362</internalNodes>
          <leafValues>-0.609178722 0.101998299</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.00281518279</internalNodes>
          <leafValues>0.276949674 -0.189285114</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.784804285</internalNodes>
          <leafValues>-0.723958611 0.0788177401</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.00391333364</internalNodes>
          <leafValues>0.363516927 -0.180777654</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.383646816</internalNodes>
          <leafValues>0.0643947944 -0.778363168</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.19061926</internalNodes>
          <leafValues>-0.56677264 0.084184356</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.0090198135</internalNodes>
          <leafValues>0.203385025 -0.217679933</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.0111055812</internalNodes>
          <leafValues>-0.0844827443 0.564883888</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.0316455141</internalNodes>
          <leafValues>0.0694939792 -0.674304366</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00630959589</internalNodes>
          <leafValues>-0.195698291 0.211977035</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.122780085</internalNodes>
          <leafValues>0.701702893 -0.0624692626</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00550684612</internalNodes>
          <leafValues>-0.122200623 0.298012048</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.119713537</internalNodes>
          <leafValues>0.0686119646 -0.643034697</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.026935786</internalNodes>
          <leafValues>-0.295331568 0.146452829</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.00186840515</internalNodes>
          <leafValues>0.27514565 -0.145331785</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.00708398223</internalNodes>
          <leafValues>0.347182631 -0.111082986</leafValues></_>
        <_>
          <internalNodes>0 -1 79 0.00038519688</internalNodes>
          <leafValues>-0.0987433121 0.350663006</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.0256656259</internalNodes>
          <leafValues>-0.703067422 0.0565314777</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.00272852904</internalNodes>
          <leafValues>-0.116980091 0.350574285</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0346868932</internalNodes>
          <leafValues>-0.088759765 0.392305166</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.000287184725</internalNodes>
          <leafValues>0.173677638 -0.203629658</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0194225721</internalNodes>
          <leafValues>0.567792356 -0.0615944378</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.0654876903</internalNodes>
          <leafValues>0.36369729 -0.0975192264</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.21203065</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 86 0.20926781</internalNodes>
          <leafValues>-0.17991583 0.511194706</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0130014624</internalNodes>
          <leafValues>-0.814263046 0.0753785595</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.00807890855</internalNodes>
          <leafValues>0.240560487 -0.240131646</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.00402985653</internalNodes>
          <leafValues>-0.20998998 0.245742932</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.032154344</internalNodes>
          <leafValues>-0.114426635 0.488760382</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.00318007357</internalNodes>
          <leafValues>0.282715082 -0.17389068</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.000291490956</internalNodes>
          <leafValues>0.0824419409 -0.53543061</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.00208242284</internalNodes>
          <leafValues>0.228998661 -0.171704829</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.0501169115</internalNodes>
          <leafValues>-0.638121247 0.0635504499</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.026648391</internalNodes>
          <leafValues>-0.165358961 0.246698603</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.00337882107</internalNodes>
          <leafValues>0.324807882 -0.143823877</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.000800406735</internalNodes>
          <leafValues>0.314758003 -0.129857466</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0293172393</internalNodes>
          <leafValues>-0.608310938 0.0652847886</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.328263104</internalNodes>
          <leafValues>-0.447058678 0.0827798098</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.158202767</internalNodes>
          <leafValues>0.0460696369 -0.706571937</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.143028378</internalNodes>
          <leafValues>0.0456220731 -0.649497449</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0344816037</internalNodes>
          <leafValues>-0.25854975 0.122455843</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00829010829</internalNodes>
          <leafValues>0.238342717 -0.166953221</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.0126449903</internalNodes>
          <leafValues>-0.0891463608 0.560746014</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.0198259056</internalNodes>
          <leafValues>-0.0606889203 0.502316356</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.00127732777</internalNodes>
          <leafValues>0.286765516 -0.153384715</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.00454288907</internalNodes>
          <leafValues>-0.129066646 0.302296638</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.012850197</internalNodes>
          <leafValues>0.354655027 -0.096293591</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.000226965465</internalNodes>
          <leafValues>-0.381690949 0.0866569281</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.0503895506</internalNodes>
          <leafValues>-0.0806139633 0.448495805</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0293355286</internalNodes>
          <leafValues>0.243883163 -0.129430011</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.00169156631</internalNodes>
          <leafValues>-0.107550599 0.338316321</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.500303566</internalNodes>
          <leafValues>-0.880525768 0.0400887951</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00228812825</internalNodes>
          <leafValues>0.273699522 -0.134413883</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0459429584</internalNodes>
          <leafValues>-0.182869211 0.180054501</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.00831186958</internalNodes>
          <leafValues>-0.0866990462 0.41509071</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.00905796327</internalNodes>
          <leafValues>0.0552054532 -0.575093925</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.25697881</internalNodes>
          <leafValues>-0.805629253 0.0338096395</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0115149627</internalNodes>
          <leafValues>0.412894368 -0.0734604001</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00120371021</internalNodes>
          <leafValues>-0.563573062 0.0497495607</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.00345291221</internalNodes>
          <leafValues>-0.138453141 0.194457203</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.0153352972</internalNodes>
          <leafValues>-0.0552382134 0.463458747</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00291670603</internalNodes>
          <leafValues>0.169659197 -0.196552962</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.30353391</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 123 0.0541284941</internalNodes>
          <leafValues>-0.224490747 0.362572312</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.00698132534</internalNodes>
          <leafValues>0.220419288 -0.227591693</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.00241085794</internalNodes>
          <leafValues>0.34803015 -0.122439057</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.0127228973</internalNodes>
          <leafValues>-0.636384487 0.0712524876</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.0127210133</internalNodes>
          <leafValues>-0.159243107 0.30238235</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.000666135107</internalNodes>
          <leafValues>-0.13789767 0.276494026</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.00680052023</internalNodes>
          <leafValues>-0.127423018 0.300621361</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00910554361</internalNodes>
          <leafValues>0.417950422 -0.0903515741</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.0396164134</internalNodes>
          <leafValues>0.15226905 -0.251977146</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.00944217946</internalNodes>
          <leafValues>-0.101835601 0.41822052</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.00354667101</internalNodes>
          <leafValues>0.22846061 -0.155568644</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.027794281</internalNodes>
          <leafValues>-0.0919566974 0.412710577</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0680047721</internalNodes>
          <leafValues>0.07810729 -0.510555267</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.0108858831</internalNodes>
          <leafValues>-0.13294214 0.320342958</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.010248458</internalNodes>
          <leafValues>-0.373591006 0.0994120613</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.00428314786</internalNodes>
          <leafValues>-0.163598984 0.213045448</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.516912937</internalNodes>
          <leafValues>-0.626729906 0.0544388816</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.0196637996</internalNodes>
          <leafValues>0.228807345 -0.165261388</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0196750872</internalNodes>
          <leafValues>0.0505274497 -0.682543099</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0161220282</internalNodes>
          <leafValues>0.344456732 -0.095084779</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.001819622</internalNodes>
          <leafValues>0.176348284 -0.184728399</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.000620251172</internalNodes>
          <leafValues>0.0771564618 -0.38591224</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.00646883016</internalNodes>
          <leafValues>-0.101451829 0.29274261</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.00384492194</internalNodes>
          <leafValues>0.268233538 -0.112294361</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.0622660927</internalNodes>
          <leafValues>0.0515056401 -0.567823231</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.00706053339</internalNodes>
          <leafValues>-0.209117383 0.151147217</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.0156788323</internalNodes>
          <leafValues>0.410737962 -0.0719516426</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0769465715</internalNodes>
          <leafValues>-0.644519329 0.0463114828</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.000565413618</internalNodes>
          <leafValues>-0.085450016 0.347981602</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.0113017391</internalNodes>
          <leafValues>-0.0708008558 0.358271122</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0128731951</internalNodes>
          <leafValues>0.284787893 -0.0862396657</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00945627503</internalNodes>
          <leafValues>0.298664451 -0.0851718336</leafValues></_>
        <_>
          <internalNodes>0 -1 155 0.00333128404</internalNodes>
          <leafValues>-0.101861611 0.280128509</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.000285791524</internalNodes>
          <leafValues>0.0588002391 -0.440910399</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.000540348992</internalNodes>
          <leafValues>0.286129355 -0.0886233896</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.0892328471</internalNodes>
          <leafValues>0.0448317528 -0.55378741</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.0321984589</internalNodes>
          <leafValues>-0.0385372713 0.676352501</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0631855875</internalNodes>
          <leafValues>-0.100340053 0.255425155</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0198830999</internalNodes>
          <leafValues>0.17358242 -0.18415831</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.000925423461</internalNodes>
          <leafValues>0.229303345 -0.127472281</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.00472530955</internalNodes>
          <leafValues>0.273396671 -0.114470385</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.372056663</internalNodes>
          <leafValues>-0.497068852 0.0544086508</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.00817653816</internalNodes>
          <leafValues>0.320287108 -0.0928401425</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0600770451</internalNodes>
          <leafValues>0.329872459 -0.0855633765</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00119475927</internalNodes>
          <leafValues>-0.0797521845 0.29016456</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0133616496</internalNodes>
          <leafValues>0.247124434 -0.10873317</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.0363746658</internalNodes>
          <leafValues>0.460508436 -0.0521156602</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.00673409831</internalNodes>
          <leafValues>0.48580575 -0.045051422</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.19528687</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 171 -0.403794229</internalNodes>
          <leafValues>-0.539724648 0.10737969</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00467365142</internalNodes>
          <leafValues>-0.24332273 0.240924791</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00332379062</internalNodes>
          <leafValues>0.0680467486 -0.658660471</leafValues></_>
        <_>
          <internalNodes>0 -1 174 -0.0105355233</internalNodes>
          <leafValues>0.330818713 -0.140178815</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.0158412177</internalNodes>
          <leafValues>-0.070556283 0.450066149</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00871335436</internalNodes>
          <leafValues>0.259522825 -0.14026168</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.116395488</internalNodes>
          <leafValues>-0.770879209 0.0439762436</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.170965165</internalNodes>
          <leafValues>0.0459638946 -0.631612182</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.0289080832</internalNodes>
          <leafValues>0.0697287396 -0.39316678</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.404032469</internalNodes>
          <leafValues>-0.39190805 0.0850065574</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0592017844</internalNodes>
          <leafValues>0.429906726 -0.0775892884</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.021472156</internalNodes>
          <leafValues>-0.156699985 0.21803923</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.000180115254</internalNodes>
          <leafValues>-0.385755986 0.0832285807</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.012025007</internalNodes>
          <leafValues>0.402370572 -0.079671517</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.00358566921</internalNodes>
          <leafValues>0.162745327 -0.198389277</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.00208141329</internalNodes>
          <leafValues>0.308855176 -0.113989487</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.000177315349</internalNodes>
          <leafValues>0.0924035832 -0.344118536</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.00343217282</internalNodes>
          <leafValues>0.365716934 -0.0855423287</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.0073775975</internalNodes>
          <leafValues>-0.0789795145 0.330708534</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.00223659677</internalNodes>
          <leafValues>-0.114194311 0.254267454</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.00380469835</internalNodes>
          <leafValues>0.0699564368 -0.374118149</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.00236587483</internalNodes>
          <leafValues>-0.123833925 0.206858516</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.219580799</internalNodes>
          <leafValues>-0.468208075 0.0554140583</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0351402722</internalNodes>
          <leafValues>-0.253050327 0.113315225</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.0539664701</internalNodes>
          <leafValues>-0.55007726 0.045972418</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.145330667</internalNodes>
          <leafValues>-0.528222263 0.0488793924</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.0174461715</internalNodes>
          <leafValues>0.410486847 -0.0867201611</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.217772394</internalNodes>
          <leafValues>0.0496811047 -0.571857572</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00350409234</internalNodes>
          <leafValues>0.146494821 -0.156090274</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.000722578145</internalNodes>
          <leafValues>0.235146105 -0.1195978</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.00168866757</internalNodes>
          <leafValues>0.194683343 -0.120160736</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0185102895</internalNodes>
          <leafValues>-0.0635636151 0.358241081</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.105171248</internalNodes>
          <leafValues>0.055546511 -0.503905833</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0</internalNodes>
          <leafValues>-0.190655828 0.128931656</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.00882654265</internalNodes>
          <leafValues>-0.0393405035 0.681216598</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.251852274</internalNodes>
          <leafValues>-0.344765693 0.068739824</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.000168640632</internalNodes>
          <leafValues>0.0865172967 -0.277251482</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.000743955956</internalNodes>
          <leafValues>0.198209211 -0.112298153</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.001414406</internalNodes>
          <leafValues>-0.0825646296 0.26368323</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.0943316817</internalNodes>
          <leafValues>-0.215824634 0.100715175</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.000525018433</internalNodes>
          <leafValues>0.150207788 -0.161888108</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.00175841595</internalNodes>
          <leafValues>-0.0796968713 0.314452678</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.000532637292</internalNodes>
          <leafValues>0.199555412 -0.103266418</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.00357689383</internalNodes>
          <leafValues>-0.090017356 0.221284404</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00724868244</internalNodes>
          <leafValues>0.305115491 -0.0816760212</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.00177370245</internalNodes>
          <leafValues>-0.0606487207 0.361162573</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.0018809333</internalNodes>
          <leafValues>-0.10643512 0.218197629</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.0332478173</internalNodes>
          <leafValues>-0.0374891646 0.595796645</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.00528591685</internalNodes>
          <leafValues>0.0500564389 -0.463330001</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.23183727</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 217 0.008492806</internalNodes>
          <leafValues>-0.265534103 0.237497792</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.00654381933</internalNodes>
          <leafValues>-0.14421466 0.318609864</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.000366765104</internalNodes>
          <leafValues>0.0667389035 -0.548268378</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.00960168708</internalNodes>
          <leafValues>0.343136638 -0.0982656255</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.000174809131</internalNodes>
          <leafValues>-0.38060987 0.0910726264</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.533187091</internalNodes>
          <leafValues>-0.36528942 0.0890865922</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0139490459</internalNodes>
          <leafValues>0.290756732 -0.134148344</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.0141067151</internalNodes>
          <leafValues>-0.0828501731 0.381075084</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.110555783</internalNodes>
          <leafValues>-0.375314802 0.0866580904</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.00808089972</internalNodes>
          <leafValues>-0.0820317417 0.345862985</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00552028511</internalNodes>
          <leafValues>0.255887002 -0.149376139</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.0246526338</internalNodes>
          <leafValues>0.0909579396 -0.340851545</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00542075932</internalNodes>
          <leafValues>0.298690885 -0.108471096</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.300126433</internalNodes>
          <leafValues>-0.238324583 0.129884273</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00632426282</internalNodes>
          <leafValues>0.278759658 -0.100642607</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.265224546</internalNodes>
          <leafValues>-0.46137628 0.0692009032</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.141794503</internalNodes>
          <leafValues>0.0407469086 -0.617655635</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.218574375</internalNodes>
          <leafValues>0.674378514 -0.0433289669</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00136374729</internalNodes>
          <leafValues>0.178845078 -0.173874602</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.0373008437</internalNodes>
          <leafValues>0.24500078 -0.10318549</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.000155695132</internalNodes>
          <leafValues>-0.319463342 0.0840479434</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.00025041576</internalNodes>
          <leafValues>-0.0998405516 0.254713446</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.000230298814</internalNodes>
          <leafValues>0.234568954 -0.116704136</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.000151426153</internalNodes>
          <leafValues>0.0851249471 -0.303214341</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.201556459</internalNodes>
          <leafValues>-0.605902612 0.0368572772</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.000896988437</internalNodes>
          <leafValues>-0.2964966 0.0702011585</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.0126478411</internalNodes>
          <leafValues>-0.0642263815 0.356864452</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0660992265</internalNodes>
          <leafValues>-0.417444497 0.0597995073</leafValues></_>
        <_>
          <internalNodes>0 -1 242 0.00930979103</internalNodes>
          <leafValues>0.0912269577 -0.256271273</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.00989655778</internalNodes>
          <leafValues>0.338525206 -0.0738811642</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00128447358</internalNodes>
          <leafValues>0.182873175 -0.150949955</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0104506649</internalNodes>
          <leafValues>0.290384352 -0.0930460095</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.018370185</internalNodes>
          <leafValues>0.0439947695 -0.594208896</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.0271429475</internalNodes>
          <leafValues>-0.0727715492 0.374908805</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.540945411</internalNodes>
          <leafValues>-0.962194264 0.0262767412</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.00172344688</internalNodes>
          <leafValues>-0.0593960397 0.37464869</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.038812615</internalNodes>
          <leafValues>0.046977073 -0.560383141</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.109376892</internalNodes>
          <leafValues>0.0302709788 -0.582118094</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.00467377761</internalNodes>
          <leafValues>-0.087386243 0.237614498</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.0028390619</internalNodes>
          <leafValues>-0.0981715769 0.206577584</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.744749606</internalNodes>
          <leafValues>-0.166342497 0.132637426</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00512463134</internalNodes>
          <leafValues>-0.131853119 0.181449294</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.000618640799</internalNodes>
          <leafValues>-0.0916643664 0.233384341</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.00279493723</internalNodes>
          <leafValues>0.0655808225 -0.331795335</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0192354806</internalNodes>
          <leafValues>-0.0410936661 0.533996046</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0572612658</internalNodes>
          <leafValues>-0.0410824493 0.484425753</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00417626649</internalNodes>
          <leafValues>-0.145023704 0.147031486</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0219761003</internalNodes>
          <leafValues>-0.035890054 0.569738865</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.000493245956</internalNodes>
          <leafValues>0.227430135 -0.082516782</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.000260328874</internalNodes>
          <leafValues>-0.113337003 0.258303702</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.00265619508</internalNodes>
          <leafValues>-0.320699692 0.0647610277</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.121589839</internalNodes>
          <leafValues>0.0484383628 -0.42860356</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.301099122</internalNodes>
          <leafValues>0.0389522798 -0.480987042</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.00825003907</internalNodes>
          <leafValues>-0.070692122 0.362350285</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.0106414929</internalNodes>
          <leafValues>-0.374894917 0.0614071675</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.00530449394</internalNodes>
          <leafValues>-0.0878906921 0.238461658</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.000654685602</internalNodes>
          <leafValues>0.139003962 -0.13926214</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.00186042942</internalNodes>
          <leafValues>0.195091933 -0.0956569985</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.148346096</internalNodes>
          <leafValues>-0.43322745 0.050579004</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.028855348</internalNodes>
          <leafValues>-0.0610031337 0.311629444</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.0211801864</internalNodes>
          <leafValues>0.0943517014 -0.273802429</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.360413611</internalNodes>
          <leafValues>-0.59169966 0.0348845907</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0261269603</internalNodes>
          <leafValues>-0.0421719551 0.49637109</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.0122898854</internalNodes>
          <leafValues>-0.0726632327 0.25978601</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>75</maxWeakCount>
      <stageThreshold>-1.21111131</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 277 -0.0833787024</internalNodes>
          <leafValues>0.4057042 -0.109434061</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.0122114038</internalNodes>
          <leafValues>-0.186281413 0.179201484</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00154107611</internalNodes>
          <leafValues>0.194230169 -0.142201453</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.0131914169</internalNodes>
          <leafValues>-0.0755157918 0.510334611</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.0085456688</internalNodes>
          <leafValues>-0.140360832 0.21349065</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.0748990178</internalNodes>
          <leafValues>0.0627519786 -0.447216988</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.00192374969</internalNodes>
          <leafValues>0.0649664477 -0.418086052</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.000300109154</internalNodes>
          <leafValues>0.0754509941 -0.32564202</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.00169216259</internalNodes>
          <leafValues>0.194055036 -0.127829015</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.377759218</internalNodes>
          <leafValues>0.0311081987 -0.817874014</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.00376858423</internalNodes>
          <leafValues>-0.359077811 0.0609525107</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.417188466</internalNodes>
          <leafValues>-0.248084277 0.0921154395</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.124906421</internalNodes>
          <leafValues>-0.272464216 0.091223374</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.0289663076</internalNodes>
          <leafValues>-0.326080114 0.0756175742</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.0694350451</internalNodes>
          <leafValues>0.581743956 -0.0421770066</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.00877730828</internalNodes>
          <leafValues>0.0540399589 -0.473021895</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00536334282</internalNodes>
          <leafValues>-0.101281114 0.237254918</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.000747720245</internalNodes>
          <leafValues>-0.112297587 0.218940839</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.000544889481</internalNodes>
          <leafValues>-0.314789474 0.0690982416</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.000564162387</internalNodes>
          <leafValues>0.22346738 -0.10174042</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0111024724</internalNodes>
          <leafValues>0.147631273 -0.150890797</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0815214366</internalNodes>
          <leafValues>-0.104623631 0.22940515</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.000717036426</internalNodes>
          <leafValues>0.230126858 -0.0978372991</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.000380920857</internalNodes>
          <leafValues>0.129081294 -0.158432454</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0497522876</internalNodes>
          <leafValues>-0.450096548 0.0426559262</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.000427136896</internalNodes>
          <leafValues>0.0617784113 -0.298134536</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.00263663661</internalNodes>
          <leafValues>-0.0736227185 0.265227497</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.0687840283</internalNodes>
          <leafValues>0.275210708 -0.0647662356</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.0315387696</internalNodes>
          <leafValues>-0.0630232245 0.337292969</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.000394013827</internalNodes>
          <leafValues>-0.0788565874 0.21877715</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.000262683112</internalNodes>
          <leafValues>0.270581394 -0.10343422</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.000656882243</internalNodes>
          <leafValues>0.071064353 -0.260647446</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.0716831014</internalNodes>
          <leafValues>0.0360263586 -0.515317559</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.00203674566</internalNodes>
          <leafValues>-0.207591742 0.0922145098</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.367891818</internalNodes>
          <leafValues>-0.344118416 0.0592593551</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.00465554558</internalNodes>
          <leafValues>0.221739203 -0.108874843</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.0255742781</internalNodes>
          <leafValues>-0.61310178 0.0352374651</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.000640184153</internalNodes>
          <leafValues>0.142693058 -0.13590923</leafValues></_>
        <_>
          <internalNodes>0 -1 314 0.000942908344</internalNodes>
          <leafValues>-0.0713221803 0.25225693</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.000131941313</internalNodes>
          <leafValues>0.165467903 -0.121892385</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.0303847305</internalNodes>
          <leafValues>0.0527137257 -0.367911279</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.000186210978</internalNodes>
          <leafValues>-0.20192273 0.0946228355</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.0640662313</internalNodes>
          <leafValues>-0.0578705557 0.318946362</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0114727616</internalNodes>
          <leafValues>0.260847032 -0.0625141114</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.410424948</internalNodes>
          <leafValues>0.554058254 -0.033792913</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.105632119</internalNodes>
          <leafValues>-0.179164693 0.10219983</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0139551628</internalNodes>
          <leafValues>0.250853866 -0.0899607986</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.0189140141</internalNodes>
          <leafValues>0.471716613 -0.0348250754</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.0262085944</internalNodes>
          <leafValues>-0.103585325 0.154115662</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.0170200542</internalNodes>
          <leafValues>-0.0836309567 0.238304168</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.209345043</internalNodes>
          <leafValues>0.0389755443 -0.514676273</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.016586205</internalNodes>
          <leafValues>0.261443526 -0.064894706</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0119971717</internalNodes>
          <leafValues>-0.0420944132 0.37139985</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.000500885246</internalNodes>
          <leafValues>0.139665693 -0.120101236</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0199001767</internalNodes>
          <leafValues>-0.050233312 0.355912149</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.0147177689</internalNodes>
          <leafValues>-0.0393294208 0.402086049</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.000856565312</internalNodes>
          <leafValues>-0.272494107 0.0635690689</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.00275234086</internalNodes>
          <leafValues>-0.0866236985 0.190467566</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.00025672483</internalNodes>
          <leafValues>0.183403686 -0.0904774517</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.026716169</internalNodes>
          <leafValues>0.386063039 -0.0407316461</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.000971629401</internalNodes>
          <leafValues>-0.392242789 0.0465501621</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.105860651</internalNodes>
          <leafValues>-0.528630435 0.027400462</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0187825058</internalNodes>
          <leafValues>0.220305711 -0.0764543191</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.0616239421</internalNodes>
          <leafValues>-0.0403243899 0.399597257</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.343560874</internalNodes>
          <leafValues>-0.553514957 0.0360056683</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.140297621</internalNodes>
          <leafValues>0.0138624189 -0.965120792</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.0010083582</internalNodes>
          <leafValues>-0.122358263 0.125115961</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00752736116</internalNodes>
          <leafValues>0.33400771 -0.0628246143</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.0405282266</internalNodes>
          <leafValues>-0.471450955 0.0365329385</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.0275744069</internalNodes>
          <leafValues>-0.0528712459 0.318607122</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.000489201862</internalNodes>
          <leafValues>0.122640856 -0.148103982</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.125075415</internalNodes>
          <leafValues>0.0271007009 -0.57847178</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.0929315686</internalNodes>
          <leafValues>-0.0760473832 0.234914526</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00415376527</internalNodes>
          <leafValues>0.224185407 -0.0724745169</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.000386398111</internalNodes>
          <leafValues>-0.229928255 0.0742636248</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>83</maxWeakCount>
      <stageThreshold>-1.17208815</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 350 0.0473846272</internalNodes>
          <leafValues>-0.097124137 0.418581516</leafValues></_>
        <_>
          <internalNodes>0 -1 351 0.0159211103</internalNodes>
          <leafValues>-0.176306054 0.202736035</leafValues></_>
        <_>
          <internalNodes>0 -1 352 7.98489928e-05</internalNodes>
          <leafValues>-0.16669099 0.17203635</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.019682657</internalNodes>
          <leafValues>-0.0573836379 0.395709604</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0112186428</internalNodes>
          <leafValues>0.156894565 -0.146865085</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0506527722</internalNodes>
          <leafValues>0.0685363188 -0.350740969</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.009820804</internalNodes>
          <leafValues>-0.146293238 0.149175853</leafValues></_>
        <_>
          <internalNodes>0 -1 357 0.00123994215</internalNodes>
          <leafValues>-0.0801489949 0.285766095</leafValues></_>
        <_>
          <internalNodes>0 -1 358 0.000169402963</internalNodes>
          <leafValues>0.069728151 -0.315754145</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.00170955318</internalNodes>
          <leafValues>-0.193437502 0.112033628</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.00305214408</internalNodes>
          <leafValues>0.0396613218 -0.517901599</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.109743372</internalNodes>
          <leafValues>-0.27912429 0.0755058527</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0023098106</internalNodes>
          <leafValues>0.217483446 -0.0950565487</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.0356959403</internalNodes>
          <leafValues>-0.055274304 0.404582024</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.000362372433</internalNodes>
          <leafValues>0.125155255 -0.166273266</leafValues></_>
        <_>
          <internalNodes>0 -1 365 0.0123887956</internalNodes>
          <leafValues>-0.0690235794 0.37250039</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0470651463</internalNodes>
          <leafValues>0.297207326 -0.0796232596</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00041075208</internalNodes>
          <leafValues>-0.134437829 0.201614767</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.00624781335</internalNodes>
          <leafValues>-0.0560607277 0.339871258</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.0102055948</internalNodes>
          <leafValues>-0.071332477 0.267844677</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.0124945473</internalNodes>
          <leafValues>-0.0695575178 0.293204814</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.015993312</internalNodes>
          <leafValues>0.412876427 -0.0437832996</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.136888728</internalNodes>
          <leafValues>-0.60281837 0.0321866684</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.273609877</internalNodes>
          <leafValues>0.688676715 -0.028696429</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0059271208</internalNodes>
          <leafValues>0.210200056 -0.0927241221</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.00688042538</internalNodes>
          <leafValues>-0.0555431657 0.330008209</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.00705374358</internalNodes>
          <leafValues>0.0379281268 -0.463414848</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.00670148619</internalNodes>
          <leafValues>0.200077325 -0.0806465745</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.14010264</internalNodes>
          <leafValues>0.307396472 -0.0522754453</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.01937286</internalNodes>
          <leafValues>-0.228831798 0.0833058506</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.000302657892</internalNodes>
          <leafValues>0.158991292 -0.120935842</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.0466455147</internalNodes>
          <leafValues>0.62104255 -0.0290256664</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.000723109348</internalNodes>
          <leafValues>0.219687074 -0.0838763118</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.00154666905</internalNodes>
          <leafValues>-0.0900359675 0.215409115</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.00542911422</internalNodes>
          <leafValues>0.364567369 -0.0547602661</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.00122699863</internalNodes>
          <leafValues>0.0538375154 -0.355404437</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.0128623517</internalNodes>
          <leafValues>0.641413987 -0.0270756073</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.510177314</internalNodes>
          <leafValues>-0.54670018 0.0315358415</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.061487034</internalNodes>
          <leafValues>0.0294391401 -0.492423475</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.000805775926</internalNodes>
          <leafValues>-0.148816451 0.118295468</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.0190273561</internalNodes>
          <leafValues>-0.0539368913 0.309315979</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.00461796857</internalNodes>
          <leafValues>0.0219254326 -0.861227155</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.0280562248</internalNodes>
          <leafValues>-0.257342219 0.0590849034</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.00443137111</internalNodes>
          <leafValues>-0.0411696881 0.435587227</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.0108558284</internalNodes>
          <leafValues>0.256518394 -0.0677613541</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.010358721</internalNodes>
          <leafValues>-0.2676332 0.0787168145</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.000381545833</internalNodes>
          <leafValues>0.201578081 -0.0837493241</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.000205731281</internalNodes>
          <leafValues>-0.085137181 0.222673431</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0523864888</internalNodes>
          <leafValues>-0.543324828 0.0329642519</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.000501327449</internalNodes>
          <leafValues>0.158264428 -0.0997247919</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.00028110866</internalNodes>
          <leafValues>-0.28266415 0.0527856685</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.000219179696</internalNodes>
          <leafValues>0.0517359339 -0.297620833</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00195940188</internalNodes>
          <leafValues>-0.0798220709 0.200637653</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.000214102256</internalNodes>
          <leafValues>0.150142163 -0.0970826522</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.00234933384</internalNodes>
          <leafValues>0.0284631699 -0.534471333</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.00488831056</internalNodes>
          <leafValues>-0.0408874489 0.371127069</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.027625367</internalNodes>
          <leafValues>-0.0463015437 0.334679008</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.00416027196</internalNodes>
          <leafValues>0.0397905149 -0.371368825</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.0198721681</internalNodes>
          <leafValues>0.0229847264 -0.611554563</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.00353246648</internalNodes>
          <leafValues>0.105948165 -0.137875319</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.0369580016</internalNodes>
          <leafValues>-0.383372784 0.0397223681</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.135569423</internalNodes>
          <leafValues>-0.101769015 0.151734859</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.130348459</internalNodes>
          <leafValues>0.0559656769 -0.318990797</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.01574485</internalNodes>
          <leafValues>0.218895659 -0.101602398</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.00973895937</internalNodes>
          <leafValues>0.214186937 -0.0700675696</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.183606446</internalNodes>
          <leafValues>-0.595820606 0.0260239951</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.0307836048</internalNodes>
          <leafValues>0.457006425 -0.0359930173</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.33395505</internalNodes>
          <leafValues>-0.696111679 0.0245842114</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.00254580611</internalNodes>
          <leafValues>-0.318187714 0.0449272171</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.000229194658</internalNodes>
          <leafValues>-0.104229525 0.147718698</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.000430306711</internalNodes>
          <leafValues>0.173764169 -0.102001622</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0512568615</internalNodes>
          <leafValues>-0.0411558338 0.361111134</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00441079121</internalNodes>
          <leafValues>0.0616532266 -0.267865449</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0265886672</internalNodes>
          <leafValues>-0.0418055132 0.431319773</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.000969471876</internalNodes>
          <leafValues>-0.0871010125 0.189581648</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.0343370549</internalNodes>
          <leafValues>0.187630817 -0.0840892866</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.00199281564</internalNodes>
          <leafValues>0.0265836176 -0.629871428</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00124220434</internalNodes>
          <leafValues>-0.256746083 0.063058272</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.000219339781</internalNodes>
          <leafValues>-0.0921241194 0.166945502</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.0144524667</internalNodes>
          <leafValues>-0.0736839324 0.214629591</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.233537719</internalNodes>
          <leafValues>0.0251442678 -0.622619987</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.406961471</internalNodes>
          <leafValues>0.0133203855 -0.857968807</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.000542551687</internalNodes>
          <leafValues>0.105860971 -0.136034086</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>96</maxWeakCount>
      <stageThreshold>-1.18494833</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 430 -0.0568301082</internalNodes>
          <leafValues>0.228094712 -0.18336904</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00813073665</internalNodes>
          <leafValues>-0.179284945 0.188115045</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.000342545332</internalNodes>
          <leafValues>0.147617802 -0.147129118</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00960115809</internalNodes>
          <leafValues>-0.0715934485 0.332303017</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.0473005772</internalNodes>
          <leafValues>0.046277348 -0.494499803</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.109783471</internalNodes>
          <leafValues>0.0230242107 -0.778953075</leafValues></_>
        <_>
          <internalNodes>0 -1 436 0.0047549326</internalNodes>
          <leafValues>-0.091882363 0.224545762</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.147360831</internalNodes>
          <leafValues>0.0342966355 -0.560935199</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.0281694941</internalNodes>
          <leafValues>-0.0810586363 0.268453866</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.0190348942</internalNodes>
          <leafValues>-0.11543151 0.196625113</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.00107268244</internalNodes>
          <leafValues>-0.0751019642 0.257852823</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.0016090495</internalNodes>
          <leafValues>-0.292124838 0.0655872449</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.000617226004</internalNodes>
          <leafValues>-0.0733201802 0.292942256</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.0232347678</internalNodes>
          <leafValues>-0.0567338355 0.320759952</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00646956125</internalNodes>
          <leafValues>-0.0573704466 0.321099073</leafValues></_>
        <_>
          <internalNodes>0 -1 445 -0.00886370707</internalNodes>
          <leafValues>0.150076389 -0.121948689</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.00534937717</internalNodes>
          <leafValues>-0.255274385 0.0722195804</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.000189017883</internalNodes>
          <leafValues>-0.2839683 0.0609899722</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.000140715129</internalNodes>
          <leafValues>0.0628825426 -0.271527946</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.00135266385</internalNodes>
          <leafValues>-0.0788306892 0.245005593</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.0402602963</internalNodes>
          <leafValues>0.211142108 -0.085353896</leafValues></_>
        <_>
          <internalNodes>0 -1 450 8.37083062e-05</internalNodes>
          <leafValues>-0.110679209 0.144535333</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0867408663</internalNodes>
          <leafValues>-0.0211230777 0.7108199</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -0.00288321869</internalNodes>
          <leafValues>0.176289186 -0.0922062248</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.0380697548</internalNodes>
          <leafValues>0.243552938 -0.0757959336</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.000627555361</internalNodes>
          <leafValues>-0.0914429873 0.174240217</leafValues></_>
        <_>
          <internalNodes>0 -1 455 0.00577900559</internalNodes>
          <leafValues>-0.0897788033 0.177856252</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.190202609</internalNodes>
          <leafValues>-0.179524764 0.104709275</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.00146301347</internalNodes>
          <leafValues>-0.0748735592 0.217417479</leafValues></_>
        <_>
          <internalNodes>0 -1 458 0.00243722717</internalNodes>
          <leafValues>-0.0817756578 0.196028441</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.00156250026</internalNodes>
          <leafValues>0.167199835 -0.0919594318</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -0.000267300755</internalNodes>
          <leafValues>0.173993573 -0.0929191262</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0234844144</internalNodes>
          <leafValues>-0.0360039361 0.418219388</leafValues></_>
        <_>
          <internalNodes>0 -1 462 0.0949983895</internalNodes>
          <leafValues>0.0262404699 -0.692522407</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.000227585435</internalNodes>
          <leafValues>0.111769721 -0.140749305</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.000375441508</internalNodes>
          <leafValues>-0.309968114 0.0486001372</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.000181192299</internalNodes>
          <leafValues>0.0618233085 -0.27336514</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.0060137473</internalNodes>
          <leafValues>-0.113415629 0.150033578</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.000489382888</internalNodes>
          <leafValues>0.235478431 -0.0704052523</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.000213050283</internalNodes>
          <leafValues>0.157090515 -0.104073353</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.00150736561</internalNodes>
          <leafValues>0.0475296602 -0.321561307</leafValues></_>
        <_>
          <internalNodes>0 -1 442 -0.00106412999</internalNodes>
          <leafValues>0.287764102 -0.0548225343</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0746213794</internalNodes>
          <leafValues>0.207898751 -0.0699810237</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.00265628239</internalNodes>
          <leafValues>-0.104802005 0.186181396</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.031166466</internalNodes>
          <leafValues>0.454559267 -0.0358850174</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.0746015161</internalNodes>
          <leafValues>0.0318129025 -0.475089908</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.0295966342</internalNodes>
          <leafValues>-0.0427514873 0.348583877</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.00137745752</internalNodes>
          <leafValues>0.151452854 -0.095680885</leafValues></_>
        <_>
          <internalNodes>0 -1 475 0.0021949783</internalNodes>
          <leafValues>-0.097029008 0.161816463</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.436712146</internalNodes>
          <leafValues>-0.198396668 0.0709383413</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0364269987</internalNodes>
          <leafValues>0.289251 -0.0525692664</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0234586708</internalNodes>
          <leafValues>0.0766978487 -0.194720462</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.32749185</internalNodes>
          <leafValues>-0.536513984 0.0298313349</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.106485382</internalNodes>
          <leafValues>0.0427115187 -0.320552707</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.00385784893</internalNodes>
          <leafValues>-0.0779489204 0.246266633</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.000566924457</internalNodes>
          <leafValues>-0.214892417 0.0708022565</leafValues></_>
        <_>
          <internalNodes>0 -1 483 0.0399843305</internalNodes>
          <leafValues>-0.0549238138 0.279810786</leafValues></_>
        <_>
          <internalNodes>0 -1 484 0.000814300554</internalNodes>
          <leafValues>-0.168833494 0.10023506</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.228979886</internalNodes>
          <leafValues>0.65910393 -0.0214445107</leafValues></_>
        <_>
          <internalNodes>0 -1 486 -0.03552524</internalNodes>
          <leafValues>-0.730818927 0.0215089861</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.0112042036</internalNodes>
          <leafValues>-0.0595979318 0.228662446</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.000426397426</internalNodes>
          <leafValues>0.129199669 -0.111458004</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.00244452106</internalNodes>
          <leafValues>0.0297443643 -0.441286653</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.0214053765</internalNodes>
          <leafValues>0.217987984 -0.0615285262</leafValues></_>
        <_>
          <internalNodes>0 -1 491 0.001227236</internalNodes>
          <leafValues>-0.0705530792 0.182998359</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.00684861466</internalNodes>
          <leafValues>0.172829866 -0.0759954453</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0224025734</internalNodes>
          <leafValues>0.0789650083 -0.182791427</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.0193658955</internalNodes>
          <leafValues>-0.0534648225 0.283929318</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.0143707022</internalNodes>
          <leafValues>-0.0433373637 0.318202317</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.0234744847</internalNodes>
          <leafValues>0.424673557 -0.0330296457</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.0186673123</internalNodes>
          <leafValues>-0.0395286828 0.340913385</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0582238846</internalNodes>
          <leafValues>0.246088758 -0.0712285191</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.000715269067</internalNodes>
          <leafValues>0.171475247 -0.114186212</leafValues></_>
        <_>
          <internalNodes>0 -1 500 0.00300259795</internalNodes>
          <leafValues>0.0339876488 -0.377710521</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.00201166375</internalNodes>
          <leafValues>0.226727948 -0.0568647124</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.0270568896</internalNodes>
          <leafValues>0.151675314 -0.085049212</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.210657805</internalNodes>
          <leafValues>-0.403798491 0.0332369991</leafValues></_>
        <_>
          <internalNodes>0 -1 503 0.0696315765</internalNodes>
          <leafValues>-0.0695831403 0.191662952</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.10008651</internalNodes>
          <leafValues>-0.206118226 0.0641848892</leafValues></_>
        <_>
          <internalNodes>0 -1 505 0.10374888</internalNodes>
          <leafValues>0.0154400282 -0.813331664</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.207631558</internalNodes>
          <leafValues>-0.19095163 0.0701776966</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.00209299987</internalNodes>
          <leafValues>-0.295691162 0.0466346778</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.0332861952</internalNodes>
          <leafValues>0.0523660108 -0.259477645</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.0487570167</internalNodes>
          <leafValues>0.415342122 -0.0345107578</leafValues></_>
        <_>
          <internalNodes>0 -1 510 -0.000173310895</internalNodes>
          <leafValues>-0.22195594 0.0621517189</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.0320034847</internalNodes>
          <leafValues>0.141867146 -0.0925036892</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.176661462</internalNodes>
          <leafValues>-0.688634753 0.0191522036</leafValues></_>
        <_>
          <internalNodes>0 -1 513 0.007178667</internalNodes>
          <leafValues>-0.0548761152 0.243097723</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.00173593173</internalNodes>
          <leafValues>0.0481908694 -0.264869034</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00341130234</internalNodes>
          <leafValues>-0.0783493817 0.201245785</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.000401772035</internalNodes>
          <leafValues>-0.0997299328 0.135355249</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.0132709825</internalNodes>
          <leafValues>-0.0659317523 0.196086422</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.393370509</internalNodes>
          <leafValues>0.505700171 -0.0272645783</leafValues></_>
        <_>
          <internalNodes>0 -1 518 0.0085672196</internalNodes>
          <leafValues>-0.066219151 0.212146014</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.0200666338</internalNodes>
          <leafValues>-0.05992347 0.23974961</leafValues></_>
        <_>
          <internalNodes>0 -1 520 0.204466477</internalNodes>
          <leafValues>0.0242167823 -0.639925778</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.20282328</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 521 0.0282606781</internalNodes>
          <leafValues>-0.161059156 0.229695484</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.0447108671</internalNodes>
          <leafValues>0.0528034121 -0.557856083</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.0107457712</internalNodes>
          <leafValues>-0.137678102 0.167809442</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.0226862561</internalNodes>
          <leafValues>-0.512598693 0.043108739</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.0343501754</internalNodes>
          <leafValues>0.0346731432 -0.551155984</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.00587680796</internalNodes>
          <leafValues>-0.104377806 0.18283838</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.00502540637</internalNodes>
          <leafValues>0.145461187 -0.153523847</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.00249413215</internalNodes>
          <leafValues>0.0423140898 -0.421225846</leafValues></_>
        <_>
          <internalNodes>0 -1 529 0.000285491231</internalNodes>
          <leafValues>-0.128626555 0.135772526</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0245859995</internalNodes>
          <leafValues>-0.0544064716 0.322534382</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.0549364164</internalNodes>
          <leafValues>0.0383219458 -0.496506184</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.00300775818</internalNodes>
          <leafValues>0.217735499 -0.0748202801</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.000720806886</internalNodes>
          <leafValues>-0.318363696 0.053646449</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.00368716754</internalNodes>
          <leafValues>0.162344366 -0.0998029113</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.00128890376</internalNodes>
          <leafValues>-0.144331723 0.115757987</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.0784822255</internalNodes>
          <leafValues>-0.548419535 0.0286834519</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.000319765182</internalNodes>
          <leafValues>-0.0926258489 0.179320008</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.000578803476</internalNodes>
          <leafValues>-0.0648685172 0.21584107</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.000262104702</internalNodes>
          <leafValues>0.162591457 -0.0938723683</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.123121984</internalNodes>
          <leafValues>-0.0343902037 0.434544444</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.126034319</internalNodes>
          <leafValues>-0.225895971 0.0766969025</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.00356740318</internalNodes>
          <leafValues>0.0395179987 -0.381136775</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.000374884636</internalNodes>
          <leafValues>0.144728661 -0.109471954</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00800090283</internalNodes>
          <leafValues>0.159715608 -0.126975372</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.00107814861</internalNodes>
          <leafValues>0.15979667 -0.0912757069</leafValues></_>
        <_>
          <internalNodes>0 -1 545 0.0032713227</internalNodes>
          <leafValues>0.0284474082 -0.520365536</leafValues></_>
        <_>
          <internalNodes>0 -1 546 0.0715599358</internalNodes>
          <leafValues>-0.0250242241 0.600044429</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.0750500485</internalNodes>
          <leafValues>0.0257796608 -0.553459167</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.00669517834</internalNodes>
          <leafValues>-0.104097314 0.170616031</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0122742234</internalNodes>
          <leafValues>0.264552623 -0.0556359775</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00185788493</internalNodes>
          <leafValues>-0.0865022987 0.161808565</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.000265308539</internalNodes>
          <leafValues>0.181659296 -0.0799259171</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.00268130866</internalNodes>
          <leafValues>-0.291545808 0.0518204756</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.000676175521</internalNodes>
          <leafValues>0.0557166934 -0.250707418</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.0034733885</internalNodes>
          <leafValues>0.227110475 -0.0589143895</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.0107573057</internalNodes>
          <leafValues>0.033758156 -0.397309124</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.00777571835</internalNodes>
          <leafValues>-0.0655653253 0.198569879</leafValues></_>
        <_>
          <internalNodes>0 -1 557 0.0263558906</internalNodes>
          <leafValues>-0.119721673 0.127758697</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.000498640584</internalNodes>
          <leafValues>-0.0912960693 0.152952671</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.195961833</internalNodes>
          <leafValues>0.527931035 -0.0264850911</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.00357244979</internalNodes>
          <leafValues>-0.0475841686 0.295210451</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0651737079</internalNodes>
          <leafValues>0.0496580116 -0.330426127</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.108671382</internalNodes>
          <leafValues>-0.684833348 0.019951351</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.124642357</internalNodes>
          <leafValues>0.481091321 -0.032670144</leafValues></_>
        <_>
          <internalNodes>0 -1 564 4.82945907e-05</internalNodes>
          <leafValues>-0.110669293 0.142468438</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -0.00100253685</internalNodes>
          <leafValues>-0.349907845 0.038783323</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.0251998454</internalNodes>
          <leafValues>-0.0523587093 0.269507259</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.000471076171</internalNodes>
          <leafValues>0.0648610741 -0.220033392</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.00107890181</internalNodes>
          <leafValues>-0.0696280524 0.190237343</leafValues></_>
        <_>
          <internalNodes>0 -1 568 0.00130374625</internalNodes>
          <leafValues>-0.0857601464 0.158210844</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.00272105914</internalNodes>
          <leafValues>0.0300292317 -0.477439344</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.0284357239</internalNodes>
          <leafValues>-0.0476160087 0.319416076</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.00101794954</internalNodes>
          <leafValues>-0.110384695 0.128311142</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.00201334246</internalNodes>
          <leafValues>0.141598985 -0.0927320793</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.00363229401</internalNodes>
          <leafValues>0.0283588637 -0.443122327</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.00129671046</internalNodes>
          <leafValues>-0.0893599838 0.144616947</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.00899008289</internalNodes>
          <leafValues>-0.171401381 0.0736109093</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.00222445698</internalNodes>
          <leafValues>0.0177884717 -0.724480987</leafValues></_>
        <_>
          <internalNodes>0 -1 577 0.01615436</internalNodes>
          <leafValues>0.0230033975 -0.486176401</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.000462402793</internalNodes>
          <leafValues>-0.24728924 0.0484444797</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00484941946</internalNodes>
          <leafValues>0.0148653844 -0.769871593</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.00579887582</internalNodes>
          <leafValues>-0.0344028026 0.412894666</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.0156603009</internalNodes>
          <leafValues>0.484448701 -0.0250832085</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.000510306214</internalNodes>
          <leafValues>-0.0551060885 0.223839551</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.000345501641</internalNodes>
          <leafValues>0.167430133 -0.0762019083</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.000595737656</internalNodes>
          <leafValues>-0.220401213 0.0568316318</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.0015515507</internalNodes>
          <leafValues>0.14423494 -0.079043135</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0275072232</internalNodes>
          <leafValues>0.391832709 -0.030381402</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.00185826432</internalNodes>
          <leafValues>-0.253804892 0.050796032</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.048019588</internalNodes>
          <leafValues>0.0161847994 -0.718938589</leafValues></_>
        <_>
          <internalNodes>0 -1 587 -0.44621703</internalNodes>
          <leafValues>0.0183294229 -0.53682059</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.00158628402</internalNodes>
          <leafValues>0.149842381 -0.0842974335</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.00163620699</internalNodes>
          <leafValues>-0.0998488441 0.154848546</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.00148877781</internalNodes>
          <leafValues>0.0429122224 -0.302664965</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.00115843024</internalNodes>
          <leafValues>-0.0578303821 0.209192619</leafValues></_>
        <_>
          <internalNodes>0 -1 592 0.293206096</internalNodes>
          <leafValues>0.0329588093 -0.347693443</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.0286609046</internalNodes>
          <leafValues>-0.0619290732 0.247766852</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0035242564</internalNodes>
          <leafValues>0.0321665965 -0.372282326</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.00288086082</internalNodes>
          <leafValues>0.137693226 -0.0843314305</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0267235469</internalNodes>
          <leafValues>-0.064766787 0.214399576</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.0886238962</internalNodes>
          <leafValues>0.216019988 -0.062045373</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.0100889849</internalNodes>
          <leafValues>-0.178491935 0.0695101693</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.00154815044</internalNodes>
          <leafValues>0.0632647797 -0.214478418</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.00259653269</internalNodes>
          <leafValues>0.13121973 -0.0861941501</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.00069982768</internalNodes>
          <leafValues>0.120887905 -0.106335253</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.189269751</internalNodes>
          <leafValues>-0.360409468 0.0336654447</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.000177716865</internalNodes>
          <leafValues>-0.224703431 0.0560965091</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.0115770958</internalNodes>
          <leafValues>0.202012911 -0.0592840537</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0787757859</internalNodes>
          <leafValues>0.0208952464 -0.611464143</leafValues></_>
        <_>
          <internalNodes>0 -1 606 0.00459567271</internalNodes>
          <leafValues>0.0193168912 -0.525643706</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.000256783562</internalNodes>
          <leafValues>0.16217874 -0.0721939728</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.00967347808</internalNodes>
          <leafValues>-0.0500343777 0.249813765</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.0136096478</internalNodes>
          <leafValues>-0.173562497 0.0794191137</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.000236862194</internalNodes>
          <leafValues>0.113513656 -0.121363759</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.0104880538</internalNodes>
          <leafValues>-0.0841385648 0.149950922</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.00224930933</internalNodes>
          <leafValues>0.142939776 -0.0848282725</leafValues></_>
        <_>
          <internalNodes>0 -1 613 0.00320358202</internalNodes>
          <leafValues>-0.0447993726 0.271428883</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.0751988888</internalNodes>
          <leafValues>0.273087323 -0.0422247387</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.00655432791</internalNodes>
          <leafValues>0.0289616939 -0.43781352</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.0323767439</internalNodes>
          <leafValues>-0.0452897251 0.251694947</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>91</maxWeakCount>
      <stageThreshold>-1.02300489</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 617 -0.000302793342</internalNodes>
          <leafValues>0.153423429 -0.194022924</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.0137468474</internalNodes>
          <leafValues>-0.0379356891 0.572006166</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.000278010149</internalNodes>
          <leafValues>0.137304962 -0.152828351</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0122045502</internalNodes>
          <leafValues>-0.26145795 0.0786961317</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.000165921912</internalNodes>
          <leafValues>-0.253860027 0.0783777609</leafValues></_>
        <_>
          <internalNodes>0 -1 622 -0.0173041411</internalNodes>
          <leafValues>-0.104071878 0.182202011</leafValues></_>
        <_>
          <internalNodes>0 -1 623 -0.0211325847</internalNodes>
          <leafValues>0.186058164 -0.0974817052</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.00330990506</internalNodes>
          <leafValues>0.185801119 -0.11442285</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.00370578771</internalNodes>
          <leafValues>0.308044344 -0.0517703928</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.0011805403</internalNodes>
          <leafValues>-0.271018833 0.0631392077</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.00678155851</internalNodes>
          <leafValues>0.262059361 -0.0733805671</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.0605547279</internalNodes>
          <leafValues>0.240151539 -0.0687952861</leafValues></_>
        <_>
          <internalNodes>0 -1 629 -0.0118313264</internalNodes>
          <leafValues>0.123126872 -0.140617922</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.000304529618</internalNodes>
          <leafValues>-0.0836199671 0.222382307</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.0138593409</internalNodes>
          <leafValues>0.227688 -0.071966216</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.00573168416</internalNodes>
          <leafValues>-0.050149709 0.351339906</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -0.0505346656</internalNodes>
          <leafValues>0.513462126 -0.0315470658</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0290184654</internalNodes>
          <leafValues>-0.540425718 0.0326572917</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.000131478882</internalNodes>
          <leafValues>0.127085522 -0.121950634</leafValues></_>
        <_>
          <internalNodes>0 -1 636 0.000779227121</internalNodes>
          <leafValues>0.0575420372 -0.268405199</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.000911020034</internalNodes>
          <leafValues>-0.280225575 0.0564595163</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.139198035</internalNodes>
          <leafValues>0.0391178429 -0.368178248</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.0110926572</internalNodes>
          <leafValues>0.0794621855 -0.228990287</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.045374684</internalNodes>
          <leafValues>-0.213816732 0.0824100748</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.000283848494</internalNodes>
          <leafValues>0.124325618 -0.113678314</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.126517683</internalNodes>
          <leafValues>0.182488948 -0.101774514</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.350579262</internalNodes>
          <leafValues>-0.526674032 0.0322760306</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.00352140097</internalNodes>
          <leafValues>0.0555960126 -0.249868989</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.00040603755</internalNodes>
          <leafValues>0.143825784 -0.0992342606</leafValues></_>
        <_>
          <internalNodes>0 -1 645 0.0022110967</internalNodes>
          <leafValues>-0.0592433587 0.251274705</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.00237254682</internalNodes>
          <leafValues>0.0483395644 -0.293895513</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.0561522096</internalNodes>
          <leafValues>-0.0219774302 0.69969511</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.00447096676</internalNodes>
          <leafValues>-0.0336285457 0.400679797</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.0366364047</internalNodes>
          <leafValues>0.0231449977 -0.626489878</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.0103327585</internalNodes>
          <leafValues>0.227674469 -0.0615311749</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.0534913354</internalNodes>
          <leafValues>-0.566491485 0.0248036142</leafValues></_>
        <_>
          <internalNodes>0 -1 652 0.0319711119</internalNodes>
          <leafValues>-0.0211975407 0.736147404</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.188668966</internalNodes>
          <leafValues>0.369048208 -0.0342593566</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.0399307534</internalNodes>
          <leafValues>0.339747369 -0.0361512899</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.00321696326</internalNodes>
          <leafValues>0.168919802 -0.0736387074</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.133915856</internalNodes>
          <leafValues>0.0177094713 -0.714510798</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.00224755704</internalNodes>
          <leafValues>-0.351159334 0.0332329199</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.0578887835</internalNodes>
          <leafValues>0.2293493 -0.057164263</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0779519528</internalNodes>
          <leafValues>-0.115805395 0.122287102</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.0490501374</internalNodes>
          <leafValues>0.0439929701 -0.289688796</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.0303725377</internalNodes>
          <leafValues>0.581526101 -0.0233156476</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.110119969</internalNodes>
          <leafValues>-0.126249537 0.105844758</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.000180785137</internalNodes>
          <leafValues>0.0560558885 -0.230552226</leafValues></_>
        <_>
          <internalNodes>0 -1 664 0.00429606158</internalNodes>
          <leafValues>-0.0676365122 0.196635053</leafValues></_>
        <_>
          <internalNodes>0 -1 665 0.00946176983</internalNodes>
          <leafValues>0.068025209 -0.204542801</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.452820152</internalNodes>
          <leafValues>-0.473820984 0.025695039</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.00318943849</internalNodes>
          <leafValues>-0.0946257338 0.130697414</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.00342728896</internalNodes>
          <leafValues>0.026228046 -0.492272288</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.00186984241</internalNodes>
          <leafValues>0.137662336 -0.0942405239</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.0681980029</internalNodes>
          <leafValues>0.187219739 -0.0670561343</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.0151093034</internalNodes>
          <leafValues>0.210229963 -0.0650207475</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.297827899</internalNodes>
          <leafValues>0.0155086098 -0.849804938</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.00104817678</internalNodes>
          <leafValues>0.172311068 -0.0735154524</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.189450756</internalNodes>
          <leafValues>-0.0214828961 0.554496288</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.014678508</internalNodes>
          <leafValues>0.0482351929 -0.322492599</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.0154898986</internalNodes>
          <leafValues>0.0159686599 -0.724629641</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.000857215724</internalNodes>
          <leafValues>-0.0665845275 0.205169544</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.000574655365</internalNodes>
          <leafValues>-0.316777974 0.0421021618</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.00202928996</internalNodes>
          <leafValues>0.121678613 -0.100885957</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.000426254002</internalNodes>
          <leafValues>0.14494741 -0.106064454</leafValues></_>
        <_>
          <internalNodes>0 -1 681 0.0108301379</internalNodes>
          <leafValues>-0.0781239271 0.188304499</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.299133539</internalNodes>
          <leafValues>-0.73165983 0.0185766388</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.0192951076</internalNodes>
          <leafValues>-0.0277926475 0.510221779</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.000897756894</internalNodes>
          <leafValues>0.12796022 -0.0944821015</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.0722130984</internalNodes>
          <leafValues>-0.0400325321 0.329737067</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.457291842</internalNodes>
          <leafValues>-0.241347775 0.0650944486</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.318660885</internalNodes>
          <leafValues>0.479239732 -0.0282235965</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.176564664</internalNodes>
          <leafValues>-0.677399814 0.0199806206</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.000531584781</internalNodes>
          <leafValues>0.120165549 -0.100613348</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.00254936283</internalNodes>
          <leafValues>0.209232703 -0.0636827275</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.407222778</internalNodes>
          <leafValues>-0.244868621 0.0557580329</leafValues></_>
        <_>
          <internalNodes>0 -1 692 0.00396824069</internalNodes>
          <leafValues>-0.0632394999 0.203063279</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.0029382091</internalNodes>
          <leafValues>0.12787208 -0.102793932</leafValues></_>
        <_>
          <internalNodes>0 -1 694 -0.0543322116</internalNodes>
          <leafValues>0.468185633 -0.0294130612</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.00151097146</internalNodes>
          <leafValues>0.128743097 -0.0923283398</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.0085499268</internalNodes>
          <leafValues>0.0385853499 -0.288299739</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.00209006015</internalNodes>
          <leafValues>-0.237475127 0.0611156486</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.0312681422</internalNodes>
          <leafValues>0.277023792 -0.0465444922</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.0112198982</internalNodes>
          <leafValues>-0.0851803645 0.149807066</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.00106434466</internalNodes>
          <leafValues>0.0982852653 -0.126720279</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.0259094462</internalNodes>
          <leafValues>0.169212773 -0.0743695721</leafValues></_>
        <_>
          <internalNodes>0 -1 701 0.00320243835</internalNodes>
          <leafValues>-0.0873641819 0.150479555</leafValues></_>
        <_>
          <internalNodes>0 -1 702 0.024352096</internalNodes>
          <leafValues>0.045363728 -0.293644667</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.163436502</internalNodes>
          <leafValues>-0.0201441944 0.77818203</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.0343958735</internalNodes>
          <leafValues>0.176586926 -0.0640452057</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0319417119</internalNodes>
          <leafValues>-0.0214286428 0.577044189</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.14810562</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 706 0.0137848947</internalNodes>
          <leafValues>-0.126276866 0.224434078</leafValues></_>
        <_>
          <internalNodes>0 -1 707 0.000212758372</internalNodes>
          <leafValues>0.0723003 -0.32454145</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.00190715701</internalNodes>
          <leafValues>-0.284191579 0.0719332621</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.0111061158</internalNodes>
          <leafValues>-0.147821754 0.136555359</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.0183083899</internalNodes>
          <leafValues>0.17467241 -0.11453779</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.000183696204</internalNodes>
          <leafValues>-0.249483913 0.068883881</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.0157891531</internalNodes>
          <leafValues>-0.0561460406 0.299193054</leafValues></_>
        <_>
          <internalNodes>0 -1 712 0.000566206407</internalNodes>
          <leafValues>0.0452119522 -0.350344032</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.000122726953</internalNodes>
          <leafValues>0.12907438 -0.115134232</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.0155241638</internalNodes>
          <leafValues>0.119091108 -0.125074089</leafValues></_>
        <_>
          <internalNodes>0 -1 715 0.00264354725</internalNodes>
          <leafValues>-0.0788771212 0.219237253</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.073021546</internalNodes>
          <leafValues>-0.0935782865 0.153597549</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.0249610431</internalNodes>
          <leafValues>-0.0387268737 0.389000922</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.000335545279</internalNodes>
          <leafValues>0.124458842 -0.108895846</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.0276920889</internalNodes>
          <leafValues>-0.413707614 0.0342036746</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.0190369375</internalNodes>
          <leafValues>-0.0670560151 0.186952099</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.00843437947</internalNodes>
          <leafValues>-0.0702442527 0.186308876</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.000715489208</internalNodes>
          <leafValues>-0.263494462 0.0549624003</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.00281446334</internalNodes>
          <leafValues>0.0416061878 -0.287815928</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.00119543332</internalNodes>
          <leafValues>0.1748375 -0.0778551325</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.101558954</internalNodes>
          <leafValues>0.0447971299 -0.281359941</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.00576704182</internalNodes>
          <leafValues>0.0519481562 -0.251733124</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.041579783</internalNodes>
          <leafValues>0.546657145 -0.0246843006</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -0.00497044856</internalNodes>
          <leafValues>-0.237399533 0.0517883934</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.00283827633</internalNodes>
          <leafValues>-0.0332672074 0.343447328</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.126871124</internalNodes>
          <leafValues>-0.0209367871 0.520759642</leafValues></_>
        <_>
          <internalNodes>0 -1 731 0.000541980378</internalNodes>
          <leafValues>-0.0895051286 0.128852829</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.0431290902</internalNodes>
          <leafValues>-0.0375234857 0.300088018</leafValues></_>
        <_>
          <internalNodes>0 -1 733 0.379418612</internalNodes>
          <leafValues>0.0176166482 -0.812748909</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.0568193831</internalNodes>
          <leafValues>-0.819569945 0.010218638</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00163187843</internalNodes>
          <leafValues>-0.21930097 0.0508413315</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.0392772183</internalNodes>
          <leafValues>-0.0192153994 0.581971407</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.0233686175</internalNodes>
          <leafValues>0.0464982651 -0.323877573</leafValues></_>
        <_>
          <internalNodes>0 -1 738 0.00477265008</internalNodes>
          <leafValues>-0.0624179244 0.178380534</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.000323611952</internalNodes>
          <leafValues>0.111630917 -0.106365845</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.00405936129</internalNodes>
          <leafValues>-0.0871874988 0.125174016</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.0633022487</internalNodes>
          <leafValues>-0.0543208979 0.20758009</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.00174207869</internalNodes>
          <leafValues>0.0246745497 -0.439268053</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.0269802772</internalNodes>
          <leafValues>0.31341961 -0.0353888012</leafValues></_>
        <_>
          <internalNodes>0 -1 744 -0.0144711453</internalNodes>
          <leafValues>0.166478977 -0.072764948</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.785276294</internalNodes>
          <leafValues>0.611074924 -0.0182430241</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.0226561837</internalNodes>
          <leafValues>0.0187505446 -0.672306836</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.00474986807</internalNodes>
          <leafValues>-0.0437810346 0.2546978</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -7.7971119e-05</internalNodes>
          <leafValues>0.109918758 -0.0945160016</leafValues></_>
        <_>
          <internalNodes>0 -1 748 8.17006658e-05</internalNodes>
          <leafValues>-0.0828559324 0.13736099</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.157834142</internalNodes>
          <leafValues>-0.817434967 0.0128517831</leafValues></_>
        <_>
          <internalNodes>0 -1 750 0.0451245159</internalNodes>
          <leafValues>-0.0341247767 0.327214986</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.0031462987</internalNodes>
          <leafValues>0.150472134 -0.0753235593</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.0203203596</internalNodes>
          <leafValues>-0.453406274 0.0270791966</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.193612084</internalNodes>
          <leafValues>0.0103843836 -0.926443279</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.00127488561</internalNodes>
          <leafValues>-0.273451746 0.0334106721</leafValues></_>
        <_>
          <internalNodes>0 -1 755 0.0210910589</internalNodes>
          <leafValues>-0.0174129382 0.617262721</leafValues></_>
        <_>
          <internalNodes>0 -1 756 -0.00447368668</internalNodes>
          <leafValues>-0.0272350032 0.335982323</leafValues></_>
        <_>
          <internalNodes>0 -1 757 0.0233310424</internalNodes>
          <leafValues>-0.0523212142 0.20539175</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.00121162646</internalNodes>
          <leafValues>-0.134254813 0.075888522</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.0387258455</internalNodes>
          <leafValues>0.351594687 -0.0271490533</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.245994464</internalNodes>
          <leafValues>0.319189101 -0.0283492431</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.0085604433</internalNodes>
          <leafValues>-0.190152377 0.0661711022</leafValues></_>
        <_>
          <internalNodes>0 -1 762 -0.0162413158</internalNodes>
          <leafValues>-0.229366809 0.0443412662</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.00177173153</internalNodes>
          <leafValues>0.0626841858 -0.168800727</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.000910016359</internalNodes>
          <leafValues>0.241390601 -0.0440781824</leafValues></_>
        <_>
          <internalNodes>0 -1 764 0.00223197555</internalNodes>
          <leafValues>0.0461338647 -0.211397946</leafValues></_>
        <_>
          <internalNodes>0 -1 765 -0.000353397307</internalNodes>
          <leafValues>0.141549408 -0.0677892342</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.000229017751</internalNodes>
          <leafValues>-0.0622938946 0.184782162</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0855441391</internalNodes>
          <leafValues>-0.470017344 0.0221308116</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.131560683</internalNodes>
          <leafValues>0.252241701 -0.0427919589</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.0772184581</internalNodes>
          <leafValues>-0.25354898 0.039231807</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.00813317485</internalNodes>
          <leafValues>-0.367943287 0.0262025539</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.034303505</internalNodes>
          <leafValues>-0.0271565691 0.377417743</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.0493981801</internalNodes>
          <leafValues>0.013699417 -0.803719044</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.011684278</internalNodes>
          <leafValues>-0.0214375239 0.535613239</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.0831983387</internalNodes>
          <leafValues>0.0127035165 -0.890817046</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.00773997046</internalNodes>
          <leafValues>-0.0447505154 0.256877661</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.00836667418</internalNodes>
          <leafValues>-0.0482756272 0.223013654</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.084201768</internalNodes>
          <leafValues>0.0121181328 -0.926353216</leafValues></_>
        <_>
          <internalNodes>0 -1 722 0.000287416391</internalNodes>
          <leafValues>0.0514685474 -0.190204069</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.0496864393</internalNodes>
          <leafValues>0.0155663807 -0.608283281</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.000142923149</internalNodes>
          <leafValues>0.112252817 -0.0848573521</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.028522443</internalNodes>
          <leafValues>-0.129967153 0.0868920758</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.00465116836</internalNodes>
          <leafValues>-0.274576038 0.0388419256</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.000688288244</internalNodes>
          <leafValues>-0.217328817 0.0463787019</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.0706809014</internalNodes>
          <leafValues>-0.423580915 0.0243708175</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.000243330287</internalNodes>
          <leafValues>0.126354635 -0.082667239</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.141378522</internalNodes>
          <leafValues>-0.227826625 0.0426085144</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0109816436</internalNodes>
          <leafValues>0.224545643 -0.0451180302</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0195927024</internalNodes>
          <leafValues>-0.0641015917 0.156800881</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.113300256</internalNodes>
          <leafValues>0.575248361 -0.0158287212</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.0483740419</internalNodes>
          <leafValues>-0.0329085886 0.269185334</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.0125099504</internalNodes>
          <leafValues>0.116648756 -0.0815107226</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.000612488657</internalNodes>
          <leafValues>-0.0785953552 0.123521253</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.00419683196</internalNodes>
          <leafValues>0.122529402 -0.0818375275</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.084695816</internalNodes>
          <leafValues>-0.0156334918 0.624184072</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.0388464779</internalNodes>
          <leafValues>-0.0206336938 0.415864289</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.0331427269</internalNodes>
          <leafValues>0.046054773 -0.2284033</leafValues></_>
        <_>
          <internalNodes>0 -1 795 0.116006583</internalNodes>
          <leafValues>0.0151510378 -0.613929451</leafValues></_>
        <_>
          <internalNodes>0 -1 796 0.00152960792</internalNodes>
          <leafValues>0.0539238751 -0.179716423</leafValues></_>
        <_>
          <internalNodes>0 -1 797 -0.111810237</internalNodes>
          <leafValues>-0.281121999 0.0343476422</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.00288699009</internalNodes>
          <leafValues>0.164409801 -0.063585341</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.00242875097</internalNodes>
          <leafValues>0.0248885155 -0.385837585</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.131299064</internalNodes>
          <leafValues>0.0476538315 -0.200337797</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.15642178</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 801 -0.0193449836</internalNodes>
          <leafValues>0.231604114 -0.110537685</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.0102414954</internalNodes>
          <leafValues>-0.158331424 0.137446284</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.000165565638</internalNodes>
          <leafValues>-0.297427058 0.0627402887</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.000177027046</internalNodes>
          <leafValues>0.0571092106 -0.32358253</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.0143381897</internalNodes>
          <leafValues>-0.137528807 0.138591468</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.0499058887</internalNodes>
          <leafValues>-0.0862061828 0.20523423</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.00215571187</internalNodes>
          <leafValues>0.195873067 -0.0791888237</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.000267057971</internalNodes>
          <leafValues>0.157790467 -0.0988722891</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.00412445702</internalNodes>
          <leafValues>0.248769164 -0.0580558293</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.033490885</internalNodes>
          <leafValues>-0.0879571438 0.151878074</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.146500915</internalNodes>
          <leafValues>-0.139015675 0.0967045054</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.000250392128</internalNodes>
          <leafValues>0.097006768 -0.147536635</leafValues></_>
        <_>
          <internalNodes>0 -1 812 0.0244346298</internalNodes>
          <leafValues>-0.0383302458 0.368775308</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.016420519</internalNodes>
          <leafValues>-0.204671517 0.0665603578</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.003557235</internalNodes>
          <leafValues>0.0791585743 -0.200257733</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.0452128872</internalNodes>
          <leafValues>0.0335910432 -0.391784847</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0171256997</internalNodes>
          <leafValues>-0.0663080961 0.211672381</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.0165036023</internalNodes>
          <leafValues>0.242655322 -0.0555089712</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0125745106</internalNodes>
          <leafValues>0.300553501 -0.0424313173</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0870846733</internalNodes>
          <leafValues>0.580043912 -0.0219740216</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.12354666</internalNodes>
          <leafValues>0.75416261 -0.0130409868</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.000229619764</internalNodes>
          <leafValues>0.114026763 -0.104619794</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.000693740905</internalNodes>
          <leafValues>0.120821476 -0.0912866518</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.0924948752</internalNodes>
          <leafValues>0.243518263 -0.0583719127</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.00191105367</internalNodes>
          <leafValues>-0.213083297 0.0756099075</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.00411680993</internalNodes>
          <leafValues>0.193002343 -0.0643675849</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.284821749</internalNodes>
          <leafValues>-0.251874119 0.048294995</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.0180548541</internalNodes>
          <leafValues>-0.405183703 0.0290090218</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.000120827855</internalNodes>
          <leafValues>0.0866845623 -0.148499131</leafValues></_>
        <_>
          <internalNodes>0 -1 829 0.060967274</internalNodes>
          <leafValues>0.0221785177 -0.538078666</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.000269684446</internalNodes>
          <leafValues>-0.0766085833 0.149336457</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.000703543425</internalNodes>
          <leafValues>0.165031046 -0.0837406591</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.000211524835</internalNodes>
          <leafValues>0.108371869 -0.104458407</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.00179675373</internalNodes>
          <leafValues>-0.24031052 0.0474230386</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.00890093856</internalNodes>
          <leafValues>-0.622854829 0.0165967532</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.000858539948</internalNodes>
          <leafValues>0.0302679483 -0.320514321</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.150995523</internalNodes>
          <leafValues>-0.49307999 0.0206188504</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.000965016894</internalNodes>
          <leafValues>-0.0830856413 0.129082948</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.0029991148</internalNodes>
          <leafValues>-0.158809781 0.0672024935</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.0459976569</internalNodes>
          <leafValues>0.472014189 -0.025020754</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.000508060446</internalNodes>
          <leafValues>0.179766968 -0.0590188056</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.000498778303</internalNodes>
          <leafValues>-0.0605836548 0.167200968</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.000532796024</internalNodes>
          <leafValues>0.172730491 -0.0722134858</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.000184139717</internalNodes>
          <leafValues>-0.204476148 0.0512466952</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.00526727736</internalNodes>
          <leafValues>0.0128476834 -0.777333438</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.0144657325</internalNodes>
          <leafValues>-0.0552018471 0.19199343</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.0118230954</internalNodes>
          <leafValues>0.0508370399 -0.292422622</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.00514927786</internalNodes>
          <leafValues>-0.182243615 0.0736257061</leafValues></_>
        <_>
          <internalNodes>0 -1 846 0.0105627086</internalNodes>
          <leafValues>0.016603807 -0.614880681</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.202898979</internalNodes>
          <leafValues>-0.389105737 0.0256625563</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.00140252907</internalNodes>
          <leafValues>0.166573405 -0.0937048644</leafValues></_>
        <_>
          <internalNodes>0 -1 849 0.0280774683</internalNodes>
          <leafValues>-0.036502257 0.315441221</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.000188406411</internalNodes>
          <leafValues>0.0500046685 -0.232324332</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.00852073915</internalNodes>
          <leafValues>-0.558281839 0.0193971377</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.337868243</internalNodes>
          <leafValues>-0.438872159 0.0199487898</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.269403875</internalNodes>
          <leafValues>0.740345061 -0.0151786665</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.00819104165</internalNodes>
          <leafValues>-0.160037503 0.0651075616</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.153282136</internalNodes>
          <leafValues>0.33590278 -0.0348831229</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0275106318</internalNodes>
          <leafValues>-0.192592472 0.0619241744</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.0166807659</internalNodes>
          <leafValues>-0.308757693 0.0343826525</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0777354017</internalNodes>
          <leafValues>0.550293446 -0.0211919919</leafValues></_>
        <_>
          <internalNodes>0 -1 858 0.0186511651</internalNodes>
          <leafValues>-0.0475807451 0.240717098</leafValues></_>
        <_>
          <internalNodes>0 -1 859 0.0237788688</internalNodes>
          <leafValues>-0.0345556326 0.296329737</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -0.0407884717</internalNodes>
          <leafValues>0.355784774 -0.0292016678</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.00248729531</internalNodes>
          <leafValues>0.0352377705 -0.31130904</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.000161287084</internalNodes>
          <leafValues>-0.0912129954 0.1095623</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.00317252823</internalNodes>
          <leafValues>0.0142312385 -0.658394039</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.213060021</internalNodes>
          <leafValues>0.00884798821 -0.844001412</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.00210770126</internalNodes>
          <leafValues>0.0311888698 -0.268216699</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.0653679967</internalNodes>
          <leafValues>0.0368167236 -0.251067847</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.000327009417</internalNodes>
          <leafValues>0.14982447 -0.0628781766</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.344319671</internalNodes>
          <leafValues>-0.594757617 0.0155455861</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.0594379976</internalNodes>
          <leafValues>0.605221987 -0.0214916766</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.10808444</internalNodes>
          <leafValues>-0.0680468008 0.144500449</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.0029689027</internalNodes>
          <leafValues>0.233909145 -0.0490452349</leafValues></_>
        <_>
          <internalNodes>0 -1 872 0.000909235561</internalNodes>
          <leafValues>-0.108434848 0.120347135</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.00667789858</internalNodes>
          <leafValues>0.183800474 -0.0649867728</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.0106961075</internalNodes>
          <leafValues>-0.247426614 0.0425491259</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0110672945</internalNodes>
          <leafValues>0.198598787 -0.0494150855</leafValues></_>
        <_>
          <internalNodes>0 -1 876 8.16221291e-05</internalNodes>
          <leafValues>-0.090733923 0.114745364</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.00307111116</internalNodes>
          <leafValues>-0.106791727 0.0916355848</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.00631443597</internalNodes>
          <leafValues>0.0438648686 -0.216410935</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.0561895147</internalNodes>
          <leafValues>-0.0154524818 0.612894893</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.000263634895</internalNodes>
          <leafValues>0.110304266 -0.0894653425</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.128482997</internalNodes>
          <leafValues>-0.0573344603 0.159605771</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.112569153</internalNodes>
          <leafValues>0.215247303 -0.0465323813</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.000722828438</internalNodes>
          <leafValues>0.05185562 -0.194174394</leafValues></_>
        <_>
          <internalNodes>0 -1 884 -0.0131392758</internalNodes>
          <leafValues>-0.510388672 0.0180231724</leafValues></_>
        <_>
          <internalNodes>0 -1 885 0.00960012712</internalNodes>
          <leafValues>-0.05633609 0.159755349</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.00268092845</internalNodes>
          <leafValues>0.132040218 -0.0774636716</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.0245767087</internalNodes>
          <leafValues>-0.0878972709 0.113263927</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.015528921</internalNodes>
          <leafValues>0.522014797 -0.0173611864</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.00108712236</internalNodes>
          <leafValues>0.0409831628 -0.244163945</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.0003488863</internalNodes>
          <leafValues>0.143845588 -0.0616519935</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.00048556854</internalNodes>
          <leafValues>-0.0529955253 0.191453308</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.00651487987</internalNodes>
          <leafValues>-0.0283095799 0.329899102</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.204743862</internalNodes>
          <leafValues>0.463844627 -0.0211028568</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.118350744</internalNodes>
          <leafValues>-0.372106016 0.0269068647</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.0800395384</internalNodes>
          <leafValues>-0.0613641329 0.185590252</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.00102571258</internalNodes>
          <leafValues>0.0916494578 -0.107637867</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.10353613</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 896 0.000223982657</internalNodes>
          <leafValues>-0.151860923 0.139138058</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.00624944037</internalNodes>
          <leafValues>0.235825479 -0.0925774053</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.000247864606</internalNodes>
          <leafValues>0.121555343 -0.157062188</leafValues></_>
        <_>
          <internalNodes>0 -1 899 0.00645321328</internalNodes>
          <leafValues>-0.0956819952 0.171029404</leafValues></_>
        <_>
          <internalNodes>0 -1 900 0.0299750604</internalNodes>
          <leafValues>0.0389285199 -0.374673963</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.000263249269</internalNodes>
          <leafValues>-0.142477468 0.113391817</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.147667289</internalNodes>
          <leafValues>0.509135962 -0.0326066837</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.00990633294</internalNodes>
          <leafValues>0.116279349 -0.148805171</leafValues></_>
        <_>
          <internalNodes>0 -1 904 0.0282377396</internalNodes>
          <leafValues>-0.0615570173 0.250351697</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.00556875346</internalNodes>
          <leafValues>0.171061844 -0.0838971958</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.000174660148</internalNodes>
          <leafValues>0.047729075 -0.274290562</leafValues></_>
        <_>
          <internalNodes>0 -1 907 0.000325805973</internalNodes>
          <leafValues>-0.0744651034 0.17368181</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.0195775852</internalNodes>
          <leafValues>0.494259953 -0.0243550949</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.0884448066</internalNodes>
          <leafValues>0.0577894412 -0.224281788</leafValues></_>
        <_>
          <internalNodes>0 -1 910 0.000161274802</internalNodes>
          <leafValues>0.0471587777 -0.253866106</leafValues></_>
        <_>
          <internalNodes>0 -1 911 0.0141062066</internalNodes>
          <leafValues>-0.0473675244 0.237443522</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.222241148</internalNodes>
          <leafValues>0.638874054 -0.0180010814</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.000146660066</internalNodes>
          <leafValues>0.0990755111 -0.128991827</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -7.69446197e-05</internalNodes>
          <leafValues>0.12585704 -0.11032676</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.257218659</internalNodes>
          <leafValues>-0.689017415 0.0165733248</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.145861</internalNodes>
          <leafValues>0.297475398 -0.0487775095</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.126687199</internalNodes>
          <leafValues>0.424796522 -0.025568068</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.0795903876</internalNodes>
          <leafValues>-0.04485403 0.262007505</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.0139602553</internalNodes>
          <leafValues>0.312841445 -0.0431744494</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.0182963051</internalNodes>
          <leafValues>-0.063657701 0.199258745</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.00220093317</internalNodes>
          <leafValues>-0.0547884107 0.239061564</leafValues></_>
        <_>
          <internalNodes>0 -1 922 0.00242135394</internalNodes>
          <leafValues>0.0165445991 -0.68995589</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.170557886</internalNodes>
          <leafValues>-0.823939085 0.00967275165</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.000304614543</internalNodes>
          <leafValues>0.130728915 -0.0790340528</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.00323435501</internalNodes>
          <leafValues>0.127603799 -0.0804210454</leafValues></_>
        <_>
          <internalNodes>0 -1 925 0.00586554501</internalNodes>
          <leafValues>-0.0485679582 0.23667106</leafValues></_>
        <_>
          <internalNodes>0 -1 926 0.105366722</internalNodes>
          <leafValues>0.0265336633 -0.431372136</leafValues></_>
        <_>
          <internalNodes>0 -1 927 0.00323818857</internalNodes>
          <leafValues>0.020448938 -0.491888136</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.0105106048</internalNodes>
          <leafValues>-0.275151551 0.0329203419</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.00753222965</internalNodes>
          <leafValues>-0.421799034 0.0239064395</leafValues></_>
        <_>
          <internalNodes>0 -1 930 0.327457428</internalNodes>
          <leafValues>0.0122994184 -0.745792925</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.035794802</internalNodes>
          <leafValues>-0.051425036 0.219039366</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.00013906596</internalNodes>
          <leafValues>0.0910791084 -0.125249177</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.000345310196</internalNodes>
          <leafValues>-0.0858311579 0.111383907</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.00431111176</internalNodes>
          <leafValues>0.0232975725 -0.40820995</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.0574448593</internalNodes>
          <leafValues>-0.0627894178 0.193222314</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0134755801</internalNodes>
          <leafValues>-0.0486350358 0.210651875</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.185686529</internalNodes>
          <leafValues>-0.498791754 0.0221270639</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.230987996</internalNodes>
          <leafValues>-0.688068807 0.0122379726</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.0323205963</internalNodes>
          <leafValues>0.0115458239 -0.712499499</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.357021809</internalNodes>
          <leafValues>-0.823722422 0.00969709922</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.027704034</internalNodes>
          <leafValues>0.398248196 -0.0264041536</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0354072452</internalNodes>
          <leafValues>-0.185001463 0.0623009019</leafValues></_>
        <_>
          <internalNodes>0 -1 943 0.00915579684</internalNodes>
          <leafValues>-0.048844669 0.199377865</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.0011775723</internalNodes>
          <leafValues>-0.193556622 0.0535608269</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.0510789081</internalNodes>
          <leafValues>0.0696789473 -0.162712812</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.0992124081</internalNodes>
          <leafValues>-0.0253287945 0.434112042</leafValues></_>
        <_>
          <internalNodes>0 -1 947 0.00372917065</internalNodes>
          <leafValues>-0.0484053195 0.188172922</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.000224581017</internalNodes>
          <leafValues>-0.243815631 0.0410135686</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.00311590265</internalNodes>
          <leafValues>-0.0467937179 0.207141191</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.0236767195</internalNodes>
          <leafValues>0.043628525 -0.244314313</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.0194802918</internalNodes>
          <leafValues>-0.0185236502 0.540772617</leafValues></_>
        <_>
          <internalNodes>0 -1 951 6.87325228e-05</internalNodes>
          <leafValues>-0.0818906352 0.118335441</leafValues></_>
        <_>
          <internalNodes>0 -1 952 0.00325901899</internalNodes>
          <leafValues>0.0477686189 -0.243164688</leafValues></_>
        <_>
          <internalNodes>0 -1 953 -0.104592569</internalNodes>
          <leafValues>-0.556165814 0.0163059626</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0.00310138753</internalNodes>
          <leafValues>-0.0498721823 0.195575193</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.00535157882</internalNodes>
          <leafValues>0.16324167 -0.0575555526</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.000542984111</internalNodes>
          <leafValues>0.198357701 -0.0478853136</leafValues></_>
        <_>
          <internalNodes>0 -1 957 0.0114655066</internalNodes>
          <leafValues>0.0609475262 -0.172314152</leafValues></_>
        <_>
          <internalNodes>0 -1 958 0.00801471435</internalNodes>
          <leafValues>-0.0404600464 0.237695947</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.00211616629</internalNodes>
          <leafValues>0.131408051 -0.0810528174</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.0339182429</internalNodes>
          <leafValues>0.128587723 -0.0815949515</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0144320168</internalNodes>
          <leafValues>-0.042436976 0.255233318</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.00136803347</internalNodes>
          <leafValues>0.0172666442 -0.610340297</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.00332955923</internalNodes>
          <leafValues>-0.0718527958 0.140323281</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.0160557814</internalNodes>
          <leafValues>0.0498609357 -0.237324387</leafValues></_>
        <_>
          <internalNodes>0 -1 965 -0.000272788224</internalNodes>
          <leafValues>0.094603546 -0.102501281</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.185540169</internalNodes>
          <leafValues>0.560732007 -0.0198232271</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.00786565244</internalNodes>
          <leafValues>0.298461735 -0.0308273211</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.0957274213</internalNodes>
          <leafValues>0.805366397 -0.0118181976</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.13930434</internalNodes>
          <leafValues>-0.876595914 0.0137845827</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.0720699653</internalNodes>
          <leafValues>-0.468336046 0.0179506149</leafValues></_>
        <_>
          <internalNodes>0 -1 971 -0.00292299315</internalNodes>
          <leafValues>0.238188744 -0.0490859859</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.00986579992</internalNodes>
          <leafValues>0.0174985994 -0.589009523</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.000138577365</internalNodes>
          <leafValues>-0.06813173 0.135542214</leafValues></_>
        <_>
          <internalNodes>0 -1 974 0.149218649</internalNodes>
          <leafValues>0.012218954 -0.767588735</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.0205606595</internalNodes>
          <leafValues>-0.0243228804 0.459902316</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.0536228381</internalNodes>
          <leafValues>0.0369900316 -0.307384521</leafValues></_>
        <_>
          <internalNodes>0 -1 977 0.0210003871</internalNodes>
          <leafValues>-0.0328125879 0.307622105</leafValues></_>
        <_>
          <internalNodes>0 -1 978 0.000627897389</internalNodes>
          <leafValues>0.0498891771 -0.202333167</leafValues></_>
        <_>
          <internalNodes>0 -1 979 9.96666931e-05</internalNodes>
          <leafValues>-0.0721557364 0.139899194</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.292670429</internalNodes>
          <leafValues>-0.160943836 0.071291931</leafValues></_>
        <_>
          <internalNodes>0 -1 981 -0.00661967881</internalNodes>
          <leafValues>0.203846723 -0.0518116914</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.000586927519</internalNodes>
          <leafValues>0.124268815 -0.0920661241</leafValues></_>
        <_>
          <internalNodes>0 -1 983 0.00711561926</internalNodes>
          <leafValues>-0.0645683929 0.151465043</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.0627006292</internalNodes>
          <leafValues>0.487907261 -0.0209172927</leafValues></_>
        <_>
          <internalNodes>0 -1 985 0.00194948656</internalNodes>
          <leafValues>-0.0805172399 0.119727552</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.0269419365</internalNodes>
          <leafValues>-0.478804439 0.0201398786</leafValues></_>
        <_>
          <internalNodes>0 -1 987 -0.0214763451</internalNodes>
          <leafValues>0.123620756 -0.0834764764</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.0642310753</internalNodes>
          <leafValues>0.509649813 -0.0175951105</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.0321941823</internalNodes>
          <leafValues>-0.144254088 0.0666091368</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.000151267712</internalNodes>
          <leafValues>-0.0785520896 0.121593148</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.00639615953</internalNodes>
          <leafValues>-0.0613524653 0.162674189</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.00261392677</internalNodes>
          <leafValues>-0.676464319 0.0137267569</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.00421483628</internalNodes>
          <leafValues>0.138960391 -0.0636911541</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.00591671</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 994 -0.16162385</internalNodes>
          <leafValues>0.381008685 -0.0623088293</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.00199967786</internalNodes>
          <leafValues>0.203891769 -0.0785984769</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.000155971487</internalNodes>
          <leafValues>-0.294058353 0.0577173866</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.00787351839</internalNodes>
          <leafValues>-0.237953186 0.0627323836</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.143455893</internalNodes>
          <leafValues>-0.0592562743 0.282982856</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.00188279036</internalNodes>
          <leafValues>-0.116959684 0.135854334</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 0.00220814161</internalNodes>
          <leafValues>0.0445535779 -0.321879864</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0151472185</internalNodes>
          <leafValues>0.0320308879 -0.371363252</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.0343101174</internalNodes>
          <leafValues>-0.0770788342 0.192085445</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.0406940728</internalNodes>
          <leafValues>0.240885988 -0.0585667491</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.0019440446</internalNodes>
          <leafValues>-0.248771161 0.0482584015</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 0.00347163249</internalNodes>
          <leafValues>-0.112042896 0.102788791</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 -0.000334403216</internalNodes>
          <leafValues>-0.213067368 0.059303645</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 0.0336596668</internalNodes>
          <leafValues>-0.0348756164 0.324335158</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -0.000480571762</internalNodes>
          <leafValues>0.153733075 -0.0684791207</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.00102905149</internalNodes>
          <leafValues>0.143751293 -0.0840116069</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.000481369789</internalNodes>
          <leafValues>-0.241467744 0.0455429479</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 0.0388515368</internalNodes>
          <leafValues>0.0155645292 -0.638641655</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.00507267332</internalNodes>
          <leafValues>0.100777581 -0.104012631</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.309657633</internalNodes>
          <leafValues>0.606245816 -0.016958259</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.00139014982</internalNodes>
          <leafValues>-0.0804271623 0.128768697</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 0.305739731</internalNodes>
          <leafValues>0.0132070361 -0.798071325</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.160014629</internalNodes>
          <leafValues>-0.0156789795 0.782125652</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.011229232</internalNodes>
          <leafValues>-0.504903853 0.0223866627</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.158691466</internalNodes>
          <leafValues>0.0220713057 -0.441487879</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.000380560639</internalNodes>
          <leafValues>0.0991457105 -0.102682531</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.0577418208</internalNodes>
          <leafValues>-0.0166140329 0.630212486</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.00226821494</internalNodes>
          <leafValues>0.036468938 -0.295988023</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 0.000114130424</internalNodes>
          <leafValues>-0.109785147 0.102095626</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.0049795825</internalNodes>
          <leafValues>0.245623484 -0.0398893096</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.0178212561</internalNodes>
          <leafValues>-0.0265606549 0.346887827</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.165691316</internalNodes>
          <leafValues>-0.566918254 0.0188609231</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.00401497167</internalNodes>
          <leafValues>0.0221765209 -0.392624855</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.000471088802</internalNodes>
          <leafValues>0.0895600244 -0.102843173</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 0.000280148757</internalNodes>
          <leafValues>-0.0692463815 0.142308056</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.761388063</internalNodes>
          <leafValues>-0.0392272733 0.240442678</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.0337263942</internalNodes>
          <leafValues>0.02472963 -0.4728899</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.0169034898</internalNodes>
          <leafValues>0.0348242745 -0.287362605</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.00941966847</internalNodes>
          <leafValues>0.44822228 -0.0225195102</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.0155435298</internalNodes>
          <leafValues>-0.0617769957 0.164904505</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 0.0222750343</internalNodes>
          <leafValues>-0.0513680875 0.198479578</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 0.000992224668</internalNodes>
          <leafValues>-0.0598745644 0.179204419</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 -0.0382766686</internalNodes>
          <leafValues>0.473300338 -0.0189785399</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.000471066916</internalNodes>
          <leafValues>0.0488521755 -0.192233041</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 0.000682233192</internalNodes>
          <leafValues>-0.115678303 0.0817907378</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.029123392</internalNodes>
          <leafValues>-0.0338667408 0.293512523</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.00763511658</internalNodes>
          <leafValues>-0.0508870147 0.193939552</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 0.0185457394</internalNodes>
          <leafValues>0.0432775021 -0.241036892</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 0.0282045491</internalNodes>
          <leafValues>-0.0162332896 0.610186815</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.061325375</internalNodes>
          <leafValues>0.0348033682 -0.275935203</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.0163035393</internalNodes>
          <leafValues>-0.0287096482 0.335638016</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 -0.0827824622</internalNodes>
          <leafValues>0.269148767 -0.0388064384</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.0652029067</internalNodes>
          <leafValues>0.135396734 -0.0787272826</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.0100145256</internalNodes>
          <leafValues>-0.19388032 0.0594754219</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 0.0150517225</internalNodes>
          <leafValues>-0.0636643693 0.192205906</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.0970616043</internalNodes>
          <leafValues>0.0150344018 -0.680531681</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.00233773096</internalNodes>
          <leafValues>0.152735204 -0.0649407133</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.109351471</internalNodes>
          <leafValues>-0.0816435814 0.118855715</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.162783459</internalNodes>
          <leafValues>-0.571033418 0.0165712722</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.0236477498</internalNodes>
          <leafValues>0.100771137 -0.112036914</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.0517574847</internalNodes>
          <leafValues>-0.0407535359 0.254021823</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.0198259503</internalNodes>
          <leafValues>0.0221061744 -0.417744249</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.00314124674</internalNodes>
          <leafValues>0.119192556 -0.0797874928</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 0.016771432</internalNodes>
          <leafValues>-0.0575906001 0.169029921</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.000597896636</internalNodes>
          <leafValues>0.110163637 -0.0911912024</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.00946875103</internalNodes>
          <leafValues>0.158667192 -0.060548991</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.00744934659</internalNodes>
          <leafValues>0.163253576 -0.0566636734</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.00177158741</internalNodes>
          <leafValues>0.0356806815 -0.249411032</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.0184323639</internalNodes>
          <leafValues>0.0118826004 -0.685032725</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.0367431268</internalNodes>
          <leafValues>0.00886632595 -0.785085678</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.00840733573</internalNodes>
          <leafValues>-0.0169668142 0.609342873</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.00654724939</internalNodes>
          <leafValues>0.0547114722 -0.162663206</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 0.00388285122</internalNodes>
          <leafValues>-0.0896313712 0.101154871</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 -0.00630015228</internalNodes>
          <leafValues>0.218498647 -0.0469467603</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.006414962</internalNodes>
          <leafValues>-0.0865820274 0.0986302868</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.0602991804</internalNodes>
          <leafValues>-0.597750723 0.0168009549</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 0.00435228506</internalNodes>
          <leafValues>0.0179986898 -0.439174861</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.00739126466</internalNodes>
          <leafValues>0.173838973 -0.0508857332</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.000881763175</internalNodes>
          <leafValues>-0.266623527 0.0366663933</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 0.00227969792</internalNodes>
          <leafValues>0.0500152409 -0.171710655</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 0.0326857716</internalNodes>
          <leafValues>-0.0393350385 0.219814762</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 -0.00400728825</internalNodes>
          <leafValues>0.170678437 -0.0543384291</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 0.0125477742</internalNodes>
          <leafValues>-0.0287887156 0.296347737</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.010692222</internalNodes>
          <leafValues>0.294325799 -0.0289003402</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.00331080286</internalNodes>
          <leafValues>0.105011821 -0.0973671004</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 0.00410093088</internalNodes>
          <leafValues>-0.0747845322 0.123175584</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 -0.117649652</internalNodes>
          <leafValues>0.357811153 -0.0312526897</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.0241997465</internalNodes>
          <leafValues>0.250102192 -0.0359001383</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.00127066649</internalNodes>
          <leafValues>0.0375401638 -0.270758122</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.00774638867</internalNodes>
          <leafValues>-0.0658645257 0.142499745</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 -0.000519470312</internalNodes>
          <leafValues>0.171040952 -0.0568109676</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 6.7203182e-05</internalNodes>
          <leafValues>-0.0810958743 0.125325754</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.627846956</internalNodes>
          <leafValues>-0.0457152203 0.197464645</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.0779509395</internalNodes>
          <leafValues>-0.194803819 0.0476185419</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.0101189362</internalNodes>
          <leafValues>0.0432882756 -0.219417468</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 -0.342728019</internalNodes>
          <leafValues>-0.350582063 0.027748147</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.0780023336</internalNodes>
          <leafValues>0.0266081467 -0.310711116</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 -0.00558586558</internalNodes>
          <leafValues>0.182039723 -0.0635131001</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 0.00324622868</internalNodes>
          <leafValues>-0.0781223252 0.124866113</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 -0.013482796</internalNodes>
          <leafValues>-0.491239369 0.0186219756</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.15008366</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1091 -0.0739205554</internalNodes>
          <leafValues>0.258184642 -0.0839376897</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.00145802845</internalNodes>
          <leafValues>0.183538094 -0.0683706626</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.273199499</internalNodes>
          <leafValues>0.663820744 -0.0183647629</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 0.0025772152</internalNodes>
          <leafValues>-0.0963299125 0.13172169</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.0277447365</internalNodes>
          <leafValues>0.184100538 -0.0644993857</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 0.0233451463</internalNodes>
          <leafValues>-0.11886628 0.119891137</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.000643128995</internalNodes>
          <leafValues>-0.179398134 0.0690034553</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.00903119799</internalNodes>
          <leafValues>0.0335848182 -0.33560726</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.0763667896</internalNodes>
          <leafValues>-0.521206856 0.0196796246</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -0.0101775331</internalNodes>
          <leafValues>0.147041708 -0.0820012912</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.00249735941</internalNodes>
          <leafValues>0.156817406 -0.0858521536</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 0.0034255248</internalNodes>
          <leafValues>-0.0891606063 0.171963871</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.00318990136</internalNodes>
          <leafValues>-0.191235244 0.0639545172</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.00626319321</internalNodes>
          <leafValues>-0.100484751 0.109588802</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 0.000505850185</internalNodes>
          <leafValues>-0.0541665964 0.191578269</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.000445175858</internalNodes>
          <leafValues>0.170152679 -0.069675386</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.0041641593</internalNodes>
          <leafValues>-0.0327946097 0.363814384</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 -0.171265602</internalNodes>
          <leafValues>-0.437534153 0.0262910351</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.13847515</internalNodes>
          <leafValues>-0.651296675 0.014441899</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 -0.00177282293</internalNodes>
          <leafValues>-0.288899869 0.0340032764</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.000180315343</internalNodes>
          <leafValues>-0.208784655 0.0469277315</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 0.0517198816</internalNodes>
          <leafValues>0.0391446874 -0.276255786</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.0267729796</internalNodes>
          <leafValues>-0.0476019271 0.217061475</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 -0.00727199716</internalNodes>
          <leafValues>0.0298280008 -0.388834476</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.0192495435</internalNodes>
          <leafValues>-0.376050681 0.0256974604</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 -0.000299321982</internalNodes>
          <leafValues>0.0908238739 -0.106449887</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 -0.154094741</internalNodes>
          <leafValues>-0.826916754 0.0123987002</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 0.118082345</internalNodes>
          <leafValues>-0.0298129227 0.386397064</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.000302384607</internalNodes>
          <leafValues>0.089828074 -0.126145571</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 -0.0151412552</internalNodes>
          <leafValues>-0.231916979 0.05051497</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 0.246700957</internalNodes>
          <leafValues>0.0119625581 -0.754044414</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.00616035331</internalNodes>
          <leafValues>-0.252401441 0.0363171138</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.000269204553</internalNodes>
          <leafValues>0.157676905 -0.0597029664</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 -0.0464363769</internalNodes>
          <leafValues>-0.0796762779 0.158050194</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.000210639366</internalNodes>
          <leafValues>0.118486665 -0.10100539</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 0.000110509878</internalNodes>
          <leafValues>-0.0893137828 0.117996216</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.00827305391</internalNodes>
          <leafValues>-0.077184774 0.162343398</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 0.00104654452</internalNodes>
          <leafValues>-0.0450469851 0.207228675</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 0.0172831938</internalNodes>
          <leafValues>0.0232275166 -0.410709441</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.00232783402</internalNodes>
          <leafValues>-0.678349912 0.0125083281</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.00321082119</internalNodes>
          <leafValues>0.160911411 -0.0588064715</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 -0.000158356968</internalNodes>
          <leafValues>0.0978291631 -0.113757253</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 -0.000278238673</internalNodes>
          <leafValues>0.124695562 -0.0757457018</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.041111812</internalNodes>
          <leafValues>0.652246356 -0.0144378543</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 0.00570779573</internalNodes>
          <leafValues>-0.0504075512 0.175974339</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.0182921831</internalNodes>
          <leafValues>0.0797140002 -0.118536152</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 -0.00220983569</internalNodes>
          <leafValues>0.219150066 -0.0476686098</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 0.000527891796</internalNodes>
          <leafValues>-0.0998207107 0.106730685</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 -0.000165517689</internalNodes>
          <leafValues>-0.219042942 0.0419648662</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 -0.00277017243</internalNodes>
          <leafValues>0.194073394 -0.0499797687</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -0.00502720242</internalNodes>
          <leafValues>-0.594450891 0.016004255</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.02263695</internalNodes>
          <leafValues>0.686079562 -0.0155901304</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.000259591092</internalNodes>
          <leafValues>0.159484476 -0.0579460934</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.000158703318</internalNodes>
          <leafValues>0.0423880741 -0.229592711</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -0.0157435574</internalNodes>
          <leafValues>-0.0229548123 0.400709063</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.0117879258</internalNodes>
          <leafValues>-0.161582455 0.0606097803</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.00418743491</internalNodes>
          <leafValues>0.0125172129 -0.755250752</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.116925612</internalNodes>
          <leafValues>-0.134755373 0.0694814697</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.128512233</internalNodes>
          <leafValues>0.637827158 -0.0191735961</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.141779914</internalNodes>
          <leafValues>-0.040512681 0.2040447</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 0.301058739</internalNodes>
          <leafValues>0.0137390494 -0.756232381</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 -0.211001068</internalNodes>
          <leafValues>0.0382332876 -0.226801902</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 0.00496652164</internalNodes>
          <leafValues>-0.0512660146 0.178046539</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 -0.531275034</internalNodes>
          <leafValues>-0.524014056 0.0179155525</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 0.000305927184</internalNodes>
          <leafValues>-0.0574807897 0.167375863</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.00044591364</internalNodes>
          <leafValues>0.160884142 -0.0627365187</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 0.00212101964</internalNodes>
          <leafValues>0.0322964564 -0.281357825</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.0245744232</internalNodes>
          <leafValues>-0.01869178 0.497135371</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.00520675723</internalNodes>
          <leafValues>0.0538295656 -0.167896658</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.000698555785</internalNodes>
          <leafValues>0.142915189 -0.0602149777</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.0687571913</internalNodes>
          <leafValues>0.450429231 -0.0181503799</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.0022150022</internalNodes>
          <leafValues>-0.535235047 0.017693257</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.123413891</internalNodes>
          <leafValues>-0.020341808 0.441119313</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.0509017184</internalNodes>
          <leafValues>0.0427581444 -0.237920135</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.600319386</internalNodes>
          <leafValues>-0.0432741158 0.235791698</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.084267363</internalNodes>
          <leafValues>-0.0941097289 0.113031872</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.00106719334</internalNodes>
          <leafValues>0.13471666 -0.076943554</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 0.00525384862</internalNodes>
          <leafValues>-0.0768596902 0.144283816</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 0.0719993263</internalNodes>
          <leafValues>0.0132263089 -0.717415273</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 0.0134356916</internalNodes>
          <leafValues>-0.0477103852 0.192550063</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 0.026316084</internalNodes>
          <leafValues>0.0157568846 -0.576638281</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0.000653018826</internalNodes>
          <leafValues>0.0387265421 -0.197632208</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.0655805469</internalNodes>
          <leafValues>0.561631083 -0.0154695343</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.0128654018</internalNodes>
          <leafValues>-0.266809285 0.0396088138</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.0772417113</internalNodes>
          <leafValues>-0.426802248 0.0177644324</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.0232481044</internalNodes>
          <leafValues>-0.0308514424 0.284436494</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 -0.00489123445</internalNodes>
          <leafValues>-0.457769841 0.0185672026</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.00151822413</internalNodes>
          <leafValues>0.0883072391 -0.0975793079</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.00526018161</internalNodes>
          <leafValues>0.0361451581 -0.231179923</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.000879325438</internalNodes>
          <leafValues>0.0927984938 -0.0903814137</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.000287904928</internalNodes>
          <leafValues>-0.0999679342 0.0908179134</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.0160855427</internalNodes>
          <leafValues>-0.0558255054 0.14993766</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.0283139329</internalNodes>
          <leafValues>0.156683728 -0.0551090129</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.132230997</internalNodes>
          <leafValues>-0.137251362 0.0618258528</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.0673032179</internalNodes>
          <leafValues>0.0934446231 -0.115973711</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.0108082909</internalNodes>
          <leafValues>-0.054928869 0.169780537</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.000374557101</internalNodes>
          <leafValues>0.125982448 -0.0675006509</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.00116169942</internalNodes>
          <leafValues>0.0455832705 -0.180110708</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 0.0378625095</internalNodes>
          <leafValues>0.0182956289 -0.450272918</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.000739842304</internalNodes>
          <leafValues>0.00891238358 -0.829710186</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.04976344</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1182 -0.000510736019</internalNodes>
          <leafValues>0.135125533 -0.133456528</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 -0.100571617</internalNodes>
          <leafValues>0.160169527 -0.11367508</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.217656866</internalNodes>
          <leafValues>-0.191498622 0.0662065372</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 -0.00174056529</internalNodes>
          <leafValues>-0.273168117 0.0470053479</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.0137819443</internalNodes>
          <leafValues>0.0254966207 -0.443990201</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.00322682969</internalNodes>
          <leafValues>-0.0575730465 0.210122213</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -0.0164481252</internalNodes>
          <leafValues>0.0780940801 -0.142790452</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 0.0272349939</internalNodes>
          <leafValues>-0.059424419 0.184747025</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 -0.00145626673</internalNodes>
          <leafValues>0.118225694 -0.110524252</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 0.00729432423</internalNodes>
          <leafValues>-0.0776979029 0.130519018</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 0.0320752449</internalNodes>
          <leafValues>-0.0406715274 0.261792779</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.0484344251</internalNodes>
          <leafValues>0.0150320204 -0.722360373</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.000184390752</internalNodes>
          <leafValues>-0.219010279 0.0446581952</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 0.000309184194</internalNodes>
          <leafValues>-0.0612997338 0.157843009</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.0207092278</internalNodes>
          <leafValues>0.0984995663 -0.109916352</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.00124052842</internalNodes>
          <leafValues>0.139962316 -0.0732416883</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.403414071</internalNodes>
          <leafValues>-0.301815957 0.035162244</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 -0.000746843056</internalNodes>
          <leafValues>0.164580539 -0.0681652948</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 -0.161144078</internalNodes>
          <leafValues>-0.270663202 0.0359395891</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.00334970374</internalNodes>
          <leafValues>0.0346556455 -0.293378174</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.000631584728</internalNodes>
          <leafValues>0.0089516826 -0.931088507</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 -0.0361881182</internalNodes>
          <leafValues>-0.0250849687 0.433562458</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 0.000535509549</internalNodes>
          <leafValues>-0.0472808778 0.202613935</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.000407470681</internalNodes>
          <leafValues>0.0930724069 -0.100127764</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 0.0181295779</internalNodes>
          <leafValues>-0.0398585536 0.241149932</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.000405340455</internalNodes>
          <leafValues>0.17827557 -0.050373666</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 0.000295539241</internalNodes>
          <leafValues>-0.101045877 0.112241223</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 -0.000556472223</internalNodes>
          <leafValues>0.122663997 -0.073977083</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.0814758241</internalNodes>
          <leafValues>-0.0793171003 0.131169006</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 0.0016007137</internalNodes>
          <leafValues>-0.0723048225 0.135218635</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 0.00403959071</internalNodes>
          <leafValues>-0.0559937209 0.160832554</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -0.377865314</internalNodes>
          <leafValues>0.304170877 -0.0303648058</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.00926659442</internalNodes>
          <leafValues>0.0416540056 -0.211649254</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 0.0319063589</internalNodes>
          <leafValues>-0.0393260419 0.251012117</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.000252562226</internalNodes>
          <leafValues>0.136496484 -0.0723837093</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.00296252337</internalNodes>
          <leafValues>0.20357272 -0.0434896648</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 -0.000208996469</internalNodes>
          <leafValues>-0.203955755 0.0454336703</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 0.00343659241</internalNodes>
          <leafValues>0.0379416645 -0.229599267</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 0.00608421862</internalNodes>
          <leafValues>-0.0585044175 0.15551801</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.000223930227</internalNodes>
          <leafValues>-0.0988787711 0.0909812003</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.00493358402</internalNodes>
          <leafValues>0.190910444 -0.0440528989</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 -0.000370554859</internalNodes>
          <leafValues>-0.130146623 0.0662073717</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 -0.204879254</internalNodes>
          <leafValues>-0.908970952 0.00899209455</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 -0.0188692827</internalNodes>
          <leafValues>0.14433524 -0.0585905574</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 0.180279344</internalNodes>
          <leafValues>0.0109848278 -0.785423756</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 -0.0821518451</internalNodes>
          <leafValues>-0.497281879 0.0147101171</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.000102157057</internalNodes>
          <leafValues>0.0748927295 -0.118175909</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.000235431013</internalNodes>
          <leafValues>0.105206117 -0.0817962736</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 -0.0971505865</internalNodes>
          <leafValues>0.436626583 -0.0200232882</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 -0.00950897392</internalNodes>
          <leafValues>0.232523546 -0.0375841297</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.00832798891</internalNodes>
          <leafValues>-0.15595302 0.059957847</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 -0.454534084</internalNodes>
          <leafValues>0.308124393 -0.0320454314</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 -0.00169803796</internalNodes>
          <leafValues>-0.267503709 0.0351314135</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 0.00169827382</internalNodes>
          <leafValues>0.0314235948 -0.259740114</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 0.0278872568</internalNodes>
          <leafValues>-0.0190437399 0.462358773</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.000442051445</internalNodes>
          <leafValues>0.139844358 -0.061474286</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 0.000188832666</internalNodes>
          <leafValues>0.0367152095 -0.236228168</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 0.00887567364</internalNodes>
          <leafValues>0.0177411232 -0.466204107</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.0102414172</internalNodes>
          <leafValues>-0.029350996 0.292175233</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.0315664858</internalNodes>
          <leafValues>0.0158976391 -0.607578456</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 0.00368592609</internalNodes>
          <leafValues>0.0148294764 -0.485827029</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.357535958</internalNodes>
          <leafValues>-0.538447499 0.0136521924</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 0.00345440465</internalNodes>
          <leafValues>-0.0390002206 0.231975436</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 -0.00430871593</internalNodes>
          <leafValues>0.0392228514 -0.206659883</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.00642719818</internalNodes>
          <leafValues>-0.253574699 0.0349491835</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 -0.0969874859</internalNodes>
          <leafValues>-0.0662323833 0.128412798</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 0.00601745071</internalNodes>
          <leafValues>0.0405166484 -0.216463447</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.00450555468</internalNodes>
          <leafValues>0.025712315 -0.34231475</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.00780512579</internalNodes>
          <leafValues>0.189852476 -0.0454378836</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.360948086</internalNodes>
          <leafValues>0.0104957903 -0.852905273</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.0827967003</internalNodes>
          <leafValues>0.170128003 -0.0540188737</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.0855369791</internalNodes>
          <leafValues>-0.0151650161 0.561122417</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.00086931081</internalNodes>
          <leafValues>-0.275986135 0.0337148011</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 0.00128154433</internalNodes>
          <leafValues>0.0410129093 -0.244961992</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 0.000283539004</internalNodes>
          <leafValues>-0.0848119035 0.101713218</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.0101091694</internalNodes>
          <leafValues>-0.195459396 0.043433845</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.00869129039</internalNodes>
          <leafValues>0.0308572408 -0.311384916</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.00246157497</internalNodes>
          <leafValues>-0.123111382 0.0673026666</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 -0.0038405424</internalNodes>
          <leafValues>0.17419292 -0.0529607832</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.0142043196</internalNodes>
          <leafValues>-0.0243897643 0.386767507</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 0.00123818743</internalNodes>
          <leafValues>-0.0419918001 0.206296623</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 -0.114679694</internalNodes>
          <leafValues>0.0137458928 -0.677413702</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 -0.0569357425</internalNodes>
          <leafValues>-0.0291117206 0.335967004</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 -0.0170571432</internalNodes>
          <leafValues>0.649921358 -0.0128401602</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 -0.148133397</internalNodes>
          <leafValues>-0.311561942 0.0292756818</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 0.00557831116</internalNodes>
          <leafValues>0.00894093886 -0.81785655</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 -0.0438755676</internalNodes>
          <leafValues>-0.720618129 0.00856458861</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.0738805681</internalNodes>
          <leafValues>0.424533546 -0.0203922521</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -0.0357544795</internalNodes>
          <leafValues>-0.680935502 0.0124365194</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 0.24754563</internalNodes>
          <leafValues>0.00749106146 -0.826935112</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 -0.0846165121</internalNodes>
          <leafValues>-0.384903252 0.0178682972</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 0.00314116012</internalNodes>
          <leafValues>-0.0480423421 0.156851605</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 -0.00245975237</internalNodes>
          <leafValues>-0.29830724 0.0258382484</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.042272564</internalNodes>
          <leafValues>0.00885936338 -0.774292886</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 -0.00626210449</internalNodes>
          <leafValues>-0.851868033 0.00655469671</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.00577852549</internalNodes>
          <leafValues>0.225740448 -0.0338033698</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 0.130436122</internalNodes>
          <leafValues>-0.0122092012 0.580858946</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.11926423</internalNodes>
          <leafValues>0.421009332 -0.0166829247</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 -0.0448841006</internalNodes>
          <leafValues>-0.650841177 0.0133663639</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 0.000168227678</internalNodes>
          <leafValues>0.0387410671 -0.183956578</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 20 -->
    <_>
      <maxWeakCount>142</maxWeakCount>
      <stageThreshold>-1.04842401</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1278 -0.0641534254</internalNodes>
          <leafValues>-0.313979119 0.0833598599</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 -0.00269328943</internalNodes>
          <leafValues>0.236977682 -0.0831789002</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 -0.102029324</internalNodes>
          <leafValues>-0.555222034 0.032288298</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 -0.00160657777</internalNodes>
          <leafValues>-0.341124147 0.0452467389</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 -0.0370356292</internalNodes>
          <leafValues>0.25781557 -0.0621500313</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 0.000237187051</internalNodes>
          <leafValues>-0.136253729 0.13091217</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 0.0018180965</internalNodes>
          <leafValues>-0.0727757961 0.212294385</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 0.000710607157</internalNodes>
          <leafValues>0.049749162 -0.2960338</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 0.0100720935</internalNodes>
          <leafValues>-0.0686807632 0.215309381</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 9.86486848e-05</internalNodes>
          <leafValues>-0.120540105 0.114794403</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 0.00212231069</internalNodes>
          <leafValues>0.0342336446 -0.434561074</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.000152460823</internalNodes>
          <leafValues>0.104844533 -0.122838333</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 0.0547557101</internalNodes>
          <leafValues>-0.0340859666 0.393793821</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.000312932243</internalNodes>
          <leafValues>0.131303221 -0.0909210443</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 -0.00114967534</internalNodes>
          <leafValues>-0.152223662 0.085290201</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 -0.136953831</internalNodes>
          <leafValues>-0.708683372 0.0154228592</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 0.000177844646</internalNodes>
          <leafValues>0.0375000164 -0.267152011</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 -0.000150693755</internalNodes>
          <leafValues>-0.250026733 0.057143297</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 -0.00420927955</internalNodes>
          <leafValues>0.172951013 -0.0633087158</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.000517397944</internalNodes>
          <leafValues>0.107231602 -0.106835872</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 -0.000506198558</internalNodes>
          <leafValues>0.127048671 -0.095241338</leafValues></_>
        <_>
          <internalNodes>0 -1 1297 0.00207328936</internalNodes>
          <leafValues>-0.0644810274 0.180124566</leafValues></_>
        <_>
          <internalNodes>0 -1 1298 -0.0458869077</internalNodes>
          <leafValues>0.124506429 -0.0927912146</leafValues></_>
        <_>
          <internalNodes>0 -1 1299 -0.00245221332</internalNodes>
          <leafValues>0.120214373 -0.0887806788</leafValues></_>
        <_>
          <internalNodes>0 -1 1300 -0.264147401</internalNodes>
          <leafValues>0.773096085 -0.0129866572</leafValues></_>
        <_>
          <internalNodes>0 -1 1301 0.00155862817</internalNodes>
          <leafValues>-0.0652803332 0.151436731</leafValues></_>
        <_>
          <internalNodes>0 -1 1302 0.00140756345</internalNodes>
          <leafValues>0.0628001988 -0.161878079</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 -0.000776244211</internalNodes>
          <leafValues>0.149300873 -0.0700812265</leafValues></_>
        <_>
          <internalNodes>0 -1 1304 -0.00399001222</internalNodes>
          <leafValues>-0.044278007 0.222692519</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 0.000593900098</internalNodes>
          <leafValues>-0.0721890554 0.146000236</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 -0.00105570664</internalNodes>
          <leafValues>0.145182058 -0.0786487088</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 -0.236069053</internalNodes>
          <leafValues>0.5745821 -0.0184222888</leafValues></_>
        <_>
          <internalNodes>0 -1 1307 0.00573512726</internalNodes>
          <leafValues>-0.0577882156 0.177762166</leafValues></_>
        <_>
          <internalNodes>0 -1 1308 7.28696832e-05</internalNodes>
          <leafValues>-0.106159717 0.0924918726</leafValues></_>
        <_>
          <internalNodes>0 -1 1309 -0.0879361629</internalNodes>
          <leafValues>-0.535222292 0.0172260236</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 -0.398453593</internalNodes>
          <leafValues>0.238993555 -0.0431383885</leafValues></_>
        <_>
          <internalNodes>0 -1 1311 0.00897428952</internalNodes>
          <leafValues>-0.0845832452 0.111757688</leafValues></_>
        <_>
          <internalNodes>0 -1 1312 0.00471302262</internalNodes>
          <leafValues>-0.034304969 0.287296087</leafValues></_>
        <_>
          <internalNodes>0 -1 1313 -0.000259204709</internalNodes>
          <leafValues>-0.250104219 0.0425078571</leafValues></_>
        <_>
          <internalNodes>0 -1 1314 -0.0559017882</internalNodes>
          <leafValues>0.475433648 -0.0203123521</leafValues></_>
        <_>
          <internalNodes>0 -1 1315 -0.0214580037</internalNodes>
          <leafValues>-0.474439055 0.0232479852</leafValues></_>
        <_>
          <internalNodes>0 -1 1316 -0.000207861449</internalNodes>
          <leafValues>0.111963138 -0.0849551558</leafValues></_>
        <_>
          <internalNodes>0 -1 1317 -0.056821119</internalNodes>
          <leafValues>0.538070858 -0.0171336997</leafValues></_>
        <_>
          <internalNodes>0 -1 1318 -0.00222650589</internalNodes>
          <leafValues>-0.213278711 0.0459532738</leafValues></_>
        <_>
          <internalNodes>0 -1 1319 0.127208248</internalNodes>
          <leafValues>-0.0245167352 0.397254586</leafValues></_>
        <_>
          <internalNodes>0 -1 1320 0.0413261466</internalNodes>
          <leafValues>0.030732194 -0.324723482</leafValues></_>
        <_>
          <internalNodes>0 -1 1321 -0.133681446</internalNodes>
          <leafValues>-0.299411535 0.0338606909</leafValues></_>
        <_>
          <internalNodes>0 -1 1322 -0.033365678</internalNodes>
          <leafValues>0.403021574 -0.0234489851</leafValues></_>
        <_>
          <internalNodes>0 -1 1323 0.0529882014</internalNodes>
          <leafValues>0.0465555079 -0.209156275</leafValues></_>
        <_>
          <internalNodes>0 -1 1324 -0.026782373</internalNodes>
          <leafValues>-0.0319115557 0.316470623</leafValues></_>
        <_>
          <internalNodes>0 -1 1325 0.0061339559</internalNodes>
          <leafValues>-0.0190988891 0.449269623</leafValues></_>
        <_>
          <internalNodes>0 -1 1326 -0.0390492864</internalNodes>
          <leafValues>-0.215309665 0.0543047711</leafValues></_>
        <_>
          <internalNodes>0 -1 1327 -0.137981862</internalNodes>
          <leafValues>0.0293962155 -0.338537544</leafValues></_>
        <_>
          <internalNodes>0 -1 1328 -0.00908947363</internalNodes>
          <leafValues>-0.0681737363 0.145493448</leafValues></_>
        <_>
          <internalNodes>0 -1 1329 0.000573745114</internalNodes>
          <leafValues>-0.0558792613 0.166668206</leafValues></_>
        <_>
          <internalNodes>0 -1 1329 -0.0004913226</internalNodes>
          <leafValues>0.178369224 -0.0747179836</leafValues></_>
        <_>
          <internalNodes>0 -1 1330 0.000323650835</internalNodes>
          <leafValues>-0.0783729181 0.12167234</leafValues></_>
        <_>
          <internalNodes>0 -1 1331 0.0204174779</internalNodes>
          <leafValues>-0.0376709178 0.292967051</leafValues></_>
        <_>
          <internalNodes>0 -1 1332 -0.000569439901</internalNodes>
          <leafValues>0.129738852 -0.0948937014</leafValues></_>
        <_>
          <internalNodes>0 -1 1333 -0.000239288405</internalNodes>
          <leafValues>0.128266618 -0.0944452286</leafValues></_>
        <_>
          <internalNodes>0 -1 1334 -0.0272630062</internalNodes>
          <leafValues>-0.0264540501 0.344605803</leafValues></_>
        <_>
          <internalNodes>0 -1 1335 -0.136477292</internalNodes>
          <leafValues>0.0130744148 -0.758685291</leafValues></_>
        <_>
          <internalNodes>0 -1 1336 0.0016640299</internalNodes>
          <leafValues>0.0147725642 -0.505974114</leafValues></_>
        <_>
          <internalNodes>0 -1 1337 0.00330986036</internalNodes>
          <leafValues>-0.0402856246 0.22088109</leafValues></_>
        <_>
          <internalNodes>0 -1 1338 0.000120049379</internalNodes>
          <leafValues>-0.0720186904 0.120298997</leafValues></_>
        <_>
          <internalNodes>0 -1 1339 0.00408533774</internalNodes>
          <leafValues>0.0518967286 -0.174397588</leafValues></_>
        <_>
          <internalNodes>0 -1 1340 -0.0362725779</internalNodes>
          <leafValues>0.391958266 -0.0225433074</leafValues></_>
        <_>
          <internalNodes>0 -1 1341 -0.0472138897</internalNodes>
          <leafValues>-0.727193177 0.0123453708</leafValues></_>
        <_>
          <internalNodes>0 -1 1342 0.0194019713</internalNodes>
          <leafValues>-0.0195334349 0.48120755</leafValues></_>
        <_>
          <internalNodes>0 -1 1343 0.00519784493</internalNodes>
          <leafValues>-0.0262227021 0.294885427</leafValues></_>
        <_>
          <internalNodes>0 -1 1344 -0.000762089738</internalNodes>
          <leafValues>-0.146179259 0.0550093316</leafValues></_>
        <_>
          <internalNodes>0 -1 1345 -0.00458670733</internalNodes>
          <leafValues>0.176194623 -0.0558954999</leafValues></_>
        <_>
          <internalNodes>0 -1 1346 0.00526426174</internalNodes>
          <leafValues>-0.0587406196 0.173178375</leafValues></_>
        <_>
          <internalNodes>0 -1 1347 0.00186980458</internalNodes>
          <leafValues>0.0619155727 -0.133233875</leafValues></_>
        <_>
          <internalNodes>0 -1 1348 0.00596336229</internalNodes>
          <leafValues>-0.0765801668 0.103876598</leafValues></_>
        <_>
          <internalNodes>0 -1 1349 0.000500877621</internalNodes>
          <leafValues>0.047488872 -0.175217375</leafValues></_>
        <_>
          <internalNodes>0 -1 1350 -0.132169679</internalNodes>
          <leafValues>0.667840421 -0.0132885873</leafValues></_>
        <_>
          <internalNodes>0 -1 1351 0.00624577515</internalNodes>
          <leafValues>-0.0796838254 0.11400266</leafValues></_>
        <_>
          <internalNodes>0 -1 1352 -0.0563376211</internalNodes>
          <leafValues>-0.0238374323 0.345564902</leafValues></_>
        <_>
          <internalNodes>0 -1 1353 -0.000924744178</internalNodes>
          <leafValues>0.106398053 -0.0746422037</leafValues></_>
        <_>
          <internalNodes>0 -1 1354 -0.0345208645</internalNodes>
          <leafValues>0.299807996 -0.0280723479</leafValues></_>
        <_>
          <internalNodes>0 -1 1355 -0.00165116135</internalNodes>
          <leafValues>0.18439579 -0.0441229716</leafValues></_>
        <_>
          <internalNodes>0 -1 1356 -0.00819619186</internalNodes>
          <leafValues>0.217386961 -0.0380740687</leafValues></_>
        <_>
          <internalNodes>0 -1 1357 -0.0901988596</internalNodes>
          <leafValues>0.186043456 -0.0452231243</leafValues></_>
        <_>
          <internalNodes>0 -1 1358 0.00183701608</internalNodes>
          <leafValues>-0.0846273154 0.108419761</leafValues></_>
        <_>
          <internalNodes>0 -1 1359 -0.000290390453</internalNodes>
          <leafValues>0.123401538 -0.0752326474</leafValues></_>
        <_>
          <internalNodes>0 -1 1360 0.00105284946</internalNodes>
          <leafValues>0.0372707509 -0.250346631</leafValues></_>
        <_>
          <internalNodes>0 -1 1361 0.0377133377</internalNodes>
          <leafValues>-0.01534341 0.624509037</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 0.00097000727</internalNodes>
          <leafValues>-0.0556597933 0.14565666</leafValues></_>
        <_>
          <internalNodes>0 -1 1362 -0.0938191116</internalNodes>
          <leafValues>-0.0174936112 0.47468248</leafValues></_>
        <_>
          <internalNodes>0 -1 1363 -0.000826235453</internalNodes>
          <leafValues>0.161342174 -0.0541177578</leafValues></_>
        <_>
          <internalNodes>0 -1 1364 0.0149629544</internalNodes>
          <leafValues>-0.0288596395 0.300899535</leafValues></_>
        <_>
          <internalNodes>0 -1 1365 0.119052455</internalNodes>
          <leafValues>0.0175350346 -0.552928686</leafValues></_>
        <_>
          <internalNodes>0 -1 1366 -0.00387677643</internalNodes>
          <leafValues>0.170933694 -0.0491931178</leafValues></_>
        <_>
          <internalNodes>0 -1 1367 -0.0160259344</internalNodes>
          <leafValues>-0.162167206 0.0523393042</leafValues></_>
        <_>
          <internalNodes>0 -1 1368 -0.0101951025</internalNodes>
          <leafValues>0.374563336 -0.0255705789</leafValues></_>
        <_>
          <internalNodes>0 -1 1369 0.0135873239</internalNodes>
          <leafValues>-0.0803602561 0.11477071</leafValues></_>
        <_>
          <internalNodes>0 -1 1370 0.00503221992</internalNodes>
          <leafValues>0.0404100232 -0.239297137</leafValues></_>
        <_>
          <internalNodes>0 -1 1371 -0.000731197535</internalNodes>
          <leafValues>0.120451622 -0.0738044009</leafValues></_>
        <_>
          <internalNodes>0 -1 1372 0.00220826827</internalNodes>
          <leafValues>0.0358203389 -0.243528455</leafValues></_>
        <_>
          <internalNodes>0 -1 1373 -0.00241665775</internalNodes>
          <leafValues>0.149825245 -0.0606068112</leafValues></_>
        <_>
          <internalNodes>0 -1 1374 0.00700022653</internalNodes>
          <leafValues>-0.0431818366 0.192988679</leafValues></_>
        <_>
          <internalNodes>0 -1 1375 -0.00240938086</internalNodes>
          <leafValues>0.0719569102 -0.136783555</leafValues></_>
        <_>
          <internalNodes>0 -1 1376 -0.0251509026</internalNodes>
          <leafValues>0.392643452 -0.0252679009</leafValues></_>
        <_>
          <internalNodes>0 -1 1377 -0.0164629333</internalNodes>
          <leafValues>-0.130803004 0.0764830634</leafValues></_>
        <_>
          <internalNodes>0 -1 1378 -0.00443917327</internalNodes>
          <leafValues>-0.429281414 0.0184324775</leafValues></_>
        <_>
          <internalNodes>0 -1 1379 -0.0733702555</internalNodes>
          <leafValues>0.57139194 -0.0169775747</leafValues></_>
        <_>
          <internalNodes>0 -1 1380 0.096822679</internalNodes>
          <leafValues>0.0228180382 -0.379659623</leafValues></_>
        <_>
          <internalNodes>0 -1 1381 -0.0051540155</internalNodes>
          <leafValues>0.132973552 -0.0638024807</leafValues></_>
        <_>
          <internalNodes>0 -1 1382 -0.0276831612</internalNodes>
          <leafValues>0.281583935 -0.0279524419</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 -0.000167869235</internalNodes>
          <leafValues>-0.227567971 0.0439059287</leafValues></_>
        <_>
          <internalNodes>0 -1 1384 -0.0558915101</internalNodes>
          <leafValues>-0.628113747 0.0125202322</leafValues></_>
        <_>
          <internalNodes>0 -1 1385 0.066794157</internalNodes>
          <leafValues>0.0134428767 -0.511588335</leafValues></_>
        <_>
          <internalNodes>0 -1 1386 0.0114234043</internalNodes>
          <leafValues>-0.0440582298 0.220570534</leafValues></_>
        <_>
          <internalNodes>0 -1 1387 -0.0289699752</internalNodes>
          <leafValues>0.0130502386 -0.643984556</leafValues></_>
        <_>
          <internalNodes>0 -1 1388 -0.000401886442</internalNodes>
          <leafValues>0.0961202905 -0.0826929286</leafValues></_>
        <_>
          <internalNodes>0 -1 1389 -0.0238819048</internalNodes>
          <leafValues>0.938493013 -0.00819563773</leafValues></_>
        <_>
          <internalNodes>0 -1 1390 -0.0198256616</internalNodes>
          <leafValues>-0.0151968151 0.430630505</leafValues></_>
        <_>
          <internalNodes>0 -1 1391 -0.61151439</internalNodes>
          <leafValues>0.628211737 -0.010832129</leafValues></_>
        <_>
          <internalNodes>0 -1 1392 0.00270575518</internalNodes>
          <leafValues>-0.0547178723 0.147775412</leafValues></_>
        <_>
          <internalNodes>0 -1 1393 0.00409555156</internalNodes>
          <leafValues>-0.0724365786 0.130541757</leafValues></_>
        <_>
          <internalNodes>0 -1 1393 -0.00488698483</internalNodes>
          <leafValues>0.312810063 -0.0310810097</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 0.000212824234</internalNodes>
          <leafValues>0.0373455472 -0.234275922</leafValues></_>
        <_>
          <internalNodes>0 -1 1394 -8.3851708e-05</internalNodes>
          <leafValues>0.115857013 -0.0742828473</leafValues></_>
        <_>
          <internalNodes>0 -1 1395 0.000521857524</internalNodes>
          <leafValues>0.0283306092 -0.298680633</leafValues></_>
        <_>
          <internalNodes>0 -1 1396 0.0520518571</internalNodes>
          <leafValues>-0.0407933779 0.231544226</leafValues></_>
        <_>
          <internalNodes>0 -1 1382 0.0326184779</internalNodes>
          <leafValues>-0.0494243167 0.170901135</leafValues></_>
        <_>
          <internalNodes>0 -1 1397 -0.000449293089</internalNodes>
          <leafValues>0.0774422213 -0.126134604</leafValues></_>
        <_>
          <internalNodes>0 -1 1398 0.0534688421</internalNodes>
          <leafValues>0.0205701925 -0.390888512</leafValues></_>
        <_>
          <internalNodes>0 -1 1399 0.0180173218</internalNodes>
          <leafValues>-0.0136180939 0.598301888</leafValues></_>
        <_>
          <internalNodes>0 -1 1400 -0.00279290951</internalNodes>
          <leafValues>-0.234368652 0.0337054729</leafValues></_>
        <_>
          <internalNodes>0 -1 1401 0.198978618</internalNodes>
          <leafValues>0.00984074641 -0.731430173</leafValues></_>
        <_>
          <internalNodes>0 -1 1402 -0.000375655771</internalNodes>
          <leafValues>0.0868050456 -0.0909349993</leafValues></_>
        <_>
          <internalNodes>0 -1 1403 -0.00573542714</internalNodes>
          <leafValues>0.184730172 -0.0476378389</leafValues></_>
        <_>
          <internalNodes>0 -1 1404 -0.00505760126</internalNodes>
          <leafValues>-0.131162405 0.0681647286</leafValues></_>
        <_>
          <internalNodes>0 -1 1405 -0.00102754531</internalNodes>
          <leafValues>-0.188677341 0.0451039448</leafValues></_>
        <_>
          <internalNodes>0 -1 1406 -0.00178313488</internalNodes>
          <leafValues>0.13448213 -0.0644883513</leafValues></_>
        <_>
          <internalNodes>0 -1 1407 -0.0772384554</internalNodes>
          <leafValues>0.176877603 -0.0501988418</leafValues></_>
        <_>
          <internalNodes>0 -1 1408 -0.000513574923</internalNodes>
          <leafValues>-0.0993910953 0.0998636633</leafValues></_>
        <_>
          <internalNodes>0 -1 1404 0.0100720376</internalNodes>
          <leafValues>0.0295130108 -0.28056559</leafValues></_>
        <_>
          <internalNodes>0 -1 1409 0.0011313759</internalNodes>
          <leafValues>-0.0718857497 0.116943337</leafValues></_>
        <_>
          <internalNodes>0 -1 1410 0.0106588118</internalNodes>
          <leafValues>-0.0364726447 0.223793224</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 21 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.03808296</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1411 -0.00153043261</internalNodes>
          <leafValues>0.147452578 -0.147724688</leafValues></_>
        <_>
          <internalNodes>0 -1 1412 0.00152617123</internalNodes>
          <leafValues>-0.0652504563 0.268346071</leafValues></_>
        <_>
          <internalNodes>0 -1 1413 0.00101243448</internalNodes>
          <leafValues>-0.134079009 0.105697669</leafValues></_>
        <_>
          <internalNodes>0 -1 1414 -0.00657821167</internalNodes>
          <leafValues>0.275487423 -0.0506688803</leafValues></_>
        <_>
          <internalNodes>0 -1 1415 0.0182226747</internalNodes>
          <leafValues>-0.039098125 0.324182689</leafValues></_>
        <_>
          <internalNodes>0 -1 1416 -0.00225505955</internalNodes>
          <leafValues>-0.213758528 0.0572224148</leafValues></_>
        <_>
          <internalNodes>0 -1 1417 0.0145954229</internalNodes>
          <leafValues>-0.112556092 0.107527152</leafValues></_>
        <_>
          <internalNodes>0 -1 1418 -0.036654029</internalNodes>
          <leafValues>0.0267974213 -0.456612408</leafValues></_>
        <_>
          <internalNodes>0 -1 1419 0.013027776</internalNodes>
          <leafValues>0.0390206091 -0.298645705</leafValues></_>
        <_>
          <internalNodes>0 -1 1420 -0.11743632</internalNodes>
          <leafValues>-0.629912376 0.0159656182</leafValues></_>
        <_>
          <internalNodes>0 -1 1421 0.000323432439</internalNodes>
          <leafValues>-0.0942600146 0.112506725</leafValues></_>
        <_>
          <internalNodes>0 -1 1422 -0.00342497812</internalNodes>
          <leafValues>0.198030323 -0.0536063053</leafValues></_>
        <_>
          <internalNodes>0 -1 1423 -0.0230430439</internalNodes>
          <leafValues>0.56790781 -0.0169700775</leafValues></_>
        <_>
          <internalNodes>0 -1 1424 -0.000870541087</internalNodes>
          <leafValues>-0.325737476 0.0352676101</leafValues></_>
        <_>
          <internalNodes>0 -1 1425 0.00195292733</internalNodes>
          <leafValues>0.067645736 -0.174228117</leafValues></_>
        <_>
          <internalNodes>0 -1 1426 0.0092587797</internalNodes>
          <leafValues>-0.0540897883 0.217843086</leafValues></_>
        <_>
          <internalNodes>0 -1 1427 0.0223735422</internalNodes>
          <leafValues>-0.0189555008 0.538308203</leafValues></_>
        <_>
          <internalNodes>0 -1 1428 0.0827122331</internalNodes>
          <leafValues>-0.0336339213 0.273757428</leafValues></_>
        <_>
          <internalNodes>0 -1 1429 -0.0209073462</internalNodes>
          <leafValues>0.12463133 -0.0896689668</leafValues></_>
        <_>
          <internalNodes>0 -1 1430 -0.00615023635</internalNodes>
          <leafValues>-0.0325916745 0.318309158</leafValues></_>
        <_>
          <internalNodes>0 -1 1431 0.000356107601</internalNodes>
          <leafValues>-0.0612295009 0.169774637</leafValues></_>
        <_>
          <internalNodes>0 -1 1431 -0.000239071334</internalNodes>
          <leafValues>0.134544864 -0.0813054442</leafValues></_>
        <_>
          <internalNodes>0 -1 1432 0.00173818471</internalNodes>
          <leafValues>0.0355047397 -0.289477825</leafValues></_>
        <_>
          <internalNodes>0 -1 1433 0.000750184874</internalNodes>
          <leafValues>0.0486172438 -0.230273157</leafValues></_>
        <_>
          <internalNodes>0 -1 1434 0.00217703031</internalNodes>
          <leafValues>-0.0386571251 0.256187379</leafValues></_>
        <_>
          <internalNodes>0 -1 1435 0.0824107304</internalNodes>
          <leafValues>-0.07940121 0.123908669</leafValues></_>
        <_>
          <internalNodes>0 -1 1436 0.0138933407</internalNodes>
          <leafValues>-0.0806733966 0.118938103</leafValues></_>
        <_>
          <internalNodes>0 -1 1437 0.0015599</internalNodes>
          <leafValues>0.029111376 -0.318597525</leafValues></_>
        <_>
          <internalNodes>0 -1 1438 0.00119176693</internalNodes>
          <leafValues>-0.0863951817 0.107595108</leafValues></_>
        <_>
          <internalNodes>0 -1 1439 -0.313776463</internalNodes>
          <leafValues>-0.901832581 0.0100715281</leafValues></_>
        <_>
          <internalNodes>0 -1 1440 0.00537712732</internalNodes>
          <leafValues>-0.0255842414 0.42011714</leafValues></_>
        <_>
          <internalNodes>0 -1 1441 -0.113302961</internalNodes>
          <leafValues>-0.429023623 0.0216431599</leafValues></_>
        <_>
          <internalNodes>0 -1 1442 0.0150656728</internalNodes>
          <leafValues>-0.0411339961 0.208124518</leafValues></_>
        <_>
          <internalNodes>0 -1 1443 0.000117582116</internalNodes>
          <leafValues>-0.110482208 0.0792514756</leafValues></_>
        <_>
          <internalNodes>0 -1 1444 -0.395247281</internalNodes>
          <leafValues>-0.169550911 0.0603050292</leafValues></_>
        <_>
          <internalNodes>0 -1 1445 -0.000764515833</internalNodes>
          <leafValues>-0.230307505 0.0435391404</leafValues></_>
        <_>
          <internalNodes>0 -1 1446 -0.00894304086</internalNodes>
          <leafValues>0.0629945248 -0.139139637</leafValues></_>
        <_>
          <internalNodes>0 -1 1447 0.0233185589</internalNodes>
          <leafValues>-0.0268967506 0.366683871</leafValues></_>
        <_>
          <internalNodes>0 -1 1448 0.100467592</internalNodes>
          <leafValues>0.0296545811 -0.353105009</leafValues></_>
        <_>
          <internalNodes>0 -1 1449 -0.0270384364</internalNodes>
          <leafValues>-0.142181292 0.0631889105</leafValues></_>
        <_>
          <internalNodes>0 -1 1450 -0.000497602858</internalNodes>
          <leafValues>0.0692527816 -0.132754266</leafValues></_>
        <_>
          <internalNodes>0 -1 1451 0.00554911979</internalNodes>
          <leafValues>-0.0449064076 0.214570284</leafValues></_>
        <_>
          <internalNodes>0 -1 1452 -0.109671459</internalNodes>
          <leafValues>0.0194924194 -0.476396918</leafValues></_>
        <_>
          <internalNodes>0 -1 1445 0.00127911114</internalNodes>
          <leafValues>0.0322718322 -0.246836692</leafValues></_>
        <_>
          <internalNodes>0 -1 1453 0.0103003718</internalNodes>
          <leafValues>-0.0400285311 0.221120343</leafValues></_>
        <_>
          <internalNodes>0 -1 1454 -0.0608588867</internalNodes>
          <leafValues>-0.353557765 0.0253912956</leafValues></_>
        <_>
          <internalNodes>0 -1 1455 0.000825333293</internalNodes>
          <leafValues>0.0324434265 -0.275138408</leafValues></_>
        <_>
          <internalNodes>0 -1 1456 -0.00722647831</internalNodes>
          <leafValues>0.142613858 -0.0664097518</leafValues></_>
        <_>
          <internalNodes>0 -1 1457 0.000910178176</internalNodes>
          <leafValues>-0.0680868626 0.133834332</leafValues></_>
        <_>
          <internalNodes>0 -1 1458 -0.00353777246</internalNodes>
          <leafValues>0.0763286278 -0.124833725</leafValues></_>
        <_>
          <internalNodes>0 -1 1459 0.00957048126</internalNodes>
          <leafValues>-0.0544336326 0.192560315</leafValues></_>
        <_>
          <internalNodes>0 -1 1460 0.00646297587</internalNodes>
          <leafValues>-0.0561031736 0.15247193</leafValues></_>
        <_>
          <internalNodes>0 -1 1461 -0.00295012351</internalNodes>
          <leafValues>0.0927761942 -0.0963089839</leafValues></_>
        <_>
          <internalNodes>0 -1 1462 0.0545521937</internalNodes>
          <leafValues>-0.0278808996 0.328530967</leafValues></_>
        <_>
          <internalNodes>0 -1 1463 0.020209752</internalNodes>
          <leafValues>0.0173182413 -0.495278925</leafValues></_>
        <_>
          <internalNodes>0 -1 1464 -0.00345144374</internalNodes>
          <leafValues>-0.238653958 0.0335196108</leafValues></_>
        <_>
          <internalNodes>0 -1 1465 -0.000219757378</internalNodes>
          <leafValues>0.10133414 -0.0930986926</leafValues></_>
        <_>
          <internalNodes>0 -1 1466 -0.00366963819</internalNodes>
          <leafValues>-0.652708113 0.0126954885</leafValues></_>
        <_>
          <internalNodes>0 -1 1467 0.00407682732</internalNodes>
          <leafValues>0.039437566 -0.200544536</leafValues></_>
        <_>
          <internalNodes>0 -1 1468 0.00425394578</internalNodes>
          <leafValues>0.0301679261 -0.260103643</leafValues></_>
        <_>
          <internalNodes>0 -1 1469 0.00232997583</internalNodes>
          <leafValues>-0.069923915 0.11483518</leafValues></_>
        <_>
          <internalNodes>0 -1 1470 -0.0473588146</internalNodes>
          <leafValues>-0.0507869609 0.180139557</leafValues></_>
        <_>
          <internalNodes>0 -1 1471 -0.0170192588</internalNodes>
          <leafValues>0.0164383873 -0.602636218</leafValues></_>
        <_>
          <internalNodes>0 -1 1472 -0.00181255909</internalNodes>
          <leafValues>0.108949192 -0.0813361481</leafValues></_>
        <_>
          <internalNodes>0 -1 1473 -0.0243041553</internalNodes>
          <leafValues>0.501063347 -0.017162485</leafValues></_>
        <_>
          <internalNodes>0 -1 1474 -0.616038084</internalNodes>
          <leafValues>-0.61312294 0.0158444382</leafValues></_>
        <_>
          <internalNodes>0 -1 1475 -0.00748428749</internalNodes>
          <leafValues>0.214480162 -0.0398807377</leafValues></_>
        <_>
          <internalNodes>0 -1 1476 0.00383128738</internalNodes>
          <leafValues>0.0202873759 -0.384111613</leafValues></_>
        <_>
          <internalNodes>0 -1 1477 0.148154259</internalNodes>
          <leafValues>-0.0246952381 0.377342612</leafValues></_>
        <_>
          <internalNodes>0 -1 1478 0.00363272591</internalNodes>
          <leafValues>0.0420488939 -0.203327626</leafValues></_>
        <_>
          <internalNodes>0 -1 1478 -0.0001680938</internalNodes>
          <leafValues>-0.110087328 0.0760683045</leafValues></_>
        <_>
          <internalNodes>0 -1 1479 0.0010060682</internalNodes>
          <leafValues>-0.0568893552 0.134306237</leafValues></_>
        <_>
          <internalNodes>0 -1 1480 -0.00248091435</internalNodes>
          <leafValues>0.149857104 -0.0644713119</leafValues></_>
        <_>
          <internalNodes>0 -1 1481 -0.000867701776</internalNodes>
          <leafValues>-0.127493262 0.0690796822</leafValues></_>
        <_>
          <internalNodes>0 -1 1476 7.76341622e-05</internalNodes>
          <leafValues>-0.108003996 0.0770062879</leafValues></_>
        <_>
          <internalNodes>0 -1 1482 -0.185809419</internalNodes>
          <leafValues>-0.0310786664 0.259788066</leafValues></_>
        <_>
          <internalNodes>0 -1 1483 -0.0756409317</internalNodes>
          <leafValues>0.0472304486 -0.182738245</leafValues></_>
        <_>
          <internalNodes>0 -1 1484 -0.0690610856</internalNodes>
          <leafValues>0.109607689 -0.0733122304</leafValues></_>
        <_>
          <internalNodes>0 -1 1485 -0.00132290157</internalNodes>
          <leafValues>0.10183952 -0.0868486539</leafValues></_>
        <_>
          <internalNodes>0 -1 1486 0.246238768</internalNodes>
          <leafValues>0.0114229331 -0.747082055</leafValues></_>
        <_>
          <internalNodes>0 -1 1487 -0.753668785</internalNodes>
          <leafValues>0.406456679 -0.0207764693</leafValues></_>
        <_>
          <internalNodes>0 -1 1488 0.0034553064</internalNodes>
          <leafValues>-0.0671722963 0.123552188</leafValues></_>
        <_>
          <internalNodes>0 -1 1489 -0.00145075237</internalNodes>
          <leafValues>0.144764483 -0.0716968551</leafValues></_>
        <_>
          <internalNodes>0 -1 1490 -0.0464370735</internalNodes>
          <leafValues>-0.0380687676 0.236318991</leafValues></_>
        <_>
          <internalNodes>0 -1 1491 -0.000208681362</internalNodes>
          <leafValues>0.115128443 -0.0786681622</leafValues></_>
        <_>
          <internalNodes>0 -1 1491 9.99969197e-05</internalNodes>
          <leafValues>-0.0704926029 0.132552877</leafValues></_>
        <_>
          <internalNodes>0 -1 1492 -0.0203204751</internalNodes>
          <leafValues>0.518378854 -0.0171512943</leafValues></_>
        <_>
          <internalNodes>0 -1 1493 -0.00466265576</internalNodes>
          <leafValues>0.256970376 -0.0315872021</leafValues></_>
        <_>
          <internalNodes>0 -1 1494 -0.00952747278</internalNodes>
          <leafValues>-0.014197506 0.58067596</leafValues></_>
        <_>
          <internalNodes>0 -1 1495 0.0217905231</internalNodes>
          <leafValues>0.0179179814 -0.440588772</leafValues></_>
        <_>
          <internalNodes>0 -1 1496 -0.00220383238</internalNodes>
          <leafValues>0.146078631 -0.0515565798</leafValues></_>
        <_>
          <internalNodes>0 -1 1497 0.000857182895</internalNodes>
          <leafValues>0.0356849208 -0.206739098</leafValues></_>
        <_>
          <internalNodes>0 -1 1498 0</internalNodes>
          <leafValues>0.0928529128 -0.0813504308</leafValues></_>
        <_>
          <internalNodes>0 -1 1499 0.00512632821</internalNodes>
          <leafValues>-0.0614818968 0.13899751</leafValues></_>
        <_>
          <internalNodes>0 -1 1500 0.000412880589</internalNodes>
          <leafValues>0.0377733558 -0.198843583</leafValues></_>
        <_>
          <internalNodes>0 -1 1501 -0.000136117116</internalNodes>
          <leafValues>0.0899595097 -0.0885406658</leafValues></_>
        <_>
          <internalNodes>0 -1 1502 -0.0120578799</internalNodes>
          <leafValues>0.0963619724 -0.0873912275</leafValues></_>
        <_>
          <internalNodes>0 -1 1503 0.0032017557</internalNodes>
          <leafValues>0.0366287343 -0.212410659</leafValues></_>
        <_>
          <internalNodes>0 -1 1504 -0.133146018</internalNodes>
          <leafValues>-0.4281151 0.0184306912</leafValues></_>
        <_>
          <internalNodes>0 -1 1505 -0.0365817249</internalNodes>
          <leafValues>-0.213737205 0.038747102</leafValues></_>
        <_>
          <internalNodes>0 -1 1506 -0.0168744493</internalNodes>
          <leafValues>0.334954768 -0.0242898241</leafValues></_>
        <_>
          <internalNodes>0 -1 1507 -0.0138087049</internalNodes>
          <leafValues>-0.732545972 0.0115505997</leafValues></_>
        <_>
          <internalNodes>0 -1 1508 -0.011526675</internalNodes>
          <leafValues>-0.0255656093 0.296330094</leafValues></_>
        <_>
          <internalNodes>0 -1 1509 0.0304645188</internalNodes>
          <leafValues>0.0241744556 -0.34813267</leafValues></_>
        <_>
          <internalNodes>0 -1 1510 -0.0168125909</internalNodes>
          <leafValues>0.0256270021 -0.300389081</leafValues></_>
        <_>
          <internalNodes>0 -1 1511 -0.000664256513</internalNodes>
          <leafValues>0.196521759 -0.0410047434</leafValues></_>
        <_>
          <internalNodes>0 -1 1512 0.00675563235</internalNodes>
          <leafValues>0.060358908 -0.121668085</leafValues></_>
        <_>
          <internalNodes>0 -1 1513 -0.0502975807</internalNodes>
          <leafValues>-0.376340836 0.0201891754</leafValues></_>
        <_>
          <internalNodes>0 -1 1514 0.0444708839</internalNodes>
          <leafValues>0.00846865214 -0.787946463</leafValues></_>
        <_>
          <internalNodes>0 -1 1515 0.0321259946</internalNodes>
          <leafValues>-0.0493158735 0.156697556</leafValues></_>
        <_>
          <internalNodes>0 -1 1516 -0.0823250115</internalNodes>
          <leafValues>-0.14132005 0.0605924092</leafValues></_>
        <_>
          <internalNodes>0 -1 1517 -0.0288916267</internalNodes>
          <leafValues>0.434245735 -0.0214827135</leafValues></_>
        <_>
          <internalNodes>0 -1 1518 -0.488520861</internalNodes>
          <leafValues>-0.257106245 0.0310906824</leafValues></_>
        <_>
          <internalNodes>0 -1 1519 0.0331619829</internalNodes>
          <leafValues>-0.0120871337 0.66563803</leafValues></_>
        <_>
          <internalNodes>0 -1 1520 -0.122773856</internalNodes>
          <leafValues>0.249044314 -0.0287406556</leafValues></_>
        <_>
          <internalNodes>0 -1 1521 -0.0474650562</internalNodes>
          <leafValues>-0.168641299 0.0478063859</leafValues></_>
        <_>
          <internalNodes>0 -1 1522 -0.0309316702</internalNodes>
          <leafValues>-0.201062813 0.0377321988</leafValues></_>
        <_>
          <internalNodes>0 -1 1523 -0.00263932371</internalNodes>
          <leafValues>0.116504088 -0.0674761087</leafValues></_>
        <_>
          <internalNodes>0 -1 1524 -0.00711012445</internalNodes>
          <leafValues>0.183764398 -0.0446634553</leafValues></_>
        <_>
          <internalNodes>0 -1 1500 -0.000557363615</internalNodes>
          <leafValues>-0.189345136 0.0425776355</leafValues></_>
        <_>
          <internalNodes>0 -1 1525 -0.00439369213</internalNodes>
          <leafValues>0.182041481 -0.0440021344</leafValues></_>
        <_>
          <internalNodes>0 -1 1526 0.000608872855</internalNodes>
          <leafValues>-0.0668737367 0.12681818</leafValues></_>
        <_>
          <internalNodes>0 -1 1527 -0.0255734921</internalNodes>
          <leafValues>-0.0251803659 0.336506009</leafValues></_>
        <_>
          <internalNodes>0 -1 1528 0.000524870004</internalNodes>
          <leafValues>-0.0390334427 0.192237541</leafValues></_>
        <_>
          <internalNodes>0 -1 1529 0.0130488425</internalNodes>
          <leafValues>-0.0201048441 0.372168571</leafValues></_>
        <_>
          <internalNodes>0 -1 1530 -0.0254735239</internalNodes>
          <leafValues>0.0882095173 -0.0865347832</leafValues></_>
        <_>
          <internalNodes>0 -1 1531 0.021789223</internalNodes>
          <leafValues>0.0391790792 -0.213650659</leafValues></_>
        <_>
          <internalNodes>0 -1 1492 0.0140140019</internalNodes>
          <leafValues>-0.032947138 0.259635746</leafValues></_>
        <_>
          <internalNodes>0 -1 1532 0.00117296202</internalNodes>
          <leafValues>-0.0788096189 0.103699036</leafValues></_>
        <_>
          <internalNodes>0 -1 1533 0.0118060876</internalNodes>
          <leafValues>0.0561500378 -0.139892429</leafValues></_>
        <_>
          <internalNodes>0 -1 1534 -0.00021468036</internalNodes>
          <leafValues>0.110843882 -0.0661153793</leafValues></_>
        <_>
          <internalNodes>0 -1 1535 -0.00052668748</internalNodes>
          <leafValues>0.075572364 -0.0956806764</leafValues></_>
        <_>
          <internalNodes>0 -1 1536 0.0022020645</internalNodes>
          <leafValues>-0.0804305747 0.0954705849</leafValues></_>
        <_>
          <internalNodes>0 -1 1537 -0.00350558572</internalNodes>
          <leafValues>0.110095084 -0.0734382421</leafValues></_>
        <_>
          <internalNodes>0 -1 1538 0.0336882249</internalNodes>
          <leafValues>-0.0278539136 0.280325741</leafValues></_>
        <_>
          <internalNodes>0 -1 1539 -0.00821494963</internalNodes>
          <leafValues>-0.129599527 0.0585550666</leafValues></_>
        <_>
          <internalNodes>0 -1 1540 -0.677506924</internalNodes>
          <leafValues>0.189119294 -0.0492820628</leafValues></_>
        <_>
          <internalNodes>0 -1 1541 -0.0359140337</internalNodes>
          <leafValues>0.193401948 -0.0405225158</leafValues></_>
        <_>
          <internalNodes>0 -1 1542 -0.000295725942</internalNodes>
          <leafValues>0.102112368 -0.0944960713</leafValues></_>
        <_>
          <internalNodes>0 -1 1543 -0.00582581107</internalNodes>
          <leafValues>-0.721180856 0.00999929849</leafValues></_>
        <_>
          <internalNodes>0 -1 1544 0.00845519267</internalNodes>
          <leafValues>0.0230391845 -0.284196824</leafValues></_>
        <_>
          <internalNodes>0 -1 1545 -0.00410634372</internalNodes>
          <leafValues>-0.142118886 0.059079852</leafValues></_>
        <_>
          <internalNodes>0 -1 1546 -0.110576004</internalNodes>
          <leafValues>-0.0698895454 0.113196231</leafValues></_>
        <_>
          <internalNodes>0 -1 1547 0.0226450041</internalNodes>
          <leafValues>-0.0418495275 0.220485643</leafValues></_>
        <_>
          <internalNodes>0 -1 1548 0.00214987714</internalNodes>
          <leafValues>-0.0217751022 0.379256785</leafValues></_>
        <_>
          <internalNodes>0 -1 1549 -0.318851948</internalNodes>
          <leafValues>0.699989915 -0.00938443188</leafValues></_>
        <_>
          <internalNodes>0 -1 1550 -0.00324275368</internalNodes>
          <leafValues>-0.331289649 0.0232338514</leafValues></_>
        <_>
          <internalNodes>0 -1 1551 -5.76014463e-05</internalNodes>
          <leafValues>0.07603807 -0.0934163705</leafValues></_>
        <_>
          <internalNodes>0 -1 1552 -0.0456387475</internalNodes>
          <leafValues>0.0874690711 -0.0805621818</leafValues></_>
        <_>
          <internalNodes>0 -1 1553 0.00476998556</internalNodes>
          <leafValues>-0.0517221503 0.15883711</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 22 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.06161606</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1554 -0.00217258162</internalNodes>
          <leafValues>-0.317728132 0.0537505411</leafValues></_>
        <_>
          <internalNodes>0 -1 1555 -0.0337683111</internalNodes>
          <leafValues>0.0874383375 -0.14471902</leafValues></_>
        <_>
          <internalNodes>0 -1 1556 -0.00506653357</internalNodes>
          <leafValues>-0.0745722577 0.206177771</leafValues></_>
        <_>
          <internalNodes>0 -1 1557 0.00223915512</internalNodes>
          <leafValues>0.0463762581 -0.279785126</leafValues></_>
        <_>
          <internalNodes>0 -1 1558 0.0194331594</internalNodes>
          <leafValues>-0.0540787987 0.208836794</leafValues></_>
        <_>
          <internalNodes>0 -1 1559 0.000103157588</internalNodes>
          <leafValues>-0.126851514 0.0930537134</leafValues></_>
        <_>
          <internalNodes>0 -1 1559 0.00246455148</internalNodes>
          <leafValues>0.0383145697 -0.357682437</leafValues></_>
        <_>
          <internalNodes>0 -1 1560 -0.00155068748</internalNodes>
          <leafValues>0.145039022 -0.0817953348</leafValues></_>
        <_>
          <internalNodes>0 -1 1561 0.0140166972</internalNodes>
          <leafValues>0.0280049443 -0.387544394</leafValues></_>
        <_>
          <internalNodes>0 -1 1562 -0.00118919043</internalNodes>
          <leafValues>0.138055354 -0.0776451975</leafValues></_>
        <_>
          <internalNodes>0 -1 1563 -0.00276120403</internalNodes>
          <leafValues>0.177843347 -0.05807928</leafValues></_>
        <_>
          <internalNodes>0 -1 1564 -0.0197254345</internalNodes>
          <leafValues>-0.211001649 0.0460764207</leafValues></_>
        <_>
          <internalNodes>0 -1 1565 -0.0277977064</internalNodes>
          <leafValues>0.100961074 -0.106717199</leafValues></_>
        <_>
          <internalNodes>0 -1 1566 0.00221956801</internalNodes>
          <leafValues>-0.0683250055 0.165375799</leafValues></_>
        <_>
          <internalNodes>0 -1 1567 -0.019429516</internalNodes>
          <leafValues>-0.386161268 0.0260526594</leafValues></_>
        <_>
          <internalNodes>0 -1 1568 -0.00535741542</internalNodes>
          <leafValues>0.243996978 -0.036078658</leafValues></_>
        <_>
          <internalNodes>0 -1 1569 0.0134311207</internalNodes>
          <leafValues>-0.0744053274 0.113094322</leafValues></_>
        <_>
          <internalNodes>0 -1 1570 0.00757636502</internalNodes>
          <leafValues>-0.0529394671 0.169224665</leafValues></_>
        <_>
          <internalNodes>0 -1 1571 0.00142971799</internalNodes>
          <leafValues>-0.131799474 0.0688938051</leafValues></_>
        <_>
          <internalNodes>0 -1 1572 -8.94762343e-05</internalNodes>
          <leafValues>-0.15311563 0.051524166</leafValues></_>
        <_>
          <internalNodes>0 -1 1573 4.4256507e-05</internalNodes>
          <leafValues>-0.0844572783 0.095461525</leafValues></_>
        <_>
          <internalNodes>0 -1 1574 -0.1279836</internalNodes>
          <leafValues>0.322920799 -0.0269170981</leafValues></_>
        <_>
          <internalNodes>0 -1 1575 0.129054114</internalNodes>
          <leafValues>0.0109281465 -0.86138761</leafValues></_>
        <_>
          <internalNodes>0 -1 1576 -0.000622053747</internalNodes>
          <leafValues>0.0964232087 -0.0844020396</leafValues></_>
        <_>
          <internalNodes>0 -1 1577 0.0246842299</internalNodes>
          <leafValues>-0.026819421 0.348984569</leafValues></_>
        <_>
          <internalNodes>0 -1 1578 -0.0327841043</internalNodes>
          <leafValues>-0.459427565 0.0198054872</leafValues></_>
        <_>
          <internalNodes>0 -1 1579 -0.00181057118</internalNodes>
          <leafValues>0.122393124 -0.0682582781</leafValues></_>
        <_>
          <internalNodes>0 -1 1580 0.03408847</internalNodes>
          <leafValues>0.0166544933 -0.496824086</leafValues></_>
        <_>
          <internalNodes>0 -1 1581 -0.00368412305</internalNodes>
          <leafValues>-0.337214559 0.0243018921</leafValues></_>
        <_>
          <internalNodes>0 -1 1582 0.171283811</internalNodes>
          <leafValues>0.019936543 -0.429817468</leafValues></_>
        <_>
          <internalNodes>0 -1 1583 -0.00266572181</internalNodes>
          <leafValues>0.118137695 -0.0761508644</leafValues></_>
        <_>
          <internalNodes>0 -1 1584 -0.000169401916</internalNodes>
          <leafValues>-0.198432848 0.0427124947</leafValues></_>
        <_>
          <internalNodes>0 -1 1585 -0.000195538145</internalNodes>
          <leafValues>0.120481126 -0.0699452236</leafValues></_>
        <_>
          <internalNodes>0 -1 1586 -0.00140391453</internalNodes>
          <leafValues>0.192536637 -0.0508727096</leafValues></_>
        <_>
          <internalNodes>0 -1 1587 0.00362934358</internalNodes>
          <leafValues>0.0602080822 -0.136922374</leafValues></_>
        <_>
          <internalNodes>0 -1 1588 -0.00850508176</internalNodes>
          <leafValues>-0.649182498 0.0121359341</leafValues></_>
        <_>
          <internalNodes>0 -1 1589 -0.147577032</internalNodes>
          <leafValues>0.0102442596 -0.681797564</leafValues></_>
        <_>
          <internalNodes>0 -1 1590 -0.00506234774</internalNodes>
          <leafValues>0.192970708 -0.0417017825</leafValues></_>
        <_>
          <internalNodes>0 -1 1591 -0.00225879578</internalNodes>
          <leafValues>0.134035334 -0.0604464673</leafValues></_>
        <_>
          <internalNodes>0 -1 1592 0.0607730895</internalNodes>
          <leafValues>0.0168606993 -0.49695465</leafValues></_>
        <_>
          <internalNodes>0 -1 1593 -0.0016921428</internalNodes>
          <leafValues>-0.286075711 0.0274030361</leafValues></_>
        <_>
          <internalNodes>0 -1 1594 0.0331368968</internalNodes>
          <leafValues>-0.0109489411 0.761267841</leafValues></_>
        <_>
          <internalNodes>0 -1 1595 0.188459307</internalNodes>
          <leafValues>0.013487217 -0.680971384</leafValues></_>
        <_>
          <internalNodes>0 -1 1596 0.0323205143</internalNodes>
          <leafValues>-0.0200461932 0.454137504</leafValues></_>
        <_>
          <internalNodes>0 -1 1597 -0.000225293974</internalNodes>
          <leafValues>0.101412386 -0.0748730823</leafValues></_>
        <_>
          <internalNodes>0 -1 1598 0.0363572016</internalNodes>
          <leafValues>-0.0186526943 0.418691128</leafValues></_>
        <_>
          <internalNodes>0 -1 1599 -0.000279857777</internalNodes>
          <leafValues>-0.215511277 0.0381322876</leafValues></_>
        <_>
          <internalNodes>0 -1 1600 -0.00127736945</internalNodes>
          <leafValues>0.125130191 -0.061217621</leafValues></_>
        <_>
          <internalNodes>0 -1 1601 -0.00701506622</internalNodes>
          <leafValues>0.118679665 -0.0688914284</leafValues></_>
        <_>
          <internalNodes>0 -1 1602 -0.174128458</internalNodes>
          <leafValues>0.495358586 -0.0153326793</leafValues></_>
        <_>
          <internalNodes>0 -1 1603 0.0107604433</internalNodes>
          <leafValues>-0.100664504 0.0814348012</leafValues></_>
        <_>
          <internalNodes>0 -1 1604 -0.00415333826</internalNodes>
          <leafValues>0.333749175 -0.0266530309</leafValues></_>
        <_>
          <internalNodes>0 -1 1605 -0.12084347</internalNodes>
          <leafValues>-0.0734797865 0.0994617194</leafValues></_>
        <_>
          <internalNodes>0 -1 1606 -0.214968115</internalNodes>
          <leafValues>0.252111137 -0.0324422903</leafValues></_>
        <_>
          <internalNodes>0 -1 1607 -0.101755351</internalNodes>
          <leafValues>-0.497417897 0.0162630323</leafValues></_>
        <_>
          <internalNodes>0 -1 1608 -0.00568890385</internalNodes>
          <leafValues>-0.729152083 0.00857865438</leafValues></_>
        <_>
          <internalNodes>0 -1 1609 -0.00430628937</internalNodes>
          <leafValues>-0.652096391 0.00899762101</leafValues></_>
        <_>
          <internalNodes>0 -1 1610 0.00052096392</internalNodes>
          <leafValues>-0.0500472002 0.143966466</leafValues></_>
        <_>
          <internalNodes>0 -1 1611 -0.00601564953</internalNodes>
          <leafValues>0.173815444 -0.0421267897</leafValues></_>
        <_>
          <internalNodes>0 -1 1612 0.00970198307</internalNodes>
          <leafValues>-0.0389276594 0.191320717</leafValues></_>
        <_>
          <internalNodes>0 -1 1613 -0.00112875062</internalNodes>
          <leafValues>0.117109358 -0.0736622661</leafValues></_>
        <_>
          <internalNodes>0 -1 1614 0.0430574231</internalNodes>
          <leafValues>0.0139905149 -0.51985389</leafValues></_>
        <_>
          <internalNodes>0 -1 1615 -0.000350968185</internalNodes>
          <leafValues>-0.20122233 0.0321838558</leafValues></_>
        <_>
          <internalNodes>0 -1 1616 -0.376260757</internalNodes>
          <leafValues>-0.142021328 0.0516532212</leafValues></_>
        <_>
          <internalNodes>0 -1 1617 -0.827684879</internalNodes>
          <leafValues>0.375048965 -0.0216308609</leafValues></_>
        <_>
          <internalNodes>0 -1 1615 0.000251490099</internalNodes>
          <leafValues>0.0373201109 -0.189645231</leafValues></_>
        <_>
          <internalNodes>0 -1 1618 0.00101937773</internalNodes>
          <leafValues>-0.0844515413 0.0800019726</leafValues></_>
        <_>
          <internalNodes>0 -1 1619 -0.350141883</internalNodes>
          <leafValues>0.506293476 -0.0137591586</leafValues></_>
        <_>
          <internalNodes>0 -1 1620 -0.00020691409</internalNodes>
          <leafValues>0.147162393 -0.0479458012</leafValues></_>
        <_>
          <internalNodes>0 -1 1621 -0.000474070461</internalNodes>
          <leafValues>0.129187956 -0.0537513159</leafValues></_>
        <_>
          <internalNodes>0 -1 1622 -0.0360965431</internalNodes>
          <leafValues>0.568901062 -0.0112360939</leafValues></_>
        <_>
          <internalNodes>0 -1 1623 -0.00184331764</internalNodes>
          <leafValues>-0.229709461 0.0308795515</leafValues></_>
        <_>
          <internalNodes>0 -1 1624 -0.00206692005</internalNodes>
          <leafValues>0.0868220031 -0.075699538</leafValues></_>
        <_>
          <internalNodes>0 -1 1625 -0.792379975</internalNodes>
          <leafValues>-0.0682234615 0.104486354</leafValues></_>
        <_>
          <internalNodes>0 -1 1626 -0.0341071412</internalNodes>
          <leafValues>0.195269421 -0.0454753675</leafValues></_>
        <_>
          <internalNodes>0 -1 1627 -0.000135818089</internalNodes>
          <leafValues>0.114386886 -0.0617123544</leafValues></_>
        <_>
          <internalNodes>0 -1 1628 -0.00385167962</internalNodes>
          <leafValues>0.0187660921 -0.383343935</leafValues></_>
        <_>
          <internalNodes>0 -1 1629 -0.044804927</internalNodes>
          <leafValues>-0.0159172975 0.487490267</leafValues></_>
        <_>
          <internalNodes>0 -1 1630 0.0342038646</internalNodes>
          <leafValues>-0.0226563625 0.311558276</leafValues></_>
        <_>
          <internalNodes>0 -1 1631 -0.00219240249</internalNodes>
          <leafValues>0.059063185 -0.133286908</leafValues></_>
        <_>
          <internalNodes>0 -1 1632 0.000472752494</internalNodes>
          <leafValues>-0.0695834309 0.124278292</leafValues></_>
        <_>
          <internalNodes>0 -1 1633 0.00228233496</internalNodes>
          <leafValues>0.0283346195 -0.255451679</leafValues></_>
        <_>
          <internalNodes>0 -1 1634 0.159287035</internalNodes>
          <leafValues>0.00643384736 -0.943133354</leafValues></_>
        <_>
          <internalNodes>0 -1 1635 0.00401282357</internalNodes>
          <leafValues>0.0175392032 -0.33633557</leafValues></_>
        <_>
          <internalNodes>0 -1 1636 -0.0059875194</internalNodes>
          <leafValues>-0.666543603 0.00909890607</leafValues></_>
        <_>
          <internalNodes>0 -1 1637 -0.0130551588</internalNodes>
          <leafValues>-0.397751451 0.0149845742</leafValues></_>
        <_>
          <internalNodes>0 -1 1638 -0.159575313</internalNodes>
          <leafValues>0.563875437 -0.012279857</leafValues></_>
        <_>
          <internalNodes>0 -1 1639 -0.0212018117</internalNodes>
          <leafValues>0.259693712 -0.0253951736</leafValues></_>
        <_>
          <internalNodes>0 -1 1640 -0.0210466385</internalNodes>
          <leafValues>-0.0620497353 0.105887972</leafValues></_>
        <_>
          <internalNodes>0 -1 1641 -0.00208422658</internalNodes>
          <leafValues>0.110124156 -0.0684911907</leafValues></_>
        <_>
          <internalNodes>0 -1 1642 -0.00732107135</internalNodes>
          <leafValues>0.277957112 -0.0255831312</leafValues></_>
        <_>
          <internalNodes>0 -1 1643 -0.00835093856</internalNodes>
          <leafValues>-0.271719247 0.0264753718</leafValues></_>
        <_>
          <internalNodes>0 -1 1644 0.000244387105</internalNodes>
          <leafValues>-0.0667707175 0.10595382</leafValues></_>
        <_>
          <internalNodes>0 -1 1645 -0.000203094329</internalNodes>
          <leafValues>0.115193516 -0.0597686879</leafValues></_>
        <_>
          <internalNodes>0 -1 1646 -0.000985692604</internalNodes>
          <leafValues>0.0680179894 -0.0987854972</leafValues></_>
        <_>
          <internalNodes>0 -1 1647 -0.099171102</internalNodes>
          <leafValues>0.181195468 -0.0405095704</leafValues></_>
        <_>
          <internalNodes>0 -1 1648 -0.0082516484</internalNodes>
          <leafValues>0.0857527778 -0.103703626</leafValues></_>
        <_>
          <internalNodes>0 -1 1649 -0.0542116463</internalNodes>
          <leafValues>-0.0527981967 0.165814668</leafValues></_>
        <_>
          <internalNodes>0 -1 1650 -0.000283167639</internalNodes>
          <leafValues>0.133436814 -0.0682763383</leafValues></_>
        <_>
          <internalNodes>0 -1 1651 -0.00180972274</internalNodes>
          <leafValues>-0.216796994 0.0344319269</leafValues></_>
        <_>
          <internalNodes>0 -1 1652 0.00416957587</internalNodes>
          <leafValues>-0.0425688587 0.162324041</leafValues></_>
        <_>
          <internalNodes>0 -1 1653 0.00251075835</internalNodes>
          <leafValues>-0.0443854667 0.168151572</leafValues></_>
        <_>
          <internalNodes>0 -1 1654 0.0910348594</internalNodes>
          <leafValues>0.0256774221 -0.285668492</leafValues></_>
        <_>
          <internalNodes>0 -1 1655 -9.12670221e-05</internalNodes>
          <leafValues>0.0977112055 -0.0700057894</leafValues></_>
        <_>
          <internalNodes>0 -1 1579 -0.00710833585</internalNodes>
          <leafValues>0.254259348 -0.0284094103</leafValues></_>
        <_>
          <internalNodes>0 -1 1656 0.00550123863</internalNodes>
          <leafValues>-0.0446197353 0.160071224</leafValues></_>
        <_>
          <internalNodes>0 -1 1657 0.0456233472</internalNodes>
          <leafValues>0.0138096334 -0.565691769</leafValues></_>
        <_>
          <internalNodes>0 -1 1658 0.000414933631</internalNodes>
          <leafValues>0.0274390001 -0.238043085</leafValues></_>
        <_>
          <internalNodes>0 -1 1659 -0.00308677717</internalNodes>
          <leafValues>0.0226429515 -0.297638953</leafValues></_>
        <_>
          <internalNodes>0 -1 1660 -0.0214654841</internalNodes>
          <leafValues>-0.0165675785 0.438466579</leafValues></_>
        <_>
          <internalNodes>0 -1 1661 -0.069039017</internalNodes>
          <leafValues>-0.327849716 0.0224678516</leafValues></_>
        <_>
          <internalNodes>0 -1 1662 -0.000584952184</internalNodes>
          <leafValues>0.109460831 -0.0658890828</leafValues></_>
        <_>
          <internalNodes>0 -1 1663 0.000951441703</internalNodes>
          <leafValues>-0.0844871849 0.0973886624</leafValues></_>
        <_>
          <internalNodes>0 -1 1664 -0.00892737322</internalNodes>
          <leafValues>0.365032226 -0.019072311</leafValues></_>
        <_>
          <internalNodes>0 -1 1665 0.00560019026</internalNodes>
          <leafValues>0.0160874277 -0.463521481</leafValues></_>
        <_>
          <internalNodes>0 -1 1666 -0.0355455652</internalNodes>
          <leafValues>0.749234736 -0.0101657249</leafValues></_>
        <_>
          <internalNodes>0 -1 1667 0.0258494578</internalNodes>
          <leafValues>-0.0329393446 0.206516355</leafValues></_>
        <_>
          <internalNodes>0 -1 1668 0.00890518259</internalNodes>
          <leafValues>0.017611606 -0.461788744</leafValues></_>
        <_>
          <internalNodes>0 -1 1669 0.00250216387</internalNodes>
          <leafValues>0.0109381834 -0.580837727</leafValues></_>
        <_>
          <internalNodes>0 -1 1670 0.00391723961</internalNodes>
          <leafValues>0.0388224199 -0.167526498</leafValues></_>
        <_>
          <internalNodes>0 -1 1671 0.0201199241</internalNodes>
          <leafValues>-0.0133146429 0.567422569</leafValues></_>
        <_>
          <internalNodes>0 -1 1672 -0.120221101</internalNodes>
          <leafValues>0.228731185 -0.0311049391</leafValues></_>
        <_>
          <internalNodes>0 -1 1673 0.0975215733</internalNodes>
          <leafValues>-0.0155278211 0.442738622</leafValues></_>
        <_>
          <internalNodes>0 -1 1674 0.0712091327</internalNodes>
          <leafValues>0.0260829311 -0.288559049</leafValues></_>
        <_>
          <internalNodes>0 -1 1675 -0.097424984</internalNodes>
          <leafValues>0.703888416 -0.0101844538</leafValues></_>
        <_>
          <internalNodes>0 -1 1676 0.0171223786</internalNodes>
          <leafValues>0.0213364232 -0.351718783</leafValues></_>
        <_>
          <internalNodes>0 -1 1677 -0.00240679737</internalNodes>
          <leafValues>0.106113903 -0.0679283738</leafValues></_>
        <_>
          <internalNodes>0 -1 1665 0.00137710571</internalNodes>
          <leafValues>-0.0580461174 0.118934348</leafValues></_>
        <_>
          <internalNodes>0 -1 1678 -0.0435091183</internalNodes>
          <leafValues>0.526204348 -0.0126414243</leafValues></_>
        <_>
          <internalNodes>0 -1 1679 -0.0396385714</internalNodes>
          <leafValues>0.031108873 -0.239931405</leafValues></_>
        <_>
          <internalNodes>0 -1 1680 -0.0689988881</internalNodes>
          <leafValues>-0.0941430256 0.0818903744</leafValues></_>
        <_>
          <internalNodes>0 -1 1681 0.0152820051</internalNodes>
          <leafValues>-0.0827009529 0.0937850475</leafValues></_>
        <_>
          <internalNodes>0 -1 1682 -0.088307783</internalNodes>
          <leafValues>0.183029428 -0.0456630811</leafValues></_>
        <_>
          <internalNodes>0 -1 1683 0.0129348263</internalNodes>
          <leafValues>0.0488876849 -0.168744177</leafValues></_>
        <_>
          <internalNodes>0 -1 1684 0.00118343579</internalNodes>
          <leafValues>-0.0580607727 0.130077988</leafValues></_>
        <_>
          <internalNodes>0 -1 1685 -0.000142697318</internalNodes>
          <leafValues>0.0723327771 -0.112210691</leafValues></_>
        <_>
          <internalNodes>0 -1 1686 -0.000744277088</internalNodes>
          <leafValues>0.101792939 -0.0693323389</leafValues></_>
        <_>
          <internalNodes>0 -1 1687 0.00347122783</internalNodes>
          <leafValues>0.0737789273 -0.100592658</leafValues></_>
        <_>
          <internalNodes>0 -1 1688 0.161113665</internalNodes>
          <leafValues>0.00763114123 -0.92431128</leafValues></_>
        <_>
          <internalNodes>0 -1 1689 -0.00189413689</internalNodes>
          <leafValues>-0.211683929 0.0314787738</leafValues></_>
        <_>
          <internalNodes>0 -1 1591 0.00458942633</internalNodes>
          <leafValues>-0.0377790555 0.177893385</leafValues></_>
        <_>
          <internalNodes>0 -1 1690 0.0359695069</internalNodes>
          <leafValues>0.0132886237 -0.509060502</leafValues></_>
        <_>
          <internalNodes>0 -1 1691 -0.0436110795</internalNodes>
          <leafValues>-0.768939614 0.00716073345</leafValues></_>
        <_>
          <internalNodes>0 -1 1692 0.0938256159</internalNodes>
          <leafValues>0.0110409828 -0.499130994</leafValues></_>
        <_>
          <internalNodes>0 -1 1693 0</internalNodes>
          <leafValues>0.0969570726 -0.0759257525</leafValues></_>
        <_>
          <internalNodes>0 -1 1694 0.00454252725</internalNodes>
          <leafValues>-0.0517703705 0.13585116</leafValues></_>
        <_>
          <internalNodes>0 -1 1695 0.0365541317</internalNodes>
          <leafValues>0.0284590572 -0.271508366</leafValues></_>
        <_>
          <internalNodes>0 -1 1696 0.0791195035</internalNodes>
          <leafValues>-0.0155827245 0.538732469</leafValues></_>
        <_>
          <internalNodes>0 -1 1697 0.00389537471</internalNodes>
          <leafValues>-0.0536970422 0.139730617</leafValues></_>
        <_>
          <internalNodes>0 -1 1698 0.0786977112</internalNodes>
          <leafValues>-0.0213700607 0.315395057</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>20 5 12 4 -1</_>
        <_>24 5 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 22 6 -1</_>
        <_>9 9 22 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 18 6 -1</_>
        <_>12 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 13 4 -1</_>
        <_>16 4 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 25 9 -1</_>
        <_>0 3 25 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 31 4 -1</_>
        <_>7 10 31 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 3 4 -1</_>
        <_>30 6 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 12 6 -1</_>
        <_>9 4 6 3 2</_>
        <_>15 7 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 6 2 -1</_>
        <_>10 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 8 4 -1</_>
        <_>9 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 11 2 -1</_>
        <_>1 5 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 24 3 -1</_>
        <_>14 6 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 13 2 -1</_>
        <_>13 8 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 21 6 -1</_>
        <_>18 3 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 5 6 -1</_>
        <_>9 9 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 5 6 -1</_>
        <_>21 9 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 3 2 -1</_>
        <_>13 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 1 4 -1</_>
        <_>17 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 2 -1</_>
        <_>11 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 3 2 -1</_>
        <_>10 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 13 12 -1</_>
        <_>6 6 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 32 11 -1</_>
        <_>18 0 16 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 3 1 -1</_>
        <_>1 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 16 2 -1</_>
        <_>15 5 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 6 4 -1</_>
        <_>6 10 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 3 2 -1</_>
        <_>13 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 10 4 -1</_>
        <_>9 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 8 4 -1</_>
        <_>9 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 7 6 -1</_>
        <_>2 3 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 4 1 -1</_>
        <_>20 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 38 11 -1</_>
        <_>20 1 19 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 14 1 -1</_>
        <_>20 5 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 2 -1</_>
        <_>9 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 18 9 -1</_>
        <_>24 1 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 2 3 -1</_>
        <_>9 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 3 6 -1</_>
        <_>29 9 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 21 12 -1</_>
        <_>0 6 21 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 22 6 -1</_>
        <_>1 9 22 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 11 3 1 -1</_>
        <_>36 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 10 4 -1</_>
        <_>16 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 16 2 -1</_>
        <_>23 8 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 3 17 2 -1</_>
        <_>19 4 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 10 3 -1</_>
        <_>9 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 12 2 -1</_>
        <_>3 6 6 1 2</_>
        <_>9 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 3 4 -1</_>
        <_>3 8 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 5 6 3 -1</_>
        <_>37 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 2 2 -1</_>
        <_>14 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 9 4 -1</_>
        <_>25 6 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 1 2 -1</_>
        <_>25 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 5 4 -1</_>
        <_>14 2 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 17 4 -1</_>
        <_>3 3 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 6 2 -1</_>
        <_>10 4 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 20 2 -1</_>
        <_>26 10 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 8 12 -1</_>
        <_>3 6 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 20 4 -1</_>
        <_>11 5 10 2 2</_>
        <_>21 7 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 32 5 -1</_>
        <_>17 2 16 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 14 6 -1</_>
        <_>3 4 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 6 4 -1</_>
        <_>22 9 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 36 6 -1</_>
        <_>1 9 36 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 1 3 3 -1</_>
        <_>38 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 4 1 -1</_>
        <_>15 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 5 10 2 -1</_>
        <_>29 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 21 12 -1</_>
        <_>3 6 21 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 12 -1</_>
        <_>6 6 18 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 8 1 -1</_>
        <_>8 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 39 5 -1</_>
        <_>14 7 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 12 2 -1</_>
        <_>3 7 6 1 2</_>
        <_>9 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 36 12 -1</_>
        <_>19 0 18 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 40 5 -1</_>
        <_>20 7 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 5 4 -1</_>
        <_>18 5 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 8 2 -1</_>
        <_>24 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 18 3 -1</_>
        <_>9 9 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 8 4 -1</_>
        <_>18 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 20 6 -1</_>
        <_>8 0 10 3 2</_>
        <_>18 3 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 13 2 -1</_>
        <_>15 7 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 0 7 12 -1</_>
        <_>29 6 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 3 3 -1</_>
        <_>15 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 6 2 -1</_>
        <_>20 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 4 10 -1</_>
        <_>0 1 2 5 2</_>
        <_>2 6 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 2 1 -1</_>
        <_>8 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 3 2 -1</_>
        <_>2 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 4 2 -1</_>
        <_>10 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 10 6 -1</_>
        <_>12 4 5 3 2</_>
        <_>17 7 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 2 2 -1</_>
        <_>15 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 20 2 -1</_>
        <_>13 9 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 18 4 -1</_>
        <_>9 2 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 35 6 -1</_>
        <_>1 9 35 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 11 3 1 -1</_>
        <_>25 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 13 2 -1</_>
        <_>17 4 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 4 4 -1</_>
        <_>11 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 10 6 -1</_>
        <_>7 3 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 4 2 -1</_>
        <_>15 3 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 1 -1</_>
        <_>1 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 4 2 -1</_>
        <_>7 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 1 6 2 -1</_>
        <_>26 1 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 20 6 -1</_>
        <_>10 6 10 3 2</_>
        <_>20 9 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 4 2 -1</_>
        <_>7 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 1 2 -1</_>
        <_>20 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 16 3 -1</_>
        <_>30 9 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 18 12 -1</_>
        <_>7 6 18 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 34 5 -1</_>
        <_>17 7 17 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 19 12 -1</_>
        <_>0 6 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 3 4 -1</_>
        <_>31 1 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 12 2 -1</_>
        <_>16 5 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 5 4 -1</_>
        <_>21 5 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 8 4 -1</_>
        <_>5 5 4 2 2</_>
        <_>9 7 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 2 -1</_>
        <_>11 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 13 2 -1</_>
        <_>6 7 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 23 2 -1</_>
        <_>17 8 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 5 12 6 -1</_>
        <_>12 5 6 3 2</_>
        <_>18 8 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 10 7 -1</_>
        <_>6 3 5 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 6 1 -1</_>
        <_>6 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 36 3 -1</_>
        <_>12 7 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 5 3 2 -1</_>
        <_>32 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 12 2 -1</_>
        <_>21 4 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 4 6 -1</_>
        <_>2 2 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 6 2 -1</_>
        <_>15 9 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 34 6 -1</_>
        <_>23 6 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 5 -1</_>
        <_>2 4 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 10 2 2 -1</_>
        <_>36 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 14 2 -1</_>
        <_>12 11 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 19 2 -1</_>
        <_>1 4 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 10 2 -1</_>
        <_>5 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 24 4 -1</_>
        <_>7 9 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 3 4 -1</_>
        <_>21 4 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 2 2 -1</_>
        <_>13 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 3 1 -1</_>
        <_>1 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 4 6 7 -1</_>
        <_>37 4 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 4 1 -1</_>
        <_>19 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 13 2 -1</_>
        <_>14 7 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 10 2 -1</_>
        <_>13 8 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 11 -1</_>
        <_>12 0 10 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 8 3 -1</_>
        <_>13 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 4 -1</_>
        <_>14 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 13 4 -1</_>
        <_>6 3 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 16 12 -1</_>
        <_>2 6 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 8 4 -1</_>
        <_>10 7 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 5 1 3 -1</_>
        <_>39 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 3 4 -1</_>
        <_>11 10 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 32 12 -1</_>
        <_>16 0 16 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 8 6 -1</_>
        <_>16 2 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 16 2 -1</_>
        <_>8 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 8 8 -1</_>
        <_>11 3 4 4 2</_>
        <_>15 7 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 6 2 -1</_>
        <_>8 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 4 1 -1</_>
        <_>4 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 6 6 -1</_>
        <_>4 4 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 4 2 -1</_>
        <_>10 3 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 10 8 -1</_>
        <_>27 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 12 11 -1</_>
        <_>29 1 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 25 2 -1</_>
        <_>0 9 25 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 0 3 6 -1</_>
        <_>37 0 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 1 -1</_>
        <_>7 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 7 8 2 -1</_>
        <_>30 8 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 10 4 -1</_>
        <_>15 5 5 2 2</_>
        <_>20 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 13 2 -1</_>
        <_>1 8 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 5 2 -1</_>
        <_>6 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 2 1 -1</_>
        <_>2 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 2 2 -1</_>
        <_>7 4 1 1 2</_>
        <_>8 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 7 12 -1</_>
        <_>0 6 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 4 8 4 -1</_>
        <_>19 4 4 2 2</_>
        <_>23 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 21 2 -1</_>
        <_>9 4 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 14 4 -1</_>
        <_>8 4 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 2 2 -1</_>
        <_>17 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 14 2 -1</_>
        <_>17 5 7 1 2</_>
        <_>24 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 28 10 -1</_>
        <_>12 7 28 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 7 12 2 -1</_>
        <_>27 8 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 36 4 -1</_>
        <_>3 2 18 2 2</_>
        <_>21 4 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 4 1 -1</_>
        <_>9 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 16 2 -1</_>
        <_>1 4 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 23 2 -1</_>
        <_>16 1 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 8 5 2 -1</_>
        <_>27 9 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 20 6 -1</_>
        <_>1 3 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 7 4 4 -1</_>
        <_>31 9 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 3 1 -1</_>
        <_>2 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 4 11 2 -1</_>
        <_>27 5 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 16 2 -1</_>
        <_>24 6 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 10 4 -1</_>
        <_>17 4 5 2 2</_>
        <_>22 6 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 9 9 3 -1</_>
        <_>31 10 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 19 12 -1</_>
        <_>6 6 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 28 9 -1</_>
        <_>14 3 14 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 36 12 -1</_>
        <_>18 0 18 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 10 5 -1</_>
        <_>18 4 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 16 4 -1</_>
        <_>3 10 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 2 1 -1</_>
        <_>22 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 22 2 -1</_>
        <_>13 9 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 14 1 -1</_>
        <_>10 5 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 2 2 -1</_>
        <_>14 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 8 -1</_>
        <_>1 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 4 7 -1</_>
        <_>2 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 8 2 -1</_>
        <_>6 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 6 2 -1</_>
        <_>4 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 4 4 -1</_>
        <_>19 1 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 20 8 -1</_>
        <_>10 0 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 1 3 4 -1</_>
        <_>29 1 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 16 4 -1</_>
        <_>31 2 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 2 9 10 -1</_>
        <_>31 7 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 17 2 -1</_>
        <_>23 7 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 18 12 -1</_>
        <_>29 0 9 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 10 1 -1</_>
        <_>15 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 1 2 -1</_>
        <_>11 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 4 2 -1</_>
        <_>16 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 14 2 -1</_>
        <_>19 7 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 0 7 12 -1</_>
        <_>32 6 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 30 1 -1</_>
        <_>25 11 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 2 9 -1</_>
        <_>26 6 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 18 10 -1</_>
        <_>1 6 18 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 2 2 1 -1</_>
        <_>33 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 4 2 -1</_>
        <_>6 4 2 1 2</_>
        <_>8 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 0 3 12 -1</_>
        <_>29 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 2 2 -1</_>
        <_>12 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 4 1 -1</_>
        <_>11 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 1 2 -1</_>
        <_>8 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 6 2 -1</_>
        <_>12 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 3 1 -1</_>
        <_>21 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 4 4 -1</_>
        <_>18 3 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 8 3 -1</_>
        <_>14 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 3 2 -1</_>
        <_>14 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 3 8 6 -1</_>
        <_>36 3 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 6 1 -1</_>
        <_>22 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 11 2 1 -1</_>
        <_>39 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 6 4 -1</_>
        <_>0 4 3 2 2</_>
        <_>3 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 35 12 -1</_>
        <_>3 6 35 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 17 2 -1</_>
        <_>22 6 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 24 2 -1</_>
        <_>16 6 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 34 3 -1</_>
        <_>17 0 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 26 2 -1</_>
        <_>12 3 26 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 6 2 -1</_>
        <_>16 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 20 3 -1</_>
        <_>15 0 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 4 2 -1</_>
        <_>11 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 37 3 -1</_>
        <_>1 3 37 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 9 2 -1</_>
        <_>25 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 21 10 -1</_>
        <_>19 7 21 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 19 12 -1</_>
        <_>1 6 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 32 6 -1</_>
        <_>3 1 16 3 2</_>
        <_>19 4 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 3 2 -1</_>
        <_>15 4 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 12 4 -1</_>
        <_>6 4 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 2 1 -1</_>
        <_>14 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 2 1 -1</_>
        <_>10 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 14 12 -1</_>
        <_>7 0 7 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 4 1 -1</_>
        <_>26 2 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 6 6 -1</_>
        <_>1 3 3 3 2</_>
        <_>4 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 4 10 -1</_>
        <_>0 6 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 16 3 -1</_>
        <_>11 0 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 11 2 -1</_>
        <_>17 8 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 3 2 -1</_>
        <_>24 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 10 2 -1</_>
        <_>10 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 6 4 -1</_>
        <_>25 2 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 8 6 -1</_>
        <_>15 4 4 3 2</_>
        <_>19 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 24 5 -1</_>
        <_>9 6 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 3 1 -1</_>
        <_>17 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 3 11 -1</_>
        <_>21 0 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 40 2 -1</_>
        <_>20 8 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 7 2 -1</_>
        <_>15 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 5 2 -1</_>
        <_>19 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 22 12 -1</_>
        <_>3 4 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 13 2 -1</_>
        <_>12 9 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 2 3 -1</_>
        <_>5 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 8 1 -1</_>
        <_>7 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 4 4 -1</_>
        <_>22 5 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 16 4 -1</_>
        <_>3 5 8 2 2</_>
        <_>11 7 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 8 8 -1</_>
        <_>27 3 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 36 1 -1</_>
        <_>14 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 2 -1</_>
        <_>6 5 1 1 2</_>
        <_>7 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 2 4 3 -1</_>
        <_>32 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 14 8 -1</_>
        <_>33 0 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 32 12 -1</_>
        <_>1 0 16 6 2</_>
        <_>17 6 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 6 2 -1</_>
        <_>29 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 8 3 1 -1</_>
        <_>38 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 4 11 -1</_>
        <_>10 0 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 2 2 -1</_>
        <_>8 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 6 4 2 -1</_>
        <_>33 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 2 10 10 -1</_>
        <_>30 7 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 12 4 -1</_>
        <_>18 4 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 30 8 -1</_>
        <_>15 3 15 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 26 9 -1</_>
        <_>13 2 13 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 15 3 -1</_>
        <_>24 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 8 5 -1</_>
        <_>13 3 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 15 4 -1</_>
        <_>22 5 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 3 8 9 -1</_>
        <_>36 3 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 2 2 -1</_>
        <_>17 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 11 2 -1</_>
        <_>8 3 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 17 2 -1</_>
        <_>8 10 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 15 12 -1</_>
        <_>0 6 15 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 8 1 -1</_>
        <_>10 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 2 3 -1</_>
        <_>1 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 8 2 -1</_>
        <_>19 6 4 1 2</_>
        <_>23 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 36 12 -1</_>
        <_>18 0 18 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 8 2 -1</_>
        <_>24 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 36 12 -1</_>
        <_>0 6 36 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 15 3 -1</_>
        <_>16 9 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 14 5 -1</_>
        <_>28 1 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 10 6 -1</_>
        <_>11 1 5 3 2</_>
        <_>16 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 3 2 -1</_>
        <_>12 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 10 2 -1</_>
        <_>24 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 2 4 -1</_>
        <_>19 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 2 -1</_>
        <_>23 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 1 2 -1</_>
        <_>15 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 10 3 -1</_>
        <_>9 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 18 3 -1</_>
        <_>10 4 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 2 2 -1</_>
        <_>18 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 2 2 -1</_>
        <_>15 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 20 2 -1</_>
        <_>11 10 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 2 2 -1</_>
        <_>3 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 4 2 7 -1</_>
        <_>39 4 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 15 4 -1</_>
        <_>11 2 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 21 4 -1</_>
        <_>0 2 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 2 2 -1</_>
        <_>6 7 1 1 2</_>
        <_>7 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 1 4 1 -1</_>
        <_>35 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 12 6 -1</_>
        <_>25 0 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 22 2 -1</_>
        <_>29 10 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 39 10 -1</_>
        <_>0 7 39 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 8 2 -1</_>
        <_>28 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 10 3 2 -1</_>
        <_>37 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 6 -1</_>
        <_>16 1 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 2 3 -1</_>
        <_>17 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 2 1 -1</_>
        <_>17 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 2 -1</_>
        <_>11 1 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 4 1 -1</_>
        <_>18 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 26 4 -1</_>
        <_>10 1 13 2 2</_>
        <_>23 3 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 16 2 -1</_>
        <_>23 8 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 21 8 -1</_>
        <_>19 4 21 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 0 12 12 -1</_>
        <_>28 6 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 12 2 -1</_>
        <_>24 6 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 6 4 -1</_>
        <_>6 5 3 2 2</_>
        <_>9 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 9 2 -1</_>
        <_>26 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 13 4 -1</_>
        <_>25 6 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 6 6 -1</_>
        <_>0 3 3 3 2</_>
        <_>3 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 4 8 -1</_>
        <_>15 1 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 1 2 -1</_>
        <_>15 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 6 5 -1</_>
        <_>11 3 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 12 2 -1</_>
        <_>1 4 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 4 1 -1</_>
        <_>28 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 8 3 2 -1</_>
        <_>24 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 2 1 -1</_>
        <_>14 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 8 4 -1</_>
        <_>24 9 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 5 2 2 -1</_>
        <_>32 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 5 10 -1</_>
        <_>9 6 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 8 8 -1</_>
        <_>2 3 4 4 2</_>
        <_>6 7 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 11 6 -1</_>
        <_>29 8 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 28 10 -1</_>
        <_>21 1 14 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 25 6 -1</_>
        <_>3 5 25 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 5 2 -1</_>
        <_>5 9 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 9 2 -1</_>
        <_>6 9 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 9 -1</_>
        <_>0 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 10 6 -1</_>
        <_>9 0 5 3 2</_>
        <_>14 3 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 2 2 -1</_>
        <_>21 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 30 5 -1</_>
        <_>15 7 15 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 26 6 -1</_>
        <_>4 4 13 3 2</_>
        <_>17 7 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 8 -1</_>
        <_>14 4 2 4 2</_>
        <_>16 8 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 4 1 -1</_>
        <_>16 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 9 4 -1</_>
        <_>29 8 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 1 8 9 -1</_>
        <_>36 1 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 2 2 -1</_>
        <_>22 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 5 4 -1</_>
        <_>11 4 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 16 2 -1</_>
        <_>15 4 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 32 3 -1</_>
        <_>16 1 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 7 4 -1</_>
        <_>11 10 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 4 1 -1</_>
        <_>6 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 11 2 1 -1</_>
        <_>37 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 6 7 -1</_>
        <_>25 0 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 3 1 -1</_>
        <_>2 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 6 6 -1</_>
        <_>8 3 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 6 2 -1</_>
        <_>6 6 3 1 2</_>
        <_>9 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 4 -1</_>
        <_>3 5 6 2 2</_>
        <_>9 7 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 2 -1</_>
        <_>18 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 6 4 -1</_>
        <_>21 5 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 12 6 -1</_>
        <_>20 4 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 2 3 -1</_>
        <_>20 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 9 1 -1</_>
        <_>20 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 14 2 -1</_>
        <_>25 6 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 8 8 2 -1</_>
        <_>29 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 19 2 -1</_>
        <_>18 9 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 20 4 -1</_>
        <_>10 0 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 24 8 -1</_>
        <_>6 0 12 4 2</_>
        <_>18 4 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 2 -1</_>
        <_>9 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 4 3 -1</_>
        <_>3 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 14 1 -1</_>
        <_>8 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 4 7 -1</_>
        <_>2 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 37 4 -1</_>
        <_>0 6 37 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 3 2 -1</_>
        <_>2 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 4 -1</_>
        <_>15 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 8 6 -1</_>
        <_>14 3 4 3 2</_>
        <_>18 6 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 1 2 -1</_>
        <_>11 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 2 2 -1</_>
        <_>7 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 3 2 -1</_>
        <_>4 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 4 1 -1</_>
        <_>5 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 6 4 3 -1</_>
        <_>35 6 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 37 10 -1</_>
        <_>3 7 37 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 10 8 -1</_>
        <_>27 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 6 3 -1</_>
        <_>28 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 6 8 -1</_>
        <_>14 0 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 3 2 -1</_>
        <_>10 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 32 1 -1</_>
        <_>19 0 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 9 1 -1</_>
        <_>23 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 17 2 -1</_>
        <_>16 8 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 1 10 -1</_>
        <_>22 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 2 1 -1</_>
        <_>12 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 1 6 2 -1</_>
        <_>36 1 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 5 1 2 -1</_>
        <_>33 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 2 1 -1</_>
        <_>3 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 2 2 7 -1</_>
        <_>39 2 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 2 2 -1</_>
        <_>13 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 2 2 -1</_>
        <_>25 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 9 1 -1</_>
        <_>19 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 15 4 -1</_>
        <_>14 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 4 2 -1</_>
        <_>36 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 3 9 -1</_>
        <_>16 3 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 14 1 -1</_>
        <_>9 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 8 -1</_>
        <_>10 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 18 4 -1</_>
        <_>8 3 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 4 -1</_>
        <_>12 0 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 6 8 -1</_>
        <_>18 1 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 4 7 -1</_>
        <_>6 2 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 40 3 -1</_>
        <_>20 8 20 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 4 9 -1</_>
        <_>10 2 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 20 11 -1</_>
        <_>10 1 10 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 2 6 -1</_>
        <_>24 0 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 2 -1</_>
        <_>19 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 4 1 -1</_>
        <_>19 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 10 6 -1</_>
        <_>15 8 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 11 3 1 -1</_>
        <_>36 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 36 1 -1</_>
        <_>14 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 6 6 -1</_>
        <_>9 7 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 3 1 -1</_>
        <_>7 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 2 2 9 -1</_>
        <_>31 2 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 2 3 -1</_>
        <_>17 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 3 4 -1</_>
        <_>19 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 18 12 -1</_>
        <_>24 0 9 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 30 12 -1</_>
        <_>0 0 15 6 2</_>
        <_>15 6 15 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 2 2 -1</_>
        <_>9 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 19 4 -1</_>
        <_>17 4 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 8 4 -1</_>
        <_>5 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 4 1 -1</_>
        <_>15 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 12 1 -1</_>
        <_>27 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 12 -1</_>
        <_>22 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 9 6 -1</_>
        <_>0 8 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 10 2 -1</_>
        <_>2 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 16 12 -1</_>
        <_>0 6 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 14 4 -1</_>
        <_>4 3 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 6 2 -1</_>
        <_>16 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 1 2 -1</_>
        <_>5 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 6 1 -1</_>
        <_>6 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 2 1 -1</_>
        <_>8 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 6 6 -1</_>
        <_>14 4 3 3 2</_>
        <_>17 7 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 18 2 -1</_>
        <_>20 4 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 8 3 -1</_>
        <_>9 4 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 22 2 -1</_>
        <_>28 10 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 2 1 -1</_>
        <_>11 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 9 1 2 -1</_>
        <_>23 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 28 4 -1</_>
        <_>7 2 14 2 2</_>
        <_>21 4 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 2 1 -1</_>
        <_>20 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 22 2 -1</_>
        <_>12 4 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 3 2 -1</_>
        <_>13 3 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 10 6 -1</_>
        <_>19 4 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 2 4 -1</_>
        <_>18 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 11 2 -1</_>
        <_>17 7 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 26 3 -1</_>
        <_>9 9 26 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 2 10 -1</_>
        <_>9 2 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 7 3 2 -1</_>
        <_>28 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 6 4 2 -1</_>
        <_>26 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 2 1 -1</_>
        <_>17 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 3 9 -1</_>
        <_>25 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 1 12 6 -1</_>
        <_>30 1 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 1 2 -1</_>
        <_>17 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 2 1 -1</_>
        <_>26 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 13 2 -1</_>
        <_>13 10 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 2 1 -1</_>
        <_>5 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 2 1 -1</_>
        <_>15 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 4 2 -1</_>
        <_>2 9 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 18 8 -1</_>
        <_>9 8 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 7 2 -1</_>
        <_>11 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 15 2 -1</_>
        <_>21 1 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 16 4 -1</_>
        <_>8 0 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 15 2 -1</_>
        <_>5 4 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 2 2 -1</_>
        <_>12 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 9 2 -1</_>
        <_>10 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 27 5 -1</_>
        <_>10 0 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 3 4 -1</_>
        <_>24 5 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 30 8 -1</_>
        <_>16 4 15 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 39 2 -1</_>
        <_>14 8 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 0 9 12 -1</_>
        <_>31 6 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 6 2 -1</_>
        <_>32 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 6 1 -1</_>
        <_>20 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 16 4 -1</_>
        <_>19 6 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 10 3 -1</_>
        <_>28 5 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 34 3 -1</_>
        <_>22 5 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 11 2 -1</_>
        <_>7 5 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 19 4 -1</_>
        <_>18 2 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 1 2 -1</_>
        <_>9 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 2 2 3 -1</_>
        <_>27 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 23 2 -1</_>
        <_>1 2 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 4 4 -1</_>
        <_>7 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 9 2 -1</_>
        <_>15 6 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 30 8 -1</_>
        <_>17 3 15 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 8 7 -1</_>
        <_>15 2 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 6 3 -1</_>
        <_>18 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 8 3 -1</_>
        <_>26 6 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 11 2 -1</_>
        <_>24 6 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 36 4 -1</_>
        <_>2 4 18 2 2</_>
        <_>20 6 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 1 2 -1</_>
        <_>8 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 4 2 4 -1</_>
        <_>29 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 4 -1</_>
        <_>1 5 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 22 6 -1</_>
        <_>17 0 11 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 22 6 -1</_>
        <_>9 4 11 3 2</_>
        <_>20 7 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 11 3 -1</_>
        <_>1 6 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 13 4 -1</_>
        <_>0 10 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 17 12 -1</_>
        <_>1 6 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 6 2 -1</_>
        <_>21 0 3 1 2</_>
        <_>24 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 11 12 -1</_>
        <_>0 6 11 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 12 1 -1</_>
        <_>19 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 2 2 -1</_>
        <_>13 10 1 1 2</_>
        <_>14 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 10 8 -1</_>
        <_>6 3 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 14 7 -1</_>
        <_>7 3 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 7 -1</_>
        <_>2 4 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 4 11 -1</_>
        <_>6 0 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 1 2 -1</_>
        <_>22 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 21 2 -1</_>
        <_>9 11 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 19 8 -1</_>
        <_>18 4 19 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 13 4 -1</_>
        <_>25 5 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 32 2 -1</_>
        <_>6 2 16 1 2</_>
        <_>22 3 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 15 10 -1</_>
        <_>25 5 15 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 7 11 4 -1</_>
        <_>25 9 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 3 12 -1</_>
        <_>27 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 3 6 7 -1</_>
        <_>37 3 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 18 2 -1</_>
        <_>31 9 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 8 -1</_>
        <_>1 0 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 10 2 -1</_>
        <_>17 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 16 1 -1</_>
        <_>8 8 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 8 1 -1</_>
        <_>8 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 2 5 -1</_>
        <_>21 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 4 6 -1</_>
        <_>6 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 12 4 -1</_>
        <_>21 0 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 10 -1</_>
        <_>1 2 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 11 4 1 -1</_>
        <_>37 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 16 2 -1</_>
        <_>20 5 8 1 2</_>
        <_>28 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 8 3 -1</_>
        <_>29 6 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 3 -1</_>
        <_>2 0 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 2 2 -1</_>
        <_>11 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 2 2 -1</_>
        <_>7 5 1 1 2</_>
        <_>8 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 24 6 -1</_>
        <_>15 7 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 8 12 -1</_>
        <_>7 6 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 6 1 -1</_>
        <_>9 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 1 2 -1</_>
        <_>13 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 5 4 -1</_>
        <_>11 2 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 8 2 -1</_>
        <_>10 6 4 1 2</_>
        <_>14 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 4 2 3 -1</_>
        <_>28 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 14 4 -1</_>
        <_>6 5 7 2 2</_>
        <_>13 7 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 9 4 -1</_>
        <_>8 9 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 11 2 -1</_>
        <_>11 9 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 16 2 -1</_>
        <_>3 9 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 4 2 -1</_>
        <_>19 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 2 1 -1</_>
        <_>18 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 1 4 -1</_>
        <_>0 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 0 4 1 -1</_>
        <_>32 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 3 2 -1</_>
        <_>4 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 6 2 -1</_>
        <_>37 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 5 4 -1</_>
        <_>23 6 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 22 4 -1</_>
        <_>18 10 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 7 1 2 -1</_>
        <_>21 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 13 8 -1</_>
        <_>12 7 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 6 1 -1</_>
        <_>19 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 8 6 -1</_>
        <_>11 4 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 28 4 -1</_>
        <_>2 4 14 2 2</_>
        <_>16 6 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 30 4 -1</_>
        <_>4 1 15 2 2</_>
        <_>19 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 2 1 -1</_>
        <_>22 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 11 4 1 -1</_>
        <_>35 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 28 2 -1</_>
        <_>8 11 28 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 2 7 -1</_>
        <_>7 4 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 4 2 -1</_>
        <_>18 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 3 1 -1</_>
        <_>7 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 3 9 -1</_>
        <_>25 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 6 4 -1</_>
        <_>23 1 3 2 2</_>
        <_>26 3 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 4 2 -1</_>
        <_>24 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 2 4 -1</_>
        <_>26 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 6 4 -1</_>
        <_>1 2 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 3 3 1 -1</_>
        <_>34 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 1 3 -1</_>
        <_>5 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 4 1 8 -1</_>
        <_>39 8 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 4 1 -1</_>
        <_>22 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 3 3 -1</_>
        <_>15 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 12 1 -1</_>
        <_>25 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 6 6 3 -1</_>
        <_>36 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 2 1 -1</_>
        <_>10 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 2 6 -1</_>
        <_>7 2 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 6 6 -1</_>
        <_>6 4 3 3 2</_>
        <_>9 7 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 6 1 -1</_>
        <_>7 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 5 4 -1</_>
        <_>10 10 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 37 9 -1</_>
        <_>2 5 37 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 3 2 -1</_>
        <_>13 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 5 2 -1</_>
        <_>11 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 6 2 2 -1</_>
        <_>31 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 1 2 -1</_>
        <_>10 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 32 12 -1</_>
        <_>2 0 16 6 2</_>
        <_>18 6 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 11 4 -1</_>
        <_>26 6 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 6 2 5 -1</_>
        <_>28 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 10 2 -1</_>
        <_>22 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 6 4 -1</_>
        <_>23 4 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 12 8 -1</_>
        <_>5 8 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 0 1 10 -1</_>
        <_>39 5 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 4 2 6 -1</_>
        <_>33 4 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 14 2 -1</_>
        <_>24 5 7 1 2</_>
        <_>31 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 5 3 2 -1</_>
        <_>27 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 12 10 -1</_>
        <_>24 7 12 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 2 1 -1</_>
        <_>35 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 19 2 -1</_>
        <_>19 8 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 22 2 -1</_>
        <_>29 10 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 2 4 -1</_>
        <_>24 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 2 1 -1</_>
        <_>13 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 4 9 -1</_>
        <_>13 1 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 4 3 2 -1</_>
        <_>20 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 1 2 -1</_>
        <_>11 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 9 6 -1</_>
        <_>6 7 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 4 2 -1</_>
        <_>8 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 2 -1</_>
        <_>16 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 4 8 -1</_>
        <_>22 5 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 3 -1</_>
        <_>0 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 10 4 -1</_>
        <_>15 6 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 1 2 -1</_>
        <_>25 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 30 1 -1</_>
        <_>13 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 1 2 -1</_>
        <_>9 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 12 -1</_>
        <_>0 6 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 10 2 2 -1</_>
        <_>34 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 3 4 -1</_>
        <_>18 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 4 6 -1</_>
        <_>10 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 4 2 -1</_>
        <_>9 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 3 2 -1</_>
        <_>4 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 2 -1</_>
        <_>3 10 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 4 4 -1</_>
        <_>2 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 14 5 -1</_>
        <_>20 4 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 10 4 -1</_>
        <_>9 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 2 1 -1</_>
        <_>9 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 19 2 -1</_>
        <_>19 7 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 6 3 2 -1</_>
        <_>36 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 13 4 -1</_>
        <_>23 9 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 14 3 -1</_>
        <_>26 9 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 2 1 -1</_>
        <_>16 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 4 1 -1</_>
        <_>10 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 0 10 12 -1</_>
        <_>30 6 10 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 9 2 3 -1</_>
        <_>37 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 0 3 5 -1</_>
        <_>33 0 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 1 2 -1</_>
        <_>25 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 5 9 -1</_>
        <_>22 3 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 27 3 -1</_>
        <_>14 0 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 28 9 -1</_>
        <_>14 3 14 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 2 5 -1</_>
        <_>7 0 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 2 6 -1</_>
        <_>7 1 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 2 6 -1</_>
        <_>26 1 1 3 2</_>
        <_>27 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 10 4 -1</_>
        <_>17 4 5 2 2</_>
        <_>22 6 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 9 1 -1</_>
        <_>27 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 8 5 -1</_>
        <_>26 1 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 7 15 2 -1</_>
        <_>25 8 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 18 2 -1</_>
        <_>12 10 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 6 4 -1</_>
        <_>10 4 3 2 2</_>
        <_>13 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 9 8 -1</_>
        <_>19 4 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 12 4 -1</_>
        <_>3 1 6 2 2</_>
        <_>9 3 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 4 6 -1</_>
        <_>1 5 2 3 2</_>
        <_>3 8 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 10 10 -1</_>
        <_>15 5 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 2 2 6 -1</_>
        <_>32 2 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 26 7 -1</_>
        <_>27 4 13 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 24 7 -1</_>
        <_>28 3 12 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 33 1 -1</_>
        <_>12 11 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 34 2 -1</_>
        <_>2 10 34 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 8 6 -1</_>
        <_>10 6 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 10 2 1 -1</_>
        <_>34 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 4 7 -1</_>
        <_>10 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 18 3 -1</_>
        <_>12 0 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 30 11 -1</_>
        <_>15 0 15 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 6 2 -1</_>
        <_>14 9 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 2 4 -1</_>
        <_>21 1 1 2 2</_>
        <_>22 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 8 2 -1</_>
        <_>19 6 4 1 2</_>
        <_>23 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 34 2 -1</_>
        <_>23 4 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 6 6 -1</_>
        <_>4 2 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 36 6 -1</_>
        <_>2 3 18 3 2</_>
        <_>20 6 18 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 1 2 -1</_>
        <_>6 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 31 6 -1</_>
        <_>8 2 31 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 3 3 -1</_>
        <_>19 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 3 2 -1</_>
        <_>13 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 1 2 -1</_>
        <_>5 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 10 2 2 -1</_>
        <_>39 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 16 2 -1</_>
        <_>22 5 8 1 2</_>
        <_>30 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 5 1 2 -1</_>
        <_>26 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 10 4 -1</_>
        <_>22 6 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 7 9 -1</_>
        <_>26 3 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 2 4 6 -1</_>
        <_>35 2 2 3 2</_>
        <_>37 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 2 2 -1</_>
        <_>22 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 13 6 -1</_>
        <_>13 7 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 34 12 -1</_>
        <_>2 6 34 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 15 8 -1</_>
        <_>22 4 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 20 12 -1</_>
        <_>20 0 10 6 2</_>
        <_>30 6 10 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 1 2 -1</_>
        <_>10 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 2 2 -1</_>
        <_>12 2 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 24 5 -1</_>
        <_>11 0 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 22 2 -1</_>
        <_>12 2 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 8 1 -1</_>
        <_>10 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 12 1 -1</_>
        <_>7 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 14 2 -1</_>
        <_>15 7 7 1 2</_>
        <_>22 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 4 4 5 -1</_>
        <_>30 4 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 11 6 -1</_>
        <_>18 9 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 16 2 -1</_>
        <_>12 10 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 3 2 -1</_>
        <_>21 4 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 8 7 -1</_>
        <_>18 1 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 4 6 -1</_>
        <_>19 2 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 32 1 -1</_>
        <_>16 2 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 30 2 -1</_>
        <_>15 0 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 30 4 -1</_>
        <_>0 4 15 2 2</_>
        <_>15 6 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 4 6 7 -1</_>
        <_>36 4 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 4 6 6 -1</_>
        <_>37 4 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 2 1 -1</_>
        <_>17 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 10 1 -1</_>
        <_>21 10 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 9 4 -1</_>
        <_>6 9 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 24 6 -1</_>
        <_>13 2 12 3 2</_>
        <_>25 5 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 4 4 -1</_>
        <_>12 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 10 2 2 -1</_>
        <_>39 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 1 -1</_>
        <_>15 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 12 3 -1</_>
        <_>8 4 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 4 4 -1</_>
        <_>5 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 15 3 -1</_>
        <_>10 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 6 -1</_>
        <_>14 2 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 1 2 -1</_>
        <_>24 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 14 4 -1</_>
        <_>28 8 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 14 4 -1</_>
        <_>21 6 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 15 2 -1</_>
        <_>18 11 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 4 1 -1</_>
        <_>9 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 6 1 -1</_>
        <_>3 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 2 6 -1</_>
        <_>0 3 1 3 2</_>
        <_>1 6 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 11 6 -1</_>
        <_>7 3 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 26 7 -1</_>
        <_>13 5 13 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 10 3 -1</_>
        <_>29 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 6 3 -1</_>
        <_>36 0 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 2 2 -1</_>
        <_>3 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 22 4 -1</_>
        <_>12 3 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 8 1 2 -1</_>
        <_>28 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 28 2 -1</_>
        <_>12 7 28 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 20 8 -1</_>
        <_>11 8 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 20 2 -1</_>
        <_>6 6 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 6 1 -1</_>
        <_>4 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 14 1 -1</_>
        <_>13 0 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 18 2 -1</_>
        <_>12 1 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 4 12 -1</_>
        <_>9 0 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 2 5 -1</_>
        <_>9 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 11 4 -1</_>
        <_>5 7 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 3 12 -1</_>
        <_>10 4 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 4 1 -1</_>
        <_>12 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 8 4 -1</_>
        <_>5 1 4 2 2</_>
        <_>9 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 6 8 -1</_>
        <_>4 3 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 36 10 -1</_>
        <_>1 5 36 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 12 3 -1</_>
        <_>13 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 3 2 8 -1</_>
        <_>39 3 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 2 1 -1</_>
        <_>13 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 26 6 -1</_>
        <_>2 6 13 3 2</_>
        <_>15 9 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 14 3 -1</_>
        <_>19 7 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 3 2 2 -1</_>
        <_>19 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 6 2 -1</_>
        <_>14 4 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 34 3 -1</_>
        <_>22 7 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 2 4 -1</_>
        <_>26 0 1 2 2</_>
        <_>27 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 7 4 4 -1</_>
        <_>34 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 7 9 1 -1</_>
        <_>30 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 29 4 -1</_>
        <_>0 2 29 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 8 5 -1</_>
        <_>28 4 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 0 4 4 -1</_>
        <_>29 2 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 12 6 -1</_>
        <_>27 5 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 5 1 3 -1</_>
        <_>35 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 0 1 12 -1</_>
        <_>39 6 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 4 4 8 -1</_>
        <_>31 4 2 4 2</_>
        <_>33 8 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 8 1 -1</_>
        <_>8 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 2 1 -1</_>
        <_>7 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 4 10 -1</_>
        <_>6 7 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 32 4 -1</_>
        <_>3 6 32 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 5 8 -1</_>
        <_>11 5 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 8 1 -1</_>
        <_>6 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 10 4 -1</_>
        <_>18 6 5 2 2</_>
        <_>23 8 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 22 1 -1</_>
        <_>20 9 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 5 6 -1</_>
        <_>16 8 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 2 13 4 -1</_>
        <_>26 4 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 4 9 2 -1</_>
        <_>27 5 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 4 4 -1</_>
        <_>1 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 10 4 -1</_>
        <_>2 7 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 21 3 -1</_>
        <_>24 2 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 14 1 -1</_>
        <_>32 3 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 16 12 -1</_>
        <_>32 0 8 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 6 1 6 -1</_>
        <_>38 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 2 3 -1</_>
        <_>24 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 30 1 -1</_>
        <_>15 7 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 1 2 -1</_>
        <_>24 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 14 10 -1</_>
        <_>18 7 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 23 2 -1</_>
        <_>17 9 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 6 3 -1</_>
        <_>21 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 12 6 -1</_>
        <_>11 1 6 3 2</_>
        <_>17 4 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 12 5 -1</_>
        <_>20 5 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 6 10 -1</_>
        <_>17 0 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 2 7 -1</_>
        <_>18 0 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 8 4 -1</_>
        <_>20 4 4 2 2</_>
        <_>24 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 14 3 -1</_>
        <_>13 3 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 10 4 -1</_>
        <_>2 5 5 2 2</_>
        <_>7 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 12 10 -1</_>
        <_>2 0 6 5 2</_>
        <_>8 5 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 8 6 -1</_>
        <_>17 7 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 6 2 -1</_>
        <_>8 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 14 6 -1</_>
        <_>7 4 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 2 10 -1</_>
        <_>6 1 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 2 -1</_>
        <_>38 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 13 6 -1</_>
        <_>7 4 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 18 2 -1</_>
        <_>22 5 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 9 4 -1</_>
        <_>8 10 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 2 1 -1</_>
        <_>13 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 1 8 8 -1</_>
        <_>36 1 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 18 6 -1</_>
        <_>10 4 9 3 2</_>
        <_>19 7 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 6 3 2 -1</_>
        <_>30 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 1 -1</_>
        <_>15 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 12 2 -1</_>
        <_>6 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 9 6 -1</_>
        <_>7 8 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 9 -1</_>
        <_>11 5 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 2 2 -1</_>
        <_>16 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 9 4 -1</_>
        <_>16 4 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 26 1 -1</_>
        <_>13 1 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 18 5 -1</_>
        <_>14 0 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 21 2 -1</_>
        <_>21 10 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 6 3 -1</_>
        <_>24 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 24 2 -1</_>
        <_>14 8 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 12 2 -1</_>
        <_>28 6 6 1 2</_>
        <_>34 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 10 6 -1</_>
        <_>11 1 5 3 2</_>
        <_>16 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 20 2 -1</_>
        <_>15 3 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 1 2 -1</_>
        <_>30 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 1 2 -1</_>
        <_>14 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 26 7 -1</_>
        <_>26 3 13 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 4 7 -1</_>
        <_>27 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 10 2 -1</_>
        <_>30 5 5 1 2</_>
        <_>35 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 15 6 -1</_>
        <_>4 4 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 2 1 10 -1</_>
        <_>39 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 2 2 -1</_>
        <_>13 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 7 4 -1</_>
        <_>10 9 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 2 2 -1</_>
        <_>9 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 1 2 -1</_>
        <_>20 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 4 4 3 -1</_>
        <_>32 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 2 2 -1</_>
        <_>23 2 1 1 2</_>
        <_>24 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 34 2 -1</_>
        <_>17 7 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 8 -1</_>
        <_>39 0 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 6 5 -1</_>
        <_>24 1 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 12 3 -1</_>
        <_>30 6 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 2 1 -1</_>
        <_>18 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 2 3 -1</_>
        <_>8 6 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 2 1 -1</_>
        <_>8 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 2 1 -1</_>
        <_>10 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 1 2 4 -1</_>
        <_>31 1 1 2 2</_>
        <_>32 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 7 4 -1</_>
        <_>0 7 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 10 -1</_>
        <_>0 6 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 8 -1</_>
        <_>0 6 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 1 4 -1</_>
        <_>14 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 13 10 -1</_>
        <_>21 7 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 6 3 2 -1</_>
        <_>27 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 14 2 -1</_>
        <_>24 7 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 2 2 -1</_>
        <_>10 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 26 9 -1</_>
        <_>18 1 13 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 24 4 -1</_>
        <_>17 4 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 3 1 -1</_>
        <_>11 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 9 5 -1</_>
        <_>28 5 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 2 3 3 -1</_>
        <_>34 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 10 3 -1</_>
        <_>30 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 5 6 -1</_>
        <_>14 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 6 6 4 -1</_>
        <_>36 6 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 8 4 -1</_>
        <_>18 5 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 12 2 -1</_>
        <_>19 7 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 10 4 2 -1</_>
        <_>38 10 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 2 -1</_>
        <_>19 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 2 2 -1</_>
        <_>18 1 1 1 2</_>
        <_>19 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 27 9 -1</_>
        <_>6 6 27 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 6 1 -1</_>
        <_>23 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 17 12 -1</_>
        <_>2 6 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 2 2 -1</_>
        <_>13 6 1 1 2</_>
        <_>14 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 39 2 -1</_>
        <_>13 7 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 6 2 -1</_>
        <_>6 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 24 6 -1</_>
        <_>4 8 24 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 3 2 -1</_>
        <_>6 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 4 2 -1</_>
        <_>6 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 36 6 -1</_>
        <_>2 9 36 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 3 1 -1</_>
        <_>1 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 7 -1</_>
        <_>2 4 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 3 -1</_>
        <_>2 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 14 2 -1</_>
        <_>9 10 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 1 8 -1</_>
        <_>0 8 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 1 -1</_>
        <_>15 0 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 2 4 -1</_>
        <_>22 5 1 2 2</_>
        <_>23 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 15 5 -1</_>
        <_>8 2 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 12 3 -1</_>
        <_>8 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 4 2 -1</_>
        <_>4 0 2 1 2</_>
        <_>6 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 1 1 3 -1</_>
        <_>29 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 8 6 2 -1</_>
        <_>26 9 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 16 2 -1</_>
        <_>13 8 8 1 2</_>
        <_>21 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 20 6 -1</_>
        <_>10 6 10 3 2</_>
        <_>20 9 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 4 4 -1</_>
        <_>34 6 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 0 4 1 -1</_>
        <_>38 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 2 1 -1</_>
        <_>6 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 2 6 -1</_>
        <_>19 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 11 10 -1</_>
        <_>14 7 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 12 8 -1</_>
        <_>25 8 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 20 9 -1</_>
        <_>22 1 10 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 40 1 -1</_>
        <_>20 1 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 2 4 -1</_>
        <_>21 2 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 6 4 -1</_>
        <_>1 5 3 2 2</_>
        <_>4 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 4 1 -1</_>
        <_>15 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 3 4 7 -1</_>
        <_>38 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 8 4 -1</_>
        <_>22 2 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 4 3 -1</_>
        <_>23 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 20 8 -1</_>
        <_>1 3 10 4 2</_>
        <_>11 7 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 14 2 -1</_>
        <_>10 4 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 8 6 -1</_>
        <_>14 4 4 3 2</_>
        <_>18 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 4 7 -1</_>
        <_>2 3 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 2 1 -1</_>
        <_>7 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 2 2 -1</_>
        <_>4 6 1 1 2</_>
        <_>5 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 4 2 4 -1</_>
        <_>36 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 27 2 -1</_>
        <_>12 10 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 2 1 -1</_>
        <_>4 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 7 -1</_>
        <_>14 2 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 26 3 -1</_>
        <_>17 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 1 2 -1</_>
        <_>12 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 2 1 -1</_>
        <_>13 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 14 8 -1</_>
        <_>7 5 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 35 4 -1</_>
        <_>3 6 35 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 32 4 -1</_>
        <_>4 1 16 2 2</_>
        <_>20 3 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 30 4 -1</_>
        <_>8 1 15 2 2</_>
        <_>23 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 3 6 -1</_>
        <_>25 9 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 6 3 -1</_>
        <_>26 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 4 1 -1</_>
        <_>9 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 2 2 -1</_>
        <_>21 1 1 1 2</_>
        <_>22 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 14 7 -1</_>
        <_>8 5 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 2 -1</_>
        <_>6 5 1 1 2</_>
        <_>7 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 6 2 -1</_>
        <_>10 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 14 7 -1</_>
        <_>30 0 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 2 4 -1</_>
        <_>24 2 1 2 2</_>
        <_>25 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 8 3 -1</_>
        <_>30 4 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 2 -1</_>
        <_>14 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 34 7 -1</_>
        <_>22 5 17 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 18 3 -1</_>
        <_>20 8 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 1 2 -1</_>
        <_>16 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 2 4 -1</_>
        <_>18 1 1 2 2</_>
        <_>19 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 3 2 -1</_>
        <_>14 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 6 7 -1</_>
        <_>18 2 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 6 -1</_>
        <_>12 2 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 16 7 -1</_>
        <_>19 0 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 18 7 -1</_>
        <_>9 1 9 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 3 9 -1</_>
        <_>3 0 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 21 4 -1</_>
        <_>23 5 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 6 1 -1</_>
        <_>5 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 1 3 4 -1</_>
        <_>32 1 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 6 8 -1</_>
        <_>16 0 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 6 1 -1</_>
        <_>29 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 10 3 -1</_>
        <_>5 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 21 6 -1</_>
        <_>18 7 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 5 6 2 -1</_>
        <_>33 5 3 1 2</_>
        <_>36 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 4 5 2 -1</_>
        <_>29 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 12 -1</_>
        <_>38 6 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 4 4 6 -1</_>
        <_>33 4 2 3 2</_>
        <_>35 7 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 12 1 -1</_>
        <_>8 0 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 10 1 -1</_>
        <_>6 0 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 34 4 -1</_>
        <_>6 8 17 2 2</_>
        <_>23 10 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 2 2 -1</_>
        <_>11 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 3 2 -1</_>
        <_>18 3 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 2 1 -1</_>
        <_>8 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 10 2 -1</_>
        <_>31 4 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 6 2 -1</_>
        <_>25 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 3 2 -1</_>
        <_>28 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 14 7 -1</_>
        <_>20 2 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 6 3 -1</_>
        <_>15 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 1 3 -1</_>
        <_>15 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 4 5 -1</_>
        <_>19 0 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 16 3 -1</_>
        <_>14 0 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 1 2 -1</_>
        <_>15 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 16 8 -1</_>
        <_>9 0 8 4 2</_>
        <_>17 4 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 8 9 2 -1</_>
        <_>30 9 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 14 2 -1</_>
        <_>14 3 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 28 4 -1</_>
        <_>3 4 14 2 2</_>
        <_>17 6 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 4 6 8 -1</_>
        <_>29 8 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 7 3 2 -1</_>
        <_>34 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 9 2 2 -1</_>
        <_>27 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 8 2 1 -1</_>
        <_>28 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 32 4 -1</_>
        <_>5 2 32 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 5 6 -1</_>
        <_>17 3 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 11 3 -1</_>
        <_>15 1 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 8 4 -1</_>
        <_>18 6 4 2 2</_>
        <_>22 8 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 4 1 -1</_>
        <_>6 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 12 2 -1</_>
        <_>24 3 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 12 10 -1</_>
        <_>25 0 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 4 2 -1</_>
        <_>15 2 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 2 2 -1</_>
        <_>16 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 9 2 -1</_>
        <_>20 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 15 1 -1</_>
        <_>28 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 8 3 2 -1</_>
        <_>29 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 9 2 -1</_>
        <_>4 4 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 24 2 -1</_>
        <_>2 4 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 10 4 -1</_>
        <_>18 7 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 2 6 -1</_>
        <_>12 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 2 3 -1</_>
        <_>2 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 29 2 -1</_>
        <_>9 6 29 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 2 2 2 -1</_>
        <_>29 2 1 1 2</_>
        <_>30 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 9 2 -1</_>
        <_>19 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 31 4 -1</_>
        <_>4 5 31 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 6 -1</_>
        <_>1 5 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 2 1 -1</_>
        <_>21 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 10 -1</_>
        <_>0 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 30 6 -1</_>
        <_>0 4 15 3 2</_>
        <_>15 7 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 4 6 -1</_>
        <_>20 0 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 1 -1</_>
        <_>3 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 5 3 -1</_>
        <_>14 10 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 3 8 -1</_>
        <_>20 2 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 1 -1</_>
        <_>8 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 12 4 -1</_>
        <_>3 8 6 2 2</_>
        <_>9 10 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 4 1 -1</_>
        <_>15 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 10 4 -1</_>
        <_>4 5 5 2 2</_>
        <_>9 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 2 2 -1</_>
        <_>6 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 2 8 -1</_>
        <_>5 3 1 4 2</_>
        <_>6 7 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 11 4 1 -1</_>
        <_>35 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 4 4 -1</_>
        <_>11 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 16 2 -1</_>
        <_>10 9 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 32 4 -1</_>
        <_>20 4 16 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 3 2 -1</_>
        <_>7 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 30 9 -1</_>
        <_>19 0 15 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 18 3 -1</_>
        <_>9 4 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 6 1 -1</_>
        <_>17 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 23 10 -1</_>
        <_>0 6 23 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 2 -1</_>
        <_>15 2 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 13 6 -1</_>
        <_>9 2 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 2 6 -1</_>
        <_>24 0 1 3 2</_>
        <_>25 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 2 4 -1</_>
        <_>25 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 3 2 -1</_>
        <_>2 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 2 6 -1</_>
        <_>22 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 14 8 -1</_>
        <_>7 0 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 6 -1</_>
        <_>21 0 1 3 2</_>
        <_>22 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 1 2 -1</_>
        <_>22 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 2 2 -1</_>
        <_>5 6 1 1 2</_>
        <_>6 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 39 11 -1</_>
        <_>13 1 13 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 18 2 -1</_>
        <_>16 10 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 26 1 -1</_>
        <_>13 2 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 5 1 4 -1</_>
        <_>37 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 1 9 -1</_>
        <_>12 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 30 2 -1</_>
        <_>9 2 15 1 2</_>
        <_>24 3 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 7 1 2 -1</_>
        <_>36 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 6 6 -1</_>
        <_>13 2 3 3 2</_>
        <_>16 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 26 1 -1</_>
        <_>26 11 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 6 6 5 -1</_>
        <_>37 6 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 5 10 2 -1</_>
        <_>27 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 30 1 -1</_>
        <_>25 11 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 4 6 -1</_>
        <_>34 6 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 9 4 -1</_>
        <_>11 9 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 5 2 4 -1</_>
        <_>35 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 34 4 -1</_>
        <_>4 5 17 2 2</_>
        <_>21 7 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 34 3 -1</_>
        <_>23 3 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 12 3 -1</_>
        <_>26 4 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 16 3 -1</_>
        <_>18 5 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 8 6 -1</_>
        <_>0 8 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 4 4 -1</_>
        <_>5 6 2 2 2</_>
        <_>7 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 21 3 -1</_>
        <_>15 5 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 16 9 -1</_>
        <_>22 3 8 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 16 10 -1</_>
        <_>19 2 8 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 14 5 -1</_>
        <_>20 5 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 6 5 -1</_>
        <_>25 1 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 5 2 -1</_>
        <_>30 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 18 4 -1</_>
        <_>2 3 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 1 2 -1</_>
        <_>14 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 20 2 -1</_>
        <_>13 3 10 1 2</_>
        <_>23 4 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 7 2 -1</_>
        <_>10 2 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 4 3 -1</_>
        <_>2 9 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 5 6 -1</_>
        <_>8 5 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 19 2 -1</_>
        <_>19 3 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 4 6 -1</_>
        <_>19 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 2 1 10 -1</_>
        <_>39 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 4 4 -1</_>
        <_>6 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 14 2 -1</_>
        <_>2 10 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 14 2 -1</_>
        <_>11 9 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 25 2 -1</_>
        <_>9 6 25 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 3 2 5 -1</_>
        <_>28 3 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 13 2 -1</_>
        <_>3 9 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 2 -1</_>
        <_>0 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 4 4 2 -1</_>
        <_>33 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 6 4 -1</_>
        <_>28 7 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 7 7 2 -1</_>
        <_>29 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 3 4 6 -1</_>
        <_>36 3 2 3 2</_>
        <_>38 6 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 4 2 -1</_>
        <_>10 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 4 6 -1</_>
        <_>15 0 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 8 2 -1</_>
        <_>24 8 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 18 8 -1</_>
        <_>2 3 9 4 2</_>
        <_>11 7 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 21 2 -1</_>
        <_>4 1 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 2 3 -1</_>
        <_>31 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 16 2 -1</_>
        <_>17 3 8 1 2</_>
        <_>25 4 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 2 1 -1</_>
        <_>7 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 39 9 -1</_>
        <_>13 3 13 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 7 8 -1</_>
        <_>0 4 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 24 1 -1</_>
        <_>14 1 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 30 7 -1</_>
        <_>15 0 15 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 13 8 -1</_>
        <_>11 4 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 5 2 -1</_>
        <_>11 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 7 2 -1</_>
        <_>8 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 3 2 -1</_>
        <_>26 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 15 4 -1</_>
        <_>25 5 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 1 2 -1</_>
        <_>6 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 22 8 -1</_>
        <_>6 0 11 4 2</_>
        <_>17 4 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 4 5 -1</_>
        <_>20 1 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 22 1 -1</_>
        <_>20 4 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 7 6 -1</_>
        <_>7 9 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 4 2 -1</_>
        <_>24 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 4 5 -1</_>
        <_>24 2 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 18 1 -1</_>
        <_>28 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 24 2 -1</_>
        <_>15 6 12 1 2</_>
        <_>27 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 3 2 -1</_>
        <_>11 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 10 2 -1</_>
        <_>5 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 20 2 -1</_>
        <_>27 10 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 14 2 -1</_>
        <_>13 10 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 1 -1</_>
        <_>7 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 9 1 -1</_>
        <_>27 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 2 10 10 -1</_>
        <_>30 7 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 20 3 -1</_>
        <_>12 6 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 4 1 -1</_>
        <_>14 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 1 -1</_>
        <_>2 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 9 4 -1</_>
        <_>7 8 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 32 2 -1</_>
        <_>7 2 16 1 2</_>
        <_>23 3 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 2 3 -1</_>
        <_>0 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 1 10 -1</_>
        <_>0 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 1 2 -1</_>
        <_>9 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 26 6 -1</_>
        <_>1 6 13 3 2</_>
        <_>14 9 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 6 -1</_>
        <_>12 1 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 1 2 -1</_>
        <_>17 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 1 8 -1</_>
        <_>15 5 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 12 8 -1</_>
        <_>15 8 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 10 1 -1</_>
        <_>5 1 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 1 -1</_>
        <_>19 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 6 5 -1</_>
        <_>19 2 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 1 2 -1</_>
        <_>19 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 8 4 -1</_>
        <_>13 4 4 2 2</_>
        <_>17 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 5 1 2 -1</_>
        <_>36 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 14 1 -1</_>
        <_>7 0 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 2 2 2 -1</_>
        <_>25 2 1 1 2</_>
        <_>26 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 3 4 6 -1</_>
        <_>34 3 2 3 2</_>
        <_>36 6 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 5 1 2 -1</_>
        <_>32 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 2 1 -1</_>
        <_>9 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 4 12 -1</_>
        <_>8 0 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 14 4 -1</_>
        <_>8 4 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 2 2 -1</_>
        <_>7 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 2 1 -1</_>
        <_>14 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 4 4 -1</_>
        <_>15 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 1 2 -1</_>
        <_>30 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 5 2 4 -1</_>
        <_>36 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 2 2 -1</_>
        <_>21 8 1 1 2</_>
        <_>22 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 4 6 -1</_>
        <_>18 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 26 1 -1</_>
        <_>16 0 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 9 3 3 -1</_>
        <_>30 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 12 4 -1</_>
        <_>25 2 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 12 2 -1</_>
        <_>6 4 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 36 5 -1</_>
        <_>22 3 18 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 30 9 -1</_>
        <_>20 0 15 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 20 6 -1</_>
        <_>1 4 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 4 6 -1</_>
        <_>3 2 2 3 2</_>
        <_>5 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 33 4 -1</_>
        <_>16 7 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 2 1 -1</_>
        <_>9 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 3 2 4 -1</_>
        <_>25 3 1 2 2</_>
        <_>26 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 5 4 7 -1</_>
        <_>33 5 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 1 2 -1</_>
        <_>32 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 12 6 -1</_>
        <_>8 3 6 3 2</_>
        <_>14 6 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 2 2 -1</_>
        <_>17 0 1 1 2</_>
        <_>18 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 27 6 -1</_>
        <_>12 8 27 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 33 1 -1</_>
        <_>12 11 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 39 9 -1</_>
        <_>13 2 13 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 24 7 -1</_>
        <_>28 3 12 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 3 2 -1</_>
        <_>15 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 8 2 -1</_>
        <_>8 8 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 6 6 -1</_>
        <_>5 7 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 6 9 2 -1</_>
        <_>27 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 2 6 -1</_>
        <_>0 9 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 12 4 -1</_>
        <_>8 0 6 2 2</_>
        <_>14 2 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 1 6 -1</_>
        <_>11 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 18 6 -1</_>
        <_>21 0 9 3 2</_>
        <_>30 3 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 8 4 -1</_>
        <_>17 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 1 2 -1</_>
        <_>21 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 3 2 -1</_>
        <_>23 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 4 3 -1</_>
        <_>28 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 10 8 -1</_>
        <_>23 2 5 4 2</_>
        <_>28 6 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 6 4 2 -1</_>
        <_>29 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 1 1 9 -1</_>
        <_>29 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 0 1 9 -1</_>
        <_>27 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 17 3 -1</_>
        <_>22 9 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 7 6 5 -1</_>
        <_>34 7 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 12 1 -1</_>
        <_>25 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 1 2 -1</_>
        <_>24 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 4 2 -1</_>
        <_>36 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 3 1 -1</_>
        <_>18 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 4 1 -1</_>
        <_>16 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 35 4 -1</_>
        <_>3 5 35 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 17 12 -1</_>
        <_>2 6 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 0 4 2 -1</_>
        <_>38 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 14 2 -1</_>
        <_>7 10 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 6 2 -1</_>
        <_>2 3 3 1 2</_>
        <_>5 4 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 4 8 -1</_>
        <_>8 5 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 13 6 -1</_>
        <_>5 3 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 2 2 -1</_>
        <_>16 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 2 6 6 -1</_>
        <_>34 2 3 3 2</_>
        <_>37 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 8 9 -1</_>
        <_>14 0 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 3 12 -1</_>
        <_>2 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 2 1 -1</_>
        <_>5 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 2 1 -1</_>
        <_>9 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 14 3 -1</_>
        <_>9 4 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 2 2 -1</_>
        <_>13 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 20 6 -1</_>
        <_>0 3 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 6 1 2 -1</_>
        <_>34 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 2 13 10 -1</_>
        <_>26 7 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 3 1 -1</_>
        <_>20 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 14 3 -1</_>
        <_>5 5 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 2 1 -1</_>
        <_>5 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 2 2 -1</_>
        <_>22 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 17 2 -1</_>
        <_>15 6 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 2 1 -1</_>
        <_>19 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 2 3 -1</_>
        <_>19 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 1 2 -1</_>
        <_>14 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 6 8 -1</_>
        <_>17 2 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 4 10 -1</_>
        <_>11 2 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 35 2 -1</_>
        <_>5 1 35 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 20 8 -1</_>
        <_>20 4 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 2 3 -1</_>
        <_>6 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 13 6 -1</_>
        <_>2 6 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 2 5 -1</_>
        <_>1 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 1 -1</_>
        <_>2 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 8 1 -1</_>
        <_>4 1 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 6 10 -1</_>
        <_>7 1 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 2 5 -1</_>
        <_>27 4 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 1 4 8 -1</_>
        <_>36 1 2 4 2</_>
        <_>38 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 10 2 -1</_>
        <_>20 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 18 6 -1</_>
        <_>13 6 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 22 4 -1</_>
        <_>9 8 11 2 2</_>
        <_>20 10 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 28 3 -1</_>
        <_>22 5 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 3 12 -1</_>
        <_>7 6 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 1 2 -1</_>
        <_>14 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 2 2 -1</_>
        <_>12 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 38 1 -1</_>
        <_>21 5 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 17 2 -1</_>
        <_>1 10 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 1 3 -1</_>
        <_>11 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 24 5 -1</_>
        <_>21 1 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 2 4 -1</_>
        <_>25 2 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 1 2 4 -1</_>
        <_>25 1 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 12 1 -1</_>
        <_>21 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 7 2 4 -1</_>
        <_>28 7 1 2 2</_>
        <_>29 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 2 2 -1</_>
        <_>13 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 9 2 -1</_>
        <_>18 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 24 2 -1</_>
        <_>23 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 2 3 -1</_>
        <_>29 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 30 6 -1</_>
        <_>18 1 15 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 1 -1</_>
        <_>2 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 3 1 -1</_>
        <_>7 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 4 6 -1</_>
        <_>24 5 2 3 2</_>
        <_>26 8 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 15 4 -1</_>
        <_>11 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 12 1 -1</_>
        <_>10 2 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 6 1 -1</_>
        <_>12 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 7 10 2 -1</_>
        <_>29 8 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 37 10 -1</_>
        <_>3 5 37 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 12 8 -1</_>
        <_>5 8 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 17 6 -1</_>
        <_>9 2 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 11 4 1 -1</_>
        <_>37 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 11 6 1 -1</_>
        <_>37 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 3 -1</_>
        <_>22 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 2 1 10 -1</_>
        <_>39 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 6 1 -1</_>
        <_>18 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 0 1 6 -1</_>
        <_>39 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 1 4 8 -1</_>
        <_>34 1 2 4 2</_>
        <_>36 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 30 1 -1</_>
        <_>16 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 5 1 2 -1</_>
        <_>37 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 24 6 -1</_>
        <_>15 2 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 11 6 -1</_>
        <_>29 8 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 4 4 -1</_>
        <_>16 5 2 2 2</_>
        <_>18 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 11 8 -1</_>
        <_>3 6 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 1 2 -1</_>
        <_>16 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 22 2 -1</_>
        <_>3 8 11 1 2</_>
        <_>14 9 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 5 6 -1</_>
        <_>4 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 10 2 -1</_>
        <_>11 4 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 22 6 -1</_>
        <_>29 6 11 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 21 1 -1</_>
        <_>9 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 6 2 -1</_>
        <_>6 8 3 1 2</_>
        <_>9 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 1 2 5 -1</_>
        <_>33 1 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 21 4 -1</_>
        <_>7 6 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 3 1 2 -1</_>
        <_>24 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 3 2 -1</_>
        <_>2 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 18 6 -1</_>
        <_>4 0 9 3 2</_>
        <_>13 3 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 8 6 -1</_>
        <_>26 6 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 15 2 -1</_>
        <_>15 6 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 36 2 -1</_>
        <_>18 1 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 2 6 -1</_>
        <_>1 4 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 16 9 -1</_>
        <_>32 0 8 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 6 1 -1</_>
        <_>3 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 16 2 -1</_>
        <_>20 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 2 3 -1</_>
        <_>21 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 4 2 4 -1</_>
        <_>39 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 4 1 -1</_>
        <_>3 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 6 7 -1</_>
        <_>3 3 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 2 4 -1</_>
        <_>23 1 1 2 2</_>
        <_>24 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 2 5 -1</_>
        <_>14 0 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 10 8 -1</_>
        <_>16 2 5 4 2</_>
        <_>21 6 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 5 -1</_>
        <_>22 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 4 10 -1</_>
        <_>23 1 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 18 4 -1</_>
        <_>9 0 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 1 -1</_>
        <_>1 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 4 2 -1</_>
        <_>5 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 1 2 -1</_>
        <_>15 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 6 2 -1</_>
        <_>10 6 3 1 2</_>
        <_>13 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 8 1 -1</_>
        <_>7 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 14 5 -1</_>
        <_>7 4 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 10 2 -1</_>
        <_>18 6 5 1 2</_>
        <_>23 7 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 24 4 -1</_>
        <_>19 4 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 8 1 -1</_>
        <_>23 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 8 -1</_>
        <_>23 3 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 2 -1</_>
        <_>20 7 2 1 2</_>
        <_>22 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 3 2 -1</_>
        <_>26 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 4 1 -1</_>
        <_>10 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 16 8 -1</_>
        <_>12 7 16 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 6 2 -1</_>
        <_>24 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 2 -1</_>
        <_>23 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 21 1 -1</_>
        <_>25 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 36 3 -1</_>
        <_>14 2 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 9 16 2 -1</_>
        <_>15 10 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 5 2 -1</_>
        <_>26 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 2 1 -1</_>
        <_>21 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 10 6 -1</_>
        <_>14 4 5 3 2</_>
        <_>19 7 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 10 2 -1</_>
        <_>22 9 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 2 5 -1</_>
        <_>24 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 24 1 -1</_>
        <_>23 3 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 4 3 -1</_>
        <_>27 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 7 -1</_>
        <_>13 0 11 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 7 -1</_>
        <_>10 5 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 20 10 -1</_>
        <_>0 0 10 5 2</_>
        <_>10 5 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 6 6 -1</_>
        <_>5 4 3 3 2</_>
        <_>8 7 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 28 12 -1</_>
        <_>0 6 28 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 5 6 -1</_>
        <_>18 2 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 4 2 6 -1</_>
        <_>38 4 1 3 2</_>
        <_>39 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 2 4 10 -1</_>
        <_>35 7 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 12 9 -1</_>
        <_>28 0 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 3 3 -1</_>
        <_>23 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 2 2 -1</_>
        <_>6 4 1 1 2</_>
        <_>7 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 4 2 2 -1</_>
        <_>20 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 4 4 -1</_>
        <_>20 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 2 2 -1</_>
        <_>18 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 2 4 -1</_>
        <_>20 5 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 21 2 -1</_>
        <_>21 7 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 23 6 -1</_>
        <_>6 5 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 0 2 2 -1</_>
        <_>28 0 1 1 2</_>
        <_>29 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 5 2 2 -1</_>
        <_>36 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 3 4 2 -1</_>
        <_>35 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 6 4 4 -1</_>
        <_>32 6 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 3 4 4 -1</_>
        <_>35 5 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 15 2 -1</_>
        <_>5 5 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 4 10 2 -1</_>
        <_>29 4 5 1 2</_>
        <_>34 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 7 -1</_>
        <_>1 2 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 8 1 -1</_>
        <_>30 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 10 2 -1</_>
        <_>20 8 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 7 4 2 -1</_>
        <_>30 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 3 4 8 -1</_>
        <_>28 3 2 4 2</_>
        <_>30 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 23 2 -1</_>
        <_>12 11 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 3 -1</_>
        <_>1 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 22 2 -1</_>
        <_>15 3 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 4 20 2 -1</_>
        <_>19 4 10 1 2</_>
        <_>29 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 7 9 -1</_>
        <_>23 6 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 4 2 -1</_>
        <_>25 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 4 4 -1</_>
        <_>30 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 4 2 -1</_>
        <_>1 7 2 1 2</_>
        <_>3 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 4 -1</_>
        <_>0 4 2 2 2</_>
        <_>2 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 24 6 -1</_>
        <_>6 2 12 3 2</_>
        <_>18 5 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 5 2 -1</_>
        <_>7 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 2 4 -1</_>
        <_>7 6 1 2 2</_>
        <_>8 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 4 1 -1</_>
        <_>24 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 8 4 -1</_>
        <_>20 4 4 2 2</_>
        <_>24 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 12 8 -1</_>
        <_>8 4 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 2 3 -1</_>
        <_>19 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 1 8 -1</_>
        <_>15 7 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 20 6 -1</_>
        <_>4 6 20 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 4 2 -1</_>
        <_>3 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 6 2 3 -1</_>
        <_>31 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 7 6 2 -1</_>
        <_>35 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 2 6 8 -1</_>
        <_>37 2 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 6 2 -1</_>
        <_>37 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 2 3 -1</_>
        <_>17 2 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 10 3 2 -1</_>
        <_>37 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 8 2 -1</_>
        <_>11 8 4 1 2</_>
        <_>15 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 12 4 -1</_>
        <_>23 3 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 7 2 -1</_>
        <_>17 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 6 1 -1</_>
        <_>15 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 2 3 -1</_>
        <_>12 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 1 2 -1</_>
        <_>13 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 26 1 -1</_>
        <_>14 3 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 33 4 -1</_>
        <_>4 2 33 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 14 2 -1</_>
        <_>3 6 7 1 2</_>
        <_>10 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 8 8 -1</_>
        <_>14 4 4 4 2</_>
        <_>18 8 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 2 1 -1</_>
        <_>16 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 12 4 -1</_>
        <_>32 3 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 10 8 -1</_>
        <_>3 1 5 4 2</_>
        <_>8 5 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 6 4 -1</_>
        <_>4 4 3 2 2</_>
        <_>7 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 15 3 -1</_>
        <_>21 2 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 4 8 -1</_>
        <_>3 4 2 4 2</_>
        <_>5 8 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 6 4 4 -1</_>
        <_>34 6 2 2 2</_>
        <_>36 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 5 6 -1</_>
        <_>16 3 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 24 10 -1</_>
        <_>15 5 24 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 9 2 -1</_>
        <_>24 6 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 8 4 2 -1</_>
        <_>29 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 4 8 1 -1</_>
        <_>35 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 2 1 -1</_>
        <_>10 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 24 4 -1</_>
        <_>14 0 12 2 2</_>
        <_>26 2 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 2 2 -1</_>
        <_>16 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 10 6 -1</_>
        <_>28 1 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 7 4 3 -1</_>
        <_>31 7 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 2 4 -1</_>
        <_>17 3 1 2 2</_>
        <_>18 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 18 6 -1</_>
        <_>31 6 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 1 2 -1</_>
        <_>8 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 4 3 -1</_>
        <_>6 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 1 10 -1</_>
        <_>0 6 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 11 8 1 -1</_>
        <_>30 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 9 -1</_>
        <_>2 1 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 14 8 -1</_>
        <_>6 8 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 13 4 -1</_>
        <_>5 7 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 2 2 -1</_>
        <_>18 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 19 2 -1</_>
        <_>3 1 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 14 2 -1</_>
        <_>17 5 7 1 2</_>
        <_>24 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 7 1 2 -1</_>
        <_>37 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 1 4 -1</_>
        <_>22 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 7 5 2 -1</_>
        <_>34 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 8 2 -1</_>
        <_>10 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 6 2 -1</_>
        <_>26 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 1 8 10 -1</_>
        <_>35 1 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 1 11 3 -1</_>
        <_>20 2 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 22 1 -1</_>
        <_>25 11 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 4 8 8 -1</_>
        <_>31 8 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 2 4 -1</_>
        <_>19 1 1 2 2</_>
        <_>20 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 2 2 -1</_>
        <_>5 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 1 10 -1</_>
        <_>19 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 2 2 -1</_>
        <_>31 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 4 2 -1</_>
        <_>32 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 5 10 2 -1</_>
        <_>26 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 5 6 4 -1</_>
        <_>32 5 3 2 2</_>
        <_>35 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 28 4 -1</_>
        <_>10 1 14 2 2</_>
        <_>24 3 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 8 7 -1</_>
        <_>17 1 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 12 1 -1</_>
        <_>20 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 1 -1</_>
        <_>7 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 4 -1</_>
        <_>22 1 1 2 2</_>
        <_>23 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 4 1 -1</_>
        <_>23 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 2 2 -1</_>
        <_>17 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 24 10 -1</_>
        <_>26 0 12 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 20 6 -1</_>
        <_>15 6 10 3 2</_>
        <_>25 9 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 6 1 -1</_>
        <_>8 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 11 -1</_>
        <_>39 0 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 30 5 -1</_>
        <_>15 6 15 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 6 2 -1</_>
        <_>20 10 3 1 2</_>
        <_>23 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 10 11 -1</_>
        <_>5 0 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 8 5 -1</_>
        <_>16 2 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 4 3 -1</_>
        <_>23 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 33 12 -1</_>
        <_>0 6 33 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 1 -1</_>
        <_>12 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 7 6 -1</_>
        <_>4 5 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 18 2 -1</_>
        <_>7 4 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 22 8 -1</_>
        <_>9 4 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 1 9 -1</_>
        <_>14 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 1 4 -1</_>
        <_>13 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 2 4 -1</_>
        <_>11 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 12 9 -1</_>
        <_>5 4 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 4 5 -1</_>
        <_>2 2 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 3 10 -1</_>
        <_>4 6 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 11 4 1 -1</_>
        <_>38 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 7 -1</_>
        <_>2 4 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 11 -1</_>
        <_>11 1 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 14 1 -1</_>
        <_>11 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 8 -1</_>
        <_>14 2 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 6 10 -1</_>
        <_>8 1 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 12 1 -1</_>
        <_>9 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 14 4 -1</_>
        <_>1 5 7 2 2</_>
        <_>8 7 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 2 4 -1</_>
        <_>11 9 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 8 1 -1</_>
        <_>21 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 32 1 -1</_>
        <_>19 0 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 2 2 -1</_>
        <_>15 7 1 1 2</_>
        <_>16 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 0 12 2 -1</_>
        <_>27 0 6 1 2</_>
        <_>33 1 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 6 2 -1</_>
        <_>4 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 11 4 -1</_>
        <_>0 2 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 12 3 -1</_>
        <_>12 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 21 1 -1</_>
        <_>25 2 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 5 2 -1</_>
        <_>17 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 6 6 4 -1</_>
        <_>33 6 3 2 2</_>
        <_>36 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 36 4 -1</_>
        <_>12 5 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 10 2 -1</_>
        <_>0 7 5 1 2</_>
        <_>5 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 4 2 4 -1</_>
        <_>30 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 18 6 -1</_>
        <_>30 5 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 11 12 1 -1</_>
        <_>31 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 6 1 -1</_>
        <_>20 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 8 2 -1</_>
        <_>17 7 4 1 2</_>
        <_>21 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 18 2 -1</_>
        <_>5 10 9 1 2</_>
        <_>14 11 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 39 4 -1</_>
        <_>14 6 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 24 2 -1</_>
        <_>17 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 26 6 -1</_>
        <_>1 0 13 3 2</_>
        <_>14 3 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 8 2 -1</_>
        <_>18 6 4 1 2</_>
        <_>22 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 12 8 -1</_>
        <_>15 8 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 35 10 -1</_>
        <_>1 5 35 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 9 2 -1</_>
        <_>22 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 6 2 -1</_>
        <_>18 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 9 5 -1</_>
        <_>17 3 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 2 1 -1</_>
        <_>17 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 5 2 4 -1</_>
        <_>35 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 2 2 -1</_>
        <_>3 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 4 6 -1</_>
        <_>16 2 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 0 4 5 -1</_>
        <_>38 0 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 4 4 4 -1</_>
        <_>36 4 2 2 2</_>
        <_>38 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 2 -1</_>
        <_>0 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 2 2 -1</_>
        <_>8 2 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 11 -1</_>
        <_>5 0 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 4 1 -1</_>
        <_>11 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 2 -1</_>
        <_>15 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 16 2 -1</_>
        <_>12 5 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 1 4 -1</_>
        <_>0 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 22 3 -1</_>
        <_>13 6 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 12 -1</_>
        <_>38 6 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 4 2 4 -1</_>
        <_>37 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 3 2 -1</_>
        <_>12 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 27 1 -1</_>
        <_>9 6 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 10 4 -1</_>
        <_>8 6 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 6 2 -1</_>
        <_>22 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 2 2 -1</_>
        <_>7 8 1 1 2</_>
        <_>8 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 6 6 -1</_>
        <_>31 5 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 18 2 -1</_>
        <_>30 2 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 20 1 -1</_>
        <_>19 9 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 5 4 -1</_>
        <_>24 9 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 3 3 9 -1</_>
        <_>37 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 6 1 -1</_>
        <_>6 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 27 5 -1</_>
        <_>10 0 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 6 6 6 -1</_>
        <_>31 6 3 3 2</_>
        <_>34 9 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 9 4 -1</_>
        <_>5 8 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 5 3 -1</_>
        <_>0 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 2 8 -1</_>
        <_>13 5 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 16 2 -1</_>
        <_>12 8 8 1 2</_>
        <_>20 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 10 2 -1</_>
        <_>4 9 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 6 3 2 -1</_>
        <_>31 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 6 2 2 -1</_>
        <_>37 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 3 5 6 -1</_>
        <_>34 5 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 6 2 2 -1</_>
        <_>38 6 1 1 2</_>
        <_>39 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 6 -1</_>
        <_>16 4 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 12 7 -1</_>
        <_>17 3 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 2 2 10 -1</_>
        <_>38 7 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 26 1 -1</_>
        <_>22 6 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 10 3 -1</_>
        <_>26 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 2 4 -1</_>
        <_>26 7 1 2 2</_>
        <_>27 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 1 2 -1</_>
        <_>21 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 28 4 -1</_>
        <_>10 4 14 2 2</_>
        <_>24 6 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 5 5 2 -1</_>
        <_>29 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 28 2 -1</_>
        <_>10 6 28 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 3 1 -1</_>
        <_>6 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 36 6 -1</_>
        <_>14 4 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 20 4 -1</_>
        <_>16 3 10 2 2</_>
        <_>26 5 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 2 -1</_>
        <_>23 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 5 1 2 -1</_>
        <_>34 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 8 -1</_>
        <_>0 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 6 -1</_>
        <_>0 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 15 4 -1</_>
        <_>8 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 8 5 -1</_>
        <_>12 2 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 2 1 -1</_>
        <_>1 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 17 6 -1</_>
        <_>1 3 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 5 2 6 -1</_>
        <_>26 5 1 3 2</_>
        <_>27 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 2 3 -1</_>
        <_>1 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 14 7 -1</_>
        <_>8 3 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 4 9 -1</_>
        <_>6 3 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 8 1 -1</_>
        <_>7 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 15 1 -1</_>
        <_>5 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 3 2 -1</_>
        <_>26 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 8 1 -1</_>
        <_>8 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 14 2 -1</_>
        <_>8 3 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 2 5 -1</_>
        <_>24 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 2 8 -1</_>
        <_>1 2 1 4 2</_>
        <_>2 6 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 12 3 -1</_>
        <_>10 9 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 4 1 -1</_>
        <_>9 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 4 2 -1</_>
        <_>5 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 26 1 -1</_>
        <_>13 1 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 12 6 -1</_>
        <_>16 2 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 4 2 -1</_>
        <_>18 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 2 1 10 -1</_>
        <_>35 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 4 2 -1</_>
        <_>15 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 3 6 6 -1</_>
        <_>37 3 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 16 1 -1</_>
        <_>20 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 5 8 4 -1</_>
        <_>31 5 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 2 1 -1</_>
        <_>17 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 2 1 -1</_>
        <_>25 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 18 8 -1</_>
        <_>1 3 9 4 2</_>
        <_>10 7 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 10 11 -1</_>
        <_>7 1 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 1 2 -1</_>
        <_>11 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 16 2 -1</_>
        <_>4 4 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 26 2 -1</_>
        <_>1 5 13 1 2</_>
        <_>14 6 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 2 8 -1</_>
        <_>1 3 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 8 3 -1</_>
        <_>20 0 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 1 4 -1</_>
        <_>0 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 25 4 -1</_>
        <_>3 8 25 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 6 2 -1</_>
        <_>15 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 1 -1</_>
        <_>2 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 2 2 -1</_>
        <_>4 6 1 1 2</_>
        <_>5 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 2 2 -1</_>
        <_>5 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 4 7 -1</_>
        <_>32 5 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 4 2 -1</_>
        <_>10 3 2 1 2</_>
        <_>12 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 28 6 -1</_>
        <_>2 6 28 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 4 4 -1</_>
        <_>3 6 2 2 2</_>
        <_>5 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 6 2 -1</_>
        <_>6 7 3 1 2</_>
        <_>9 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 10 5 -1</_>
        <_>9 5 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 11 6 1 -1</_>
        <_>36 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 8 10 1 -1</_>
        <_>34 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 14 9 -1</_>
        <_>33 3 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 6 5 -1</_>
        <_>32 6 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 2 2 -1</_>
        <_>17 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 2 6 6 -1</_>
        <_>33 2 3 3 2</_>
        <_>36 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 0 2 2 -1</_>
        <_>38 0 1 1 2</_>
        <_>39 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 6 2 -1</_>
        <_>12 7 3 1 2</_>
        <_>15 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 14 2 -1</_>
        <_>10 3 7 1 2</_>
        <_>17 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 11 8 -1</_>
        <_>16 7 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 11 4 -1</_>
        <_>15 8 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 2 2 -1</_>
        <_>23 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 18 4 -1</_>
        <_>17 5 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 9 7 -1</_>
        <_>10 2 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 24 1 -1</_>
        <_>12 11 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 1 2 -1</_>
        <_>16 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 2 2 -1</_>
        <_>1 5 1 1 2</_>
        <_>2 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 4 -1</_>
        <_>22 8 1 2 2</_>
        <_>23 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 4 6 -1</_>
        <_>0 5 2 3 2</_>
        <_>2 8 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 5 8 2 -1</_>
        <_>26 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 6 2 -1</_>
        <_>19 5 3 1 2</_>
        <_>22 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 22 2 -1</_>
        <_>16 8 11 1 2</_>
        <_>27 9 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 1 -1</_>
        <_>1 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 31 12 -1</_>
        <_>1 6 31 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 40 10 -1</_>
        <_>0 5 40 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 4 2 -1</_>
        <_>19 10 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 30 8 -1</_>
        <_>2 0 15 4 2</_>
        <_>17 4 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 7 2 3 -1</_>
        <_>37 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 2 2 -1</_>
        <_>4 5 1 1 2</_>
        <_>5 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 8 3 -1</_>
        <_>30 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 1 2 7 -1</_>
        <_>32 1 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 4 2 -1</_>
        <_>6 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 25 12 -1</_>
        <_>4 4 25 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 2 1 9 -1</_>
        <_>31 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 7 2 2 -1</_>
        <_>27 7 1 1 2</_>
        <_>28 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 3 1 -1</_>
        <_>2 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 9 6 -1</_>
        <_>7 2 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 14 4 -1</_>
        <_>7 0 7 2 2</_>
        <_>14 2 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 16 1 -1</_>
        <_>11 5 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 4 1 -1</_>
        <_>10 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 3 2 -1</_>
        <_>33 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 16 6 -1</_>
        <_>24 6 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 2 2 6 -1</_>
        <_>29 2 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 4 1 2 -1</_>
        <_>32 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 1 3 1 -1</_>
        <_>38 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 4 9 4 -1</_>
        <_>33 4 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 16 2 -1</_>
        <_>12 2 8 1 2</_>
        <_>20 3 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 1 -1</_>
        <_>8 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 8 2 -1</_>
        <_>8 7 4 1 2</_>
        <_>12 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 8 3 4 -1</_>
        <_>29 10 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 18 1 -1</_>
        <_>25 11 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 12 1 -1</_>
        <_>7 0 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 2 1 -1</_>
        <_>10 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 3 2 -1</_>
        <_>24 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 28 7 -1</_>
        <_>26 3 14 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 12 2 -1</_>
        <_>8 5 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 21 2 -1</_>
        <_>9 4 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 1 2 -1</_>
        <_>22 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 5 4 2 -1</_>
        <_>29 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 4 10 2 -1</_>
        <_>28 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 6 2 2 -1</_>
        <_>36 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 0 6 12 -1</_>
        <_>34 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 2 3 -1</_>
        <_>5 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 8 2 -1</_>
        <_>6 6 4 1 2</_>
        <_>10 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 5 4 -1</_>
        <_>8 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 2 1 -1</_>
        <_>6 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 1 3 -1</_>
        <_>6 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 9 3 -1</_>
        <_>5 8 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 12 12 -1</_>
        <_>26 0 6 6 2</_>
        <_>32 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 1 2 -1</_>
        <_>13 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 8 2 -1</_>
        <_>11 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 10 8 2 -1</_>
        <_>23 10 4 1 2</_>
        <_>27 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 8 1 2 -1</_>
        <_>28 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 12 1 -1</_>
        <_>28 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 12 4 -1</_>
        <_>19 1 6 2 2</_>
        <_>25 3 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 1 4 4 -1</_>
        <_>24 1 2 2 2</_>
        <_>26 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 2 2 -1</_>
        <_>0 10 1 1 2</_>
        <_>1 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 7 4 5 -1</_>
        <_>31 7 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 8 6 2 -1</_>
        <_>30 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 29 4 -1</_>
        <_>0 6 29 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 26 2 -1</_>
        <_>25 0 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 12 7 -1</_>
        <_>21 0 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 14 2 -1</_>
        <_>12 3 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 5 2 -1</_>
        <_>9 8 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 18 2 -1</_>
        <_>13 7 9 1 2</_>
        <_>22 8 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 6 8 -1</_>
        <_>10 3 3 4 2</_>
        <_>13 7 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 12 2 -1</_>
        <_>15 1 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 27 1 -1</_>
        <_>18 3 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 18 10 -1</_>
        <_>8 1 9 5 2</_>
        <_>17 6 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 24 6 -1</_>
        <_>7 2 12 3 2</_>
        <_>19 5 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 8 3 -1</_>
        <_>28 4 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 0 8 4 -1</_>
        <_>32 2 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 1 2 -1</_>
        <_>15 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 4 1 -1</_>
        <_>11 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 8 6 -1</_>
        <_>7 5 4 3 2</_>
        <_>11 8 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 11 6 -1</_>
        <_>0 9 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 6 1 -1</_>
        <_>36 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 7 4 -1</_>
        <_>20 2 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 13 2 -1</_>
        <_>7 6 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 14 8 -1</_>
        <_>0 1 7 4 2</_>
        <_>7 5 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 4 2 -1</_>
        <_>7 1 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 6 8 -1</_>
        <_>8 3 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 6 -1</_>
        <_>10 5 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 16 4 -1</_>
        <_>1 4 8 2 2</_>
        <_>9 6 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 4 10 -1</_>
        <_>11 2 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 24 4 -1</_>
        <_>7 1 12 2 2</_>
        <_>19 3 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
