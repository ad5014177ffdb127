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
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode></featureParams>
  <stageNum>17</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.58227217</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.0536726564</internalNodes>
          <leafValues>-0.930350006 0.465771675</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.0293650534</internalNodes>
          <leafValues>-0.440088958 0.550686121</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0573570952</internalNodes>
          <leafValues>0.51081723 -0.377306879</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.225365192</internalNodes>
          <leafValues>-0.994275749 0.166463703</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.32858872</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 4 -0.00996241719</internalNodes>
          <leafValues>0.449754536 -0.447723091</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.646248937</internalNodes>
          <leafValues>-0.774877429 0.222101167</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0268129315</internalNodes>
          <leafValues>-0.353662372 0.459770769</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.369461775</internalNodes>
          <leafValues>0.128096879 -0.817849874</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0795294344</internalNodes>
          <leafValues>-0.946628392 0.0895972624</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.000911949901</internalNodes>
          <leafValues>0.310761273 -0.317615926</leafValues></_>
        <_>
          <internalNodes>0 -1 10 0.0102222934</internalNodes>
          <leafValues>-0.163922995 0.669508219</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.00422280375</internalNodes>
          <leafValues>0.35436067 -0.244018033</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.00888565462</internalNodes>
          <leafValues>-0.149107903 0.527097523</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.292981207</internalNodes>
          <leafValues>-0.953257382 0.0904650092</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.00533211417</internalNodes>
          <leafValues>0.480786771 -0.186169967</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.0151571808</internalNodes>
          <leafValues>-0.233088255 0.474210501</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.28498435</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 16 0.0632264838</internalNodes>
          <leafValues>-0.308025092 0.49016118</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.167009443</internalNodes>
          <leafValues>0.129067257 -0.815489352</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.298149526</internalNodes>
          <leafValues>-0.573859274 0.142508835</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00489159394</internalNodes>
          <leafValues>0.405347168 -0.23486881</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.00646574702</internalNodes>
          <leafValues>-0.24645482 0.45334956</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.0423368625</internalNodes>
          <leafValues>-0.103545077 0.70273608</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0415044427</internalNodes>
          <leafValues>0.35618645 -0.275527477</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0102691147</internalNodes>
          <leafValues>0.487840921 -0.1719217</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.506500006</internalNodes>
          <leafValues>-0.924400747 0.0884114802</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.00519483117</internalNodes>
          <leafValues>0.292456537 -0.266920745</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.000858828484</internalNodes>
          <leafValues>-0.167757541 0.423332483</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.00685419329</internalNodes>
          <leafValues>0.427922279 -0.128300369</leafValues></_>
        <_>
          <internalNodes>0 -1 28 0.00809394009</internalNodes>
          <leafValues>-0.13245225 0.422991782</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.0307802428</internalNodes>
          <leafValues>-0.202349335 0.385227144</leafValues></_>
        <_>
          <internalNodes>0 -1 30 0.0174671803</internalNodes>
          <leafValues>0.0944511816 -0.669326186</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00155825622</internalNodes>
          <leafValues>0.283225894 -0.225431934</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0312073715</internalNodes>
          <leafValues>0.369630307 -0.173916563</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0516663119</internalNodes>
          <leafValues>-0.797786057 0.0697740316</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.00208998378</internalNodes>
          <leafValues>0.304696649 -0.189296976</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.0231147818</internalNodes>
          <leafValues>0.316043824 -0.181124717</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.16258633</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 36 0.0153419692</internalNodes>
          <leafValues>-0.272170544 0.468591392</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.000614220509</internalNodes>
          <leafValues>0.358407825 -0.2373247</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00401770137</internalNodes>
          <leafValues>0.446125269 -0.199624255</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.00204893108</internalNodes>
          <leafValues>0.275384277 -0.287611365</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.292413354</internalNodes>
          <leafValues>-0.948299825 0.0803025141</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.00802256353</internalNodes>
          <leafValues>-0.249751821 0.375116676</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.109290786</internalNodes>
          <leafValues>-0.848613858 0.0783168301</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00569585245</internalNodes>
          <leafValues>0.48201257 -0.14809832</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00679863803</internalNodes>
          <leafValues>0.26839602 -0.19997327</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.294044197</internalNodes>
          <leafValues>0.0898374021 -0.619324923</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.546894908</internalNodes>
          <leafValues>-0.704245448 0.0664822832</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.490932554</internalNodes>
          <leafValues>-0.585853994 0.0837458074</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0123483324</internalNodes>
          <leafValues>-0.837373674 0.0678719357</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.240221053</internalNodes>
          <leafValues>0.0488095917 -0.844457686</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0547251552</internalNodes>
          <leafValues>0.489595115 -0.116688892</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00728347898</internalNodes>
          <leafValues>0.364455909 -0.153170764</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.016700983</internalNodes>
          <leafValues>0.323653251 -0.14042981</leafValues></_>
        <_>
          <internalNodes>0 -1 51 0.0248127803</internalNodes>
          <leafValues>-0.0935391858 0.517181695</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.319574058</internalNodes>
          <leafValues>-0.339393139 0.151607886</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00389214256</internalNodes>
          <leafValues>0.0857806578 -0.546474397</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.00369914435</internalNodes>
          <leafValues>-0.144526526 0.321498513</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.00490894262</internalNodes>
          <leafValues>0.345240653 -0.134643227</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.37079918</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.0967313275</internalNodes>
          <leafValues>-0.244014785 0.44274506</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.0384769849</internalNodes>
          <leafValues>-0.803733885 0.101088949</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.0415556729</internalNodes>
          <leafValues>-0.139336035 0.596442878</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.179068089</internalNodes>
          <leafValues>0.354834974 -0.152327195</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.00223361002</internalNodes>
          <leafValues>0.366874456 -0.170214549</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0033579967</internalNodes>
          <leafValues>0.41045934 -0.130334884</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.00262346887</internalNodes>
          <leafValues>0.293869525 -0.180526271</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.0109345019</internalNodes>
          <leafValues>0.390175462 -0.127883583</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.0733286217</internalNodes>
          <leafValues>-0.761936009 0.0677194595</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.0229268447</internalNodes>
          <leafValues>-0.184183151 0.272243321</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.010885546</internalNodes>
          <leafValues>-0.0854654387 0.549054444</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.00121174706</internalNodes>
          <leafValues>0.273253888 -0.186276466</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.0202710442</internalNodes>
          <leafValues>-0.0872375444 0.555783629</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.00292025879</internalNodes>
          <leafValues>0.292541474 -0.166605368</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.0316087753</internalNodes>
          <leafValues>-0.319075048 0.144208372</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0034232114</internalNodes>
          <leafValues>0.192638025 -0.225181267</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.0111297425</internalNodes>
          <leafValues>0.575751424 -0.0835837498</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.00301777013</internalNodes>
          <leafValues>-0.0905841738 0.435671985</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00646218657</internalNodes>
          <leafValues>0.356643438 -0.106887773</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.00814899243</internalNodes>
          <leafValues>-0.401778191 0.0984123424</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.00589809101</internalNodes>
          <leafValues>-0.139535517 0.288954616</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.0266976841</internalNodes>
          <leafValues>-0.95795238 0.0410720147</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.0049573388</internalNodes>
          <leafValues>0.350727916 -0.116141759</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.0089478232</internalNodes>
          <leafValues>0.197581455 -0.223801255</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.0405844525</internalNodes>
          <leafValues>-0.0834578499 0.544804156</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.000604464265</internalNodes>
          <leafValues>0.260594279 -0.139998615</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.0682924688</internalNodes>
          <leafValues>0.359294593 -0.111125328</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.00178400648</internalNodes>
          <leafValues>0.22455515 -0.183061391</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.363113642</internalNodes>
          <leafValues>-0.297983438 0.140748724</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.000812822662</internalNodes>
          <leafValues>0.0877004862 -0.459818393</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.00403343514</internalNodes>
          <leafValues>0.06479121 -0.558561623</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0152309081</internalNodes>
          <leafValues>-0.0962863639 0.37071079</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.0666610226</internalNodes>
          <leafValues>-0.0492542349 0.665550113</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.0493940078</internalNodes>
          <leafValues>-0.0894493461 0.380402774</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.21697032</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 90 0.0181136336</internalNodes>
          <leafValues>-0.263352841 0.305764407</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.00971416943</internalNodes>
          <leafValues>0.194249645 -0.275577486</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.000236187479</internalNodes>
          <leafValues>0.298965901 -0.174783602</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0122311972</internalNodes>
          <leafValues>-0.818493843 0.0612057857</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.00123533444</internalNodes>
          <leafValues>-0.12172056 0.424162149</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0193429589</internalNodes>
          <leafValues>0.614690781 -0.0775029138</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00234812964</internalNodes>
          <leafValues>-0.107592613 0.36100322</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.00144687563</internalNodes>
          <leafValues>-0.154048294 0.24760443</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.016603075</internalNodes>
          <leafValues>0.358243823 -0.123954788</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.0103177689</internalNodes>
          <leafValues>-0.679319203 0.0610123165</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0144949425</internalNodes>
          <leafValues>0.239943534 -0.1679423</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0169084147</internalNodes>
          <leafValues>-0.32634148 0.119645402</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00285313232</internalNodes>
          <leafValues>-0.0741268545 0.558609724</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00166004873</internalNodes>
          <leafValues>0.180225968 -0.215140164</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0190031715</internalNodes>
          <leafValues>0.450469732 -0.0903659239</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.00263119489</internalNodes>
          <leafValues>-0.161432102 0.255557507</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.000719541917</internalNodes>
          <leafValues>0.276420474 -0.145251542</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.0010761217</internalNodes>
          <leafValues>-0.137011871 0.270178765</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.000808866112</internalNodes>
          <leafValues>0.332252622 -0.124925993</leafValues></_>
        <_>
          <internalNodes>0 -1 109 0.000184795252</internalNodes>
          <leafValues>0.0844961256 -0.403225452</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.00125236763</internalNodes>
          <leafValues>0.235345498 -0.147843808</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.000618058373</internalNodes>
          <leafValues>0.24953565 -0.137003228</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.123031318</internalNodes>
          <leafValues>-0.112162776 0.28799966</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0444307402</internalNodes>
          <leafValues>-0.0732004344 0.531569839</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00214545592</internalNodes>
          <leafValues>0.302240103 -0.125035897</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.17112501</internalNodes>
          <leafValues>0.628816128 -0.0615865849</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.000379277451</internalNodes>
          <leafValues>0.21358034 -0.15869686</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.20571962</internalNodes>
          <leafValues>0.0389945805 -0.856639266</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.00686535286</internalNodes>
          <leafValues>-0.1093226 0.360319793</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00432040449</internalNodes>
          <leafValues>0.267234892 -0.140261441</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.0530368239</internalNodes>
          <leafValues>-0.0653700829 0.520607471</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.0505252294</internalNodes>
          <leafValues>-0.470478207 0.0759105235</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.000262937159</internalNodes>
          <leafValues>0.254262686 -0.135648265</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0538687296</internalNodes>
          <leafValues>0.0776099488 -0.447679698</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.34766975</internalNodes>
          <leafValues>-0.396933377 0.104929887</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.000178917428</internalNodes>
          <leafValues>-0.354040504 0.0871264488</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.000258000713</internalNodes>
          <leafValues>0.251054674 -0.116667435</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>40</maxWeakCount>
      <stageThreshold>-1.08156455</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 126 0.0244595259</internalNodes>
          <leafValues>-0.255072087 0.295390815</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.105715707</internalNodes>
          <leafValues>0.277755469 -0.178727806</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.0127549488</internalNodes>
          <leafValues>-0.0694878176 0.622969449</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.0368152969</internalNodes>
          <leafValues>-0.57819438 0.0841429681</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.00603506528</internalNodes>
          <leafValues>-0.148569733 0.307321906</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.2387155</internalNodes>
          <leafValues>-0.859273255 0.0512578413</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.00796472654</internalNodes>
          <leafValues>0.387413859 -0.101986423</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00291620125</internalNodes>
          <leafValues>-0.17823264 0.248081952</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.00785050914</internalNodes>
          <leafValues>-0.178663805 0.205985233</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0388470814</internalNodes>
          <leafValues>-0.0962262973 0.431829721</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.128844023</internalNodes>
          <leafValues>-0.499473542 0.0885963291</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.0281859953</internalNodes>
          <leafValues>0.0705915317 -0.473085701</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.0180005245</internalNodes>
          <leafValues>-0.0684725344 0.631583154</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.375018299</internalNodes>
          <leafValues>-0.449635565 0.0890240446</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.0374373719</internalNodes>
          <leafValues>-0.0657810569 0.598766863</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.128053963</internalNodes>
          <leafValues>0.066076152 -0.607283831</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.0962447077</internalNodes>
          <leafValues>0.0390381962 -0.736558676</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.0325368419</internalNodes>
          <leafValues>-0.0696634948 0.518907309</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0731656253</internalNodes>
          <leafValues>-0.270299405 0.126705796</leafValues></_>
        <_>
          <internalNodes>0 -1 145 0.00671094563</internalNodes>
          <leafValues>-0.121375017 0.25740853</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0114764087</internalNodes>
          <leafValues>0.373418063 -0.0739900917</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.00412715413</internalNodes>
          <leafValues>-0.115965419 0.270379215</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.0506856181</internalNodes>
          <leafValues>0.525415659 -0.0622159503</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.0231333748</internalNodes>
          <leafValues>0.0764375255 -0.437059164</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.0326341242</internalNodes>
          <leafValues>0.0344917253 -0.73080647</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.0156364199</internalNodes>
          <leafValues>-0.143758029 0.186510473</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.000489549537</internalNodes>
          <leafValues>0.0697460994 -0.395320535</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.00941739045</internalNodes>
          <leafValues>0.253121972 -0.116067685</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00030772094</internalNodes>
          <leafValues>0.190257102 -0.151697412</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00502550788</internalNodes>
          <leafValues>-0.0816068575 0.330426127</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.0104977284</internalNodes>
          <leafValues>0.374678195 -0.086923182</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.0270370543</internalNodes>
          <leafValues>0.506964386 -0.0573206991</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00512792077</internalNodes>
          <leafValues>0.0331676379 -0.981498718</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.00121453323</internalNodes>
          <leafValues>0.1417339 -0.175095871</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.0041491827</internalNodes>
          <leafValues>0.287046969 -0.0904166624</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0130508654</internalNodes>
          <leafValues>-0.743686438 0.0409615301</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.00669168495</internalNodes>
          <leafValues>0.238206819 -0.115056157</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.0496925302</internalNodes>
          <leafValues>0.265569896 -0.115057774</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00497935992</internalNodes>
          <leafValues>-0.0861187801 0.320482045</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0090459194</internalNodes>
          <leafValues>-0.0369423851 0.642377973</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.12725782</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 166 0.00855244696</internalNodes>
          <leafValues>-0.323626131 0.194420025</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.272434503</internalNodes>
          <leafValues>0.0511911735 -0.730809033</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.000338897167</internalNodes>
          <leafValues>-0.271010846 0.128555015</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.134950235</internalNodes>
          <leafValues>0.0773508176 -0.50935185</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0111054443</internalNodes>
          <leafValues>0.303030103 -0.111329891</leafValues></_>
        <_>
          <internalNodes>0 -1 171 0.00949697383</internalNodes>
          <leafValues>-0.166994482 0.202042431</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00787017867</internalNodes>
          <leafValues>0.0653424114 -0.485347182</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.000659012119</internalNodes>
          <leafValues>-0.121886916 0.256969929</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.106983125</internalNodes>
          <leafValues>-0.0682917014 0.424940467</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.13574326</internalNodes>
          <leafValues>-0.794906914 0.0428335182</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00273130741</internalNodes>
          <leafValues>0.215885729 -0.145933881</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.0238956455</internalNodes>
          <leafValues>-0.0580401346 0.497012764</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0020735336</internalNodes>
          <leafValues>0.267250657 -0.112630643</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.108803615</internalNodes>
          <leafValues>-0.165980756 0.169546515</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.0140718007</internalNodes>
          <leafValues>-0.0816473737 0.420645416</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0102915671</internalNodes>
          <leafValues>0.0790800676 -0.416012228</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.00350107811</internalNodes>
          <leafValues>0.188521057 -0.144091919</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0139281135</internalNodes>
          <leafValues>-0.0680029169 0.409184813</leafValues></_>
        <_>
          <internalNodes>0 -1 184 0.0135616884</internalNodes>
          <leafValues>-0.0725432187 0.352610737</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.130464256</internalNodes>
          <leafValues>-0.210940272 0.145864502</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.008258068</internalNodes>
          <leafValues>-0.293796629 0.0963374823</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0267911181</internalNodes>
          <leafValues>0.0393043943 -0.72267276</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00246966211</internalNodes>
          <leafValues>0.299028963 -0.0963892639</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0150373001</internalNodes>
          <leafValues>-0.0665262043 0.423063606</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.0480860397</internalNodes>
          <leafValues>0.0969333351 -0.359907746</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00166072056</internalNodes>
          <leafValues>0.218921006 -0.139984474</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.0270205867</internalNodes>
          <leafValues>-0.0695577711 0.39381209</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.0129104052</internalNodes>
          <leafValues>-0.170014232 0.174077913</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.000931621995</internalNodes>
          <leafValues>0.0807991847 -0.384274751</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.0274789371</internalNodes>
          <leafValues>-0.364274919 0.066504918</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.00721909944</internalNodes>
          <leafValues>-0.0589478165 0.459717929</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.000395581039</internalNodes>
          <leafValues>-0.125608131 0.203014642</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00023911387</internalNodes>
          <leafValues>0.258442968 -0.122983314</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00128381839</internalNodes>
          <leafValues>0.0801382512 -0.299174279</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.0264643878</internalNodes>
          <leafValues>0.413116395 -0.0590951554</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.00356934499</internalNodes>
          <leafValues>-0.340329379 0.0794718042</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.000983592472</internalNodes>
          <leafValues>0.188160002 -0.129218608</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.0267535243</internalNodes>
          <leafValues>0.444087446 -0.058305718</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.000663603307</internalNodes>
          <leafValues>0.185900375 -0.140650287</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.0019328437</internalNodes>
          <leafValues>-0.111473553 0.270461261</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.010781182</internalNodes>
          <leafValues>0.24220182 -0.0972330943</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.000796515495</internalNodes>
          <leafValues>0.0806057975 -0.292690486</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.492248774</internalNodes>
          <leafValues>-0.444428593 0.0547269173</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.000856012921</internalNodes>
          <leafValues>-0.345495701 0.071619831</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.0270523466</internalNodes>
          <leafValues>0.224060655 -0.104905985</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.00192861725</internalNodes>
          <leafValues>0.0428650081 -0.546382666</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00093685952</internalNodes>
          <leafValues>0.162927955 -0.14368175</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.18171692</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 213 -0.00867838226</internalNodes>
          <leafValues>0.235579729 -0.227450684</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.00331494492</internalNodes>
          <leafValues>0.0859001279 -0.460226953</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.00260669668</internalNodes>
          <leafValues>0.329724282 -0.112831764</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.0345246121</internalNodes>
          <leafValues>0.330833882 -0.0887201875</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0202317871</internalNodes>
          <leafValues>0.2232963 -0.146773636</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.0605372377</internalNodes>
          <leafValues>0.295141906 -0.106543154</leafValues></_>
        <_>
          <internalNodes>0 -1 219 0.0287477449</internalNodes>
          <leafValues>-0.0803853646 0.37648803</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.0043499181</internalNodes>
          <leafValues>0.234781355 -0.141452953</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.0476269349</internalNodes>
          <leafValues>-0.316533536 0.0932615846</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.00807622634</internalNodes>
          <leafValues>-0.109890535 0.305925161</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00163983391</internalNodes>
          <leafValues>0.198197871 -0.156454176</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00715863379</internalNodes>
          <leafValues>0.288899392 -0.110184744</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.00269113039</internalNodes>
          <leafValues>0.165926248 -0.18659316</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00577456038</internalNodes>
          <leafValues>-0.320817173 0.0824925974</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.000263355381</internalNodes>
          <leafValues>0.149917856 -0.17372568</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.0865544379</internalNodes>
          <leafValues>0.0355088226 -0.692348897</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.0745694488</internalNodes>
          <leafValues>-0.0486882925 0.645652235</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.000532909587</internalNodes>
          <leafValues>-0.0863176435 0.276775539</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0317652151</internalNodes>
          <leafValues>-0.162999153 0.146956608</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0996628702</internalNodes>
          <leafValues>0.0447581932 -0.60104543</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.11446251</internalNodes>
          <leafValues>0.0334851295 -0.725839317</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.000595378631</internalNodes>
          <leafValues>-0.384368926 0.0614510998</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.00621208828</internalNodes>
          <leafValues>-0.120452225 0.206424952</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.0030604694</internalNodes>
          <leafValues>0.0535039231 -0.449474603</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.475298405</internalNodes>
          <leafValues>-0.579895675 0.0391547605</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.234577715</internalNodes>
          <leafValues>0.808567464 -0.0391969085</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.0411398672</internalNodes>
          <leafValues>-0.042939499 0.498536825</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.000249591016</internalNodes>
          <leafValues>0.212172136 -0.111893736</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.000194539476</internalNodes>
          <leafValues>0.0614454672 -0.404450685</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0991701335</internalNodes>
          <leafValues>-0.0716527402 0.31370607</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.0215444695</internalNodes>
          <leafValues>-0.0467297807 0.482655585</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.00662437687</internalNodes>
          <leafValues>-0.0905185863 0.260129511</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.127377376</internalNodes>
          <leafValues>0.0272294134 -0.910966337</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.00584474672</internalNodes>
          <leafValues>0.237205014 -0.0982371792</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.142987311</internalNodes>
          <leafValues>-0.901293933 0.0241648704</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.0110615008</internalNodes>
          <leafValues>-0.0609692708 0.3856121</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.00182986609</internalNodes>
          <leafValues>0.0848887712 -0.261888474</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.0214054305</internalNodes>
          <leafValues>-0.0668030232 0.360954553</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.000858691754</internalNodes>
          <leafValues>0.0693286583 -0.339333028</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.00650250493</internalNodes>
          <leafValues>0.242746308 -0.0890818462</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.228712201</internalNodes>
          <leafValues>-0.755375743 0.0331697203</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00517207244</internalNodes>
          <leafValues>-0.457660913 0.0379480906</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.000423371937</internalNodes>
          <leafValues>0.19992888 -0.104561068</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00126033253</internalNodes>
          <leafValues>-0.102014378 0.195044205</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.182664484</internalNodes>
          <leafValues>0.0364751257 -0.580981493</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.000314185309</internalNodes>
          <leafValues>0.177462056 -0.108710662</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.0417869985</internalNodes>
          <leafValues>-0.054678347 0.351747632</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0132616609</internalNodes>
          <leafValues>-0.0682896078 0.301909477</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.0015165417</internalNodes>
          <leafValues>-0.0797701254 0.283402085</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00181639241</internalNodes>
          <leafValues>0.209545642 -0.108161733</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.019709643</internalNodes>
          <leafValues>-0.0614816882 0.346788287</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.0264769234</internalNodes>
          <leafValues>-0.132731572 0.18144387</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.00132679776</internalNodes>
          <leafValues>0.209873617 -0.126984611</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.00633098744</internalNodes>
          <leafValues>0.203482419 -0.117731743</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.000268595468</internalNodes>
          <leafValues>0.22818616 -0.0852433592</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.0009899016</internalNodes>
          <leafValues>-0.157251835 0.167430893</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.000337441888</internalNodes>
          <leafValues>-0.20868437 0.0922074392</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.08598423</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 269 0.019005442</internalNodes>
          <leafValues>-0.190046102 0.274311632</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.0297332294</internalNodes>
          <leafValues>0.41742447 -0.0956939012</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.000873388955</internalNodes>
          <leafValues>0.236016348 -0.172929108</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.0258745197</internalNodes>
          <leafValues>-0.140295878 0.2479489</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.0939883068</internalNodes>
          <leafValues>-0.257403851 0.120456643</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.0135024879</internalNodes>
          <leafValues>0.375191808 -0.0868155733</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.00546879089</internalNodes>
          <leafValues>-0.285513252 0.109436907</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.000408311957</internalNodes>
          <leafValues>0.168779805 -0.15424028</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.00984876882</internalNodes>
          <leafValues>0.328343004 -0.101727463</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.12418054</internalNodes>
          <leafValues>0.579736948 -0.045694612</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.2954503</internalNodes>
          <leafValues>-0.214622825 0.121008381</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.0230017658</internalNodes>
          <leafValues>-0.0610048436 0.463133395</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00092199957</internalNodes>
          <leafValues>0.188619241 -0.13622418</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.00798182003</internalNodes>
          <leafValues>-0.0966814384 0.288406014</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.000294565631</internalNodes>
          <leafValues>0.156934932 -0.151321009</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.001579548</internalNodes>
          <leafValues>0.246283159 -0.0916896164</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.0115921292</internalNodes>
          <leafValues>0.378512442 -0.0597065538</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.0181484297</internalNodes>
          <leafValues>-0.0658049658 0.351616561</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0139076225</internalNodes>
          <leafValues>-0.401317775 0.0615759827</leafValues></_>
        <_>
          <internalNodes>0 -1 288 7.23245757e-05</internalNodes>
          <leafValues>-0.180467561 0.142236173</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.00243714731</internalNodes>
          <leafValues>-0.123180479 0.184059501</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.380069017</internalNodes>
          <leafValues>-0.821350217 0.027425563</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.006943502</internalNodes>
          <leafValues>-0.0872473344 0.279914081</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.000558952917</internalNodes>
          <leafValues>0.0619639829 -0.392708987</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.00176545198</internalNodes>
          <leafValues>-0.339704275 0.0674877763</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.0121584442</internalNodes>
          <leafValues>0.0514945537 -0.436802894</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.0339053571</internalNodes>
          <leafValues>-0.0475240834 0.49592644</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.000129865453</internalNodes>
          <leafValues>-0.118973978 0.173735559</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.298716009</internalNodes>
          <leafValues>0.694341123 -0.0323780589</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.051857017</internalNodes>
          <leafValues>0.0768563673 -0.350049555</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00587826408</internalNodes>
          <leafValues>-0.0928192884 0.256312877</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.0191452354</internalNodes>
          <leafValues>0.0616741925 -0.31951803</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.00107781356</internalNodes>
          <leafValues>-0.131019831 0.185580164</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0448306575</internalNodes>
          <leafValues>-0.134037897 0.174256936</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.00604795013</internalNodes>
          <leafValues>-0.0879315287 0.228706956</leafValues></_>
        <_>
          <internalNodes>0 -1 303 0.012849546</internalNodes>
          <leafValues>0.0313163251 -0.640834212</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.0111175505</internalNodes>
          <leafValues>-0.0666547716 0.309522778</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.0129942428</internalNodes>
          <leafValues>0.030761065 -0.723099649</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.00120071252</internalNodes>
          <leafValues>-0.160590082 0.117932074</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.0975947529</internalNodes>
          <leafValues>-0.487113386 0.0377853513</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.0123176659</internalNodes>
          <leafValues>0.242813036 -0.0737508386</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.00121567375</internalNodes>
          <leafValues>0.0700469688 -0.285897583</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0652813986</internalNodes>
          <leafValues>0.565943539 -0.0342634209</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.00427133171</internalNodes>
          <leafValues>-0.0885918736 0.191693127</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.00183182966</internalNodes>
          <leafValues>0.194897488 -0.125764847</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.00572844176</internalNodes>
          <leafValues>-0.0899290964 0.227597117</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.063532114</internalNodes>
          <leafValues>-0.224412948 0.0871156976</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.295743287</internalNodes>
          <leafValues>0.0202745534 -0.854683995</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.190666229</internalNodes>
          <leafValues>0.0421688743 -0.391688913</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.445214272</internalNodes>
          <leafValues>-0.937157094 0.016738886</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.0163413659</internalNodes>
          <leafValues>0.218076482 -0.0865097716</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.0150118731</internalNodes>
          <leafValues>-0.0569653176 0.300569326</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.0088303443</internalNodes>
          <leafValues>-0.112114929 0.161850303</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.00221364293</internalNodes>
          <leafValues>0.0407529324 -0.421120495</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0142237283</internalNodes>
          <leafValues>-0.0303332154 0.625556946</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00245560776</internalNodes>
          <leafValues>-0.0583207123 0.300699025</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.000244186464</internalNodes>
          <leafValues>-0.115415417 0.142120868</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.00549343787</internalNodes>
          <leafValues>0.232150972 -0.07163883</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.000566290517</internalNodes>
          <leafValues>0.121729985 -0.183114618</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0400210619</internalNodes>
          <leafValues>0.154450402 -0.108073287</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0447937474</internalNodes>
          <leafValues>0.0448563583 -0.421578228</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.02611899</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 329 9.76047304e-05</internalNodes>
          <leafValues>-0.195910379 0.187444404</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0483959243</internalNodes>
          <leafValues>-0.361278862 0.0859733</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.00527025852</internalNodes>
          <leafValues>-0.480528057 0.0549070053</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.00464222673</internalNodes>
          <leafValues>-0.163065627 0.164615333</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0525386557</internalNodes>
          <leafValues>0.341036588 -0.0729221329</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.0354226753</internalNodes>
          <leafValues>0.217798963 -0.130278692</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.000310007425</internalNodes>
          <leafValues>-0.134501845 0.192593902</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.00182617642</internalNodes>
          <leafValues>0.0617213435 -0.407587767</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.00566122029</internalNodes>
          <leafValues>0.192573026 -0.11130511</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.00374249369</internalNodes>
          <leafValues>0.0783996135 -0.274965465</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.0228305794</internalNodes>
          <leafValues>-0.0516460463 0.537643909</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0.0400739014</internalNodes>
          <leafValues>-0.0615888536 0.358004868</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.00717451889</internalNodes>
          <leafValues>-0.10148482 0.224465907</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.0589704812</internalNodes>
          <leafValues>0.315513641 -0.0708556399</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.00125368871</internalNodes>
          <leafValues>0.0698262826 -0.308426708</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.0019819336</internalNodes>
          <leafValues>-0.281179398 0.0755544826</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.00649239961</internalNodes>
          <leafValues>-0.120026909 0.171830878</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.00381211564</internalNodes>
          <leafValues>-0.109603509 0.192869067</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.0994738042</internalNodes>
          <leafValues>-0.0432242043 0.4764736</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00163897441</internalNodes>
          <leafValues>0.185804412 -0.123097643</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0126628494</internalNodes>
          <leafValues>-0.840567946 0.0259926431</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0076196068</internalNodes>
          <leafValues>0.177128866 -0.116693228</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.000399021665</internalNodes>
          <leafValues>0.131477296 -0.148722947</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.000740340794</internalNodes>
          <leafValues>-0.0818995535 0.240529791</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00140509359</internalNodes>
          <leafValues>-0.367277473 0.0547882169</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.0111249546</internalNodes>
          <leafValues>-0.341588557 0.0608781055</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0320872962</internalNodes>
          <leafValues>-0.0456985161 0.447093606</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.000170201529</internalNodes>
          <leafValues>0.0671960786 -0.299928308</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.00815906469</internalNodes>
          <leafValues>0.221480697 -0.0886584446</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00873812474</internalNodes>
          <leafValues>-0.2410786 0.0811851323</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.119209483</internalNodes>
          <leafValues>-0.0650251806 0.343300581</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.000676651136</internalNodes>
          <leafValues>0.211904243 -0.0841680318</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.00197912031</internalNodes>
          <leafValues>-0.0942000523 0.220593974</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.234385431</internalNodes>
          <leafValues>0.661129057 -0.0256018415</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.0074424278</internalNodes>
          <leafValues>0.0354310386 -0.574640393</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.263240725</internalNodes>
          <leafValues>-0.148781002 0.136356741</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.00161964749</internalNodes>
          <leafValues>0.218740106 -0.0900639743</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.239740223</internalNodes>
          <leafValues>0.0332481675 -0.515448749</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00536546763</internalNodes>
          <leafValues>-0.116765909 0.187872097</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.000280169828</internalNodes>
          <leafValues>0.13320671 -0.161856934</leafValues></_>
        <_>
          <internalNodes>0 -1 369 5.93137884e-05</internalNodes>
          <leafValues>-0.125127494 0.13927941</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.0001199014</internalNodes>
          <leafValues>-0.184191361 0.0914568901</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.00838239118</internalNodes>
          <leafValues>-0.0734646618 0.232785687</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.193795666</internalNodes>
          <leafValues>0.017991256 -0.911208391</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.00590220839</internalNodes>
          <leafValues>-0.106694564 0.153435126</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.00620855577</internalNodes>
          <leafValues>0.313058227 -0.0718105361</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.00546625536</internalNodes>
          <leafValues>-0.275139481 0.0665861964</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.00360147422</internalNodes>
          <leafValues>-0.054758627 0.316011935</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.00493908208</internalNodes>
          <leafValues>0.0474654138 -0.456629753</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.00659746397</internalNodes>
          <leafValues>-0.0791523829 0.253935963</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.00136376801</internalNodes>
          <leafValues>-0.0893795416 0.224236399</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.00772648025</internalNodes>
          <leafValues>0.0818429738 -0.237693071</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00792099163</internalNodes>
          <leafValues>-0.0730325878 0.284433722</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.00453889742</internalNodes>
          <leafValues>-0.0982616469 0.187776551</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.0369227976</internalNodes>
          <leafValues>-0.0720228627 0.302181691</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.00440640654</internalNodes>
          <leafValues>-0.0551126078 0.32091853</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.000576957129</internalNodes>
          <leafValues>0.0583260469 -0.310092002</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.000977275777</internalNodes>
          <leafValues>-0.330764115 0.052931916</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.000442953256</internalNodes>
          <leafValues>-0.167337313 0.101507895</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.0236444697</internalNodes>
          <leafValues>-0.0356912501 0.479978025</leafValues></_>
        <_>
          <internalNodes>0 -1 387 0.351841688</internalNodes>
          <leafValues>0.0193941426 -0.973954618</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.0337944999</internalNodes>
          <leafValues>0.121149428 -0.128078341</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0211767033</internalNodes>
          <leafValues>0.0285075251 -0.568256199</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-1.08928764</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 390 -0.00457450328</internalNodes>
          <leafValues>0.227917656 -0.146822155</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.312128901</internalNodes>
          <leafValues>-0.0917786658 0.316892862</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.00774197374</internalNodes>
          <leafValues>0.0920363367 -0.34583503</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.0114603685</internalNodes>
          <leafValues>-0.100736573 0.322878391</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.00107217953</internalNodes>
          <leafValues>0.225767553 -0.130431309</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.00831679069</internalNodes>
          <leafValues>-0.0667839274 0.352224767</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.0337238759</internalNodes>
          <leafValues>-0.111487992 0.196803182</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.000334435696</internalNodes>
          <leafValues>-0.119985022 0.21051982</leafValues></_>
        <_>
          <internalNodes>0 -1 398 0.00780698936</internalNodes>
          <leafValues>-0.108994141 0.198998019</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.00453937799</internalNodes>
          <leafValues>0.0492351353 -0.436681211</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00894691423</internalNodes>
          <leafValues>-0.0699943453 0.330773532</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.0326911286</internalNodes>
          <leafValues>-0.030845385 0.64873755</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.0305488948</internalNodes>
          <leafValues>0.593795121 -0.0276735183</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.00740675628</internalNodes>
          <leafValues>0.199170023 -0.0967219099</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.125779867</internalNodes>
          <leafValues>-0.0663561374 0.311964273</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.00234014331</internalNodes>
          <leafValues>-0.0891493708 0.248799548</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.00162383704</internalNodes>
          <leafValues>0.160448134 -0.122668162</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.00161312555</internalNodes>
          <leafValues>-0.058256302 0.34002462</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.0267226286</internalNodes>
          <leafValues>-0.0642906874 0.343070954</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.0449111015</internalNodes>
          <leafValues>0.142654166 -0.147984445</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00124990381</internalNodes>
          <leafValues>-0.0942971781 0.238719583</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.00232256041</internalNodes>
          <leafValues>-0.0228269864 0.729186058</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.0116699776</internalNodes>
          <leafValues>-0.0529784597 0.326765031</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.0167863052</internalNodes>
          <leafValues>0.157116458 -0.140139699</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.00101470971</internalNodes>
          <leafValues>0.157093003 -0.113411441</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.00511267688</internalNodes>
          <leafValues>0.0291822013 -0.602391124</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.0265716873</internalNodes>
          <leafValues>-0.875180066 0.0166937225</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.0177689157</internalNodes>
          <leafValues>0.0614244863 -0.253489763</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.13227205</internalNodes>
          <leafValues>0.598537862 -0.0325229615</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.00203463458</internalNodes>
          <leafValues>-0.0922596976 0.181030974</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0136507554</internalNodes>
          <leafValues>0.314379692 -0.0600153841</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.00419793744</internalNodes>
          <leafValues>-0.274891764 0.0600907542</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.0109059941</internalNodes>
          <leafValues>-0.115107052 0.147920206</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.0445846282</internalNodes>
          <leafValues>-0.295289218 0.0540033057</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.0197104383</internalNodes>
          <leafValues>-0.0468053408 0.368936628</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.104813293</internalNodes>
          <leafValues>-0.0909009576 0.187744692</leafValues></_>
        <_>
          <internalNodes>0 -1 425 -0.01987179</internalNodes>
          <leafValues>-0.372338951 0.044324737</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.0146348216</internalNodes>
          <leafValues>0.293319255 -0.0626440048</leafValues></_>
        <_>
          <internalNodes>0 -1 427 0.00453541521</internalNodes>
          <leafValues>0.031640403 -0.556966364</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00185538398</internalNodes>
          <leafValues>-0.0898389369 0.199051619</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.000986275496</internalNodes>
          <leafValues>0.185026675 -0.111311883</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.00388407568</internalNodes>
          <leafValues>0.1966241 -0.0809071884</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.00466926256</internalNodes>
          <leafValues>-0.0574415214 0.289757252</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.00410359539</internalNodes>
          <leafValues>0.278154314 -0.0643443912</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.00952546112</internalNodes>
          <leafValues>0.0450487137 -0.400083572</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00131819735</internalNodes>
          <leafValues>0.190029889 -0.083754085</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.000490775798</internalNodes>
          <leafValues>0.143061563 -0.117498636</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0704788268</internalNodes>
          <leafValues>0.658218801 -0.0245244261</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.00269269571</internalNodes>
          <leafValues>-0.39127484 0.0457992926</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.079405807</internalNodes>
          <leafValues>0.0231458191 -0.619648457</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.000715422095</internalNodes>
          <leafValues>-0.106674962 0.150978759</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.0195493512</internalNodes>
          <leafValues>-0.0442569777 0.414734483</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0738022625</internalNodes>
          <leafValues>0.266898334 -0.058014527</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.000781603449</internalNodes>
          <leafValues>-0.368599713 0.0450283401</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0119601302</internalNodes>
          <leafValues>-0.0627346337 0.263020903</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.00423489558</internalNodes>
          <leafValues>0.178822666 -0.0838453472</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.00166562363</internalNodes>
          <leafValues>0.117681459 -0.180137262</leafValues></_>
        <_>
          <internalNodes>0 -1 445 7.43894925e-05</internalNodes>
          <leafValues>-0.127847597 0.122652195</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.0693508536</internalNodes>
          <leafValues>0.409492105 -0.0380892605</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.114571683</internalNodes>
          <leafValues>-0.168217048 0.114784054</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.00862057693</internalNodes>
          <leafValues>0.216862515 -0.0813876912</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.00159999251</internalNodes>
          <leafValues>0.182587311 -0.0955980867</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.00600697938</internalNodes>
          <leafValues>-0.10714417 0.183315262</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.00344655383</internalNodes>
          <leafValues>0.149934649 -0.109048106</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.00282973959</internalNodes>
          <leafValues>0.0497955307 -0.326712847</leafValues></_>
        <_>
          <internalNodes>0 -1 453 0.000184143108</internalNodes>
          <leafValues>0.0547001176 -0.262456536</leafValues></_>
        <_>
          <internalNodes>0 -1 454 0.0119273979</internalNodes>
          <leafValues>-0.0530731715 0.304503083</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.174578294</internalNodes>
          <leafValues>0.0176391359 -0.873744845</leafValues></_>
        <_>
          <internalNodes>0 -1 456 0.0130731007</internalNodes>
          <leafValues>-0.0565209426 0.27464667</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.0837614015</internalNodes>
          <leafValues>-0.116958603 0.152329281</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.00128598977</internalNodes>
          <leafValues>0.151532218 -0.100685909</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.00331456959</internalNodes>
          <leafValues>-0.0830205157 0.224819839</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.00124411238</internalNodes>
          <leafValues>0.036218226 -0.437201053</leafValues></_>
        <_>
          <internalNodes>0 -1 461 -0.0121456059</internalNodes>
          <leafValues>0.162581593 -0.0887970328</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-0.997071683</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 462 -0.0157990865</internalNodes>
          <leafValues>0.222605675 -0.119128779</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.00891149696</internalNodes>
          <leafValues>0.065741241 -0.404075116</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.00013336321</internalNodes>
          <leafValues>0.161646247 -0.136518702</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.000227589844</internalNodes>
          <leafValues>0.145891741 -0.168677479</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.00687602861</internalNodes>
          <leafValues>-0.0712337196 0.297161251</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.0338601395</internalNodes>
          <leafValues>-0.0510016829 0.422995567</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.000371164293</internalNodes>
          <leafValues>0.219394982 -0.105903126</leafValues></_>
        <_>
          <internalNodes>0 -1 469 0.00591466762</internalNodes>
          <leafValues>-0.0725242868 0.283917755</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.00550501514</internalNodes>
          <leafValues>-0.432456791 0.0426905528</leafValues></_>
        <_>
          <internalNodes>0 -1 471 0.00576795638</internalNodes>
          <leafValues>-0.15913476 0.1247091</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.0343359336</internalNodes>
          <leafValues>0.0373743288 -0.566637993</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.00169986836</internalNodes>
          <leafValues>0.18304348 -0.108056352</leafValues></_>
        <_>
          <internalNodes>0 -1 474 0.219763577</internalNodes>
          <leafValues>0.0197622534 -0.944447279</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.0923912451</internalNodes>
          <leafValues>-0.187040836 0.104029633</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.00334185502</internalNodes>
          <leafValues>0.0286702327 -0.61887759</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0165395811</internalNodes>
          <leafValues>-0.323941588 0.0496488214</leafValues></_>
        <_>
          <internalNodes>0 -1 478 -0.0559119917</internalNodes>
          <leafValues>0.351833075 -0.0511899963</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.0913808197</internalNodes>
          <leafValues>0.511766016 -0.0339605324</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.00055910612</internalNodes>
          <leafValues>-0.0912245438 0.203079909</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.000825306866</internalNodes>
          <leafValues>-0.0900204554 0.201535895</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -0.463273406</internalNodes>
          <leafValues>-0.622466147 0.0280889571</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.00221662014</internalNodes>
          <leafValues>0.034680333 -0.456302404</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.133496612</internalNodes>
          <leafValues>0.363410592 -0.0463058427</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.0063023679</internalNodes>
          <leafValues>-0.183743641 0.0930232257</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.00133503566</internalNodes>
          <leafValues>-0.12065661 0.132746041</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.0267561935</internalNodes>
          <leafValues>0.0269050207 -0.631280839</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.0146294553</internalNodes>
          <leafValues>-0.0419847704 0.416775852</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.0609642118</internalNodes>
          <leafValues>-0.0505083017 0.30680424</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.00230628438</internalNodes>
          <leafValues>-0.102243304 0.180230409</leafValues></_>
        <_>
          <internalNodes>0 -1 490 0.0417925045</internalNodes>
          <leafValues>0.0628318712 -0.302726507</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.000174792498</internalNodes>
          <leafValues>-0.292240143 0.0518562123</leafValues></_>
        <_>
          <internalNodes>0 -1 492 0.0184769742</internalNodes>
          <leafValues>-0.0597504936 0.2464028</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0105249956</internalNodes>
          <leafValues>0.24005349 -0.0702049881</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.0592053942</internalNodes>
          <leafValues>-0.0483381078 0.356552005</leafValues></_>
        <_>
          <internalNodes>0 -1 495 0.00761274016</internalNodes>
          <leafValues>-0.0610645898 0.254696012</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.100677997</internalNodes>
          <leafValues>-0.0798138529 0.220183179</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0.00267475145</internalNodes>
          <leafValues>-0.0575420484 0.285942316</leafValues></_>
        <_>
          <internalNodes>0 -1 498 0.00505375536</internalNodes>
          <leafValues>-0.0907213092 0.183215871</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.00189995836</internalNodes>
          <leafValues>0.273842305 -0.0645743608</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.310940623</internalNodes>
          <leafValues>0.463937998 -0.0343864448</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.000508150435</internalNodes>
          <leafValues>0.147068352 -0.10859105</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.000747702201</internalNodes>
          <leafValues>0.179888695 -0.0848565176</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.00241321232</internalNodes>
          <leafValues>-0.0301322937 0.45840162</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.036958918</internalNodes>
          <leafValues>0.0352836438 -0.457520097</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.0135903768</internalNodes>
          <leafValues>-0.985412538 0.011765697</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.00827913173</internalNodes>
          <leafValues>-0.557196379 0.019873146</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.000357030076</internalNodes>
          <leafValues>0.0528509766 -0.256942123</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.000739001669</internalNodes>
          <leafValues>-0.0732876733 0.201600298</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.000124555052</internalNodes>
          <leafValues>0.103808738 -0.137315303</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.0225890651</internalNodes>
          <leafValues>-0.0613158084 0.280693829</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.0885701776</internalNodes>
          <leafValues>-0.0310990326 0.458092064</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.0333940797</internalNodes>
          <leafValues>-0.674121916 0.0251460876</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0102597065</internalNodes>
          <leafValues>0.15204142 -0.0974338949</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.0159425624</internalNodes>
          <leafValues>-0.0486647785 0.311258256</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.000718898606</internalNodes>
          <leafValues>0.0547993705 -0.297753274</leafValues></_>
        <_>
          <internalNodes>0 -1 516 -0.0758170784</internalNodes>
          <leafValues>0.610725343 -0.0243073199</leafValues></_>
        <_>
          <internalNodes>0 -1 517 -0.000711865607</internalNodes>
          <leafValues>0.16579327 -0.0803192705</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.0123106791</internalNodes>
          <leafValues>0.201785535 -0.0863938779</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.14233546</internalNodes>
          <leafValues>-0.729761243 0.0198550951</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.0014499363</internalNodes>
          <leafValues>0.157876119 -0.0855931714</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.0400383696</internalNodes>
          <leafValues>-0.0510824509 0.329288125</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.100262903</internalNodes>
          <leafValues>0.406613857 -0.0345395468</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.0629136413</internalNodes>
          <leafValues>0.320382178 -0.0419201665</leafValues></_>
        <_>
          <internalNodes>0 -1 522 0.00357447565</internalNodes>
          <leafValues>-0.0949160457 0.18346253</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.000690955552</internalNodes>
          <leafValues>0.202629015 -0.0690092072</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.369388521</internalNodes>
          <leafValues>-0.212783873 0.0652184859</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -0.0116293477</internalNodes>
          <leafValues>0.020151766 -0.711328983</leafValues></_>
        <_>
          <internalNodes>0 -1 526 -0.190669894</internalNodes>
          <leafValues>0.507533431 -0.0295486599</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.00173479517</internalNodes>
          <leafValues>0.190657362 -0.0714334622</leafValues></_>
        <_>
          <internalNodes>0 -1 528 0.0318534151</internalNodes>
          <leafValues>0.0526693352 -0.25932005</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.0796019286</internalNodes>
          <leafValues>-0.479560375 0.028241029</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.00236885343</internalNodes>
          <leafValues>0.0999607965 -0.13246882</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.0217746496</internalNodes>
          <leafValues>0.234308735 -0.0644774139</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.010940209</internalNodes>
          <leafValues>0.122338153 -0.114315473</leafValues></_>
        <_>
          <internalNodes>0 -1 533 -0.00103342801</internalNodes>
          <leafValues>0.157388702 -0.092681475</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.00272137718</internalNodes>
          <leafValues>-0.628136396 0.022201417</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.00156119</internalNodes>
          <leafValues>-0.0953444391 0.154529124</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.0406900235</internalNodes>
          <leafValues>0.0403427742 -0.36768502</leafValues></_>
        <_>
          <internalNodes>0 -1 537 0.0300010741</internalNodes>
          <leafValues>-0.0594392903 0.253444046</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.00613980042</internalNodes>
          <leafValues>-0.0982155502 0.155569509</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>87</maxWeakCount>
      <stageThreshold>-0.978352904</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 539 -0.00845410116</internalNodes>
          <leafValues>0.293261796 -0.0847842991</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.00832084566</internalNodes>
          <leafValues>0.253641188 -0.0945952684</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.000146906328</internalNodes>
          <leafValues>0.165653944 -0.139787659</leafValues></_>
        <_>
          <internalNodes>0 -1 542 0.00126302778</internalNodes>
          <leafValues>-0.15471977 0.153303772</leafValues></_>
        <_>
          <internalNodes>0 -1 543 0.00394663541</internalNodes>
          <leafValues>0.0602437221 -0.324934036</leafValues></_>
        <_>
          <internalNodes>0 -1 544 0.0218445957</internalNodes>
          <leafValues>-0.0757368654 0.272652894</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.058644861</internalNodes>
          <leafValues>0.212792158 -0.101363882</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.00407645293</internalNodes>
          <leafValues>-0.0541507378 0.356274486</leafValues></_>
        <_>
          <internalNodes>0 -1 547 -0.0150039867</internalNodes>
          <leafValues>0.360397488 -0.0494143218</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.0509866774</internalNodes>
          <leafValues>0.116189018 -0.155438244</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.291192502</internalNodes>
          <leafValues>0.466513455 -0.046219673</leafValues></_>
        <_>
          <internalNodes>0 -1 550 0.00329783908</internalNodes>
          <leafValues>0.0312999599 -0.630726337</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.160153717</internalNodes>
          <leafValues>0.608559608 -0.0317436643</leafValues></_>
        <_>
          <internalNodes>0 -1 541 0.000161645294</internalNodes>
          <leafValues>-0.0769277811 0.211454093</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.000320410327</internalNodes>
          <leafValues>0.162571982 -0.118855834</leafValues></_>
        <_>
          <internalNodes>0 -1 553 0.00010826053</internalNodes>
          <leafValues>0.0670637563 -0.249031678</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.000995472074</internalNodes>
          <leafValues>0.0538449958 -0.263645738</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.141058356</internalNodes>
          <leafValues>-0.0272642914 0.543571413</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.00757420482</internalNodes>
          <leafValues>0.0603475571 -0.292328864</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.000874539255</internalNodes>
          <leafValues>-0.227652058 0.0622847416</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.0160303432</internalNodes>
          <leafValues>0.435823709 -0.0318127498</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.000324720022</internalNodes>
          <leafValues>0.105758265 -0.136234537</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.465365767</internalNodes>
          <leafValues>-0.222775996 0.0702460483</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.00133424776</internalNodes>
          <leafValues>0.0812777802 -0.225571692</leafValues></_>
        <_>
          <internalNodes>0 -1 561 0.0244318023</internalNodes>
          <leafValues>-0.0484672487 0.3057248</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.00294907624</internalNodes>
          <leafValues>0.14421685 -0.103358418</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.00209444948</internalNodes>
          <leafValues>0.138820499 -0.0997942686</leafValues></_>
        <_>
          <internalNodes>0 -1 564 0.255046964</internalNodes>
          <leafValues>0.015286983 -0.909894824</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.00604560226</internalNodes>
          <leafValues>0.0292621497 -0.401675701</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.00146905263</internalNodes>
          <leafValues>-0.0626732036 0.211097509</leafValues></_>
        <_>
          <internalNodes>0 -1 567 -0.0345017798</internalNodes>
          <leafValues>-0.0334692076 0.41011253</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.0105012655</internalNodes>
          <leafValues>-0.201378018 0.07083226</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.000830219768</internalNodes>
          <leafValues>0.16981712 -0.0840927735</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.0118873166</internalNodes>
          <leafValues>0.13577342 -0.0981489867</leafValues></_>
        <_>
          <internalNodes>0 -1 570 0.00885321759</internalNodes>
          <leafValues>-0.0692320317 0.219403222</leafValues></_>
        <_>
          <internalNodes>0 -1 571 -0.00198007165</internalNodes>
          <leafValues>-0.417378664 0.0350562669</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.00170709053</internalNodes>
          <leafValues>-0.231757149 0.0561000817</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.0212503374</internalNodes>
          <leafValues>0.205340266 -0.064814955</leafValues></_>
        <_>
          <internalNodes>0 -1 574 0.029205732</internalNodes>
          <leafValues>-0.057623405 0.255441278</leafValues></_>
        <_>
          <internalNodes>0 -1 575 -0.248699501</internalNodes>
          <leafValues>0.328706294 -0.0543218702</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.0401609093</internalNodes>
          <leafValues>-0.450788766 0.0321748294</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.00165289897</internalNodes>
          <leafValues>0.14207001 -0.101974629</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.0147299822</internalNodes>
          <leafValues>-0.0752199218 0.209704846</leafValues></_>
        <_>
          <internalNodes>0 -1 579 0.000188163132</internalNodes>
          <leafValues>0.0610219277 -0.218962014</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0295887887</internalNodes>
          <leafValues>-0.0975664109 0.140267909</leafValues></_>
        <_>
          <internalNodes>0 -1 581 0.0102290884</internalNodes>
          <leafValues>-0.083742924 0.17551969</leafValues></_>
        <_>
          <internalNodes>0 -1 559 -0.835897088</internalNodes>
          <leafValues>0.749875665 -0.0187388584</leafValues></_>
        <_>
          <internalNodes>0 -1 582 0.0278290771</internalNodes>
          <leafValues>-0.0307088923 0.359921873</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00017835098</internalNodes>
          <leafValues>-0.232169762 0.0578683056</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.000308337621</internalNodes>
          <leafValues>-0.070806019 0.198853448</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.000271562749</internalNodes>
          <leafValues>0.159451097 -0.0877217799</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.0523579381</internalNodes>
          <leafValues>-0.129508227 0.104890384</leafValues></_>
        <_>
          <internalNodes>0 -1 585 -0.592906713</internalNodes>
          <leafValues>0.5109905 -0.0308586471</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.366231918</internalNodes>
          <leafValues>-0.312819362 0.0466157123</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.138096958</internalNodes>
          <leafValues>0.0460085943 -0.319099367</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.00422709342</internalNodes>
          <leafValues>0.0422019884 -0.339069813</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.000267005584</internalNodes>
          <leafValues>0.148766771 -0.0856693909</leafValues></_>
        <_>
          <internalNodes>0 -1 589 0.000157364062</internalNodes>
          <leafValues>-0.0776654482 0.192741543</leafValues></_>
        <_>
          <internalNodes>0 -1 590 0.00237640366</internalNodes>
          <leafValues>0.0488354117 -0.269857526</leafValues></_>
        <_>
          <internalNodes>0 -1 591 0.124455303</internalNodes>
          <leafValues>-0.0463888384 0.313359082</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.00276297261</internalNodes>
          <leafValues>-0.788393974 0.0168828275</leafValues></_>
        <_>
          <internalNodes>0 -1 593 0.00414142292</internalNodes>
          <leafValues>-0.0736929402 0.168139532</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0140173938</internalNodes>
          <leafValues>0.0557318404 -0.245502651</leafValues></_>
        <_>
          <internalNodes>0 -1 595 -0.0123008918</internalNodes>
          <leafValues>0.107312985 -0.122074962</leafValues></_>
        <_>
          <internalNodes>0 -1 596 -0.0547735803</internalNodes>
          <leafValues>-0.0887311473 0.156855345</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.00192093337</internalNodes>
          <leafValues>-0.082208015 0.171755597</leafValues></_>
        <_>
          <internalNodes>0 -1 598 0.0286710449</internalNodes>
          <leafValues>-0.0327702351 0.426224172</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0.189745456</internalNodes>
          <leafValues>0.0211213343 -0.734583497</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.00454700878</internalNodes>
          <leafValues>-0.559279978 0.0203152578</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.419887602</internalNodes>
          <leafValues>-0.616110802 0.0174980499</leafValues></_>
        <_>
          <internalNodes>0 -1 602 -0.124677837</internalNodes>
          <leafValues>-0.445981264 0.0245649889</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.0191193055</internalNodes>
          <leafValues>-0.310608059 0.0392453559</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.0104467813</internalNodes>
          <leafValues>0.249042228 -0.0533756204</leafValues></_>
        <_>
          <internalNodes>0 -1 605 0.0177695379</internalNodes>
          <leafValues>-0.028691154 0.433500051</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.140473455</internalNodes>
          <leafValues>0.560312212 -0.0208284277</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.135883123</internalNodes>
          <leafValues>-0.714519143 0.0206982195</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.00906522013</internalNodes>
          <leafValues>0.0506091863 -0.231796041</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.00241689198</internalNodes>
          <leafValues>-0.228750348 0.0502076</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.00732504111</internalNodes>
          <leafValues>-0.0714016706 0.187001392</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.00238472992</internalNodes>
          <leafValues>0.0174460653 -0.684386432</leafValues></_>
        <_>
          <internalNodes>0 -1 612 0.000713740708</internalNodes>
          <leafValues>-0.0742837042 0.16761446</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.259176999</internalNodes>
          <leafValues>-0.0267950632 0.445713848</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.041603256</internalNodes>
          <leafValues>0.0259649288 -0.501134872</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.0770805627</internalNodes>
          <leafValues>0.0226493087 -0.467680067</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.000619171886</internalNodes>
          <leafValues>-0.118283235 0.106319435</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.00247599743</internalNodes>
          <leafValues>0.220248029 -0.0585067645</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.00294536306</internalNodes>
          <leafValues>0.125722021 -0.0951943696</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>94</maxWeakCount>
      <stageThreshold>-0.936357796</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 619 -0.00085829373</internalNodes>
          <leafValues>0.20849058 -0.148693159</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.0111340787</internalNodes>
          <leafValues>-0.331171632 0.0752815008</leafValues></_>
        <_>
          <internalNodes>0 -1 621 0.00830524415</internalNodes>
          <leafValues>-0.123450272 0.192027837</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.0781791508</internalNodes>
          <leafValues>-0.0374625474 0.494850457</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.00291240192</internalNodes>
          <leafValues>0.0663153082 -0.303350151</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.0182095319</internalNodes>
          <leafValues>0.14294678 -0.129041463</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.00264631165</internalNodes>
          <leafValues>0.132104024 -0.151817366</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.0193462409</internalNodes>
          <leafValues>-0.575738251 0.0312290806</leafValues></_>
        <_>
          <internalNodes>0 -1 627 0.0658892393</internalNodes>
          <leafValues>0.0360507295 -0.41898489</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.0304154605</internalNodes>
          <leafValues>-0.369936883 0.0394522138</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.00110317813</internalNodes>
          <leafValues>0.0488004349 -0.309460551</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.0376202092</internalNodes>
          <leafValues>-0.442774892 0.0323267877</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.155467451</internalNodes>
          <leafValues>-0.381287187 0.0392898545</leafValues></_>
        <_>
          <internalNodes>0 -1 632 -0.000168755068</internalNodes>
          <leafValues>-0.277557939 0.0550429709</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00285166991</internalNodes>
          <leafValues>-0.0986168012 0.151086733</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.000438926276</internalNodes>
          <leafValues>0.10877642 -0.133977041</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.0452776365</internalNodes>
          <leafValues>0.651151538 -0.0227915943</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.330750108</internalNodes>
          <leafValues>-0.396349132 0.0418267511</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.0435340181</internalNodes>
          <leafValues>0.0299435593 -0.452218741</leafValues></_>
        <_>
          <internalNodes>0 -1 638 0.0560743064</internalNodes>
          <leafValues>0.017920332 -0.743972063</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.00136890938</internalNodes>
          <leafValues>0.136880204 -0.107956775</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.000279972213</internalNodes>
          <leafValues>-0.0895887613 0.171194866</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0920697898</internalNodes>
          <leafValues>-0.0546003431 0.25771755</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.079935655</internalNodes>
          <leafValues>0.25167191 -0.0642835423</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.000149008818</internalNodes>
          <leafValues>0.102967404 -0.14852342</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.00337204849</internalNodes>
          <leafValues>-0.0203861333 0.62580055</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.028402783</internalNodes>
          <leafValues>-0.42731145 0.0364961848</leafValues></_>
        <_>
          <internalNodes>0 -1 646 0.00233534817</internalNodes>
          <leafValues>-0.0731021762 0.187017858</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.0695029199</internalNodes>
          <leafValues>-0.0715760961 0.209227607</leafValues></_>
        <_>
          <internalNodes>0 -1 648 0.00018566224</internalNodes>
          <leafValues>0.0529992133 -0.281319112</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.211448744</internalNodes>
          <leafValues>0.0260532815 -0.547461808</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.14636299</internalNodes>
          <leafValues>-0.180399626 0.0749756098</leafValues></_>
        <_>
          <internalNodes>0 -1 651 0.0827690214</internalNodes>
          <leafValues>0.0309143458 -0.431587249</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.0120417345</internalNodes>
          <leafValues>0.265573889 -0.0524631478</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.011103319</internalNodes>
          <leafValues>0.183594882 -0.0755595565</leafValues></_>
        <_>
          <internalNodes>0 -1 654 0.123469561</internalNodes>
          <leafValues>0.0280673485 -0.493338376</leafValues></_>
        <_>
          <internalNodes>0 -1 655 -0.113951094</internalNodes>
          <leafValues>-0.491230994 0.0258995909</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.0249679312</internalNodes>
          <leafValues>0.0377420001 -0.335766882</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.224136144</internalNodes>
          <leafValues>0.0126214782 -0.956056952</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.000216356828</internalNodes>
          <leafValues>-0.282331526 0.0429632105</leafValues></_>
        <_>
          <internalNodes>0 -1 658 0.0286862683</internalNodes>
          <leafValues>-0.0262037441 0.518758893</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.0453074872</internalNodes>
          <leafValues>-0.721811116 0.0208343379</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.168067709</internalNodes>
          <leafValues>0.0231266245 -0.507057846</leafValues></_>
        <_>
          <internalNodes>0 -1 661 -0.0571805574</internalNodes>
          <leafValues>-0.850672603 0.0132490844</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.000286872848</internalNodes>
          <leafValues>0.113098189 -0.11497201</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.167668283</internalNodes>
          <leafValues>-0.0246388968 0.588629007</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.00837583467</internalNodes>
          <leafValues>-0.0500899106 0.255866319</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.258809745</internalNodes>
          <leafValues>-0.611002326 0.0238874536</leafValues></_>
        <_>
          <internalNodes>0 -1 666 -0.0033042985</internalNodes>
          <leafValues>0.0182472523 -0.603816688</leafValues></_>
        <_>
          <internalNodes>0 -1 667 0.00191158324</internalNodes>
          <leafValues>-0.0769424364 0.162653357</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.000220003902</internalNodes>
          <leafValues>0.118488707 -0.116911195</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.00370174367</internalNodes>
          <leafValues>0.136182964 -0.0981196985</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.0020950227</internalNodes>
          <leafValues>0.185188189 -0.071172595</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.125883311</internalNodes>
          <leafValues>-0.841305137 0.015978042</leafValues></_>
        <_>
          <internalNodes>0 -1 672 0.0690277815</internalNodes>
          <leafValues>-0.101826742 0.116000943</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.0117336009</internalNodes>
          <leafValues>-0.0399422124 0.329577208</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.0115552275</internalNodes>
          <leafValues>0.0431499369 -0.338752389</leafValues></_>
        <_>
          <internalNodes>0 -1 675 0.00246414659</internalNodes>
          <leafValues>0.0326174907 -0.358541191</leafValues></_>
        <_>
          <internalNodes>0 -1 675 9.75505245e-05</internalNodes>
          <leafValues>-0.113780864 0.11417336</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.008779319</internalNodes>
          <leafValues>-0.0426585339 0.291858733</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.000897684426</internalNodes>
          <leafValues>-0.238891035 0.0489839576</leafValues></_>
        <_>
          <internalNodes>0 -1 678 0.0133420583</internalNodes>
          <leafValues>0.0865171254 -0.141643569</leafValues></_>
        <_>
          <internalNodes>0 -1 679 0.00182057335</internalNodes>
          <leafValues>-0.10848958 0.137424693</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.2298107</internalNodes>
          <leafValues>-0.0161547959 0.799108088</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.000683026388</internalNodes>
          <leafValues>0.178439036 -0.0623463094</leafValues></_>
        <_>
          <internalNodes>0 -1 682 0.00127225497</internalNodes>
          <leafValues>0.0619534291 -0.178455606</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.00169010425</internalNodes>
          <leafValues>-0.0508395843 0.246367007</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.0277256817</internalNodes>
          <leafValues>-0.0702727661 0.168879241</leafValues></_>
        <_>
          <internalNodes>0 -1 685 0.00093903282</internalNodes>
          <leafValues>0.0602479018 -0.188081235</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.000139698386</internalNodes>
          <leafValues>0.124731928 -0.0923345312</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0142627768</internalNodes>
          <leafValues>-0.0307619832 0.383466214</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.00751886517</internalNodes>
          <leafValues>-0.0449540168 0.256809711</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.0037939325</internalNodes>
          <leafValues>0.0415314957 -0.321560889</leafValues></_>
        <_>
          <internalNodes>0 -1 690 0.143093467</internalNodes>
          <leafValues>-0.0499273129 0.274339229</leafValues></_>
        <_>
          <internalNodes>0 -1 691 -0.0039262264</internalNodes>
          <leafValues>-0.0468742214 0.280988514</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.00162895769</internalNodes>
          <leafValues>0.171688154 -0.0923260748</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.114469491</internalNodes>
          <leafValues>-0.0506363809 0.265402406</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.000236594176</internalNodes>
          <leafValues>-0.074388884 0.170136184</leafValues></_>
        <_>
          <internalNodes>0 -1 695 0.14043045</internalNodes>
          <leafValues>0.0143998619 -0.817686021</leafValues></_>
        <_>
          <internalNodes>0 -1 696 0.00142297079</internalNodes>
          <leafValues>0.0449994355 -0.232398868</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.00146256993</internalNodes>
          <leafValues>0.0102946693 -0.984210134</leafValues></_>
        <_>
          <internalNodes>0 -1 698 0.0277101416</internalNodes>
          <leafValues>-0.0274416022 0.445373237</leafValues></_>
        <_>
          <internalNodes>0 -1 699 0.0653202161</internalNodes>
          <leafValues>0.0332075357 -0.403786629</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.0231977962</internalNodes>
          <leafValues>-0.029005561 0.473068833</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.00331349857</internalNodes>
          <leafValues>-0.691082895 0.0188596956</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.00101030979</internalNodes>
          <leafValues>-0.0210448895 0.639063478</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.0160791762</internalNodes>
          <leafValues>-0.66607064 0.0193571337</leafValues></_>
        <_>
          <internalNodes>0 -1 704 0.00072299724</internalNodes>
          <leafValues>-0.0790427923 0.147610486</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0010119176</internalNodes>
          <leafValues>0.131593823 -0.102286913</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0586163476</internalNodes>
          <leafValues>-0.0905427709 0.118152179</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.164800704</internalNodes>
          <leafValues>0.340411007 -0.0360853188</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.0308566485</internalNodes>
          <leafValues>-0.207763284 0.0595119409</leafValues></_>
        <_>
          <internalNodes>0 -1 681 0.000171519496</internalNodes>
          <leafValues>-0.0874925926 0.135643572</leafValues></_>
        <_>
          <internalNodes>0 -1 709 0.00155098317</internalNodes>
          <leafValues>-0.0402667262 0.274407774</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.03249454</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 710 7.78451504e-05</internalNodes>
          <leafValues>-0.156785905 0.135137215</leafValues></_>
        <_>
          <internalNodes>0 -1 711 0.00194161222</internalNodes>
          <leafValues>-0.098827377 0.20821178</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.00156991929</internalNodes>
          <leafValues>0.238142699 -0.0692782775</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.259837329</internalNodes>
          <leafValues>0.644148469 -0.0246383585</leafValues></_>
        <_>
          <internalNodes>0 -1 714 -0.019666139</internalNodes>
          <leafValues>-0.262076229 0.0705500543</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.0291624144</internalNodes>
          <leafValues>-0.258330226 0.070040606</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.0375775322</internalNodes>
          <leafValues>-0.0949640051 0.184261546</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.0776559263</internalNodes>
          <leafValues>0.0274630766 -0.611433446</leafValues></_>
        <_>
          <internalNodes>0 -1 718 0.00456650741</internalNodes>
          <leafValues>-0.138642773 0.108112477</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.0215122215</internalNodes>
          <leafValues>0.298703641 -0.0564964376</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.00153787388</internalNodes>
          <leafValues>0.0566826947 -0.279903978</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.00592243578</internalNodes>
          <leafValues>-0.342399389 0.0437406749</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.00730983913</internalNodes>
          <leafValues>0.4062002 -0.0427964851</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.06795948</internalNodes>
          <leafValues>0.03481666 -0.415134013</leafValues></_>
        <_>
          <internalNodes>0 -1 724 0.00345614785</internalNodes>
          <leafValues>-0.0926379785 0.157160565</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.00248954748</internalNodes>
          <leafValues>-0.078625612 0.182286829</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.00416610297</internalNodes>
          <leafValues>0.0567832366 -0.233828485</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.00453758379</internalNodes>
          <leafValues>0.178199783 -0.0760221928</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.0118078766</internalNodes>
          <leafValues>0.286091328 -0.0483305529</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.0209530108</internalNodes>
          <leafValues>-0.0411714725 0.330658317</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -0.0279389638</internalNodes>
          <leafValues>-0.203991652 0.064264141</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.138456702</internalNodes>
          <leafValues>0.0122119505 -0.978744447</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.00205824384</internalNodes>
          <leafValues>-0.864057004 0.00986296032</leafValues></_>
        <_>
          <internalNodes>0 -1 732 0.0228838362</internalNodes>
          <leafValues>0.0114051756 -0.753569603</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.00174817326</internalNodes>
          <leafValues>-0.253103852 0.0433535948</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.000335790799</internalNodes>
          <leafValues>0.156739712 -0.0782163665</leafValues></_>
        <_>
          <internalNodes>0 -1 734 0.000771463499</internalNodes>
          <leafValues>-0.0586508773 0.203442365</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00654865755</internalNodes>
          <leafValues>0.176655829 -0.0714327097</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.410126626</internalNodes>
          <leafValues>-0.518647015 0.0223111399</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.11077638</internalNodes>
          <leafValues>0.0125193549 -0.807294726</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00269305333</internalNodes>
          <leafValues>-0.681578338 0.0134426774</leafValues></_>
        <_>
          <internalNodes>0 -1 739 0.000261351641</internalNodes>
          <leafValues>-0.0816405863 0.149867833</leafValues></_>
        <_>
          <internalNodes>0 -1 740 0.00162403542</internalNodes>
          <leafValues>0.0502468534 -0.235322729</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.284613669</internalNodes>
          <leafValues>-0.167713046 0.0818681121</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.139500022</internalNodes>
          <leafValues>-0.0359492265 0.403108597</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.000451122498</internalNodes>
          <leafValues>0.156341359 -0.0838167965</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.00419765804</internalNodes>
          <leafValues>-0.0801781416 0.192236409</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.101777732</internalNodes>
          <leafValues>-0.0165752787 0.758540571</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -0.0289000534</internalNodes>
          <leafValues>-0.155782595 0.0943144783</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.0289828889</internalNodes>
          <leafValues>0.0467382967 -0.273108095</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.000865673181</internalNodes>
          <leafValues>0.12423972 -0.101294212</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0285190511</internalNodes>
          <leafValues>-0.303339899 0.0405009203</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.00757934153</internalNodes>
          <leafValues>-0.493549287 0.0242079962</leafValues></_>
        <_>
          <internalNodes>0 -1 751 0.0018681176</internalNodes>
          <leafValues>-0.0692405775 0.178195477</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.0339035392</internalNodes>
          <leafValues>0.119606718 -0.099658519</leafValues></_>
        <_>
          <internalNodes>0 -1 753 0.00118397339</internalNodes>
          <leafValues>-0.114671811 0.118492208</leafValues></_>
        <_>
          <internalNodes>0 -1 754 0.0757336766</internalNodes>
          <leafValues>-0.0487883724 0.3439731</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.038792748</internalNodes>
          <leafValues>-0.931188643 0.0146568259</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.00233652862</internalNodes>
          <leafValues>-0.059551578 0.204386652</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.0817416534</internalNodes>
          <leafValues>-0.0428122133 0.293482512</leafValues></_>
        <_>
          <internalNodes>0 -1 758 -0.00294088852</internalNodes>
          <leafValues>0.0340473913 -0.463214785</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.0553243309</internalNodes>
          <leafValues>0.0128912944 -0.731598556</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.000671480899</internalNodes>
          <leafValues>-0.202947304 0.0553089194</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.00069593353</internalNodes>
          <leafValues>0.103744805 -0.110797301</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.00719607249</internalNodes>
          <leafValues>-0.0446201712 0.283629954</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.0322150961</internalNodes>
          <leafValues>-0.410971642 0.0294250157</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.102581926</internalNodes>
          <leafValues>-0.0381114855 0.3857508</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.000289423449</internalNodes>
          <leafValues>-0.0878461897 0.135365367</leafValues></_>
        <_>
          <internalNodes>0 -1 766 0.135290444</internalNodes>
          <leafValues>-0.0384934507 0.314817429</leafValues></_>
        <_>
          <internalNodes>0 -1 767 -0.00078825216</internalNodes>
          <leafValues>0.0930124298 -0.142286584</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.171725452</internalNodes>
          <leafValues>0.453818589 -0.0302445143</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.0439784676</internalNodes>
          <leafValues>0.506021917 -0.0213385299</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.000570896256</internalNodes>
          <leafValues>-0.0836031884 0.138148665</leafValues></_>
        <_>
          <internalNodes>0 -1 771 0.00584158534</internalNodes>
          <leafValues>0.0222171675 -0.520116568</leafValues></_>
        <_>
          <internalNodes>0 -1 772 -0.0374025255</internalNodes>
          <leafValues>-0.830581129 0.0115837436</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.0325255692</internalNodes>
          <leafValues>-0.0561650507 0.205728576</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.0151547212</internalNodes>
          <leafValues>-0.190232843 0.0651953295</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.00160604331</internalNodes>
          <leafValues>0.129461542 -0.0859996229</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.00420420896</internalNodes>
          <leafValues>0.154458091 -0.07925497</leafValues></_>
        <_>
          <internalNodes>0 -1 777 -0.318592459</internalNodes>
          <leafValues>0.646631658 -0.0176409781</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -7.94597072e-05</internalNodes>
          <leafValues>0.115522578 -0.090285778</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.0139847435</internalNodes>
          <leafValues>0.14083977 -0.0812247619</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.000248346187</internalNodes>
          <leafValues>0.100623161 -0.111403696</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.0569249801</internalNodes>
          <leafValues>0.553461492 -0.0191877913</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.244849801</internalNodes>
          <leafValues>-0.200503692 0.0773449019</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.137407973</internalNodes>
          <leafValues>-0.62971437 0.0166998114</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.025478445</internalNodes>
          <leafValues>0.289458424 -0.039170783</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.00444402546</internalNodes>
          <leafValues>-0.234963685 0.0494221337</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -2.16692806e-05</internalNodes>
          <leafValues>0.119442627 -0.0944622979</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0396826416</internalNodes>
          <leafValues>-0.829814792 0.0134578021</leafValues></_>
        <_>
          <internalNodes>0 -1 787 0.00469593517</internalNodes>
          <leafValues>-0.0856738612 0.139600664</leafValues></_>
        <_>
          <internalNodes>0 -1 788 -0.0212442018</internalNodes>
          <leafValues>0.341280401 -0.0367117599</leafValues></_>
        <_>
          <internalNodes>0 -1 789 -0.00025626758</internalNodes>
          <leafValues>0.106820635 -0.116888523</leafValues></_>
        <_>
          <internalNodes>0 -1 790 -0.240854338</internalNodes>
          <leafValues>-0.0843815655 0.146245271</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.15413022</internalNodes>
          <leafValues>0.36486432 -0.0360979661</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.00581114646</internalNodes>
          <leafValues>-0.0387575366 0.282309949</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.0261434056</internalNodes>
          <leafValues>0.0387330651 -0.313934892</leafValues></_>
        <_>
          <internalNodes>0 -1 794 -0.000275222032</internalNodes>
          <leafValues>0.117018841 -0.0893416405</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.0720486492</internalNodes>
          <leafValues>0.553723693 -0.0185721964</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.000507142919</internalNodes>
          <leafValues>-0.2327829 0.0499892607</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.00772973336</internalNodes>
          <leafValues>0.0454447269 -0.233737588</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.0094648404</internalNodes>
          <leafValues>-0.0583729409 0.19399409</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.125377849</internalNodes>
          <leafValues>-0.476905942 0.0261646006</leafValues></_>
        <_>
          <internalNodes>0 -1 800 0.0032591268</internalNodes>
          <leafValues>-0.104630448 0.0995464623</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0278379731</internalNodes>
          <leafValues>-0.0382193811 0.269170582</leafValues></_>
        <_>
          <internalNodes>0 -1 802 0.00124289014</internalNodes>
          <leafValues>-0.0458719954 0.247736573</leafValues></_>
        <_>
          <internalNodes>0 -1 803 -0.00243943557</internalNodes>
          <leafValues>0.126927719 -0.0917083621</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.000756293884</internalNodes>
          <leafValues>0.110579044 -0.100363679</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.0533966199</internalNodes>
          <leafValues>0.174914271 -0.0684651583</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -0.00382587337</internalNodes>
          <leafValues>0.105482288 -0.121289454</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-0.968445718</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 807 -0.00836307835</internalNodes>
          <leafValues>-0.277838558 0.0640853941</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0300161131</internalNodes>
          <leafValues>0.31207791 -0.0547011867</leafValues></_>
        <_>
          <internalNodes>0 -1 809 0.122189499</internalNodes>
          <leafValues>-0.113970973 0.187750429</leafValues></_>
        <_>
          <internalNodes>0 -1 810 -0.00347831473</internalNodes>
          <leafValues>0.245293692 -0.0646165013</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.00880424213</internalNodes>
          <leafValues>-0.0456391685 0.315939665</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.0131839272</internalNodes>
          <leafValues>-0.704101145 0.0200745482</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.0156330187</internalNodes>
          <leafValues>0.172706738 -0.0828481391</leafValues></_>
        <_>
          <internalNodes>0 -1 814 0.0732512772</internalNodes>
          <leafValues>0.0213596001 -0.600783646</leafValues></_>
        <_>
          <internalNodes>0 -1 815 -0.000300673244</internalNodes>
          <leafValues>0.12199571 -0.107767746</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.0728818998</internalNodes>
          <leafValues>0.658849537 -0.0191569813</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.00259552151</internalNodes>
          <leafValues>0.0173070841 -0.849976063</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.00773778418</internalNodes>
          <leafValues>-0.204836056 0.0557486303</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0277162977</internalNodes>
          <leafValues>0.442239583 -0.0283903517</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.00415519672</internalNodes>
          <leafValues>0.0468856879 -0.26928401</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.000424772326</internalNodes>
          <leafValues>-0.107702047 0.114566483</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.0270476639</internalNodes>
          <leafValues>0.252020001 -0.0531114601</leafValues></_>
        <_>
          <internalNodes>0 -1 823 0.000175162044</internalNodes>
          <leafValues>-0.123499282 0.118420608</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.0980764925</internalNodes>
          <leafValues>-0.227993399 0.0562662929</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.0133052468</internalNodes>
          <leafValues>0.0213910565 -0.569298029</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -0.00534240995</internalNodes>
          <leafValues>0.212385997 -0.0608117208</leafValues></_>
        <_>
          <internalNodes>0 -1 827 0.00396276452</internalNodes>
          <leafValues>0.0267056152 -0.461281478</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.00552767422</internalNodes>
          <leafValues>0.0651388988 -0.175536171</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.000508624711</internalNodes>
          <leafValues>0.172918886 -0.073131755</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -0.00371821504</internalNodes>
          <leafValues>0.17132999 -0.0701859146</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.00163360243</internalNodes>
          <leafValues>0.143182322 -0.107642516</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.002681782</internalNodes>
          <leafValues>-0.0649806708 0.176407591</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.000855087885</internalNodes>
          <leafValues>-0.273133934 0.0404622406</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.0423904508</internalNodes>
          <leafValues>-0.777559102 0.0128280651</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.374220014</internalNodes>
          <leafValues>-0.514161468 0.0178456325</leafValues></_>
        <_>
          <internalNodes>0 -1 836 -0.00602662144</internalNodes>
          <leafValues>0.124623716 -0.0938046798</leafValues></_>
        <_>
          <internalNodes>0 -1 837 0.00079993665</internalNodes>
          <leafValues>-0.0628039017 0.177738562</leafValues></_>
        <_>
          <internalNodes>0 -1 838 0.0175572671</internalNodes>
          <leafValues>-0.0318144448 0.337834656</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.00622890005</internalNodes>
          <leafValues>-0.0354785435 0.328066647</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.0994031578</internalNodes>
          <leafValues>0.0822107717 -0.163471118</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.073210597</internalNodes>
          <leafValues>-0.054964859 0.225041106</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.232175887</internalNodes>
          <leafValues>0.0235786475 -0.473646104</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.0491271988</internalNodes>
          <leafValues>-0.0468479544 0.232503086</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.000497219677</internalNodes>
          <leafValues>-0.0936867595 0.129369661</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.000228988327</internalNodes>
          <leafValues>0.152871415 -0.0747097358</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.113606647</internalNodes>
          <leafValues>-0.737413943 0.0146109127</leafValues></_>
        <_>
          <internalNodes>0 -1 847 0.00480739633</internalNodes>
          <leafValues>0.0101454025 -0.814847827</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.000876047532</internalNodes>
          <leafValues>0.123393558 -0.08658842</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.0835418701</internalNodes>
          <leafValues>0.18554619 -0.063233383</leafValues></_>
        <_>
          <internalNodes>0 -1 850 -0.00243283343</internalNodes>
          <leafValues>0.128047079 -0.0923506096</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.0151416212</internalNodes>
          <leafValues>-0.0622067712 0.189135537</leafValues></_>
        <_>
          <internalNodes>0 -1 852 7.92573264e-05</internalNodes>
          <leafValues>-0.0844233185 0.143951297</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.00102868967</internalNodes>
          <leafValues>0.0542360768 -0.203470781</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.0107003115</internalNodes>
          <leafValues>-0.0822033137 0.137605563</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.00128236832</internalNodes>
          <leafValues>-0.199959189 0.0555632152</leafValues></_>
        <_>
          <internalNodes>0 -1 855 0.00531320088</internalNodes>
          <leafValues>-0.0451556742 0.290089428</leafValues></_>
        <_>
          <internalNodes>0 -1 856 0.002191626</internalNodes>
          <leafValues>0.0157234538 -0.761187136</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.129213154</internalNodes>
          <leafValues>-0.343122035 0.0277985465</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -0.00177716219</internalNodes>
          <leafValues>0.106141157 -0.0994022563</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.00118798506</internalNodes>
          <leafValues>0.145645723 -0.0698347911</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.134108245</internalNodes>
          <leafValues>-0.0277466737 0.419937193</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.0356777906</internalNodes>
          <leafValues>-0.0712484047 0.167292103</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.00276066433</internalNodes>
          <leafValues>-0.0531580783 0.19323574</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.312556475</internalNodes>
          <leafValues>0.0209353156 -0.522994518</leafValues></_>
        <_>
          <internalNodes>0 -1 864 -0.074289903</internalNodes>
          <leafValues>0.823904514 -0.0143772578</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.0225571897</internalNodes>
          <leafValues>0.214229152 -0.0424912833</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.245950371</internalNodes>
          <leafValues>-0.344975889 0.03095649</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0153771816</internalNodes>
          <leafValues>-0.213830248 0.0458075926</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.0135022923</internalNodes>
          <leafValues>0.0886334479 -0.113769673</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.000166013051</internalNodes>
          <leafValues>0.125680029 -0.0849800408</leafValues></_>
        <_>
          <internalNodes>0 -1 870 0.000518438523</internalNodes>
          <leafValues>-0.0547176264 0.178824648</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.000461200369</internalNodes>
          <leafValues>-0.209543243 0.0436721593</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.00369316945</internalNodes>
          <leafValues>0.102144182 -0.104178369</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.00791571103</internalNodes>
          <leafValues>-0.190481767 0.0525400527</leafValues></_>
        <_>
          <internalNodes>0 -1 874 0.000321362517</internalNodes>
          <leafValues>-0.0805749148 0.127583489</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.000694947725</internalNodes>
          <leafValues>-0.142903522 0.0639827475</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.00386948697</internalNodes>
          <leafValues>0.0668066517 -0.137158692</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.000138617805</internalNodes>
          <leafValues>0.122018933 -0.104001723</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0792912394</internalNodes>
          <leafValues>0.431303382 -0.0231959168</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.04478769</internalNodes>
          <leafValues>-0.7845698 0.0148816733</leafValues></_>
        <_>
          <internalNodes>0 -1 880 -0.174912721</internalNodes>
          <leafValues>0.378393978 -0.0301000662</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.138910085</internalNodes>
          <leafValues>-0.0312904641 0.312116385</leafValues></_>
        <_>
          <internalNodes>0 -1 882 -0.00178134278</internalNodes>
          <leafValues>-0.160983294 0.0695942715</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0.00104921171</internalNodes>
          <leafValues>-0.110228032 0.10605514</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.00626141252</internalNodes>
          <leafValues>-0.0346128792 0.302552223</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.0588877462</internalNodes>
          <leafValues>-0.0352615528 0.303783596</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.00298682251</internalNodes>
          <leafValues>0.172754407 -0.0604950972</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.061007712</internalNodes>
          <leafValues>0.0195655078 -0.56068182</leafValues></_>
        <_>
          <internalNodes>0 -1 888 0.000266755087</internalNodes>
          <leafValues>-0.0902066007 0.118759543</leafValues></_>
        <_>
          <internalNodes>0 -1 889 0.025992956</internalNodes>
          <leafValues>-0.0125898272 0.802091122</leafValues></_>
        <_>
          <internalNodes>0 -1 890 0.00309275789</internalNodes>
          <leafValues>0.0186375789 -0.626584053</leafValues></_>
        <_>
          <internalNodes>0 -1 891 0.00278588012</internalNodes>
          <leafValues>-0.0794438571 0.124702051</leafValues></_>
        <_>
          <internalNodes>0 -1 892 0.126212478</internalNodes>
          <leafValues>-0.0386276133 0.327784151</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.0926285088</internalNodes>
          <leafValues>0.020238746 -0.517076373</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.000843361835</internalNodes>
          <leafValues>0.111200303 -0.0941092148</leafValues></_>
        <_>
          <internalNodes>0 -1 895 0.224185824</internalNodes>
          <leafValues>0.0139137702 -0.699156582</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0233712792</internalNodes>
          <leafValues>-0.307595164 0.0275209546</leafValues></_>
        <_>
          <internalNodes>0 -1 897 0.00337916124</internalNodes>
          <leafValues>-0.0649735555 0.140430704</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.0483141243</internalNodes>
          <leafValues>-0.0283742975 0.36223945</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0101622222</internalNodes>
          <leafValues>0.494641781 -0.0191893391</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.000660088379</internalNodes>
          <leafValues>0.0112096481 -0.95592171</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.000398174219</internalNodes>
          <leafValues>-0.0728795826 0.125976756</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.000381740276</internalNodes>
          <leafValues>0.114916176 -0.0813860148</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.00273342803</internalNodes>
          <leafValues>0.0342209451 -0.264651179</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.0545594469</internalNodes>
          <leafValues>-0.576766491 0.0139713408</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.0520287156</internalNodes>
          <leafValues>0.42893073 -0.0259627756</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>27 4 3 5 -1</_>
        <_>28 4 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 20 4 -1</_>
        <_>11 10 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 14 6 -1</_>
        <_>15 3 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 6 9 -1</_>
        <_>32 1 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 6 4 -1</_>
        <_>19 4 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 9 -1</_>
        <_>4 3 20 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 26 4 -1</_>
        <_>9 10 26 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 40 12 -1</_>
        <_>20 0 20 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 9 2 -1</_>
        <_>3 10 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 1 4 -1</_>
        <_>17 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 21 2 -1</_>
        <_>3 3 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 10 2 -1</_>
        <_>17 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 18 2 -1</_>
        <_>22 6 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 12 6 -1</_>
        <_>22 5 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 7 2 -1</_>
        <_>9 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 5 6 -1</_>
        <_>7 9 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 18 6 -1</_>
        <_>16 9 18 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 12 -1</_>
        <_>1 6 22 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 16 6 -1</_>
        <_>4 4 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 6 2 -1</_>
        <_>16 4 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 2 6 -1</_>
        <_>9 9 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 15 4 -1</_>
        <_>4 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 25 4 -1</_>
        <_>2 3 25 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 19 2 -1</_>
        <_>13 8 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 39 3 -1</_>
        <_>14 9 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 14 1 -1</_>
        <_>11 5 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 2 4 -1</_>
        <_>10 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 8 2 -1</_>
        <_>28 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 5 4 -1</_>
        <_>11 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 18 6 -1</_>
        <_>12 4 9 3 2</_>
        <_>21 7 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 20 2 -1</_>
        <_>10 10 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 5 2 -1</_>
        <_>6 4 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 30 4 -1</_>
        <_>7 2 15 2 2</_>
        <_>22 4 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 3 4 -1</_>
        <_>24 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 4 2 -1</_>
        <_>19 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 10 6 -1</_>
        <_>7 3 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 8 4 -1</_>
        <_>13 9 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 1 2 -1</_>
        <_>17 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 5 2 -1</_>
        <_>10 7 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 9 2 -1</_>
        <_>4 5 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 18 4 -1</_>
        <_>9 7 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 7 6 4 -1</_>
        <_>30 9 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 4 12 -1</_>
        <_>8 6 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 12 2 -1</_>
        <_>13 9 12 1 2</_>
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
        <_>0 1 40 11 -1</_>
        <_>20 1 20 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 25 12 -1</_>
        <_>0 6 25 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 3 1 -1</_>
        <_>9 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 16 2 -1</_>
        <_>19 4 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 7 2 -1</_>
        <_>10 3 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 6 8 -1</_>
        <_>7 1 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 11 4 -1</_>
        <_>8 3 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 39 3 -1</_>
        <_>1 3 39 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 1 3 -1</_>
        <_>24 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 9 2 -1</_>
        <_>13 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 10 2 -1</_>
        <_>18 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 25 6 -1</_>
        <_>2 9 25 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 3 3 -1</_>
        <_>5 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 8 8 -1</_>
        <_>12 3 4 4 2</_>
        <_>16 7 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 25 6 -1</_>
        <_>7 3 25 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 3 2 -1</_>
        <_>9 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 3 2 -1</_>
        <_>12 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 6 2 -1</_>
        <_>9 4 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 15 2 -1</_>
        <_>23 7 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 9 9 2 -1</_>
        <_>34 9 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 8 6 -1</_>
        <_>29 9 8 3 2</_>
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
        <_>22 4 2 2 -1</_>
        <_>22 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 4 -1</_>
        <_>11 4 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 5 2 -1</_>
        <_>5 4 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 3 4 -1</_>
        <_>18 8 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 14 1 -1</_>
        <_>13 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 13 2 -1</_>
        <_>21 9 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 3 2 -1</_>
        <_>7 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 12 2 -1</_>
        <_>0 6 6 1 2</_>
        <_>6 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 2 8 5 -1</_>
        <_>32 2 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 1 4 8 -1</_>
        <_>38 1 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 3 2 -1</_>
        <_>1 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 6 2 -1</_>
        <_>15 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 22 2 -1</_>
        <_>14 4 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 1 13 6 -1</_>
        <_>20 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 1 2 -1</_>
        <_>22 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 17 4 -1</_>
        <_>10 2 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 4 2 -1</_>
        <_>9 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 29 12 -1</_>
        <_>0 6 29 6 2</_>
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
        <_>4 11 12 1 -1</_>
        <_>10 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 9 2 -1</_>
        <_>27 7 3 2 2</_>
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
        <_>5 5 22 4 -1</_>
        <_>5 5 11 2 2</_>
        <_>16 7 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 14 4 -1</_>
        <_>8 10 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 5 4 -1</_>
        <_>20 4 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 2 1 -1</_>
        <_>16 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 3 1 -1</_>
        <_>3 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 1 2 -1</_>
        <_>7 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 18 2 -1</_>
        <_>2 9 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 4 3 -1</_>
        <_>4 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 4 3 -1</_>
        <_>19 3 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 6 6 -1</_>
        <_>18 2 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 14 1 -1</_>
        <_>26 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 8 5 -1</_>
        <_>6 3 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 3 2 3 -1</_>
        <_>30 4 2 1 2</_>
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
        <_>16 1 1 4 -1</_>
        <_>16 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 19 2 -1</_>
        <_>3 8 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 2 4 -1</_>
        <_>17 8 2 2 2</_>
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
        <_>15 3 4 3 -1</_>
        <_>17 3 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 1 2 -1</_>
        <_>15 7 1 1 2</_>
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
        <_>11 2 2 2 -1</_>
        <_>11 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 4 2 -1</_>
        <_>8 5 2 1 2</_>
        <_>10 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 21 4 -1</_>
        <_>8 4 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 10 6 -1</_>
        <_>21 5 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 5 3 2 -1</_>
        <_>33 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 28 6 -1</_>
        <_>4 0 14 3 2</_>
        <_>18 3 14 3 2</_>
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
        <_>0 7 36 5 -1</_>
        <_>18 7 18 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 7 2 -1</_>
        <_>20 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 12 2 -1</_>
        <_>19 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 12 6 -1</_>
        <_>5 4 6 3 2</_>
        <_>11 7 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 5 5 3 -1</_>
        <_>32 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 2 2 -1</_>
        <_>10 6 1 1 2</_>
        <_>11 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 14 12 -1</_>
        <_>5 6 14 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 20 12 -1</_>
        <_>6 6 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 1 -1</_>
        <_>12 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 18 4 -1</_>
        <_>14 10 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 14 6 -1</_>
        <_>19 4 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 7 2 -1</_>
        <_>10 3 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 20 4 -1</_>
        <_>29 8 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 14 2 -1</_>
        <_>12 7 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 27 2 -1</_>
        <_>9 1 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 6 2 -1</_>
        <_>13 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 6 3 -1</_>
        <_>20 3 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 8 4 -1</_>
        <_>7 9 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 10 6 -1</_>
        <_>13 4 5 3 2</_>
        <_>18 7 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 21 2 -1</_>
        <_>24 8 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 30 1 -1</_>
        <_>16 1 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 14 2 -1</_>
        <_>7 4 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 32 11 -1</_>
        <_>17 1 16 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 12 4 -1</_>
        <_>2 5 6 2 2</_>
        <_>8 7 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 20 12 -1</_>
        <_>1 6 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 32 3 -1</_>
        <_>16 8 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 6 8 -1</_>
        <_>11 3 3 4 2</_>
        <_>14 7 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 6 4 -1</_>
        <_>10 0 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 8 12 2 -1</_>
        <_>27 9 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 15 2 -1</_>
        <_>23 8 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 7 2 -1</_>
        <_>26 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 6 4 -1</_>
        <_>25 2 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 18 2 -1</_>
        <_>28 0 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 4 2 8 -1</_>
        <_>38 8 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 2 8 9 -1</_>
        <_>36 2 4 9 2</_>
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
        <_>14 2 4 7 -1</_>
        <_>16 2 2 7 2</_>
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
        <_>15 5 6 1 -1</_>
        <_>17 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 21 2 -1</_>
        <_>14 9 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 14 2 -1</_>
        <_>19 1 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 6 2 -1</_>
        <_>19 10 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 4 2 -1</_>
        <_>10 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 4 6 -1</_>
        <_>2 6 2 3 2</_>
        <_>4 9 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 2 3 1 -1</_>
        <_>38 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 7 2 -1</_>
        <_>8 3 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 26 6 -1</_>
        <_>9 1 13 3 2</_>
        <_>22 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 8 2 -1</_>
        <_>2 7 4 1 2</_>
        <_>6 8 4 1 2</_>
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
        <_>21 6 11 6 -1</_>
        <_>21 9 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 34 10 -1</_>
        <_>19 0 17 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 12 9 -1</_>
        <_>29 3 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 16 11 -1</_>
        <_>31 1 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 18 2 -1</_>
        <_>14 8 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 8 4 -1</_>
        <_>7 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 12 2 -1</_>
        <_>8 10 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 1 2 -1</_>
        <_>17 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 20 6 -1</_>
        <_>9 4 10 3 2</_>
        <_>19 7 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 33 1 -1</_>
        <_>13 10 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 12 2 -1</_>
        <_>18 6 6 1 2</_>
        <_>24 7 6 1 2</_>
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
        <_>6 6 6 2 -1</_>
        <_>6 6 3 1 2</_>
        <_>9 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 15 4 -1</_>
        <_>22 3 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 36 2 -1</_>
        <_>3 3 36 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 3 2 -1</_>
        <_>21 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 8 2 -1</_>
        <_>2 4 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 26 2 -1</_>
        <_>0 4 26 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 14 2 -1</_>
        <_>25 7 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 10 6 -1</_>
        <_>11 6 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 1 10 -1</_>
        <_>1 7 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 3 7 -1</_>
        <_>2 0 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 5 2 2 -1</_>
        <_>30 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 10 2 -1</_>
        <_>22 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 36 12 -1</_>
        <_>1 6 36 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 4 2 -1</_>
        <_>15 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 8 8 -1</_>
        <_>14 1 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 1 8 11 -1</_>
        <_>36 1 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 1 4 1 -1</_>
        <_>36 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 4 4 8 -1</_>
        <_>36 8 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 4 3 -1</_>
        <_>22 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 2 6 -1</_>
        <_>11 3 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 2 1 -1</_>
        <_>11 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 6 1 -1</_>
        <_>8 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 14 2 -1</_>
        <_>22 1 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 0 10 1 -1</_>
        <_>34 0 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 2 2 -1</_>
        <_>23 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 8 4 -1</_>
        <_>20 9 8 2 2</_>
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
        <_>8 6 6 2 -1</_>
        <_>8 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 8 6 -1</_>
        <_>1 5 4 3 2</_>
        <_>5 8 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 2 4 -1</_>
        <_>34 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 25 12 -1</_>
        <_>5 6 25 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 4 1 -1</_>
        <_>8 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 10 5 -1</_>
        <_>5 3 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 2 3 -1</_>
        <_>24 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 2 2 -1</_>
        <_>9 6 2 1 2</_>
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
        <_>25 11 3 1 -1</_>
        <_>26 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 8 -1</_>
        <_>1 2 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 8 4 -1</_>
        <_>17 3 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 8 6 -1</_>
        <_>7 3 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 4 20 4 -1</_>
        <_>19 6 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 15 4 -1</_>
        <_>4 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 6 2 -1</_>
        <_>5 4 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 3 5 -1</_>
        <_>1 2 1 5 2</_>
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
        <_>5 5 4 2 -1</_>
        <_>5 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 9 2 -1</_>
        <_>7 8 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 2 4 -1</_>
        <_>15 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 1 8 -1</_>
        <_>0 7 1 4 2</_>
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
        <_>0 0 6 12 -1</_>
        <_>0 6 6 6 2</_>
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
        <_>6 7 2 2 -1</_>
        <_>6 7 1 1 2</_>
        <_>7 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 4 -1</_>
        <_>22 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 1 7 10 -1</_>
        <_>33 6 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 14 8 -1</_>
        <_>28 0 7 8 2</_>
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
        <_>14 8 10 2 -1</_>
        <_>14 9 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 10 1 -1</_>
        <_>11 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 32 11 -1</_>
        <_>16 0 16 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 28 3 -1</_>
        <_>17 4 14 3 2</_>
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
        <_>14 5 2 1 -1</_>
        <_>15 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 2 1 -1</_>
        <_>1 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 15 5 -1</_>
        <_>7 3 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 3 6 -1</_>
        <_>22 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 6 6 2 -1</_>
        <_>37 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 22 6 -1</_>
        <_>6 5 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 2 -1</_>
        <_>3 5 6 1 2</_>
        <_>9 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 33 1 -1</_>
        <_>16 10 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 8 2 -1</_>
        <_>10 11 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 32 9 -1</_>
        <_>16 3 16 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 10 5 -1</_>
        <_>16 4 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 4 6 -1</_>
        <_>5 1 2 6 2</_>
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
        <_>19 11 12 1 -1</_>
        <_>25 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 6 1 2 -1</_>
        <_>31 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 2 2 -1</_>
        <_>18 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 21 12 -1</_>
        <_>4 6 21 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 2 2 -1</_>
        <_>16 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 17 3 -1</_>
        <_>14 7 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 13 2 -1</_>
        <_>24 7 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 4 2 -1</_>
        <_>7 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 8 2 -1</_>
        <_>17 6 4 1 2</_>
        <_>21 7 4 1 2</_>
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
        <_>12 3 3 5 -1</_>
        <_>13 3 1 5 2</_>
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
        <_>3 6 10 1 -1</_>
        <_>8 6 5 1 2</_>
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
        <_>17 1 4 5 -1</_>
        <_>19 1 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 6 1 -1</_>
        <_>18 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 10 4 -1</_>
        <_>6 9 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 10 2 -1</_>
        <_>18 4 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 1 2 -1</_>
        <_>17 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 7 12 4 -1</_>
        <_>27 9 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 6 6 -1</_>
        <_>14 3 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 24 2 -1</_>
        <_>1 9 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 2 10 10 -1</_>
        <_>31 2 5 10 2</_>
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
        <_>16 7 15 2 -1</_>
        <_>16 8 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 6 -1</_>
        <_>6 0 9 3 2</_>
        <_>15 3 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 18 7 -1</_>
        <_>26 2 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 7 4 -1</_>
        <_>20 5 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 3 2 -1</_>
        <_>25 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 5 14 2 -1</_>
        <_>26 6 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 1 2 -1</_>
        <_>26 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 4 2 -1</_>
        <_>6 6 2 1 2</_>
        <_>8 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 16 2 -1</_>
        <_>22 9 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 12 2 -1</_>
        <_>26 7 4 2 2</_>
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
        <_>38 3 2 5 -1</_>
        <_>39 3 1 5 2</_>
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
        <_>0 0 20 12 -1</_>
        <_>10 0 10 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 6 4 -1</_>
        <_>6 4 3 2 2</_>
        <_>9 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 10 2 2 -1</_>
        <_>38 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 10 6 2 -1</_>
        <_>37 10 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 10 4 -1</_>
        <_>17 5 5 2 2</_>
        <_>22 7 5 2 2</_>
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
        <_>4 0 28 8 -1</_>
        <_>4 0 14 4 2</_>
        <_>18 4 14 4 2</_>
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
        <_>13 1 6 5 -1</_>
        <_>16 1 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 20 7 -1</_>
        <_>11 5 10 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 4 5 -1</_>
        <_>12 3 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 12 2 -1</_>
        <_>9 4 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 8 7 2 -1</_>
        <_>27 9 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 4 4 -1</_>
        <_>24 3 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 9 4 -1</_>
        <_>23 4 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 2 4 5 -1</_>
        <_>27 2 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 3 8 5 -1</_>
        <_>28 3 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 10 10 -1</_>
        <_>5 2 5 10 2</_>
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
        <_>0 0 6 1 -1</_>
        <_>3 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 10 6 -1</_>
        <_>5 4 5 3 2</_>
        <_>10 7 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 9 2 -1</_>
        <_>13 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 8 2 -1</_>
        <_>20 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 6 11 2 -1</_>
        <_>26 7 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 4 6 -1</_>
        <_>13 5 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 36 6 -1</_>
        <_>22 6 18 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 5 -1</_>
        <_>8 0 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 36 8 -1</_>
        <_>0 8 36 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 6 7 -1</_>
        <_>18 3 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 14 1 -1</_>
        <_>20 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 8 5 -1</_>
        <_>36 6 4 5 2</_>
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
        <_>25 3 5 6 -1</_>
        <_>25 5 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 4 2 -1</_>
        <_>18 3 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 2 2 5 -1</_>
        <_>26 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 6 2 -1</_>
        <_>6 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 1 4 -1</_>
        <_>12 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 24 9 -1</_>
        <_>21 3 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 3 12 -1</_>
        <_>26 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 2 2 -1</_>
        <_>21 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 12 -1</_>
        <_>0 6 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 4 5 -1</_>
        <_>32 1 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 4 6 4 -1</_>
        <_>37 4 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 14 3 -1</_>
        <_>20 4 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 12 5 -1</_>
        <_>6 3 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 2 2 -1</_>
        <_>19 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 8 1 -1</_>
        <_>9 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 20 2 -1</_>
        <_>19 5 10 1 2</_>
        <_>29 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 28 7 -1</_>
        <_>14 5 14 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 36 1 -1</_>
        <_>13 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 22 4 -1</_>
        <_>1 3 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 8 2 -1</_>
        <_>18 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 10 4 -1</_>
        <_>13 2 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 6 1 -1</_>
        <_>10 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 8 1 -1</_>
        <_>9 0 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 28 2 -1</_>
        <_>2 11 28 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 9 2 -1</_>
        <_>18 7 9 1 2</_>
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
        <_>23 5 3 2 -1</_>
        <_>23 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 11 3 1 -1</_>
        <_>34 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 4 7 -1</_>
        <_>15 1 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 1 2 -1</_>
        <_>16 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 2 3 -1</_>
        <_>4 5 1 3 2</_>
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
        <_>23 4 6 8 -1</_>
        <_>23 4 3 4 2</_>
        <_>26 8 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 10 4 -1</_>
        <_>18 4 5 2 2</_>
        <_>23 6 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 2 1 -1</_>
        <_>5 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 4 10 -1</_>
        <_>2 2 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 20 1 -1</_>
        <_>22 0 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 26 6 -1</_>
        <_>11 1 13 3 2</_>
        <_>24 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 1 2 -1</_>
        <_>16 8 1 1 2</_>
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
        <_>6 0 20 8 -1</_>
        <_>6 0 10 4 2</_>
        <_>16 4 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 3 2 -1</_>
        <_>9 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 21 6 -1</_>
        <_>23 1 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 4 2 -1</_>
        <_>18 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 0 13 12 -1</_>
        <_>27 6 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 18 4 -1</_>
        <_>21 6 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 1 2 -1</_>
        <_>20 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 2 3 -1</_>
        <_>24 2 1 3 2</_>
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
        <_>0 0 11 4 -1</_>
        <_>0 2 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 11 8 -1</_>
        <_>0 8 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 13 2 -1</_>
        <_>9 10 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 5 4 -1</_>
        <_>15 10 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 12 1 -1</_>
        <_>30 0 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 3 2 -1</_>
        <_>19 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 3 2 -1</_>
        <_>9 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 8 3 -1</_>
        <_>15 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 2 9 -1</_>
        <_>9 1 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 22 4 -1</_>
        <_>11 5 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 4 6 -1</_>
        <_>11 3 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 9 2 -1</_>
        <_>26 8 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 33 1 -1</_>
        <_>16 8 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 4 1 -1</_>
        <_>2 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 8 3 -1</_>
        <_>27 5 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 4 10 -1</_>
        <_>14 0 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 26 12 -1</_>
        <_>2 0 13 6 2</_>
        <_>15 6 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 12 11 -1</_>
        <_>13 0 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 6 5 -1</_>
        <_>24 0 3 5 2</_>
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
        <_>2 4 38 8 -1</_>
        <_>2 8 38 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 5 12 -1</_>
        <_>9 6 5 6 2</_>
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
        <_>7 5 4 1 -1</_>
        <_>9 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 7 2 -1</_>
        <_>0 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 6 4 -1</_>
        <_>19 3 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 2 4 -1</_>
        <_>9 4 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 12 2 -1</_>
        <_>11 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 3 1 -1</_>
        <_>2 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 4 7 -1</_>
        <_>3 2 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 8 4 -1</_>
        <_>3 5 4 2 2</_>
        <_>7 7 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 4 4 -1</_>
        <_>25 8 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 10 2 -1</_>
        <_>9 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 34 6 -1</_>
        <_>5 5 17 3 2</_>
        <_>22 8 17 3 2</_>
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
        <_>6 6 6 1 -1</_>
        <_>9 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 3 1 -1</_>
        <_>24 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 18 4 -1</_>
        <_>21 5 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 17 4 -1</_>
        <_>18 4 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 4 2 -1</_>
        <_>7 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 4 1 6 -1</_>
        <_>39 6 1 2 2</_>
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
        <_>21 5 2 2 -1</_>
        <_>21 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 3 3 -1</_>
        <_>15 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 6 1 -1</_>
        <_>2 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 2 -1</_>
        <_>12 1 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 28 4 -1</_>
        <_>4 1 14 2 2</_>
        <_>18 3 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 12 1 -1</_>
        <_>19 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 4 10 -1</_>
        <_>19 0 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 18 1 -1</_>
        <_>27 11 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 2 6 9 -1</_>
        <_>37 2 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 24 2 -1</_>
        <_>15 0 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 12 4 -1</_>
        <_>26 3 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 24 3 -1</_>
        <_>9 5 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 4 2 8 -1</_>
        <_>37 8 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 12 2 -1</_>
        <_>28 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 2 2 6 -1</_>
        <_>28 2 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 8 1 -1</_>
        <_>20 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 6 2 -1</_>
        <_>18 7 3 1 2</_>
        <_>21 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 6 6 -1</_>
        <_>3 6 3 3 2</_>
        <_>6 9 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 3 2 -1</_>
        <_>15 4 1 2 2</_>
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
        <_>6 2 2 4 -1</_>
        <_>7 2 1 4 2</_>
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
        <_>14 2 8 8 -1</_>
        <_>14 2 4 4 2</_>
        <_>18 6 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 2 6 -1</_>
        <_>22 5 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 10 6 -1</_>
        <_>20 0 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 2 5 -1</_>
        <_>20 1 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 6 5 -1</_>
        <_>15 2 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 14 4 -1</_>
        <_>20 2 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 1 2 -1</_>
        <_>0 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 7 10 2 -1</_>
        <_>30 8 10 1 2</_>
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
        <_>8 4 7 2 -1</_>
        <_>8 5 7 1 2</_>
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
        <_>9 2 18 4 -1</_>
        <_>9 2 9 2 2</_>
        <_>18 4 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 24 2 -1</_>
        <_>19 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 21 2 -1</_>
        <_>17 8 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 2 2 -1</_>
        <_>10 7 2 1 2</_>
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
        <_>13 5 8 1 -1</_>
        <_>17 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 4 2 -1</_>
        <_>9 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 11 2 1 -1</_>
        <_>25 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 10 2 -1</_>
        <_>9 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 19 9 -1</_>
        <_>0 4 19 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 18 2 -1</_>
        <_>3 3 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 16 3 -1</_>
        <_>12 4 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 5 2 2 -1</_>
        <_>12 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 8 2 -1</_>
        <_>16 4 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 8 2 4 -1</_>
        <_>38 8 1 2 2</_>
        <_>39 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 14 4 -1</_>
        <_>23 4 7 2 2</_>
        <_>30 6 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 16 4 -1</_>
        <_>18 4 8 2 2</_>
        <_>26 6 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 3 3 -1</_>
        <_>16 10 3 1 2</_>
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
        <_>17 4 1 2 -1</_>
        <_>17 5 1 1 2</_>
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
        <_>21 6 19 2 -1</_>
        <_>21 7 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 1 2 -1</_>
        <_>18 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 3 4 -1</_>
        <_>2 6 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>39 6 1 6 -1</_>
        <_>39 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 12 11 -1</_>
        <_>26 0 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 10 4 -1</_>
        <_>28 1 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 6 2 -1</_>
        <_>7 7 3 1 2</_>
        <_>10 8 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 28 5 -1</_>
        <_>24 7 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 9 13 3 -1</_>
        <_>7 10 13 1 2</_>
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
        <_>0 3 2 8 -1</_>
        <_>0 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 12 6 -1</_>
        <_>1 0 6 3 2</_>
        <_>7 3 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 5 8 -1</_>
        <_>12 8 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 1 2 -1</_>
        <_>8 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 39 3 -1</_>
        <_>14 8 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 2 2 4 -1</_>
        <_>25 2 1 2 2</_>
        <_>26 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 9 4 -1</_>
        <_>9 3 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 1 3 -1</_>
        <_>25 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 4 3 -1</_>
        <_>19 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 8 4 -1</_>
        <_>17 0 4 2 2</_>
        <_>21 2 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 3 20 2 -1</_>
        <_>19 4 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 12 6 -1</_>
        <_>12 4 6 3 2</_>
        <_>18 7 6 3 2</_>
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
        <_>1 0 26 12 -1</_>
        <_>1 6 26 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 11 2 1 -1</_>
        <_>35 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 16 4 -1</_>
        <_>9 6 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 8 2 -1</_>
        <_>23 6 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 23 4 -1</_>
        <_>2 3 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 5 9 2 -1</_>
        <_>28 6 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 9 8 -1</_>
        <_>16 3 3 8 2</_>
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
        <_>17 9 7 2 -1</_>
        <_>17 10 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 2 2 -1</_>
        <_>6 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 15 8 -1</_>
        <_>21 4 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 1 2 -1</_>
        <_>7 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 2 2 -1</_>
        <_>9 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 1 6 -1</_>
        <_>18 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 21 2 -1</_>
        <_>19 10 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 3 1 -1</_>
        <_>25 2 1 1 2</_>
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
        <_>0 0 2 2 -1</_>
        <_>1 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 4 1 -1</_>
        <_>8 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 1 2 -1</_>
        <_>10 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 8 6 -1</_>
        <_>13 2 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 18 6 -1</_>
        <_>22 7 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 10 2 -1</_>
        <_>10 4 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 10 2 -1</_>
        <_>18 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 3 6 -1</_>
        <_>22 5 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 4 1 -1</_>
        <_>35 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 12 6 -1</_>
        <_>13 3 6 3 2</_>
        <_>19 6 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 1 2 -1</_>
        <_>10 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 5 12 -1</_>
        <_>6 6 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 4 1 -1</_>
        <_>17 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 10 7 -1</_>
        <_>13 1 5 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 7 8 -1</_>
        <_>18 8 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 6 2 -1</_>
        <_>19 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 1 2 -1</_>
        <_>19 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 15 10 -1</_>
        <_>23 2 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 4 3 -1</_>
        <_>1 3 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 18 8 -1</_>
        <_>8 0 9 4 2</_>
        <_>17 4 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 6 2 -1</_>
        <_>21 8 3 1 2</_>
        <_>24 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 28 2 -1</_>
        <_>26 0 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 30 4 -1</_>
        <_>7 8 15 2 2</_>
        <_>22 10 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 10 2 -1</_>
        <_>0 4 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 8 8 -1</_>
        <_>0 4 4 4 2</_>
        <_>4 8 4 4 2</_>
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
        <_>14 6 2 2 -1</_>
        <_>14 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 9 2 3 -1</_>
        <_>24 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 8 2 -1</_>
        <_>7 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 0 3 12 -1</_>
        <_>37 6 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 8 6 -1</_>
        <_>11 4 4 3 2</_>
        <_>15 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 23 2 -1</_>
        <_>15 11 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 6 -1</_>
        <_>2 4 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 4 5 -1</_>
        <_>6 3 2 5 2</_>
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
        <_>32 7 1 4 -1</_>
        <_>32 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 10 1 -1</_>
        <_>7 0 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 28 2 -1</_>
        <_>9 2 14 1 2</_>
        <_>23 3 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 28 2 -1</_>
        <_>20 4 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 3 2 -1</_>
        <_>14 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 13 2 -1</_>
        <_>26 8 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 9 12 2 -1</_>
        <_>32 9 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 0 12 10 -1</_>
        <_>24 5 12 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 2 3 -1</_>
        <_>27 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 14 8 -1</_>
        <_>9 0 7 4 2</_>
        <_>16 4 7 4 2</_>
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
        <_>9 11 2 1 -1</_>
        <_>10 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 6 1 -1</_>
        <_>14 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 26 4 -1</_>
        <_>13 3 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 26 6 -1</_>
        <_>13 4 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 8 11 2 -1</_>
        <_>24 9 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 4 1 2 -1</_>
        <_>24 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 34 12 -1</_>
        <_>1 6 34 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 1 12 -1</_>
        <_>9 6 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 6 8 -1</_>
        <_>13 1 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 4 2 -1</_>
        <_>11 3 4 1 2</_>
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
        <_>7 0 22 10 -1</_>
        <_>7 0 11 5 2</_>
        <_>18 5 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 4 2 -1</_>
        <_>24 5 2 2 2</_>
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
        <_>25 3 5 9 -1</_>
        <_>25 6 5 3 2</_>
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
        <_>34 5 1 2 -1</_>
        <_>34 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 6 7 -1</_>
        <_>16 1 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 1 2 4 -1</_>
        <_>25 1 1 2 2</_>
        <_>26 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 2 -1</_>
        <_>0 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 21 2 -1</_>
        <_>3 2 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 18 4 -1</_>
        <_>1 3 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 21 6 -1</_>
        <_>5 4 21 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 32 2 -1</_>
        <_>0 4 16 1 2</_>
        <_>16 5 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 3 2 -1</_>
        <_>22 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 36 4 -1</_>
        <_>1 6 36 2 2</_>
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
        <_>2 5 38 4 -1</_>
        <_>2 5 19 2 2</_>
        <_>21 7 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 9 12 2 -1</_>
        <_>15 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 8 4 -1</_>
        <_>4 5 4 2 2</_>
        <_>8 7 4 2 2</_>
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
        <_>14 0 3 8 -1</_>
        <_>15 0 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 15 11 -1</_>
        <_>19 0 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 27 4 -1</_>
        <_>9 1 9 4 2</_>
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
        <_>13 8 6 1 -1</_>
        <_>15 8 2 1 2</_>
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
        <_>22 1 6 2 -1</_>
        <_>22 1 3 1 2</_>
        <_>25 2 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 28 6 -1</_>
        <_>6 1 14 3 2</_>
        <_>20 4 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 2 2 -1</_>
        <_>25 4 1 1 2</_>
        <_>26 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 4 12 -1</_>
        <_>10 0 2 12 2</_>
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
        <_>15 3 20 2 -1</_>
        <_>15 4 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 3 9 -1</_>
        <_>9 4 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 2 2 -1</_>
        <_>19 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 6 4 -1</_>
        <_>20 5 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 19 10 -1</_>
        <_>7 5 19 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 1 2 -1</_>
        <_>26 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 28 9 -1</_>
        <_>15 1 14 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 12 8 -1</_>
        <_>6 1 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 5 2 3 -1</_>
        <_>36 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 3 6 6 -1</_>
        <_>32 3 3 3 2</_>
        <_>35 6 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 8 6 3 -1</_>
        <_>33 8 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 5 6 -1</_>
        <_>14 2 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 30 1 -1</_>
        <_>19 1 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 2 6 10 -1</_>
        <_>29 2 3 5 2</_>
        <_>32 7 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 14 1 -1</_>
        <_>27 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 12 2 -1</_>
        <_>18 11 12 1 2</_>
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
        <_>18 7 4 1 -1</_>
        <_>20 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 36 6 -1</_>
        <_>4 2 36 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 15 3 -1</_>
        <_>19 3 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 10 8 -1</_>
        <_>20 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 4 3 -1</_>
        <_>19 3 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 4 1 -1</_>
        <_>18 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 16 2 -1</_>
        <_>14 0 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 7 -1</_>
        <_>1 5 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 14 2 -1</_>
        <_>28 4 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 5 6 4 -1</_>
        <_>37 5 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 22 2 -1</_>
        <_>11 4 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 2 -1</_>
        <_>3 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 10 4 -1</_>
        <_>7 4 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 12 1 -1</_>
        <_>15 6 6 1 2</_>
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
        <_>27 1 10 9 -1</_>
        <_>32 1 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 24 1 -1</_>
        <_>16 0 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 6 1 -1</_>
        <_>13 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 20 3 -1</_>
        <_>29 8 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 10 10 -1</_>
        <_>22 7 10 5 2</_>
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
        <_>17 1 4 4 -1</_>
        <_>19 1 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 2 2 -1</_>
        <_>7 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 9 1 -1</_>
        <_>9 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 17 6 -1</_>
        <_>2 4 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 3 12 -1</_>
        <_>17 0 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 6 4 -1</_>
        <_>8 10 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 5 3 2 -1</_>
        <_>25 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 38 2 -1</_>
        <_>2 6 38 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 9 8 -1</_>
        <_>15 2 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 7 8 -1</_>
        <_>10 7 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 1 2 -1</_>
        <_>13 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>37 5 3 3 -1</_>
        <_>37 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 1 10 6 -1</_>
        <_>35 1 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 2 2 8 -1</_>
        <_>39 2 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 18 9 -1</_>
        <_>22 3 9 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 1 -1</_>
        <_>23 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 30 10 -1</_>
        <_>18 0 15 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 12 12 -1</_>
        <_>2 6 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 28 4 -1</_>
        <_>0 8 14 2 2</_>
        <_>14 10 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 14 2 -1</_>
        <_>2 9 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 4 10 -1</_>
        <_>6 0 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 7 12 -1</_>
        <_>33 6 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 12 7 -1</_>
        <_>6 5 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 28 1 -1</_>
        <_>16 1 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 26 9 -1</_>
        <_>7 5 26 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 29 2 -1</_>
        <_>6 1 29 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 15 2 -1</_>
        <_>4 5 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 12 -1</_>
        <_>2 6 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 22 2 -1</_>
        <_>3 6 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 1 2 -1</_>
        <_>13 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 29 6 -1</_>
        <_>11 2 29 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 3 3 -1</_>
        <_>14 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 18 9 -1</_>
        <_>10 0 9 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 3 2 -1</_>
        <_>13 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 12 1 -1</_>
        <_>17 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 1 2 -1</_>
        <_>22 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 1 4 -1</_>
        <_>22 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 2 2 -1</_>
        <_>12 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 10 15 2 -1</_>
        <_>30 10 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 22 9 -1</_>
        <_>28 1 11 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 5 2 6 -1</_>
        <_>38 7 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 3 3 -1</_>
        <_>2 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 1 2 5 -1</_>
        <_>25 1 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 4 4 -1</_>
        <_>19 3 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 4 1 -1</_>
        <_>27 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 30 4 -1</_>
        <_>22 0 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 4 4 -1</_>
        <_>21 1 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 16 7 -1</_>
        <_>10 0 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 2 2 -1</_>
        <_>9 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 8 1 -1</_>
        <_>6 1 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 4 1 -1</_>
        <_>7 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 3 8 9 -1</_>
        <_>35 3 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 2 -1</_>
        <_>1 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 1 8 2 -1</_>
        <_>36 1 4 2 2</_>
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
        <_>27 4 9 2 -1</_>
        <_>27 5 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 1 3 -1</_>
        <_>25 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 31 4 -1</_>
        <_>9 8 31 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 6 1 -1</_>
        <_>22 8 2 1 2</_>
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
        <_>9 1 26 6 -1</_>
        <_>9 1 13 3 2</_>
        <_>22 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 2 2 -1</_>
        <_>3 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 34 2 -1</_>
        <_>23 7 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 6 1 -1</_>
        <_>12 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 3 2 -1</_>
        <_>23 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 14 2 -1</_>
        <_>14 5 7 1 2</_>
        <_>21 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 11 8 -1</_>
        <_>12 4 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 11 2 -1</_>
        <_>9 4 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 2 2 -1</_>
        <_>20 4 1 1 2</_>
        <_>21 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 2 3 -1</_>
        <_>22 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 4 2 -1</_>
        <_>10 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 4 2 -1</_>
        <_>17 4 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 1 -1</_>
        <_>16 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 18 2 -1</_>
        <_>17 5 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 15 3 -1</_>
        <_>8 5 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 9 1 -1</_>
        <_>5 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 10 1 2 -1</_>
        <_>32 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 5 -1</_>
        <_>23 0 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>38 1 2 8 -1</_>
        <_>39 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 2 3 -1</_>
        <_>1 6 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 22 8 -1</_>
        <_>5 0 11 4 2</_>
        <_>16 4 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 16 3 -1</_>
        <_>31 0 8 3 2</_>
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
        <_>20 1 3 8 -1</_>
        <_>21 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 12 7 -1</_>
        <_>25 0 6 7 2</_>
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
        <_>3 8 17 4 -1</_>
        <_>3 10 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 0 2 5 -1</_>
        <_>32 0 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 1 6 -1</_>
        <_>0 9 1 3 2</_>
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
        <_>8 7 9 4 -1</_>
        <_>8 9 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 7 2 -1</_>
        <_>3 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 8 1 -1</_>
        <_>21 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 4 5 2 -1</_>
        <_>33 5 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 6 7 2 -1</_>
        <_>32 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 11 2 -1</_>
        <_>22 6 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 12 8 -1</_>
        <_>23 4 6 4 2</_>
        <_>29 8 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 1 13 6 -1</_>
        <_>27 4 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>35 0 2 2 -1</_>
        <_>35 0 1 1 2</_>
        <_>36 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 9 5 2 -1</_>
        <_>26 10 5 1 2</_>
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
        <_>7 6 2 2 -1</_>
        <_>7 6 1 1 2</_>
        <_>8 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 14 2 -1</_>
        <_>16 5 7 1 2</_>
        <_>23 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 26 11 -1</_>
        <_>13 1 13 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 15 4 -1</_>
        <_>1 7 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 2 2 -1</_>
        <_>22 4 1 1 2</_>
        <_>23 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 2 2 -1</_>
        <_>27 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>33 0 2 6 -1</_>
        <_>34 0 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 26 12 -1</_>
        <_>0 6 26 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 27 6 -1</_>
        <_>13 8 27 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>29 6 1 2 -1</_>
        <_>29 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 9 2 -1</_>
        <_>28 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 30 1 -1</_>
        <_>16 0 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 2 6 -1</_>
        <_>13 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 24 2 -1</_>
        <_>18 0 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 9 2 -1</_>
        <_>7 1 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 28 1 -1</_>
        <_>14 0 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>36 6 1 6 -1</_>
        <_>36 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 0 8 4 -1</_>
        <_>31 2 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 20 10 -1</_>
        <_>20 2 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 4 3 -1</_>
        <_>21 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 28 4 -1</_>
        <_>6 3 14 2 2</_>
        <_>20 5 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 11 9 1 -1</_>
        <_>34 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 4 2 -1</_>
        <_>5 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 29 3 -1</_>
        <_>7 7 29 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 3 1 -1</_>
        <_>3 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 21 5 -1</_>
        <_>7 4 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 4 1 -1</_>
        <_>25 2 2 1 2</_>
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
        <_>4 5 8 2 -1</_>
        <_>4 5 4 1 2</_>
        <_>8 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 10 6 -1</_>
        <_>23 6 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 39 3 -1</_>
        <_>13 6 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 2 3 -1</_>
        <_>29 6 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 16 10 -1</_>
        <_>20 5 16 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 3 2 -1</_>
        <_>22 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 7 6 -1</_>
        <_>14 2 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 6 10 3 -1</_>
        <_>31 6 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 8 1 2 -1</_>
        <_>30 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 2 -1</_>
        <_>14 4 2 1 2</_>
        <_>16 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 8 2 -1</_>
        <_>19 1 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 8 6 -1</_>
        <_>12 4 4 3 2</_>
        <_>16 7 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 3 2 -1</_>
        <_>9 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 6 1 -1</_>
        <_>14 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 6 8 -1</_>
        <_>11 4 3 4 2</_>
        <_>14 8 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 34 4 -1</_>
        <_>21 4 17 4 2</_>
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
        <_>13 2 12 2 -1</_>
        <_>13 3 12 1 2</_>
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
        <_>13 3 2 6 -1</_>
        <_>13 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 15 6 -1</_>
        <_>1 6 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 5 12 -1</_>
        <_>9 6 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 15 2 -1</_>
        <_>12 1 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 12 1 -1</_>
        <_>32 0 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 22 2 -1</_>
        <_>17 9 11 1 2</_>
        <_>28 10 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 7 2 -1</_>
        <_>18 10 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 24 2 -1</_>
        <_>13 9 24 1 2</_>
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
        <_>0 1 21 6 -1</_>
        <_>7 1 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 21 2 -1</_>
        <_>24 2 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 3 2 -1</_>
        <_>5 7 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 12 -1</_>
        <_>0 6 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 2 6 -1</_>
        <_>4 5 1 3 2</_>
        <_>5 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 10 5 -1</_>
        <_>19 7 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 4 1 -1</_>
        <_>21 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 14 1 -1</_>
        <_>10 2 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 8 10 -1</_>
        <_>0 5 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 30 2 -1</_>
        <_>15 7 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 10 2 -1</_>
        <_>11 9 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 12 2 -1</_>
        <_>6 9 4 2 2</_>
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
        <_>21 5 14 2 -1</_>
        <_>21 5 7 1 2</_>
        <_>28 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 2 2 -1</_>
        <_>24 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 24 9 -1</_>
        <_>25 2 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 14 1 -1</_>
        <_>10 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 12 2 -1</_>
        <_>27 4 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 3 3 -1</_>
        <_>15 4 1 3 2</_>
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
        <_>0 4 2 6 -1</_>
        <_>1 4 1 6 2</_>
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
        <_>0 2 1 3 -1</_>
        <_>0 3 1 1 2</_>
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
        <_>7 6 5 6 -1</_>
        <_>7 9 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 1 2 -1</_>
        <_>21 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 22 1 -1</_>
        <_>15 4 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 3 2 -1</_>
        <_>19 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 3 1 -1</_>
        <_>12 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 1 6 -1</_>
        <_>14 6 1 2 2</_>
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
        <_>18 2 2 5 -1</_>
        <_>19 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 18 1 -1</_>
        <_>21 4 9 1 2</_>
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
        <_>29 2 11 3 -1</_>
        <_>29 3 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 21 1 -1</_>
        <_>21 3 7 1 2</_>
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
        <_>28 2 2 5 -1</_>
        <_>29 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 6 4 -1</_>
        <_>25 6 3 4 2</_>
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
        <_>12 7 4 2 -1</_>
        <_>12 8 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 14 2 -1</_>
        <_>12 7 7 1 2</_>
        <_>19 8 7 1 2</_>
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
        <_>38 0 2 4 -1</_>
        <_>38 0 1 2 2</_>
        <_>39 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>30 3 10 3 -1</_>
        <_>35 3 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 32 6 -1</_>
        <_>16 1 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 4 8 -1</_>
        <_>15 0 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 1 2 -1</_>
        <_>4 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 6 4 -1</_>
        <_>16 3 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 6 6 2 -1</_>
        <_>21 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 17 3 -1</_>
        <_>0 4 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 30 4 -1</_>
        <_>9 1 15 2 2</_>
        <_>24 3 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 18 11 -1</_>
        <_>18 0 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 15 3 -1</_>
        <_>6 4 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 4 2 -1</_>
        <_>11 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 2 1 -1</_>
        <_>11 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 27 1 -1</_>
        <_>13 11 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 4 2 3 -1</_>
        <_>26 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 1 2 -1</_>
        <_>8 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 0 3 9 -1</_>
        <_>25 3 3 3 2</_>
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
        <_>23 6 15 1 -1</_>
        <_>28 6 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 1 2 -1</_>
        <_>2 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 6 1 -1</_>
        <_>8 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 15 2 -1</_>
        <_>14 10 15 1 2</_>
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
        <_>23 4 2 1 -1</_>
        <_>24 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 10 8 -1</_>
        <_>0 6 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 4 2 -1</_>
        <_>5 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 2 2 -1</_>
        <_>4 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 22 5 -1</_>
        <_>12 2 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 3 8 -1</_>
        <_>20 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>34 5 4 2 -1</_>
        <_>34 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 38 8 -1</_>
        <_>1 1 19 4 2</_>
        <_>20 5 19 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 10 4 -1</_>
        <_>19 8 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 14 2 -1</_>
        <_>9 2 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 17 6 -1</_>
        <_>11 3 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 10 4 -1</_>
        <_>18 8 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 12 3 -1</_>
        <_>7 5 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 4 -1</_>
        <_>22 6 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 2 2 -1</_>
        <_>7 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 1 2 2 -1</_>
        <_>26 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 30 2 -1</_>
        <_>19 0 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 18 1 -1</_>
        <_>20 0 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 4 2 -1</_>
        <_>4 6 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 10 8 2 -1</_>
        <_>36 10 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 2 8 10 -1</_>
        <_>27 2 4 5 2</_>
        <_>31 7 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 14 1 -1</_>
        <_>30 2 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 14 6 -1</_>
        <_>11 3 7 3 2</_>
        <_>18 6 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 30 2 -1</_>
        <_>1 5 15 1 2</_>
        <_>16 6 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 32 4 -1</_>
        <_>7 6 32 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 14 10 -1</_>
        <_>21 5 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 20 1 -1</_>
        <_>27 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 6 2 -1</_>
        <_>4 9 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 3 2 -1</_>
        <_>16 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 6 11 6 -1</_>
        <_>28 8 11 2 2</_>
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
        <_>15 0 5 10 -1</_>
        <_>15 5 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 2 2 -1</_>
        <_>20 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 8 2 -1</_>
        <_>17 5 4 1 2</_>
        <_>21 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 2 2 -1</_>
        <_>11 7 1 1 2</_>
        <_>12 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 11 2 -1</_>
        <_>4 7 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 20 6 -1</_>
        <_>7 4 10 3 2</_>
        <_>17 7 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 18 5 -1</_>
        <_>12 1 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 0 8 6 -1</_>
        <_>27 0 4 3 2</_>
        <_>31 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 38 5 -1</_>
        <_>19 7 19 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 2 10 5 -1</_>
        <_>31 2 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 4 8 -1</_>
        <_>10 2 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 6 7 -1</_>
        <_>8 2 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>31 7 4 3 -1</_>
        <_>33 7 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 1 3 -1</_>
        <_>17 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 4 -1</_>
        <_>11 6 1 2 2</_>
        <_>12 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 2 4 -1</_>
        <_>11 5 1 2 2</_>
        <_>12 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>32 0 6 2 -1</_>
        <_>32 0 3 1 2</_>
        <_>35 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>28 3 3 5 -1</_>
        <_>29 3 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 3 3 5 -1</_>
        <_>20 3 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
