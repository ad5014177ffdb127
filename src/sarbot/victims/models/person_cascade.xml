<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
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
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.21359718</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.0673030466</internalNodes>
          <leafValues>-0.806678593 0.476050138</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.0120603833</internalNodes>
          <leafValues>-0.53892535 0.292828381</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0756402314</internalNodes>
          <leafValues>-0.913845003 0.132996783</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.47276044</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 -0.0593237467</internalNodes>
          <leafValues>0.358726472 -0.60470438</leafValues></_>
        <_>
          <internalNodes>0 -1 4 0.0127955396</internalNodes>
          <leafValues>-0.507481754 0.320254236</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00846231356</internalNodes>
          <leafValues>0.317057461 -0.342388511</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.0539020449</internalNodes>
          <leafValues>-0.384366125 0.220154628</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.0135969073</internalNodes>
          <leafValues>-0.14249967 0.510413766</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.00472963974</internalNodes>
          <leafValues>0.486611009 -0.139929265</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.0762604922</internalNodes>
          <leafValues>0.110143594 -0.625905454</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.138492659</internalNodes>
          <leafValues>-0.390647024 0.145252272</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.00236284873</internalNodes>
          <leafValues>-0.149203092 0.36882484</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.308433294</internalNodes>
          <leafValues>0.0735968053 -0.704442739</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00406077364</internalNodes>
          <leafValues>0.385371298 -0.134361267</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.00601353683</internalNodes>
          <leafValues>0.346190035 -0.134474203</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00526589621</internalNodes>
          <leafValues>-0.192012042 0.323858678</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.00183049287</internalNodes>
          <leafValues>0.152654797 -0.328688323</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.00714243203</internalNodes>
          <leafValues>-0.0974525586 0.557273209</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.312404186</internalNodes>
          <leafValues>0.0735883489 -0.611201823</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.787926912</internalNodes>
          <leafValues>-0.738577366 0.0485878922</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.441915244</internalNodes>
          <leafValues>-0.728315234 0.0518882573</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00336880493</internalNodes>
          <leafValues>0.443294615 -0.0933633745</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.54993033</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.0162125826</internalNodes>
          <leafValues>0.265201032 -0.432508081</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0476036184</internalNodes>
          <leafValues>-0.369192362 0.242741108</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0906434208</internalNodes>
          <leafValues>0.12300732 -0.56385231</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.00401237421</internalNodes>
          <leafValues>-0.189803138 0.374845713</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.0228216294</internalNodes>
          <leafValues>-0.260909647 0.229976088</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.00680679269</internalNodes>
          <leafValues>0.191731542 -0.260594279</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.0258416571</internalNodes>
          <leafValues>-0.57179451 0.0880190283</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.218558058</internalNodes>
          <leafValues>-0.720228672 0.0536289737</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.000969044515</internalNodes>
          <leafValues>0.332691461 -0.134752154</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.0476564616</internalNodes>
          <leafValues>-0.630226791 0.0729981661</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.0167025495</internalNodes>
          <leafValues>0.0357368216 -0.862455547</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.00374364993</internalNodes>
          <leafValues>0.305963665 -0.127210423</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.00235667359</internalNodes>
          <leafValues>-0.124883376 0.304476619</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.000172266591</internalNodes>
          <leafValues>0.151744828 -0.291207671</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00324932765</internalNodes>
          <leafValues>0.319851995 -0.130859554</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.000862471526</internalNodes>
          <leafValues>-0.108249895 0.30591768</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.0506126285</internalNodes>
          <leafValues>-0.322973192 0.106925569</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.155550912</internalNodes>
          <leafValues>-0.678540766 0.0565143116</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.000321261759</internalNodes>
          <leafValues>0.134356275 -0.246070296</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0314846411</internalNodes>
          <leafValues>-0.750385344 0.0411241315</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.0281865895</internalNodes>
          <leafValues>-0.0610972829 0.47213921</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.00312319724</internalNodes>
          <leafValues>0.354950905 -0.0770881101</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.0024466312</internalNodes>
          <leafValues>-0.0925238878 0.281969666</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0720547438</internalNodes>
          <leafValues>0.0635407045 -0.442995846</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.362054229</internalNodes>
          <leafValues>0.0341888703 -0.712264776</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.37584576</internalNodes>
          <leafValues>-0.726641774 0.0285605788</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.00480468525</internalNodes>
          <leafValues>-0.0618071556 0.419771552</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.0484159663</internalNodes>
          <leafValues>0.039164912 -0.663227856</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.526263714</internalNodes>
          <leafValues>-0.980998278 0.0175711159</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.0716390014</internalNodes>
          <leafValues>0.363485873 -0.0805900246</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.226891339</internalNodes>
          <leafValues>-0.223472327 0.108705863</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.00221501617</internalNodes>
          <leafValues>0.0388501771 -0.668335438</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00318846549</internalNodes>
          <leafValues>0.220098019 -0.107778914</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0549223348</internalNodes>
          <leafValues>0.0380514674 -0.575483918</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.0471889786</internalNodes>
          <leafValues>-0.0424316786 0.576054096</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.00330309756</internalNodes>
          <leafValues>0.2559793 -0.0805478171</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00452912878</internalNodes>
          <leafValues>-0.0921604931 0.275887191</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0753370151</internalNodes>
          <leafValues>0.586072028 -0.0340734459</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0265088193</internalNodes>
          <leafValues>-0.0805319473 0.262674809</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.006309947</internalNodes>
          <leafValues>-0.106881447 0.266346961</leafValues></_>
        <_>
          <internalNodes>0 -1 61 0.213241503</internalNodes>
          <leafValues>0.0305042714 -0.749084294</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.109214552</internalNodes>
          <leafValues>0.662702262 -0.0353378169</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.000828133081</internalNodes>
          <leafValues>-0.0892792046 0.237262979</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.05156596</internalNodes>
          <leafValues>0.028277358 -0.609117448</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.00867148582</internalNodes>
          <leafValues>-0.0481861085 0.387374997</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>69</maxWeakCount>
      <stageThreshold>-1.50137317</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 66 0.00878833421</internalNodes>
          <leafValues>-0.354914844 0.271503568</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.174852461</internalNodes>
          <leafValues>-0.381448805 0.181912139</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.0078596808</internalNodes>
          <leafValues>0.153352559 -0.338050455</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.109830275</internalNodes>
          <leafValues>0.0972034633 -0.504589975</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.0104645621</internalNodes>
          <leafValues>-0.111655593 0.374522358</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.0461982116</internalNodes>
          <leafValues>-0.562308371 0.0706831291</leafValues></_>
        <_>
          <internalNodes>0 -1 72 0.00251744245</internalNodes>
          <leafValues>-0.127967387 0.309965611</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.147385657</internalNodes>
          <leafValues>-0.579171181 0.0594956242</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00288063078</internalNodes>
          <leafValues>0.274299055 -0.127390698</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.00240883185</internalNodes>
          <leafValues>-0.146733299 0.259790808</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.00482217828</internalNodes>
          <leafValues>0.507094085 -0.0691725686</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -3.03778143e-05</internalNodes>
          <leafValues>0.140373334 -0.240672439</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.00313637825</internalNodes>
          <leafValues>0.289828986 -0.107290566</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.000856647734</internalNodes>
          <leafValues>0.264481723 -0.116395168</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.00303739216</internalNodes>
          <leafValues>0.292165071 -0.0993457064</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.0554929674</internalNodes>
          <leafValues>0.0455029532 -0.631756008</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.00712105352</internalNodes>
          <leafValues>-0.0838776305 0.354314804</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.224135831</internalNodes>
          <leafValues>-0.590346634 0.051515881</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.00276854332</internalNodes>
          <leafValues>-0.132345617 0.229410723</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.000195397792</internalNodes>
          <leafValues>0.122446813 -0.267986804</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0771493986</internalNodes>
          <leafValues>-0.519045651 0.0421302989</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.0518838614</internalNodes>
          <leafValues>-0.112320215 0.207210764</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.00165996619</internalNodes>
          <leafValues>0.066446349 -0.498695046</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.00546975899</internalNodes>
          <leafValues>0.547306836 -0.0489805453</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.00569435256</internalNodes>
          <leafValues>0.219439089 -0.0975108817</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.00279332185</internalNodes>
          <leafValues>-0.0527639315 0.429975331</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.226537853</internalNodes>
          <leafValues>-0.508351505 0.0431534685</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.0292474441</internalNodes>
          <leafValues>0.0642572194 -0.360594779</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.00354867917</internalNodes>
          <leafValues>-0.0670364872 0.325629324</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.00750764366</internalNodes>
          <leafValues>0.273217589 -0.076173611</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.00255137915</internalNodes>
          <leafValues>0.282071918 -0.0669625625</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.185898095</internalNodes>
          <leafValues>-0.115652628 0.175184041</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00439949753</internalNodes>
          <leafValues>0.0496795326 -0.423699379</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.0013642488</internalNodes>
          <leafValues>0.227082074 -0.0834391862</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.0020207311</internalNodes>
          <leafValues>-0.363967508 0.0572340041</leafValues></_>
        <_>
          <internalNodes>0 -1 101 0.00241631456</internalNodes>
          <leafValues>-0.105350122 0.205032393</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.00291481335</internalNodes>
          <leafValues>0.342964381 -0.0561621785</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -6.15713216e-05</internalNodes>
          <leafValues>-0.221229151 0.0912280679</leafValues></_>
        <_>
          <internalNodes>0 -1 104 0.0185419545</internalNodes>
          <leafValues>0.0275719762 -0.642549455</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.00179091771</internalNodes>
          <leafValues>-0.0789609104 0.257748604</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.0294653513</internalNodes>
          <leafValues>-0.0300759468 0.549353957</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.147133872</internalNodes>
          <leafValues>0.0308316685 -0.59809196</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.000145442871</internalNodes>
          <leafValues>-0.284057736 0.0536793247</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.702580094</internalNodes>
          <leafValues>-0.941802859 0.0156807303</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.240798831</internalNodes>
          <leafValues>0.0118791405 -0.934090734</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.0013108016</internalNodes>
          <leafValues>-0.0684481785 0.250293225</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.0378563926</internalNodes>
          <leafValues>-0.0832354203 0.19092606</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.0059720017</internalNodes>
          <leafValues>-0.0947979763 0.185504898</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0357135646</internalNodes>
          <leafValues>0.311438084 -0.0631529242</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00716669438</internalNodes>
          <leafValues>-0.259417951 0.0686363876</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0813605636</internalNodes>
          <leafValues>0.0201564319 -0.84026432</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.00339393527</internalNodes>
          <leafValues>-0.0361131541 0.522803247</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.0256539509</internalNodes>
          <leafValues>0.0215085223 -0.834010303</leafValues></_>
        <_>
          <internalNodes>0 -1 103 6.2232597e-05</internalNodes>
          <leafValues>0.0637696832 -0.238492534</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00180075876</internalNodes>
          <leafValues>0.236878529 -0.0692600384</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.0177242011</internalNodes>
          <leafValues>-0.62499088 0.0266917069</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.00565565564</internalNodes>
          <leafValues>0.140521154 -0.130094603</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.000246366253</internalNodes>
          <leafValues>-0.113955565 0.19141005</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.00895684399</internalNodes>
          <leafValues>-0.35445109 0.0471285135</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.0541414581</internalNodes>
          <leafValues>0.677815795 -0.0273305047</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.00461330963</internalNodes>
          <leafValues>-0.106749475 0.156611592</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0357106552</internalNodes>
          <leafValues>0.0350259095 -0.500128925</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.153212532</internalNodes>
          <leafValues>-0.91097331 0.0126747014</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00190969743</internalNodes>
          <leafValues>-0.0769603401 0.185140923</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0559089035</internalNodes>
          <leafValues>0.01793731 -0.78255707</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00271098316</internalNodes>
          <leafValues>0.113004886 -0.119816206</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.000915772165</internalNodes>
          <leafValues>-0.0734028071 0.20084247</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.0324358381</internalNodes>
          <leafValues>0.0214742702 -0.698958099</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.158463657</internalNodes>
          <leafValues>0.0202292465 -0.56356287</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>79</maxWeakCount>
      <stageThreshold>-1.40994847</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 134 -0.016601041</internalNodes>
          <leafValues>0.233014941 -0.301695496</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.318498552</internalNodes>
          <leafValues>-0.405775487 0.163894653</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.0109347301</internalNodes>
          <leafValues>-0.258630395 0.167876557</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.00147093553</internalNodes>
          <leafValues>-0.119914412 0.309250176</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0738741904</internalNodes>
          <leafValues>0.0888241976 -0.463107318</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.0212044735</internalNodes>
          <leafValues>0.362019002 -0.0985949337</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.00259865797</internalNodes>
          <leafValues>-0.141203806 0.240358859</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.295451403</internalNodes>
          <leafValues>-0.288973302 0.13620171</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.00241221651</internalNodes>
          <leafValues>0.296702236 -0.104109436</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00402205391</internalNodes>
          <leafValues>0.208666012 -0.151150927</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.00485494267</internalNodes>
          <leafValues>0.0549090803 -0.528486609</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.000503837888</internalNodes>
          <leafValues>0.106537506 -0.248330295</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.265225232</internalNodes>
          <leafValues>-0.736047506 0.0419764668</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.420879006</internalNodes>
          <leafValues>-0.593471229 0.037375208</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.0171806663</internalNodes>
          <leafValues>0.414104909 -0.0645626634</leafValues></_>
        <_>
          <internalNodes>0 -1 149 0.00495838281</internalNodes>
          <leafValues>-0.0891638994 0.279625356</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0289460048</internalNodes>
          <leafValues>-0.129876658 0.257923931</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00292710261</internalNodes>
          <leafValues>-0.119555406 0.201790243</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.0177916139</internalNodes>
          <leafValues>0.0659583211 -0.389900595</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.101979375</internalNodes>
          <leafValues>0.669634998 -0.0385325365</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00183214748</internalNodes>
          <leafValues>0.221989229 -0.111077257</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00805053674</internalNodes>
          <leafValues>0.252372921 -0.0921333432</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.122246929</internalNodes>
          <leafValues>-0.569093227 0.040954113</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.00161740917</internalNodes>
          <leafValues>-0.10771364 0.210724264</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.000646772329</internalNodes>
          <leafValues>0.21259585 -0.1025628</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.00577415293</internalNodes>
          <leafValues>0.0339372642 -0.698005915</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.0620538741</internalNodes>
          <leafValues>0.0378410369 -0.524874389</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.00245775422</internalNodes>
          <leafValues>-0.0749804676 0.269813925</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.0551485941</internalNodes>
          <leafValues>-0.538866401 0.0336931124</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.215784222</internalNodes>
          <leafValues>-0.480423033 0.034325961</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00230799126</internalNodes>
          <leafValues>-0.0565246493 0.319294661</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.00109286769</internalNodes>
          <leafValues>0.084082976 -0.199758902</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00126277434</internalNodes>
          <leafValues>0.213127911 -0.0810101256</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.00365230371</internalNodes>
          <leafValues>0.180784926 -0.0931083038</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.000972935348</internalNodes>
          <leafValues>-0.0394151472 0.391851217</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.285081208</internalNodes>
          <leafValues>0.0197035875 -0.8856107</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.00190149515</internalNodes>
          <leafValues>-0.0450704396 0.406939358</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.177966207</internalNodes>
          <leafValues>-0.135549411 0.136658743</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00354044605</internalNodes>
          <leafValues>-0.0995704681 0.174291015</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.00141092646</internalNodes>
          <leafValues>-0.0756172091 0.229697719</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.00149463117</internalNodes>
          <leafValues>0.0538374297 -0.289986283</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.0495295785</internalNodes>
          <leafValues>-0.688647866 0.023493154</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.016066825</internalNodes>
          <leafValues>0.459190428 -0.0377093181</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.193626881</internalNodes>
          <leafValues>0.629147291 -0.0224354677</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0095787812</internalNodes>
          <leafValues>0.220169917 -0.074834615</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.00221252721</internalNodes>
          <leafValues>-0.0613456257 0.262181342</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.965657055</internalNodes>
          <leafValues>-0.866495252 0.0197050218</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.000388826302</internalNodes>
          <leafValues>0.263087064 -0.0560102351</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0507529117</internalNodes>
          <leafValues>0.203100577 -0.071925059</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.034749072</internalNodes>
          <leafValues>0.161356434 -0.0858691856</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.00147906132</internalNodes>
          <leafValues>0.200657561 -0.072144486</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -3.26660011e-05</internalNodes>
          <leafValues>-0.178537264 0.0811307654</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0389075875</internalNodes>
          <leafValues>0.491482049 -0.0286914278</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.00578841241</internalNodes>
          <leafValues>0.19360663 -0.068050392</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00118505605</internalNodes>
          <leafValues>-0.0499003567 0.30054298</leafValues></_>
        <_>
          <internalNodes>0 -1 189 5.7958292e-05</internalNodes>
          <leafValues>0.0664598197 -0.224515572</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00962957367</internalNodes>
          <leafValues>-0.634105027 0.0207105689</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00496529974</internalNodes>
          <leafValues>0.0372558236 -0.370225191</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.000585466158</internalNodes>
          <leafValues>-0.0988907069 0.137969583</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.0287531875</internalNodes>
          <leafValues>-0.0843165815 0.184827</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00484441966</internalNodes>
          <leafValues>0.242430449 -0.0593625866</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.00309563149</internalNodes>
          <leafValues>-0.096175164 0.173190877</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.0100063104</internalNodes>
          <leafValues>-0.0723517239 0.191483036</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0419584587</internalNodes>
          <leafValues>0.0355388746 -0.396580875</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.000962818274</internalNodes>
          <leafValues>0.120268144 -0.11044772</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.000270929741</internalNodes>
          <leafValues>-0.0919924825 0.142239839</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.00916250423</internalNodes>
          <leafValues>-0.788182855 0.0168775339</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0276395492</internalNodes>
          <leafValues>0.04343291 -0.264194101</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00173292635</internalNodes>
          <leafValues>0.177470341 -0.0698998794</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.00571670802</internalNodes>
          <leafValues>0.166967064 -0.0753965527</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0165380612</internalNodes>
          <leafValues>0.288759261 -0.0447795913</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.00353380758</internalNodes>
          <leafValues>-0.30363816 0.0436283797</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.00187423965</internalNodes>
          <leafValues>-0.0188492835 0.683621943</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.0105788466</internalNodes>
          <leafValues>0.0366237089 -0.335185409</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.00154438487</internalNodes>
          <leafValues>0.193904281 -0.0638892725</leafValues></_>
        <_>
          <internalNodes>0 -1 209 0.0419374816</internalNodes>
          <leafValues>-0.0240044128 0.467625499</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.099556908</internalNodes>
          <leafValues>-0.267353475 0.0441865101</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.0367983654</internalNodes>
          <leafValues>0.258439839 -0.0542841926</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.00190923735</internalNodes>
          <leafValues>0.214121804 -0.0557690077</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.38020086</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 212 -0.0342888162</internalNodes>
          <leafValues>0.148278445 -0.373650432</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.0117394878</internalNodes>
          <leafValues>-0.346455812 0.140541092</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.00434396183</internalNodes>
          <leafValues>0.155561656 -0.197437257</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.000362222083</internalNodes>
          <leafValues>0.110792331 -0.246599644</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.0343893617</internalNodes>
          <leafValues>-0.543048561 0.0488906726</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00222521438</internalNodes>
          <leafValues>-0.103305347 0.294923574</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.174286455</internalNodes>
          <leafValues>0.089911893 -0.269394308</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.917558134</internalNodes>
          <leafValues>-0.572440088 0.0445928015</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.0251598228</internalNodes>
          <leafValues>-0.428806394 0.0554327779</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.00149890175</internalNodes>
          <leafValues>-0.0312762111 0.781632543</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.0233186614</internalNodes>
          <leafValues>-0.0626596361 0.326530665</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00275051245</internalNodes>
          <leafValues>0.250568449 -0.078383185</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.000522675517</internalNodes>
          <leafValues>-0.337625414 0.0603271835</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.328500956</internalNodes>
          <leafValues>0.0295276772 -0.649748147</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.00208562007</internalNodes>
          <leafValues>-0.0925832093 0.195210293</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.00549104763</internalNodes>
          <leafValues>-0.0965872929 0.199590161</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.0185882598</internalNodes>
          <leafValues>0.0262879301 -0.713236749</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.00366736157</internalNodes>
          <leafValues>0.209067062 -0.0797535554</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.290082216</internalNodes>
          <leafValues>-0.544092059 0.0313734822</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0308315326</internalNodes>
          <leafValues>-0.108461894 0.167019561</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.00313668698</internalNodes>
          <leafValues>0.0478537902 -0.418464541</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.00399245322</internalNodes>
          <leafValues>0.253168434 -0.0831678435</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.0100900047</internalNodes>
          <leafValues>0.034234006 -0.534553051</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.00992393866</internalNodes>
          <leafValues>0.380242974 -0.0502413772</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.00173852313</internalNodes>
          <leafValues>0.0434475727 -0.379269868</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.199474275</internalNodes>
          <leafValues>-0.0986840725 0.144124657</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0248147398</internalNodes>
          <leafValues>0.0558843464 -0.369342834</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.0760564804</internalNodes>
          <leafValues>-0.0418419167 0.367471993</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.00625170767</internalNodes>
          <leafValues>-0.0545781255 0.27642113</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.00118279876</internalNodes>
          <leafValues>0.170710921 -0.0853573084</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.204686314</internalNodes>
          <leafValues>-0.581937134 0.0262377467</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.162719592</internalNodes>
          <leafValues>0.460383743 -0.0341266952</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.017161319</internalNodes>
          <leafValues>0.321010679 -0.0468929559</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0411662981</internalNodes>
          <leafValues>-0.0883954391 0.169549346</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0257150922</internalNodes>
          <leafValues>0.0447435901 -0.404664636</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.575150728</internalNodes>
          <leafValues>0.6136446 -0.0264473334</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.00262835948</internalNodes>
          <leafValues>0.194459662 -0.0801268369</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.371094763</internalNodes>
          <leafValues>-0.0973708332 0.164475515</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.00839218125</internalNodes>
          <leafValues>-0.0975784212 0.160685837</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0031320909</internalNodes>
          <leafValues>0.2141065 -0.0747974664</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.0270770621</internalNodes>
          <leafValues>-0.474872112 0.0331744775</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.0473031849</internalNodes>
          <leafValues>0.0169801693 -0.762726963</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.41852504</internalNodes>
          <leafValues>0.0107576279 -0.890354216</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.081034109</internalNodes>
          <leafValues>-0.817235231 0.0110922251</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.057997223</internalNodes>
          <leafValues>-0.40979892 0.0270906929</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.0011864237</internalNodes>
          <leafValues>0.236683592 -0.0611546114</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.0600484125</internalNodes>
          <leafValues>0.0191872902 -0.670309126</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.00321393739</internalNodes>
          <leafValues>-0.075188674 0.191768393</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.0348996595</internalNodes>
          <leafValues>0.0195002947 -0.654986143</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.0166784003</internalNodes>
          <leafValues>-0.365303397 0.0317362398</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.00835342426</internalNodes>
          <leafValues>-0.0263563059 0.493107349</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.000127162231</internalNodes>
          <leafValues>0.0859935954 -0.146976247</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.0381378308</internalNodes>
          <leafValues>0.250973463 -0.0475221612</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00113948528</internalNodes>
          <leafValues>-0.0907895118 0.138739631</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.00154214725</internalNodes>
          <leafValues>0.288630605 -0.0433300659</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00498539116</internalNodes>
          <leafValues>-0.0775404051 0.157358602</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.00282985298</internalNodes>
          <leafValues>0.0302967802 -0.438062876</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.092177093</internalNodes>
          <leafValues>-0.790953696 0.0121096997</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.000796057167</internalNodes>
          <leafValues>-0.0176614299 0.762114346</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.000184940931</internalNodes>
          <leafValues>-0.157218561 0.0735226348</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.000839637592</internalNodes>
          <leafValues>0.149552479 -0.104090676</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.000375717413</internalNodes>
          <leafValues>-0.196117491 0.0794495568</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.00389463338</internalNodes>
          <leafValues>-0.0407584012 0.275048971</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0128166955</internalNodes>
          <leafValues>-0.822678089 0.0137113919</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.000986159546</internalNodes>
          <leafValues>0.120449319 -0.0923802108</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.000206850804</internalNodes>
          <leafValues>-0.0895593911 0.138909891</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.00137623923</internalNodes>
          <leafValues>0.0432547852 -0.34441337</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.0717650354</internalNodes>
          <leafValues>-0.133683845 0.0821299255</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.211396992</internalNodes>
          <leafValues>0.046300903 -0.272653878</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00316742947</internalNodes>
          <leafValues>0.136146367 -0.0905688107</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.00184788881</internalNodes>
          <leafValues>-0.0559085086 0.204126656</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.168063849</internalNodes>
          <leafValues>-0.0483419187 0.228044033</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.185743004</internalNodes>
          <leafValues>0.0313718244 -0.426785797</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0151485503</internalNodes>
          <leafValues>-0.0436859094 0.279756159</leafValues></_>
        <_>
          <internalNodes>0 -1 286 9.80064797e-05</internalNodes>
          <leafValues>0.0720014125 -0.174780607</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.00395577075</internalNodes>
          <leafValues>0.150200412 -0.0736376867</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.172023252</internalNodes>
          <leafValues>-0.440779209 0.0270005707</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00160918606</internalNodes>
          <leafValues>-0.0362225622 0.316132069</leafValues></_>
        <_>
          <internalNodes>0 -1 290 -0.0133076366</internalNodes>
          <leafValues>0.0140147377 -0.846789062</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.0132158436</internalNodes>
          <leafValues>0.012852557 -0.653248429</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.0107864644</internalNodes>
          <leafValues>-0.911059678 0.00868485961</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.14848724</internalNodes>
          <leafValues>-0.232802317 0.0388883315</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.000433253997</internalNodes>
          <leafValues>0.178130358 -0.0633794665</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0281269811</internalNodes>
          <leafValues>-0.0677571222 0.164518058</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.000865009672</internalNodes>
          <leafValues>0.0240627546 -0.512986124</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0103807421</internalNodes>
          <leafValues>0.294164062 -0.0396746434</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.000960303645</internalNodes>
          <leafValues>-0.0916612074 0.120242812</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0108041223</internalNodes>
          <leafValues>0.196808383 -0.0615690351</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.000132515415</internalNodes>
          <leafValues>-0.191236511 0.0519010797</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.460774422</internalNodes>
          <leafValues>-0.916109383 0.0104400432</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0120346136</internalNodes>
          <leafValues>-0.476159781 0.0177815221</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.00145032373</internalNodes>
          <leafValues>-0.0626214817 0.165667653</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.00250814599</internalNodes>
          <leafValues>0.128217697 -0.0835258588</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.00991676003</internalNodes>
          <leafValues>0.0131112365 -0.77229917</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0124902148</internalNodes>
          <leafValues>-0.0193098132 0.610767245</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.225291908</internalNodes>
          <leafValues>-0.437174797 0.0246372316</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.142396659</internalNodes>
          <leafValues>0.71962744 -0.0161350649</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.0551147349</internalNodes>
          <leafValues>0.0201715752 -0.556806743</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.00917629339</internalNodes>
          <leafValues>-0.0551143885 0.195071906</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.0433856845</internalNodes>
          <leafValues>0.0442587622 -0.274147004</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.41537178</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 311 -0.00791478902</internalNodes>
          <leafValues>0.190390378 -0.299945772</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.00792630203</internalNodes>
          <leafValues>0.130339846 -0.360015333</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.0494979694</internalNodes>
          <leafValues>0.0591793023 -0.553921819</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.141083747</internalNodes>
          <leafValues>-0.163135797 0.184921816</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.00258068834</internalNodes>
          <leafValues>-0.114397198 0.236715794</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.00846252777</internalNodes>
          <leafValues>0.232057109 -0.101290457</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.00423382223</internalNodes>
          <leafValues>0.0489166267 -0.470732659</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.000340223429</internalNodes>
          <leafValues>0.0803487077 -0.25863108</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.00114673609</internalNodes>
          <leafValues>-0.106044315 0.203535721</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.0113985715</internalNodes>
          <leafValues>-0.48323375 0.0444782898</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.0723177716</internalNodes>
          <leafValues>0.737604082 -0.0282553229</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.372179091</internalNodes>
          <leafValues>-0.357199639 0.0655672103</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.0348183736</internalNodes>
          <leafValues>0.0488663651 -0.342960089</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.000337906298</internalNodes>
          <leafValues>-0.0295875277 0.602544725</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.0141812675</internalNodes>
          <leafValues>0.027009489 -0.691048265</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.00354676321</internalNodes>
          <leafValues>-0.0796410963 0.17952317</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0581957921</internalNodes>
          <leafValues>0.0246472061 -0.592666924</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.00916744396</internalNodes>
          <leafValues>-0.0585891195 0.265790105</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.00584230199</internalNodes>
          <leafValues>0.228584021 -0.0594902672</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.00896621309</internalNodes>
          <leafValues>-0.0968791768 0.171293676</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.0116467159</internalNodes>
          <leafValues>-0.336568087 0.0581518859</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.536368132</internalNodes>
          <leafValues>0.578901529 -0.0279888529</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.00184195512</internalNodes>
          <leafValues>0.150658578 -0.0931739211</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.0286046639</internalNodes>
          <leafValues>-0.641823769 0.0226161126</leafValues></_>
        <_>
          <internalNodes>0 -1 335 0.00176031748</internalNodes>
          <leafValues>-0.0618724748 0.238028005</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.000375951466</internalNodes>
          <leafValues>0.0756295398 -0.184376612</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.828012347</internalNodes>
          <leafValues>-0.685304523 0.0199010447</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.0017670868</internalNodes>
          <leafValues>-0.0418673083 0.348062605</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.00331873167</internalNodes>
          <leafValues>-0.0403748527 0.323717892</leafValues></_>
        <_>
          <internalNodes>0 -1 340 0</internalNodes>
          <leafValues>0.0972389951 -0.148875594</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.255581081</internalNodes>
          <leafValues>0.269701451 -0.0504421927</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00413214788</internalNodes>
          <leafValues>0.0406609662 -0.394878089</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.0256467313</internalNodes>
          <leafValues>0.0211684629 -0.601006746</leafValues></_>
        <_>
          <internalNodes>0 -1 344 0.0166313872</internalNodes>
          <leafValues>-0.126774922 0.0993693173</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.240137786</internalNodes>
          <leafValues>-0.0560472943 0.278779924</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.00538654299</internalNodes>
          <leafValues>0.023753738 -0.538619876</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.000893323566</internalNodes>
          <leafValues>0.134049177 -0.0944263563</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.0217251107</internalNodes>
          <leafValues>0.229409873 -0.0519507714</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.0241700821</internalNodes>
          <leafValues>-0.0253518596 0.441480488</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.00697621517</internalNodes>
          <leafValues>0.21671851 -0.0553470217</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.00798556954</internalNodes>
          <leafValues>0.316955239 -0.0372103155</leafValues></_>
        <_>
          <internalNodes>0 -1 352 2.69753054e-05</internalNodes>
          <leafValues>0.0850303397 -0.149885267</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00313653541</internalNodes>
          <leafValues>0.195485398 -0.0600057766</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.00755330594</internalNodes>
          <leafValues>-0.0666975677 0.181976676</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.0685875714</internalNodes>
          <leafValues>0.0217593014 -0.536368549</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.0402113125</internalNodes>
          <leafValues>0.269837797 -0.0484090112</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0162046477</internalNodes>
          <leafValues>-0.477408737 0.0250076018</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00110074913</internalNodes>
          <leafValues>-0.0246107541 0.460654348</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0260519646</internalNodes>
          <leafValues>0.0165408906 -0.716226935</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.00178308063</internalNodes>
          <leafValues>-0.0417925082 0.262396514</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.015421249</internalNodes>
          <leafValues>0.401668072 -0.0256005768</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.0503426045</internalNodes>
          <leafValues>0.024342943 -0.453798205</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.00184603245</internalNodes>
          <leafValues>-0.0596655942 0.17247428</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.181181133</internalNodes>
          <leafValues>-0.114699796 0.105796456</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.897605121</internalNodes>
          <leafValues>0.180161893 -0.0768435076</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.00378061039</internalNodes>
          <leafValues>0.1734626 -0.068078123</leafValues></_>
        <_>
          <internalNodes>0 -1 367 -0.0182876028</internalNodes>
          <leafValues>-0.611877322 0.0184473023</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.00106040388</internalNodes>
          <leafValues>0.0192234032 -0.508864462</leafValues></_>
        <_>
          <internalNodes>0 -1 369 0.0768414214</internalNodes>
          <leafValues>-0.0270652007 0.429160863</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.00274519064</internalNodes>
          <leafValues>-0.0567287058 0.181366369</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.0216140393</internalNodes>
          <leafValues>-0.0758390576 0.153122842</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.00539526623</internalNodes>
          <leafValues>0.039571017 -0.324994266</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.01772644</internalNodes>
          <leafValues>0.0200424418 -0.478542417</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.00299821375</internalNodes>
          <leafValues>-0.0401447117 0.245196581</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.000134426635</internalNodes>
          <leafValues>0.0592118613 -0.162945822</leafValues></_>
        <_>
          <internalNodes>0 -1 376 -0.000659407699</internalNodes>
          <leafValues>0.141368404 -0.071074605</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -3.0692172e-05</internalNodes>
          <leafValues>-0.184196159 0.0727314577</leafValues></_>
        <_>
          <internalNodes>0 -1 377 8.27503754e-05</internalNodes>
          <leafValues>0.0515144691 -0.225047112</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.000662699167</internalNodes>
          <leafValues>-0.0810085684 0.16963473</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0148975477</internalNodes>
          <leafValues>-0.0326999314 0.328302324</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.00231084111</internalNodes>
          <leafValues>0.166885138 -0.0623863712</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.0400104746</internalNodes>
          <leafValues>-0.0812653825 0.14365156</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.133850604</internalNodes>
          <leafValues>-0.241966203 0.0461464971</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.00328855566</internalNodes>
          <leafValues>-0.0492017083 0.244804531</leafValues></_>
        <_>
          <internalNodes>0 -1 383 -0.000123341422</internalNodes>
          <leafValues>0.0875677913 -0.125688538</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.300301492</internalNodes>
          <leafValues>0.0134299966 -0.729494393</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.00142696477</internalNodes>
          <leafValues>-0.0733484924 0.129914358</leafValues></_>
        <_>
          <internalNodes>0 -1 386 9.6845084e-05</internalNodes>
          <leafValues>0.048554793 -0.199228093</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.00400188193</internalNodes>
          <leafValues>0.127136946 -0.0788575485</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00359262479</internalNodes>
          <leafValues>-0.0582380109 0.205784738</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.0252122283</internalNodes>
          <leafValues>-0.574600756 0.0161625892</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0706696585</internalNodes>
          <leafValues>-0.0918711871 0.0980037823</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.000264748174</internalNodes>
          <leafValues>-0.0160082337 0.601769686</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.00640653819</internalNodes>
          <leafValues>0.0199116077 -0.505777955</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.00124251691</internalNodes>
          <leafValues>0.0588171631 -0.157642171</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.00179495383</internalNodes>
          <leafValues>-0.0377770923 0.235462025</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.066447176</internalNodes>
          <leafValues>-0.591568828 0.0168903042</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.130104959</internalNodes>
          <leafValues>0.506913424 -0.0195437521</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.173708469</internalNodes>
          <leafValues>-0.157737508 0.0633602664</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.0539370514</internalNodes>
          <leafValues>0.342324108 -0.0292853676</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.730553508</internalNodes>
          <leafValues>0.253112763 -0.0374333151</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.0285570882</internalNodes>
          <leafValues>-0.563594222 0.0179469213</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.00137855741</internalNodes>
          <leafValues>-0.162566364 0.0542048514</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.000648336601</internalNodes>
          <leafValues>0.134727642 -0.0738182887</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.00339672389</internalNodes>
          <leafValues>-0.0591967329 0.168789387</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.089726001</internalNodes>
          <leafValues>0.0210023578 -0.427285224</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.0060686823</internalNodes>
          <leafValues>0.0218046885 -0.392032951</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.414666176</internalNodes>
          <leafValues>0.0167479496 -0.499657452</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.0310834721</internalNodes>
          <leafValues>-0.0370026641 0.258580983</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.00127045496</internalNodes>
          <leafValues>-0.0771452561 0.125363648</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.32198608</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 409 -0.0506104603</internalNodes>
          <leafValues>0.168988958 -0.314822733</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00653709564</internalNodes>
          <leafValues>-0.207648277 0.215163365</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.000258438231</internalNodes>
          <leafValues>0.0911320373 -0.270516127</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.010882196</internalNodes>
          <leafValues>-0.109772004 0.212824702</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.0152688101</internalNodes>
          <leafValues>-0.542212307 0.04530707</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.00322350953</internalNodes>
          <leafValues>0.248074234 -0.0800817013</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.00683203898</internalNodes>
          <leafValues>0.0811192021 -0.2077685</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.377122283</internalNodes>
          <leafValues>-0.714739263 0.0246930998</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.0181146674</internalNodes>
          <leafValues>-0.625431955 0.0203306768</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.00528875273</internalNodes>
          <leafValues>-0.0537170395 0.33182466</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0278983414</internalNodes>
          <leafValues>-0.0585858338 0.268695205</leafValues></_>
        <_>
          <internalNodes>0 -1 420 -0.0205682367</internalNodes>
          <leafValues>-0.0941954032 0.192597076</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.0183250606</internalNodes>
          <leafValues>0.0353713259 -0.588104725</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.0258533098</internalNodes>
          <leafValues>0.347373784 -0.0527321361</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.0259517804</internalNodes>
          <leafValues>-0.702757299 0.0221115258</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00139675196</internalNodes>
          <leafValues>0.155504972 -0.0933221355</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.0165529139</internalNodes>
          <leafValues>0.0371688157 -0.380256772</leafValues></_>
        <_>
          <internalNodes>0 -1 426 -0.00843446888</internalNodes>
          <leafValues>0.315907568 -0.052929163</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.0357583538</internalNodes>
          <leafValues>-0.0723680258 0.199884042</leafValues></_>
        <_>
          <internalNodes>0 -1 428 -0.0186236836</internalNodes>
          <leafValues>0.0487812236 -0.373822242</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.00492031313</internalNodes>
          <leafValues>0.253381073 -0.0660250634</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -9.70931287e-05</internalNodes>
          <leafValues>-0.212978706 0.0673542172</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00542507181</internalNodes>
          <leafValues>-0.0648802444 0.199536607</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.0116819218</internalNodes>
          <leafValues>0.0238573384 -0.54202038</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0370493121</internalNodes>
          <leafValues>-0.495725095 0.0240673404</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.0102981124</internalNodes>
          <leafValues>-0.784098566 0.0141714346</leafValues></_>
        <_>
          <internalNodes>0 -1 435 0.000754015869</internalNodes>
          <leafValues>-0.103090987 0.123422377</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.00038638711</internalNodes>
          <leafValues>0.145769283 -0.0855933726</leafValues></_>
        <_>
          <internalNodes>0 -1 437 0.262885243</internalNodes>
          <leafValues>0.0221029054 -0.516937852</leafValues></_>
        <_>
          <internalNodes>0 -1 438 -0.0337607116</internalNodes>
          <leafValues>-0.0814573392 0.142427087</leafValues></_>
        <_>
          <internalNodes>0 -1 439 0.0876178443</internalNodes>
          <leafValues>0.0233485084 -0.505231023</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.00819483213</internalNodes>
          <leafValues>-0.0781430602 0.192141905</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.00469628302</internalNodes>
          <leafValues>0.182231426 -0.0727647543</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0247635618</internalNodes>
          <leafValues>0.0339819416 -0.381384224</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.000426177401</internalNodes>
          <leafValues>0.17526041 -0.0694527403</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.00579322595</internalNodes>
          <leafValues>-0.108376242 0.121453047</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.00391501281</internalNodes>
          <leafValues>-0.100662813 0.123891145</leafValues></_>
        <_>
          <internalNodes>0 -1 446 -0.00132763421</internalNodes>
          <leafValues>-0.289825827 0.0429737903</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.0400539897</internalNodes>
          <leafValues>0.0324318372 -0.329927653</leafValues></_>
        <_>
          <internalNodes>0 -1 448 -0.0520543084</internalNodes>
          <leafValues>-0.344810545 0.0308998022</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.0548495501</internalNodes>
          <leafValues>0.615986109 -0.0215878114</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.00908685662</internalNodes>
          <leafValues>-0.0674189478 0.17288579</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.0124967173</internalNodes>
          <leafValues>0.0290882606 -0.35678947</leafValues></_>
        <_>
          <internalNodes>0 -1 452 0.00378481951</internalNodes>
          <leafValues>-0.0674569458 0.216146529</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.0607624575</internalNodes>
          <leafValues>0.263725728 -0.0416269191</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0730609298</internalNodes>
          <leafValues>-0.105205916 0.124346033</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.0023082972</internalNodes>
          <leafValues>0.194469199 -0.065521799</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.00333251967</internalNodes>
          <leafValues>0.0508657545 -0.267232776</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.0288359486</internalNodes>
          <leafValues>-0.0686061978 0.162458465</leafValues></_>
        <_>
          <internalNodes>0 -1 457 0.0102373455</internalNodes>
          <leafValues>-0.0411426686 0.271909982</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.00112531125</internalNodes>
          <leafValues>0.123692453 -0.0924034566</leafValues></_>
        <_>
          <internalNodes>0 -1 459 -0.626869678</internalNodes>
          <leafValues>-0.248799056 0.0448878147</leafValues></_>
        <_>
          <internalNodes>0 -1 460 -3.30936236e-05</internalNodes>
          <leafValues>-0.161754951 0.0755874217</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.000273690675</internalNodes>
          <leafValues>0.0438194014 -0.28792274</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.00941374246</internalNodes>
          <leafValues>-0.0241359379 0.47042194</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.00783529598</internalNodes>
          <leafValues>-0.0220196191 0.447907716</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.120335355</internalNodes>
          <leafValues>0.0492795594 -0.233158827</leafValues></_>
        <_>
          <internalNodes>0 -1 464 0.018807143</internalNodes>
          <leafValues>0.0156975575 -0.653832912</leafValues></_>
        <_>
          <internalNodes>0 -1 465 0.000412587775</internalNodes>
          <leafValues>-0.0660024807 0.163692608</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.000781173061</internalNodes>
          <leafValues>0.152534306 -0.069093965</leafValues></_>
        <_>
          <internalNodes>0 -1 467 -0.000952405506</internalNodes>
          <leafValues>-0.269952834 0.0379275046</leafValues></_>
        <_>
          <internalNodes>0 -1 468 0.0012640619</internalNodes>
          <leafValues>-0.0446740873 0.240214005</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.00571219437</internalNodes>
          <leafValues>0.204068646 -0.0464843698</leafValues></_>
        <_>
          <internalNodes>0 -1 470 0.0577025898</internalNodes>
          <leafValues>-0.0250982828 0.361981273</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.355284244</internalNodes>
          <leafValues>0.338124871 -0.0274389423</leafValues></_>
        <_>
          <internalNodes>0 -1 472 -0.00328686275</internalNodes>
          <leafValues>0.17958203 -0.0618335865</leafValues></_>
        <_>
          <internalNodes>0 -1 473 0.00188482041</internalNodes>
          <leafValues>-0.0655906722 0.166023254</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -5.62504902e-05</internalNodes>
          <leafValues>-0.0116468659 0.804161251</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.0161702819</internalNodes>
          <leafValues>0.0175084025 -0.625116765</leafValues></_>
        <_>
          <internalNodes>0 -1 476 -0.223168582</internalNodes>
          <leafValues>-0.143393695 0.0715072379</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0021706745</internalNodes>
          <leafValues>0.148226842 -0.0700951442</leafValues></_>
        <_>
          <internalNodes>0 -1 478 9.19766171e-05</internalNodes>
          <leafValues>-0.0818208829 0.120739795</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.000398301287</internalNodes>
          <leafValues>-0.162249282 0.0599208809</leafValues></_>
        <_>
          <internalNodes>0 -1 480 -0.00139517989</internalNodes>
          <leafValues>0.141882077 -0.0764106661</leafValues></_>
        <_>
          <internalNodes>0 -1 481 -9.04520275e-05</internalNodes>
          <leafValues>-0.157281861 0.0588552058</leafValues></_>
        <_>
          <internalNodes>0 -1 482 0.007119135</internalNodes>
          <leafValues>-0.0194690023 0.499425858</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.175638363</internalNodes>
          <leafValues>-0.698998034 0.0146574322</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.0173435956</internalNodes>
          <leafValues>0.0971420705 -0.099751018</leafValues></_>
        <_>
          <internalNodes>0 -1 485 -0.00155604573</internalNodes>
          <leafValues>0.174442813 -0.0571013726</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.00395781733</internalNodes>
          <leafValues>-0.0451388732 0.197488993</leafValues></_>
        <_>
          <internalNodes>0 -1 487 -3.16056357e-05</internalNodes>
          <leafValues>-0.14014256 0.0651012957</leafValues></_>
        <_>
          <internalNodes>0 -1 488 0.00866693445</internalNodes>
          <leafValues>-0.0179357026 0.534174323</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.000542417285</internalNodes>
          <leafValues>0.124440394 -0.0691946968</leafValues></_>
        <_>
          <internalNodes>0 -1 489 0.000494307838</internalNodes>
          <leafValues>-0.079158932 0.151985496</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -5.97039907e-05</internalNodes>
          <leafValues>-0.159503922 0.0663938224</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00190715143</internalNodes>
          <leafValues>-0.0137237953 0.685602903</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.000431752356</internalNodes>
          <leafValues>-0.121171065 0.0769290403</leafValues></_>
        <_>
          <internalNodes>0 -1 493 0.00769289676</internalNodes>
          <leafValues>-0.0622629151 0.148973942</leafValues></_>
        <_>
          <internalNodes>0 -1 494 -0.00512820575</internalNodes>
          <leafValues>0.276006818 -0.0387396179</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.121227056</internalNodes>
          <leafValues>-0.810632825 0.0120385047</leafValues></_>
        <_>
          <internalNodes>0 -1 496 -0.0170165412</internalNodes>
          <leafValues>-0.638621867 0.0114353821</leafValues></_>
        <_>
          <internalNodes>0 -1 497 0</internalNodes>
          <leafValues>0.115000941 -0.0867673531</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0133568551</internalNodes>
          <leafValues>-0.0182214379 0.498565882</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.00454563275</internalNodes>
          <leafValues>-0.267044842 0.0359331034</leafValues></_>
        <_>
          <internalNodes>0 -1 500 -0.0260030739</internalNodes>
          <leafValues>-0.48871091 0.0172620099</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.134830073</internalNodes>
          <leafValues>0.42023164 -0.0232848041</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.000511964841</internalNodes>
          <leafValues>0.118180372 -0.0754180476</leafValues></_>
        <_>
          <internalNodes>0 -1 503 -0.00946635008</internalNodes>
          <leafValues>-0.504278243 0.0190511905</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.052259706</internalNodes>
          <leafValues>0.0130739734 -0.635146916</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.000842812005</internalNodes>
          <leafValues>0.0148747405 -0.545043528</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.28107524</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 506 -0.0133198528</internalNodes>
          <leafValues>0.204190984 -0.271559954</leafValues></_>
        <_>
          <internalNodes>0 -1 507 -0.00649914891</internalNodes>
          <leafValues>0.184260398 -0.19324027</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00308046211</internalNodes>
          <leafValues>-0.106076449 0.236007273</leafValues></_>
        <_>
          <internalNodes>0 -1 509 0.026717484</internalNodes>
          <leafValues>0.0633650571 -0.490434945</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.00299399858</internalNodes>
          <leafValues>-0.104697146 0.27165693</leafValues></_>
        <_>
          <internalNodes>0 -1 511 -0.250308096</internalNodes>
          <leafValues>-0.618040442 0.0339702219</leafValues></_>
        <_>
          <internalNodes>0 -1 512 -0.000223655952</internalNodes>
          <leafValues>-0.0325241759 0.677431703</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.0526647009</internalNodes>
          <leafValues>-0.49284327 0.0405719243</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.00804202072</internalNodes>
          <leafValues>-0.0842084959 0.229035035</leafValues></_>
        <_>
          <internalNodes>0 -1 515 -0.0827159137</internalNodes>
          <leafValues>0.78903538 -0.0216613468</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.405685663</internalNodes>
          <leafValues>0.0255756695 -0.81695962</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.00167211914</internalNodes>
          <leafValues>-0.108237818 0.163962275</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.00569039676</internalNodes>
          <leafValues>0.207635731 -0.0829909146</leafValues></_>
        <_>
          <internalNodes>0 -1 519 0.00333162351</internalNodes>
          <leafValues>-0.116948888 0.160782188</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.00813517347</internalNodes>
          <leafValues>0.110991657 -0.173744425</leafValues></_>
        <_>
          <internalNodes>0 -1 521 -0.00185165741</internalNodes>
          <leafValues>0.0465497561 -0.357592076</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.0181819834</internalNodes>
          <leafValues>-0.112858161 0.160122111</leafValues></_>
        <_>
          <internalNodes>0 -1 523 0.00330676953</internalNodes>
          <leafValues>-0.0975480899 0.181308031</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.290362686</internalNodes>
          <leafValues>-0.714006484 0.0232565142</leafValues></_>
        <_>
          <internalNodes>0 -1 525 -2.55827599e-05</internalNodes>
          <leafValues>0.143622667 -0.108252585</leafValues></_>
        <_>
          <internalNodes>0 -1 526 0.00290555716</internalNodes>
          <leafValues>-0.0496325381 0.279218316</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.00298421667</internalNodes>
          <leafValues>-0.236367747 0.0631865785</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.00272970484</internalNodes>
          <leafValues>0.272287726 -0.0496871211</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -3.09312018e-05</internalNodes>
          <leafValues>0.0866087228 -0.149457932</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.000535560423</internalNodes>
          <leafValues>-0.076519303 0.163815603</leafValues></_>
        <_>
          <internalNodes>0 -1 530 -0.000337061385</internalNodes>
          <leafValues>0.176272258 -0.0975828022</leafValues></_>
        <_>
          <internalNodes>0 -1 531 0.00885469001</internalNodes>
          <leafValues>0.0414056219 -0.34815824</leafValues></_>
        <_>
          <internalNodes>0 -1 532 0.0707379878</internalNodes>
          <leafValues>0.024382038 -0.503152013</leafValues></_>
        <_>
          <internalNodes>0 -1 533 0.00165946526</internalNodes>
          <leafValues>-0.0790762827 0.165451631</leafValues></_>
        <_>
          <internalNodes>0 -1 534 -0.0600961857</internalNodes>
          <leafValues>-0.395326972 0.0333979316</leafValues></_>
        <_>
          <internalNodes>0 -1 535 0.00259094546</internalNodes>
          <leafValues>-0.0349462666 0.347000331</leafValues></_>
        <_>
          <internalNodes>0 -1 536 -0.00120141334</internalNodes>
          <leafValues>0.108985625 -0.116502367</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.00557514839</internalNodes>
          <leafValues>0.293711483 -0.0383235142</leafValues></_>
        <_>
          <internalNodes>0 -1 538 -0.106869116</internalNodes>
          <leafValues>0.0285546016 -0.414008558</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.165881217</internalNodes>
          <leafValues>-0.0762629434 0.163544744</leafValues></_>
        <_>
          <internalNodes>0 -1 540 -0.0229804777</internalNodes>
          <leafValues>0.0359174237 -0.397277921</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.0031119613</internalNodes>
          <leafValues>0.0380165428 -0.31051144</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.238070413</internalNodes>
          <leafValues>-0.104464844 0.13340728</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.106793284</internalNodes>
          <leafValues>0.525736034 -0.0214535706</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.158232778</internalNodes>
          <leafValues>0.606814325 -0.0166755114</leafValues></_>
        <_>
          <internalNodes>0 -1 545 0.00498996768</internalNodes>
          <leafValues>-0.028119199 0.390712887</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.0203794949</internalNodes>
          <leafValues>-0.64857769 0.0176483449</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.0018519999</internalNodes>
          <leafValues>0.0296412669 -0.342282951</leafValues></_>
        <_>
          <internalNodes>0 -1 548 -0.00144156173</internalNodes>
          <leafValues>0.170418128 -0.0613413565</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.0617681444</internalNodes>
          <leafValues>0.357087016 -0.0299965516</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.00146777579</internalNodes>
          <leafValues>0.169243619 -0.0620290451</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.00361784175</internalNodes>
          <leafValues>0.310119629 -0.0333542898</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0618213862</internalNodes>
          <leafValues>-0.0438776277 0.250130117</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.00082943344</internalNodes>
          <leafValues>0.134221122 -0.0743570328</leafValues></_>
        <_>
          <internalNodes>0 -1 554 -0.0028879079</internalNodes>
          <leafValues>0.20153369 -0.0497516617</leafValues></_>
        <_>
          <internalNodes>0 -1 555 -0.00182777329</internalNodes>
          <leafValues>0.0396383256 -0.268044055</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.0258653052</internalNodes>
          <leafValues>0.0120891947 -0.820953667</leafValues></_>
        <_>
          <internalNodes>0 -1 557 0.01113638</internalNodes>
          <leafValues>0.012350345 -0.601357579</leafValues></_>
        <_>
          <internalNodes>0 -1 558 0.00159359653</internalNodes>
          <leafValues>-0.0689880699 0.158675745</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.0221189074</internalNodes>
          <leafValues>-0.0762566254 0.122541621</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.019556772</internalNodes>
          <leafValues>-0.0666871443 0.16882512</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -0.0130559057</internalNodes>
          <leafValues>0.0164334718 -0.564577818</leafValues></_>
        <_>
          <internalNodes>0 -1 562 0.188120604</internalNodes>
          <leafValues>-0.013338929 0.761146784</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.00110863172</internalNodes>
          <leafValues>0.120406568 -0.0749798045</leafValues></_>
        <_>
          <internalNodes>0 -1 564 7.79957045e-05</internalNodes>
          <leafValues>-0.0849611685 0.121048108</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.000218260713</internalNodes>
          <leafValues>0.0468609855 -0.217608631</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.000324868422</internalNodes>
          <leafValues>-0.0728721321 0.134105653</leafValues></_>
        <_>
          <internalNodes>0 -1 566 3.33910793e-05</internalNodes>
          <leafValues>0.0593381114 -0.174836293</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.000779694994</internalNodes>
          <leafValues>-0.031360846 0.309324026</leafValues></_>
        <_>
          <internalNodes>0 -1 568 -0.000225273223</internalNodes>
          <leafValues>-0.151427731 0.062409889</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -0.000477521215</internalNodes>
          <leafValues>0.119385339 -0.0826234743</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.000314836449</internalNodes>
          <leafValues>0.0704321787 -0.139958233</leafValues></_>
        <_>
          <internalNodes>0 -1 571 0.00219600135</internalNodes>
          <leafValues>-0.0408253446 0.241512492</leafValues></_>
        <_>
          <internalNodes>0 -1 572 -0.00769170001</internalNodes>
          <leafValues>0.150837168 -0.0628788173</leafValues></_>
        <_>
          <internalNodes>0 -1 565 -8.66470582e-05</internalNodes>
          <leafValues>-0.171864778 0.0538587645</leafValues></_>
        <_>
          <internalNodes>0 -1 569 0.000446517312</internalNodes>
          <leafValues>-0.0597754903 0.184793115</leafValues></_>
        <_>
          <internalNodes>0 -1 573 0.00660346169</internalNodes>
          <leafValues>-0.0693480074 0.129607737</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.0106285438</internalNodes>
          <leafValues>-0.743995786 0.0125766816</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.000991645386</internalNodes>
          <leafValues>-0.0579604357 0.163843259</leafValues></_>
        <_>
          <internalNodes>0 -1 576 -0.0472376868</internalNodes>
          <leafValues>-0.622912586 0.0142104924</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -1.43603289</internalNodes>
          <leafValues>0.484393626 -0.02755991</leafValues></_>
        <_>
          <internalNodes>0 -1 578 -0.108698957</internalNodes>
          <leafValues>-0.179450586 0.054519508</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.0101494193</internalNodes>
          <leafValues>0.176253319 -0.0688406378</leafValues></_>
        <_>
          <internalNodes>0 -1 580 0.0184986349</internalNodes>
          <leafValues>-0.0239642896 0.368968278</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.259582847</internalNodes>
          <leafValues>0.06662976 -0.159735322</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.365584224</internalNodes>
          <leafValues>-0.0456981584 0.251155704</leafValues></_>
        <_>
          <internalNodes>0 -1 583 0.00590587035</internalNodes>
          <leafValues>-0.089604184 0.129265085</leafValues></_>
        <_>
          <internalNodes>0 -1 584 0.106519558</internalNodes>
          <leafValues>-0.0382598825 0.269090921</leafValues></_>
        <_>
          <internalNodes>0 -1 585 0.0319060311</internalNodes>
          <leafValues>0.0228782445 -0.421336561</leafValues></_>
        <_>
          <internalNodes>0 -1 586 0.00449236482</internalNodes>
          <leafValues>0.0125185465 -0.641576707</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.00304174563</internalNodes>
          <leafValues>-0.0352034196 0.2614021</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.000166411803</internalNodes>
          <leafValues>-0.142975628 0.0668771937</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -1.22230899</internalNodes>
          <leafValues>-0.6857391 0.012277279</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.699173093</internalNodes>
          <leafValues>0.186949164 -0.0490625054</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.0721128881</internalNodes>
          <leafValues>0.12580362 -0.0710360259</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.0100481156</internalNodes>
          <leafValues>0.239931196 -0.038137231</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.545732856</internalNodes>
          <leafValues>-0.812351167 0.0109594269</leafValues></_>
        <_>
          <internalNodes>0 -1 594 -0.00227749022</internalNodes>
          <leafValues>-0.0265109353 0.329161197</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.00126978802</internalNodes>
          <leafValues>-0.0368236899 0.224080354</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0.000145670812</internalNodes>
          <leafValues>0.0391077213 -0.212455899</leafValues></_>
        <_>
          <internalNodes>0 -1 597 0.0022345297</internalNodes>
          <leafValues>-0.0341241248 0.255870193</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.0064101126</internalNodes>
          <leafValues>-0.620081007 0.0147300418</leafValues></_>
        <_>
          <internalNodes>0 -1 599 0</internalNodes>
          <leafValues>0.0740205199 -0.114931963</leafValues></_>
        <_>
          <internalNodes>0 -1 600 -0.00218134373</internalNodes>
          <leafValues>0.159653887 -0.0532601774</leafValues></_>
        <_>
          <internalNodes>0 -1 601 0.00620605005</internalNodes>
          <leafValues>0.0183932949 -0.457801104</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.29321563</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 602 0.0126549322</internalNodes>
          <leafValues>-0.327192366 0.138142794</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.00859683566</internalNodes>
          <leafValues>0.10972061 -0.253436655</leafValues></_>
        <_>
          <internalNodes>0 -1 604 -0.0331664011</internalNodes>
          <leafValues>0.0466436148 -0.506014287</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.138223976</internalNodes>
          <leafValues>-0.131917551 0.155312419</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.0376557633</internalNodes>
          <leafValues>0.0478820689 -0.460643411</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.000691025867</internalNodes>
          <leafValues>-0.0336618312 0.593934953</leafValues></_>
        <_>
          <internalNodes>0 -1 608 -1.15131509</internalNodes>
          <leafValues>0.688151717 -0.0233759061</leafValues></_>
        <_>
          <internalNodes>0 -1 609 0.00013777503</internalNodes>
          <leafValues>0.058691673 -0.316296816</leafValues></_>
        <_>
          <internalNodes>0 -1 610 -0.00183092861</internalNodes>
          <leafValues>0.363174886 -0.0453096591</leafValues></_>
        <_>
          <internalNodes>0 -1 611 -0.164978817</internalNodes>
          <leafValues>-0.760225177 0.0234237611</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.000129598484</internalNodes>
          <leafValues>-0.0231948998 0.830052435</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -3.03650158e-05</internalNodes>
          <leafValues>-0.211949229 0.0748076737</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.0186342411</internalNodes>
          <leafValues>0.113200895 -0.147562489</leafValues></_>
        <_>
          <internalNodes>0 -1 614 0.000846991083</internalNodes>
          <leafValues>-0.0914941281 0.1663398</leafValues></_>
        <_>
          <internalNodes>0 -1 615 0.0182133168</internalNodes>
          <leafValues>0.0318986177 -0.480256498</leafValues></_>
        <_>
          <internalNodes>0 -1 616 -0.000236413704</internalNodes>
          <leafValues>-0.0254897792 0.640467465</leafValues></_>
        <_>
          <internalNodes>0 -1 617 0.0029983744</internalNodes>
          <leafValues>-0.0621396713 0.207945332</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.0207249075</internalNodes>
          <leafValues>0.36657083 -0.0481870845</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.000131389286</internalNodes>
          <leafValues>-0.0137638673 0.783462882</leafValues></_>
        <_>
          <internalNodes>0 -1 620 0.0071426155</internalNodes>
          <leafValues>-0.0400348417 0.293634087</leafValues></_>
        <_>
          <internalNodes>0 -1 621 3.45780863e-05</internalNodes>
          <leafValues>0.0672710985 -0.194079429</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -3.33803182e-05</internalNodes>
          <leafValues>-0.205531642 0.071489282</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.00167904422</internalNodes>
          <leafValues>-0.0523872934 0.245699137</leafValues></_>
        <_>
          <internalNodes>0 -1 623 0.00453698542</internalNodes>
          <leafValues>-0.0480318107 0.268423796</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.0011667466</internalNodes>
          <leafValues>0.20904994 -0.0586007796</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.0387732089</internalNodes>
          <leafValues>0.32127288 -0.0375849605</leafValues></_>
        <_>
          <internalNodes>0 -1 626 0.0211473852</internalNodes>
          <leafValues>-0.0358228199 0.344853401</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.000193496991</internalNodes>
          <leafValues>-0.222283646 0.0549022593</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00279215956</internalNodes>
          <leafValues>0.24304007 -0.0476025008</leafValues></_>
        <_>
          <internalNodes>0 -1 629 0.00189517462</internalNodes>
          <leafValues>-0.0365812555 0.305245787</leafValues></_>
        <_>
          <internalNodes>0 -1 630 -0.00990226492</internalNodes>
          <leafValues>-0.444904983 0.026407538</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.00294244941</internalNodes>
          <leafValues>0.221231788 -0.0527110621</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.00892800838</internalNodes>
          <leafValues>0.0436434522 -0.275223643</leafValues></_>
        <_>
          <internalNodes>0 -1 633 -7.5906908e-05</internalNodes>
          <leafValues>0.0743436888 -0.158107892</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0.148992732</internalNodes>
          <leafValues>0.0216969457 -0.544507921</leafValues></_>
        <_>
          <internalNodes>0 -1 634 -0.0926612765</internalNodes>
          <leafValues>-0.446198404 0.0241378881</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.00294306083</internalNodes>
          <leafValues>0.165780604 -0.0754606798</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -2.57237461e-05</internalNodes>
          <leafValues>0.093172431 -0.137474433</leafValues></_>
        <_>
          <internalNodes>0 -1 637 -0.00213315594</internalNodes>
          <leafValues>0.0292526428 -0.415868014</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.014103069</internalNodes>
          <leafValues>0.425555259 -0.0294025075</leafValues></_>
        <_>
          <internalNodes>0 -1 639 0.0555634424</internalNodes>
          <leafValues>0.0139184315 -0.863184869</leafValues></_>
        <_>
          <internalNodes>0 -1 640 -0.122240074</internalNodes>
          <leafValues>0.183147624 -0.0659052059</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.0246211328</internalNodes>
          <leafValues>-0.0975841358 0.151774541</leafValues></_>
        <_>
          <internalNodes>0 -1 642 0.00686632516</internalNodes>
          <leafValues>-0.0274772868 0.445814997</leafValues></_>
        <_>
          <internalNodes>0 -1 643 0.00177941564</internalNodes>
          <leafValues>-0.0400671996 0.265004486</leafValues></_>
        <_>
          <internalNodes>0 -1 644 0.0167522579</internalNodes>
          <leafValues>0.027836144 -0.434065908</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.00416450389</internalNodes>
          <leafValues>0.265993237 -0.0453704074</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.000292230921</internalNodes>
          <leafValues>-0.188528836 0.0629011914</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.00702826865</internalNodes>
          <leafValues>-0.101858318 0.106398962</leafValues></_>
        <_>
          <internalNodes>0 -1 648 0.00275348942</internalNodes>
          <leafValues>-0.0753571838 0.158981606</leafValues></_>
        <_>
          <internalNodes>0 -1 649 0.0044391593</internalNodes>
          <leafValues>-0.0734425187 0.168273255</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.920686305</internalNodes>
          <leafValues>-0.624866784 0.0190047789</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.114735112</internalNodes>
          <leafValues>0.0178941395 -0.541380286</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.057898283</internalNodes>
          <leafValues>-0.0598320365 0.241358742</leafValues></_>
        <_>
          <internalNodes>0 -1 653 -0.0753643513</internalNodes>
          <leafValues>0.269954503 -0.0463897288</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.641403735</internalNodes>
          <leafValues>-0.0537711047 0.197856903</leafValues></_>
        <_>
          <internalNodes>0 -1 655 0</internalNodes>
          <leafValues>0.0880964547 -0.130922139</leafValues></_>
        <_>
          <internalNodes>0 -1 656 0.00699179433</internalNodes>
          <leafValues>-0.0416074619 0.277807921</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.000147970408</internalNodes>
          <leafValues>-0.140618026 0.0826033056</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.000481090392</internalNodes>
          <leafValues>0.0961424187 -0.111580275</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.0402406603</internalNodes>
          <leafValues>-0.0283441842 0.406047106</leafValues></_>
        <_>
          <internalNodes>0 -1 660 -0.00381159736</internalNodes>
          <leafValues>0.20120655 -0.0528886765</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.00467477925</internalNodes>
          <leafValues>-0.0260617752 0.353225678</leafValues></_>
        <_>
          <internalNodes>0 -1 662 0.0276565831</internalNodes>
          <leafValues>0.0304012038 -0.325820923</leafValues></_>
        <_>
          <internalNodes>0 -1 663 0.00418780232</internalNodes>
          <leafValues>-0.041940704 0.308082223</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.00344033609</internalNodes>
          <leafValues>0.113070361 -0.0906235054</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.180437669</internalNodes>
          <leafValues>-0.358435869 0.027494831</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.0017403285</internalNodes>
          <leafValues>-0.0410982966 0.240779698</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -3.32819654e-05</internalNodes>
          <leafValues>-0.154070526 0.0597779229</leafValues></_>
        <_>
          <internalNodes>0 -1 668 0.00114298286</internalNodes>
          <leafValues>-0.0581187829 0.160789877</leafValues></_>
        <_>
          <internalNodes>0 -1 668 -0.000418951793</internalNodes>
          <leafValues>0.158749625 -0.0935881585</leafValues></_>
        <_>
          <internalNodes>0 -1 667 6.05899404e-05</internalNodes>
          <leafValues>0.0606106967 -0.242533535</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.0947804749</internalNodes>
          <leafValues>0.389931053 -0.0268796422</leafValues></_>
        <_>
          <internalNodes>0 -1 670 0.00023941847</internalNodes>
          <leafValues>-0.0633294508 0.155497849</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.000470059051</internalNodes>
          <leafValues>0.0930012465 -0.0991057381</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.0101158964</internalNodes>
          <leafValues>-0.573291719 0.0197251346</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.895587087</internalNodes>
          <leafValues>-0.667621374 0.0119124502</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -0.256859124</internalNodes>
          <leafValues>-0.437126189 0.0194393378</leafValues></_>
        <_>
          <internalNodes>0 -1 675 -0.00459029432</internalNodes>
          <leafValues>0.0116265118 -0.673130095</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.00715049822</internalNodes>
          <leafValues>-0.0442926362 0.211359918</leafValues></_>
        <_>
          <internalNodes>0 -1 677 -0.018867014</internalNodes>
          <leafValues>0.529530764 -0.0169409551</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.000751135522</internalNodes>
          <leafValues>0.128853709 -0.0683360025</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -9.61186379e-05</internalNodes>
          <leafValues>-0.201937839 0.0460395627</leafValues></_>
        <_>
          <internalNodes>0 -1 679 3.22845663e-05</internalNodes>
          <leafValues>0.0633296743 -0.210704088</leafValues></_>
        <_>
          <internalNodes>0 -1 680 0.000429216918</internalNodes>
          <leafValues>-0.0797043294 0.127427816</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.000517172506</internalNodes>
          <leafValues>0.160344988 -0.0715372488</leafValues></_>
        <_>
          <internalNodes>0 -1 681 6.26182227e-05</internalNodes>
          <leafValues>0.0568087883 -0.1581925</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.00240605604</internalNodes>
          <leafValues>0.271679282 -0.0348326787</leafValues></_>
        <_>
          <internalNodes>0 -1 683 0.00223312853</internalNodes>
          <leafValues>0.0184248611 -0.514352262</leafValues></_>
        <_>
          <internalNodes>0 -1 684 -0.0105407657</internalNodes>
          <leafValues>-0.0169331115 0.626383364</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.20762524</internalNodes>
          <leafValues>0.0360311382 -0.288688451</leafValues></_>
        <_>
          <internalNodes>0 -1 686 -0.000151918095</internalNodes>
          <leafValues>0.0908177197 -0.102979422</leafValues></_>
        <_>
          <internalNodes>0 -1 687 0.084148623</internalNodes>
          <leafValues>0.0285112262 -0.315932631</leafValues></_>
        <_>
          <internalNodes>0 -1 688 -0.0163652878</internalNodes>
          <leafValues>0.0218470953 -0.385247767</leafValues></_>
        <_>
          <internalNodes>0 -1 689 0.00676737726</internalNodes>
          <leafValues>-0.0520028621 0.179284796</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.518467546</internalNodes>
          <leafValues>-0.063018769 0.140609145</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.000828931516</internalNodes>
          <leafValues>-0.0622431822 0.141001001</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.0431865305</internalNodes>
          <leafValues>0.0125330361 -0.700366735</leafValues></_>
        <_>
          <internalNodes>0 -1 693 0.026377555</internalNodes>
          <leafValues>0.0109138554 -0.623156309</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.000966009684</internalNodes>
          <leafValues>-0.0529046319 0.149930179</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.35238016</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 695 0.0386049002</internalNodes>
          <leafValues>-0.196639508 0.222884476</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.0118902363</internalNodes>
          <leafValues>0.189549118 -0.141576305</leafValues></_>
        <_>
          <internalNodes>0 -1 697 -0.00236569531</internalNodes>
          <leafValues>0.0880480409 -0.283688813</leafValues></_>
        <_>
          <internalNodes>0 -1 698 -0.000101163561</internalNodes>
          <leafValues>-0.0249622706 0.776073635</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.00191361597</internalNodes>
          <leafValues>-0.0195893273 0.71568805</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.00627642125</internalNodes>
          <leafValues>-0.0913576037 0.188301697</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.0652887225</internalNodes>
          <leafValues>0.337035239 -0.0594096929</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -0.98675108</internalNodes>
          <leafValues>0.629787445 -0.0255315118</leafValues></_>
        <_>
          <internalNodes>0 -1 703 0.000480694114</internalNodes>
          <leafValues>0.0341343991 -0.522569835</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.00140029448</internalNodes>
          <leafValues>0.164916441 -0.0970848873</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0253327563</internalNodes>
          <leafValues>-0.115861841 0.15522933</leafValues></_>
        <_>
          <internalNodes>0 -1 706 -0.0287979171</internalNodes>
          <leafValues>0.0508039817 -0.409246087</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -4.62241442e-05</internalNodes>
          <leafValues>0.0902503654 -0.157449096</leafValues></_>
        <_>
          <internalNodes>0 -1 708 -0.21274209</internalNodes>
          <leafValues>-0.554172814 0.0227912534</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.00848879851</internalNodes>
          <leafValues>-0.607681334 0.0191703457</leafValues></_>
        <_>
          <internalNodes>0 -1 710 -0.00313624716</internalNodes>
          <leafValues>0.0343443602 -0.352392286</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.0198660009</internalNodes>
          <leafValues>-0.1030479 0.158784181</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.00292320549</internalNodes>
          <leafValues>0.392937303 -0.0364359617</leafValues></_>
        <_>
          <internalNodes>0 -1 713 -0.00108346599</internalNodes>
          <leafValues>0.145199522 -0.0911020413</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.000840092427</internalNodes>
          <leafValues>-0.0791624263 0.161437497</leafValues></_>
        <_>
          <internalNodes>0 -1 715 -0.00918167084</internalNodes>
          <leafValues>-0.547762156 0.0238315761</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.0640467778</internalNodes>
          <leafValues>0.368378907 -0.0357971452</leafValues></_>
        <_>
          <internalNodes>0 -1 717 0.00158936204</internalNodes>
          <leafValues>-0.0580096506 0.189403415</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.000299288426</internalNodes>
          <leafValues>0.0680182278 -0.171118855</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.00275342818</internalNodes>
          <leafValues>0.0268805139 -0.441064358</leafValues></_>
        <_>
          <internalNodes>0 -1 720 -0.0230576713</internalNodes>
          <leafValues>-0.616776526 0.0164061654</leafValues></_>
        <_>
          <internalNodes>0 -1 721 -0.0510741547</internalNodes>
          <leafValues>0.50145787 -0.0248517245</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.000234422536</internalNodes>
          <leafValues>0.156951398 -0.0799606591</leafValues></_>
        <_>
          <internalNodes>0 -1 723 2.67432606e-05</internalNodes>
          <leafValues>0.0695892796 -0.165395081</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.0149844745</internalNodes>
          <leafValues>0.181383863 -0.058589343</leafValues></_>
        <_>
          <internalNodes>0 -1 725 0.00648005586</internalNodes>
          <leafValues>-0.0598782934 0.178786561</leafValues></_>
        <_>
          <internalNodes>0 -1 726 0.00198572106</internalNodes>
          <leafValues>-0.0884556919 0.128434449</leafValues></_>
        <_>
          <internalNodes>0 -1 727 -0.00304415356</internalNodes>
          <leafValues>-0.284726381 0.0377431773</leafValues></_>
        <_>
          <internalNodes>0 -1 728 0.046714291</internalNodes>
          <leafValues>-0.0239110291 0.429686755</leafValues></_>
        <_>
          <internalNodes>0 -1 729 5.97666767e-05</internalNodes>
          <leafValues>0.0523442104 -0.19597286</leafValues></_>
        <_>
          <internalNodes>0 -1 730 0.0785497874</internalNodes>
          <leafValues>-0.0326296911 0.354382157</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.264428616</internalNodes>
          <leafValues>-0.0699500442 0.139906868</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.108395696</internalNodes>
          <leafValues>0.0449790098 -0.236335382</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.0168306809</internalNodes>
          <leafValues>0.1578089 -0.0712069124</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.22113122</internalNodes>
          <leafValues>0.450021356 -0.0228301957</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.117795691</internalNodes>
          <leafValues>0.351716757 -0.0289995372</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.000480916089</internalNodes>
          <leafValues>0.177699819 -0.0608193055</leafValues></_>
        <_>
          <internalNodes>0 -1 737 0.00179234124</internalNodes>
          <leafValues>-0.0609222017 0.167808667</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.00244371407</internalNodes>
          <leafValues>-0.0223950259 0.472923219</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.135304362</internalNodes>
          <leafValues>0.275353402 -0.0363863669</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.0328947678</internalNodes>
          <leafValues>-0.0975390896 0.106010117</leafValues></_>
        <_>
          <internalNodes>0 -1 741 -0.11239931</internalNodes>
          <leafValues>-0.544101 0.0184206143</leafValues></_>
        <_>
          <internalNodes>0 -1 742 0.00566608645</internalNodes>
          <leafValues>-0.0485463217 0.220200047</leafValues></_>
        <_>
          <internalNodes>0 -1 743 -0.000927745306</internalNodes>
          <leafValues>0.121757425 -0.0894809216</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.000150359381</internalNodes>
          <leafValues>0.0362987071 -0.246512413</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.000855428632</internalNodes>
          <leafValues>0.122137189 -0.0799098462</leafValues></_>
        <_>
          <internalNodes>0 -1 746 -6.16204779e-05</internalNodes>
          <leafValues>-0.164656296 0.0617861822</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.0076265214</internalNodes>
          <leafValues>-0.0784692541 0.13502945</leafValues></_>
        <_>
          <internalNodes>0 -1 748 0.0115904594</internalNodes>
          <leafValues>0.030378148 -0.302946597</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.0641660541</internalNodes>
          <leafValues>-0.0892316625 0.102101587</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.00195435854</internalNodes>
          <leafValues>0.132757023 -0.0718531162</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.184806764</internalNodes>
          <leafValues>-0.0831717029 0.11236912</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.116048969</internalNodes>
          <leafValues>0.307446271 -0.0342316814</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.0675089583</internalNodes>
          <leafValues>-0.207648933 0.047584869</leafValues></_>
        <_>
          <internalNodes>0 -1 745 0.000924580148</internalNodes>
          <leafValues>-0.0546026453 0.188480407</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.000704185339</internalNodes>
          <leafValues>0.129909068 -0.0695586056</leafValues></_>
        <_>
          <internalNodes>0 -1 755 2.70317851e-05</internalNodes>
          <leafValues>0.0602093711 -0.143335477</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0024301568</internalNodes>
          <leafValues>-0.0403842814 0.233282551</leafValues></_>
        <_>
          <internalNodes>0 -1 729 -9.23794723e-05</internalNodes>
          <leafValues>-0.194223598 0.0464066789</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.00285903877</internalNodes>
          <leafValues>0.152866632 -0.0608323216</leafValues></_>
        <_>
          <internalNodes>0 -1 758 0.00133599096</internalNodes>
          <leafValues>-0.0384520218 0.217003599</leafValues></_>
        <_>
          <internalNodes>0 -1 759 -0.00250901654</internalNodes>
          <leafValues>0.148162216 -0.0645090714</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.0459240973</internalNodes>
          <leafValues>-0.492673486 0.0170443691</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.0145230144</internalNodes>
          <leafValues>0.323945194 -0.0273713768</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.000919394894</internalNodes>
          <leafValues>-0.0669229999 0.125650123</leafValues></_>
        <_>
          <internalNodes>0 -1 763 -0.00696921069</internalNodes>
          <leafValues>0.344022185 -0.0245068278</leafValues></_>
        <_>
          <internalNodes>0 -1 764 2.64585833e-05</internalNodes>
          <leafValues>0.0577322468 -0.150453314</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.094852291</internalNodes>
          <leafValues>0.0120364996 -0.644258678</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -7.86864839e-05</internalNodes>
          <leafValues>-0.0130419787 0.739776611</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.0173168033</internalNodes>
          <leafValues>-0.0149685573 0.467735142</leafValues></_>
        <_>
          <internalNodes>0 -1 768 0.0149364453</internalNodes>
          <leafValues>0.0154122673 -0.534829915</leafValues></_>
        <_>
          <internalNodes>0 -1 769 -0.0232206583</internalNodes>
          <leafValues>-0.383097708 0.0190650746</leafValues></_>
        <_>
          <internalNodes>0 -1 770 -0.00273399614</internalNodes>
          <leafValues>-0.026728563 0.299950182</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.0180981662</internalNodes>
          <leafValues>0.0114543587 -0.754347503</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.0615409613</internalNodes>
          <leafValues>0.0084514441 -0.741055131</leafValues></_>
        <_>
          <internalNodes>0 -1 773 -0.00107193086</internalNodes>
          <leafValues>-0.0123361591 0.713962138</leafValues></_>
        <_>
          <internalNodes>0 -1 774 0.0278004333</internalNodes>
          <leafValues>-0.0476321653 0.164251894</leafValues></_>
        <_>
          <internalNodes>0 -1 775 0.00196167314</internalNodes>
          <leafValues>-0.0594889037 0.1411459</leafValues></_>
        <_>
          <internalNodes>0 -1 776 -0.00361904036</internalNodes>
          <leafValues>0.127960235 -0.101951979</leafValues></_>
        <_>
          <internalNodes>0 -1 777 0.0197788626</internalNodes>
          <leafValues>0.0250807833 -0.350637972</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.000679674558</internalNodes>
          <leafValues>-0.227809891 0.0361706279</leafValues></_>
        <_>
          <internalNodes>0 -1 779 -0.0008312274</internalNodes>
          <leafValues>0.131044939 -0.0608500801</leafValues></_>
        <_>
          <internalNodes>0 -1 780 0.00628275611</internalNodes>
          <leafValues>-0.0415655263 0.183067441</leafValues></_>
        <_>
          <internalNodes>0 -1 781 -0.0752556249</internalNodes>
          <leafValues>0.472459793 -0.0163633637</leafValues></_>
        <_>
          <internalNodes>0 -1 782 0.00390966376</internalNodes>
          <leafValues>0.0354627594 -0.219764322</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.00710599963</internalNodes>
          <leafValues>0.0298466403 -0.261656731</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.145482883</internalNodes>
          <leafValues>-0.0250352956 0.381724894</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.0956178606</internalNodes>
          <leafValues>0.226376384 -0.0352056697</leafValues></_>
        <_>
          <internalNodes>0 -1 786 0.00614394061</internalNodes>
          <leafValues>-0.0761386529 0.107248597</leafValues></_>
        <_>
          <internalNodes>0 -1 787 0.00635490613</internalNodes>
          <leafValues>0.0435405262 -0.192841202</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.000977549702</internalNodes>
          <leafValues>-0.0576232821 0.140797719</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.000703430036</internalNodes>
          <leafValues>-0.079581961 0.112638481</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.00804077089</internalNodes>
          <leafValues>0.0182984266 -0.446365267</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.00120795029</internalNodes>
          <leafValues>0.121731557 -0.0644158646</leafValues></_>
        <_>
          <internalNodes>0 -1 792 0.136417285</internalNodes>
          <leafValues>-0.0133580398 0.554895282</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.449965</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 793 -0.0281986222</internalNodes>
          <leafValues>0.12717016 -0.264937997</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.0060024648</internalNodes>
          <leafValues>-0.241320089 0.108584441</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -0.117243461</internalNodes>
          <leafValues>-0.478776515 0.0436941497</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.00992754288</internalNodes>
          <leafValues>0.040429987 -0.438036025</leafValues></_>
        <_>
          <internalNodes>0 -1 797 7.35953072e-05</internalNodes>
          <leafValues>-0.11136476 0.165046781</leafValues></_>
        <_>
          <internalNodes>0 -1 798 -0.00050589093</internalNodes>
          <leafValues>-0.034401767 0.483163238</leafValues></_>
        <_>
          <internalNodes>0 -1 799 -0.0566928908</internalNodes>
          <leafValues>0.0602935776 -0.308013052</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.0692355037</internalNodes>
          <leafValues>0.699515522 -0.0255462565</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.364675254</internalNodes>
          <leafValues>-0.134284019 0.125351921</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.227534235</internalNodes>
          <leafValues>-0.308322817 0.047881756</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.010597338</internalNodes>
          <leafValues>0.0273975283 -0.516129792</leafValues></_>
        <_>
          <internalNodes>0 -1 804 -0.00254751416</internalNodes>
          <leafValues>0.212211266 -0.0674031749</leafValues></_>
        <_>
          <internalNodes>0 -1 805 0.00225069933</internalNodes>
          <leafValues>-0.0840105563 0.184969723</leafValues></_>
        <_>
          <internalNodes>0 -1 806 -3.04796049e-05</internalNodes>
          <leafValues>-0.225766838 0.0644139349</leafValues></_>
        <_>
          <internalNodes>0 -1 807 0.00444359053</internalNodes>
          <leafValues>-0.0814211369 0.181271255</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.00438073138</internalNodes>
          <leafValues>0.020992104 -0.62628603</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.010195937</internalNodes>
          <leafValues>-0.052075211 0.3021411</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.00580382999</internalNodes>
          <leafValues>-0.0293819662 0.431908906</leafValues></_>
        <_>
          <internalNodes>0 -1 811 -0.000166130339</internalNodes>
          <leafValues>0.0930742919 -0.142894998</leafValues></_>
        <_>
          <internalNodes>0 -1 812 -0.000211467108</internalNodes>
          <leafValues>0.0751647204 -0.186630771</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.132817864</internalNodes>
          <leafValues>0.421278566 -0.0297590364</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.0236618388</internalNodes>
          <leafValues>-0.704701185 0.0189940315</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0.0011576328</internalNodes>
          <leafValues>0.0342539288 -0.335135728</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.000743140758</internalNodes>
          <leafValues>-0.0197221041 0.616339445</leafValues></_>
        <_>
          <internalNodes>0 -1 817 -0.0166543201</internalNodes>
          <leafValues>0.0402788557 -0.303203851</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.0544401184</internalNodes>
          <leafValues>-0.0670727417 0.182743773</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.0194411539</internalNodes>
          <leafValues>0.0185680706 -0.711376548</leafValues></_>
        <_>
          <internalNodes>0 -1 820 0.0118093397</internalNodes>
          <leafValues>-0.0447280742 0.282614172</leafValues></_>
        <_>
          <internalNodes>0 -1 821 0.0110926535</internalNodes>
          <leafValues>0.0329617709 -0.348431438</leafValues></_>
        <_>
          <internalNodes>0 -1 822 -0.00617448939</internalNodes>
          <leafValues>0.0163784623 -0.635978162</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.00150198641</internalNodes>
          <leafValues>-0.034178514 0.361637145</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.0655440837</internalNodes>
          <leafValues>0.0289302673 -0.388858259</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.000687229098</internalNodes>
          <leafValues>0.143237203 -0.0764778629</leafValues></_>
        <_>
          <internalNodes>0 -1 826 0.000252202735</internalNodes>
          <leafValues>-0.0885615945 0.134916157</leafValues></_>
        <_>
          <internalNodes>0 -1 806 3.16420701e-05</internalNodes>
          <leafValues>0.0609903336 -0.204925671</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.065806672</internalNodes>
          <leafValues>-0.719224513 0.0142378975</leafValues></_>
        <_>
          <internalNodes>0 -1 828 0.00329574477</internalNodes>
          <leafValues>-0.0545897149 0.212838724</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.00240286952</internalNodes>
          <leafValues>0.139099255 -0.0817199051</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -1.14150357</internalNodes>
          <leafValues>0.577479184 -0.018608246</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.000142501827</internalNodes>
          <leafValues>-0.189725935 0.0619800314</leafValues></_>
        <_>
          <internalNodes>0 -1 832 0.0423486456</internalNodes>
          <leafValues>0.00987726822 -0.934630275</leafValues></_>
        <_>
          <internalNodes>0 -1 833 0.0219943617</internalNodes>
          <leafValues>0.0130641684 -0.600542843</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.230527103</internalNodes>
          <leafValues>-0.270514667 0.0354521126</leafValues></_>
        <_>
          <internalNodes>0 -1 835 -0.00186877488</internalNodes>
          <leafValues>0.101982921 -0.113502659</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.00787470862</internalNodes>
          <leafValues>-0.0240169521 0.467514753</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.112159014</internalNodes>
          <leafValues>-0.0955815241 0.116825089</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -0.0159898605</internalNodes>
          <leafValues>0.321099997 -0.034852501</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.0328767002</internalNodes>
          <leafValues>0.316117704 -0.0291814804</leafValues></_>
        <_>
          <internalNodes>0 -1 840 -0.341602564</internalNodes>
          <leafValues>0.493111283 -0.0188799091</leafValues></_>
        <_>
          <internalNodes>0 -1 841 -0.00706356019</internalNodes>
          <leafValues>0.191420645 -0.0488580614</leafValues></_>
        <_>
          <internalNodes>0 -1 842 -0.0696579516</internalNodes>
          <leafValues>0.535265684 -0.0170746967</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -8.75627884e-05</internalNodes>
          <leafValues>0.0648076907 -0.135659218</leafValues></_>
        <_>
          <internalNodes>0 -1 844 0.00930771604</internalNodes>
          <leafValues>-0.0218432117 0.469130188</leafValues></_>
        <_>
          <internalNodes>0 -1 845 3.13788405e-05</internalNodes>
          <leafValues>0.0732592493 -0.148258671</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.0592212081</internalNodes>
          <leafValues>-0.110849127 0.0832911059</leafValues></_>
        <_>
          <internalNodes>0 -1 847 0.363756567</internalNodes>
          <leafValues>0.0245086718 -0.384548277</leafValues></_>
        <_>
          <internalNodes>0 -1 848 -0.0868226886</internalNodes>
          <leafValues>-0.494249076 0.0164148193</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.00138003961</internalNodes>
          <leafValues>0.127950594 -0.0651209354</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.232290596</internalNodes>
          <leafValues>-0.012079916 0.696974814</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.00601817481</internalNodes>
          <leafValues>0.15820542 -0.0578574538</leafValues></_>
        <_>
          <internalNodes>0 -1 831 0.00288199354</internalNodes>
          <leafValues>0.0160626639 -0.594337165</leafValues></_>
        <_>
          <internalNodes>0 -1 852 0.00215828465</internalNodes>
          <leafValues>-0.0727174357 0.129415289</leafValues></_>
        <_>
          <internalNodes>0 -1 853 0.000231948332</internalNodes>
          <leafValues>0.0341236591 -0.253027201</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -7.35277281e-05</internalNodes>
          <leafValues>-0.181896776 0.0510425083</leafValues></_>
        <_>
          <internalNodes>0 -1 854 0.001429511</internalNodes>
          <leafValues>-0.055319868 0.173554629</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.000517819542</internalNodes>
          <leafValues>0.164991528 -0.0737777799</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.245344222</internalNodes>
          <leafValues>0.292406946 -0.0340474211</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.000664840743</internalNodes>
          <leafValues>0.160252035 -0.0531754047</leafValues></_>
        <_>
          <internalNodes>0 -1 858 4.21797195e-05</internalNodes>
          <leafValues>-0.0800718069 0.108306117</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.00233141892</internalNodes>
          <leafValues>0.118122935 -0.0711352453</leafValues></_>
        <_>
          <internalNodes>0 -1 860 6.95327763e-05</internalNodes>
          <leafValues>0.0537573136 -0.152642399</leafValues></_>
        <_>
          <internalNodes>0 -1 861 -0.00036640669</internalNodes>
          <leafValues>0.159097418 -0.0514965393</leafValues></_>
        <_>
          <internalNodes>0 -1 862 0.0685736537</internalNodes>
          <leafValues>-0.0377818383 0.259104371</leafValues></_>
        <_>
          <internalNodes>0 -1 863 0.00458393246</internalNodes>
          <leafValues>0.0241164025 -0.385821939</leafValues></_>
        <_>
          <internalNodes>0 -1 864 0.00345489383</internalNodes>
          <leafValues>-0.0383317024 0.20328708</leafValues></_>
        <_>
          <internalNodes>0 -1 865 0.0395968556</internalNodes>
          <leafValues>0.0120081315 -0.680882931</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.00789263099</internalNodes>
          <leafValues>0.1339802 -0.0570201762</leafValues></_>
        <_>
          <internalNodes>0 -1 860 -0.000109484383</internalNodes>
          <leafValues>-0.173313156 0.0462370068</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.0651877746</internalNodes>
          <leafValues>-0.0739855915 0.102076031</leafValues></_>
        <_>
          <internalNodes>0 -1 868 -0.228966951</internalNodes>
          <leafValues>-0.06896092 0.134194195</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.210496098</internalNodes>
          <leafValues>0.016737381 -0.541573167</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.000127069768</internalNodes>
          <leafValues>-0.195789829 0.0374046788</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.00182886736</internalNodes>
          <leafValues>0.145365864 -0.0556550138</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.0156229604</internalNodes>
          <leafValues>-0.418626815 0.0186196584</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.221232176</internalNodes>
          <leafValues>0.337612569 -0.0229750387</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.0193451829</internalNodes>
          <leafValues>-0.816215575 0.00979382917</leafValues></_>
        <_>
          <internalNodes>0 -1 875 0.0465881601</internalNodes>
          <leafValues>0.0108065885 -0.572767556</leafValues></_>
        <_>
          <internalNodes>0 -1 876 -0.00041067836</internalNodes>
          <leafValues>-0.0137366708 0.600000203</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.00158654957</internalNodes>
          <leafValues>0.00941088609 -0.932673395</leafValues></_>
        <_>
          <internalNodes>0 -1 877 0.0368618444</internalNodes>
          <leafValues>0.00677109975 -0.788194835</leafValues></_>
        <_>
          <internalNodes>0 -1 878 0.0160836317</internalNodes>
          <leafValues>-0.0182910152 0.451853991</leafValues></_>
        <_>
          <internalNodes>0 -1 879 -0.000302639179</internalNodes>
          <leafValues>-0.0144874239 0.491074055</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.140388161</internalNodes>
          <leafValues>-0.0134322066 0.519994676</leafValues></_>
        <_>
          <internalNodes>0 -1 881 0.000130595639</internalNodes>
          <leafValues>0.0392355211 -0.216104656</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -3.0605559e-05</internalNodes>
          <leafValues>-0.144238859 0.0579127371</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.0010083185</internalNodes>
          <leafValues>-0.0536525249 0.191075906</leafValues></_>
        <_>
          <internalNodes>0 -1 883 0</internalNodes>
          <leafValues>0.093441911 -0.0855703056</leafValues></_>
        <_>
          <internalNodes>0 -1 884 -0.000245455129</internalNodes>
          <leafValues>0.11891827 -0.0663508326</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.129110724</internalNodes>
          <leafValues>0.175818846 -0.0471175015</leafValues></_>
        <_>
          <internalNodes>0 -1 886 -0.0230788607</internalNodes>
          <leafValues>-0.0690447167 0.138312533</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.29100239</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 887 0.0175666809</internalNodes>
          <leafValues>-0.311685622 0.133334458</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.00477748364</internalNodes>
          <leafValues>0.0743141919 -0.329247415</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.000392557296</internalNodes>
          <leafValues>-0.0387961455 0.566828489</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.00179917575</internalNodes>
          <leafValues>0.0525269508 -0.389663875</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0151451528</internalNodes>
          <leafValues>0.119605668 -0.165962592</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.0057325121</internalNodes>
          <leafValues>0.112778805 -0.13952525</leafValues></_>
        <_>
          <internalNodes>0 -1 893 -0.000481523253</internalNodes>
          <leafValues>-0.0242240373 0.615016282</leafValues></_>
        <_>
          <internalNodes>0 -1 894 -0.00194159138</internalNodes>
          <leafValues>0.0240821596 -0.722909331</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.00353747443</internalNodes>
          <leafValues>-0.0230741519 0.681767941</leafValues></_>
        <_>
          <internalNodes>0 -1 896 0.00724931434</internalNodes>
          <leafValues>-0.0672710612 0.184215352</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.000227596523</internalNodes>
          <leafValues>0.0739127249 -0.187878281</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.221311837</internalNodes>
          <leafValues>-0.070668079 0.169493139</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.0202712044</internalNodes>
          <leafValues>0.45354566 -0.0316589773</leafValues></_>
        <_>
          <internalNodes>0 -1 900 -0.000501660514</internalNodes>
          <leafValues>-0.330801964 0.0393674336</leafValues></_>
        <_>
          <internalNodes>0 -1 901 -0.0682751834</internalNodes>
          <leafValues>0.0465948842 -0.259052128</leafValues></_>
        <_>
          <internalNodes>0 -1 902 -0.00342738954</internalNodes>
          <leafValues>0.0212136116 -0.532141864</leafValues></_>
        <_>
          <internalNodes>0 -1 903 0.00342371338</internalNodes>
          <leafValues>-0.0939778984 0.139407605</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.000170605577</internalNodes>
          <leafValues>0.16484496 -0.072250694</leafValues></_>
        <_>
          <internalNodes>0 -1 905 -0.334360123</internalNodes>
          <leafValues>-0.247619107 0.0497005694</leafValues></_>
        <_>
          <internalNodes>0 -1 906 0.0217603762</internalNodes>
          <leafValues>-0.0653456151 0.228783205</leafValues></_>
        <_>
          <internalNodes>0 -1 907 0.00490502873</internalNodes>
          <leafValues>-0.0721761957 0.186490834</leafValues></_>
        <_>
          <internalNodes>0 -1 908 0.0324054658</internalNodes>
          <leafValues>0.0190718528 -0.5950073</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.0271654427</internalNodes>
          <leafValues>-0.0446036607 0.257419884</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.000783496653</internalNodes>
          <leafValues>0.154322773 -0.0696512386</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -0.220979184</internalNodes>
          <leafValues>-0.561472118 0.0212197956</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.00124333659</internalNodes>
          <leafValues>0.010964144 -0.829676569</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.0102533884</internalNodes>
          <leafValues>0.0128338104 -0.67069149</leafValues></_>
        <_>
          <internalNodes>0 -1 914 0.0548132248</internalNodes>
          <leafValues>-0.0339755565 0.328301162</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.000766137557</internalNodes>
          <leafValues>-0.0297595374 0.343927413</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.0253016278</internalNodes>
          <leafValues>0.0141905695 -0.78020227</leafValues></_>
        <_>
          <internalNodes>0 -1 917 7.33338093e-05</internalNodes>
          <leafValues>0.0479440801 -0.194168404</leafValues></_>
        <_>
          <internalNodes>0 -1 918 -0.000419880846</internalNodes>
          <leafValues>0.146011516 -0.0743465275</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.000296664424</internalNodes>
          <leafValues>-0.0906688869 0.137293637</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -0.00183611736</internalNodes>
          <leafValues>-0.177270159 0.0763257816</leafValues></_>
        <_>
          <internalNodes>0 -1 920 0.0050914879</internalNodes>
          <leafValues>-0.0805218965 0.129811108</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.00368126831</internalNodes>
          <leafValues>-0.0336107314 0.323149115</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -9.23019979e-05</internalNodes>
          <leafValues>-0.220301479 0.052918151</leafValues></_>
        <_>
          <internalNodes>0 -1 923 -0.000881020387</internalNodes>
          <leafValues>0.115244254 -0.101561159</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.00225392287</internalNodes>
          <leafValues>-0.0162674747 0.596783817</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0209187642</internalNodes>
          <leafValues>-0.559551597 0.0188588314</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.0584189817</internalNodes>
          <leafValues>-0.58370465 0.0148397293</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.945195436</internalNodes>
          <leafValues>0.623829484 -0.0198130161</leafValues></_>
        <_>
          <internalNodes>0 -1 928 0.000923229672</internalNodes>
          <leafValues>-0.0805200562 0.126993343</leafValues></_>
        <_>
          <internalNodes>0 -1 929 3.40652914e-05</internalNodes>
          <leafValues>0.0547561571 -0.195729971</leafValues></_>
        <_>
          <internalNodes>0 -1 929 -0.000149540661</internalNodes>
          <leafValues>-0.259991765 0.0375217795</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.00152574596</internalNodes>
          <leafValues>0.145386398 -0.0829538926</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.000811695936</internalNodes>
          <leafValues>-0.0678309724 0.223267391</leafValues></_>
        <_>
          <internalNodes>0 -1 922 9.97215975e-05</internalNodes>
          <leafValues>0.0474882275 -0.202120438</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.000869790325</internalNodes>
          <leafValues>0.0169543047 -0.526738644</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.120212078</internalNodes>
          <leafValues>0.0153838545 -0.546543837</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.0027453932</internalNodes>
          <leafValues>0.207015559 -0.0469831228</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.0911174119</internalNodes>
          <leafValues>-0.0710042939 0.14127019</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.00231548585</internalNodes>
          <leafValues>-0.0537118204 0.217387006</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.000791411323</internalNodes>
          <leafValues>-0.0125754718 0.692265987</leafValues></_>
        <_>
          <internalNodes>0 -1 938 0.0216621794</internalNodes>
          <leafValues>0.020253418 -0.511193156</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.396653682</internalNodes>
          <leafValues>-0.947702944 0.00783756096</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.0206091702</internalNodes>
          <leafValues>0.22385186 -0.0456108712</leafValues></_>
        <_>
          <internalNodes>0 -1 941 -0.00115830521</internalNodes>
          <leafValues>0.137952104 -0.0686945394</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0157921538</internalNodes>
          <leafValues>-0.338357359 0.0274770241</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.00106994912</internalNodes>
          <leafValues>0.164989889 -0.0562811419</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.000579694402</internalNodes>
          <leafValues>-0.253861994 0.0367286094</leafValues></_>
        <_>
          <internalNodes>0 -1 945 -0.000139149633</internalNodes>
          <leafValues>-0.016007239 0.529454648</leafValues></_>
        <_>
          <internalNodes>0 -1 946 0.00362325227</internalNodes>
          <leafValues>-0.0338577963 0.235513464</leafValues></_>
        <_>
          <internalNodes>0 -1 947 4.62315074e-05</internalNodes>
          <leafValues>0.0596815385 -0.1468371</leafValues></_>
        <_>
          <internalNodes>0 -1 948 0.00195783447</internalNodes>
          <leafValues>-0.0612718947 0.146412671</leafValues></_>
        <_>
          <internalNodes>0 -1 949 0.00877251104</internalNodes>
          <leafValues>0.0342313088 -0.268592685</leafValues></_>
        <_>
          <internalNodes>0 -1 950 2.76952069e-05</internalNodes>
          <leafValues>-0.0859461203 0.104255639</leafValues></_>
        <_>
          <internalNodes>0 -1 951 0.0260193609</internalNodes>
          <leafValues>0.0103716105 -0.786614537</leafValues></_>
        <_>
          <internalNodes>0 -1 952 -0.0335129574</internalNodes>
          <leafValues>0.412264466 -0.0213592239</leafValues></_>
        <_>
          <internalNodes>0 -1 953 0.000782634364</internalNodes>
          <leafValues>-0.0305981115 0.249404952</leafValues></_>
        <_>
          <internalNodes>0 -1 953 2.4603014e-05</internalNodes>
          <leafValues>0.077397719 -0.150472358</leafValues></_>
        <_>
          <internalNodes>0 -1 900 0.00025131373</internalNodes>
          <leafValues>0.0482532009 -0.165829673</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0</internalNodes>
          <leafValues>0.0789335892 -0.104871415</leafValues></_>
        <_>
          <internalNodes>0 -1 931 -0.000770628336</internalNodes>
          <leafValues>0.104352713 -0.0774033517</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -9.80006444e-05</internalNodes>
          <leafValues>-0.187974423 0.0487501509</leafValues></_>
        <_>
          <internalNodes>0 -1 955 0.125684291</internalNodes>
          <leafValues>0.0157654453 -0.523832917</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.00821892265</internalNodes>
          <leafValues>0.0134817436 -0.520853281</leafValues></_>
        <_>
          <internalNodes>0 -1 891 -0.0797651187</internalNodes>
          <leafValues>-0.398787498 0.0172162373</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.220146477</internalNodes>
          <leafValues>0.234826952 -0.0330041088</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0924045146</internalNodes>
          <leafValues>-0.0326784104 0.253483206</leafValues></_>
        <_>
          <internalNodes>0 -1 959 0.00684001297</internalNodes>
          <leafValues>-0.0432279743 0.193162784</leafValues></_>
        <_>
          <internalNodes>0 -1 960 2.97126244e-05</internalNodes>
          <leafValues>0.0584480166 -0.13474679</leafValues></_>
        <_>
          <internalNodes>0 -1 961 0.00460709678</internalNodes>
          <leafValues>-0.0304406472 0.291848421</leafValues></_>
        <_>
          <internalNodes>0 -1 962 -0.0643743873</internalNodes>
          <leafValues>0.301831812 -0.0253077131</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.000126729865</internalNodes>
          <leafValues>-0.0803024918 0.106065854</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.00919973291</internalNodes>
          <leafValues>-0.0712746754 0.111915812</leafValues></_>
        <_>
          <internalNodes>0 -1 965 0.0560795218</internalNodes>
          <leafValues>-0.0367195122 0.269729406</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -2.6174017e-05</internalNodes>
          <leafValues>0.0729553998 -0.119191125</leafValues></_>
        <_>
          <internalNodes>0 -1 967 -0.0863206461</internalNodes>
          <leafValues>-0.121141993 0.0663148686</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.00981330685</internalNodes>
          <leafValues>0.0133675635 -0.584441364</leafValues></_>
        <_>
          <internalNodes>0 -1 969 -0.0481778234</internalNodes>
          <leafValues>-0.0608263314 0.125066429</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.116688594</internalNodes>
          <leafValues>-0.0879699811 0.0982716531</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.00328739919</internalNodes>
          <leafValues>-0.068974115 0.128302649</leafValues></_>
        <_>
          <internalNodes>0 -1 972 -0.0337538868</internalNodes>
          <leafValues>-0.217972159 0.0355171412</leafValues></_>
        <_>
          <internalNodes>0 -1 973 0.00121253869</internalNodes>
          <leafValues>-0.0454234034 0.188548535</leafValues></_>
        <_>
          <internalNodes>0 -1 974 -0.0339984633</internalNodes>
          <leafValues>0.300100327 -0.0259728488</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.0115506388</internalNodes>
          <leafValues>0.0543611944 -0.142545864</leafValues></_>
        <_>
          <internalNodes>0 -1 976 3.44649525e-05</internalNodes>
          <leafValues>-0.0757984295 0.105609231</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.000234319814</internalNodes>
          <leafValues>-0.134404182 0.0616509877</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.0761720687</internalNodes>
          <leafValues>0.550334752 -0.0160240289</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.28711975</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 979 -0.00498428382</internalNodes>
          <leafValues>0.141810149 -0.206960648</leafValues></_>
        <_>
          <internalNodes>0 -1 980 -0.127551854</internalNodes>
          <leafValues>0.0765499175 -0.328231484</leafValues></_>
        <_>
          <internalNodes>0 -1 981 0.0349036232</internalNodes>
          <leafValues>-0.0719747767 0.359307826</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.432849467</internalNodes>
          <leafValues>-0.158122465 0.128443331</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.0164044797</internalNodes>
          <leafValues>0.0260256007 -0.728436351</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.000356914243</internalNodes>
          <leafValues>-0.0356253497 0.596961379</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.00675507821</internalNodes>
          <leafValues>0.289492428 -0.0499101542</leafValues></_>
        <_>
          <internalNodes>0 -1 986 0.0350756198</internalNodes>
          <leafValues>-0.0501352511 0.27452606</leafValues></_>
        <_>
          <internalNodes>0 -1 987 -0.215896189</internalNodes>
          <leafValues>0.314128935 -0.0511622466</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.00029452701</internalNodes>
          <leafValues>-0.0161322616 0.797007322</leafValues></_>
        <_>
          <internalNodes>0 -1 989 0.0958694667</internalNodes>
          <leafValues>0.039122425 -0.362416565</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0603752956</internalNodes>
          <leafValues>-0.462926805 0.0281188451</leafValues></_>
        <_>
          <internalNodes>0 -1 991 -0.106992647</internalNodes>
          <leafValues>0.376625925 -0.0364900045</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.000776185305</internalNodes>
          <leafValues>0.173328415 -0.0885135829</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -2.61413843e-05</internalNodes>
          <leafValues>0.077938363 -0.160674646</leafValues></_>
        <_>
          <internalNodes>0 -1 994 -0.00107375346</internalNodes>
          <leafValues>0.0223778654 -0.592313409</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.00629968755</internalNodes>
          <leafValues>-0.261072755 0.0518204905</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.000307995098</internalNodes>
          <leafValues>-0.0239159316 0.567686915</leafValues></_>
        <_>
          <internalNodes>0 -1 997 -0.203030288</internalNodes>
          <leafValues>-0.365862459 0.0368136205</leafValues></_>
        <_>
          <internalNodes>0 -1 998 0.00106518832</internalNodes>
          <leafValues>-0.0782368481 0.166742682</leafValues></_>
        <_>
          <internalNodes>0 -1 999 -0.0160660744</internalNodes>
          <leafValues>-0.611523688 0.019713698</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.00642625988</internalNodes>
          <leafValues>0.227037743 -0.0540426224</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.0177628808</internalNodes>
          <leafValues>0.138151318 -0.0791215524</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 -0.00843224488</internalNodes>
          <leafValues>0.0394646674 -0.251072854</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 -0.00176892534</internalNodes>
          <leafValues>-0.0313543379 0.322846621</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.00197808933</internalNodes>
          <leafValues>0.0179949645 -0.602463543</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.0306110717</internalNodes>
          <leafValues>0.0155059099 -0.601302385</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.000358351623</internalNodes>
          <leafValues>-0.0162446741 0.721376061</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 8.60736036e-05</internalNodes>
          <leafValues>0.0501945466 -0.197852552</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 0.0116356499</internalNodes>
          <leafValues>0.0263954084 -0.331591189</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 -0.045423869</internalNodes>
          <leafValues>0.444633216 -0.0241425056</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.00391451828</internalNodes>
          <leafValues>0.185764432 -0.0527817532</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 0.00105625694</internalNodes>
          <leafValues>-0.0734151676 0.136960238</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.00428060908</internalNodes>
          <leafValues>0.180905059 -0.060056936</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.00267508766</internalNodes>
          <leafValues>0.0286312103 -0.354533136</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -0.00563859008</internalNodes>
          <leafValues>-0.0319319181 0.308202952</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 0.00426353514</internalNodes>
          <leafValues>-0.0394201837 0.251814097</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 0.0750396848</internalNodes>
          <leafValues>0.0258265231 -0.511920094</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 -0.0179649368</internalNodes>
          <leafValues>-0.454483509 0.0180558767</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 -0.00217290549</internalNodes>
          <leafValues>-0.014383168 0.678739786</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 -0.0527985618</internalNodes>
          <leafValues>0.0166125838 -0.582428277</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 0.00403884146</internalNodes>
          <leafValues>-0.0862310305 0.101246461</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 -0.00145458791</internalNodes>
          <leafValues>0.202682152 -0.066651985</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 6.36097393e-05</internalNodes>
          <leafValues>0.0508102216 -0.16236262</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.0210430212</internalNodes>
          <leafValues>-0.0235010032 0.359731197</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 -7.24891288e-05</internalNodes>
          <leafValues>-0.169619724 0.0489899665</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 -0.320756763</internalNodes>
          <leafValues>-0.0696042925 0.119528346</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.00575746922</internalNodes>
          <leafValues>0.0686078891 -0.130253047</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 0.0189561546</internalNodes>
          <leafValues>0.0395209119 -0.228567958</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 0.00159057672</internalNodes>
          <leafValues>-0.0335220695 0.244389221</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 -0.00928713195</internalNodes>
          <leafValues>-0.446528047 0.0187463909</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.740444899</internalNodes>
          <leafValues>0.569065988 -0.0184282027</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.441213608</internalNodes>
          <leafValues>-0.108666331 0.0780183524</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 -0.296466351</internalNodes>
          <leafValues>0.276806235 -0.0333738588</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.0981365889</internalNodes>
          <leafValues>0.291033775 -0.0298933461</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.399870902</internalNodes>
          <leafValues>-0.396983892 0.0231390577</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.00380473025</internalNodes>
          <leafValues>0.068875879 -0.114209227</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.0434076041</internalNodes>
          <leafValues>0.24859485 -0.031624943</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -2.69052071e-05</internalNodes>
          <leafValues>-0.151611015 0.0577224828</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 -0.258176446</internalNodes>
          <leafValues>0.551388741 -0.0147209838</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.0047039534</internalNodes>
          <leafValues>0.127044737 -0.0609393008</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.00112414267</internalNodes>
          <leafValues>-0.060052529 0.168483481</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 0.0250050724</internalNodes>
          <leafValues>0.020366475 -0.410911292</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 -0.00294486876</internalNodes>
          <leafValues>0.0168881044 -0.474653691</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.000714613241</internalNodes>
          <leafValues>0.0966833457 -0.0868568942</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 -0.0915957242</internalNodes>
          <leafValues>0.590901494 -0.0134072099</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.00017196314</internalNodes>
          <leafValues>-0.210802659 0.0378879383</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 -0.000497948378</internalNodes>
          <leafValues>0.139072508 -0.0608180128</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 0.00221781339</internalNodes>
          <leafValues>-0.0918006003 0.0944477022</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.00101788843</internalNodes>
          <leafValues>0.158345699 -0.066633366</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 0.000284908863</internalNodes>
          <leafValues>0.0434446186 -0.212824568</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.0142557221</internalNodes>
          <leafValues>-0.174376518 0.0419393107</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 0.00225037755</internalNodes>
          <leafValues>-0.0329013839 0.220334083</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 -0.0212829988</internalNodes>
          <leafValues>-0.0668615177 0.130814075</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.00271033798</internalNodes>
          <leafValues>0.0316893682 -0.251393676</leafValues></_>
        <_>
          <internalNodes>0 -1 990 -0.0158177037</internalNodes>
          <leafValues>0.019949466 -0.354658425</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 0.00039299496</internalNodes>
          <leafValues>-0.00995039754 0.779414356</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.0401907153</internalNodes>
          <leafValues>-0.363889158 0.0212663449</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.00636609597</internalNodes>
          <leafValues>-0.0404824577 0.186647072</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.0239025392</internalNodes>
          <leafValues>-0.0464365408 0.156746686</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.26563859</internalNodes>
          <leafValues>-0.458996058 0.0168890636</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.299286604</internalNodes>
          <leafValues>-0.850188017 0.00786668435</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 -0.000724872807</internalNodes>
          <leafValues>0.0100712255 -0.604804933</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 -0.0999109447</internalNodes>
          <leafValues>-0.164796934 0.0455341451</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 -0.00177574414</internalNodes>
          <leafValues>0.107735157 -0.0799702555</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0</internalNodes>
          <leafValues>0.0682730898 -0.11183171</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 -0.00113760179</internalNodes>
          <leafValues>-0.0156620275 0.482569754</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.00288404943</internalNodes>
          <leafValues>0.0203031432 -0.41124624</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 8.26800169e-05</internalNodes>
          <leafValues>0.0471403338 -0.156848744</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 0.00358400098</internalNodes>
          <leafValues>-0.0303445309 0.263847023</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.000459574745</internalNodes>
          <leafValues>-0.26812011 0.0331510939</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 -0.0365295932</internalNodes>
          <leafValues>0.230646312 -0.0352365524</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 -0.0472351387</internalNodes>
          <leafValues>0.0205586068 -0.419703454</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.0858583674</internalNodes>
          <leafValues>-0.0560783707 0.144070029</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 0.0052129454</internalNodes>
          <leafValues>-0.0315333344 0.274840057</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -0.000296475424</internalNodes>
          <leafValues>0.106885441 -0.0686241761</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.00364109641</internalNodes>
          <leafValues>-0.116319396 0.0696967468</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 -0.274697155</internalNodes>
          <leafValues>0.229603678 -0.0330397151</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 0.00210602698</internalNodes>
          <leafValues>-0.0460384525 0.146289274</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.00119366846</internalNodes>
          <leafValues>-0.342046827 0.0205153544</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.23412299</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1073 -0.040386647</internalNodes>
          <leafValues>0.185750306 -0.175868914</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 -0.131514117</internalNodes>
          <leafValues>-0.14396736 0.203020483</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 -0.00132099458</internalNodes>
          <leafValues>0.0625899062 -0.334314674</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -4.51296874e-05</internalNodes>
          <leafValues>0.164297134 -0.109217815</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.0357819945</internalNodes>
          <leafValues>0.0428822339 -0.394265264</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 0.000796669628</internalNodes>
          <leafValues>-0.022127796 0.755381882</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 -0.00729611004</internalNodes>
          <leafValues>-0.0167516917 0.759410203</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.000134827947</internalNodes>
          <leafValues>-0.0153636476 0.748259008</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 -0.797308683</internalNodes>
          <leafValues>0.585140169 -0.0217657629</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 0.00242712861</internalNodes>
          <leafValues>0.0337043926 -0.443064451</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.0565648004</internalNodes>
          <leafValues>-0.63593173 0.0175492708</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 -0.18367219</internalNodes>
          <leafValues>0.273475915 -0.054870218</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 -0.0205191039</internalNodes>
          <leafValues>0.229721263 -0.058188051</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 -0.000304034853</internalNodes>
          <leafValues>-0.350378871 0.0326898694</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 -0.00371298101</internalNodes>
          <leafValues>-0.0164442323 0.706856191</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 0.00466694869</internalNodes>
          <leafValues>-0.0706044585 0.155195117</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.000614708057</internalNodes>
          <leafValues>0.055648338 -0.24756524</leafValues></_>
        <_>
          <internalNodes>0 -1 1090 -0.00755992811</internalNodes>
          <leafValues>0.250230014 -0.050623145</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 -0.00163252489</internalNodes>
          <leafValues>0.113815948 -0.110688686</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.000378419703</internalNodes>
          <leafValues>-0.0217696931 0.509772718</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 0.000820451882</internalNodes>
          <leafValues>-0.0675842762 0.159532264</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 -0.00589963701</internalNodes>
          <leafValues>-0.372530699 0.0298274904</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.000357987534</internalNodes>
          <leafValues>-0.168872878 0.0561259165</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -1.3435123e-05</internalNodes>
          <leafValues>0.120105244 -0.0961252451</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 -0.22758761</internalNodes>
          <leafValues>-0.252803624 0.040795669</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 0.194349483</internalNodes>
          <leafValues>0.0133363446 -0.700438797</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.0272938423</internalNodes>
          <leafValues>-0.564419031 0.0133860987</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 -0.0888225734</internalNodes>
          <leafValues>-0.2735551 0.032388147</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.00244320161</internalNodes>
          <leafValues>0.148606554 -0.0726405233</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 3.02508524e-05</internalNodes>
          <leafValues>0.0682121813 -0.145911396</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 -0.0432240516</internalNodes>
          <leafValues>-0.370021641 0.0270975251</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.270148933</internalNodes>
          <leafValues>0.485748947 -0.0214769524</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 -0.000533651386</internalNodes>
          <leafValues>0.103939794 -0.100319564</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 -3.38166938e-05</internalNodes>
          <leafValues>-0.166919142 0.0696092099</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.00156802544</internalNodes>
          <leafValues>0.190460771 -0.056527067</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.0165905636</internalNodes>
          <leafValues>-0.544326901 0.016725041</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.000661810511</internalNodes>
          <leafValues>-0.065857105 0.141702056</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -3.61537313e-05</internalNodes>
          <leafValues>-0.198568702 0.055585213</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 9.29048183e-05</internalNodes>
          <leafValues>0.0530397557 -0.248085469</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0</internalNodes>
          <leafValues>0.0728437603 -0.126769453</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 0.00102839526</internalNodes>
          <leafValues>-0.0372861326 0.236380607</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 -3.08881208e-05</internalNodes>
          <leafValues>0.0793536454 -0.120986357</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 -0.0159465931</internalNodes>
          <leafValues>-0.311006099 0.0297796968</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 0.0145243928</internalNodes>
          <leafValues>-0.0354100317 0.266092688</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 0.0140184294</internalNodes>
          <leafValues>0.0228138324 -0.392090768</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.0354183689</internalNodes>
          <leafValues>-0.0541715138 0.186157256</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 0.304002196</internalNodes>
          <leafValues>0.0120839123 -0.822076917</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 -0.0109110642</internalNodes>
          <leafValues>0.105936289 -0.0879162848</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 -0.614828587</internalNodes>
          <leafValues>-0.0926217735 0.136311933</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 -0.0227505974</internalNodes>
          <leafValues>0.102459267 -0.0991372988</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.000256583153</internalNodes>
          <leafValues>-0.245288074 0.0392654799</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.00119359884</internalNodes>
          <leafValues>0.0106546627 -0.743086696</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.321703255</internalNodes>
          <leafValues>0.243582755 -0.0375075638</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 0.00230414793</internalNodes>
          <leafValues>-0.048141364 0.182891384</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 0.0232259668</internalNodes>
          <leafValues>0.0118099647 -0.9030267</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 -0.196393609</internalNodes>
          <leafValues>0.211606249 -0.0462416373</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.0198691655</internalNodes>
          <leafValues>-0.162444428 0.0690482408</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 -0.00257928763</internalNodes>
          <leafValues>0.190320536 -0.0454736017</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.00079860515</internalNodes>
          <leafValues>0.115556024 -0.0700798854</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 0.0217699632</internalNodes>
          <leafValues>0.0282281451 -0.294107407</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.00642638607</internalNodes>
          <leafValues>-0.0337992385 0.249146</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 3.29299728e-05</internalNodes>
          <leafValues>0.0543821715 -0.171262428</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 -0.0418177992</internalNodes>
          <leafValues>0.339916378 -0.0265089497</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 -0.000138841337</internalNodes>
          <leafValues>-0.211457193 0.0408014879</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 -0.00139429746</internalNodes>
          <leafValues>0.111596465 -0.0734156817</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 -0.000628962764</internalNodes>
          <leafValues>0.13307552 -0.0604980923</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.00153116533</internalNodes>
          <leafValues>-0.0390372574 0.202968568</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 2.76759383e-05</internalNodes>
          <leafValues>0.0623144992 -0.154006198</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -3.81116406e-05</internalNodes>
          <leafValues>-0.184625179 0.0470692702</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 0.00106101972</internalNodes>
          <leafValues>-0.0682768151 0.118568115</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 -0.000866176735</internalNodes>
          <leafValues>0.140394643 -0.0659305006</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 -3.32941636e-05</internalNodes>
          <leafValues>-0.153692529 0.0592864864</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 -0.000274809572</internalNodes>
          <leafValues>0.057537809 -0.135682568</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.0672410727</internalNodes>
          <leafValues>0.366896421 -0.0230963752</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 -0.084436968</internalNodes>
          <leafValues>0.36492601 -0.0207504239</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 0.0179946087</internalNodes>
          <leafValues>0.0212061591 -0.385842711</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.00544240605</internalNodes>
          <leafValues>-0.050801672 0.192833826</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -0.00474739866</internalNodes>
          <leafValues>0.169307008 -0.0519102402</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 0.0323605388</internalNodes>
          <leafValues>-0.0624218583 0.130992532</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 0.00556860771</internalNodes>
          <leafValues>0.0141812805 -0.597226501</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.00811981782</internalNodes>
          <leafValues>-0.0225052349 0.387532473</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.274035275</internalNodes>
          <leafValues>-0.716241241 0.0133160837</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.000772310537</internalNodes>
          <leafValues>0.00561583787 -0.958391905</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 2.82886504e-05</internalNodes>
          <leafValues>0.0776899233 -0.0967150033</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 0.00371049531</internalNodes>
          <leafValues>-0.0578682534 0.156936005</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 -0.0276987776</internalNodes>
          <leafValues>0.1898828 -0.0417025723</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 0.0534518957</internalNodes>
          <leafValues>0.0162402578 -0.520322323</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.00163816882</internalNodes>
          <leafValues>-0.0259522237 0.329184949</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 -0.0138290785</internalNodes>
          <leafValues>0.0125088021 -0.710950375</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 0.00810689293</internalNodes>
          <leafValues>0.025517866 -0.298296362</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 -0.0823080093</internalNodes>
          <leafValues>0.615912676 -0.0132987387</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.189597815</internalNodes>
          <leafValues>-0.71469599 0.012865671</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.0378506631</internalNodes>
          <leafValues>-0.166094184 0.0485565327</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 -0.00296366354</internalNodes>
          <leafValues>0.229819238 -0.0419896692</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.000143118261</internalNodes>
          <leafValues>-0.0109907277 0.670841038</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 3.60450431e-05</internalNodes>
          <leafValues>0.0487463772 -0.158173651</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 -3.28491515e-05</internalNodes>
          <leafValues>-0.171655402 0.0507118702</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 0.00199976563</internalNodes>
          <leafValues>-0.0474522635 0.168605164</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.471198857</internalNodes>
          <leafValues>0.57747972 -0.0127485655</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 -0.00974395685</internalNodes>
          <leafValues>-0.584488451 0.014990055</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.26202595</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1168 -0.0341512337</internalNodes>
          <leafValues>0.281796843 -0.118809089</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 -0.00516907498</internalNodes>
          <leafValues>-0.0398871973 0.566039145</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.208203137</internalNodes>
          <leafValues>0.0754154325 -0.28050226</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.0200619809</internalNodes>
          <leafValues>-0.153242737 0.130505025</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 0.0357683152</internalNodes>
          <leafValues>-0.0698996931 0.27453807</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 -0.048081398</internalNodes>
          <leafValues>-0.0895109996 0.182483777</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 -0.113362715</internalNodes>
          <leafValues>0.407824904 -0.0326736756</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.00154164759</internalNodes>
          <leafValues>-0.0225739703 0.597010136</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 -0.0125306789</internalNodes>
          <leafValues>-0.73003459 0.0240209494</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 -0.155542105</internalNodes>
          <leafValues>0.473047554 -0.0350192897</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.00132400659</internalNodes>
          <leafValues>-0.0194013342 0.614162803</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.0325534344</internalNodes>
          <leafValues>-0.621006787 0.0258663092</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 -0.0403998941</internalNodes>
          <leafValues>0.403104454 -0.0368380137</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 -0.0322186798</internalNodes>
          <leafValues>0.0366228856 -0.36103788</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 -0.0865164176</internalNodes>
          <leafValues>-0.193537638 0.0600237064</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 -0.000704580802</internalNodes>
          <leafValues>-0.0177570228 0.683311701</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.000947116525</internalNodes>
          <leafValues>-0.386770576 0.0306256451</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.0292939544</internalNodes>
          <leafValues>0.0149651589 -0.662465274</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 -0.00533252116</internalNodes>
          <leafValues>0.0992643237 -0.106553972</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 0.000717786723</internalNodes>
          <leafValues>-0.0675469637 0.138969913</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 -3.25219044e-05</internalNodes>
          <leafValues>-0.172719479 0.0558331162</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 -0.000917508383</internalNodes>
          <leafValues>0.141191721 -0.0717550144</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 -0.0030878142</internalNodes>
          <leafValues>-0.0187124815 0.508688271</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 -0.0142208468</internalNodes>
          <leafValues>0.0170108918 -0.645377457</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -0.00390235987</internalNodes>
          <leafValues>-0.0184960924 0.548208833</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 -0.0239929091</internalNodes>
          <leafValues>0.399640411 -0.0216769222</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 -0.0899345502</internalNodes>
          <leafValues>-0.12204583 0.0929910317</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 -0.024298409</internalNodes>
          <leafValues>-0.463378727 0.0193799399</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.0378964953</internalNodes>
          <leafValues>0.034737058 -0.242278889</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.0196957514</internalNodes>
          <leafValues>-0.642254591 0.0134270163</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 0.000779839582</internalNodes>
          <leafValues>-0.0810732022 0.113832213</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 0.00349021889</internalNodes>
          <leafValues>-0.0676390454 0.12607576</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 0.00350359129</internalNodes>
          <leafValues>-0.0468512066 0.185618341</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.205968767</internalNodes>
          <leafValues>-0.236051396 0.0438233204</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 -0.126772135</internalNodes>
          <leafValues>0.213303149 -0.0480979457</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.00860354118</internalNodes>
          <leafValues>-0.379991025 0.025909707</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 -0.103436202</internalNodes>
          <leafValues>0.184435859 -0.0516024418</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 -0.381106287</internalNodes>
          <leafValues>-0.0807838142 0.125289917</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 0.0514877774</internalNodes>
          <leafValues>-0.0136319641 0.664220214</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 -0.0564524978</internalNodes>
          <leafValues>0.0220684577 -0.463958412</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 -0.00141448504</internalNodes>
          <leafValues>0.145085111 -0.0581363812</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 -0.0144645609</internalNodes>
          <leafValues>-0.238087013 0.0360365734</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 0.00216033938</internalNodes>
          <leafValues>-0.045861382 0.193936855</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.00129698403</internalNodes>
          <leafValues>0.156514317 -0.0529161319</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 8.35090468e-05</internalNodes>
          <leafValues>0.0469221994 -0.225548133</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 0.000397166761</internalNodes>
          <leafValues>-0.075552471 0.136166796</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 -3.27060261e-05</internalNodes>
          <leafValues>-0.214638606 0.0636656284</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 0.00448351167</internalNodes>
          <leafValues>-0.030138839 0.339658111</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 -0.0241278335</internalNodes>
          <leafValues>0.105301552 -0.0999080837</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 0.0204557963</internalNodes>
          <leafValues>-0.111833639 0.0931080878</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 -0.142446816</internalNodes>
          <leafValues>-0.576777399 0.0153843369</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 0.00267572887</internalNodes>
          <leafValues>-0.0120136887 0.840102255</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 0.0016568529</internalNodes>
          <leafValues>-0.0454877019 0.187337175</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.0376138538</internalNodes>
          <leafValues>0.0136548439 -0.697770655</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.000260630361</internalNodes>
          <leafValues>-0.275285542 0.0293313712</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 0.0313265994</internalNodes>
          <leafValues>-0.0214200187 0.441481888</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 0.00701980432</internalNodes>
          <leafValues>0.0188973229 -0.48695153</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 2.72706511e-05</internalNodes>
          <leafValues>0.0557422824 -0.154049754</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 -0.128431842</internalNodes>
          <leafValues>0.0141819036 -0.559105396</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 0.00255548465</internalNodes>
          <leafValues>-0.0133866901 0.682305992</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.000969934859</internalNodes>
          <leafValues>0.0169589762 -0.55448705</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.153344125</internalNodes>
          <leafValues>-0.0393992923 0.205977961</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 0.00156959146</internalNodes>
          <leafValues>0.0394898802 -0.208272189</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 -0.00130792684</internalNodes>
          <leafValues>0.168961912 -0.0508603081</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 0.000758427544</internalNodes>
          <leafValues>-0.0698687211 0.114239857</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 2.85515162e-05</internalNodes>
          <leafValues>0.0614283197 -0.134255186</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 -0.00045533746</internalNodes>
          <leafValues>0.0846399516 -0.0932219625</leafValues></_>
        <_>
          <internalNodes>0 -1 1233 0.00143880094</internalNodes>
          <leafValues>-0.0529113375 0.14441666</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.00200913614</internalNodes>
          <leafValues>-0.0300381258 0.254887134</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.0395711735</internalNodes>
          <leafValues>0.0432374887 -0.235127345</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 -0.00908886269</internalNodes>
          <leafValues>-0.034455508 0.285290807</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.0173911955</internalNodes>
          <leafValues>0.0588727072 -0.148666725</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.00165479793</internalNodes>
          <leafValues>0.133884445 -0.0644060597</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 0.000336995552</internalNodes>
          <leafValues>-0.0769765452 0.108943321</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.434566498</internalNodes>
          <leafValues>0.631526411 -0.0141112572</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 -5.71227865e-05</internalNodes>
          <leafValues>-0.166800484 0.0469662733</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.00508845365</internalNodes>
          <leafValues>-0.036622256 0.226385683</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.000746087171</internalNodes>
          <leafValues>-0.0271229874 0.283443689</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 0.0141601963</internalNodes>
          <leafValues>-0.0184632577 0.435632974</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 0.046100907</internalNodes>
          <leafValues>0.0243157335 -0.345840335</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 0.000739338109</internalNodes>
          <leafValues>-0.0829295889 0.111634627</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 -0.00233673397</internalNodes>
          <leafValues>0.148095608 -0.0584688559</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 0.0170800053</internalNodes>
          <leafValues>0.0147621622 -0.546745002</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 0.000367706292</internalNodes>
          <leafValues>-0.0620277338 0.13508603</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.130689919</internalNodes>
          <leafValues>-0.0483097397 0.161128551</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.0706361383</internalNodes>
          <leafValues>-0.0990422294 0.0871949643</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.00044654918</internalNodes>
          <leafValues>0.0625570044 -0.133192554</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 -0.0261058118</internalNodes>
          <leafValues>0.326930732 -0.0258902404</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.00132557598</internalNodes>
          <leafValues>0.014557437 -0.59608233</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 3.89759953e-05</internalNodes>
          <leafValues>0.0453896113 -0.164221674</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 0.0231234096</internalNodes>
          <leafValues>0.0246518403 -0.283336312</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.000461584248</internalNodes>
          <leafValues>0.119780064 -0.0623359792</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 0.0093129687</internalNodes>
          <leafValues>-0.0617232136 0.122384049</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 0.00235387776</internalNodes>
          <leafValues>-0.0683334842 0.123119824</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 0.0458158776</internalNodes>
          <leafValues>-0.0309606157 0.227417991</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 0.000139882453</internalNodes>
          <leafValues>0.0420799442 -0.176872402</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 -0.00223721424</internalNodes>
          <leafValues>0.179730251 -0.0387546718</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 -0.0377284586</internalNodes>
          <leafValues>0.523638606 -0.013603895</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 -0.0192032941</internalNodes>
          <leafValues>-0.453393549 0.0171513632</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 -0.00234558992</internalNodes>
          <leafValues>0.0172814354 -0.363842636</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.28348756</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1265 -0.000222488598</internalNodes>
          <leafValues>0.113831043 -0.288586289</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.0135362037</internalNodes>
          <leafValues>0.091811344 -0.284161896</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -4.68527542e-05</internalNodes>
          <leafValues>0.145715639 -0.145475194</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 0.000251777063</internalNodes>
          <leafValues>0.0461428314 -0.401448965</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 -0.000233675193</internalNodes>
          <leafValues>-0.0292335395 0.669237375</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 0.000667482964</internalNodes>
          <leafValues>-0.0139738973 0.74198705</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 -0.0327445418</internalNodes>
          <leafValues>0.0412191115 -0.366483897</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.0278854426</internalNodes>
          <leafValues>-0.0727213174 0.21771203</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 -0.126236647</internalNodes>
          <leafValues>0.40823862 -0.0348336324</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.140509725</internalNodes>
          <leafValues>0.364757597 -0.036542464</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 -0.0109841526</internalNodes>
          <leafValues>0.0395111255 -0.339937866</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.0415889472</internalNodes>
          <leafValues>0.0412751213 -0.296572715</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 -0.1845994</internalNodes>
          <leafValues>-0.0730347037 0.171385229</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 0.0277921595</internalNodes>
          <leafValues>-0.0289267506 0.416589677</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 0.00140105572</internalNodes>
          <leafValues>-0.11883609 0.118606545</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 -0.0858490169</internalNodes>
          <leafValues>0.404660314 -0.0353813954</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 -0.0299907234</internalNodes>
          <leafValues>0.320564479 -0.0380951911</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 -8.57170089e-05</internalNodes>
          <leafValues>-0.193085328 0.0611046441</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 2.77618019e-05</internalNodes>
          <leafValues>0.065718703 -0.164935946</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 0.00495150965</internalNodes>
          <leafValues>-0.0583998896 0.185513139</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.00780008081</internalNodes>
          <leafValues>-0.0200382303 0.575730085</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 -0.00701865926</internalNodes>
          <leafValues>0.266562045 -0.044452779</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 0.0121206651</internalNodes>
          <leafValues>0.0210238565 -0.542758524</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 -0.0020260571</internalNodes>
          <leafValues>0.0169041939 -0.594016433</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 0.174474657</internalNodes>
          <leafValues>-0.0180650745 0.676961422</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.119313151</internalNodes>
          <leafValues>-0.107519887 0.10099338</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 0.00883844029</internalNodes>
          <leafValues>-0.0624575317 0.162245512</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 0.0616152287</internalNodes>
          <leafValues>-0.024538137 0.430918306</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 -0.154149711</internalNodes>
          <leafValues>0.597928286 -0.0141647197</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 -0.000721883494</internalNodes>
          <leafValues>0.0152769471 -0.665739298</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.000783546595</internalNodes>
          <leafValues>-0.0190894548 0.543598533</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 2.93234734e-05</internalNodes>
          <leafValues>0.0696812123 -0.133471638</leafValues></_>
        <_>
          <internalNodes>0 -1 1297 0.0176146999</internalNodes>
          <leafValues>0.0109361783 -0.812803268</leafValues></_>
        <_>
          <internalNodes>0 -1 1298 0.000538567605</internalNodes>
          <leafValues>-0.0978677347 0.0972350463</leafValues></_>
        <_>
          <internalNodes>0 -1 1299 0.0136088189</internalNodes>
          <leafValues>0.0198495761 -0.475203335</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 -0.0136347096</internalNodes>
          <leafValues>0.0130054187 -0.612559438</leafValues></_>
        <_>
          <internalNodes>0 -1 1300 -0.00168121839</internalNodes>
          <leafValues>-0.0355052948 0.319947541</leafValues></_>
        <_>
          <internalNodes>0 -1 1301 -0.0881468058</internalNodes>
          <leafValues>0.279330432 -0.0321804769</leafValues></_>
        <_>
          <internalNodes>0 -1 1302 -0.000406155275</internalNodes>
          <leafValues>-0.24344784 0.0383279994</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 -0.149714693</internalNodes>
          <leafValues>-0.655585647 0.0119075095</leafValues></_>
        <_>
          <internalNodes>0 -1 1304 0.00411600573</internalNodes>
          <leafValues>-0.0464355908 0.184410721</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 -0.000266319112</internalNodes>
          <leafValues>-0.0133194802 0.608913779</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 -6.98794902e-05</internalNodes>
          <leafValues>-0.147796452 0.0542122945</leafValues></_>
        <_>
          <internalNodes>0 -1 1307 -0.0028461013</internalNodes>
          <leafValues>0.139180481 -0.0668250099</leafValues></_>
        <_>
          <internalNodes>0 -1 1308 0.181079358</internalNodes>
          <leafValues>-0.0116216782 0.665339768</leafValues></_>
        <_>
          <internalNodes>0 -1 1309 0</internalNodes>
          <leafValues>0.0845864713 -0.0918343514</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 0.0406134315</internalNodes>
          <leafValues>0.0131908255 -0.618801951</leafValues></_>
        <_>
          <internalNodes>0 -1 1311 0.0444358885</internalNodes>
          <leafValues>0.0198912118 -0.370551884</leafValues></_>
        <_>
          <internalNodes>0 -1 1312 -0.0047760969</internalNodes>
          <leafValues>0.0232673939 -0.327247381</leafValues></_>
        <_>
          <internalNodes>0 -1 1313 0.0963198766</internalNodes>
          <leafValues>-0.0151332188 0.540306509</leafValues></_>
        <_>
          <internalNodes>0 -1 1314 -0.000281605346</internalNodes>
          <leafValues>0.067282781 -0.133635715</leafValues></_>
        <_>
          <internalNodes>0 -1 1315 -0.000891041127</internalNodes>
          <leafValues>0.15134427 -0.0477294102</leafValues></_>
        <_>
          <internalNodes>0 -1 1316 0.00476691406</internalNodes>
          <leafValues>-0.0524136163 0.132340744</leafValues></_>
        <_>
          <internalNodes>0 -1 1317 0.0160679519</internalNodes>
          <leafValues>0.0264261719 -0.298535168</leafValues></_>
        <_>
          <internalNodes>0 -1 1318 0.172984332</internalNodes>
          <leafValues>-0.0228942186 0.425579011</leafValues></_>
        <_>
          <internalNodes>0 -1 1319 3.3607721e-05</internalNodes>
          <leafValues>0.0484031998 -0.183849081</leafValues></_>
        <_>
          <internalNodes>0 -1 1320 0.00217769993</internalNodes>
          <leafValues>-0.0507479757 0.14407362</leafValues></_>
        <_>
          <internalNodes>0 -1 1321 -0.000253773353</internalNodes>
          <leafValues>-0.173513666 0.0526375473</leafValues></_>
        <_>
          <internalNodes>0 -1 1322 2.82132496e-05</internalNodes>
          <leafValues>-0.0716376901 0.109461151</leafValues></_>
        <_>
          <internalNodes>0 -1 1321 0.000128259213</internalNodes>
          <leafValues>0.0475507379 -0.186059996</leafValues></_>
        <_>
          <internalNodes>0 -1 1323 -0.160403445</internalNodes>
          <leafValues>0.269475877 -0.035801217</leafValues></_>
        <_>
          <internalNodes>0 -1 1324 -0.0564273447</internalNodes>
          <leafValues>-0.0791561157 0.116930574</leafValues></_>
        <_>
          <internalNodes>0 -1 1325 -0.284523785</internalNodes>
          <leafValues>-0.0721127763 0.113281824</leafValues></_>
        <_>
          <internalNodes>0 -1 1326 -0.00958442688</internalNodes>
          <leafValues>0.0159320682 -0.488759726</leafValues></_>
        <_>
          <internalNodes>0 -1 1327 0.00154681876</internalNodes>
          <leafValues>-0.0616327524 0.145870939</leafValues></_>
        <_>
          <internalNodes>0 -1 1328 -0.00573026668</internalNodes>
          <leafValues>0.0539783984 -0.154648349</leafValues></_>
        <_>
          <internalNodes>0 -1 1329 -0.0953063518</internalNodes>
          <leafValues>0.474153817 -0.0172562711</leafValues></_>
        <_>
          <internalNodes>0 -1 1319 -9.58315359e-05</internalNodes>
          <leafValues>-0.196865126 0.042529989</leafValues></_>
        <_>
          <internalNodes>0 -1 1330 0.00137705961</internalNodes>
          <leafValues>-0.039106492 0.218891636</leafValues></_>
        <_>
          <internalNodes>0 -1 1331 -0.092069298</internalNodes>
          <leafValues>0.612764776 -0.0132165086</leafValues></_>
        <_>
          <internalNodes>0 -1 1332 -0.00143166957</internalNodes>
          <leafValues>0.150621295 -0.0489883274</leafValues></_>
        <_>
          <internalNodes>0 -1 1333 6.13891461e-05</internalNodes>
          <leafValues>-0.0657749027 0.108427033</leafValues></_>
        <_>
          <internalNodes>0 -1 1334 4.77847861e-05</internalNodes>
          <leafValues>0.0462814122 -0.167883441</leafValues></_>
        <_>
          <internalNodes>0 -1 1335 0.000233198865</internalNodes>
          <leafValues>-0.0820051432 0.0957677588</leafValues></_>
        <_>
          <internalNodes>0 -1 1336 -0.114756569</internalNodes>
          <leafValues>0.48312664 -0.0146766035</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 -0.00403853366</internalNodes>
          <leafValues>-0.595815599 0.0129059684</leafValues></_>
        <_>
          <internalNodes>0 -1 1337 0.00270538451</internalNodes>
          <leafValues>-0.0732680932 0.0944329202</leafValues></_>
        <_>
          <internalNodes>0 -1 1338 -0.000843050657</internalNodes>
          <leafValues>0.122713298 -0.0555537753</leafValues></_>
        <_>
          <internalNodes>0 -1 1334 -3.26372028e-05</internalNodes>
          <leafValues>-0.123211302 0.0579197444</leafValues></_>
        <_>
          <internalNodes>0 -1 1339 0.00567757711</internalNodes>
          <leafValues>-0.0412715822 0.179515868</leafValues></_>
        <_>
          <internalNodes>0 -1 1340 -0.00294911792</internalNodes>
          <leafValues>-0.154917642 0.0492036045</leafValues></_>
        <_>
          <internalNodes>0 -1 1341 -0.128852606</internalNodes>
          <leafValues>-0.565811992 0.0116300266</leafValues></_>
        <_>
          <internalNodes>0 -1 1342 0.00348923495</internalNodes>
          <leafValues>-0.0322164819 0.221919313</leafValues></_>
        <_>
          <internalNodes>0 -1 1343 -0.000993956695</internalNodes>
          <leafValues>0.0900412798 -0.0883799121</leafValues></_>
        <_>
          <internalNodes>0 -1 1344 -0.00149960141</internalNodes>
          <leafValues>0.105366871 -0.0713385493</leafValues></_>
        <_>
          <internalNodes>0 -1 1345 -8.99411025e-05</internalNodes>
          <leafValues>-0.149056539 0.0458756201</leafValues></_>
        <_>
          <internalNodes>0 -1 1346 -0.0144660752</internalNodes>
          <leafValues>-0.248044774 0.0270806719</leafValues></_>
        <_>
          <internalNodes>0 -1 1347 0.00417935755</internalNodes>
          <leafValues>-0.0539663397 0.130873442</leafValues></_>
        <_>
          <internalNodes>0 -1 1348 0.000882302993</internalNodes>
          <leafValues>-0.083319135 0.090771459</leafValues></_>
        <_>
          <internalNodes>0 -1 1349 -0.0159660503</internalNodes>
          <leafValues>-0.0366151743 0.246236026</leafValues></_>
        <_>
          <internalNodes>0 -1 1350 -0.0138703436</internalNodes>
          <leafValues>0.0169664994 -0.476337761</leafValues></_>
        <_>
          <internalNodes>0 -1 1351 0.000239924848</internalNodes>
          <leafValues>-0.0647727475 0.110874698</leafValues></_>
        <_>
          <internalNodes>0 -1 1352 0.014174588</internalNodes>
          <leafValues>0.0159897525 -0.527255833</leafValues></_>
        <_>
          <internalNodes>0 -1 1353 -0.0110191908</internalNodes>
          <leafValues>-0.0158313327 0.509216428</leafValues></_>
        <_>
          <internalNodes>0 -1 1354 -0.0240475051</internalNodes>
          <leafValues>0.390489608 -0.0181429591</leafValues></_>
        <_>
          <internalNodes>0 -1 1355 -0.00105260022</internalNodes>
          <leafValues>0.0546032749 -0.16041851</leafValues></_>
        <_>
          <internalNodes>0 -1 1356 0.00133979891</internalNodes>
          <leafValues>-0.0548781641 0.142654285</leafValues></_>
        <_>
          <internalNodes>0 -1 1357 -0.0159580857</internalNodes>
          <leafValues>-0.904816926 0.00831049215</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 9.33128395e-05</internalNodes>
          <leafValues>0.0467929393 -0.146029651</leafValues></_>
        <_>
          <internalNodes>0 -1 1356 -0.000554061786</internalNodes>
          <leafValues>0.125094444 -0.0609458722</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.31234288</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1358 -0.0118788034</internalNodes>
          <leafValues>0.253989607 -0.117166184</leafValues></_>
        <_>
          <internalNodes>0 -1 1359 -0.0264089778</internalNodes>
          <leafValues>-0.0424267501 0.504933357</leafValues></_>
        <_>
          <internalNodes>0 -1 1360 0.00508147851</internalNodes>
          <leafValues>-0.0766385794 0.252477795</leafValues></_>
        <_>
          <internalNodes>0 -1 1361 -0.0173571296</internalNodes>
          <leafValues>0.06076793 -0.299879581</leafValues></_>
        <_>
          <internalNodes>0 -1 1362 -0.000305802823</internalNodes>
          <leafValues>0.0634003058 -0.221196637</leafValues></_>
        <_>
          <internalNodes>0 -1 1363 0.0047475351</internalNodes>
          <leafValues>-0.1028971 0.164707273</leafValues></_>
        <_>
          <internalNodes>0 -1 1364 0.0230850466</internalNodes>
          <leafValues>-0.0366457254 0.464985132</leafValues></_>
        <_>
          <internalNodes>0 -1 1365 -0.0372353792</internalNodes>
          <leafValues>0.389058143 -0.0375993289</leafValues></_>
        <_>
          <internalNodes>0 -1 1366 -0.424145043</internalNodes>
          <leafValues>-0.121202104 0.11242076</leafValues></_>
        <_>
          <internalNodes>0 -1 1367 -0.0145887239</internalNodes>
          <leafValues>0.182527035 -0.0844082832</leafValues></_>
        <_>
          <internalNodes>0 -1 1368 -0.0389053226</internalNodes>
          <leafValues>0.0363162681 -0.500404596</leafValues></_>
        <_>
          <internalNodes>0 -1 1369 -0.0309107155</internalNodes>
          <leafValues>-0.0746256411 0.192809567</leafValues></_>
        <_>
          <internalNodes>0 -1 1370 0.028137207</internalNodes>
          <leafValues>-0.064166829 0.240489811</leafValues></_>
        <_>
          <internalNodes>0 -1 1371 -0.0648214519</internalNodes>
          <leafValues>-0.286680937 0.043487709</leafValues></_>
        <_>
          <internalNodes>0 -1 1372 0.0154785179</internalNodes>
          <leafValues>-0.0423794687 0.305658937</leafValues></_>
        <_>
          <internalNodes>0 -1 1373 -0.000784047996</internalNodes>
          <leafValues>0.0212033372 -0.576773345</leafValues></_>
        <_>
          <internalNodes>0 -1 1374 -0.000368715235</internalNodes>
          <leafValues>-0.0203781612 0.639844179</leafValues></_>
        <_>
          <internalNodes>0 -1 1375 -0.29499054</internalNodes>
          <leafValues>0.258597046 -0.0410638228</leafValues></_>
        <_>
          <internalNodes>0 -1 1376 -0.0034592771</internalNodes>
          <leafValues>0.165574178 -0.0670744404</leafValues></_>
        <_>
          <internalNodes>0 -1 1377 -0.221768081</internalNodes>
          <leafValues>-0.472834736 0.0235483833</leafValues></_>
        <_>
          <internalNodes>0 -1 1378 -0.000394648203</internalNodes>
          <leafValues>-0.412975162 0.0244946834</leafValues></_>
        <_>
          <internalNodes>0 -1 1379 -0.130203754</internalNodes>
          <leafValues>-0.431499153 0.0225534029</leafValues></_>
        <_>
          <internalNodes>0 -1 1380 -3.38017708e-05</internalNodes>
          <leafValues>-0.192438245 0.0521215051</leafValues></_>
        <_>
          <internalNodes>0 -1 1380 3.89596535e-05</internalNodes>
          <leafValues>0.0548688509 -0.206721857</leafValues></_>
        <_>
          <internalNodes>0 -1 1381 -0.00055527559</internalNodes>
          <leafValues>0.122108251 -0.089639537</leafValues></_>
        <_>
          <internalNodes>0 -1 1382 -0.00854598917</internalNodes>
          <leafValues>-0.610215306 0.0164235476</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 -0.0176306106</internalNodes>
          <leafValues>0.356827766 -0.0288203675</leafValues></_>
        <_>
          <internalNodes>0 -1 1384 -0.147055387</internalNodes>
          <leafValues>-0.184886292 0.0563211031</leafValues></_>
        <_>
          <internalNodes>0 -1 1385 -0.00782703236</internalNodes>
          <leafValues>0.0341732092 -0.30422473</leafValues></_>
        <_>
          <internalNodes>0 -1 1386 -0.295445323</internalNodes>
          <leafValues>-0.719052255 0.0120748868</leafValues></_>
        <_>
          <internalNodes>0 -1 1387 0.000969394809</internalNodes>
          <leafValues>-0.0513009839 0.183208317</leafValues></_>
        <_>
          <internalNodes>0 -1 1388 0.000127148291</internalNodes>
          <leafValues>0.0475300774 -0.196812302</leafValues></_>
        <_>
          <internalNodes>0 -1 1389 -0.00119358208</internalNodes>
          <leafValues>0.149062112 -0.0639979169</leafValues></_>
        <_>
          <internalNodes>0 -1 1390 0.00332636526</internalNodes>
          <leafValues>-0.100093745 0.1100922</leafValues></_>
        <_>
          <internalNodes>0 -1 1391 0.0222663544</internalNodes>
          <leafValues>0.0278037172 -0.353694767</leafValues></_>
        <_>
          <internalNodes>0 -1 1392 -0.000926368404</internalNodes>
          <leafValues>0.1334102 -0.071262911</leafValues></_>
        <_>
          <internalNodes>0 -1 1393 -0.00180742063</internalNodes>
          <leafValues>0.185782045 -0.0505774803</leafValues></_>
        <_>
          <internalNodes>0 -1 1394 -0.202692077</internalNodes>
          <leafValues>-0.0622181296 0.153135434</leafValues></_>
        <_>
          <internalNodes>0 -1 1395 -0.0541639403</internalNodes>
          <leafValues>-0.0876141712 0.11100705</leafValues></_>
        <_>
          <internalNodes>0 -1 1396 -0.0440023877</internalNodes>
          <leafValues>0.0448080115 -0.240029573</leafValues></_>
        <_>
          <internalNodes>0 -1 1397 -0.0827819258</internalNodes>
          <leafValues>-0.534205377 0.0167398546</leafValues></_>
        <_>
          <internalNodes>0 -1 1398 0.000550443307</internalNodes>
          <leafValues>-0.0818214118 0.112271085</leafValues></_>
        <_>
          <internalNodes>0 -1 1399 -0.154239818</internalNodes>
          <leafValues>0.0184831992 -0.455260783</leafValues></_>
        <_>
          <internalNodes>0 -1 1400 -0.0290659349</internalNodes>
          <leafValues>-0.0335079245 0.257236868</leafValues></_>
        <_>
          <internalNodes>0 -1 1401 0.0289380886</internalNodes>
          <leafValues>-0.0220525861 0.384703249</leafValues></_>
        <_>
          <internalNodes>0 -1 1402 -0.00876825117</internalNodes>
          <leafValues>0.281269878 -0.0316129178</leafValues></_>
        <_>
          <internalNodes>0 -1 1403 0.00184282055</internalNodes>
          <leafValues>-0.0459963717 0.216778517</leafValues></_>
        <_>
          <internalNodes>0 -1 1404 0.0190571807</internalNodes>
          <leafValues>-0.0134241674 0.618279338</leafValues></_>
        <_>
          <internalNodes>0 -1 1405 -0.000225036376</internalNodes>
          <leafValues>0.062250942 -0.151243031</leafValues></_>
        <_>
          <internalNodes>0 -1 1406 -0.0613798648</internalNodes>
          <leafValues>-0.410000324 0.0203321464</leafValues></_>
        <_>
          <internalNodes>0 -1 1407 -0.000699555618</internalNodes>
          <leafValues>0.0136920791 -0.580783069</leafValues></_>
        <_>
          <internalNodes>0 -1 1408 0.101382144</internalNodes>
          <leafValues>-0.0139499707 0.668979764</leafValues></_>
        <_>
          <internalNodes>0 -1 1409 0.0279600099</internalNodes>
          <leafValues>0.0154288188 -0.600656271</leafValues></_>
        <_>
          <internalNodes>0 -1 1410 -0.592263103</internalNodes>
          <leafValues>0.226198226 -0.0371607691</leafValues></_>
        <_>
          <internalNodes>0 -1 1411 -0.0123223802</internalNodes>
          <leafValues>-0.0323676467 0.265041173</leafValues></_>
        <_>
          <internalNodes>0 -1 1412 -0.00461804401</internalNodes>
          <leafValues>0.339385122 -0.0279472042</leafValues></_>
        <_>
          <internalNodes>0 -1 1413 -0.00196888577</internalNodes>
          <leafValues>0.0148834158 -0.624891222</leafValues></_>
        <_>
          <internalNodes>0 -1 1414 -0.00701998826</internalNodes>
          <leafValues>-0.223784178 0.035130199</leafValues></_>
        <_>
          <internalNodes>0 -1 1415 0.0115806367</internalNodes>
          <leafValues>0.016598843 -0.496004879</leafValues></_>
        <_>
          <internalNodes>0 -1 1416 -0.12665014</internalNodes>
          <leafValues>-0.0442119502 0.192435116</leafValues></_>
        <_>
          <internalNodes>0 -1 1417 7.13631453e-05</internalNodes>
          <leafValues>0.0531220064 -0.159032241</leafValues></_>
        <_>
          <internalNodes>0 -1 1418 0.000132683519</internalNodes>
          <leafValues>-0.0794807374 0.114998333</leafValues></_>
        <_>
          <internalNodes>0 -1 1419 0.00188112422</internalNodes>
          <leafValues>-0.0474720858 0.188335374</leafValues></_>
        <_>
          <internalNodes>0 -1 1420 0</internalNodes>
          <leafValues>0.0784038454 -0.105598353</leafValues></_>
        <_>
          <internalNodes>0 -1 1421 -0.051512897</internalNodes>
          <leafValues>-0.344905347 0.0220572427</leafValues></_>
        <_>
          <internalNodes>0 -1 1422 -0.920145869</internalNodes>
          <leafValues>0.182968661 -0.0549799688</leafValues></_>
        <_>
          <internalNodes>0 -1 1423 -0.00837266818</internalNodes>
          <leafValues>-0.0410589576 0.204107866</leafValues></_>
        <_>
          <internalNodes>0 -1 1424 -0.000889044488</internalNodes>
          <leafValues>0.142193213 -0.0578903481</leafValues></_>
        <_>
          <internalNodes>0 -1 1425 -0.00349156559</internalNodes>
          <leafValues>0.161979303 -0.0490272343</leafValues></_>
        <_>
          <internalNodes>0 -1 1417 -8.89151561e-05</internalNodes>
          <leafValues>-0.166920528 0.0471650325</leafValues></_>
        <_>
          <internalNodes>0 -1 1426 -0.00155496551</internalNodes>
          <leafValues>0.12375214 -0.0670820326</leafValues></_>
        <_>
          <internalNodes>0 -1 1426 0.00131796009</internalNodes>
          <leafValues>-0.0747511163 0.12275514</leafValues></_>
        <_>
          <internalNodes>0 -1 1427 -5.86232018e-05</internalNodes>
          <leafValues>-0.143511295 0.0632420927</leafValues></_>
        <_>
          <internalNodes>0 -1 1425 0.00245901057</internalNodes>
          <leafValues>-0.0526432171 0.157634363</leafValues></_>
        <_>
          <internalNodes>0 -1 1428 -0.0479297861</internalNodes>
          <leafValues>0.314901859 -0.0263280272</leafValues></_>
        <_>
          <internalNodes>0 -1 1429 0.00273138355</internalNodes>
          <leafValues>-0.0649948865 0.113406196</leafValues></_>
        <_>
          <internalNodes>0 -1 1430 -0.000458488008</internalNodes>
          <leafValues>0.143544927 -0.0582606196</leafValues></_>
        <_>
          <internalNodes>0 -1 1431 0.0122335702</internalNodes>
          <leafValues>0.0219379626 -0.35322386</leafValues></_>
        <_>
          <internalNodes>0 -1 1432 0.00378674595</internalNodes>
          <leafValues>0.00964662246 -0.718888998</leafValues></_>
        <_>
          <internalNodes>0 -1 1433 -0.136829466</internalNodes>
          <leafValues>-0.615739644 0.0103207473</leafValues></_>
        <_>
          <internalNodes>0 -1 1434 0.016675245</internalNodes>
          <leafValues>0.027598504 -0.264983952</leafValues></_>
        <_>
          <internalNodes>0 -1 1435 -2.49295663e-05</internalNodes>
          <leafValues>0.0806460381 -0.100871973</leafValues></_>
        <_>
          <internalNodes>0 -1 1386 0.178193137</internalNodes>
          <leafValues>-0.0180018228 0.4383035</leafValues></_>
        <_>
          <internalNodes>0 -1 1436 9.25163768e-05</internalNodes>
          <leafValues>0.0474417768 -0.176654533</leafValues></_>
        <_>
          <internalNodes>0 -1 1437 -0.0844070464</internalNodes>
          <leafValues>0.375428975 -0.0214947741</leafValues></_>
        <_>
          <internalNodes>0 -1 1438 -0.00572665315</internalNodes>
          <leafValues>-0.113495156 0.0682746843</leafValues></_>
        <_>
          <internalNodes>0 -1 1439 0.00400495902</internalNodes>
          <leafValues>-0.0208921153 0.377055705</leafValues></_>
        <_>
          <internalNodes>0 -1 1440 -0.0541468412</internalNodes>
          <leafValues>-0.396516025 0.0198746286</leafValues></_>
        <_>
          <internalNodes>0 -1 1441 -0.00522008631</internalNodes>
          <leafValues>0.174118862 -0.0402849801</leafValues></_>
        <_>
          <internalNodes>0 -1 1442 0.290239871</internalNodes>
          <leafValues>0.0127113871 -0.580117285</leafValues></_>
        <_>
          <internalNodes>0 -1 1443 -0.0342941098</internalNodes>
          <leafValues>-0.816183984 0.00720754219</leafValues></_>
        <_>
          <internalNodes>0 -1 1388 -0.000236714317</internalNodes>
          <leafValues>-0.216123566 0.030867774</leafValues></_>
        <_>
          <internalNodes>0 -1 1444 -0.272236407</internalNodes>
          <leafValues>0.647262037 -0.0122396359</leafValues></_>
        <_>
          <internalNodes>0 -1 1445 -3.93834271e-05</internalNodes>
          <leafValues>0.096463345 -0.0706080347</leafValues></_>
        <_>
          <internalNodes>0 -1 1446 -0.20367372</internalNodes>
          <leafValues>-0.260479718 0.0283155348</leafValues></_>
        <_>
          <internalNodes>0 -1 1447 -0.0606391281</internalNodes>
          <leafValues>0.29390642 -0.0301287621</leafValues></_>
        <_>
          <internalNodes>0 -1 1448 3.32021009e-05</internalNodes>
          <leafValues>0.0515092798 -0.14823702</leafValues></_>
        <_>
          <internalNodes>0 -1 1449 0.000546440482</internalNodes>
          <leafValues>-0.0711311325 0.0935976058</leafValues></_>
        <_>
          <internalNodes>0 -1 1450 0.000891339383</internalNodes>
          <leafValues>0.0371758193 -0.190857381</leafValues></_>
        <_>
          <internalNodes>0 -1 1451 0.00915642641</internalNodes>
          <leafValues>-0.0339426845 0.227731496</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.30554533</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1452 -0.0233857147</internalNodes>
          <leafValues>0.185232699 -0.193474948</leafValues></_>
        <_>
          <internalNodes>0 -1 1453 -0.10446772</internalNodes>
          <leafValues>0.0502762869 -0.491673946</leafValues></_>
        <_>
          <internalNodes>0 -1 1454 -3.79814592e-05</internalNodes>
          <leafValues>0.141739666 -0.150051221</leafValues></_>
        <_>
          <internalNodes>0 -1 1455 -0.0258964337</internalNodes>
          <leafValues>-0.31277743 0.0567936823</leafValues></_>
        <_>
          <internalNodes>0 -1 1456 -0.0028805309</internalNodes>
          <leafValues>-0.026841078 0.684190094</leafValues></_>
        <_>
          <internalNodes>0 -1 1457 -0.0085731009</internalNodes>
          <leafValues>0.0528015867 -0.393287271</leafValues></_>
        <_>
          <internalNodes>0 -1 1458 -0.0314001739</internalNodes>
          <leafValues>-0.0967270434 0.175480247</leafValues></_>
        <_>
          <internalNodes>0 -1 1459 0.0180873051</internalNodes>
          <leafValues>-0.0445313454 0.281727225</leafValues></_>
        <_>
          <internalNodes>0 -1 1460 0.008308338</internalNodes>
          <leafValues>-0.0825611874 0.152262285</leafValues></_>
        <_>
          <internalNodes>0 -1 1461 0.00561915664</internalNodes>
          <leafValues>-0.0709146932 0.171654031</leafValues></_>
        <_>
          <internalNodes>0 -1 1462 -0.0416939855</internalNodes>
          <leafValues>-0.438690543 0.0352401137</leafValues></_>
        <_>
          <internalNodes>0 -1 1463 0.0235604979</internalNodes>
          <leafValues>-0.0355513506 0.420666039</leafValues></_>
        <_>
          <internalNodes>0 -1 1464 -0.310587198</internalNodes>
          <leafValues>-0.708865225 0.0176266246</leafValues></_>
        <_>
          <internalNodes>0 -1 1465 0.00209281733</internalNodes>
          <leafValues>-0.0815087706 0.147767156</leafValues></_>
        <_>
          <internalNodes>0 -1 1466 0.000364603358</internalNodes>
          <leafValues>0.0440863557 -0.242534593</leafValues></_>
        <_>
          <internalNodes>0 -1 1467 -0.00093865185</internalNodes>
          <leafValues>0.203663468 -0.0541580208</leafValues></_>
        <_>
          <internalNodes>0 -1 1468 -0.000199709888</internalNodes>
          <leafValues>0.0665796697 -0.165559754</leafValues></_>
        <_>
          <internalNodes>0 -1 1469 -0.147559285</internalNodes>
          <leafValues>-0.243594795 0.0464580916</leafValues></_>
        <_>
          <internalNodes>0 -1 1470 0.024642529</internalNodes>
          <leafValues>0.0205058418 -0.495554626</leafValues></_>
        <_>
          <internalNodes>0 -1 1471 0.109251857</internalNodes>
          <leafValues>0.0123779662 -0.710145652</leafValues></_>
        <_>
          <internalNodes>0 -1 1472 -0.118016765</internalNodes>
          <leafValues>0.491777509 -0.0221952703</leafValues></_>
        <_>
          <internalNodes>0 -1 1473 -0.000320176507</internalNodes>
          <leafValues>-0.0129672326 0.663026214</leafValues></_>
        <_>
          <internalNodes>0 -1 1474 -0.0826406479</internalNodes>
          <leafValues>0.561897099 -0.0141962301</leafValues></_>
        <_>
          <internalNodes>0 -1 1475 -0.294488072</internalNodes>
          <leafValues>0.438820899 -0.0197767168</leafValues></_>
        <_>
          <internalNodes>0 -1 1476 0.00802958477</internalNodes>
          <leafValues>-0.0701471493 0.150836244</leafValues></_>
        <_>
          <internalNodes>0 -1 1477 -0.000170605577</internalNodes>
          <leafValues>0.144076407 -0.0650762096</leafValues></_>
        <_>
          <internalNodes>0 -1 1478 -0.150698751</internalNodes>
          <leafValues>-0.229319826 0.0364135355</leafValues></_>
        <_>
          <internalNodes>0 -1 1479 -0.00176088128</internalNodes>
          <leafValues>0.155675068 -0.067156978</leafValues></_>
        <_>
          <internalNodes>0 -1 1480 -0.0358516909</internalNodes>
          <leafValues>-0.089295648 0.105503872</leafValues></_>
        <_>
          <internalNodes>0 -1 1481 -0.225427359</internalNodes>
          <leafValues>0.243566722 -0.0395146273</leafValues></_>
        <_>
          <internalNodes>0 -1 1482 0.0387144536</internalNodes>
          <leafValues>-0.0544716381 0.238680005</leafValues></_>
        <_>
          <internalNodes>0 -1 1483 -0.0195337348</internalNodes>
          <leafValues>0.282141358 -0.034907911</leafValues></_>
        <_>
          <internalNodes>0 -1 1484 0.000976448762</internalNodes>
          <leafValues>-0.0660201609 0.133350968</leafValues></_>
        <_>
          <internalNodes>0 -1 1485 0.00709794741</internalNodes>
          <leafValues>0.0287412386 -0.327617407</leafValues></_>
        <_>
          <internalNodes>0 -1 1486 -8.80139196e-05</internalNodes>
          <leafValues>-0.145858914 0.0548134744</leafValues></_>
        <_>
          <internalNodes>0 -1 1487 -0.00133608514</internalNodes>
          <leafValues>0.122410811 -0.0729940832</leafValues></_>
        <_>
          <internalNodes>0 -1 1487 0.000215823704</internalNodes>
          <leafValues>-0.0680176839 0.144553497</leafValues></_>
        <_>
          <internalNodes>0 -1 1488 -0.113657668</internalNodes>
          <leafValues>0.140657604 -0.0604486428</leafValues></_>
        <_>
          <internalNodes>0 -1 1489 -0.00919561088</internalNodes>
          <leafValues>-0.557402432 0.017467279</leafValues></_>
        <_>
          <internalNodes>0 -1 1490 -0.000832888647</internalNodes>
          <leafValues>0.135375127 -0.0653611943</leafValues></_>
        <_>
          <internalNodes>0 -1 1491 0.0196384005</internalNodes>
          <leafValues>0.01410928 -0.60722822</leafValues></_>
        <_>
          <internalNodes>0 -1 1492 -0.0332696736</internalNodes>
          <leafValues>0.25281015 -0.0309790038</leafValues></_>
        <_>
          <internalNodes>0 -1 1493 3.2715303e-05</internalNodes>
          <leafValues>0.0487575345 -0.160859123</leafValues></_>
        <_>
          <internalNodes>0 -1 1493 -3.58247489e-05</internalNodes>
          <leafValues>-0.164580345 0.0495128892</leafValues></_>
        <_>
          <internalNodes>0 -1 1494 -0.00795244239</internalNodes>
          <leafValues>0.122073896 -0.0769844279</leafValues></_>
        <_>
          <internalNodes>0 -1 1495 0.001607985</internalNodes>
          <leafValues>-0.0658423305 0.121512108</leafValues></_>
        <_>
          <internalNodes>0 -1 1479 0.00196317863</internalNodes>
          <leafValues>-0.0522227958 0.154664636</leafValues></_>
        <_>
          <internalNodes>0 -1 1496 -0.000773034582</internalNodes>
          <leafValues>0.0134647405 -0.618889272</leafValues></_>
        <_>
          <internalNodes>0 -1 1497 3.65062624e-05</internalNodes>
          <leafValues>0.0607449226 -0.129058748</leafValues></_>
        <_>
          <internalNodes>0 -1 1498 -3.17841368e-05</internalNodes>
          <leafValues>-0.134462357 0.0577560402</leafValues></_>
        <_>
          <internalNodes>0 -1 1499 -1.23066866e-05</internalNodes>
          <leafValues>0.108753398 -0.0818255618</leafValues></_>
        <_>
          <internalNodes>0 -1 1457 -0.00354770501</internalNodes>
          <leafValues>0.0144217284 -0.570110977</leafValues></_>
        <_>
          <internalNodes>0 -1 1500 0.00190405804</internalNodes>
          <leafValues>-0.0564697199 0.133921057</leafValues></_>
        <_>
          <internalNodes>0 -1 1501 0.0233837552</internalNodes>
          <leafValues>0.0154588949 -0.503694713</leafValues></_>
        <_>
          <internalNodes>0 -1 1502 0.00353043806</internalNodes>
          <leafValues>-0.0374280922 0.220561922</leafValues></_>
        <_>
          <internalNodes>0 -1 1503 -0.0875248015</internalNodes>
          <leafValues>0.132119641 -0.0666876286</leafValues></_>
        <_>
          <internalNodes>0 -1 1504 -0.00252082618</internalNodes>
          <leafValues>0.143069789 -0.0630501434</leafValues></_>
        <_>
          <internalNodes>0 -1 1505 0.000495460932</internalNodes>
          <leafValues>-0.0501217507 0.157371566</leafValues></_>
        <_>
          <internalNodes>0 -1 1506 0.205710232</internalNodes>
          <leafValues>-0.0147124762 0.5641101</leafValues></_>
        <_>
          <internalNodes>0 -1 1507 0.00306040002</internalNodes>
          <leafValues>0.0245246086 -0.341453969</leafValues></_>
        <_>
          <internalNodes>0 -1 1508 0.000671530142</internalNodes>
          <leafValues>-0.0134966141 0.629955947</leafValues></_>
        <_>
          <internalNodes>0 -1 1509 0.126590595</internalNodes>
          <leafValues>-0.0165774841 0.412148267</leafValues></_>
        <_>
          <internalNodes>0 -1 1510 -7.83362048e-05</internalNodes>
          <leafValues>-0.150141641 0.0530763231</leafValues></_>
        <_>
          <internalNodes>0 -1 1511 0</internalNodes>
          <leafValues>0.0687225312 -0.106249772</leafValues></_>
        <_>
          <internalNodes>0 -1 1512 -0.0451569781</internalNodes>
          <leafValues>-0.416929424 0.0186479334</leafValues></_>
        <_>
          <internalNodes>0 -1 1500 -0.00139953312</internalNodes>
          <leafValues>0.157867998 -0.0493153781</leafValues></_>
        <_>
          <internalNodes>0 -1 1513 0.00261751772</internalNodes>
          <leafValues>-0.0827626362 0.100125901</leafValues></_>
        <_>
          <internalNodes>0 -1 1514 -0.00010822824</internalNodes>
          <leafValues>-0.1890205 0.0381589755</leafValues></_>
        <_>
          <internalNodes>0 -1 1515 0.00332546537</internalNodes>
          <leafValues>-0.0429749414 0.172439575</leafValues></_>
        <_>
          <internalNodes>0 -1 1516 -0.000310027855</internalNodes>
          <leafValues>0.0613561235 -0.140856937</leafValues></_>
        <_>
          <internalNodes>0 -1 1517 0.0031504631</internalNodes>
          <leafValues>-0.0398788266 0.200707465</leafValues></_>
        <_>
          <internalNodes>0 -1 1518 0.0144133233</internalNodes>
          <leafValues>0.0149342446 -0.505974352</leafValues></_>
        <_>
          <internalNodes>0 -1 1514 8.31642101e-05</internalNodes>
          <leafValues>0.0370770134 -0.187179342</leafValues></_>
        <_>
          <internalNodes>0 -1 1519 -0.00337158097</internalNodes>
          <leafValues>0.126744583 -0.0609807149</leafValues></_>
        <_>
          <internalNodes>0 -1 1520 0.0478543043</internalNodes>
          <leafValues>0.00970569253 -0.807596564</leafValues></_>
        <_>
          <internalNodes>0 -1 1521 -0.00372699136</internalNodes>
          <leafValues>0.0136079984 -0.44238764</leafValues></_>
        <_>
          <internalNodes>0 -1 1522 -0.000465915247</internalNodes>
          <leafValues>-0.0203511547 0.378181785</leafValues></_>
        <_>
          <internalNodes>0 -1 1523 0.000406686682</internalNodes>
          <leafValues>-0.0687494203 0.107617006</leafValues></_>
        <_>
          <internalNodes>0 -1 1524 -0.00218463666</internalNodes>
          <leafValues>0.197491258 -0.036354553</leafValues></_>
        <_>
          <internalNodes>0 -1 1525 -0.0116615295</internalNodes>
          <leafValues>-0.294977874 0.0268324409</leafValues></_>
        <_>
          <internalNodes>0 -1 1526 -0.00615741778</internalNodes>
          <leafValues>0.074326992 -0.095730871</leafValues></_>
        <_>
          <internalNodes>0 -1 1527 0.000892494631</internalNodes>
          <leafValues>0.0412270091 -0.177475721</leafValues></_>
        <_>
          <internalNodes>0 -1 1528 -0.0367612392</internalNodes>
          <leafValues>0.146576852 -0.0492954887</leafValues></_>
        <_>
          <internalNodes>0 -1 1529 0.108057752</internalNodes>
          <leafValues>-0.0216027629 0.383647025</leafValues></_>
        <_>
          <internalNodes>0 -1 1530 -0.0172403865</internalNodes>
          <leafValues>0.273266256 -0.0256714635</leafValues></_>
        <_>
          <internalNodes>0 -1 1531 -0.558628798</internalNodes>
          <leafValues>0.224079818 -0.0294614621</leafValues></_>
        <_>
          <internalNodes>0 -1 1532 -0.0164905153</internalNodes>
          <leafValues>-0.33596915 0.0277594961</leafValues></_>
        <_>
          <internalNodes>0 -1 1533 -0.00228993827</internalNodes>
          <leafValues>0.158657297 -0.0451537333</leafValues></_>
        <_>
          <internalNodes>0 -1 1534 -0.000919230282</internalNodes>
          <leafValues>0.127820492 -0.0567523763</leafValues></_>
        <_>
          <internalNodes>0 -1 1535 -0.00986425765</internalNodes>
          <leafValues>-0.0195347145 0.358361214</leafValues></_>
        <_>
          <internalNodes>0 -1 1536 -0.0321810991</internalNodes>
          <leafValues>0.0269236732 -0.301516116</leafValues></_>
        <_>
          <internalNodes>0 -1 1537 -0.00310382666</internalNodes>
          <leafValues>-0.020595137 0.375415593</leafValues></_>
        <_>
          <internalNodes>0 -1 1538 -0.0730545074</internalNodes>
          <leafValues>-0.0738291591 0.0939369723</leafValues></_>
        <_>
          <internalNodes>0 -1 1539 0</internalNodes>
          <leafValues>0.0478770025 -0.16341354</leafValues></_>
        <_>
          <internalNodes>0 -1 1540 -0.00118909287</internalNodes>
          <leafValues>-0.106777571 0.0727491379</leafValues></_>
        <_>
          <internalNodes>0 -1 1541 -0.0204464793</internalNodes>
          <leafValues>-0.478451699 0.0143234059</leafValues></_>
        <_>
          <internalNodes>0 -1 1542 -0.0273380354</internalNodes>
          <leafValues>0.238242701 -0.0291339774</leafValues></_>
        <_>
          <internalNodes>0 -1 1543 -0.0270341039</internalNodes>
          <leafValues>-0.51545614 0.0148389041</leafValues></_>
        <_>
          <internalNodes>0 -1 1544 -0.00168180547</internalNodes>
          <leafValues>0.00664439704 -0.836547077</leafValues></_>
        <_>
          <internalNodes>0 -1 1545 -0.0342011973</internalNodes>
          <leafValues>-0.593485653 0.00900143944</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2440486</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1546 -0.0112688281</internalNodes>
          <leafValues>0.118886307 -0.206064537</leafValues></_>
        <_>
          <internalNodes>0 -1 1547 4.93963998e-05</internalNodes>
          <leafValues>-0.124876872 0.177885115</leafValues></_>
        <_>
          <internalNodes>0 -1 1548 -0.00214697467</internalNodes>
          <leafValues>0.19351019 -0.0996228829</leafValues></_>
        <_>
          <internalNodes>0 -1 1549 0</internalNodes>
          <leafValues>0.0818715394 -0.199481755</leafValues></_>
        <_>
          <internalNodes>0 -1 1550 -0.0166405067</internalNodes>
          <leafValues>0.10579633 -0.157074854</leafValues></_>
        <_>
          <internalNodes>0 -1 1551 -0.0080037266</internalNodes>
          <leafValues>0.159239188 -0.0996013209</leafValues></_>
        <_>
          <internalNodes>0 -1 1552 -0.00236133533</internalNodes>
          <leafValues>-0.0218055453 0.63423568</leafValues></_>
        <_>
          <internalNodes>0 -1 1553 -1.2261554</internalNodes>
          <leafValues>0.524235427 -0.0237477999</leafValues></_>
        <_>
          <internalNodes>0 -1 1554 -0.00914003234</internalNodes>
          <leafValues>-0.685572445 0.0225264076</leafValues></_>
        <_>
          <internalNodes>0 -1 1555 -0.03011995</internalNodes>
          <leafValues>-0.0440813825 0.304462373</leafValues></_>
        <_>
          <internalNodes>0 -1 1556 -0.0018134939</internalNodes>
          <leafValues>0.0488818325 -0.379962504</leafValues></_>
        <_>
          <internalNodes>0 -1 1557 0</internalNodes>
          <leafValues>0.106587946 -0.122815512</leafValues></_>
        <_>
          <internalNodes>0 -1 1558 0.00373683521</internalNodes>
          <leafValues>-0.0687246621 0.18219541</leafValues></_>
        <_>
          <internalNodes>0 -1 1559 -5.11426406e-05</internalNodes>
          <leafValues>-0.0225119032 0.526705921</leafValues></_>
        <_>
          <internalNodes>0 -1 1560 -0.000314477104</internalNodes>
          <leafValues>-0.0181227494 0.51931268</leafValues></_>
        <_>
          <internalNodes>0 -1 1561 -0.236500829</internalNodes>
          <leafValues>-0.506701291 0.022896681</leafValues></_>
        <_>
          <internalNodes>0 -1 1562 -0.000750899548</internalNodes>
          <leafValues>0.0136097465 -0.684824288</leafValues></_>
        <_>
          <internalNodes>0 -1 1563 -0.0466466695</internalNodes>
          <leafValues>-0.61811471 0.0146161932</leafValues></_>
        <_>
          <internalNodes>0 -1 1564 -0.00728916097</internalNodes>
          <leafValues>-0.0373163894 0.305503666</leafValues></_>
        <_>
          <internalNodes>0 -1 1565 -0.0554760918</internalNodes>
          <leafValues>0.0170098394 -0.666655242</leafValues></_>
        <_>
          <internalNodes>0 -1 1566 0.00148478313</internalNodes>
          <leafValues>-0.0970313251 0.111625656</leafValues></_>
        <_>
          <internalNodes>0 -1 1567 3.42277599e-05</internalNodes>
          <leafValues>0.0553593859 -0.196724147</leafValues></_>
        <_>
          <internalNodes>0 -1 1568 0.0391243882</internalNodes>
          <leafValues>0.0126560889 -0.826796651</leafValues></_>
        <_>
          <internalNodes>0 -1 1569 -0.0733058751</internalNodes>
          <leafValues>0.593318224 -0.0208447389</leafValues></_>
        <_>
          <internalNodes>0 -1 1570 0.000334993238</internalNodes>
          <leafValues>-0.0123354541 0.752834797</leafValues></_>
        <_>
          <internalNodes>0 -1 1571 0.000519944704</internalNodes>
          <leafValues>-0.0664323047 0.142972335</leafValues></_>
        <_>
          <internalNodes>0 -1 1572 0.000280521723</internalNodes>
          <leafValues>0.0428163446 -0.267656267</leafValues></_>
        <_>
          <internalNodes>0 -1 1573 -0.000398978707</internalNodes>
          <leafValues>-0.0168821625 0.570875883</leafValues></_>
        <_>
          <internalNodes>0 -1 1574 0.245009124</internalNodes>
          <leafValues>0.0133937337 -0.779850006</leafValues></_>
        <_>
          <internalNodes>0 -1 1575 0.0320971869</internalNodes>
          <leafValues>-0.0468307398 0.221569926</leafValues></_>
        <_>
          <internalNodes>0 -1 1576 0.00469779503</internalNodes>
          <leafValues>-0.0853564739 0.125282094</leafValues></_>
        <_>
          <internalNodes>0 -1 1577 0.0342134461</internalNodes>
          <leafValues>-0.0327154659 0.329484493</leafValues></_>
        <_>
          <internalNodes>0 -1 1578 0.0182323009</internalNodes>
          <leafValues>-0.0356450938 0.253359199</leafValues></_>
        <_>
          <internalNodes>0 -1 1579 -0.0118286535</internalNodes>
          <leafValues>-0.580405354 0.0168063901</leafValues></_>
        <_>
          <internalNodes>0 -1 1580 -0.000602954882</internalNodes>
          <leafValues>0.15908736 -0.0567186661</leafValues></_>
        <_>
          <internalNodes>0 -1 1581 -0.0531649143</internalNodes>
          <leafValues>0.258370012 -0.0380635634</leafValues></_>
        <_>
          <internalNodes>0 -1 1582 3.56266391e-05</internalNodes>
          <leafValues>0.0638145059 -0.142975032</leafValues></_>
        <_>
          <internalNodes>0 -1 1583 -0.0025723232</internalNodes>
          <leafValues>-0.420821726 0.0208544992</leafValues></_>
        <_>
          <internalNodes>0 -1 1584 -0.102918833</internalNodes>
          <leafValues>-0.0762768239 0.120408431</leafValues></_>
        <_>
          <internalNodes>0 -1 1585 -0.175143987</internalNodes>
          <leafValues>0.302766353 -0.0353374742</leafValues></_>
        <_>
          <internalNodes>0 -1 1586 -0.00101005915</internalNodes>
          <leafValues>0.127304152 -0.0696269125</leafValues></_>
        <_>
          <internalNodes>0 -1 1587 -0.0035042034</internalNodes>
          <leafValues>0.141521573 -0.0580932274</leafValues></_>
        <_>
          <internalNodes>0 -1 1567 -3.52416973e-05</internalNodes>
          <leafValues>-0.184341133 0.0445862785</leafValues></_>
        <_>
          <internalNodes>0 -1 1588 0.00100257294</internalNodes>
          <leafValues>-0.0765874758 0.116935119</leafValues></_>
        <_>
          <internalNodes>0 -1 1588 -0.0025193668</internalNodes>
          <leafValues>0.1660676 -0.0664860681</leafValues></_>
        <_>
          <internalNodes>0 -1 1589 -6.40851795e-05</internalNodes>
          <leafValues>-0.1820613 0.0514596589</leafValues></_>
        <_>
          <internalNodes>0 -1 1589 9.03688633e-05</internalNodes>
          <leafValues>0.0403000228 -0.215285316</leafValues></_>
        <_>
          <internalNodes>0 -1 1590 -0.00109446584</internalNodes>
          <leafValues>0.107149735 -0.0879526287</leafValues></_>
        <_>
          <internalNodes>0 -1 1591 0.000311917713</internalNodes>
          <leafValues>-0.0652199984 0.13471967</leafValues></_>
        <_>
          <internalNodes>0 -1 1592 -0.194890782</internalNodes>
          <leafValues>0.453553051 -0.0202996861</leafValues></_>
        <_>
          <internalNodes>0 -1 1591 -0.000347987807</internalNodes>
          <leafValues>0.143695429 -0.0716120452</leafValues></_>
        <_>
          <internalNodes>0 -1 1593 -7.43270502e-05</internalNodes>
          <leafValues>-0.199872747 0.0460390598</leafValues></_>
        <_>
          <internalNodes>0 -1 1594 0.185883895</internalNodes>
          <leafValues>0.0106882723 -0.794782341</leafValues></_>
        <_>
          <internalNodes>0 -1 1586 0.000895269448</internalNodes>
          <leafValues>-0.0722196773 0.132972583</leafValues></_>
        <_>
          <internalNodes>0 -1 1595 -0.0141107049</internalNodes>
          <leafValues>0.03180179 -0.271884501</leafValues></_>
        <_>
          <internalNodes>0 -1 1596 -1.2393687e-05</internalNodes>
          <leafValues>0.0677154958 -0.134446055</leafValues></_>
        <_>
          <internalNodes>0 -1 1597 -1.15009809</internalNodes>
          <leafValues>0.470008105 -0.0173064452</leafValues></_>
        <_>
          <internalNodes>0 -1 1598 -0.304312944</internalNodes>
          <leafValues>-0.125356615 0.0876026899</leafValues></_>
        <_>
          <internalNodes>0 -1 1599 -0.261168867</internalNodes>
          <leafValues>0.213407204 -0.0378952548</leafValues></_>
        <_>
          <internalNodes>0 -1 1600 0.0139708165</internalNodes>
          <leafValues>-0.0659809932 0.165887833</leafValues></_>
        <_>
          <internalNodes>0 -1 1601 -0.583147645</internalNodes>
          <leafValues>-0.880457938 0.0103206774</leafValues></_>
        <_>
          <internalNodes>0 -1 1602 2.89618074e-05</internalNodes>
          <leafValues>0.0802682564 -0.111978099</leafValues></_>
        <_>
          <internalNodes>0 -1 1603 -0.000947252207</internalNodes>
          <leafValues>0.117613934 -0.0729791597</leafValues></_>
        <_>
          <internalNodes>0 -1 1604 0.000108264168</internalNodes>
          <leafValues>0.0505159907 -0.16227825</leafValues></_>
        <_>
          <internalNodes>0 -1 1605 0.00601696922</internalNodes>
          <leafValues>-0.0321204625 0.262885392</leafValues></_>
        <_>
          <internalNodes>0 -1 1606 2.62958747e-05</internalNodes>
          <leafValues>0.0607848316 -0.157130986</leafValues></_>
        <_>
          <internalNodes>0 -1 1607 -0.00138394674</internalNodes>
          <leafValues>-0.535040796 0.015147713</leafValues></_>
        <_>
          <internalNodes>0 -1 1608 0.000762950047</internalNodes>
          <leafValues>-0.0572217517 0.133282468</leafValues></_>
        <_>
          <internalNodes>0 -1 1609 -0.0325254127</internalNodes>
          <leafValues>-0.978166521 0.00769010698</leafValues></_>
        <_>
          <internalNodes>0 -1 1593 8.08379555e-05</internalNodes>
          <leafValues>0.0409291647 -0.17043604</leafValues></_>
        <_>
          <internalNodes>0 -1 1610 0.000274046266</internalNodes>
          <leafValues>-0.0671340525 0.131213576</leafValues></_>
        <_>
          <internalNodes>0 -1 1610 -0.000276505569</internalNodes>
          <leafValues>0.119290993 -0.072165601</leafValues></_>
        <_>
          <internalNodes>0 -1 1611 0.000130986067</internalNodes>
          <leafValues>0.0508437902 -0.167268455</leafValues></_>
        <_>
          <internalNodes>0 -1 1612 0.00280322647</internalNodes>
          <leafValues>-0.0508444272 0.159298271</leafValues></_>
        <_>
          <internalNodes>0 -1 1613 0.0213014055</internalNodes>
          <leafValues>0.033287514 -0.301041991</leafValues></_>
        <_>
          <internalNodes>0 -1 1614 0.000880226493</internalNodes>
          <leafValues>-0.0300207753 0.265796512</leafValues></_>
        <_>
          <internalNodes>0 -1 1615 -0.0531421751</internalNodes>
          <leafValues>0.131204024 -0.0582122467</leafValues></_>
        <_>
          <internalNodes>0 -1 1616 -0.130954623</internalNodes>
          <leafValues>-0.0654964447 0.147129491</leafValues></_>
        <_>
          <internalNodes>0 -1 1614 2.9585517e-05</internalNodes>
          <leafValues>0.062184073 -0.135919586</leafValues></_>
        <_>
          <internalNodes>0 -1 1617 -0.00307897991</internalNodes>
          <leafValues>0.0180598125 -0.431501776</leafValues></_>
        <_>
          <internalNodes>0 -1 1618 0.00176095939</internalNodes>
          <leafValues>0.0241117831 -0.304194152</leafValues></_>
        <_>
          <internalNodes>0 -1 1619 -0.0040257182</internalNodes>
          <leafValues>0.031331569 -0.241216794</leafValues></_>
        <_>
          <internalNodes>0 -1 1620 -0.0320951268</internalNodes>
          <leafValues>-0.0759924278 0.102878861</leafValues></_>
        <_>
          <internalNodes>0 -1 1621 0.0267705787</internalNodes>
          <leafValues>-0.0307964608 0.252056241</leafValues></_>
        <_>
          <internalNodes>0 -1 1622 -0.0121519137</internalNodes>
          <leafValues>-0.0258900691 0.277592331</leafValues></_>
        <_>
          <internalNodes>0 -1 1623 -0.0211167373</internalNodes>
          <leafValues>0.0179891419 -0.429594487</leafValues></_>
        <_>
          <internalNodes>0 -1 1624 0.243587717</internalNodes>
          <leafValues>-0.0202479642 0.385608763</leafValues></_>
        <_>
          <internalNodes>0 -1 1625 2.4998455e-05</internalNodes>
          <leafValues>0.0543784834 -0.141326636</leafValues></_>
        <_>
          <internalNodes>0 -1 1626 -0.116159447</internalNodes>
          <leafValues>0.40036729 -0.0203171708</leafValues></_>
        <_>
          <internalNodes>0 -1 1627 -0.0371387936</internalNodes>
          <leafValues>-0.790152788 0.0103445742</leafValues></_>
        <_>
          <internalNodes>0 -1 1628 0.029732801</internalNodes>
          <leafValues>0.0157761537 -0.411515653</leafValues></_>
        <_>
          <internalNodes>0 -1 1629 0.00341194007</internalNodes>
          <leafValues>-0.0504913852 0.186767176</leafValues></_>
        <_>
          <internalNodes>0 -1 1630 -0.00217403867</internalNodes>
          <leafValues>-0.678796113 0.0114535345</leafValues></_>
        <_>
          <internalNodes>0 -1 1631 0.000330854324</internalNodes>
          <leafValues>-0.0781188011 0.0928761959</leafValues></_>
        <_>
          <internalNodes>0 -1 1631 -0.00186056318</internalNodes>
          <leafValues>0.229207888 -0.0405138321</leafValues></_>
        <_>
          <internalNodes>0 -1 1632 0.00262398738</internalNodes>
          <leafValues>0.0110577177 -0.719686568</leafValues></_>
        <_>
          <internalNodes>0 -1 1633 -0.0245832764</internalNodes>
          <leafValues>-0.439431936 0.0146017596</leafValues></_>
        <_>
          <internalNodes>0 -1 1634 2.63729653e-05</internalNodes>
          <leafValues>0.0529635847 -0.134808272</leafValues></_>
        <_>
          <internalNodes>0 -1 1635 0.0158872567</internalNodes>
          <leafValues>-0.0166611485 0.517729104</leafValues></_>
        <_>
          <internalNodes>0 -1 1636 -0.0050928928</internalNodes>
          <leafValues>-0.0168040823 0.397994041</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>11 11 3 12 -1</_>
        <_>12 11 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 14 10 -1</_>
        <_>17 10 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 3 8 -1</_>
        <_>11 3 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 9 16 -1</_>
        <_>7 8 9 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 14 12 -1</_>
        <_>17 9 7 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 14 4 -1</_>
        <_>7 11 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 3 12 -1</_>
        <_>12 12 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 12 4 -1</_>
        <_>6 14 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 17 18 2 -1</_>
        <_>1 18 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 21 3 -1</_>
        <_>2 5 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 6 10 -1</_>
        <_>8 1 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 15 -1</_>
        <_>23 3 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 24 15 -1</_>
        <_>12 7 12 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 19 -1</_>
        <_>1 0 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 7 4 -1</_>
        <_>8 15 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 4 8 -1</_>
        <_>9 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 4 12 -1</_>
        <_>0 11 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 2 8 -1</_>
        <_>11 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 23 22 -1</_>
        <_>1 13 23 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 20 -1</_>
        <_>12 1 12 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 4 3 -1</_>
        <_>17 10 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 14 10 -1</_>
        <_>7 9 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 4 9 -1</_>
        <_>11 14 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 20 3 -1</_>
        <_>1 3 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 2 8 -1</_>
        <_>11 16 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 12 14 -1</_>
        <_>18 10 6 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 20 -1</_>
        <_>23 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 3 3 -1</_>
        <_>22 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 5 24 -1</_>
        <_>1 12 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 5 -1</_>
        <_>1 8 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 20 5 -1</_>
        <_>14 17 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 15 3 -1</_>
        <_>1 22 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 16 2 -1</_>
        <_>6 18 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 1 8 -1</_>
        <_>9 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 1 8 -1</_>
        <_>22 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 13 2 -1</_>
        <_>7 16 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 2 4 -1</_>
        <_>23 9 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 3 9 -1</_>
        <_>17 18 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 4 22 -1</_>
        <_>19 12 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 2 6 -1</_>
        <_>0 12 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 8 4 -1</_>
        <_>4 20 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 6 5 -1</_>
        <_>12 10 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 4 2 -1</_>
        <_>12 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 12 3 4 -1</_>
        <_>14 14 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 20 10 -1</_>
        <_>10 14 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 20 18 -1</_>
        <_>3 15 20 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 22 18 -1</_>
        <_>12 5 11 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 3 4 -1</_>
        <_>10 7 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 18 8 6 -1</_>
        <_>20 18 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 20 16 -1</_>
        <_>2 16 20 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 6 12 -1</_>
        <_>9 16 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 9 12 -1</_>
        <_>14 0 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 21 3 2 -1</_>
        <_>22 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 10 2 -1</_>
        <_>2 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 21 3 -1</_>
        <_>8 1 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 8 10 -1</_>
        <_>10 0 4 5 2</_>
        <_>14 5 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 15 2 -1</_>
        <_>6 19 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 17 6 4 -1</_>
        <_>8 19 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 5 8 -1</_>
        <_>10 9 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 12 3 -1</_>
        <_>5 19 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 11 4 -1</_>
        <_>11 15 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 16 22 -1</_>
        <_>0 2 8 11 2</_>
        <_>8 13 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 22 6 -1</_>
        <_>1 21 22 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 2 8 -1</_>
        <_>20 10 1 4 2</_>
        <_>21 14 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 8 -1</_>
        <_>8 5 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 15 2 -1</_>
        <_>1 13 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 14 3 -1</_>
        <_>17 11 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 9 13 -1</_>
        <_>14 11 3 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 14 10 -1</_>
        <_>7 11 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 23 3 -1</_>
        <_>1 2 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 8 4 -1</_>
        <_>7 14 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 18 1 -1</_>
        <_>8 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 14 -1</_>
        <_>23 8 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 24 9 -1</_>
        <_>12 14 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 15 2 -1</_>
        <_>3 17 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 1 10 -1</_>
        <_>11 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 4 2 -1</_>
        <_>13 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 2 4 -1</_>
        <_>22 11 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 12 2 -1</_>
        <_>6 15 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 5 -1</_>
        <_>1 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 14 2 -1</_>
        <_>7 19 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 16 8 -1</_>
        <_>9 16 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 2 23 -1</_>
        <_>13 0 1 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 9 9 -1</_>
        <_>4 3 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 1 10 -1</_>
        <_>13 16 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 1 8 -1</_>
        <_>0 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 2 22 -1</_>
        <_>18 13 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 19 19 3 -1</_>
        <_>5 20 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 23 3 1 -1</_>
        <_>21 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 20 2 4 -1</_>
        <_>7 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 14 2 -1</_>
        <_>5 10 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 7 2 -1</_>
        <_>8 10 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 6 22 -1</_>
        <_>1 12 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 18 24 -1</_>
        <_>2 12 18 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 3 4 -1</_>
        <_>1 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 20 2 -1</_>
        <_>2 13 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 9 2 -1</_>
        <_>14 21 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 18 9 -1</_>
        <_>5 13 18 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 21 3 3 -1</_>
        <_>4 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 10 -1</_>
        <_>22 10 1 5 2</_>
        <_>23 15 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 23 10 1 -1</_>
        <_>19 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 20 5 4 -1</_>
        <_>10 22 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 10 2 -1</_>
        <_>8 23 10 1 2</_>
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
        <_>16 21 6 3 -1</_>
        <_>19 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 4 2 -1</_>
        <_>11 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 4 -1</_>
        <_>3 7 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 24 6 -1</_>
        <_>12 14 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 1 -1</_>
        <_>23 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 21 20 -1</_>
        <_>2 14 21 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 12 16 -1</_>
        <_>4 13 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 1 4 -1</_>
        <_>20 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 15 3 -1</_>
        <_>2 20 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 2 10 -1</_>
        <_>11 15 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 7 8 -1</_>
        <_>9 17 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 14 7 -1</_>
        <_>17 14 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 15 10 -1</_>
        <_>11 2 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 3 2 -1</_>
        <_>3 9 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 2 18 -1</_>
        <_>18 4 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 4 4 -1</_>
        <_>1 12 2 2 2</_>
        <_>3 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 4 5 -1</_>
        <_>3 19 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 6 14 -1</_>
        <_>3 9 3 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 2 8 -1</_>
        <_>2 11 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 3 1 -1</_>
        <_>4 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 15 1 -1</_>
        <_>9 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 10 6 -1</_>
        <_>4 15 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 3 12 -1</_>
        <_>19 15 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 9 3 15 -1</_>
        <_>21 14 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 2 11 -1</_>
        <_>21 10 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 16 6 7 -1</_>
        <_>21 16 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 4 22 -1</_>
        <_>2 2 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 2 11 -1</_>
        <_>3 10 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 4 10 -1</_>
        <_>4 11 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 14 20 -1</_>
        <_>1 4 7 10 2</_>
        <_>8 14 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 16 4 -1</_>
        <_>8 11 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 9 20 -1</_>
        <_>6 3 3 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 18 5 -1</_>
        <_>15 11 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 1 6 -1</_>
        <_>6 15 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 18 3 -1</_>
        <_>0 5 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 17 4 -1</_>
        <_>3 18 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 1 10 -1</_>
        <_>12 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 9 18 -1</_>
        <_>7 12 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 8 2 -1</_>
        <_>4 16 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 17 2 -1</_>
        <_>0 11 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 3 3 -1</_>
        <_>1 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 8 -1</_>
        <_>22 12 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 7 22 -1</_>
        <_>17 13 7 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 23 -1</_>
        <_>12 0 12 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 4 8 -1</_>
        <_>12 9 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 4 6 -1</_>
        <_>20 14 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 12 3 -1</_>
        <_>6 20 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 1 10 -1</_>
        <_>10 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 19 24 -1</_>
        <_>2 12 19 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 22 6 -1</_>
        <_>0 21 22 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 19 -1</_>
        <_>1 0 1 19 2</_>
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
        <_>10 3 14 3 -1</_>
        <_>10 4 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 12 -1</_>
        <_>23 11 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 2 12 -1</_>
        <_>22 8 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 21 6 3 -1</_>
        <_>20 21 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 20 8 -1</_>
        <_>10 16 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 12 2 -1</_>
        <_>10 15 6 1 2</_>
        <_>16 16 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 18 6 -1</_>
        <_>14 18 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 6 22 -1</_>
        <_>0 13 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 2 4 -1</_>
        <_>19 9 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 3 10 -1</_>
        <_>0 11 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 7 2 -1</_>
        <_>3 20 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 16 -1</_>
        <_>20 8 2 8 2</_>
        <_>22 16 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 1 2 -1</_>
        <_>4 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 22 12 -1</_>
        <_>1 14 22 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 2 2 -1</_>
        <_>22 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 6 18 -1</_>
        <_>10 10 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 2 8 -1</_>
        <_>13 16 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 20 6 2 -1</_>
        <_>9 21 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 10 1 -1</_>
        <_>5 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 10 4 -1</_>
        <_>5 20 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 6 4 -1</_>
        <_>3 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 13 8 -1</_>
        <_>3 10 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 10 4 -1</_>
        <_>7 14 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 13 5 2 -1</_>
        <_>14 14 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 16 18 -1</_>
        <_>4 10 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 2 -1</_>
        <_>0 11 1 1 2</_>
        <_>1 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 10 20 -1</_>
        <_>2 0 5 10 2</_>
        <_>7 10 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 10 14 -1</_>
        <_>5 0 5 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 5 2 -1</_>
        <_>12 17 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 1 2 -1</_>
        <_>17 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 6 9 -1</_>
        <_>16 4 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 12 2 -1</_>
        <_>5 8 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 1 4 -1</_>
        <_>10 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 1 2 -1</_>
        <_>16 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 3 1 -1</_>
        <_>5 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 1 9 -1</_>
        <_>23 17 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 2 14 -1</_>
        <_>0 9 1 7 2</_>
        <_>1 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 21 12 3 -1</_>
        <_>6 22 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 2 17 -1</_>
        <_>11 0 1 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 1 10 -1</_>
        <_>10 16 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 19 4 -1</_>
        <_>2 22 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 6 9 -1</_>
        <_>15 3 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 3 6 -1</_>
        <_>0 17 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 4 4 -1</_>
        <_>5 9 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 4 2 -1</_>
        <_>2 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 12 16 -1</_>
        <_>6 7 6 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 13 2 -1</_>
        <_>6 21 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 12 2 -1</_>
        <_>4 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 6 10 -1</_>
        <_>18 5 3 5 2</_>
        <_>21 10 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 8 1 -1</_>
        <_>20 15 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 6 2 -1</_>
        <_>15 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 23 16 1 -1</_>
        <_>13 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 10 2 -1</_>
        <_>8 23 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 8 8 -1</_>
        <_>9 0 4 4 2</_>
        <_>13 4 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 6 8 -1</_>
        <_>12 15 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 1 15 -1</_>
        <_>5 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 4 24 -1</_>
        <_>20 12 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 14 10 -1</_>
        <_>17 10 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 14 1 -1</_>
        <_>7 12 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 3 6 -1</_>
        <_>0 11 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 3 4 -1</_>
        <_>1 3 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 1 6 -1</_>
        <_>16 15 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 17 6 -1</_>
        <_>2 2 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 24 -1</_>
        <_>0 12 24 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 17 2 6 -1</_>
        <_>10 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 9 3 -1</_>
        <_>11 16 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 17 4 -1</_>
        <_>0 14 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 9 2 -1</_>
        <_>8 15 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 23 4 1 -1</_>
        <_>21 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 14 -1</_>
        <_>12 5 12 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 2 13 -1</_>
        <_>23 5 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 8 2 -1</_>
        <_>13 12 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 21 6 3 -1</_>
        <_>21 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 15 -1</_>
        <_>11 1 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 22 12 -1</_>
        <_>11 5 11 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 10 3 -1</_>
        <_>11 13 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 22 3 2 -1</_>
        <_>20 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 12 2 -1</_>
        <_>4 18 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 23 10 1 -1</_>
        <_>15 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 5 4 -1</_>
        <_>4 21 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 8 1 -1</_>
        <_>5 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 20 9 -1</_>
        <_>2 13 20 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 3 10 -1</_>
        <_>1 9 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 10 13 -1</_>
        <_>10 1 5 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 4 4 -1</_>
        <_>19 14 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 6 2 -1</_>
        <_>4 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 6 20 -1</_>
        <_>0 13 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 12 8 -1</_>
        <_>5 10 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 4 14 -1</_>
        <_>11 1 2 7 2</_>
        <_>13 8 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 16 3 -1</_>
        <_>2 20 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 16 3 -1</_>
        <_>5 22 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 18 9 -1</_>
        <_>9 5 6 9 2</_>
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
        <_>10 0 10 24 -1</_>
        <_>10 8 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 3 10 -1</_>
        <_>11 16 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 13 2 -1</_>
        <_>4 19 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 8 4 -1</_>
        <_>5 20 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 3 12 -1</_>
        <_>3 13 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 16 16 -1</_>
        <_>16 0 8 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 3 14 -1</_>
        <_>3 17 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 18 8 -1</_>
        <_>14 16 9 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 22 5 2 -1</_>
        <_>7 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 17 16 7 -1</_>
        <_>9 17 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 4 4 -1</_>
        <_>11 19 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 9 7 -1</_>
        <_>12 3 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 6 -1</_>
        <_>23 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 6 2 -1</_>
        <_>1 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 1 6 -1</_>
        <_>23 11 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 3 12 -1</_>
        <_>11 16 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 1 8 -1</_>
        <_>8 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 13 2 2 -1</_>
        <_>21 14 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 20 11 4 -1</_>
        <_>4 22 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 1 4 -1</_>
        <_>0 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 3 16 -1</_>
        <_>20 16 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 3 3 -1</_>
        <_>11 14 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 1 4 -1</_>
        <_>21 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 22 2 -1</_>
        <_>0 1 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 2 4 -1</_>
        <_>1 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 12 2 -1</_>
        <_>4 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 2 7 -1</_>
        <_>1 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 12 -1</_>
        <_>1 11 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 9 -1</_>
        <_>2 9 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 2 3 -1</_>
        <_>2 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 15 3 -1</_>
        <_>9 12 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 12 16 -1</_>
        <_>16 0 4 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 10 1 -1</_>
        <_>10 12 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 4 4 -1</_>
        <_>19 12 2 2 2</_>
        <_>21 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 21 7 -1</_>
        <_>9 5 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 21 8 -1</_>
        <_>8 0 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 10 8 -1</_>
        <_>13 9 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 4 -1</_>
        <_>22 3 1 2 2</_>
        <_>23 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 8 2 -1</_>
        <_>8 10 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 4 24 -1</_>
        <_>18 12 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 1 6 -1</_>
        <_>11 15 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 16 3 -1</_>
        <_>5 16 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 14 2 10 -1</_>
        <_>18 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 23 3 1 -1</_>
        <_>16 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 4 24 -1</_>
        <_>3 12 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 1 2 -1</_>
        <_>2 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 12 3 -1</_>
        <_>5 22 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 19 6 4 -1</_>
        <_>14 21 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 1 12 -1</_>
        <_>5 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 9 4 -1</_>
        <_>2 16 9 2 2</_>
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
        <_>2 9 21 14 -1</_>
        <_>2 16 21 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 20 6 4 -1</_>
        <_>19 20 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 14 -1</_>
        <_>21 10 1 7 2</_>
        <_>22 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 16 -1</_>
        <_>20 7 2 8 2</_>
        <_>22 15 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 12 3 -1</_>
        <_>9 6 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 6 9 -1</_>
        <_>13 13 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 24 9 -1</_>
        <_>12 9 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 12 12 -1</_>
        <_>5 0 6 6 2</_>
        <_>11 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 4 12 -1</_>
        <_>17 13 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 3 20 -1</_>
        <_>21 13 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 5 14 -1</_>
        <_>0 17 5 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 1 20 -1</_>
        <_>2 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 14 13 -1</_>
        <_>7 10 7 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 3 18 -1</_>
        <_>22 4 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 15 9 -1</_>
        <_>2 14 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 1 8 -1</_>
        <_>14 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 1 14 -1</_>
        <_>19 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 9 1 -1</_>
        <_>3 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 12 -1</_>
        <_>23 10 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 18 -1</_>
        <_>0 5 1 9 2</_>
        <_>1 14 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 22 1 -1</_>
        <_>13 23 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 23 4 -1</_>
        <_>0 22 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 6 -1</_>
        <_>0 2 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 3 13 -1</_>
        <_>1 7 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 1 3 -1</_>
        <_>14 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 3 9 -1</_>
        <_>12 1 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 20 -1</_>
        <_>23 1 1 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 5 12 -1</_>
        <_>19 14 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 6 4 -1</_>
        <_>1 14 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 4 4 -1</_>
        <_>7 17 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 2 12 -1</_>
        <_>10 17 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 1 6 -1</_>
        <_>12 18 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 18 9 -1</_>
        <_>9 5 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 6 2 -1</_>
        <_>7 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 3 3 -1</_>
        <_>3 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 1 6 -1</_>
        <_>19 13 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 2 8 -1</_>
        <_>0 11 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 22 -1</_>
        <_>0 13 24 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 1 6 -1</_>
        <_>9 16 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 12 2 -1</_>
        <_>9 11 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 3 2 -1</_>
        <_>17 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 9 20 -1</_>
        <_>8 14 9 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 9 1 -1</_>
        <_>6 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 20 8 3 -1</_>
        <_>20 20 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 10 15 -1</_>
        <_>19 9 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 9 -1</_>
        <_>8 5 8 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 18 2 4 -1</_>
        <_>23 18 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 2 10 -1</_>
        <_>1 12 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 17 19 4 -1</_>
        <_>3 19 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 4 12 -1</_>
        <_>10 10 2 6 2</_>
        <_>12 16 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 8 2 -1</_>
        <_>6 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 6 2 -1</_>
        <_>7 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 2 2 -1</_>
        <_>7 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 10 2 -1</_>
        <_>0 14 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 4 -1</_>
        <_>9 14 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 7 10 -1</_>
        <_>0 14 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 10 12 -1</_>
        <_>7 10 5 6 2</_>
        <_>12 16 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 10 -1</_>
        <_>0 14 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 6 1 -1</_>
        <_>15 17 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 4 9 -1</_>
        <_>4 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 3 2 -1</_>
        <_>0 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 20 6 4 -1</_>
        <_>17 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 11 8 -1</_>
        <_>6 12 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 10 2 -1</_>
        <_>0 12 5 1 2</_>
        <_>5 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 8 15 -1</_>
        <_>8 11 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 21 -1</_>
        <_>2 7 20 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 2 6 -1</_>
        <_>3 17 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 6 3 -1</_>
        <_>3 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 3 1 -1</_>
        <_>1 22 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 12 6 -1</_>
        <_>6 4 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 3 4 -1</_>
        <_>13 19 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 9 3 -1</_>
        <_>9 22 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 20 3 3 -1</_>
        <_>21 21 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 22 8 2 -1</_>
        <_>17 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 14 4 2 -1</_>
        <_>17 15 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 2 2 -1</_>
        <_>18 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 2 -1</_>
        <_>1 0 11 1 2</_>
        <_>12 1 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 2 -1</_>
        <_>23 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 3 10 -1</_>
        <_>12 8 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 6 1 -1</_>
        <_>11 12 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 20 12 -1</_>
        <_>3 2 10 6 2</_>
        <_>13 8 10 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 12 -1</_>
        <_>11 12 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 2 4 -1</_>
        <_>21 13 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 4 -1</_>
        <_>22 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 22 20 -1</_>
        <_>0 4 11 10 2</_>
        <_>11 14 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 22 2 -1</_>
        <_>0 20 11 1 2</_>
        <_>11 21 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 2 1 -1</_>
        <_>3 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 17 3 1 -1</_>
        <_>9 17 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 1 6 -1</_>
        <_>11 12 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 2 24 -1</_>
        <_>7 0 1 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 22 8 -1</_>
        <_>0 10 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 1 3 -1</_>
        <_>8 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 6 3 -1</_>
        <_>6 9 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 14 4 -1</_>
        <_>6 8 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 1 6 -1</_>
        <_>9 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 3 7 -1</_>
        <_>22 4 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 18 2 -1</_>
        <_>8 13 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 12 8 -1</_>
        <_>10 8 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 9 6 -1</_>
        <_>7 17 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 16 18 -1</_>
        <_>3 10 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 3 3 -1</_>
        <_>1 6 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 14 10 -1</_>
        <_>17 11 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 4 7 -1</_>
        <_>19 10 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 17 -1</_>
        <_>19 4 1 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 5 18 -1</_>
        <_>1 14 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 8 2 -1</_>
        <_>5 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 21 -1</_>
        <_>0 8 24 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 18 3 -1</_>
        <_>10 18 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 1 8 -1</_>
        <_>17 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 5 22 -1</_>
        <_>0 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 14 1 -1</_>
        <_>17 12 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 1 10 -1</_>
        <_>22 10 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 2 14 -1</_>
        <_>11 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 23 6 1 -1</_>
        <_>11 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 9 2 -1</_>
        <_>3 17 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 12 12 -1</_>
        <_>6 9 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 20 14 -1</_>
        <_>10 1 10 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 22 8 2 -1</_>
        <_>8 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 14 -1</_>
        <_>10 1 1 7 2</_>
        <_>11 8 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 20 4 -1</_>
        <_>2 14 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 9 3 -1</_>
        <_>10 19 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 21 14 3 -1</_>
        <_>3 22 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 6 5 -1</_>
        <_>12 10 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 2 22 -1</_>
        <_>6 2 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 2 12 -1</_>
        <_>1 4 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 22 18 2 -1</_>
        <_>11 22 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 5 4 -1</_>
        <_>4 21 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 14 3 -1</_>
        <_>5 12 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 3 8 -1</_>
        <_>22 10 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 13 2 -1</_>
        <_>0 14 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 2 2 -1</_>
        <_>7 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 2 22 -1</_>
        <_>13 0 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 20 6 2 -1</_>
        <_>21 20 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 1 20 -1</_>
        <_>23 13 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 1 3 -1</_>
        <_>0 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 2 12 -1</_>
        <_>23 12 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 2 10 -1</_>
        <_>22 11 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 22 10 -1</_>
        <_>13 5 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 21 1 -1</_>
        <_>8 7 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 8 12 -1</_>
        <_>16 14 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 8 4 -1</_>
        <_>8 14 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 5 4 -1</_>
        <_>10 15 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 12 8 -1</_>
        <_>6 14 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 18 2 2 -1</_>
        <_>13 19 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 7 10 -1</_>
        <_>9 17 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 4 15 -1</_>
        <_>21 8 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 23 8 1 -1</_>
        <_>18 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 6 6 -1</_>
        <_>2 1 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 6 3 -1</_>
        <_>17 1 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 15 1 -1</_>
        <_>10 7 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 14 4 -1</_>
        <_>10 1 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 1 12 -1</_>
        <_>2 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 2 6 -1</_>
        <_>2 15 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 6 10 -1</_>
        <_>11 15 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 21 3 -1</_>
        <_>1 13 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 22 18 2 -1</_>
        <_>3 23 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 13 3 -1</_>
        <_>3 20 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 22 2 -1</_>
        <_>1 13 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 11 2 -1</_>
        <_>7 13 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 20 22 -1</_>
        <_>3 12 20 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 2 1 -1</_>
        <_>1 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 10 2 -1</_>
        <_>9 7 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 5 6 -1</_>
        <_>10 15 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 13 6 -1</_>
        <_>10 2 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 10 3 -1</_>
        <_>5 21 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 22 3 2 -1</_>
        <_>18 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 2 13 -1</_>
        <_>21 7 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 23 6 1 -1</_>
        <_>21 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 2 -1</_>
        <_>1 10 2 1 2</_>
        <_>3 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 18 2 -1</_>
        <_>2 7 9 1 2</_>
        <_>11 8 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 8 12 -1</_>
        <_>8 0 4 6 2</_>
        <_>12 6 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 12 16 -1</_>
        <_>6 10 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 11 2 -1</_>
        <_>6 18 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 16 3 4 -1</_>
        <_>13 18 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 17 1 3 -1</_>
        <_>15 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 15 3 -1</_>
        <_>9 22 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 7 18 -1</_>
        <_>10 12 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 12 2 -1</_>
        <_>2 9 6 1 2</_>
        <_>8 10 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 4 2 -1</_>
        <_>6 10 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 4 -1</_>
        <_>22 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 18 2 -1</_>
        <_>2 1 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 2 2 -1</_>
        <_>1 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 6 2 -1</_>
        <_>11 9 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 12 22 -1</_>
        <_>9 2 6 11 2</_>
        <_>15 13 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 10 9 -1</_>
        <_>6 7 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 3 2 -1</_>
        <_>18 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 14 2 -1</_>
        <_>9 14 7 1 2</_>
        <_>16 15 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 1 2 -1</_>
        <_>19 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 6 2 -1</_>
        <_>10 6 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 22 2 -1</_>
        <_>0 2 11 1 2</_>
        <_>11 3 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 2 1 -1</_>
        <_>15 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 18 12 3 -1</_>
        <_>12 18 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 3 4 -1</_>
        <_>5 4 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 2 10 -1</_>
        <_>15 15 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 8 2 -1</_>
        <_>15 16 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 4 16 -1</_>
        <_>2 16 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 2 15 -1</_>
        <_>18 8 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 4 4 -1</_>
        <_>19 10 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 12 5 -1</_>
        <_>8 16 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 14 6 2 -1</_>
        <_>20 14 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 6 5 -1</_>
        <_>4 19 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 13 15 8 -1</_>
        <_>5 17 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 1 -1</_>
        <_>12 2 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 3 1 -1</_>
        <_>2 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 12 8 -1</_>
        <_>12 3 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 1 3 -1</_>
        <_>0 20 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 2 18 -1</_>
        <_>22 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 16 1 -1</_>
        <_>8 11 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 1 10 -1</_>
        <_>7 16 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 24 -1</_>
        <_>2 12 22 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 2 10 -1</_>
        <_>15 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 22 -1</_>
        <_>0 11 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 9 1 -1</_>
        <_>10 17 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 20 7 -1</_>
        <_>14 17 10 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 10 4 -1</_>
        <_>1 14 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 24 4 -1</_>
        <_>0 22 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 16 -1</_>
        <_>15 0 9 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 18 -1</_>
        <_>23 1 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 15 6 4 -1</_>
        <_>13 17 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 1 12 -1</_>
        <_>11 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 1 20 -1</_>
        <_>0 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 1 3 -1</_>
        <_>0 22 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 7 3 -1</_>
        <_>7 20 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 2 6 -1</_>
        <_>13 15 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 16 12 -1</_>
        <_>10 0 8 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 2 3 -1</_>
        <_>22 5 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 10 2 -1</_>
        <_>2 12 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 12 11 -1</_>
        <_>18 12 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 20 10 2 -1</_>
        <_>9 20 5 1 2</_>
        <_>14 21 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 6 -1</_>
        <_>23 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 18 2 -1</_>
        <_>3 1 9 1 2</_>
        <_>12 2 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 22 1 -1</_>
        <_>11 23 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 13 10 -1</_>
        <_>5 12 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 1 10 -1</_>
        <_>3 15 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 7 -1</_>
        <_>22 0 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 5 2 -1</_>
        <_>10 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 7 2 -1</_>
        <_>9 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 16 -1</_>
        <_>14 0 1 8 2</_>
        <_>15 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 12 10 -1</_>
        <_>7 1 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 19 9 -1</_>
        <_>0 13 19 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 3 10 -1</_>
        <_>1 7 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 23 6 1 -1</_>
        <_>15 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 7 21 -1</_>
        <_>8 9 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 21 6 -1</_>
        <_>1 21 21 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 14 6 -1</_>
        <_>6 10 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 9 2 -1</_>
        <_>14 10 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 4 6 -1</_>
        <_>2 18 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 4 2 -1</_>
        <_>2 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 6 2 -1</_>
        <_>5 19 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 3 10 -1</_>
        <_>9 8 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 2 14 -1</_>
        <_>2 8 1 7 2</_>
        <_>3 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 22 8 2 -1</_>
        <_>2 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 16 6 -1</_>
        <_>3 16 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 12 -1</_>
        <_>22 8 1 6 2</_>
        <_>23 14 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 7 2 -1</_>
        <_>13 14 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 3 1 -1</_>
        <_>3 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 1 18 -1</_>
        <_>1 14 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 12 1 -1</_>
        <_>6 17 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 4 11 -1</_>
        <_>5 9 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 9 10 -1</_>
        <_>8 16 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 9 3 -1</_>
        <_>10 19 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 13 3 -1</_>
        <_>7 19 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 8 13 -1</_>
        <_>14 5 4 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 10 -1</_>
        <_>1 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 2 6 -1</_>
        <_>2 7 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 2 2 -1</_>
        <_>4 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 2 1 -1</_>
        <_>16 0 1 1 2</_>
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
        <_>7 0 1 4 -1</_>
        <_>7 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 15 2 -1</_>
        <_>4 1 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 12 -1</_>
        <_>23 6 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 3 2 -1</_>
        <_>18 15 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 10 4 -1</_>
        <_>13 15 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 4 14 -1</_>
        <_>21 5 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 22 6 2 -1</_>
        <_>19 22 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 1 4 -1</_>
        <_>4 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 3 5 -1</_>
        <_>20 8 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 20 -1</_>
        <_>8 2 8 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 12 5 -1</_>
        <_>10 12 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 12 4 -1</_>
        <_>6 18 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 3 8 -1</_>
        <_>10 4 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 6 -1</_>
        <_>0 2 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 18 18 -1</_>
        <_>5 7 18 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 2 14 -1</_>
        <_>13 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 12 14 -1</_>
        <_>13 8 6 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 14 -1</_>
        <_>1 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 23 4 1 -1</_>
        <_>20 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 8 2 -1</_>
        <_>7 21 4 1 2</_>
        <_>11 22 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 2 4 -1</_>
        <_>13 19 1 2 2</_>
        <_>14 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 18 -1</_>
        <_>0 7 22 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 15 -1</_>
        <_>1 5 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 3 16 -1</_>
        <_>12 8 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 20 2 -1</_>
        <_>3 15 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 22 16 -1</_>
        <_>0 15 22 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 19 9 1 -1</_>
        <_>8 19 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 2 2 -1</_>
        <_>2 15 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 2 1 -1</_>
        <_>2 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 1 4 -1</_>
        <_>6 19 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 2 3 -1</_>
        <_>6 16 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 5 2 -1</_>
        <_>19 12 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 12 2 -1</_>
        <_>7 20 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 10 2 -1</_>
        <_>14 20 5 1 2</_>
        <_>19 21 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 14 8 -1</_>
        <_>17 9 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 1 22 -1</_>
        <_>2 13 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 3 15 -1</_>
        <_>1 9 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 15 9 -1</_>
        <_>7 14 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 22 3 -1</_>
        <_>2 22 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 9 1 -1</_>
        <_>10 17 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 18 19 -1</_>
        <_>9 1 6 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 1 -1</_>
        <_>1 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 4 2 -1</_>
        <_>7 15 2 1 2</_>
        <_>9 16 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 24 6 -1</_>
        <_>12 13 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 1 3 -1</_>
        <_>9 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 16 14 -1</_>
        <_>0 1 8 7 2</_>
        <_>8 8 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 16 -1</_>
        <_>0 5 1 8 2</_>
        <_>1 13 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 22 10 2 -1</_>
        <_>15 22 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 1 3 -1</_>
        <_>10 17 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 2 4 -1</_>
        <_>9 15 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 1 14 -1</_>
        <_>12 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 3 2 -1</_>
        <_>10 15 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 14 2 -1</_>
        <_>1 13 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 2 -1</_>
        <_>22 3 1 1 2</_>
        <_>23 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 1 4 -1</_>
        <_>12 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 16 12 2 -1</_>
        <_>7 17 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 4 2 -1</_>
        <_>10 19 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 6 14 -1</_>
        <_>9 1 3 7 2</_>
        <_>12 8 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 8 6 -1</_>
        <_>7 6 4 3 2</_>
        <_>11 9 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 22 2 2 -1</_>
        <_>23 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 5 2 -1</_>
        <_>4 17 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 13 2 2 -1</_>
        <_>21 14 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 23 18 1 -1</_>
        <_>15 23 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 2 14 -1</_>
        <_>6 8 1 7 2</_>
        <_>7 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 6 7 -1</_>
        <_>3 15 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 1 6 -1</_>
        <_>1 12 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 3 11 -1</_>
        <_>1 1 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 20 2 -1</_>
        <_>1 1 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 4 2 -1</_>
        <_>0 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 23 6 1 -1</_>
        <_>11 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 4 8 -1</_>
        <_>10 13 2 4 2</_>
        <_>12 17 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 5 8 -1</_>
        <_>0 14 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 3 18 -1</_>
        <_>15 9 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 10 3 -1</_>
        <_>7 20 10 1 2</_>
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
        <_>6 21 6 2 -1</_>
        <_>6 21 3 1 2</_>
        <_>9 22 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 20 6 4 -1</_>
        <_>21 20 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 12 2 -1</_>
        <_>0 12 6 1 2</_>
        <_>6 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 4 2 -1</_>
        <_>4 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 6 15 -1</_>
        <_>21 9 3 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 8 1 -1</_>
        <_>13 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 1 14 -1</_>
        <_>14 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 14 21 -1</_>
        <_>10 8 14 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 6 -1</_>
        <_>9 0 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 24 2 -1</_>
        <_>8 7 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 15 -1</_>
        <_>6 10 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 21 -1</_>
        <_>0 7 24 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 2 -1</_>
        <_>20 9 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 13 4 -1</_>
        <_>4 10 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 4 2 -1</_>
        <_>15 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 4 2 -1</_>
        <_>9 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 6 14 -1</_>
        <_>10 10 3 7 2</_>
        <_>13 17 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 6 2 -1</_>
        <_>6 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 4 2 -1</_>
        <_>20 13 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 9 8 -1</_>
        <_>3 12 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 11 2 -1</_>
        <_>1 12 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 1 14 -1</_>
        <_>20 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 5 22 -1</_>
        <_>17 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 19 1 4 -1</_>
        <_>17 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 1 2 -1</_>
        <_>0 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 20 2 -1</_>
        <_>0 1 10 1 2</_>
        <_>10 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 6 8 -1</_>
        <_>8 10 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 21 2 -1</_>
        <_>1 2 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 12 -1</_>
        <_>1 11 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 2 8 -1</_>
        <_>1 16 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 13 21 -1</_>
        <_>0 10 13 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 6 24 -1</_>
        <_>1 12 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 6 3 -1</_>
        <_>10 5 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 18 2 -1</_>
        <_>5 7 9 1 2</_>
        <_>14 8 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 6 6 -1</_>
        <_>10 18 3 3 2</_>
        <_>13 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 2 10 -1</_>
        <_>22 12 1 5 2</_>
        <_>23 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 2 1 -1</_>
        <_>20 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 20 2 -1</_>
        <_>4 1 10 1 2</_>
        <_>14 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 2 4 -1</_>
        <_>6 0 1 2 2</_>
        <_>7 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 4 4 -1</_>
        <_>7 19 2 2 2</_>
        <_>9 21 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 2 3 -1</_>
        <_>6 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 8 3 -1</_>
        <_>2 3 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 12 16 -1</_>
        <_>4 0 4 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 7 2 -1</_>
        <_>8 6 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 22 9 -1</_>
        <_>11 15 11 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 2 15 -1</_>
        <_>22 14 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 2 8 -1</_>
        <_>20 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 21 18 -1</_>
        <_>0 6 21 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 11 -1</_>
        <_>2 9 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 18 6 -1</_>
        <_>9 8 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 2 19 -1</_>
        <_>17 2 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 8 2 -1</_>
        <_>12 17 4 1 2</_>
        <_>16 18 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 14 6 -1</_>
        <_>17 9 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 3 12 -1</_>
        <_>2 16 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 11 8 -1</_>
        <_>2 6 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 6 3 -1</_>
        <_>13 12 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 6 4 -1</_>
        <_>11 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 4 6 -1</_>
        <_>7 15 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 5 12 -1</_>
        <_>9 15 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 21 14 -1</_>
        <_>9 5 7 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 2 1 -1</_>
        <_>2 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 2 -1</_>
        <_>12 12 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 12 2 -1</_>
        <_>13 11 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 9 3 12 -1</_>
        <_>22 9 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 5 2 -1</_>
        <_>0 10 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 7 18 -1</_>
        <_>17 13 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 23 8 1 -1</_>
        <_>9 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 6 1 -1</_>
        <_>4 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 8 3 -1</_>
        <_>9 19 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 19 1 4 -1</_>
        <_>16 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 8 -1</_>
        <_>1 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 4 -1</_>
        <_>23 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 1 3 -1</_>
        <_>23 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 4 8 -1</_>
        <_>8 9 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 12 -1</_>
        <_>21 10 1 6 2</_>
        <_>22 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 8 -1</_>
        <_>22 12 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 2 3 -1</_>
        <_>0 19 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 6 4 -1</_>
        <_>3 19 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 6 14 -1</_>
        <_>11 0 3 7 2</_>
        <_>14 7 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 2 10 -1</_>
        <_>18 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 2 2 -1</_>
        <_>12 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 14 6 -1</_>
        <_>8 15 7 3 2</_>
        <_>15 18 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 4 4 -1</_>
        <_>11 14 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 7 4 -1</_>
        <_>9 21 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 22 10 2 -1</_>
        <_>19 22 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 6 14 -1</_>
        <_>10 9 3 7 2</_>
        <_>13 16 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 2 1 -1</_>
        <_>18 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 8 18 -1</_>
        <_>8 0 4 9 2</_>
        <_>12 9 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 21 7 -1</_>
        <_>9 1 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 23 3 -1</_>
        <_>0 3 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 10 8 -1</_>
        <_>8 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 11 10 -1</_>
        <_>5 10 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 8 12 -1</_>
        <_>7 17 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 1 2 -1</_>
        <_>2 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 2 4 -1</_>
        <_>12 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 6 2 -1</_>
        <_>9 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 6 12 -1</_>
        <_>11 7 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 3 16 -1</_>
        <_>1 9 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 2 18 -1</_>
        <_>12 7 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 13 2 -1</_>
        <_>9 13 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 9 2 -1</_>
        <_>10 13 9 1 2</_>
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
        <_>3 0 21 2 -1</_>
        <_>3 1 21 1 2</_>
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
        <_>11 9 2 12 -1</_>
        <_>11 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 3 8 -1</_>
        <_>6 12 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 21 8 -1</_>
        <_>2 11 21 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 4 2 -1</_>
        <_>12 10 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 14 12 -1</_>
        <_>5 13 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 3 15 -1</_>
        <_>18 12 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 4 9 -1</_>
        <_>17 18 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 6 4 -1</_>
        <_>21 9 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 1 2 -1</_>
        <_>6 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 12 2 -1</_>
        <_>2 10 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 2 18 -1</_>
        <_>8 0 1 9 2</_>
        <_>9 9 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 2 2 -1</_>
        <_>3 14 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 12 2 -1</_>
        <_>1 14 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 18 5 -1</_>
        <_>15 19 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 4 12 -1</_>
        <_>8 12 2 6 2</_>
        <_>10 18 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 2 7 -1</_>
        <_>22 8 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 22 13 2 -1</_>
        <_>11 23 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 1 2 -1</_>
        <_>10 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 13 8 11 -1</_>
        <_>20 13 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 6 4 -1</_>
        <_>12 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 20 2 -1</_>
        <_>2 12 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 13 2 10 -1</_>
        <_>23 13 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 1 14 -1</_>
        <_>23 14 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 1 9 -1</_>
        <_>15 16 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 19 3 -1</_>
        <_>5 15 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 12 -1</_>
        <_>20 14 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 3 6 -1</_>
        <_>11 12 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 4 -1</_>
        <_>0 14 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 4 11 -1</_>
        <_>3 9 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 14 -1</_>
        <_>3 10 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 4 8 -1</_>
        <_>11 12 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 4 -1</_>
        <_>22 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 9 2 11 -1</_>
        <_>22 9 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 20 6 4 -1</_>
        <_>4 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 3 12 -1</_>
        <_>7 11 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 15 1 8 -1</_>
        <_>23 19 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 21 4 3 -1</_>
        <_>20 22 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 21 11 -1</_>
        <_>8 12 7 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 12 15 -1</_>
        <_>11 9 6 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 3 16 -1</_>
        <_>8 16 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 10 10 -1</_>
        <_>5 14 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 2 15 -1</_>
        <_>3 7 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 2 16 -1</_>
        <_>2 7 1 8 2</_>
        <_>3 15 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 1 6 -1</_>
        <_>5 15 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 2 16 -1</_>
        <_>19 7 1 8 2</_>
        <_>20 15 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 14 8 -1</_>
        <_>8 5 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 20 -1</_>
        <_>0 14 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 14 4 -1</_>
        <_>16 11 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 3 19 -1</_>
        <_>12 5 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 18 1 -1</_>
        <_>6 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 2 -1</_>
        <_>5 0 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 1 3 -1</_>
        <_>11 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 13 3 -1</_>
        <_>10 4 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 23 4 -1</_>
        <_>1 22 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 19 12 -1</_>
        <_>5 6 19 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 24 -1</_>
        <_>2 12 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 16 1 -1</_>
        <_>11 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 7 2 -1</_>
        <_>3 16 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 1 6 -1</_>
        <_>9 15 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 2 -1</_>
        <_>22 0 1 1 2</_>
        <_>23 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 14 4 -1</_>
        <_>9 13 7 2 2</_>
        <_>16 15 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 20 3 4 -1</_>
        <_>21 20 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 18 1 -1</_>
        <_>9 20 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 5 2 -1</_>
        <_>18 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 3 8 -1</_>
        <_>0 5 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 1 8 -1</_>
        <_>0 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 20 8 -1</_>
        <_>2 19 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 6 4 -1</_>
        <_>3 20 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 6 1 -1</_>
        <_>3 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 2 3 -1</_>
        <_>9 16 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 3 7 -1</_>
        <_>1 10 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 12 6 -1</_>
        <_>6 14 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 17 3 -1</_>
        <_>1 22 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 18 2 -1</_>
        <_>3 15 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 3 6 -1</_>
        <_>0 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 3 5 -1</_>
        <_>11 4 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 2 3 -1</_>
        <_>11 17 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 6 16 -1</_>
        <_>20 7 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 20 2 -1</_>
        <_>1 1 10 1 2</_>
        <_>11 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 20 2 -1</_>
        <_>4 1 10 1 2</_>
        <_>14 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 7 3 -1</_>
        <_>9 3 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 9 2 -1</_>
        <_>3 13 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 14 2 -1</_>
        <_>2 13 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 21 16 -1</_>
        <_>9 3 7 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 21 2 2 -1</_>
        <_>23 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 8 8 -1</_>
        <_>16 15 4 4 2</_>
        <_>20 19 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 2 18 -1</_>
        <_>18 2 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 6 24 -1</_>
        <_>16 12 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 12 2 -1</_>
        <_>11 11 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 13 2 -1</_>
        <_>3 11 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 12 9 -1</_>
        <_>3 14 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 4 12 -1</_>
        <_>9 11 2 6 2</_>
        <_>11 17 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 6 12 -1</_>
        <_>10 3 3 6 2</_>
        <_>13 9 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 18 10 -1</_>
        <_>3 10 18 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 22 2 -1</_>
        <_>2 14 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 12 8 -1</_>
        <_>9 0 6 4 2</_>
        <_>15 4 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 1 6 -1</_>
        <_>6 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 8 2 -1</_>
        <_>5 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 1 2 -1</_>
        <_>7 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 18 8 -1</_>
        <_>0 12 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 23 -1</_>
        <_>12 1 12 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 2 15 -1</_>
        <_>10 7 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 4 2 -1</_>
        <_>3 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 10 13 -1</_>
        <_>15 7 5 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 14 6 4 -1</_>
        <_>16 16 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 15 -1</_>
        <_>23 7 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 1 -1</_>
        <_>1 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 20 2 -1</_>
        <_>0 0 10 1 2</_>
        <_>10 1 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 16 2 -1</_>
        <_>4 0 8 1 2</_>
        <_>12 1 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 9 14 -1</_>
        <_>11 7 9 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 22 4 2 -1</_>
        <_>17 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 22 1 2 -1</_>
        <_>16 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 22 -1</_>
        <_>1 1 1 22 2</_>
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
        <_>19 12 1 2 -1</_>
        <_>19 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 12 7 -1</_>
        <_>15 15 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 22 4 2 -1</_>
        <_>19 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 6 2 -1</_>
        <_>10 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 8 4 -1</_>
        <_>8 13 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 18 1 -1</_>
        <_>12 12 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 21 8 -1</_>
        <_>2 9 21 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 12 15 -1</_>
        <_>5 5 12 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 22 12 -1</_>
        <_>1 8 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 23 2 1 -1</_>
        <_>19 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 22 15 2 -1</_>
        <_>5 23 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 13 1 10 -1</_>
        <_>20 18 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 12 14 -1</_>
        <_>5 17 12 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 3 2 -1</_>
        <_>11 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 4 13 -1</_>
        <_>18 11 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 6 3 -1</_>
        <_>13 13 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 2 23 -1</_>
        <_>20 1 1 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 18 2 -1</_>
        <_>2 12 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 1 3 -1</_>
        <_>14 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 16 10 -1</_>
        <_>5 0 8 5 2</_>
        <_>13 5 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 1 1 2 -1</_>
        <_>23 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 16 2 -1</_>
        <_>6 4 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 4 2 -1</_>
        <_>13 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 2 7 -1</_>
        <_>21 11 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 18 -1</_>
        <_>11 9 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 10 3 -1</_>
        <_>6 19 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 14 10 -1</_>
        <_>17 9 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 20 10 -1</_>
        <_>3 5 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 3 1 -1</_>
        <_>13 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 23 3 1 -1</_>
        <_>22 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 7 3 16 -1</_>
        <_>21 15 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 16 1 -1</_>
        <_>8 12 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 12 1 -1</_>
        <_>10 17 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 6 1 -1</_>
        <_>2 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 14 9 4 -1</_>
        <_>14 14 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 4 8 -1</_>
        <_>19 15 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 8 -1</_>
        <_>0 9 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 21 6 -1</_>
        <_>8 1 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 20 9 4 -1</_>
        <_>4 22 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 22 2 2 -1</_>
        <_>22 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 16 3 -1</_>
        <_>8 5 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 3 3 -1</_>
        <_>1 15 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 4 6 -1</_>
        <_>10 21 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 1 2 -1</_>
        <_>12 19 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 21 9 -1</_>
        <_>2 18 21 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 14 4 -1</_>
        <_>5 14 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 24 -1</_>
        <_>15 0 1 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 8 6 -1</_>
        <_>4 15 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 21 2 -1</_>
        <_>7 19 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 2 2 -1</_>
        <_>3 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 5 24 -1</_>
        <_>2 12 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 3 2 -1</_>
        <_>11 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 20 11 3 -1</_>
        <_>7 21 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 8 14 -1</_>
        <_>7 0 4 7 2</_>
        <_>11 7 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 19 3 1 -1</_>
        <_>12 19 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 22 3 -1</_>
        <_>1 14 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 2 1 -1</_>
        <_>18 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 20 2 -1</_>
        <_>3 2 10 1 2</_>
        <_>13 3 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 2 6 -1</_>
        <_>7 3 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 1 14 -1</_>
        <_>11 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 1 10 -1</_>
        <_>9 9 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 2 1 -1</_>
        <_>5 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 13 -1</_>
        <_>1 11 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 17 9 3 -1</_>
        <_>12 17 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 6 4 -1</_>
        <_>3 20 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 1 18 -1</_>
        <_>18 8 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 18 15 -1</_>
        <_>9 4 6 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 8 -1</_>
        <_>23 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 1 -1</_>
        <_>23 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 2 -1</_>
        <_>2 1 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 2 -1</_>
        <_>0 1 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 1 3 -1</_>
        <_>1 20 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 10 22 -1</_>
        <_>3 1 5 11 2</_>
        <_>8 12 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 5 2 -1</_>
        <_>1 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 3 21 -1</_>
        <_>11 8 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 6 2 -1</_>
        <_>3 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 13 6 4 -1</_>
        <_>9 13 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 2 10 -1</_>
        <_>2 13 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 21 12 -1</_>
        <_>2 17 21 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 16 13 4 -1</_>
        <_>7 18 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 2 2 -1</_>
        <_>9 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 13 6 11 -1</_>
        <_>19 13 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 21 6 2 -1</_>
        <_>12 22 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 2 3 -1</_>
        <_>23 20 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 3 1 -1</_>
        <_>11 16 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 16 2 -1</_>
        <_>1 10 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 1 4 -1</_>
        <_>0 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 1 6 -1</_>
        <_>6 16 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 1 14 -1</_>
        <_>0 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 2 5 -1</_>
        <_>5 4 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 2 8 -1</_>
        <_>20 14 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 4 14 -1</_>
        <_>11 1 2 7 2</_>
        <_>13 8 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 1 2 -1</_>
        <_>13 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 1 2 -1</_>
        <_>18 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 24 10 -1</_>
        <_>0 14 12 5 2</_>
        <_>12 19 12 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 3 6 -1</_>
        <_>5 6 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 11 16 -1</_>
        <_>5 15 11 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 13 9 -1</_>
        <_>4 11 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 18 2 -1</_>
        <_>5 8 9 1 2</_>
        <_>14 9 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 2 2 -1</_>
        <_>15 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 12 2 -1</_>
        <_>11 11 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 4 8 -1</_>
        <_>13 9 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 6 10 -1</_>
        <_>0 4 3 5 2</_>
        <_>3 9 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 20 1 -1</_>
        <_>14 12 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 10 16 -1</_>
        <_>8 8 5 8 2</_>
        <_>13 16 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 4 2 -1</_>
        <_>18 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 13 10 -1</_>
        <_>8 12 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 3 7 -1</_>
        <_>12 2 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 10 6 -1</_>
        <_>7 14 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 16 12 -1</_>
        <_>6 6 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 1 8 -1</_>
        <_>10 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 3 6 -1</_>
        <_>11 17 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 3 2 -1</_>
        <_>10 19 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 10 8 -1</_>
        <_>12 0 5 4 2</_>
        <_>17 4 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 2 -1</_>
        <_>1 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 4 5 -1</_>
        <_>3 2 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 4 -1</_>
        <_>22 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 12 8 -1</_>
        <_>5 0 6 4 2</_>
        <_>11 4 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 4 12 -1</_>
        <_>0 16 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 3 -1</_>
        <_>0 1 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 14 2 -1</_>
        <_>16 8 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 12 -1</_>
        <_>0 5 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 21 14 3 -1</_>
        <_>6 22 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 1 3 -1</_>
        <_>9 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 2 13 -1</_>
        <_>11 4 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 22 4 -1</_>
        <_>2 14 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 10 16 -1</_>
        <_>7 14 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 3 3 -1</_>
        <_>13 14 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 24 8 -1</_>
        <_>12 16 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 21 -1</_>
        <_>0 9 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 18 8 -1</_>
        <_>2 20 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 2 4 -1</_>
        <_>1 10 1 4 2</_>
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
        <_>1 23 3 1 -1</_>
        <_>2 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 20 1 -1</_>
        <_>11 23 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 1 3 -1</_>
        <_>10 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 5 24 -1</_>
        <_>18 12 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 5 -1</_>
        <_>23 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 1 10 -1</_>
        <_>23 19 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 2 15 -1</_>
        <_>9 8 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 10 10 -1</_>
        <_>0 3 5 5 2</_>
        <_>5 8 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 3 4 -1</_>
        <_>21 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 18 6 1 -1</_>
        <_>16 18 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 18 2 3 -1</_>
        <_>22 19 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 18 6 5 -1</_>
        <_>21 18 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 16 12 4 -1</_>
        <_>11 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 2 1 -1</_>
        <_>17 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 18 1 -1</_>
        <_>13 23 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 19 4 -1</_>
        <_>2 22 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 11 2 -1</_>
        <_>7 18 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 1 6 -1</_>
        <_>15 17 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 13 2 -1</_>
        <_>8 16 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 6 1 -1</_>
        <_>3 20 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 3 6 -1</_>
        <_>10 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 2 -1</_>
        <_>9 13 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 17 10 -1</_>
        <_>0 12 17 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 4 7 -1</_>
        <_>2 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 9 4 -1</_>
        <_>8 11 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 12 7 -1</_>
        <_>8 3 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 4 21 -1</_>
        <_>21 2 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 2 12 -1</_>
        <_>21 9 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 2 1 -1</_>
        <_>3 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 4 10 -1</_>
        <_>11 8 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 7 -1</_>
        <_>8 0 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 3 -1</_>
        <_>23 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 16 11 -1</_>
        <_>8 10 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 2 2 -1</_>
        <_>1 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 18 12 -1</_>
        <_>9 7 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 15 16 -1</_>
        <_>8 0 5 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 6 18 -1</_>
        <_>8 10 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 9 10 -1</_>
        <_>7 17 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 13 12 -1</_>
        <_>8 8 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 10 8 -1</_>
        <_>7 4 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 2 9 -1</_>
        <_>3 13 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 20 16 -1</_>
        <_>3 0 10 8 2</_>
        <_>13 8 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 4 8 -1</_>
        <_>3 11 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 2 12 -1</_>
        <_>3 10 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 14 -1</_>
        <_>22 15 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 23 12 1 -1</_>
        <_>13 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 3 2 -1</_>
        <_>9 10 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 10 9 -1</_>
        <_>19 5 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 22 2 1 -1</_>
        <_>23 22 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 9 -1</_>
        <_>23 10 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 4 14 -1</_>
        <_>22 9 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 12 -1</_>
        <_>22 10 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 10 21 -1</_>
        <_>19 2 5 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 14 3 2 -1</_>
        <_>19 15 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 9 3 -1</_>
        <_>7 22 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 22 3 2 -1</_>
        <_>11 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 6 3 -1</_>
        <_>15 17 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 22 -1</_>
        <_>0 13 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 22 2 -1</_>
        <_>1 12 11 1 2</_>
        <_>12 13 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 1 21 -1</_>
        <_>12 8 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 20 11 -1</_>
        <_>11 4 10 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 20 10 -1</_>
        <_>2 17 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 3 1 -1</_>
        <_>9 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 17 8 -1</_>
        <_>3 12 17 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 8 2 -1</_>
        <_>8 12 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 3 2 -1</_>
        <_>3 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 12 1 -1</_>
        <_>10 20 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 23 12 1 -1</_>
        <_>10 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 2 2 -1</_>
        <_>22 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 10 2 -1</_>
        <_>3 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 10 8 -1</_>
        <_>17 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 24 2 -1</_>
        <_>8 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 6 12 -1</_>
        <_>12 4 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 2 7 -1</_>
        <_>13 12 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 16 2 -1</_>
        <_>1 4 8 1 2</_>
        <_>9 5 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 8 4 -1</_>
        <_>11 5 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 10 -1</_>
        <_>1 5 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 5 2 18 -1</_>
        <_>22 5 1 9 2</_>
        <_>23 14 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 21 2 2 -1</_>
        <_>22 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 14 7 -1</_>
        <_>8 10 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 15 9 -1</_>
        <_>2 14 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 20 -1</_>
        <_>22 10 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 6 1 -1</_>
        <_>19 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 3 14 -1</_>
        <_>22 8 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 9 2 -1</_>
        <_>13 14 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 9 6 -1</_>
        <_>9 12 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 6 4 -1</_>
        <_>11 16 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 18 13 -1</_>
        <_>9 5 6 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 8 1 -1</_>
        <_>5 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 18 -1</_>
        <_>23 11 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 4 18 -1</_>
        <_>12 9 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 15 4 -1</_>
        <_>6 18 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 23 2 1 -1</_>
        <_>19 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 9 4 -1</_>
        <_>7 15 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 1 10 -1</_>
        <_>10 15 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 16 -1</_>
        <_>0 10 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 2 -1</_>
        <_>12 12 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 4 12 -1</_>
        <_>2 12 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 1 3 -1</_>
        <_>8 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 9 -1</_>
        <_>2 10 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 2 10 -1</_>
        <_>21 2 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 6 24 -1</_>
        <_>16 12 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 10 14 -1</_>
        <_>12 0 5 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 2 22 -1</_>
        <_>12 1 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 3 20 -1</_>
        <_>3 14 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 12 2 -1</_>
        <_>1 16 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 1 2 -1</_>
        <_>7 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 5 3 -1</_>
        <_>8 2 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 18 8 -1</_>
        <_>3 10 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 12 4 -1</_>
        <_>8 2 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 1 2 -1</_>
        <_>17 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 18 2 -1</_>
        <_>5 0 9 1 2</_>
        <_>14 1 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 1 10 -1</_>
        <_>0 19 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 20 2 -1</_>
        <_>1 0 10 1 2</_>
        <_>11 1 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 2 1 -1</_>
        <_>3 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 3 2 -1</_>
        <_>21 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 1 4 -1</_>
        <_>13 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 7 2 -1</_>
        <_>17 8 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 8 11 -1</_>
        <_>19 13 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 4 10 -1</_>
        <_>10 5 2 5 2</_>
        <_>12 10 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 23 14 1 -1</_>
        <_>16 23 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 6 15 -1</_>
        <_>15 9 3 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 12 15 -1</_>
        <_>15 0 6 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 1 9 -1</_>
        <_>11 18 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 17 -1</_>
        <_>8 4 8 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 10 12 -1</_>
        <_>5 5 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 1 -1</_>
        <_>23 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 22 3 2 -1</_>
        <_>4 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 11 20 -1</_>
        <_>5 14 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 1 20 -1</_>
        <_>2 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 1 16 -1</_>
        <_>2 13 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 24 3 -1</_>
        <_>8 6 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 3 3 -1</_>
        <_>1 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 9 2 -1</_>
        <_>1 21 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 5 -1</_>
        <_>1 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 14 6 -1</_>
        <_>7 11 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 9 4 -1</_>
        <_>7 10 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 2 1 -1</_>
        <_>22 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 6 14 -1</_>
        <_>16 0 3 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 1 -1</_>
        <_>16 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 4 2 -1</_>
        <_>12 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 16 2 -1</_>
        <_>6 11 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 1 2 -1</_>
        <_>8 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 2 -1</_>
        <_>21 0 1 1 2</_>
        <_>22 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 4 -1</_>
        <_>2 0 10 2 2</_>
        <_>12 2 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 2 -1</_>
        <_>0 1 12 1 2</_>
        <_>12 2 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 1 2 -1</_>
        <_>21 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 1 8 -1</_>
        <_>1 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 4 8 -1</_>
        <_>9 8 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 13 9 8 -1</_>
        <_>7 17 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 3 8 -1</_>
        <_>11 12 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 16 2 -1</_>
        <_>3 13 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 13 2 -1</_>
        <_>7 13 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 12 12 -1</_>
        <_>11 0 6 6 2</_>
        <_>17 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 2 2 -1</_>
        <_>17 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 9 2 -1</_>
        <_>2 7 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 4 21 -1</_>
        <_>0 10 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 24 1 -1</_>
        <_>8 22 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 13 1 2 -1</_>
        <_>12 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 13 2 -1</_>
        <_>11 14 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 4 21 -1</_>
        <_>9 3 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 14 2 -1</_>
        <_>15 12 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 18 3 2 -1</_>
        <_>9 18 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 15 3 -1</_>
        <_>3 14 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 8 2 -1</_>
        <_>4 14 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 18 -1</_>
        <_>14 11 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 18 7 -1</_>
        <_>9 15 9 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 3 14 -1</_>
        <_>4 14 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 4 2 -1</_>
        <_>2 14 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 1 3 -1</_>
        <_>16 16 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 2 -1</_>
        <_>1 1 1 1 2</_>
        <_>2 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 2 12 -1</_>
        <_>20 8 1 6 2</_>
        <_>21 14 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 12 12 -1</_>
        <_>10 10 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 3 1 -1</_>
        <_>21 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 6 17 -1</_>
        <_>9 5 3 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 12 2 -1</_>
        <_>11 17 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 20 6 -1</_>
        <_>3 2 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 12 5 -1</_>
        <_>18 10 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 12 6 -1</_>
        <_>12 10 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 16 3 -1</_>
        <_>6 11 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 18 8 -1</_>
        <_>3 20 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 9 2 -1</_>
        <_>8 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 4 4 -1</_>
        <_>2 20 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 10 8 -1</_>
        <_>7 10 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 6 4 -1</_>
        <_>11 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 10 3 -1</_>
        <_>5 21 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 4 8 -1</_>
        <_>10 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 3 14 -1</_>
        <_>2 8 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 3 22 -1</_>
        <_>3 13 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 6 2 -1</_>
        <_>14 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 23 4 1 -1</_>
        <_>22 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 18 6 5 -1</_>
        <_>21 18 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 6 12 -1</_>
        <_>3 11 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 10 -1</_>
        <_>2 9 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 2 2 -1</_>
        <_>1 2 1 1 2</_>
        <_>2 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 2 12 -1</_>
        <_>22 12 1 6 2</_>
        <_>23 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 12 2 -1</_>
        <_>8 18 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 13 3 -1</_>
        <_>9 22 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 9 3 -1</_>
        <_>6 15 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 9 4 -1</_>
        <_>14 22 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 5 12 -1</_>
        <_>18 13 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 1 14 -1</_>
        <_>23 14 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 3 13 -1</_>
        <_>21 5 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 2 14 -1</_>
        <_>1 10 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 14 -1</_>
        <_>0 8 1 7 2</_>
        <_>1 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 20 8 4 -1</_>
        <_>7 22 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 12 2 -1</_>
        <_>0 13 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 13 9 -1</_>
        <_>8 18 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 24 3 -1</_>
        <_>0 14 24 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 3 1 -1</_>
        <_>2 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 21 -1</_>
        <_>14 9 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 17 15 -1</_>
        <_>3 8 17 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 6 10 -1</_>
        <_>8 3 3 5 2</_>
        <_>11 8 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 6 15 -1</_>
        <_>9 8 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 10 4 10 -1</_>
        <_>19 10 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 22 2 -1</_>
        <_>12 22 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 14 -1</_>
        <_>22 10 1 7 2</_>
        <_>23 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 2 -1</_>
        <_>2 0 11 1 2</_>
        <_>13 1 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 2 2 -1</_>
        <_>1 0 1 1 2</_>
        <_>2 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 10 2 -1</_>
        <_>3 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 18 14 -1</_>
        <_>1 1 9 7 2</_>
        <_>10 8 9 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 16 16 -1</_>
        <_>7 1 8 8 2</_>
        <_>15 9 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 4 16 -1</_>
        <_>10 10 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 9 4 -1</_>
        <_>12 13 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 4 2 -1</_>
        <_>4 15 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 3 8 -1</_>
        <_>18 15 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 1 -1</_>
        <_>22 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 3 14 -1</_>
        <_>9 8 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 17 2 6 -1</_>
        <_>23 17 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 2 2 -1</_>
        <_>12 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 6 -1</_>
        <_>8 0 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 9 2 -1</_>
        <_>9 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 3 1 -1</_>
        <_>4 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 21 6 -1</_>
        <_>9 4 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 8 2 -1</_>
        <_>4 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 22 7 2 -1</_>
        <_>2 23 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 5 -1</_>
        <_>23 10 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 1 -1</_>
        <_>22 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 2 12 -1</_>
        <_>1 12 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 10 2 -1</_>
        <_>4 10 5 1 2</_>
        <_>9 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 19 3 2 -1</_>
        <_>13 19 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 20 3 -1</_>
        <_>2 22 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 18 1 -1</_>
        <_>9 20 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 3 -1</_>
        <_>22 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 18 1 -1</_>
        <_>14 2 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 3 -1</_>
        <_>14 0 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 22 10 -1</_>
        <_>2 9 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 2 2 -1</_>
        <_>5 1 1 1 2</_>
        <_>6 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 16 4 -1</_>
        <_>6 10 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 1 3 -1</_>
        <_>9 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 16 2 -1</_>
        <_>7 7 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 20 -1</_>
        <_>1 10 22 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 1 6 -1</_>
        <_>14 14 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 10 2 -1</_>
        <_>12 15 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 2 16 -1</_>
        <_>6 2 1 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 2 7 -1</_>
        <_>6 10 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 8 15 -1</_>
        <_>8 6 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 24 8 -1</_>
        <_>0 12 24 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 3 6 -1</_>
        <_>0 12 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 4 14 -1</_>
        <_>3 2 2 7 2</_>
        <_>5 9 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 6 1 -1</_>
        <_>16 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 22 18 2 -1</_>
        <_>14 22 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 3 2 -1</_>
        <_>11 18 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 2 10 -1</_>
        <_>13 16 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 12 4 -1</_>
        <_>11 13 6 2 2</_>
        <_>17 15 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 6 11 -1</_>
        <_>14 9 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 2 -1</_>
        <_>15 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 4 2 -1</_>
        <_>18 14 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 10 6 -1</_>
        <_>13 0 5 3 2</_>
        <_>18 3 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 10 3 -1</_>
        <_>17 17 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 2 3 -1</_>
        <_>2 14 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 1 8 -1</_>
        <_>23 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 14 12 -1</_>
        <_>7 8 7 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 2 4 -1</_>
        <_>10 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 2 1 -1</_>
        <_>3 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 1 3 -1</_>
        <_>12 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 9 3 -1</_>
        <_>11 13 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 19 3 -1</_>
        <_>5 22 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 13 3 -1</_>
        <_>1 19 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 20 8 -1</_>
        <_>1 20 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 7 10 -1</_>
        <_>10 9 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 3 5 -1</_>
        <_>22 10 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 14 -1</_>
        <_>1 7 22 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 21 5 -1</_>
        <_>8 2 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 4 14 -1</_>
        <_>10 9 2 7 2</_>
        <_>12 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 1 10 -1</_>
        <_>11 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 10 8 -1</_>
        <_>7 16 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 6 14 -1</_>
        <_>8 9 3 7 2</_>
        <_>11 16 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 4 -1</_>
        <_>1 1 1 2 2</_>
        <_>2 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 1 2 -1</_>
        <_>10 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 13 11 2 -1</_>
        <_>7 14 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 12 4 -1</_>
        <_>9 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 2 11 -1</_>
        <_>9 10 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 23 12 1 -1</_>
        <_>14 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 23 6 1 -1</_>
        <_>19 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 8 13 -1</_>
        <_>15 4 4 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 7 12 -1</_>
        <_>0 13 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 8 8 -1</_>
        <_>9 11 4 4 2</_>
        <_>13 15 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 12 8 -1</_>
        <_>6 5 6 4 2</_>
        <_>12 9 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 14 12 -1</_>
        <_>5 0 7 6 2</_>
        <_>12 6 7 6 2</_>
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
        <_>11 11 2 3 -1</_>
        <_>11 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 1 2 -1</_>
        <_>16 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 2 13 -1</_>
        <_>8 11 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 11 -1</_>
        <_>23 8 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 12 -1</_>
        <_>23 11 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 3 2 -1</_>
        <_>12 18 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 3 12 -1</_>
        <_>19 13 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 2 2 -1</_>
        <_>23 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 3 15 -1</_>
        <_>4 9 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 10 2 -1</_>
        <_>12 13 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 21 6 1 -1</_>
        <_>13 21 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 4 -1</_>
        <_>0 2 1 2 2</_>
        <_>1 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 19 -1</_>
        <_>1 1 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 12 16 -1</_>
        <_>6 0 6 8 2</_>
        <_>12 8 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 4 2 -1</_>
        <_>20 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 10 3 -1</_>
        <_>19 20 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 20 5 -1</_>
        <_>10 17 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 18 3 3 -1</_>
        <_>21 19 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 10 15 -1</_>
        <_>7 4 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 6 -1</_>
        <_>1 12 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 13 -1</_>
        <_>23 10 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 6 4 -1</_>
        <_>9 21 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 14 2 10 -1</_>
        <_>22 19 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 14 10 -1</_>
        <_>5 19 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 2 1 -1</_>
        <_>19 0 1 1 2</_>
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
        <_>0 0 1 4 -1</_>
        <_>0 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 4 3 -1</_>
        <_>4 2 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 4 15 -1</_>
        <_>10 10 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 22 8 -1</_>
        <_>0 11 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 14 15 -1</_>
        <_>5 5 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 3 6 -1</_>
        <_>9 3 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 18 1 -1</_>
        <_>13 0 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 3 1 -1</_>
        <_>1 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 10 13 -1</_>
        <_>19 3 5 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 2 4 -1</_>
        <_>9 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 2 20 -1</_>
        <_>8 11 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 8 2 -1</_>
        <_>15 11 4 1 2</_>
        <_>19 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 22 2 -1</_>
        <_>0 3 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 1 2 -1</_>
        <_>22 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 18 4 -1</_>
        <_>5 2 9 2 2</_>
        <_>14 4 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 3 18 -1</_>
        <_>13 12 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 4 11 -1</_>
        <_>22 4 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 7 2 12 -1</_>
        <_>22 7 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 22 2 -1</_>
        <_>0 6 11 1 2</_>
        <_>11 7 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 14 8 10 -1</_>
        <_>20 14 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 10 8 -1</_>
        <_>11 1 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 4 4 -1</_>
        <_>10 11 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 5 2 -1</_>
        <_>12 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 18 2 -1</_>
        <_>10 3 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 2 2 -1</_>
        <_>13 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 2 6 -1</_>
        <_>17 12 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 12 1 -1</_>
        <_>12 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 12 1 8 -1</_>
        <_>15 16 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 15 2 -1</_>
        <_>9 19 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 12 3 -1</_>
        <_>12 8 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 2 9 -1</_>
        <_>6 9 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 2 14 -1</_>
        <_>6 3 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 7 3 -1</_>
        <_>14 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 4 14 -1</_>
        <_>14 0 2 7 2</_>
        <_>16 7 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 11 4 -1</_>
        <_>6 8 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 2 -1</_>
        <_>0 0 12 1 2</_>
        <_>12 1 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 2 8 -1</_>
        <_>16 14 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 9 4 11 -1</_>
        <_>9 9 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 12 6 -1</_>
        <_>10 16 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 2 12 -1</_>
        <_>15 6 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 10 -1</_>
        <_>0 6 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 6 1 10 -1</_>
        <_>23 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 1 12 -1</_>
        <_>11 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 4 14 -1</_>
        <_>11 10 2 7 2</_>
        <_>13 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 6 14 -1</_>
        <_>9 9 3 7 2</_>
        <_>12 16 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 18 15 -1</_>
        <_>2 5 18 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 4 10 -1</_>
        <_>1 19 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 23 3 -1</_>
        <_>0 22 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 14 3 -1</_>
        <_>9 19 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 20 4 -1</_>
        <_>2 14 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 22 10 -1</_>
        <_>13 14 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 6 8 -1</_>
        <_>8 15 3 4 2</_>
        <_>11 19 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 23 3 1 -1</_>
        <_>7 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 3 2 -1</_>
        <_>11 15 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 10 20 -1</_>
        <_>7 14 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 19 -1</_>
        <_>1 2 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 6 22 -1</_>
        <_>0 13 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 23 2 1 -1</_>
        <_>23 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 3 24 -1</_>
        <_>19 12 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 2 -1</_>
        <_>0 1 1 1 2</_>
        <_>1 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 2 -1</_>
        <_>4 1 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 1 6 -1</_>
        <_>0 20 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 3 6 -1</_>
        <_>5 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 12 7 -1</_>
        <_>10 11 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 3 4 -1</_>
        <_>2 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 14 13 -1</_>
        <_>9 0 7 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 22 2 -1</_>
        <_>0 1 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 2 -1</_>
        <_>23 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 14 -1</_>
        <_>1 10 1 7 2</_>
        <_>2 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 1 12 -1</_>
        <_>12 17 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 2 14 -1</_>
        <_>22 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 2 7 -1</_>
        <_>3 9 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 6 2 -1</_>
        <_>15 12 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 16 -1</_>
        <_>1 8 22 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 17 3 -1</_>
        <_>6 13 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 12 5 12 -1</_>
        <_>17 16 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 8 10 -1</_>
        <_>4 13 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 14 2 -1</_>
        <_>9 15 7 1 2</_>
        <_>16 16 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 6 -1</_>
        <_>8 1 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 10 6 -1</_>
        <_>7 16 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 6 5 -1</_>
        <_>11 11 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 2 13 -1</_>
        <_>11 9 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 1 4 -1</_>
        <_>22 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 12 2 -1</_>
        <_>8 6 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 6 -1</_>
        <_>6 8 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 21 -1</_>
        <_>0 9 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 23 3 1 -1</_>
        <_>17 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 2 -1</_>
        <_>12 0 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 2 12 -1</_>
        <_>3 13 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 13 18 -1</_>
        <_>7 10 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 21 1 -1</_>
        <_>7 20 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 20 4 4 -1</_>
        <_>13 20 2 2 2</_>
        <_>15 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 2 3 -1</_>
        <_>0 19 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 12 8 -1</_>
        <_>18 12 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 18 1 -1</_>
        <_>9 23 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 4 -1</_>
        <_>8 5 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 4 -1</_>
        <_>21 0 1 2 2</_>
        <_>22 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 16 2 -1</_>
        <_>8 1 8 1 2</_>
        <_>16 2 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 3 2 -1</_>
        <_>8 14 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 1 2 -1</_>
        <_>22 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 1 18 -1</_>
        <_>23 8 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 18 -1</_>
        <_>0 6 24 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 3 6 -1</_>
        <_>10 15 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 6 2 -1</_>
        <_>13 12 3 1 2</_>
        <_>16 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 9 2 -1</_>
        <_>3 13 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>0 0 12 2 2</_>
        <_>12 2 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 2 2 -1</_>
        <_>1 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 18 4 -1</_>
        <_>5 17 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 24 -1</_>
        <_>23 0 1 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 9 -1</_>
        <_>23 10 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 22 8 2 -1</_>
        <_>19 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 21 2 2 -1</_>
        <_>23 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 10 22 -1</_>
        <_>10 2 5 11 2</_>
        <_>15 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 14 8 -1</_>
        <_>7 12 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 1 2 -1</_>
        <_>1 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 2 1 -1</_>
        <_>8 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 8 18 -1</_>
        <_>9 0 4 9 2</_>
        <_>13 9 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 16 18 -1</_>
        <_>6 1 8 9 2</_>
        <_>14 10 8 9 2</_>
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
        <_>0 2 6 3 -1</_>
        <_>0 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 2 13 -1</_>
        <_>5 8 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 22 11 -1</_>
        <_>12 6 11 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 2 19 -1</_>
        <_>5 5 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 15 6 -1</_>
        <_>13 16 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 4 6 -1</_>
        <_>20 1 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 15 6 -1</_>
        <_>9 18 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 2 12 -1</_>
        <_>3 13 2 4 2</_>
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
        <_>0 7 2 14 -1</_>
        <_>0 7 1 7 2</_>
        <_>1 14 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 2 7 -1</_>
        <_>1 17 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 10 4 -1</_>
        <_>1 19 5 2 2</_>
        <_>6 21 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 14 4 -1</_>
        <_>8 11 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 23 3 -1</_>
        <_>1 1 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 2 4 -1</_>
        <_>11 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 18 4 -1</_>
        <_>3 2 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 9 3 -1</_>
        <_>13 13 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 23 15 1 -1</_>
        <_>14 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 12 3 -1</_>
        <_>0 20 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 17 10 6 -1</_>
        <_>5 17 5 3 2</_>
        <_>10 20 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 20 1 -1</_>
        <_>13 12 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 1 10 -1</_>
        <_>12 15 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 21 6 3 -1</_>
        <_>16 21 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 4 14 -1</_>
        <_>11 10 2 7 2</_>
        <_>13 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 24 12 -1</_>
        <_>12 7 12 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 18 -1</_>
        <_>23 0 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 2 3 -1</_>
        <_>1 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 4 2 -1</_>
        <_>12 11 2 1 2</_>
        <_>14 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 1 8 -1</_>
        <_>22 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 4 24 -1</_>
        <_>18 12 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 3 8 -1</_>
        <_>21 16 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 15 10 9 -1</_>
        <_>19 15 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 10 16 -1</_>
        <_>8 0 5 8 2</_>
        <_>13 8 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 3 2 -1</_>
        <_>12 17 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 23 4 -1</_>
        <_>1 22 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 20 8 -1</_>
        <_>0 10 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 6 6 -1</_>
        <_>9 21 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 1 2 -1</_>
        <_>11 19 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 5 20 -1</_>
        <_>3 12 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 7 2 -1</_>
        <_>4 13 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 12 3 -1</_>
        <_>6 13 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 9 18 -1</_>
        <_>8 14 9 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 4 -1</_>
        <_>0 14 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 4 14 -1</_>
        <_>10 10 2 7 2</_>
        <_>12 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 2 4 -1</_>
        <_>12 18 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 1 10 -1</_>
        <_>0 17 1 5 2</_>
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
        <_>2 1 21 2 -1</_>
        <_>2 2 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 2 24 -1</_>
        <_>10 8 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 3 1 -1</_>
        <_>6 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 10 2 -1</_>
        <_>2 15 5 1 2</_>
        <_>7 16 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 1 16 -1</_>
        <_>6 13 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 10 10 -1</_>
        <_>12 0 5 5 2</_>
        <_>17 5 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 2 -1</_>
        <_>21 2 1 1 2</_>
        <_>22 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 20 5 -1</_>
        <_>10 0 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 14 3 -1</_>
        <_>10 1 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 3 1 -1</_>
        <_>10 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 4 2 -1</_>
        <_>7 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 1 2 -1</_>
        <_>6 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 5 2 -1</_>
        <_>6 2 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 2 10 -1</_>
        <_>21 10 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 19 6 5 -1</_>
        <_>21 19 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 14 4 -1</_>
        <_>6 9 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 4 14 -1</_>
        <_>10 9 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 2 14 -1</_>
        <_>5 9 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 6 1 -1</_>
        <_>6 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 10 12 -1</_>
        <_>15 5 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 20 4 2 -1</_>
        <_>20 21 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 9 2 -1</_>
        <_>9 19 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 14 12 -1</_>
        <_>5 0 7 6 2</_>
        <_>12 6 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 6 2 -1</_>
        <_>18 0 3 1 2</_>
        <_>21 1 3 1 2</_>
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
        <_>22 5 2 12 -1</_>
        <_>22 11 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 4 11 -1</_>
        <_>21 11 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 2 1 -1</_>
        <_>18 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 2 4 -1</_>
        <_>1 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 1 8 -1</_>
        <_>1 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 11 2 -1</_>
        <_>1 12 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 18 1 -1</_>
        <_>9 21 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 4 16 -1</_>
        <_>1 7 2 8 2</_>
        <_>3 15 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 4 10 -1</_>
        <_>0 13 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 3 3 -1</_>
        <_>1 15 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 1 3 -1</_>
        <_>8 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 8 10 -1</_>
        <_>2 0 4 5 2</_>
        <_>6 5 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 8 2 -1</_>
        <_>8 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 16 1 -1</_>
        <_>9 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 6 20 -1</_>
        <_>3 4 3 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 2 4 -1</_>
        <_>6 6 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 10 8 -1</_>
        <_>11 8 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 14 8 -1</_>
        <_>8 2 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 12 2 -1</_>
        <_>6 7 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 22 12 -1</_>
        <_>0 13 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 1 6 -1</_>
        <_>0 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 6 2 -1</_>
        <_>6 17 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 2 2 -1</_>
        <_>3 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 5 6 -1</_>
        <_>8 17 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 19 3 -1</_>
        <_>1 22 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 17 12 1 -1</_>
        <_>5 17 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 20 8 -1</_>
        <_>2 10 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 1 10 -1</_>
        <_>6 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 2 14 -1</_>
        <_>10 8 1 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 1 12 -1</_>
        <_>21 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 6 8 -1</_>
        <_>9 16 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 2 16 -1</_>
        <_>8 6 1 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 20 3 4 -1</_>
        <_>19 20 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 2 22 -1</_>
        <_>11 2 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 2 18 -1</_>
        <_>20 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 7 -1</_>
        <_>2 1 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 2 13 -1</_>
        <_>9 0 1 13 2</_>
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
        <_>1 0 16 18 -1</_>
        <_>1 0 8 9 2</_>
        <_>9 9 8 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 6 6 -1</_>
        <_>3 9 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 9 3 -1</_>
        <_>13 14 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 24 17 -1</_>
        <_>8 6 8 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 7 1 3 -1</_>
        <_>23 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 18 3 -1</_>
        <_>8 19 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 23 3 1 -1</_>
        <_>20 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 2 -1</_>
        <_>22 8 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 14 2 -1</_>
        <_>6 15 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 17 6 1 -1</_>
        <_>11 17 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 1 3 -1</_>
        <_>8 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 22 20 -1</_>
        <_>2 4 11 10 2</_>
        <_>13 14 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 1 3 -1</_>
        <_>0 16 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 8 6 -1</_>
        <_>4 18 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 19 9 2 -1</_>
        <_>14 19 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 22 6 -1</_>
        <_>1 20 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 23 -1</_>
        <_>23 0 1 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 2 -1</_>
        <_>21 0 1 1 2</_>
        <_>22 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 14 4 10 -1</_>
        <_>22 14 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 8 9 -1</_>
        <_>19 3 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 9 4 -1</_>
        <_>8 12 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 2 9 -1</_>
        <_>2 11 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 2 1 -1</_>
        <_>2 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 3 2 -1</_>
        <_>10 15 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 18 20 -1</_>
        <_>2 4 9 10 2</_>
        <_>11 14 9 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 6 18 -1</_>
        <_>10 1 3 9 2</_>
        <_>13 10 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 1 12 -1</_>
        <_>12 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 10 10 -1</_>
        <_>8 13 5 5 2</_>
        <_>13 18 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 6 5 -1</_>
        <_>18 15 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 10 1 -1</_>
        <_>8 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 1 2 -1</_>
        <_>19 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 12 14 -1</_>
        <_>5 10 6 7 2</_>
        <_>11 17 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 4 2 -1</_>
        <_>7 5 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 23 6 1 -1</_>
        <_>20 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 21 10 -1</_>
        <_>1 10 21 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 13 8 -1</_>
        <_>4 10 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 2 14 -1</_>
        <_>20 8 1 7 2</_>
        <_>21 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 4 14 -1</_>
        <_>1 8 2 7 2</_>
        <_>3 15 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 4 -1</_>
        <_>4 0 10 2 2</_>
        <_>14 2 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 1 2 -1</_>
        <_>0 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 4 2 -1</_>
        <_>8 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 18 2 -1</_>
        <_>2 0 9 1 2</_>
        <_>11 1 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 9 10 -1</_>
        <_>8 8 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 2 -1</_>
        <_>15 1 1 1 2</_>
        <_>16 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 6 -1</_>
        <_>12 12 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 3 6 -1</_>
        <_>1 10 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 1 4 -1</_>
        <_>6 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 21 17 -1</_>
        <_>8 3 7 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 12 15 -1</_>
        <_>8 2 4 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 9 20 -1</_>
        <_>7 14 9 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 10 4 -1</_>
        <_>7 14 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 24 16 -1</_>
        <_>0 14 24 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 2 2 -1</_>
        <_>10 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 10 -1</_>
        <_>2 10 1 10 2</_>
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
        <_>8 8 8 4 -1</_>
        <_>8 10 8 2 2</_>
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
        <_>9 23 2 1 -1</_>
        <_>10 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 2 10 -1</_>
        <_>3 11 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 2 15 -1</_>
        <_>6 5 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 18 2 -1</_>
        <_>2 1 9 1 2</_>
        <_>11 2 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 2 2 -1</_>
        <_>23 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 9 2 -1</_>
        <_>13 13 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 8 8 -1</_>
        <_>12 12 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 1 2 -1</_>
        <_>13 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 24 1 -1</_>
        <_>8 11 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 16 9 -1</_>
        <_>5 13 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 9 1 -1</_>
        <_>5 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 2 5 -1</_>
        <_>2 19 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 3 -1</_>
        <_>11 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 15 6 -1</_>
        <_>5 10 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 14 4 -1</_>
        <_>8 7 7 2 2</_>
        <_>15 9 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 14 5 6 -1</_>
        <_>13 16 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 15 3 -1</_>
        <_>9 14 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 17 12 -1</_>
        <_>3 17 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 1 2 -1</_>
        <_>1 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 18 10 -1</_>
        <_>5 1 9 5 2</_>
        <_>14 6 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 4 9 -1</_>
        <_>2 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 4 6 -1</_>
        <_>16 15 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 14 2 -1</_>
        <_>7 14 7 1 2</_>
        <_>14 15 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 17 2 2 -1</_>
        <_>19 17 1 1 2</_>
        <_>20 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 8 -1</_>
        <_>0 11 1 4 2</_>
        <_>1 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 2 2 -1</_>
        <_>19 1 1 1 2</_>
        <_>20 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 1 14 -1</_>
        <_>0 15 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 4 2 -1</_>
        <_>10 6 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 14 2 -1</_>
        <_>6 6 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 2 12 -1</_>
        <_>8 14 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
