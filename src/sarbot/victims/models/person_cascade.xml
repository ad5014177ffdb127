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
    <maxWeakCount>150</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-1.04485202</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.0290513132</internalNodes>
          <leafValues>-0.800298274 0.472417414</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.0671620965</internalNodes>
          <leafValues>0.519827425 -0.406002939</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0897618458</internalNodes>
          <leafValues>-0.883166671 0.162439227</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.42502546</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 3 -0.0147167556</internalNodes>
          <leafValues>0.411960244 -0.57163322</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0696881041</internalNodes>
          <leafValues>0.278088242 -0.578387618</leafValues></_>
        <_>
          <internalNodes>0 -1 5 0.00490354002</internalNodes>
          <leafValues>-0.268663943 0.431604624</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0030388562</internalNodes>
          <leafValues>-0.173579469 0.496283829</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.101664767</internalNodes>
          <leafValues>-0.375002563 0.231963456</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.00230158214</internalNodes>
          <leafValues>0.423837811 -0.173614845</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.153137505</internalNodes>
          <leafValues>0.669021368 -0.10843394</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.0712850243</internalNodes>
          <leafValues>0.11002598 -0.581769943</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.0401388109</internalNodes>
          <leafValues>-0.152550012 0.407603115</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00335992593</internalNodes>
          <leafValues>0.4376342 -0.141774848</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.0308428127</internalNodes>
          <leafValues>-0.166287348 0.352364689</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.00691181282</internalNodes>
          <leafValues>0.480852991 -0.107089341</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.00287248241</internalNodes>
          <leafValues>0.076060988 -0.661852658</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.0182925127</internalNodes>
          <leafValues>-0.137199476 0.326717108</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.000730038504</internalNodes>
          <leafValues>0.17351447 -0.271337777</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.00336349453</internalNodes>
          <leafValues>-0.166789904 0.338384181</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.0424076617</internalNodes>
          <leafValues>-0.783445954 0.0621685274</leafValues></_>
        <_>
          <internalNodes>0 -1 20 0.00323728053</internalNodes>
          <leafValues>-0.142821193 0.306292027</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>45</maxWeakCount>
      <stageThreshold>-1.5421108</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.360854089</internalNodes>
          <leafValues>0.53343606 -0.226360753</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.11306411</internalNodes>
          <leafValues>0.20042944 -0.428902596</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0730194375</internalNodes>
          <leafValues>-0.53230387 0.143331066</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.00889277924</internalNodes>
          <leafValues>-0.337846011 0.165906757</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.154084444</internalNodes>
          <leafValues>0.131134257 -0.462681651</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.00240037078</internalNodes>
          <leafValues>0.32417661 -0.162002921</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.00100775715</internalNodes>
          <leafValues>0.343075007 -0.144553125</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.0178883821</internalNodes>
          <leafValues>0.187924311 -0.238443255</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.343906343</internalNodes>
          <leafValues>-0.693654418 0.0629257187</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.0664507002</internalNodes>
          <leafValues>-0.240400851 0.198732182</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.214753583</internalNodes>
          <leafValues>-0.674812436 0.057458993</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.0489384234</internalNodes>
          <leafValues>-0.785344064 0.0376870111</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.00309467758</internalNodes>
          <leafValues>-0.140542269 0.25623399</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.00253949617</internalNodes>
          <leafValues>0.288471162 -0.135584161</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00181747589</internalNodes>
          <leafValues>0.204875275 -0.170271263</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.00220368477</internalNodes>
          <leafValues>0.261276335 -0.140322044</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.00234216033</internalNodes>
          <leafValues>-0.129717141 0.307348698</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00720664952</internalNodes>
          <leafValues>0.415212333 -0.0779016018</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0</internalNodes>
          <leafValues>0.14514707 -0.230083242</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.00439226162</internalNodes>
          <leafValues>-0.121101215 0.274564892</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.00109829439</internalNodes>
          <leafValues>0.0449240506 -0.64593327</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0997259021</internalNodes>
          <leafValues>-0.318863958 0.0999495238</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00461778324</internalNodes>
          <leafValues>0.304291248 -0.100966528</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.00374751468</internalNodes>
          <leafValues>-0.101166688 0.262727708</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.00836310349</internalNodes>
          <leafValues>0.347468555 -0.074989751</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.00674839364</internalNodes>
          <leafValues>-0.096243903 0.254415959</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0105591677</internalNodes>
          <leafValues>-0.067980364 0.346371323</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.673319101</internalNodes>
          <leafValues>-0.993214488 0.0271604732</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00234359689</internalNodes>
          <leafValues>-0.463201612 0.0465248562</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0420998149</internalNodes>
          <leafValues>0.0302488338 -0.722615182</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.129468858</internalNodes>
          <leafValues>0.0227687377 -0.848944783</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.00071383419</internalNodes>
          <leafValues>-0.0896197036 0.23483409</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0606749468</internalNodes>
          <leafValues>-0.12973088 0.175624803</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00675891805</internalNodes>
          <leafValues>0.172629923 -0.129446983</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.110044628</internalNodes>
          <leafValues>-0.46628654 0.059901543</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.00265476061</internalNodes>
          <leafValues>0.272388965 -0.0870837644</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.0204505976</internalNodes>
          <leafValues>0.0311691817 -0.693300664</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0481855348</internalNodes>
          <leafValues>-0.568528175 0.0323538668</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.00207356643</internalNodes>
          <leafValues>-0.116367921 0.197270542</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.0715415031</internalNodes>
          <leafValues>0.83107233 -0.0269761998</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.00129586691</internalNodes>
          <leafValues>0.210124001 -0.096585691</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.0474789292</internalNodes>
          <leafValues>-0.670569062 0.0315812044</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.00139479293</internalNodes>
          <leafValues>-0.0705205649 0.307656646</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.020360902</internalNodes>
          <leafValues>0.198435575 -0.115856282</leafValues></_>
        <_>
          <internalNodes>0 -1 65 0.0240174383</internalNodes>
          <leafValues>-0.0641111359 0.316188067</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.43568635</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 66 0.0081548281</internalNodes>
          <leafValues>-0.398625433 0.230726779</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.0909397751</internalNodes>
          <leafValues>-0.309747696 0.210790619</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.207799658</internalNodes>
          <leafValues>0.539820015 -0.094413586</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.00354841468</internalNodes>
          <leafValues>0.340033054 -0.135092244</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00408861134</internalNodes>
          <leafValues>-0.131461039 0.305810094</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.11025928</internalNodes>
          <leafValues>-0.289456308 0.169558913</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.00640129391</internalNodes>
          <leafValues>0.316820681 -0.117367901</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00129557238</internalNodes>
          <leafValues>0.294227481 -0.123858802</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00077147095</internalNodes>
          <leafValues>0.119181052 -0.295026541</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.155145079</internalNodes>
          <leafValues>-0.73864764 0.0511345677</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.416467816</internalNodes>
          <leafValues>-0.826129854 0.0330112576</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.00631733099</internalNodes>
          <leafValues>0.129346102 -0.296814322</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.000976781826</internalNodes>
          <leafValues>0.240416333 -0.138476476</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.00564017054</internalNodes>
          <leafValues>0.243519008 -0.133253276</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.0784125626</internalNodes>
          <leafValues>-0.680512547 0.0521621034</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.00119086914</internalNodes>
          <leafValues>-0.144959077 0.197532296</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00749593554</internalNodes>
          <leafValues>0.320095778 -0.0868686885</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.214510649</internalNodes>
          <leafValues>0.0665883943 -0.408270061</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0258093495</internalNodes>
          <leafValues>-0.535558939 0.0528325029</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.00231170282</internalNodes>
          <leafValues>-0.106367409 0.245372802</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0539375432</internalNodes>
          <leafValues>-0.362801224 0.068325676</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.060942404</internalNodes>
          <leafValues>0.0408376269 -0.587284207</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.00995016098</internalNodes>
          <leafValues>-0.113815963 0.220464572</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.00217313785</internalNodes>
          <leafValues>-0.107816197 0.2559793</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.0251911096</internalNodes>
          <leafValues>-0.064556621 0.368739516</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.0387462303</internalNodes>
          <leafValues>-0.103702486 0.216429785</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.00683493074</internalNodes>
          <leafValues>0.17251493 -0.135550603</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0827820897</internalNodes>
          <leafValues>-0.713769197 0.0302422103</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.0100539364</internalNodes>
          <leafValues>-0.0342146493 0.726104259</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.00533639127</internalNodes>
          <leafValues>0.0448645689 -0.539340675</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00279531302</internalNodes>
          <leafValues>-0.102890521 0.20322977</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.00320377015</internalNodes>
          <leafValues>-0.111510478 0.188688114</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.0147057902</internalNodes>
          <leafValues>0.235434011 -0.0935912952</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.000973238144</internalNodes>
          <leafValues>-0.0845233425 0.223959953</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.00639413483</internalNodes>
          <leafValues>0.085819833 -0.244190469</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00766529422</internalNodes>
          <leafValues>0.433511823 -0.0508289002</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.0014961171</internalNodes>
          <leafValues>0.208066434 -0.0923373699</leafValues></_>
        <_>
          <internalNodes>0 -1 103 5.56840096e-05</internalNodes>
          <leafValues>0.0881623477 -0.2666125</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0130821029</internalNodes>
          <leafValues>0.226166919 -0.0820495114</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.007443849</internalNodes>
          <leafValues>-0.0530545227 0.365701884</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.00223237462</internalNodes>
          <leafValues>-0.0907878056 0.203326434</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.0747128427</internalNodes>
          <leafValues>0.0291364621 -0.669902742</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00378283602</internalNodes>
          <leafValues>-0.0921106786 0.207651466</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.00608322769</internalNodes>
          <leafValues>-0.256155074 0.0721252263</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.000793404179</internalNodes>
          <leafValues>0.201602951 -0.0864901394</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.00169309508</internalNodes>
          <leafValues>0.203303471 -0.0978421569</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.00042184515</internalNodes>
          <leafValues>0.0788853988 -0.24274826</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.0024833628</internalNodes>
          <leafValues>0.212696493 -0.0928595588</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.00823820382</internalNodes>
          <leafValues>-0.569193482 0.0327208936</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00039742532</internalNodes>
          <leafValues>0.0341076739 -0.457028568</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.00751076266</internalNodes>
          <leafValues>-0.0805119574 0.217674881</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.00618647132</internalNodes>
          <leafValues>0.0477509238 -0.355856806</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.0461272076</internalNodes>
          <leafValues>-0.0926912427 0.220167473</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0404555723</internalNodes>
          <leafValues>0.0555670373 -0.413128912</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.0245236121</internalNodes>
          <leafValues>-0.0600200407 0.280390322</leafValues></_>
        <_>
          <internalNodes>0 -1 120 3.21842235e-05</internalNodes>
          <leafValues>0.0778896362 -0.221111655</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.110133715</internalNodes>
          <leafValues>0.0215481501 -0.674951613</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.0245071203</internalNodes>
          <leafValues>0.0145969195 -0.834133208</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.00266262423</internalNodes>
          <leafValues>0.227471635 -0.0753562003</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.0023578722</internalNodes>
          <leafValues>-0.0846834257 0.208542272</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -3.32014897e-05</internalNodes>
          <leafValues>-0.194526017 0.0797628835</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.209061742</internalNodes>
          <leafValues>0.309146523 -0.0552408807</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0806365386</internalNodes>
          <leafValues>-0.0779445991 0.227918833</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>68</maxWeakCount>
      <stageThreshold>-1.30136025</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 127 -0.0102141676</internalNodes>
          <leafValues>0.326079726 -0.210659057</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0154238129</internalNodes>
          <leafValues>-0.237780973 0.328894883</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.246579081</internalNodes>
          <leafValues>0.442799449 -0.103213616</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.377672017</internalNodes>
          <leafValues>-0.299557865 0.126480624</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.045632191</internalNodes>
          <leafValues>0.0635166764 -0.572279751</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.160068661</internalNodes>
          <leafValues>-0.602149844 0.0478961058</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.0667294264</internalNodes>
          <leafValues>0.371232182 -0.0847800598</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.00153919333</internalNodes>
          <leafValues>-0.115039177 0.279167801</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.0104201501</internalNodes>
          <leafValues>0.298994064 -0.100078285</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.000126968196</internalNodes>
          <leafValues>0.129154295 -0.242980167</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.819436073</internalNodes>
          <leafValues>-0.54794544 0.0481455103</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.0375506431</internalNodes>
          <leafValues>-0.488186538 0.0535471626</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.00132898404</internalNodes>
          <leafValues>0.290776134 -0.102618143</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.187093511</internalNodes>
          <leafValues>0.0781081319 -0.323385507</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.10653206</internalNodes>
          <leafValues>-0.142401502 0.197595254</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.00374450255</internalNodes>
          <leafValues>0.250698507 -0.120894171</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00207550824</internalNodes>
          <leafValues>0.278410882 -0.116090827</leafValues></_>
        <_>
          <internalNodes>0 -1 144 0.0357954875</internalNodes>
          <leafValues>-0.177106261 0.153823406</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00172167819</internalNodes>
          <leafValues>0.0582437627 -0.475557894</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0020117159</internalNodes>
          <leafValues>0.284158558 -0.0888578519</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.0026285334</internalNodes>
          <leafValues>0.307356745 -0.0719460994</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.111014985</internalNodes>
          <leafValues>0.649078071 -0.0306409337</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.10824959</internalNodes>
          <leafValues>-0.478033066 0.0510694981</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.00265848706</internalNodes>
          <leafValues>0.247065097 -0.0918816552</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.00403531222</internalNodes>
          <leafValues>0.233528256 -0.0902635381</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.224026874</internalNodes>
          <leafValues>-0.599264562 0.0352233872</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.00801823661</internalNodes>
          <leafValues>-0.752559483 0.0216859486</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.00244642631</internalNodes>
          <leafValues>-0.0963583365 0.206037924</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00278239511</internalNodes>
          <leafValues>0.233232468 -0.109505437</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.00646383315</internalNodes>
          <leafValues>-0.12208809 0.160895512</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0931786001</internalNodes>
          <leafValues>-0.1458949 0.149389789</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.0327936709</internalNodes>
          <leafValues>0.493819028 -0.0402897038</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.0106349513</internalNodes>
          <leafValues>-0.580088556 0.0401797071</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.00119404809</internalNodes>
          <leafValues>0.236622199 -0.0747928843</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.00471194647</internalNodes>
          <leafValues>0.227537066 -0.0786908641</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.0684631467</internalNodes>
          <leafValues>0.0388073213 -0.474286288</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.00164054218</internalNodes>
          <leafValues>0.178672343 -0.0981198028</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.0015946253</internalNodes>
          <leafValues>-0.0913140252 0.189098597</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00732613076</internalNodes>
          <leafValues>-0.0904287547 0.183453083</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0462588705</internalNodes>
          <leafValues>-0.32074514 0.0661891922</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.355468869</internalNodes>
          <leafValues>0.549252093 -0.0332536027</leafValues></_>
        <_>
          <internalNodes>0 -1 167 -0.0484591052</internalNodes>
          <leafValues>-0.330452621 0.0588122942</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.00568812713</internalNodes>
          <leafValues>0.220807597 -0.0729246214</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.003824085</internalNodes>
          <leafValues>0.0304756816 -0.52931577</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0245274194</internalNodes>
          <leafValues>-0.0805520564 0.224007174</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.026146315</internalNodes>
          <leafValues>0.445445836 -0.0374944136</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.00791638531</internalNodes>
          <leafValues>-0.0443625189 0.326397598</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00190881896</internalNodes>
          <leafValues>-0.22729592 0.0718549788</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.107800163</internalNodes>
          <leafValues>-0.0429984853 0.432967752</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.0477767363</internalNodes>
          <leafValues>0.0271309558 -0.675331593</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.0360247642</internalNodes>
          <leafValues>-0.82911557 0.0168106239</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.0189348552</internalNodes>
          <leafValues>-0.04674799 0.378528833</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -2.51976599e-05</internalNodes>
          <leafValues>0.100566536 -0.166489318</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.0420321748</internalNodes>
          <leafValues>0.0219957065 -0.701245844</leafValues></_>
        <_>
          <internalNodes>0 -1 180 0.000895017874</internalNodes>
          <leafValues>-0.0583780892 0.276410848</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0776851326</internalNodes>
          <leafValues>0.200757012 -0.0793143511</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.00664821826</internalNodes>
          <leafValues>0.187058404 -0.094328545</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.00115948915</internalNodes>
          <leafValues>0.178696707 -0.098617509</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.133393258</internalNodes>
          <leafValues>-0.591701984 0.0284939241</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.00128375506</internalNodes>
          <leafValues>0.155242965 -0.0987255871</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.000444273173</internalNodes>
          <leafValues>0.0712304115 -0.202740029</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.00140092289</internalNodes>
          <leafValues>-0.0933027565 0.174061745</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.000991905341</internalNodes>
          <leafValues>0.225765526 -0.0667897165</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.00125016877</internalNodes>
          <leafValues>-0.0438015237 0.324489355</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.0793953091</internalNodes>
          <leafValues>0.0205574445 -0.721862972</leafValues></_>
        <_>
          <internalNodes>0 -1 190 0.0014540446</internalNodes>
          <leafValues>0.0341998674 -0.370075911</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00301239314</internalNodes>
          <leafValues>0.179545954 -0.0807626992</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.00316854194</internalNodes>
          <leafValues>-0.0867597088 0.231833711</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.32722962</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 193 0.0669965595</internalNodes>
          <leafValues>-0.398206383 0.158871159</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00883370917</internalNodes>
          <leafValues>0.144097552 -0.285405517</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.0029854977</internalNodes>
          <leafValues>-0.120904572 0.299504459</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.159809768</internalNodes>
          <leafValues>-0.496977717 0.0718568489</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0283116959</internalNodes>
          <leafValues>0.0538873747 -0.494376689</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00601954712</internalNodes>
          <leafValues>0.100044325 -0.271974713</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.145568177</internalNodes>
          <leafValues>-0.121313334 0.221290961</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.00178334792</internalNodes>
          <leafValues>0.0637616068 -0.435099095</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0017964422</internalNodes>
          <leafValues>-0.140547991 0.167585984</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.000415061892</internalNodes>
          <leafValues>0.0962185189 -0.231483862</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.00873542763</internalNodes>
          <leafValues>-0.363964677 0.0572475716</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.00655937288</internalNodes>
          <leafValues>0.275967121 -0.0852623433</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.000944572501</internalNodes>
          <leafValues>-0.0961315259 0.241400152</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.0933128148</internalNodes>
          <leafValues>0.277528137 -0.0733826905</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.008250257</internalNodes>
          <leafValues>0.289478779 -0.0645703822</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.0667741597</internalNodes>
          <leafValues>-0.0672285408 0.289874136</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0017673868</internalNodes>
          <leafValues>0.142006755 -0.14420101</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00237260852</internalNodes>
          <leafValues>0.22501798 -0.080614686</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.000653118244</internalNodes>
          <leafValues>0.0785230845 -0.256792635</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00222411333</internalNodes>
          <leafValues>0.228235334 -0.0862805098</leafValues></_>
        <_>
          <internalNodes>0 -1 213 -0.190513521</internalNodes>
          <leafValues>0.261037409 -0.085715428</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.104279101</internalNodes>
          <leafValues>-0.10131529 0.200095475</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.0340552926</internalNodes>
          <leafValues>-0.638252735 0.0309549551</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.00280888891</internalNodes>
          <leafValues>-0.0884751007 0.234306753</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.0189038441</internalNodes>
          <leafValues>-0.0337131433 0.486620456</leafValues></_>
        <_>
          <internalNodes>0 -1 218 0.0412312821</internalNodes>
          <leafValues>0.0309155621 -0.588239372</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.0101065869</internalNodes>
          <leafValues>0.0202679764 -0.629396081</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.00386431348</internalNodes>
          <leafValues>-0.0620295517 0.250845283</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.486158311</internalNodes>
          <leafValues>-1 0.0162822288</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0719498694</internalNodes>
          <leafValues>-0.482992053 0.0251180939</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.12184985</internalNodes>
          <leafValues>0.0149583239 -0.87504971</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00380013324</internalNodes>
          <leafValues>0.203150973 -0.0690664202</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.0204762202</internalNodes>
          <leafValues>-0.776642799 0.0181128141</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.00840189122</internalNodes>
          <leafValues>0.0500754453 -0.247065067</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.00226518442</internalNodes>
          <leafValues>0.242004707 -0.0551170744</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.020029448</internalNodes>
          <leafValues>-0.754442036 0.0176808275</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.011891624</internalNodes>
          <leafValues>-0.0271144994 0.545151651</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.819182694</internalNodes>
          <leafValues>0.630447626 -0.0181756597</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.0314156562</internalNodes>
          <leafValues>-0.0825965628 0.184318677</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.0109498519</internalNodes>
          <leafValues>0.204794735 -0.106501311</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.00288875331</internalNodes>
          <leafValues>0.198380813 -0.0692065433</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.0851621404</internalNodes>
          <leafValues>0.0616167039 -0.241255268</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0646399111</internalNodes>
          <leafValues>-0.029648643 0.558532774</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.00594659243</internalNodes>
          <leafValues>-0.0283512212 0.394608706</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -3.73428338e-05</internalNodes>
          <leafValues>-0.179596439 0.0772096515</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.0100574456</internalNodes>
          <leafValues>-0.0533223823 0.233731791</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.00250211358</internalNodes>
          <leafValues>0.155869558 -0.0771653429</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.00113802508</internalNodes>
          <leafValues>0.111614339 -0.113503687</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0197813436</internalNodes>
          <leafValues>0.202950999 -0.0718476474</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0427550524</internalNodes>
          <leafValues>-0.959400475 0.0139704943</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.000146747858</internalNodes>
          <leafValues>-0.247944772 0.0462117419</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.00542701874</internalNodes>
          <leafValues>-0.0683358535 0.187168032</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.165252894</internalNodes>
          <leafValues>0.0182544719 -0.666346848</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.000358724472</internalNodes>
          <leafValues>-0.100230798 0.119032413</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.00474047754</internalNodes>
          <leafValues>-0.0990873203 0.118163608</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.0321222842</internalNodes>
          <leafValues>0.399478227 -0.0307904333</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0088267941</internalNodes>
          <leafValues>-0.0368536413 0.306701571</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.0303869043</internalNodes>
          <leafValues>-0.0827554017 0.158157721</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.0154899508</internalNodes>
          <leafValues>0.0328826122 -0.447307914</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -8.70721269e-05</internalNodes>
          <leafValues>-0.201027066 0.0608755946</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.000877910818</internalNodes>
          <leafValues>-0.0971390158 0.136299878</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0</internalNodes>
          <leafValues>0.0920100436 -0.131592274</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.00928048044</internalNodes>
          <leafValues>-0.483456284 0.0244744606</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.0138479285</internalNodes>
          <leafValues>0.0397865623 -0.279757887</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.000945193577</internalNodes>
          <leafValues>-0.0783545747 0.17271179</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.00535405381</internalNodes>
          <leafValues>-0.0822647512 0.143603414</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.414172918</internalNodes>
          <leafValues>-0.11266122 0.132609308</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.206574962</internalNodes>
          <leafValues>0.0181666296 -0.642021239</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.080943048</internalNodes>
          <leafValues>-0.0418189093 0.296544015</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00419997703</internalNodes>
          <leafValues>-0.223074004 0.0610071309</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00289695105</internalNodes>
          <leafValues>0.188685298 -0.0603205971</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.27313292</internalNodes>
          <leafValues>0.0153279286 -0.753214717</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.632506013</internalNodes>
          <leafValues>0.676206887 -0.0189581029</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.00216454058</internalNodes>
          <leafValues>0.0373801813 -0.357083708</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.103486747</internalNodes>
          <leafValues>0.657346308 -0.0184217729</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.00342042837</internalNodes>
          <leafValues>0.189089268 -0.0561466068</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.000670500332</internalNodes>
          <leafValues>-0.0764492303 0.157077119</leafValues></_>
        <_>
          <internalNodes>0 -1 251 9.35832213e-05</internalNodes>
          <leafValues>0.0601222664 -0.218988061</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.0213944633</internalNodes>
          <leafValues>-0.0557272695 0.214097768</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.00521551026</internalNodes>
          <leafValues>0.220069021 -0.0543721132</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.000194869761</internalNodes>
          <leafValues>0.0757974684 -0.153568551</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.16572693</internalNodes>
          <leafValues>0.241602823 -0.0516078323</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.0061840578</internalNodes>
          <leafValues>-0.0693506375 0.175485447</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.000651559094</internalNodes>
          <leafValues>0.14721781 -0.076022014</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.000901866355</internalNodes>
          <leafValues>-0.096096918 0.121505685</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -3.16485566e-05</internalNodes>
          <leafValues>-0.167591587 0.0780859664</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0540586635</internalNodes>
          <leafValues>-0.0193201583 0.596468747</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.000825193943</internalNodes>
          <leafValues>-0.280726284 0.0397368781</leafValues></_>
        <_>
          <internalNodes>0 -1 279 0.0259496626</internalNodes>
          <leafValues>-0.0207855627 0.510662496</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0487693176</internalNodes>
          <leafValues>-0.699638367 0.0170765482</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.0203019716</internalNodes>
          <leafValues>-0.0266090613 0.44986704</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.00573616382</internalNodes>
          <leafValues>-0.0492976978 0.227246553</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.0497478507</internalNodes>
          <leafValues>-0.903387785 0.0123348106</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.00593072549</internalNodes>
          <leafValues>0.131258011 -0.09092132</leafValues></_>
        <_>
          <internalNodes>0 -1 285 -0.0333683565</internalNodes>
          <leafValues>-0.76520735 0.0143197393</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.00655809417</internalNodes>
          <leafValues>0.186192736 -0.0545813628</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0372288302</internalNodes>
          <leafValues>-0.742698073 0.0136996321</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.0264841262</internalNodes>
          <leafValues>0.271511436 -0.0382125527</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.0375835821</internalNodes>
          <leafValues>-0.0222162213 0.41893214</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>120</maxWeakCount>
      <stageThreshold>-1.25169432</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 290 -0.0143142492</internalNodes>
          <leafValues>0.162163824 -0.348447889</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.0163908154</internalNodes>
          <leafValues>0.136413768 -0.351087272</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.010418511</internalNodes>
          <leafValues>-0.0955365002 0.266397566</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.0402252525</internalNodes>
          <leafValues>-0.147017539 0.175942704</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.0839961767</internalNodes>
          <leafValues>-0.496004194 0.0423168354</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.446378291</internalNodes>
          <leafValues>0.35252279 -0.0609922148</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.170437008</internalNodes>
          <leafValues>-0.221723795 0.106014751</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0739271939</internalNodes>
          <leafValues>0.0583167784 -0.350265682</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.00186904229</internalNodes>
          <leafValues>0.196706787 -0.109994411</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.000397472235</internalNodes>
          <leafValues>-0.138734072 0.142668173</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.00436998345</internalNodes>
          <leafValues>-0.0997607037 0.192657471</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.00942192413</internalNodes>
          <leafValues>-0.0278586093 0.635086656</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.0373234451</internalNodes>
          <leafValues>0.0451134741 -0.445558131</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.000153337431</internalNodes>
          <leafValues>-0.0261600502 0.712598383</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.003071093</internalNodes>
          <leafValues>0.217120126 -0.0743163526</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.321956664</internalNodes>
          <leafValues>-0.291887075 0.0598966852</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.00491675176</internalNodes>
          <leafValues>-0.104545958 0.184050202</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.00321683288</internalNodes>
          <leafValues>0.195299134 -0.0935875401</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.0869775265</internalNodes>
          <leafValues>0.759887695 -0.0205938593</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.00147781416</internalNodes>
          <leafValues>0.139809027 -0.124330483</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.00937910564</internalNodes>
          <leafValues>-0.0589919947 0.26466471</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.00321146776</internalNodes>
          <leafValues>-0.0894463137 0.166064143</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.0024867875</internalNodes>
          <leafValues>-0.138068706 0.117331438</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.0414762869</internalNodes>
          <leafValues>0.0253578313 -0.727116406</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.0308847781</internalNodes>
          <leafValues>0.179781184 -0.0850675553</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.189329863</internalNodes>
          <leafValues>0.022219222 -0.714716136</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.00193463196</internalNodes>
          <leafValues>-0.0986754969 0.148873985</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.020438727</internalNodes>
          <leafValues>-0.480345219 0.0283463355</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.0077043632</internalNodes>
          <leafValues>-0.0717089474 0.182295308</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0366849601</internalNodes>
          <leafValues>-0.529389024 0.0257088728</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.276278287</internalNodes>
          <leafValues>-0.355626762 0.0340047553</leafValues></_>
        <_>
          <internalNodes>0 -1 321 -0.120689809</internalNodes>
          <leafValues>-0.836256623 0.0136145446</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.0148552395</internalNodes>
          <leafValues>0.285448611 -0.0456365347</leafValues></_>
        <_>
          <internalNodes>0 -1 322 0.00339008961</internalNodes>
          <leafValues>-0.0819253474 0.166936934</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.0274081901</internalNodes>
          <leafValues>0.0240554251 -0.57280618</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.677753925</internalNodes>
          <leafValues>0.595373571 -0.0255912226</leafValues></_>
        <_>
          <internalNodes>0 -1 325 -0.241139621</internalNodes>
          <leafValues>-0.129852816 0.119826563</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.0722121298</internalNodes>
          <leafValues>0.0605684705 -0.227322593</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0274445675</internalNodes>
          <leafValues>0.0136958556 -0.808363199</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.0037675295</internalNodes>
          <leafValues>-0.271972358 0.0399750359</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.00876620226</internalNodes>
          <leafValues>0.170396984 -0.0682676733</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0434190482</internalNodes>
          <leafValues>-0.844637752 0.0144280307</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.000911047391</internalNodes>
          <leafValues>0.143795997 -0.0803789347</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.00280850474</internalNodes>
          <leafValues>0.178075835 -0.0607994981</leafValues></_>
        <_>
          <internalNodes>0 -1 333 0.0321004875</internalNodes>
          <leafValues>0.0280473437 -0.458093792</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.198650032</internalNodes>
          <leafValues>-0.423673421 0.0229182579</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.00208011689</internalNodes>
          <leafValues>0.205532804 -0.0546855703</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.0474100336</internalNodes>
          <leafValues>0.0324783735 -0.357006997</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.00364638842</internalNodes>
          <leafValues>-0.0535112694 0.230024904</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.147217095</internalNodes>
          <leafValues>-0.751353383 0.0154881384</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.00109784934</internalNodes>
          <leafValues>0.0175222028 -0.510868251</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.00189871748</internalNodes>
          <leafValues>0.182541966 -0.0606088117</leafValues></_>
        <_>
          <internalNodes>0 -1 341 7.87485915e-05</internalNodes>
          <leafValues>0.0600516386 -0.196372911</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00311592594</internalNodes>
          <leafValues>0.162668362 -0.0654647872</leafValues></_>
        <_>
          <internalNodes>0 -1 343 -0.201595917</internalNodes>
          <leafValues>-0.714164853 0.0146908322</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.00401937123</internalNodes>
          <leafValues>0.133949772 -0.0825455114</leafValues></_>
        <_>
          <internalNodes>0 -1 345 0.031741906</internalNodes>
          <leafValues>-0.0590100028 0.187365785</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.0262621418</internalNodes>
          <leafValues>-0.546944678 0.0217452366</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.233030438</internalNodes>
          <leafValues>0.60223043 -0.0202185977</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00471787155</internalNodes>
          <leafValues>0.181627184 -0.0605439395</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.168586433</internalNodes>
          <leafValues>0.20531927 -0.0555645488</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.193439677</internalNodes>
          <leafValues>0.236100778 -0.0504766516</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.0204506107</internalNodes>
          <leafValues>0.228312016 -0.0506713204</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.00456376467</internalNodes>
          <leafValues>0.208231628 -0.0573965535</leafValues></_>
        <_>
          <internalNodes>0 -1 353 3.72970826e-05</internalNodes>
          <leafValues>0.0593240447 -0.171057507</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.00240414031</internalNodes>
          <leafValues>-0.0574125312 0.181406558</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.00170846051</internalNodes>
          <leafValues>-0.074330382 0.15018706</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.0104491115</internalNodes>
          <leafValues>0.0175799876 -0.606840611</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.000217779161</internalNodes>
          <leafValues>0.126500428 -0.0834289491</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0694081858</internalNodes>
          <leafValues>0.328166246 -0.0297740195</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -3.03878514e-05</internalNodes>
          <leafValues>-0.171203181 0.059476722</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.000638506433</internalNodes>
          <leafValues>0.123015359 -0.0784055591</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.00107920147</internalNodes>
          <leafValues>0.0224273354 -0.41476208</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.0025656526</internalNodes>
          <leafValues>0.117820509 -0.08534877</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.061857</internalNodes>
          <leafValues>-0.047041133 0.272836506</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.00772828422</internalNodes>
          <leafValues>-0.0674443692 0.158566907</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.00232317555</internalNodes>
          <leafValues>0.0273140185 -0.383705586</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.00267285574</internalNodes>
          <leafValues>0.172993258 -0.0543862991</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00167965121</internalNodes>
          <leafValues>0.0209447611 -0.485918343</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.00611391198</internalNodes>
          <leafValues>-0.0413666219 0.256536603</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -3.69793343e-05</internalNodes>
          <leafValues>-0.174714327 0.0530855879</leafValues></_>
        <_>
          <internalNodes>0 -1 369 8.85763147e-05</internalNodes>
          <leafValues>0.0507674403 -0.221057564</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.00150747248</internalNodes>
          <leafValues>0.146872655 -0.0743873417</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.04989364</internalNodes>
          <leafValues>0.318815082 -0.0317335166</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.236153483</internalNodes>
          <leafValues>0.023136124 -0.494142681</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0201729052</internalNodes>
          <leafValues>-0.0544768497 0.198601842</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.00495913485</internalNodes>
          <leafValues>0.20429647 -0.0497412421</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0</internalNodes>
          <leafValues>0.0803660527 -0.122806832</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.00195758045</internalNodes>
          <leafValues>-0.0451364778 0.260756075</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.253308535</internalNodes>
          <leafValues>0.215422586 -0.0466663428</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.00654573087</internalNodes>
          <leafValues>0.0612042099 -0.178646848</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.00256331917</internalNodes>
          <leafValues>-0.0431242138 0.248627827</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.00224749581</internalNodes>
          <leafValues>0.15333876 -0.0646207482</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.0290272254</internalNodes>
          <leafValues>-0.792571783 0.0122881513</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.00485013984</internalNodes>
          <leafValues>-0.026159456 0.372835457</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.0075954101</internalNodes>
          <leafValues>0.172437593 -0.0550486445</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.00338946143</internalNodes>
          <leafValues>-0.0336566269 0.266833842</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -2.8694365e-05</internalNodes>
          <leafValues>0.0850879848 -0.118499242</leafValues></_>
        <_>
          <internalNodes>0 -1 385 0.00120626087</internalNodes>
          <leafValues>-0.0864850953 0.112608418</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.00205752067</internalNodes>
          <leafValues>0.0474731848 -0.187673807</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.00732526043</internalNodes>
          <leafValues>-0.551348686 0.0161083546</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.00277618039</internalNodes>
          <leafValues>0.160795063 -0.0549096465</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -6.64086547e-05</internalNodes>
          <leafValues>-0.178919762 0.048240643</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.11593239</internalNodes>
          <leafValues>-0.0303616114 0.312336028</leafValues></_>
        <_>
          <internalNodes>0 -1 390 -0.0100204051</internalNodes>
          <leafValues>-0.246758342 0.0411342904</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.00207462534</internalNodes>
          <leafValues>-0.0736877993 0.120386593</leafValues></_>
        <_>
          <internalNodes>0 -1 392 -0.0969114676</internalNodes>
          <leafValues>-0.0839198083 0.0992768854</leafValues></_>
        <_>
          <internalNodes>0 -1 393 0.00587956747</internalNodes>
          <leafValues>-0.0746802017 0.139476553</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.02048916</internalNodes>
          <leafValues>0.0144853434 -0.634746432</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.00426997244</internalNodes>
          <leafValues>-0.0291568916 0.31002298</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -2.46246818e-05</internalNodes>
          <leafValues>0.073725678 -0.122777328</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.194430053</internalNodes>
          <leafValues>-0.767699599 0.0108163413</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.0421734154</internalNodes>
          <leafValues>-0.926986992 0.00650454313</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.790342808</internalNodes>
          <leafValues>-0.509934247 0.0136157256</leafValues></_>
        <_>
          <internalNodes>0 -1 399 -0.0676421449</internalNodes>
          <leafValues>0.0373074971 -0.212066323</leafValues></_>
        <_>
          <internalNodes>0 -1 400 0.00796214491</internalNodes>
          <leafValues>0.0565041564 -0.14617078</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.226504922</internalNodes>
          <leafValues>0.0278058704 -0.314668566</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -0.0893923044</internalNodes>
          <leafValues>0.471201152 -0.020163456</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.000166367245</internalNodes>
          <leafValues>-0.0121794175 0.609134316</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -8.3137129e-05</internalNodes>
          <leafValues>-0.127363861 0.0629658625</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>126</maxWeakCount>
      <stageThreshold>-1.24579549</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 405 -0.0271938704</internalNodes>
          <leafValues>0.157965139 -0.275956661</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.0400937013</internalNodes>
          <leafValues>0.137916058 -0.278553814</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.0473024622</internalNodes>
          <leafValues>-0.110521637 0.210205019</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.00173498993</internalNodes>
          <leafValues>0.0502558649 -0.444542855</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.00568979559</internalNodes>
          <leafValues>-0.127903715 0.202020302</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.00786267221</internalNodes>
          <leafValues>0.0509035736 -0.42261976</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.0319142975</internalNodes>
          <leafValues>-0.0622319318 0.303845316</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.00797402672</internalNodes>
          <leafValues>-0.355357438 0.0561122373</leafValues></_>
        <_>
          <internalNodes>0 -1 412 5.56692612e-05</internalNodes>
          <leafValues>-0.0283971373 0.738629341</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.0414902493</internalNodes>
          <leafValues>-0.0821307674 0.219507769</leafValues></_>
        <_>
          <internalNodes>0 -1 414 -0.000687502092</internalNodes>
          <leafValues>0.0883768201 -0.195818305</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.00120910071</internalNodes>
          <leafValues>0.162682235 -0.109710582</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.034936782</internalNodes>
          <leafValues>-0.454132736 0.0369623937</leafValues></_>
        <_>
          <internalNodes>0 -1 417 -0.00320595177</internalNodes>
          <leafValues>0.0512180403 -0.321080059</leafValues></_>
        <_>
          <internalNodes>0 -1 418 -0.0216887407</internalNodes>
          <leafValues>0.0673733577 -0.231429458</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.0451005623</internalNodes>
          <leafValues>-0.0671081692 0.25935781</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0045231767</internalNodes>
          <leafValues>-0.09809836 0.175501347</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.147778153</internalNodes>
          <leafValues>-0.124444142 0.14534612</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.0250712857</internalNodes>
          <leafValues>-0.0361995958 0.432669103</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.230355099</internalNodes>
          <leafValues>-0.473473638 0.0318944044</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00510159973</internalNodes>
          <leafValues>0.243061781 -0.056160979</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00154027389</internalNodes>
          <leafValues>-0.110994369 0.166001305</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.00902575441</internalNodes>
          <leafValues>-0.0748891234 0.179486081</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.00135867088</internalNodes>
          <leafValues>0.167518273 -0.102457196</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00278150337</internalNodes>
          <leafValues>-0.0979429781 0.204677343</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.00250296528</internalNodes>
          <leafValues>0.0222982988 -0.65235287</leafValues></_>
        <_>
          <internalNodes>0 -1 430 0.0852829665</internalNodes>
          <leafValues>0.0220164526 -0.562027574</leafValues></_>
        <_>
          <internalNodes>0 -1 431 -0.00431834441</internalNodes>
          <leafValues>0.170746058 -0.075985916</leafValues></_>
        <_>
          <internalNodes>0 -1 432 -0.0294935629</internalNodes>
          <leafValues>-0.0868078694 0.156528056</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.00112159504</internalNodes>
          <leafValues>0.0267487466 -0.492462188</leafValues></_>
        <_>
          <internalNodes>0 -1 434 -0.0451042727</internalNodes>
          <leafValues>0.486997008 -0.0288756359</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0015290376</internalNodes>
          <leafValues>0.151994541 -0.087717846</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.0289643966</internalNodes>
          <leafValues>-0.685135007 0.0187987629</leafValues></_>
        <_>
          <internalNodes>0 -1 436 -0.00042002066</internalNodes>
          <leafValues>-0.181710184 0.0642860681</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.00252108229</internalNodes>
          <leafValues>0.180765525 -0.0754067749</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.00386035629</internalNodes>
          <leafValues>-0.0917862803 0.13440831</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.00207431987</internalNodes>
          <leafValues>-0.360937566 0.0331674144</leafValues></_>
        <_>
          <internalNodes>0 -1 440 0.00457870774</internalNodes>
          <leafValues>-0.069552362 0.167675123</leafValues></_>
        <_>
          <internalNodes>0 -1 441 0.439932525</internalNodes>
          <leafValues>0.0166108757 -0.791428626</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.0375171825</internalNodes>
          <leafValues>0.0131421741 -0.668459356</leafValues></_>
        <_>
          <internalNodes>0 -1 443 0.00596293388</internalNodes>
          <leafValues>-0.0789504647 0.158912569</leafValues></_>
        <_>
          <internalNodes>0 -1 444 -0.0705079138</internalNodes>
          <leafValues>-0.562157989 0.022914065</leafValues></_>
        <_>
          <internalNodes>0 -1 445 0.05648572</internalNodes>
          <leafValues>0.0191958211 -0.534872532</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.00530079752</internalNodes>
          <leafValues>-0.0840059072 0.15241912</leafValues></_>
        <_>
          <internalNodes>0 -1 447 -0.119250387</internalNodes>
          <leafValues>0.331892729 -0.0398739688</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0185508095</internalNodes>
          <leafValues>0.0462415814 -0.305864751</leafValues></_>
        <_>
          <internalNodes>0 -1 449 0.000984000624</internalNodes>
          <leafValues>-0.0760205165 0.168966308</leafValues></_>
        <_>
          <internalNodes>0 -1 450 0.017336281</internalNodes>
          <leafValues>0.0270802584 -0.462608397</leafValues></_>
        <_>
          <internalNodes>0 -1 451 0.00224666297</internalNodes>
          <leafValues>-0.0770104229 0.139685348</leafValues></_>
        <_>
          <internalNodes>0 -1 452 -3.36821031e-05</internalNodes>
          <leafValues>-0.199229449 0.063063547</leafValues></_>
        <_>
          <internalNodes>0 -1 452 3.05007416e-05</internalNodes>
          <leafValues>0.0663527772 -0.19625017</leafValues></_>
        <_>
          <internalNodes>0 -1 451 -0.000785279903</internalNodes>
          <leafValues>0.164257899 -0.0966043174</leafValues></_>
        <_>
          <internalNodes>0 -1 453 -0.00231807493</internalNodes>
          <leafValues>0.171300828 -0.0678968728</leafValues></_>
        <_>
          <internalNodes>0 -1 454 -0.0039175041</internalNodes>
          <leafValues>0.145461768 -0.0873864815</leafValues></_>
        <_>
          <internalNodes>0 -1 455 -0.00528877834</internalNodes>
          <leafValues>0.236939624 -0.0482180975</leafValues></_>
        <_>
          <internalNodes>0 -1 456 -0.0308658667</internalNodes>
          <leafValues>0.329230607 -0.0350146219</leafValues></_>
        <_>
          <internalNodes>0 -1 457 -0.00766423345</internalNodes>
          <leafValues>0.240260556 -0.047622446</leafValues></_>
        <_>
          <internalNodes>0 -1 458 -0.0263767913</internalNodes>
          <leafValues>-0.826806188 0.0146529386</leafValues></_>
        <_>
          <internalNodes>0 -1 459 0.0551768839</internalNodes>
          <leafValues>0.030024955 -0.328769892</leafValues></_>
        <_>
          <internalNodes>0 -1 460 0.00955905393</internalNodes>
          <leafValues>-0.0593677945 0.210832775</leafValues></_>
        <_>
          <internalNodes>0 -1 461 0.0118145235</internalNodes>
          <leafValues>-0.0799186751 0.13861683</leafValues></_>
        <_>
          <internalNodes>0 -1 462 -0.00356180826</internalNodes>
          <leafValues>0.218626678 -0.0662367195</leafValues></_>
        <_>
          <internalNodes>0 -1 463 -0.0375915691</internalNodes>
          <leafValues>-0.0492659472 0.234813735</leafValues></_>
        <_>
          <internalNodes>0 -1 464 -0.0118683111</internalNodes>
          <leafValues>0.0181362089 -0.631263494</leafValues></_>
        <_>
          <internalNodes>0 -1 465 -0.00045276212</internalNodes>
          <leafValues>0.0608793013 -0.170542538</leafValues></_>
        <_>
          <internalNodes>0 -1 466 -0.00967190415</internalNodes>
          <leafValues>0.274189711 -0.0387768373</leafValues></_>
        <_>
          <internalNodes>0 -1 467 0.000123033125</internalNodes>
          <leafValues>0.0693093613 -0.158490494</leafValues></_>
        <_>
          <internalNodes>0 -1 468 -0.196619064</internalNodes>
          <leafValues>0.188656017 -0.0548132211</leafValues></_>
        <_>
          <internalNodes>0 -1 469 -0.0679406673</internalNodes>
          <leafValues>-0.0410055928 0.261608243</leafValues></_>
        <_>
          <internalNodes>0 -1 470 -0.191907585</internalNodes>
          <leafValues>0.581849396 -0.0189730003</leafValues></_>
        <_>
          <internalNodes>0 -1 471 -0.0100666527</internalNodes>
          <leafValues>0.131560728 -0.0946404785</leafValues></_>
        <_>
          <internalNodes>0 -1 472 0.0263263509</internalNodes>
          <leafValues>-0.0665839687 0.188690484</leafValues></_>
        <_>
          <internalNodes>0 -1 473 -0.184708014</internalNodes>
          <leafValues>0.0252285879 -0.44573909</leafValues></_>
        <_>
          <internalNodes>0 -1 474 -0.00352037605</internalNodes>
          <leafValues>0.23798418 -0.0517387837</leafValues></_>
        <_>
          <internalNodes>0 -1 475 -0.00253137131</internalNodes>
          <leafValues>0.157867923 -0.066696398</leafValues></_>
        <_>
          <internalNodes>0 -1 476 0.00127219455</internalNodes>
          <leafValues>-0.0954881236 0.130894184</leafValues></_>
        <_>
          <internalNodes>0 -1 477 -0.0114857759</internalNodes>
          <leafValues>-0.286075681 0.0409936756</leafValues></_>
        <_>
          <internalNodes>0 -1 478 0.000273171172</internalNodes>
          <leafValues>-0.122957289 0.0840333775</leafValues></_>
        <_>
          <internalNodes>0 -1 479 -0.000465398916</internalNodes>
          <leafValues>0.135868311 -0.0722405761</leafValues></_>
        <_>
          <internalNodes>0 -1 480 0.00391682517</internalNodes>
          <leafValues>-0.0800148249 0.115644023</leafValues></_>
        <_>
          <internalNodes>0 -1 481 0.00279435678</internalNodes>
          <leafValues>-0.0471280403 0.206162706</leafValues></_>
        <_>
          <internalNodes>0 -1 429 -0.00397366332</internalNodes>
          <leafValues>-0.524311841 0.019121388</leafValues></_>
        <_>
          <internalNodes>0 -1 482 -0.0779685825</internalNodes>
          <leafValues>-0.0871364921 0.106802426</leafValues></_>
        <_>
          <internalNodes>0 -1 483 -0.374053836</internalNodes>
          <leafValues>-0.659983099 0.0166114904</leafValues></_>
        <_>
          <internalNodes>0 -1 484 -0.0137031302</internalNodes>
          <leafValues>0.114680342 -0.0834492072</leafValues></_>
        <_>
          <internalNodes>0 -1 485 0.0136143677</internalNodes>
          <leafValues>-0.0778302252 0.131132022</leafValues></_>
        <_>
          <internalNodes>0 -1 486 0.00983449817</internalNodes>
          <leafValues>-0.0740909278 0.132338524</leafValues></_>
        <_>
          <internalNodes>0 -1 487 0.146589607</internalNodes>
          <leafValues>-0.0153708607 0.593977213</leafValues></_>
        <_>
          <internalNodes>0 -1 488 -0.000260307686</internalNodes>
          <leafValues>-0.253643274 0.0376148745</leafValues></_>
        <_>
          <internalNodes>0 -1 489 -0.000732922694</internalNodes>
          <leafValues>0.114668451 -0.0849267319</leafValues></_>
        <_>
          <internalNodes>0 -1 490 -0.000978581607</internalNodes>
          <leafValues>-0.24305591 0.0376671664</leafValues></_>
        <_>
          <internalNodes>0 -1 491 -0.00080536009</internalNodes>
          <leafValues>0.130313709 -0.0705477148</leafValues></_>
        <_>
          <internalNodes>0 -1 492 -0.780045271</internalNodes>
          <leafValues>0.624585152 -0.0164635032</leafValues></_>
        <_>
          <internalNodes>0 -1 493 -0.0382584333</internalNodes>
          <leafValues>-0.660882115 0.017743377</leafValues></_>
        <_>
          <internalNodes>0 -1 494 0.0349832252</internalNodes>
          <leafValues>0.0137647679 -0.53190583</leafValues></_>
        <_>
          <internalNodes>0 -1 495 -0.00630037393</internalNodes>
          <leafValues>0.199321762 -0.0448068008</leafValues></_>
        <_>
          <internalNodes>0 -1 496 0.00642689783</internalNodes>
          <leafValues>-0.0706572235 0.157958671</leafValues></_>
        <_>
          <internalNodes>0 -1 497 -0.00389767042</internalNodes>
          <leafValues>0.168309435 -0.0543839931</leafValues></_>
        <_>
          <internalNodes>0 -1 498 -0.0312782899</internalNodes>
          <leafValues>-0.631389439 0.0150020448</leafValues></_>
        <_>
          <internalNodes>0 -1 499 -0.00319281733</internalNodes>
          <leafValues>0.184780985 -0.0485405698</leafValues></_>
        <_>
          <internalNodes>0 -1 500 9.36706056e-05</internalNodes>
          <leafValues>-0.0771458894 0.114351347</leafValues></_>
        <_>
          <internalNodes>0 -1 501 -0.163553774</internalNodes>
          <leafValues>-0.414824128 0.0240551885</leafValues></_>
        <_>
          <internalNodes>0 -1 502 -0.0394353308</internalNodes>
          <leafValues>-0.787789464 0.0109074218</leafValues></_>
        <_>
          <internalNodes>0 -1 503 2.97674433e-05</internalNodes>
          <leafValues>0.0576786436 -0.153475136</leafValues></_>
        <_>
          <internalNodes>0 -1 504 -0.000365784828</internalNodes>
          <leafValues>0.114372231 -0.0875271037</leafValues></_>
        <_>
          <internalNodes>0 -1 505 -0.000131321314</internalNodes>
          <leafValues>-0.179644704 0.0573999509</leafValues></_>
        <_>
          <internalNodes>0 -1 506 -0.000691557478</internalNodes>
          <leafValues>0.138904735 -0.0747558773</leafValues></_>
        <_>
          <internalNodes>0 -1 507 0.000727188191</internalNodes>
          <leafValues>0.0448975861 -0.206452385</leafValues></_>
        <_>
          <internalNodes>0 -1 508 0.00214141305</internalNodes>
          <leafValues>-0.0858401656 0.118816957</leafValues></_>
        <_>
          <internalNodes>0 -1 509 -0.00769216195</internalNodes>
          <leafValues>0.203197017 -0.0426802039</leafValues></_>
        <_>
          <internalNodes>0 -1 510 0.0183482822</internalNodes>
          <leafValues>0.0279744267 -0.30814141</leafValues></_>
        <_>
          <internalNodes>0 -1 511 0.00104363519</internalNodes>
          <leafValues>-0.0852790326 0.109603159</leafValues></_>
        <_>
          <internalNodes>0 -1 512 0.00713826437</internalNodes>
          <leafValues>-0.0579133406 0.180686682</leafValues></_>
        <_>
          <internalNodes>0 -1 513 -0.00134005514</internalNodes>
          <leafValues>0.136440009 -0.0642340705</leafValues></_>
        <_>
          <internalNodes>0 -1 514 0.0267010778</internalNodes>
          <leafValues>0.0173738822 -0.486524373</leafValues></_>
        <_>
          <internalNodes>0 -1 515 0.00643541012</internalNodes>
          <leafValues>-0.022630088 0.403583586</leafValues></_>
        <_>
          <internalNodes>0 -1 516 0.00189878815</internalNodes>
          <leafValues>-0.039857015 0.208093628</leafValues></_>
        <_>
          <internalNodes>0 -1 517 0.0318471901</internalNodes>
          <leafValues>0.0153748803 -0.582092702</leafValues></_>
        <_>
          <internalNodes>0 -1 518 -0.190655798</internalNodes>
          <leafValues>-0.163455307 0.0493535921</leafValues></_>
        <_>
          <internalNodes>0 -1 519 -0.235591218</internalNodes>
          <leafValues>0.469797641 -0.0205909666</leafValues></_>
        <_>
          <internalNodes>0 -1 520 -0.375843406</internalNodes>
          <leafValues>0.204759404 -0.0412105955</leafValues></_>
        <_>
          <internalNodes>0 -1 521 0.00137279194</internalNodes>
          <leafValues>0.0206370316 -0.425909996</leafValues></_>
        <_>
          <internalNodes>0 -1 522 -0.00254338887</internalNodes>
          <leafValues>0.143159583 -0.0544584394</leafValues></_>
        <_>
          <internalNodes>0 -1 523 -0.0328235626</internalNodes>
          <leafValues>-0.613195181 0.0144858919</leafValues></_>
        <_>
          <internalNodes>0 -1 524 -0.0027615889</internalNodes>
          <leafValues>-0.0839011371 0.0953947976</leafValues></_>
        <_>
          <internalNodes>0 -1 525 0.289222002</internalNodes>
          <leafValues>0.0114606125 -0.74416101</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>145</maxWeakCount>
      <stageThreshold>-1.21845615</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 526 -0.011729476</internalNodes>
          <leafValues>0.183215097 -0.264783978</leafValues></_>
        <_>
          <internalNodes>0 -1 527 -0.00755769946</internalNodes>
          <leafValues>0.18762058 -0.201831922</leafValues></_>
        <_>
          <internalNodes>0 -1 528 -0.0184971988</internalNodes>
          <leafValues>0.127019048 -0.254208595</leafValues></_>
        <_>
          <internalNodes>0 -1 529 -0.000250347599</internalNodes>
          <leafValues>-0.0335188322 0.707647383</leafValues></_>
        <_>
          <internalNodes>0 -1 530 0.0115954224</internalNodes>
          <leafValues>-0.0932306647 0.254663914</leafValues></_>
        <_>
          <internalNodes>0 -1 531 -0.126086324</internalNodes>
          <leafValues>-0.096781522 0.195995733</leafValues></_>
        <_>
          <internalNodes>0 -1 532 -0.0212296806</internalNodes>
          <leafValues>0.0504082963 -0.385893345</leafValues></_>
        <_>
          <internalNodes>0 -1 533 0.000175160341</internalNodes>
          <leafValues>-0.138399512 0.132951617</leafValues></_>
        <_>
          <internalNodes>0 -1 534 0.00510823634</internalNodes>
          <leafValues>-0.0741724819 0.240247563</leafValues></_>
        <_>
          <internalNodes>0 -1 535 -0.182009935</internalNodes>
          <leafValues>0.542078674 -0.0294215046</leafValues></_>
        <_>
          <internalNodes>0 -1 536 0.00512147648</internalNodes>
          <leafValues>-0.118892476 0.1547952</leafValues></_>
        <_>
          <internalNodes>0 -1 537 -0.0144090159</internalNodes>
          <leafValues>-0.491309732 0.0363553353</leafValues></_>
        <_>
          <internalNodes>0 -1 538 0.000739378447</internalNodes>
          <leafValues>-0.0913434327 0.197413027</leafValues></_>
        <_>
          <internalNodes>0 -1 539 -0.0109484456</internalNodes>
          <leafValues>0.0234173425 -0.660253227</leafValues></_>
        <_>
          <internalNodes>0 -1 540 0.072145775</internalNodes>
          <leafValues>0.0233863294 -0.539525032</leafValues></_>
        <_>
          <internalNodes>0 -1 541 -0.00698509067</internalNodes>
          <leafValues>0.240971416 -0.067001678</leafValues></_>
        <_>
          <internalNodes>0 -1 542 -0.000937476405</internalNodes>
          <leafValues>-0.0224209353 0.612336278</leafValues></_>
        <_>
          <internalNodes>0 -1 543 -0.00214518374</internalNodes>
          <leafValues>0.261141807 -0.0533981286</leafValues></_>
        <_>
          <internalNodes>0 -1 544 -0.0243108608</internalNodes>
          <leafValues>0.449460566 -0.0287070554</leafValues></_>
        <_>
          <internalNodes>0 -1 545 -0.0516404994</internalNodes>
          <leafValues>-0.478345305 0.0324929208</leafValues></_>
        <_>
          <internalNodes>0 -1 546 -0.00157086179</internalNodes>
          <leafValues>0.164095238 -0.083998926</leafValues></_>
        <_>
          <internalNodes>0 -1 547 0.00159944606</internalNodes>
          <leafValues>-0.0908716321 0.181664571</leafValues></_>
        <_>
          <internalNodes>0 -1 548 0.34862259</internalNodes>
          <leafValues>0.0217000507 -0.569280803</leafValues></_>
        <_>
          <internalNodes>0 -1 549 -0.000363076106</internalNodes>
          <leafValues>-0.268674016 0.0440238602</leafValues></_>
        <_>
          <internalNodes>0 -1 550 -0.00478188228</internalNodes>
          <leafValues>0.129424527 -0.0845464021</leafValues></_>
        <_>
          <internalNodes>0 -1 551 -0.0176336281</internalNodes>
          <leafValues>-0.092504479 0.138720945</leafValues></_>
        <_>
          <internalNodes>0 -1 552 -0.0370786786</internalNodes>
          <leafValues>-0.0956382826 0.172610104</leafValues></_>
        <_>
          <internalNodes>0 -1 553 -0.220056042</internalNodes>
          <leafValues>0.0650837347 -0.200903565</leafValues></_>
        <_>
          <internalNodes>0 -1 554 0.000677141594</internalNodes>
          <leafValues>-0.0911656916 0.134097189</leafValues></_>
        <_>
          <internalNodes>0 -1 555 0.00172208319</internalNodes>
          <leafValues>-0.0326342583 0.354898572</leafValues></_>
        <_>
          <internalNodes>0 -1 556 0.0252144895</internalNodes>
          <leafValues>-0.0452352352 0.24801293</leafValues></_>
        <_>
          <internalNodes>0 -1 557 -0.463662148</internalNodes>
          <leafValues>-0.112142339 0.0982792974</leafValues></_>
        <_>
          <internalNodes>0 -1 558 -0.00406383257</internalNodes>
          <leafValues>0.0241752733 -0.50453341</leafValues></_>
        <_>
          <internalNodes>0 -1 559 0.00138165674</internalNodes>
          <leafValues>-0.0406043679 0.258309633</leafValues></_>
        <_>
          <internalNodes>0 -1 560 -0.0413056687</internalNodes>
          <leafValues>-0.47773245 0.0236674417</leafValues></_>
        <_>
          <internalNodes>0 -1 561 -5.13635496e-05</internalNodes>
          <leafValues>0.121610917 -0.0829022527</leafValues></_>
        <_>
          <internalNodes>0 -1 562 -0.00165099115</internalNodes>
          <leafValues>0.170772582 -0.0625401959</leafValues></_>
        <_>
          <internalNodes>0 -1 563 -0.00117306178</internalNodes>
          <leafValues>0.15163815 -0.0690607503</leafValues></_>
        <_>
          <internalNodes>0 -1 564 -0.0149255469</internalNodes>
          <leafValues>-0.204649806 0.0605318584</leafValues></_>
        <_>
          <internalNodes>0 -1 565 0.00029715558</internalNodes>
          <leafValues>0.0433206595 -0.253405899</leafValues></_>
        <_>
          <internalNodes>0 -1 566 0.00768518448</internalNodes>
          <leafValues>-0.0832905918 0.128619879</leafValues></_>
        <_>
          <internalNodes>0 -1 567 0.0444040038</internalNodes>
          <leafValues>0.0338310674 -0.357129633</leafValues></_>
        <_>
          <internalNodes>0 -1 568 2.54844927e-05</internalNodes>
          <leafValues>-0.0840166882 0.132894173</leafValues></_>
        <_>
          <internalNodes>0 -1 569 -3.23493805e-05</internalNodes>
          <leafValues>-0.148983464 0.0678596646</leafValues></_>
        <_>
          <internalNodes>0 -1 570 -0.0018998211</internalNodes>
          <leafValues>0.147522032 -0.0725489706</leafValues></_>
        <_>
          <internalNodes>0 -1 571 9.39959937e-05</internalNodes>
          <leafValues>0.0681845397 -0.14403376</leafValues></_>
        <_>
          <internalNodes>0 -1 572 5.99089035e-05</internalNodes>
          <leafValues>0.0501513183 -0.195993587</leafValues></_>
        <_>
          <internalNodes>0 -1 573 -0.0766468495</internalNodes>
          <leafValues>-0.247595474 0.0464635566</leafValues></_>
        <_>
          <internalNodes>0 -1 574 -0.0302249826</internalNodes>
          <leafValues>-0.596231937 0.0163795389</leafValues></_>
        <_>
          <internalNodes>0 -1 575 0.00215926487</internalNodes>
          <leafValues>-0.0160781723 0.716409564</leafValues></_>
        <_>
          <internalNodes>0 -1 576 0.11286103</internalNodes>
          <leafValues>-0.0249964055 0.34216243</leafValues></_>
        <_>
          <internalNodes>0 -1 577 -0.00263165962</internalNodes>
          <leafValues>0.244558066 -0.0401004143</leafValues></_>
        <_>
          <internalNodes>0 -1 578 0.0512175784</internalNodes>
          <leafValues>-0.0205925498 0.512350321</leafValues></_>
        <_>
          <internalNodes>0 -1 579 -0.00409435295</internalNodes>
          <leafValues>0.0187427327 -0.546777666</leafValues></_>
        <_>
          <internalNodes>0 -1 580 -0.610048711</internalNodes>
          <leafValues>-1 0.0074850563</leafValues></_>
        <_>
          <internalNodes>0 -1 581 -0.032013189</internalNodes>
          <leafValues>-0.43248558 0.0183287151</leafValues></_>
        <_>
          <internalNodes>0 -1 582 -0.0041024182</internalNodes>
          <leafValues>0.132855117 -0.0743717179</leafValues></_>
        <_>
          <internalNodes>0 -1 583 -0.013360139</internalNodes>
          <leafValues>-0.0297840741 0.360111803</leafValues></_>
        <_>
          <internalNodes>0 -1 584 -0.000553816324</internalNodes>
          <leafValues>0.137827709 -0.0684003159</leafValues></_>
        <_>
          <internalNodes>0 -1 585 0.0179526471</internalNodes>
          <leafValues>0.0208342578 -0.464791685</leafValues></_>
        <_>
          <internalNodes>0 -1 586 -0.0120191304</internalNodes>
          <leafValues>0.0175916106 -0.487503648</leafValues></_>
        <_>
          <internalNodes>0 -1 587 0.00239644898</internalNodes>
          <leafValues>-0.0775818825 0.118151128</leafValues></_>
        <_>
          <internalNodes>0 -1 588 -0.156180114</internalNodes>
          <leafValues>-0.245675445 0.0411329269</leafValues></_>
        <_>
          <internalNodes>0 -1 589 -0.0419263877</internalNodes>
          <leafValues>0.252695292 -0.0416929312</leafValues></_>
        <_>
          <internalNodes>0 -1 590 -0.00301281782</internalNodes>
          <leafValues>0.157240927 -0.0655508414</leafValues></_>
        <_>
          <internalNodes>0 -1 591 -0.00370002561</internalNodes>
          <leafValues>0.239206225 -0.0436072536</leafValues></_>
        <_>
          <internalNodes>0 -1 592 -0.100286052</internalNodes>
          <leafValues>-0.464562684 0.0216698069</leafValues></_>
        <_>
          <internalNodes>0 -1 593 -0.00210440578</internalNodes>
          <leafValues>0.129264891 -0.0724751204</leafValues></_>
        <_>
          <internalNodes>0 -1 594 0.0380017981</internalNodes>
          <leafValues>0.0128480876 -0.725322902</leafValues></_>
        <_>
          <internalNodes>0 -1 595 0.0123164887</internalNodes>
          <leafValues>-0.0437554456 0.221947193</leafValues></_>
        <_>
          <internalNodes>0 -1 596 0</internalNodes>
          <leafValues>0.0824518129 -0.119936883</leafValues></_>
        <_>
          <internalNodes>0 -1 597 -0.00405237544</internalNodes>
          <leafValues>0.171887845 -0.0572846793</leafValues></_>
        <_>
          <internalNodes>0 -1 598 -0.279152513</internalNodes>
          <leafValues>-0.618736029 0.0154140564</leafValues></_>
        <_>
          <internalNodes>0 -1 599 -0.0123618059</internalNodes>
          <leafValues>-0.627684236 0.012845776</leafValues></_>
        <_>
          <internalNodes>0 -1 600 0.00948962476</internalNodes>
          <leafValues>0.039114859 -0.229063109</leafValues></_>
        <_>
          <internalNodes>0 -1 601 -0.0011926177</internalNodes>
          <leafValues>0.202778473 -0.0460583381</leafValues></_>
        <_>
          <internalNodes>0 -1 602 0.000729260617</internalNodes>
          <leafValues>-0.0116810678 0.749363661</leafValues></_>
        <_>
          <internalNodes>0 -1 603 -0.00203418173</internalNodes>
          <leafValues>0.144451171 -0.0597417727</leafValues></_>
        <_>
          <internalNodes>0 -1 604 0.0335542262</internalNodes>
          <leafValues>0.0143984538 -0.643265188</leafValues></_>
        <_>
          <internalNodes>0 -1 601 0.00105959293</internalNodes>
          <leafValues>-0.0549433641 0.169438586</leafValues></_>
        <_>
          <internalNodes>0 -1 605 -0.00570948096</internalNodes>
          <leafValues>0.0569210686 -0.149753049</leafValues></_>
        <_>
          <internalNodes>0 -1 606 -0.653441906</internalNodes>
          <leafValues>-0.0708935857 0.141911462</leafValues></_>
        <_>
          <internalNodes>0 -1 607 -0.00138357328</internalNodes>
          <leafValues>0.13135691 -0.0768400207</leafValues></_>
        <_>
          <internalNodes>0 -1 608 0.000254167273</internalNodes>
          <leafValues>0.0548879281 -0.164270967</leafValues></_>
        <_>
          <internalNodes>0 -1 609 -0.103421174</internalNodes>
          <leafValues>0.277307153 -0.0338435285</leafValues></_>
        <_>
          <internalNodes>0 -1 610 0.106724881</internalNodes>
          <leafValues>-0.0411627218 0.251425326</leafValues></_>
        <_>
          <internalNodes>0 -1 611 0</internalNodes>
          <leafValues>0.0789129511 -0.114372611</leafValues></_>
        <_>
          <internalNodes>0 -1 612 -0.0353950076</internalNodes>
          <leafValues>0.346633017 -0.0278294366</leafValues></_>
        <_>
          <internalNodes>0 -1 613 -0.00573128089</internalNodes>
          <leafValues>0.268913895 -0.0337725766</leafValues></_>
        <_>
          <internalNodes>0 -1 614 -0.0492665507</internalNodes>
          <leafValues>-0.926056266 0.00947301742</leafValues></_>
        <_>
          <internalNodes>0 -1 615 -0.00191752193</internalNodes>
          <leafValues>0.144622132 -0.0602790006</leafValues></_>
        <_>
          <internalNodes>0 -1 616 0.0384189487</internalNodes>
          <leafValues>0.0152574871 -0.552272081</leafValues></_>
        <_>
          <internalNodes>0 -1 617 -0.00686866837</internalNodes>
          <leafValues>0.180146381 -0.0485443771</leafValues></_>
        <_>
          <internalNodes>0 -1 618 -0.227713138</internalNodes>
          <leafValues>0.634215057 -0.0135627212</leafValues></_>
        <_>
          <internalNodes>0 -1 619 -0.0342267193</internalNodes>
          <leafValues>-0.761275411 0.0129460515</leafValues></_>
        <_>
          <internalNodes>0 -1 620 -0.00234599272</internalNodes>
          <leafValues>0.00723445415 -0.84483999</leafValues></_>
        <_>
          <internalNodes>0 -1 621 -0.000485782744</internalNodes>
          <leafValues>-0.0159048103 0.600353301</leafValues></_>
        <_>
          <internalNodes>0 -1 622 0.0020664949</internalNodes>
          <leafValues>-0.0387018211 0.195778295</leafValues></_>
        <_>
          <internalNodes>0 -1 623 2.72242596e-05</internalNodes>
          <leafValues>0.0659997761 -0.153912634</leafValues></_>
        <_>
          <internalNodes>0 -1 624 -0.00263199583</internalNodes>
          <leafValues>-0.654633343 0.0115119442</leafValues></_>
        <_>
          <internalNodes>0 -1 625 -0.00379789388</internalNodes>
          <leafValues>0.136941642 -0.0566075742</leafValues></_>
        <_>
          <internalNodes>0 -1 626 -0.000394878676</internalNodes>
          <leafValues>-0.176257208 0.0539257638</leafValues></_>
        <_>
          <internalNodes>0 -1 627 -0.235889405</internalNodes>
          <leafValues>-0.0559465252 0.138161585</leafValues></_>
        <_>
          <internalNodes>0 -1 628 -0.00925532542</internalNodes>
          <leafValues>0.0144772353 -0.599037945</leafValues></_>
        <_>
          <internalNodes>0 -1 629 -0.690248132</internalNodes>
          <leafValues>0.768426657 -0.0117989052</leafValues></_>
        <_>
          <internalNodes>0 -1 630 0.013589411</internalNodes>
          <leafValues>0.0206291042 -0.435641646</leafValues></_>
        <_>
          <internalNodes>0 -1 631 -0.00452988828</internalNodes>
          <leafValues>0.158943295 -0.0516226143</leafValues></_>
        <_>
          <internalNodes>0 -1 632 0.117137313</internalNodes>
          <leafValues>0.00968562905 -0.878169596</leafValues></_>
        <_>
          <internalNodes>0 -1 633 0.00327192782</internalNodes>
          <leafValues>-0.0420745946 0.196892247</leafValues></_>
        <_>
          <internalNodes>0 -1 634 2.6948157e-05</internalNodes>
          <leafValues>0.067183353 -0.127579406</leafValues></_>
        <_>
          <internalNodes>0 -1 635 -0.0446048453</internalNodes>
          <leafValues>0.137337014 -0.0586469732</leafValues></_>
        <_>
          <internalNodes>0 -1 636 -0.0502304547</internalNodes>
          <leafValues>-0.231647208 0.0392165482</leafValues></_>
        <_>
          <internalNodes>0 -1 637 0.0446435809</internalNodes>
          <leafValues>-0.0225534271 0.403550625</leafValues></_>
        <_>
          <internalNodes>0 -1 638 -0.00919272657</internalNodes>
          <leafValues>-0.496851623 0.0196936093</leafValues></_>
        <_>
          <internalNodes>0 -1 639 -0.00342788058</internalNodes>
          <leafValues>-0.170254022 0.0513861515</leafValues></_>
        <_>
          <internalNodes>0 -1 640 0.102539115</internalNodes>
          <leafValues>-0.0202572644 0.404195994</leafValues></_>
        <_>
          <internalNodes>0 -1 641 -0.414541602</internalNodes>
          <leafValues>0.183513895 -0.0434265025</leafValues></_>
        <_>
          <internalNodes>0 -1 642 -0.03350785</internalNodes>
          <leafValues>-0.0632431805 0.144221261</leafValues></_>
        <_>
          <internalNodes>0 -1 643 -0.015671812</internalNodes>
          <leafValues>0.0285649206 -0.346712142</leafValues></_>
        <_>
          <internalNodes>0 -1 644 -0.0629414096</internalNodes>
          <leafValues>-0.031668935 0.292764455</leafValues></_>
        <_>
          <internalNodes>0 -1 645 -0.263409913</internalNodes>
          <leafValues>0.25930506 -0.0327630565</leafValues></_>
        <_>
          <internalNodes>0 -1 646 -0.00362407323</internalNodes>
          <leafValues>0.110813081 -0.0854667276</leafValues></_>
        <_>
          <internalNodes>0 -1 647 0.00847199373</internalNodes>
          <leafValues>-0.0577424616 0.159857437</leafValues></_>
        <_>
          <internalNodes>0 -1 648 -0.0307200812</internalNodes>
          <leafValues>0.141178712 -0.0688763335</leafValues></_>
        <_>
          <internalNodes>0 -1 649 -0.0410080552</internalNodes>
          <leafValues>-0.383635253 0.0245602317</leafValues></_>
        <_>
          <internalNodes>0 -1 650 -0.00674162619</internalNodes>
          <leafValues>0.174680784 -0.0566757582</leafValues></_>
        <_>
          <internalNodes>0 -1 651 -0.00735561969</internalNodes>
          <leafValues>0.201836422 -0.0436710566</leafValues></_>
        <_>
          <internalNodes>0 -1 652 -0.704987109</internalNodes>
          <leafValues>-0.570205271 0.0154976193</leafValues></_>
        <_>
          <internalNodes>0 -1 650 0.00389302708</internalNodes>
          <leafValues>-0.07296478 0.106695406</leafValues></_>
        <_>
          <internalNodes>0 -1 653 0.00371485553</internalNodes>
          <leafValues>-0.0513395742 0.145916104</leafValues></_>
        <_>
          <internalNodes>0 -1 654 -0.00968121924</internalNodes>
          <leafValues>0.17590569 -0.0448907129</leafValues></_>
        <_>
          <internalNodes>0 -1 655 0.0667154118</internalNodes>
          <leafValues>0.0325679816 -0.246290058</leafValues></_>
        <_>
          <internalNodes>0 -1 656 -0.0355651826</internalNodes>
          <leafValues>0.404031932 -0.0197466984</leafValues></_>
        <_>
          <internalNodes>0 -1 657 -0.0406501219</internalNodes>
          <leafValues>-0.682719946 0.0128855649</leafValues></_>
        <_>
          <internalNodes>0 -1 658 -0.1863617</internalNodes>
          <leafValues>-0.533409595 0.0134881986</leafValues></_>
        <_>
          <internalNodes>0 -1 659 -0.156886369</internalNodes>
          <leafValues>0.262558371 -0.0334707536</leafValues></_>
        <_>
          <internalNodes>0 -1 660 0.0012312606</internalNodes>
          <leafValues>-0.0696384087 0.115313701</leafValues></_>
        <_>
          <internalNodes>0 -1 661 0.0034247539</internalNodes>
          <leafValues>-0.0651730895 0.121302508</leafValues></_>
        <_>
          <internalNodes>0 -1 662 -0.00297990581</internalNodes>
          <leafValues>-0.422856092 0.0177638326</leafValues></_>
        <_>
          <internalNodes>0 -1 663 -0.000456070382</internalNodes>
          <leafValues>0.0881741941 -0.0845295489</leafValues></_>
        <_>
          <internalNodes>0 -1 664 -0.11905171</internalNodes>
          <leafValues>-0.0415722318 0.229076952</leafValues></_>
        <_>
          <internalNodes>0 -1 665 -0.0167820826</internalNodes>
          <leafValues>0.0389345475 -0.222360447</leafValues></_>
        <_>
          <internalNodes>0 -1 659 0.10117285</internalNodes>
          <leafValues>-0.0204754937 0.373890311</leafValues></_>
        <_>
          <internalNodes>0 -1 666 0.0673904866</internalNodes>
          <leafValues>0.0306797419 -0.259727746</leafValues></_>
        <_>
          <internalNodes>0 -1 667 -0.000183028387</internalNodes>
          <leafValues>0.0563897453 -0.141227245</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.22643828</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 668 -0.0419961065</internalNodes>
          <leafValues>0.236549914 -0.156729743</leafValues></_>
        <_>
          <internalNodes>0 -1 669 -0.157650277</internalNodes>
          <leafValues>0.093434155 -0.398103446</leafValues></_>
        <_>
          <internalNodes>0 -1 670 -0.00841066893</internalNodes>
          <leafValues>0.111331128 -0.202211842</leafValues></_>
        <_>
          <internalNodes>0 -1 671 -0.00823508762</internalNodes>
          <leafValues>0.0551622286 -0.413199127</leafValues></_>
        <_>
          <internalNodes>0 -1 672 -0.000574312988</internalNodes>
          <leafValues>-0.032913819 0.714735985</leafValues></_>
        <_>
          <internalNodes>0 -1 673 -0.000370588095</internalNodes>
          <leafValues>-0.0219854023 0.67564106</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -3.0429379e-05</internalNodes>
          <leafValues>-0.210888967 0.0866924152</leafValues></_>
        <_>
          <internalNodes>0 -1 674 5.59455002e-05</internalNodes>
          <leafValues>0.0652023256 -0.268477201</leafValues></_>
        <_>
          <internalNodes>0 -1 675 0.0637712106</internalNodes>
          <leafValues>-0.0715487003 0.238193318</leafValues></_>
        <_>
          <internalNodes>0 -1 676 0.00207784353</internalNodes>
          <leafValues>-0.0552787445 0.316605777</leafValues></_>
        <_>
          <internalNodes>0 -1 677 0.00052348373</internalNodes>
          <leafValues>0.0494599231 -0.324007094</leafValues></_>
        <_>
          <internalNodes>0 -1 678 -0.000711209024</internalNodes>
          <leafValues>0.0241173953 -0.587694585</leafValues></_>
        <_>
          <internalNodes>0 -1 679 -0.00182586268</internalNodes>
          <leafValues>0.218563691 -0.0698331296</leafValues></_>
        <_>
          <internalNodes>0 -1 680 -0.00746459654</internalNodes>
          <leafValues>0.0356494747 -0.388182253</leafValues></_>
        <_>
          <internalNodes>0 -1 681 -0.42646426</internalNodes>
          <leafValues>-0.166547626 0.109218314</leafValues></_>
        <_>
          <internalNodes>0 -1 682 -0.00672716182</internalNodes>
          <leafValues>0.242836133 -0.0551162064</leafValues></_>
        <_>
          <internalNodes>0 -1 683 -0.000377829623</internalNodes>
          <leafValues>0.068201609 -0.194970489</leafValues></_>
        <_>
          <internalNodes>0 -1 684 0.0160682537</internalNodes>
          <leafValues>-0.0764136165 0.163589612</leafValues></_>
        <_>
          <internalNodes>0 -1 685 -0.000339207589</internalNodes>
          <leafValues>-0.219108656 0.0566195734</leafValues></_>
        <_>
          <internalNodes>0 -1 686 0.000966337859</internalNodes>
          <leafValues>-0.0891275778 0.1451011</leafValues></_>
        <_>
          <internalNodes>0 -1 687 -0.0420394018</internalNodes>
          <leafValues>-0.515956104 0.0223707762</leafValues></_>
        <_>
          <internalNodes>0 -1 688 0.305303097</internalNodes>
          <leafValues>0.0247239005 -0.451523602</leafValues></_>
        <_>
          <internalNodes>0 -1 689 -0.00267491257</internalNodes>
          <leafValues>0.172866911 -0.0680623949</leafValues></_>
        <_>
          <internalNodes>0 -1 690 -0.0013157439</internalNodes>
          <leafValues>-0.304948419 0.0376645103</leafValues></_>
        <_>
          <internalNodes>0 -1 691 0.000105507497</internalNodes>
          <leafValues>-0.100594871 0.101777479</leafValues></_>
        <_>
          <internalNodes>0 -1 692 -0.000117965261</internalNodes>
          <leafValues>-0.0148958378 0.652546287</leafValues></_>
        <_>
          <internalNodes>0 -1 693 -0.000885612797</internalNodes>
          <leafValues>0.0222911388 -0.514466226</leafValues></_>
        <_>
          <internalNodes>0 -1 694 0.00853985548</internalNodes>
          <leafValues>-0.0566734374 0.18371281</leafValues></_>
        <_>
          <internalNodes>0 -1 695 -0.363285124</internalNodes>
          <leafValues>-0.125089481 0.0845097676</leafValues></_>
        <_>
          <internalNodes>0 -1 696 -0.00344128907</internalNodes>
          <leafValues>0.0402602665 -0.313388795</leafValues></_>
        <_>
          <internalNodes>0 -1 697 0.033765249</internalNodes>
          <leafValues>-0.0365542099 0.314097852</leafValues></_>
        <_>
          <internalNodes>0 -1 698 6.19026832e-05</internalNodes>
          <leafValues>0.0636189952 -0.163841709</leafValues></_>
        <_>
          <internalNodes>0 -1 699 -0.0119847413</internalNodes>
          <leafValues>0.159572229 -0.0704784617</leafValues></_>
        <_>
          <internalNodes>0 -1 700 0.00310806138</internalNodes>
          <leafValues>-0.0641976967 0.15887554</leafValues></_>
        <_>
          <internalNodes>0 -1 700 -0.00270204199</internalNodes>
          <leafValues>0.207259223 -0.0886381865</leafValues></_>
        <_>
          <internalNodes>0 -1 701 -0.000133417634</internalNodes>
          <leafValues>-0.17089124 0.0778894126</leafValues></_>
        <_>
          <internalNodes>0 -1 702 -2.90913449e-05</internalNodes>
          <leafValues>0.0745546073 -0.144181177</leafValues></_>
        <_>
          <internalNodes>0 -1 703 -0.00317758229</internalNodes>
          <leafValues>0.198496267 -0.051527746</leafValues></_>
        <_>
          <internalNodes>0 -1 704 -0.0278063305</internalNodes>
          <leafValues>-0.0316608138 0.291041493</leafValues></_>
        <_>
          <internalNodes>0 -1 705 -0.0182366259</internalNodes>
          <leafValues>0.111760467 -0.103801623</leafValues></_>
        <_>
          <internalNodes>0 -1 706 0.00221354817</internalNodes>
          <leafValues>-0.0608195141 0.174530417</leafValues></_>
        <_>
          <internalNodes>0 -1 707 -0.029235784</internalNodes>
          <leafValues>-0.452337563 0.0222350322</leafValues></_>
        <_>
          <internalNodes>0 -1 708 0.0124206152</internalNodes>
          <leafValues>0.0390112028 -0.246836483</leafValues></_>
        <_>
          <internalNodes>0 -1 709 -0.000385453925</internalNodes>
          <leafValues>0.0700088441 -0.13964954</leafValues></_>
        <_>
          <internalNodes>0 -1 710 0.0137512516</internalNodes>
          <leafValues>-0.0629625693 0.167407677</leafValues></_>
        <_>
          <internalNodes>0 -1 711 -0.00692604762</internalNodes>
          <leafValues>0.21997191 -0.0464845262</leafValues></_>
        <_>
          <internalNodes>0 -1 712 -0.147966862</internalNodes>
          <leafValues>-0.650452733 0.0148961898</leafValues></_>
        <_>
          <internalNodes>0 -1 713 0.097611919</internalNodes>
          <leafValues>0.0185775273 -0.429676056</leafValues></_>
        <_>
          <internalNodes>0 -1 714 0.019915292</internalNodes>
          <leafValues>-0.0189198479 0.52284801</leafValues></_>
        <_>
          <internalNodes>0 -1 715 0.00212285318</internalNodes>
          <leafValues>-0.0373172536 0.229920566</leafValues></_>
        <_>
          <internalNodes>0 -1 716 -0.0223127268</internalNodes>
          <leafValues>-0.508947849 0.0177759733</leafValues></_>
        <_>
          <internalNodes>0 -1 717 -0.00158078782</internalNodes>
          <leafValues>0.140457302 -0.062295001</leafValues></_>
        <_>
          <internalNodes>0 -1 718 -0.0143289231</internalNodes>
          <leafValues>-0.606393278 0.0147678163</leafValues></_>
        <_>
          <internalNodes>0 -1 719 -0.00697276741</internalNodes>
          <leafValues>0.381539166 -0.0262696519</leafValues></_>
        <_>
          <internalNodes>0 -1 720 0.0445881747</internalNodes>
          <leafValues>0.0158130713 -0.650384247</leafValues></_>
        <_>
          <internalNodes>0 -1 721 0.00106966705</internalNodes>
          <leafValues>-0.0630752593 0.157576934</leafValues></_>
        <_>
          <internalNodes>0 -1 722 -0.100749999</internalNodes>
          <leafValues>-0.865155697 0.0112243118</leafValues></_>
        <_>
          <internalNodes>0 -1 723 -0.00498957001</internalNodes>
          <leafValues>-0.335838735 0.0239149686</leafValues></_>
        <_>
          <internalNodes>0 -1 724 -0.000736663118</internalNodes>
          <leafValues>-0.0183010511 0.495490819</leafValues></_>
        <_>
          <internalNodes>0 -1 725 -0.0105034914</internalNodes>
          <leafValues>0.0124887917 -0.793903887</leafValues></_>
        <_>
          <internalNodes>0 -1 726 -0.00874204375</internalNodes>
          <leafValues>-0.400724977 0.0183658302</leafValues></_>
        <_>
          <internalNodes>0 -1 727 0.0393508747</internalNodes>
          <leafValues>-0.0385339074 0.242352068</leafValues></_>
        <_>
          <internalNodes>0 -1 728 -1.11876333</internalNodes>
          <leafValues>0.526209295 -0.0181462839</leafValues></_>
        <_>
          <internalNodes>0 -1 729 0.00566165661</internalNodes>
          <leafValues>-0.073750779 0.132424459</leafValues></_>
        <_>
          <internalNodes>0 -1 730 -0.303997785</internalNodes>
          <leafValues>-0.598649561 0.0156957414</leafValues></_>
        <_>
          <internalNodes>0 -1 731 -0.00363626913</internalNodes>
          <leafValues>0.188128486 -0.0497660488</leafValues></_>
        <_>
          <internalNodes>0 -1 732 -0.0281507224</internalNodes>
          <leafValues>-0.729108751 0.0130537888</leafValues></_>
        <_>
          <internalNodes>0 -1 733 -0.124644086</internalNodes>
          <leafValues>-0.424068868 0.0189731792</leafValues></_>
        <_>
          <internalNodes>0 -1 734 -0.0594056994</internalNodes>
          <leafValues>-0.0815294161 0.107796513</leafValues></_>
        <_>
          <internalNodes>0 -1 735 -0.00156582473</internalNodes>
          <leafValues>0.0987255946 -0.118703216</leafValues></_>
        <_>
          <internalNodes>0 -1 736 -0.000894545228</internalNodes>
          <leafValues>-0.218618393 0.0437354706</leafValues></_>
        <_>
          <internalNodes>0 -1 737 -0.0686328262</internalNodes>
          <leafValues>0.430747271 -0.0218250137</leafValues></_>
        <_>
          <internalNodes>0 -1 738 -0.116220638</internalNodes>
          <leafValues>-0.0340142921 0.264222026</leafValues></_>
        <_>
          <internalNodes>0 -1 739 -0.034998849</internalNodes>
          <leafValues>0.0749347582 -0.130330384</leafValues></_>
        <_>
          <internalNodes>0 -1 740 -0.00793789327</internalNodes>
          <leafValues>0.186635241 -0.0534677617</leafValues></_>
        <_>
          <internalNodes>0 -1 741 0.00863997638</internalNodes>
          <leafValues>-0.0220998749 0.401449651</leafValues></_>
        <_>
          <internalNodes>0 -1 742 -0.0262459517</internalNodes>
          <leafValues>-0.0694966316 0.137501478</leafValues></_>
        <_>
          <internalNodes>0 -1 743 0.00982321054</internalNodes>
          <leafValues>-0.0850222483 0.131949529</leafValues></_>
        <_>
          <internalNodes>0 -1 744 0.00957234763</internalNodes>
          <leafValues>-0.0632020086 0.170740262</leafValues></_>
        <_>
          <internalNodes>0 -1 745 -0.294099897</internalNodes>
          <leafValues>0.281163782 -0.0300240405</leafValues></_>
        <_>
          <internalNodes>0 -1 746 0.00358660729</internalNodes>
          <leafValues>-0.0421662182 0.197121739</leafValues></_>
        <_>
          <internalNodes>0 -1 747 0.0945724994</internalNodes>
          <leafValues>0.0148769226 -0.638050079</leafValues></_>
        <_>
          <internalNodes>0 -1 748 -0.0223541018</internalNodes>
          <leafValues>0.338756949 -0.0273313727</leafValues></_>
        <_>
          <internalNodes>0 -1 749 -0.000644122774</internalNodes>
          <leafValues>0.0965037867 -0.0904602408</leafValues></_>
        <_>
          <internalNodes>0 -1 750 -0.442083299</internalNodes>
          <leafValues>0.0199408922 -0.436252981</leafValues></_>
        <_>
          <internalNodes>0 -1 751 -0.531265497</internalNodes>
          <leafValues>-0.0498529859 0.191636711</leafValues></_>
        <_>
          <internalNodes>0 -1 752 -0.0321873203</internalNodes>
          <leafValues>0.0125835808 -0.741840303</leafValues></_>
        <_>
          <internalNodes>0 -1 753 -0.00551727135</internalNodes>
          <leafValues>0.202024147 -0.0460523963</leafValues></_>
        <_>
          <internalNodes>0 -1 723 0.0203061476</internalNodes>
          <leafValues>0.0125370799 -0.741858423</leafValues></_>
        <_>
          <internalNodes>0 -1 754 -0.00786261633</internalNodes>
          <leafValues>0.0200023577 -0.389997751</leafValues></_>
        <_>
          <internalNodes>0 -1 755 -0.121947773</internalNodes>
          <leafValues>-0.575607717 0.0139579764</leafValues></_>
        <_>
          <internalNodes>0 -1 756 0.0134296529</internalNodes>
          <leafValues>-0.0261648707 0.383182049</leafValues></_>
        <_>
          <internalNodes>0 -1 757 -0.00198987871</internalNodes>
          <leafValues>0.149694353 -0.0613291338</leafValues></_>
        <_>
          <internalNodes>0 -1 758 2.83209156e-05</internalNodes>
          <leafValues>0.061019212 -0.147044092</leafValues></_>
        <_>
          <internalNodes>0 -1 759 0.00195365236</internalNodes>
          <leafValues>-0.0236680787 0.35860762</leafValues></_>
        <_>
          <internalNodes>0 -1 760 -0.0115973931</internalNodes>
          <leafValues>0.0132185817 -0.738756657</leafValues></_>
        <_>
          <internalNodes>0 -1 761 -0.00123512559</internalNodes>
          <leafValues>0.150590822 -0.0592557304</leafValues></_>
        <_>
          <internalNodes>0 -1 674 -5.62802707e-05</internalNodes>
          <leafValues>-0.160729259 0.0510973968</leafValues></_>
        <_>
          <internalNodes>0 -1 762 0.00222994667</internalNodes>
          <leafValues>-0.0510109141 0.160901591</leafValues></_>
        <_>
          <internalNodes>0 -1 763 0.00339595228</internalNodes>
          <leafValues>-0.0743308067 0.108801737</leafValues></_>
        <_>
          <internalNodes>0 -1 764 -0.00117184664</internalNodes>
          <leafValues>0.113459788 -0.0743943974</leafValues></_>
        <_>
          <internalNodes>0 -1 765 0.000130959321</internalNodes>
          <leafValues>0.113689333 -0.0811803713</leafValues></_>
        <_>
          <internalNodes>0 -1 766 -0.0470982939</internalNodes>
          <leafValues>0.410783052 -0.0197222475</leafValues></_>
        <_>
          <internalNodes>0 -1 767 0.0227055065</internalNodes>
          <leafValues>-0.0891219899 0.097691521</leafValues></_>
        <_>
          <internalNodes>0 -1 768 -0.000727716775</internalNodes>
          <leafValues>0.112099633 -0.0813882798</leafValues></_>
        <_>
          <internalNodes>0 -1 736 0.000312619319</internalNodes>
          <leafValues>0.0521463342 -0.168088883</leafValues></_>
        <_>
          <internalNodes>0 -1 769 0.00242845761</internalNodes>
          <leafValues>-0.0645239428 0.14503406</leafValues></_>
        <_>
          <internalNodes>0 -1 770 0.0101928003</internalNodes>
          <leafValues>0.0187807474 -0.455998451</leafValues></_>
        <_>
          <internalNodes>0 -1 771 -0.0054433113</internalNodes>
          <leafValues>0.177497402 -0.0485861264</leafValues></_>
        <_>
          <internalNodes>0 -1 772 0.000771419844</internalNodes>
          <leafValues>0.0407090411 -0.211275786</leafValues></_>
        <_>
          <internalNodes>0 -1 773 0.00376528734</internalNodes>
          <leafValues>-0.0789375082 0.111767828</leafValues></_>
        <_>
          <internalNodes>0 -1 774 -0.0265484266</internalNodes>
          <leafValues>-0.843898892 0.00956656877</leafValues></_>
        <_>
          <internalNodes>0 -1 775 -0.0601639152</internalNodes>
          <leafValues>0.012871528 -0.527997077</leafValues></_>
        <_>
          <internalNodes>0 -1 776 0.000414257025</internalNodes>
          <leafValues>0.0398700498 -0.191455245</leafValues></_>
        <_>
          <internalNodes>0 -1 777 0.152200595</internalNodes>
          <leafValues>0.0145611074 -0.529464066</leafValues></_>
        <_>
          <internalNodes>0 -1 778 -0.00124493765</internalNodes>
          <leafValues>0.100528128 -0.0796728209</leafValues></_>
        <_>
          <internalNodes>0 -1 779 0.00700343493</internalNodes>
          <leafValues>-0.0622484721 0.132894382</leafValues></_>
        <_>
          <internalNodes>0 -1 780 -0.261691272</internalNodes>
          <leafValues>0.197979987 -0.0445517786</leafValues></_>
        <_>
          <internalNodes>0 -1 781 0.00131126959</internalNodes>
          <leafValues>-0.0760850161 0.115089111</leafValues></_>
        <_>
          <internalNodes>0 -1 782 -0.00050964707</internalNodes>
          <leafValues>-0.0759682283 0.105498865</leafValues></_>
        <_>
          <internalNodes>0 -1 783 -0.0176803581</internalNodes>
          <leafValues>-0.0312177967 0.264252573</leafValues></_>
        <_>
          <internalNodes>0 -1 784 -0.00034474826</internalNodes>
          <leafValues>0.0134548526 -0.647959113</leafValues></_>
        <_>
          <internalNodes>0 -1 785 -0.117365196</internalNodes>
          <leafValues>-0.428325415 0.0163684227</leafValues></_>
        <_>
          <internalNodes>0 -1 786 -0.0946376771</internalNodes>
          <leafValues>0.632738233 -0.0130188838</leafValues></_>
        <_>
          <internalNodes>0 -1 787 -0.00194087089</internalNodes>
          <leafValues>0.172721267 -0.0427416191</leafValues></_>
        <_>
          <internalNodes>0 -1 788 0.00453707576</internalNodes>
          <leafValues>-0.0876537263 0.095490396</leafValues></_>
        <_>
          <internalNodes>0 -1 789 0.00318249618</internalNodes>
          <leafValues>-0.0481172577 0.170168996</leafValues></_>
        <_>
          <internalNodes>0 -1 790 0.217733651</internalNodes>
          <leafValues>0.0188649483 -0.424210906</leafValues></_>
        <_>
          <internalNodes>0 -1 791 -0.018239025</internalNodes>
          <leafValues>-0.0268958025 0.297218561</leafValues></_>
        <_>
          <internalNodes>0 -1 792 -0.225456923</internalNodes>
          <leafValues>0.143860191 -0.0537771471</leafValues></_>
        <_>
          <internalNodes>0 -1 793 0.0122907925</internalNodes>
          <leafValues>-0.0558780096 0.154170558</leafValues></_>
        <_>
          <internalNodes>0 -1 794 0.184885338</internalNodes>
          <leafValues>0.0129117751 -0.682514668</leafValues></_>
        <_>
          <internalNodes>0 -1 795 -5.75957965e-05</internalNodes>
          <leafValues>-0.135014817 0.0589207299</leafValues></_>
        <_>
          <internalNodes>0 -1 795 2.84691596e-05</internalNodes>
          <leafValues>0.058730375 -0.149436608</leafValues></_>
        <_>
          <internalNodes>0 -1 796 -0.044019267</internalNodes>
          <leafValues>0.396089882 -0.0212274212</leafValues></_>
        <_>
          <internalNodes>0 -1 797 0.00184206571</internalNodes>
          <leafValues>-0.0417427532 0.187013596</leafValues></_>
        <_>
          <internalNodes>0 -1 798 0.0238725469</internalNodes>
          <leafValues>-0.0592933483 0.137978047</leafValues></_>
        <_>
          <internalNodes>0 -1 799 0.000276021397</internalNodes>
          <leafValues>-0.0702693388 0.12446145</leafValues></_>
        <_>
          <internalNodes>0 -1 800 -0.0376876108</internalNodes>
          <leafValues>-0.501696706 0.0171850715</leafValues></_>
        <_>
          <internalNodes>0 -1 801 -0.0157870911</internalNodes>
          <leafValues>-0.549545348 0.0123446137</leafValues></_>
        <_>
          <internalNodes>0 -1 802 -0.000916371588</internalNodes>
          <leafValues>0.14342621 -0.0528319962</leafValues></_>
        <_>
          <internalNodes>0 -1 803 0.104020827</internalNodes>
          <leafValues>-0.0230438206 0.328970909</leafValues></_>
        <_>
          <internalNodes>0 -1 804 0.0466554537</internalNodes>
          <leafValues>0.0345654339 -0.216604605</leafValues></_>
        <_>
          <internalNodes>0 -1 805 -0.00062607968</internalNodes>
          <leafValues>-0.198416591 0.0381730609</leafValues></_>
        <_>
          <internalNodes>0 -1 806 0.000930188922</internalNodes>
          <leafValues>-0.0627890676 0.128185764</leafValues></_>
        <_>
          <internalNodes>0 -1 807 -0.000608440605</internalNodes>
          <leafValues>0.103791818 -0.0710854083</leafValues></_>
        <_>
          <internalNodes>0 -1 808 -0.0236185454</internalNodes>
          <leafValues>-0.729518712 0.0106345192</leafValues></_>
        <_>
          <internalNodes>0 -1 809 -0.0831204951</internalNodes>
          <leafValues>-0.848544419 0.00661769835</leafValues></_>
        <_>
          <internalNodes>0 -1 810 0.0589775667</internalNodes>
          <leafValues>0.00656448724 -0.833160222</leafValues></_>
        <_>
          <internalNodes>0 -1 811 0.00253240135</internalNodes>
          <leafValues>-0.0741894096 0.100417808</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.22743702</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 812 -0.0450976305</internalNodes>
          <leafValues>0.222480431 -0.272790015</leafValues></_>
        <_>
          <internalNodes>0 -1 813 -0.000215948792</internalNodes>
          <leafValues>0.0912796482 -0.231472984</leafValues></_>
        <_>
          <internalNodes>0 -1 814 -0.0617396086</internalNodes>
          <leafValues>0.421948284 -0.0426870547</leafValues></_>
        <_>
          <internalNodes>0 -1 815 0</internalNodes>
          <leafValues>0.107949078 -0.15802516</leafValues></_>
        <_>
          <internalNodes>0 -1 816 -0.024021741</internalNodes>
          <leafValues>0.341059417 -0.0469686389</leafValues></_>
        <_>
          <internalNodes>0 -1 817 0.011843618</internalNodes>
          <leafValues>-0.0510828197 0.304846227</leafValues></_>
        <_>
          <internalNodes>0 -1 818 -0.00431257021</internalNodes>
          <leafValues>0.152199596 -0.113883227</leafValues></_>
        <_>
          <internalNodes>0 -1 819 -0.10358049</internalNodes>
          <leafValues>-0.111937314 0.139666542</leafValues></_>
        <_>
          <internalNodes>0 -1 820 -0.0567254871</internalNodes>
          <leafValues>0.380915076 -0.0444348566</leafValues></_>
        <_>
          <internalNodes>0 -1 821 -0.0013904887</internalNodes>
          <leafValues>0.0355255082 -0.476047784</leafValues></_>
        <_>
          <internalNodes>0 -1 822 0.00313330512</internalNodes>
          <leafValues>-0.114778101 0.130893692</leafValues></_>
        <_>
          <internalNodes>0 -1 823 -0.00574578717</internalNodes>
          <leafValues>0.0694800913 -0.198830977</leafValues></_>
        <_>
          <internalNodes>0 -1 824 -0.00191893592</internalNodes>
          <leafValues>0.175090373 -0.0886379778</leafValues></_>
        <_>
          <internalNodes>0 -1 825 0.000200698618</internalNodes>
          <leafValues>0.0446683727 -0.306189388</leafValues></_>
        <_>
          <internalNodes>0 -1 826 -7.93136642e-05</internalNodes>
          <leafValues>-0.0213881098 0.627912283</leafValues></_>
        <_>
          <internalNodes>0 -1 827 -0.26309979</internalNodes>
          <leafValues>0.74720633 -0.0130439773</leafValues></_>
        <_>
          <internalNodes>0 -1 828 -0.00357450079</internalNodes>
          <leafValues>0.167297304 -0.0749207288</leafValues></_>
        <_>
          <internalNodes>0 -1 829 -0.068530865</internalNodes>
          <leafValues>-0.0969712213 0.127618149</leafValues></_>
        <_>
          <internalNodes>0 -1 830 0.000107515763</internalNodes>
          <leafValues>0.0598951802 -0.188803494</leafValues></_>
        <_>
          <internalNodes>0 -1 831 -0.238778412</internalNodes>
          <leafValues>-0.529820859 0.0220272969</leafValues></_>
        <_>
          <internalNodes>0 -1 832 -0.000983138569</internalNodes>
          <leafValues>0.141489848 -0.078277126</leafValues></_>
        <_>
          <internalNodes>0 -1 833 -0.00990352128</internalNodes>
          <leafValues>0.0328202993 -0.338114321</leafValues></_>
        <_>
          <internalNodes>0 -1 834 -0.00192395283</internalNodes>
          <leafValues>0.172857016 -0.0671979263</leafValues></_>
        <_>
          <internalNodes>0 -1 835 0.0206501447</internalNodes>
          <leafValues>0.0222972091 -0.5070346</leafValues></_>
        <_>
          <internalNodes>0 -1 836 0.00314789102</internalNodes>
          <leafValues>-0.0130875809 0.863078177</leafValues></_>
        <_>
          <internalNodes>0 -1 837 -0.250546575</internalNodes>
          <leafValues>0.629621983 -0.0128481593</leafValues></_>
        <_>
          <internalNodes>0 -1 838 -8.9060617e-05</internalNodes>
          <leafValues>0.11449872 -0.096955061</leafValues></_>
        <_>
          <internalNodes>0 -1 839 0.000141499215</internalNodes>
          <leafValues>0.0538182817 -0.191758245</leafValues></_>
        <_>
          <internalNodes>0 -1 840 0.0765454024</internalNodes>
          <leafValues>-0.0326120704 0.325079948</leafValues></_>
        <_>
          <internalNodes>0 -1 841 0.00119711831</internalNodes>
          <leafValues>-0.0653546825 0.149828807</leafValues></_>
        <_>
          <internalNodes>0 -1 825 -0.000365841232</internalNodes>
          <leafValues>-0.28358233 0.0379802175</leafValues></_>
        <_>
          <internalNodes>0 -1 842 0.0838995576</internalNodes>
          <leafValues>-0.0352899842 0.308532804</leafValues></_>
        <_>
          <internalNodes>0 -1 843 0.000573886675</internalNodes>
          <leafValues>0.0348119624 -0.304272294</leafValues></_>
        <_>
          <internalNodes>0 -1 844 -0.0247291625</internalNodes>
          <leafValues>-0.505992353 0.0174317695</leafValues></_>
        <_>
          <internalNodes>0 -1 845 -0.022374589</internalNodes>
          <leafValues>0.0965245292 -0.0989364833</leafValues></_>
        <_>
          <internalNodes>0 -1 846 -0.00226144772</internalNodes>
          <leafValues>0.135913759 -0.0799543262</leafValues></_>
        <_>
          <internalNodes>0 -1 847 -0.247605562</internalNodes>
          <leafValues>0.255566716 -0.0357181095</leafValues></_>
        <_>
          <internalNodes>0 -1 848 0.147126108</internalNodes>
          <leafValues>-0.013365062 0.667163014</leafValues></_>
        <_>
          <internalNodes>0 -1 849 -0.000767178426</internalNodes>
          <leafValues>0.0160507131 -0.676400006</leafValues></_>
        <_>
          <internalNodes>0 -1 850 0.00950331334</internalNodes>
          <leafValues>-0.0750233009 0.134168684</leafValues></_>
        <_>
          <internalNodes>0 -1 851 -0.227877915</internalNodes>
          <leafValues>0.216613606 -0.0449207351</leafValues></_>
        <_>
          <internalNodes>0 -1 852 -0.0501285456</internalNodes>
          <leafValues>-0.314422041 0.0322515108</leafValues></_>
        <_>
          <internalNodes>0 -1 853 -0.0111798681</internalNodes>
          <leafValues>0.162583858 -0.0615950748</leafValues></_>
        <_>
          <internalNodes>0 -1 854 -0.0205246843</internalNodes>
          <leafValues>0.453787357 -0.0189084429</leafValues></_>
        <_>
          <internalNodes>0 -1 855 -0.0134333894</internalNodes>
          <leafValues>-0.0285003651 0.318209141</leafValues></_>
        <_>
          <internalNodes>0 -1 856 -0.0117777064</internalNodes>
          <leafValues>0.0117184529 -0.885776043</leafValues></_>
        <_>
          <internalNodes>0 -1 857 -0.0412143469</internalNodes>
          <leafValues>-0.788962483 0.00843958277</leafValues></_>
        <_>
          <internalNodes>0 -1 858 -9.50071626e-05</internalNodes>
          <leafValues>0.0530797318 -0.150445044</leafValues></_>
        <_>
          <internalNodes>0 -1 846 0.00443448359</internalNodes>
          <leafValues>-0.0212489851 0.381960809</leafValues></_>
        <_>
          <internalNodes>0 -1 859 -0.0328868777</internalNodes>
          <leafValues>0.0188554712 -0.461870849</leafValues></_>
        <_>
          <internalNodes>0 -1 860 0.00188277394</internalNodes>
          <leafValues>-0.0389158353 0.212026268</leafValues></_>
        <_>
          <internalNodes>0 -1 861 0.148356616</internalNodes>
          <leafValues>0.0106468732 -0.839042425</leafValues></_>
        <_>
          <internalNodes>0 -1 862 -0.000758046284</internalNodes>
          <leafValues>-0.0144116217 0.66859293</leafValues></_>
        <_>
          <internalNodes>0 -1 863 -0.000371079659</internalNodes>
          <leafValues>0.121389031 -0.0664779916</leafValues></_>
        <_>
          <internalNodes>0 -1 864 2.67101077e-05</internalNodes>
          <leafValues>0.0594774447 -0.139862776</leafValues></_>
        <_>
          <internalNodes>0 -1 865 -0.0395082757</internalNodes>
          <leafValues>-0.133398339 0.0641535074</leafValues></_>
        <_>
          <internalNodes>0 -1 866 -0.0047900565</internalNodes>
          <leafValues>0.166013092 -0.0544477217</leafValues></_>
        <_>
          <internalNodes>0 -1 867 0.000139615411</internalNodes>
          <leafValues>0.0509365015 -0.169882342</leafValues></_>
        <_>
          <internalNodes>0 -1 868 0.00194290385</internalNodes>
          <leafValues>-0.0840004981 0.0989926159</leafValues></_>
        <_>
          <internalNodes>0 -1 869 -0.0236463174</internalNodes>
          <leafValues>-0.808947504 0.00987958349</leafValues></_>
        <_>
          <internalNodes>0 -1 870 -0.0443832278</internalNodes>
          <leafValues>0.67739439 -0.0136070652</leafValues></_>
        <_>
          <internalNodes>0 -1 871 -0.10615766</internalNodes>
          <leafValues>0.379851788 -0.0189064611</leafValues></_>
        <_>
          <internalNodes>0 -1 872 -0.331673324</internalNodes>
          <leafValues>0.418926626 -0.0178532675</leafValues></_>
        <_>
          <internalNodes>0 -1 873 -0.0320303552</internalNodes>
          <leafValues>0.218967199 -0.0391185768</leafValues></_>
        <_>
          <internalNodes>0 -1 874 -0.00296637556</internalNodes>
          <leafValues>0.0916629061 -0.116457559</leafValues></_>
        <_>
          <internalNodes>0 -1 875 -0.0340954997</internalNodes>
          <leafValues>-0.0200369079 0.456760645</leafValues></_>
        <_>
          <internalNodes>0 -1 876 0.00138222484</internalNodes>
          <leafValues>-0.0938252807 0.0983255878</leafValues></_>
        <_>
          <internalNodes>0 -1 877 -0.0890543237</internalNodes>
          <leafValues>0.255192846 -0.030773446</leafValues></_>
        <_>
          <internalNodes>0 -1 878 -0.0332476012</internalNodes>
          <leafValues>0.364929229 -0.0223118272</leafValues></_>
        <_>
          <internalNodes>0 -1 879 0.0251654424</internalNodes>
          <leafValues>0.0106237959 -0.792337298</leafValues></_>
        <_>
          <internalNodes>0 -1 880 0.0672249198</internalNodes>
          <leafValues>0.0213273671 -0.322056323</leafValues></_>
        <_>
          <internalNodes>0 -1 881 -0.0600086227</internalNodes>
          <leafValues>-0.0807763636 0.0958190337</leafValues></_>
        <_>
          <internalNodes>0 -1 882 0.274016678</internalNodes>
          <leafValues>-0.0466638878 0.181436926</leafValues></_>
        <_>
          <internalNodes>0 -1 883 -0.000666364969</internalNodes>
          <leafValues>0.0119734928 -0.657340884</leafValues></_>
        <_>
          <internalNodes>0 -1 884 0.00334258866</internalNodes>
          <leafValues>0.00738533353 -0.786313534</leafValues></_>
        <_>
          <internalNodes>0 -1 885 -0.0108393095</internalNodes>
          <leafValues>0.234197319 -0.0333011076</leafValues></_>
        <_>
          <internalNodes>0 -1 886 2.84893358e-05</internalNodes>
          <leafValues>0.0561418049 -0.140713796</leafValues></_>
        <_>
          <internalNodes>0 -1 887 0.000970836729</internalNodes>
          <leafValues>-0.056194108 0.148731038</leafValues></_>
        <_>
          <internalNodes>0 -1 888 -0.00298234913</internalNodes>
          <leafValues>0.0959346741 -0.0813707784</leafValues></_>
        <_>
          <internalNodes>0 -1 889 -0.000240755922</internalNodes>
          <leafValues>-0.191065133 0.0383650176</leafValues></_>
        <_>
          <internalNodes>0 -1 890 -0.00105001498</internalNodes>
          <leafValues>0.0968654379 -0.077926144</leafValues></_>
        <_>
          <internalNodes>0 -1 891 0.0603448078</internalNodes>
          <leafValues>-0.0146904839 0.513024211</leafValues></_>
        <_>
          <internalNodes>0 -1 892 -0.0127853286</internalNodes>
          <leafValues>0.27515614 -0.0265390351</leafValues></_>
        <_>
          <internalNodes>0 -1 893 0.000769879087</internalNodes>
          <leafValues>-0.0613111183 0.115028642</leafValues></_>
        <_>
          <internalNodes>0 -1 894 0.00737327244</internalNodes>
          <leafValues>0.0146986945 -0.571627021</leafValues></_>
        <_>
          <internalNodes>0 -1 895 -0.138167739</internalNodes>
          <leafValues>-0.578953803 0.0114005962</leafValues></_>
        <_>
          <internalNodes>0 -1 896 -0.0619533509</internalNodes>
          <leafValues>0.290035933 -0.0279095378</leafValues></_>
        <_>
          <internalNodes>0 -1 897 -0.025671659</internalNodes>
          <leafValues>-0.0596341565 0.131403252</leafValues></_>
        <_>
          <internalNodes>0 -1 898 -0.267082453</internalNodes>
          <leafValues>0.137567803 -0.0702048019</leafValues></_>
        <_>
          <internalNodes>0 -1 899 -0.00626281323</internalNodes>
          <leafValues>0.119340226 -0.072334446</leafValues></_>
        <_>
          <internalNodes>0 -1 867 -0.000186067307</internalNodes>
          <leafValues>-0.204862639 0.048186712</leafValues></_>
        <_>
          <internalNodes>0 -1 900 3.88719563e-05</internalNodes>
          <leafValues>0.055890739 -0.133893117</leafValues></_>
        <_>
          <internalNodes>0 -1 901 0.00462471694</internalNodes>
          <leafValues>-0.0489150211 0.159276351</leafValues></_>
        <_>
          <internalNodes>0 -1 902 2.72545149e-05</internalNodes>
          <leafValues>0.065129824 -0.123138413</leafValues></_>
        <_>
          <internalNodes>0 -1 903 -0.00366304512</internalNodes>
          <leafValues>0.0953652486 -0.074260354</leafValues></_>
        <_>
          <internalNodes>0 -1 904 -0.0603969619</internalNodes>
          <leafValues>0.215429232 -0.0395858474</leafValues></_>
        <_>
          <internalNodes>0 -1 905 0.0993075669</internalNodes>
          <leafValues>0.0159512628 -0.529792428</leafValues></_>
        <_>
          <internalNodes>0 -1 906 -0.769854546</internalNodes>
          <leafValues>-0.652930081 0.0115530565</leafValues></_>
        <_>
          <internalNodes>0 -1 907 -0.0254334137</internalNodes>
          <leafValues>-0.439971209 0.0138370898</leafValues></_>
        <_>
          <internalNodes>0 -1 908 -0.00162928877</internalNodes>
          <leafValues>0.0108964229 -0.588101089</leafValues></_>
        <_>
          <internalNodes>0 -1 909 -0.000139341748</internalNodes>
          <leafValues>-0.0130030736 0.623339355</leafValues></_>
        <_>
          <internalNodes>0 -1 910 -0.0269249957</internalNodes>
          <leafValues>0.296191007 -0.0231119283</leafValues></_>
        <_>
          <internalNodes>0 -1 911 -9.57761076e-05</internalNodes>
          <leafValues>0.0655742362 -0.113250762</leafValues></_>
        <_>
          <internalNodes>0 -1 912 0.000743113982</internalNodes>
          <leafValues>0.0213251486 -0.35101828</leafValues></_>
        <_>
          <internalNodes>0 -1 913 -0.0469685793</internalNodes>
          <leafValues>-0.0343593806 0.211142153</leafValues></_>
        <_>
          <internalNodes>0 -1 914 -0.00155664049</internalNodes>
          <leafValues>0.0113509549 -0.718132198</leafValues></_>
        <_>
          <internalNodes>0 -1 915 -0.00849971548</internalNodes>
          <leafValues>0.319074959 -0.0241631214</leafValues></_>
        <_>
          <internalNodes>0 -1 912 -0.000652578019</internalNodes>
          <leafValues>-0.226947844 0.0333989672</leafValues></_>
        <_>
          <internalNodes>0 -1 916 -0.00327146472</internalNodes>
          <leafValues>0.165100321 -0.0414478406</leafValues></_>
        <_>
          <internalNodes>0 -1 917 -0.00726525439</internalNodes>
          <leafValues>-0.723002553 0.00982415304</leafValues></_>
        <_>
          <internalNodes>0 -1 918 0.000410687266</internalNodes>
          <leafValues>-0.073022224 0.0920090973</leafValues></_>
        <_>
          <internalNodes>0 -1 866 0.00475117005</internalNodes>
          <leafValues>-0.0453615189 0.158194348</leafValues></_>
        <_>
          <internalNodes>0 -1 919 -4.48817118e-05</internalNodes>
          <leafValues>0.0867766291 -0.0863235369</leafValues></_>
        <_>
          <internalNodes>0 -1 920 -0.034706302</internalNodes>
          <leafValues>-0.762686431 0.00881981198</leafValues></_>
        <_>
          <internalNodes>0 -1 921 0.00102508813</internalNodes>
          <leafValues>0.0364327393 -0.176370189</leafValues></_>
        <_>
          <internalNodes>0 -1 922 -0.0837790817</internalNodes>
          <leafValues>0.663506091 -0.0099721048</leafValues></_>
        <_>
          <internalNodes>0 -1 923 0.00239612628</internalNodes>
          <leafValues>-0.0602971464 0.107552722</leafValues></_>
        <_>
          <internalNodes>0 -1 924 -0.0181302428</internalNodes>
          <leafValues>-0.0547041781 0.123340935</leafValues></_>
        <_>
          <internalNodes>0 -1 925 -0.0849395543</internalNodes>
          <leafValues>0.0980779007 -0.0899293497</leafValues></_>
        <_>
          <internalNodes>0 -1 926 -0.269480079</internalNodes>
          <leafValues>-0.0846588984 0.0946527496</leafValues></_>
        <_>
          <internalNodes>0 -1 927 -0.149999768</internalNodes>
          <leafValues>0.314460665 -0.0234622303</leafValues></_>
        <_>
          <internalNodes>0 -1 928 -0.00165401562</internalNodes>
          <leafValues>0.148692757 -0.0505036414</leafValues></_>
        <_>
          <internalNodes>0 -1 929 0.00277899578</internalNodes>
          <leafValues>-0.0752233192 0.0998313576</leafValues></_>
        <_>
          <internalNodes>0 -1 930 -0.023788685</internalNodes>
          <leafValues>0.185352221 -0.036990311</leafValues></_>
        <_>
          <internalNodes>0 -1 931 0.000523407711</internalNodes>
          <leafValues>-0.0647674352 0.11022795</leafValues></_>
        <_>
          <internalNodes>0 -1 932 -0.00575179188</internalNodes>
          <leafValues>0.0549099073 -0.133101791</leafValues></_>
        <_>
          <internalNodes>0 -1 933 0.0413202941</internalNodes>
          <leafValues>-0.0163233131 0.488065571</leafValues></_>
        <_>
          <internalNodes>0 -1 934 -0.0323877111</internalNodes>
          <leafValues>-0.0167404171 0.370734453</leafValues></_>
        <_>
          <internalNodes>0 -1 935 -0.0221292302</internalNodes>
          <leafValues>0.0346169174 -0.192773163</leafValues></_>
        <_>
          <internalNodes>0 -1 843 -0.000520862755</internalNodes>
          <leafValues>-0.220542014 0.0305222273</leafValues></_>
        <_>
          <internalNodes>0 -1 936 0.0523461439</internalNodes>
          <leafValues>0.00758469058 -0.871368408</leafValues></_>
        <_>
          <internalNodes>0 -1 937 -0.000420721743</internalNodes>
          <leafValues>0.140496969 -0.0477140509</leafValues></_>
        <_>
          <internalNodes>0 -1 938 -0.0113014933</internalNodes>
          <leafValues>-1 0.00687304093</leafValues></_>
        <_>
          <internalNodes>0 -1 939 -0.0105112605</internalNodes>
          <leafValues>0.233653158 -0.0294113271</leafValues></_>
        <_>
          <internalNodes>0 -1 830 -8.22073489e-05</internalNodes>
          <leafValues>-0.12915349 0.0485624708</leafValues></_>
        <_>
          <internalNodes>0 -1 940 -0.00228525698</internalNodes>
          <leafValues>0.123141423 -0.0603099726</leafValues></_>
        <_>
          <internalNodes>0 -1 941 0.00030596985</internalNodes>
          <leafValues>0.0624119192 -0.138757393</leafValues></_>
        <_>
          <internalNodes>0 -1 942 -0.0348605365</internalNodes>
          <leafValues>-0.0379230268 0.188310131</leafValues></_>
        <_>
          <internalNodes>0 -1 943 -0.0530352965</internalNodes>
          <leafValues>0.019517133 -0.3798168</leafValues></_>
        <_>
          <internalNodes>0 -1 886 0.000757155591</internalNodes>
          <leafValues>-0.0281531867 0.269795448</leafValues></_>
        <_>
          <internalNodes>0 -1 944 -0.0989812687</internalNodes>
          <leafValues>0.292092949 -0.0230838824</leafValues></_>
        <_>
          <internalNodes>0 -1 945 0.00635825004</internalNodes>
          <leafValues>-0.0808237121 0.112330869</leafValues></_>
        <_>
          <internalNodes>0 -1 946 -0.0131830843</internalNodes>
          <leafValues>-0.118426733 0.0590342358</leafValues></_>
        <_>
          <internalNodes>0 -1 947 0.0526684225</internalNodes>
          <leafValues>-0.0135281309 0.542401493</leafValues></_>
        <_>
          <internalNodes>0 -1 948 -0.0112993158</internalNodes>
          <leafValues>0.169732481 -0.0404075906</leafValues></_>
        <_>
          <internalNodes>0 -1 839 -0.000379114295</internalNodes>
          <leafValues>-0.21192646 0.0339532644</leafValues></_>
        <_>
          <internalNodes>0 -1 949 -0.000212205545</internalNodes>
          <leafValues>0.106084719 -0.0676043928</leafValues></_>
        <_>
          <internalNodes>0 -1 950 0.0502422415</internalNodes>
          <leafValues>0.023192795 -0.288090676</leafValues></_>
        <_>
          <internalNodes>0 -1 951 -0.135459393</internalNodes>
          <leafValues>-0.490467638 0.0130806407</leafValues></_>
        <_>
          <internalNodes>0 -1 952 0.111943617</internalNodes>
          <leafValues>-0.0170272049 0.410570115</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.16253388</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 953 0.0855009854</internalNodes>
          <leafValues>-0.198916689 0.171592683</leafValues></_>
        <_>
          <internalNodes>0 -1 954 0</internalNodes>
          <leafValues>0.163290769 -0.159285143</leafValues></_>
        <_>
          <internalNodes>0 -1 955 -0.000268259348</internalNodes>
          <leafValues>0.0809289664 -0.266548961</leafValues></_>
        <_>
          <internalNodes>0 -1 956 -0.277083218</internalNodes>
          <leafValues>-0.259924173 0.0598818064</leafValues></_>
        <_>
          <internalNodes>0 -1 957 -0.0514891148</internalNodes>
          <leafValues>0.317078233 -0.0517199114</leafValues></_>
        <_>
          <internalNodes>0 -1 958 -0.0508054942</internalNodes>
          <leafValues>0.480845124 -0.0312764496</leafValues></_>
        <_>
          <internalNodes>0 -1 959 -0.426715493</internalNodes>
          <leafValues>0.353436381 -0.0412769429</leafValues></_>
        <_>
          <internalNodes>0 -1 960 -0.00039192941</internalNodes>
          <leafValues>-0.0251147002 0.501043856</leafValues></_>
        <_>
          <internalNodes>0 -1 961 -0.0145418849</internalNodes>
          <leafValues>0.0225180611 -0.683712184</leafValues></_>
        <_>
          <internalNodes>0 -1 962 0</internalNodes>
          <leafValues>0.0882784724 -0.152028471</leafValues></_>
        <_>
          <internalNodes>0 -1 963 0.0186111871</internalNodes>
          <leafValues>0.0235022027 -0.559599698</leafValues></_>
        <_>
          <internalNodes>0 -1 964 0.00376050826</internalNodes>
          <leafValues>-0.0833473876 0.162732229</leafValues></_>
        <_>
          <internalNodes>0 -1 965 2.85649148e-05</internalNodes>
          <leafValues>0.0719429255 -0.168005884</leafValues></_>
        <_>
          <internalNodes>0 -1 966 -0.00337911723</internalNodes>
          <leafValues>-0.0166487489 0.692490935</leafValues></_>
        <_>
          <internalNodes>0 -1 967 0.0194408409</internalNodes>
          <leafValues>0.0233395975 -0.578429282</leafValues></_>
        <_>
          <internalNodes>0 -1 968 -0.00712005235</internalNodes>
          <leafValues>0.228928834 -0.0508816764</leafValues></_>
        <_>
          <internalNodes>0 -1 969 0.00516370963</internalNodes>
          <leafValues>-0.0867231339 0.144645095</leafValues></_>
        <_>
          <internalNodes>0 -1 970 -0.00184886006</internalNodes>
          <leafValues>0.179820284 -0.0666997507</leafValues></_>
        <_>
          <internalNodes>0 -1 971 0.0321370438</internalNodes>
          <leafValues>-0.046250578 0.233194172</leafValues></_>
        <_>
          <internalNodes>0 -1 972 0.000524692237</internalNodes>
          <leafValues>-0.0151432585 0.699882507</leafValues></_>
        <_>
          <internalNodes>0 -1 973 -0.00264172978</internalNodes>
          <leafValues>0.324807703 -0.0295948125</leafValues></_>
        <_>
          <internalNodes>0 -1 974 -0.269811451</internalNodes>
          <leafValues>-0.1077144 0.108358212</leafValues></_>
        <_>
          <internalNodes>0 -1 975 -0.00476508122</internalNodes>
          <leafValues>-0.212480292 0.0558118187</leafValues></_>
        <_>
          <internalNodes>0 -1 976 -0.0608889759</internalNodes>
          <leafValues>0.0412672535 -0.264469534</leafValues></_>
        <_>
          <internalNodes>0 -1 977 -0.000309595838</internalNodes>
          <leafValues>0.0708292797 -0.151990905</leafValues></_>
        <_>
          <internalNodes>0 -1 978 -0.0700622573</internalNodes>
          <leafValues>-0.140699387 0.074344404</leafValues></_>
        <_>
          <internalNodes>0 -1 979 0.000572067103</internalNodes>
          <leafValues>-0.0967859626 0.11220029</leafValues></_>
        <_>
          <internalNodes>0 -1 954 -0.000519202324</internalNodes>
          <leafValues>-0.167447671 0.0621036068</leafValues></_>
        <_>
          <internalNodes>0 -1 980 3.38463287e-05</internalNodes>
          <leafValues>0.0710455105 -0.138336241</leafValues></_>
        <_>
          <internalNodes>0 -1 981 0.00719496747</internalNodes>
          <leafValues>-0.0801882222 0.122182831</leafValues></_>
        <_>
          <internalNodes>0 -1 982 -0.00562387332</internalNodes>
          <leafValues>-0.315771222 0.0308782235</leafValues></_>
        <_>
          <internalNodes>0 -1 983 -0.0271022599</internalNodes>
          <leafValues>-0.652782023 0.0139013985</leafValues></_>
        <_>
          <internalNodes>0 -1 984 -0.000304128131</internalNodes>
          <leafValues>-0.0216818657 0.488126397</leafValues></_>
        <_>
          <internalNodes>0 -1 985 -0.000889775343</internalNodes>
          <leafValues>0.0962690488 -0.094972983</leafValues></_>
        <_>
          <internalNodes>0 -1 986 -0.0280957799</internalNodes>
          <leafValues>0.0324945711 -0.279104233</leafValues></_>
        <_>
          <internalNodes>0 -1 987 -3.81159807e-05</internalNodes>
          <leafValues>-0.194773197 0.0487038866</leafValues></_>
        <_>
          <internalNodes>0 -1 988 -0.000488614431</internalNodes>
          <leafValues>0.100085795 -0.0860436559</leafValues></_>
        <_>
          <internalNodes>0 -1 987 3.36230951e-05</internalNodes>
          <leafValues>0.0546498559 -0.180194974</leafValues></_>
        <_>
          <internalNodes>0 -1 989 -0.305201709</internalNodes>
          <leafValues>-0.070671916 0.131642208</leafValues></_>
        <_>
          <internalNodes>0 -1 990 0.00299051986</internalNodes>
          <leafValues>-0.0822639614 0.133377075</leafValues></_>
        <_>
          <internalNodes>0 -1 991 0.00119521096</internalNodes>
          <leafValues>-0.0608305708 0.167843655</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -1.19821889e-05</internalNodes>
          <leafValues>0.124485292 -0.0795450434</leafValues></_>
        <_>
          <internalNodes>0 -1 993 -0.087412715</internalNodes>
          <leafValues>0.0226232223 -0.428225487</leafValues></_>
        <_>
          <internalNodes>0 -1 994 0.0703955963</internalNodes>
          <leafValues>-0.0197085906 0.530421674</leafValues></_>
        <_>
          <internalNodes>0 -1 995 -0.00137809862</internalNodes>
          <leafValues>0.0140763009 -0.70675528</leafValues></_>
        <_>
          <internalNodes>0 -1 996 -0.102241486</internalNodes>
          <leafValues>-0.709422886 0.0099561885</leafValues></_>
        <_>
          <internalNodes>0 -1 997 0.00289564324</internalNodes>
          <leafValues>-0.0600398742 0.150722474</leafValues></_>
        <_>
          <internalNodes>0 -1 998 -0.00122288079</internalNodes>
          <leafValues>0.131586611 -0.0668589622</leafValues></_>
        <_>
          <internalNodes>0 -1 999 0.000659980229</internalNodes>
          <leafValues>-0.0789951682 0.117688447</leafValues></_>
        <_>
          <internalNodes>0 -1 1000 -0.229638934</internalNodes>
          <leafValues>0.374810427 -0.0254593361</leafValues></_>
        <_>
          <internalNodes>0 -1 1001 -0.173355594</internalNodes>
          <leafValues>-0.0915918276 0.109830111</leafValues></_>
        <_>
          <internalNodes>0 -1 1002 0.0223506987</internalNodes>
          <leafValues>-0.0142270708 0.666296005</leafValues></_>
        <_>
          <internalNodes>0 -1 1003 0.0118994107</internalNodes>
          <leafValues>-0.0212702695 0.347653508</leafValues></_>
        <_>
          <internalNodes>0 -1 1004 -0.0594477654</internalNodes>
          <leafValues>0.447590858 -0.0182544962</leafValues></_>
        <_>
          <internalNodes>0 -1 1005 0.0378709584</internalNodes>
          <leafValues>0.030623557 -0.261496246</leafValues></_>
        <_>
          <internalNodes>0 -1 1006 -0.00191600434</internalNodes>
          <leafValues>0.233193278 -0.0396658815</leafValues></_>
        <_>
          <internalNodes>0 -1 1007 0.0180084407</internalNodes>
          <leafValues>0.0628734827 -0.136202201</leafValues></_>
        <_>
          <internalNodes>0 -1 1008 -0.16114828</internalNodes>
          <leafValues>0.209548146 -0.039609883</leafValues></_>
        <_>
          <internalNodes>0 -1 1009 0.00292740203</internalNodes>
          <leafValues>-0.0693800822 0.112343572</leafValues></_>
        <_>
          <internalNodes>0 -1 1010 -0.00514946505</internalNodes>
          <leafValues>0.142073691 -0.0616313815</leafValues></_>
        <_>
          <internalNodes>0 -1 1011 -0.033036828</internalNodes>
          <leafValues>-0.645354331 0.0121898316</leafValues></_>
        <_>
          <internalNodes>0 -1 1012 -0.145878136</internalNodes>
          <leafValues>-0.385479212 0.0164174549</leafValues></_>
        <_>
          <internalNodes>0 -1 1013 0.0148539189</internalNodes>
          <leafValues>-0.0208141096 0.375955373</leafValues></_>
        <_>
          <internalNodes>0 -1 1014 -9.54057759e-05</internalNodes>
          <leafValues>0.0556770936 -0.12914291</leafValues></_>
        <_>
          <internalNodes>0 -1 1015 -0.00999000855</internalNodes>
          <leafValues>0.0292097516 -0.270086139</leafValues></_>
        <_>
          <internalNodes>0 -1 1016 -0.0452987328</internalNodes>
          <leafValues>-0.0198786352 0.360733777</leafValues></_>
        <_>
          <internalNodes>0 -1 1017 0.00116373284</internalNodes>
          <leafValues>-0.0667767897 0.11449945</leafValues></_>
        <_>
          <internalNodes>0 -1 1018 0.0337377526</internalNodes>
          <leafValues>0.0168729201 -0.444663316</leafValues></_>
        <_>
          <internalNodes>0 -1 1019 0.032938987</internalNodes>
          <leafValues>-0.0196729228 0.376775235</leafValues></_>
        <_>
          <internalNodes>0 -1 1020 -0.00326394802</internalNodes>
          <leafValues>-0.0822888687 0.0870749354</leafValues></_>
        <_>
          <internalNodes>0 -1 1021 0.0599474683</internalNodes>
          <leafValues>-0.031562876 0.245774597</leafValues></_>
        <_>
          <internalNodes>0 -1 1022 -0.00275286171</internalNodes>
          <leafValues>0.0137288617 -0.584352851</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 -0.23808834</internalNodes>
          <leafValues>0.721769094 -0.0116610732</leafValues></_>
        <_>
          <internalNodes>0 -1 1024 0.00776628964</internalNodes>
          <leafValues>-0.0147782955 0.448037893</leafValues></_>
        <_>
          <internalNodes>0 -1 1025 0.000363078318</internalNodes>
          <leafValues>0.0327583738 -0.239022195</leafValues></_>
        <_>
          <internalNodes>0 -1 1026 -0.0592168793</internalNodes>
          <leafValues>0.340746999 -0.022980025</leafValues></_>
        <_>
          <internalNodes>0 -1 1023 0.0217368752</internalNodes>
          <leafValues>0.0360743776 -0.231309697</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 2.8559627e-05</internalNodes>
          <leafValues>0.0565022826 -0.128422141</leafValues></_>
        <_>
          <internalNodes>0 -1 1028 -0.00551984739</internalNodes>
          <leafValues>0.180060312 -0.0470338687</leafValues></_>
        <_>
          <internalNodes>0 -1 1029 -0.0382648595</internalNodes>
          <leafValues>0.31487757 -0.0251692161</leafValues></_>
        <_>
          <internalNodes>0 -1 1030 0.00479865307</internalNodes>
          <leafValues>-0.0540220812 0.129936859</leafValues></_>
        <_>
          <internalNodes>0 -1 992 -0.000723663135</internalNodes>
          <leafValues>-0.20405741 0.0372047685</leafValues></_>
        <_>
          <internalNodes>0 -1 1031 -0.000302388857</internalNodes>
          <leafValues>0.0748274997 -0.0897604525</leafValues></_>
        <_>
          <internalNodes>0 -1 1032 -0.0177230295</internalNodes>
          <leafValues>0.185758203 -0.0423202962</leafValues></_>
        <_>
          <internalNodes>0 -1 1033 -0.00284978189</internalNodes>
          <leafValues>0.162714332 -0.0529507734</leafValues></_>
        <_>
          <internalNodes>0 -1 1034 -0.0839739814</internalNodes>
          <leafValues>-0.0558248423 0.127912462</leafValues></_>
        <_>
          <internalNodes>0 -1 1035 0.00167357503</internalNodes>
          <leafValues>-0.0807476267 0.0929349959</leafValues></_>
        <_>
          <internalNodes>0 -1 1036 -0.0154959392</internalNodes>
          <leafValues>0.0106285168 -0.642802</leafValues></_>
        <_>
          <internalNodes>0 -1 1037 0.0168297421</internalNodes>
          <leafValues>0.0094034439 -0.63882935</leafValues></_>
        <_>
          <internalNodes>0 -1 1038 -0.0890339911</internalNodes>
          <leafValues>0.275452465 -0.0257528517</leafValues></_>
        <_>
          <internalNodes>0 -1 1039 0.00220572297</internalNodes>
          <leafValues>-0.0805717036 0.107177407</leafValues></_>
        <_>
          <internalNodes>0 -1 1040 -0.0651136339</internalNodes>
          <leafValues>-0.625258923 0.0106692696</leafValues></_>
        <_>
          <internalNodes>0 -1 1041 0.0443965048</internalNodes>
          <leafValues>-0.0281193443 0.304276198</leafValues></_>
        <_>
          <internalNodes>0 -1 1042 -0.0222428963</internalNodes>
          <leafValues>-0.358146876 0.0216023773</leafValues></_>
        <_>
          <internalNodes>0 -1 1043 -0.00026646984</internalNodes>
          <leafValues>-0.155648857 0.0415186211</leafValues></_>
        <_>
          <internalNodes>0 -1 1044 -0.00241460628</internalNodes>
          <leafValues>0.134353161 -0.0513134226</leafValues></_>
        <_>
          <internalNodes>0 -1 1045 -0.0209746957</internalNodes>
          <leafValues>-0.685600638 0.00963713974</leafValues></_>
        <_>
          <internalNodes>0 -1 1046 -0.80834651</internalNodes>
          <leafValues>0.659427881 -0.0139824236</leafValues></_>
        <_>
          <internalNodes>0 -1 1047 -0.156592786</internalNodes>
          <leafValues>-0.524527311 0.0143221496</leafValues></_>
        <_>
          <internalNodes>0 -1 1048 0.0060835178</internalNodes>
          <leafValues>-0.0428257771 0.168388948</leafValues></_>
        <_>
          <internalNodes>0 -1 1049 -0.141516</internalNodes>
          <leafValues>0.368777633 -0.0202813689</leafValues></_>
        <_>
          <internalNodes>0 -1 1050 -0.0432979651</internalNodes>
          <leafValues>-0.0343576036 0.203551605</leafValues></_>
        <_>
          <internalNodes>0 -1 1051 -0.00931521412</internalNodes>
          <leafValues>0.0318168104 -0.254751951</leafValues></_>
        <_>
          <internalNodes>0 -1 1052 0.0532190688</internalNodes>
          <leafValues>0.013675265 -0.508296132</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.00221613166</internalNodes>
          <leafValues>0.120818123 -0.0594974346</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 0.00113646872</internalNodes>
          <leafValues>-0.0772098899 0.135982707</leafValues></_>
        <_>
          <internalNodes>0 -1 1054 -0.000189408936</internalNodes>
          <leafValues>-0.150206476 0.0528340302</leafValues></_>
        <_>
          <internalNodes>0 -1 1053 -0.000204602402</internalNodes>
          <leafValues>0.100331239 -0.0796608627</leafValues></_>
        <_>
          <internalNodes>0 -1 1055 -0.438765585</internalNodes>
          <leafValues>0.311462194 -0.0238225218</leafValues></_>
        <_>
          <internalNodes>0 -1 1056 0.101770073</internalNodes>
          <leafValues>-0.00710085267 0.855089605</leafValues></_>
        <_>
          <internalNodes>0 -1 1057 0.00141651998</internalNodes>
          <leafValues>-0.0631772652 0.101268731</leafValues></_>
        <_>
          <internalNodes>0 -1 1058 0.102586567</internalNodes>
          <leafValues>0.0146866497 -0.451363027</leafValues></_>
        <_>
          <internalNodes>0 -1 1059 0.151609153</internalNodes>
          <leafValues>0.00687732687 -0.799254477</leafValues></_>
        <_>
          <internalNodes>0 -1 1060 0.000258769316</internalNodes>
          <leafValues>-0.0677492917 0.0977540463</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 -0.000178968621</internalNodes>
          <leafValues>-0.169623122 0.0453160107</leafValues></_>
        <_>
          <internalNodes>0 -1 1061 0.00018425539</internalNodes>
          <leafValues>0.0450271219 -0.175053239</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 -0.00635612756</internalNodes>
          <leafValues>0.145031169 -0.0613058805</leafValues></_>
        <_>
          <internalNodes>0 -1 1062 0.000949162408</internalNodes>
          <leafValues>-0.0786493421 0.101420604</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 -5.71054843e-05</internalNodes>
          <leafValues>-0.123970367 0.052625712</leafValues></_>
        <_>
          <internalNodes>0 -1 1063 5.4135955e-05</internalNodes>
          <leafValues>0.0627699345 -0.107215658</leafValues></_>
        <_>
          <internalNodes>0 -1 1064 -0.00383608462</internalNodes>
          <leafValues>-0.0753423274 0.098268643</leafValues></_>
        <_>
          <internalNodes>0 -1 1065 0.000822008587</internalNodes>
          <leafValues>-0.0698815957 0.0951098576</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 0.00178153068</internalNodes>
          <leafValues>-0.069029592 0.128757641</leafValues></_>
        <_>
          <internalNodes>0 -1 1067 -0.0469201729</internalNodes>
          <leafValues>0.39179194 -0.0168148782</leafValues></_>
        <_>
          <internalNodes>0 -1 1068 -0.0272252224</internalNodes>
          <leafValues>-0.715529025 0.00968361739</leafValues></_>
        <_>
          <internalNodes>0 -1 963 -0.0228183344</internalNodes>
          <leafValues>-0.497523963 0.0112753408</leafValues></_>
        <_>
          <internalNodes>0 -1 1069 -0.18542695</internalNodes>
          <leafValues>-0.641981125 0.0085779028</leafValues></_>
        <_>
          <internalNodes>0 -1 1066 -0.00302869081</internalNodes>
          <leafValues>0.106474802 -0.0589669198</leafValues></_>
        <_>
          <internalNodes>0 -1 1070 0.0103894947</internalNodes>
          <leafValues>0.0142788263 -0.457873672</leafValues></_>
        <_>
          <internalNodes>0 -1 1071 -0.114650458</internalNodes>
          <leafValues>-0.0189263187 0.351009458</leafValues></_>
        <_>
          <internalNodes>0 -1 1072 -0.0227725133</internalNodes>
          <leafValues>0.0387808718 -0.191632718</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 0.000455510977</internalNodes>
          <leafValues>0.0275179707 -0.230588987</leafValues></_>
        <_>
          <internalNodes>0 -1 1074 -0.0362071842</internalNodes>
          <leafValues>0.6053285 -0.0105214724</leafValues></_>
        <_>
          <internalNodes>0 -1 1075 0.0271016061</internalNodes>
          <leafValues>-0.0393150635 0.163459286</leafValues></_>
        <_>
          <internalNodes>0 -1 1076 -0.048547294</internalNodes>
          <leafValues>-0.278690219 0.026454635</leafValues></_>
        <_>
          <internalNodes>0 -1 1077 -0.241910085</internalNodes>
          <leafValues>0.298876673 -0.0251237657</leafValues></_>
        <_>
          <internalNodes>0 -1 1078 -0.273753941</internalNodes>
          <leafValues>-0.0571098253 0.114788681</leafValues></_>
        <_>
          <internalNodes>0 -1 1027 -0.00109095173</internalNodes>
          <leafValues>0.118791461 -0.0629377887</leafValues></_>
        <_>
          <internalNodes>0 -1 1079 1.34458005e-05</internalNodes>
          <leafValues>0.0608891398 -0.115449935</leafValues></_>
        <_>
          <internalNodes>0 -1 1080 0.0047962633</internalNodes>
          <leafValues>-0.0347107463 0.19697313</leafValues></_>
        <_>
          <internalNodes>0 -1 1081 0.0144617818</internalNodes>
          <leafValues>0.0331303515 -0.222995386</leafValues></_>
        <_>
          <internalNodes>0 -1 1082 -0.00941296481</internalNodes>
          <leafValues>0.175532237 -0.038053073</leafValues></_>
        <_>
          <internalNodes>0 -1 1083 -0.21084249</internalNodes>
          <leafValues>0.537926912 -0.01178448</leafValues></_>
        <_>
          <internalNodes>0 -1 1084 3.40605256e-05</internalNodes>
          <leafValues>-0.0852293447 0.0761993602</leafValues></_>
        <_>
          <internalNodes>0 -1 1085 0.00567626068</internalNodes>
          <leafValues>-0.0125790611 0.52657783</leafValues></_>
        <_>
          <internalNodes>0 -1 1086 0.019587528</internalNodes>
          <leafValues>-0.0411454588 0.15032728</leafValues></_>
        <_>
          <internalNodes>0 -1 1087 0.000971003552</internalNodes>
          <leafValues>-0.0317974649 0.215064734</leafValues></_>
        <_>
          <internalNodes>0 -1 1088 -0.109369949</internalNodes>
          <leafValues>0.295199394 -0.0226302501</leafValues></_>
        <_>
          <internalNodes>0 -1 1073 -8.77430648e-05</internalNodes>
          <leafValues>-0.161930203 0.0472787842</leafValues></_>
        <_>
          <internalNodes>0 -1 1089 -0.0329625756</internalNodes>
          <leafValues>-0.614991188 0.0105442125</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.20456767</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1090 -0.160182089</internalNodes>
          <leafValues>0.26996544 -0.168696627</leafValues></_>
        <_>
          <internalNodes>0 -1 1091 0.00808740221</internalNodes>
          <leafValues>-0.0524317846 0.375087202</leafValues></_>
        <_>
          <internalNodes>0 -1 1092 -0.000330740004</internalNodes>
          <leafValues>-0.0327428803 0.595995486</leafValues></_>
        <_>
          <internalNodes>0 -1 1093 -0.000431752822</internalNodes>
          <leafValues>0.141030937 -0.142250001</leafValues></_>
        <_>
          <internalNodes>0 -1 1094 -0.0104467021</internalNodes>
          <leafValues>0.533753932 -0.0348876305</leafValues></_>
        <_>
          <internalNodes>0 -1 1095 0.011429443</internalNodes>
          <leafValues>-0.0252526384 0.560839295</leafValues></_>
        <_>
          <internalNodes>0 -1 1096 -0.0160813164</internalNodes>
          <leafValues>0.0244910046 -0.703934729</leafValues></_>
        <_>
          <internalNodes>0 -1 1097 -0.00235475041</internalNodes>
          <leafValues>-0.0262644198 0.642539322</leafValues></_>
        <_>
          <internalNodes>0 -1 1098 0.00546783768</internalNodes>
          <leafValues>-0.0285910238 0.473465562</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 -0.000260971952</internalNodes>
          <leafValues>-0.368934274 0.0420869589</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 -6.55798867e-05</internalNodes>
          <leafValues>-0.218734935 0.0567539483</leafValues></_>
        <_>
          <internalNodes>0 -1 1101 0.00389269996</internalNodes>
          <leafValues>-0.0797163397 0.13781932</leafValues></_>
        <_>
          <internalNodes>0 -1 1102 -0.00619050674</internalNodes>
          <leafValues>0.280609071 -0.0381184742</leafValues></_>
        <_>
          <internalNodes>0 -1 1103 0.000301933789</internalNodes>
          <leafValues>0.0322141498 -0.360631108</leafValues></_>
        <_>
          <internalNodes>0 -1 1104 0.0227977391</internalNodes>
          <leafValues>0.0153521113 -0.642040491</leafValues></_>
        <_>
          <internalNodes>0 -1 1105 -0.000428851868</internalNodes>
          <leafValues>0.11635375 -0.0925110281</leafValues></_>
        <_>
          <internalNodes>0 -1 1106 -0.000659616315</internalNodes>
          <leafValues>-0.178734913 0.066947788</leafValues></_>
        <_>
          <internalNodes>0 -1 1107 0.000995599199</internalNodes>
          <leafValues>-0.0906946957 0.164907306</leafValues></_>
        <_>
          <internalNodes>0 -1 1108 -0.235916778</internalNodes>
          <leafValues>0.388684779 -0.0318499655</leafValues></_>
        <_>
          <internalNodes>0 -1 1109 0.000763299933</internalNodes>
          <leafValues>-0.0929478034 0.122103125</leafValues></_>
        <_>
          <internalNodes>0 -1 1110 -0.00169584085</internalNodes>
          <leafValues>0.11700169 -0.0960215479</leafValues></_>
        <_>
          <internalNodes>0 -1 1111 -0.00153762801</internalNodes>
          <leafValues>0.174691468 -0.0563628934</leafValues></_>
        <_>
          <internalNodes>0 -1 1112 0.00267678406</internalNodes>
          <leafValues>-0.0746380165 0.128062218</leafValues></_>
        <_>
          <internalNodes>0 -1 1113 0.0436049178</internalNodes>
          <leafValues>0.0220992602 -0.481420964</leafValues></_>
        <_>
          <internalNodes>0 -1 1114 -0.00180118007</internalNodes>
          <leafValues>0.0329109579 -0.282178819</leafValues></_>
        <_>
          <internalNodes>0 -1 1100 5.68849209e-05</internalNodes>
          <leafValues>0.0597023442 -0.169871718</leafValues></_>
        <_>
          <internalNodes>0 -1 1115 0.00187296188</internalNodes>
          <leafValues>-0.0855669007 0.113974996</leafValues></_>
        <_>
          <internalNodes>0 -1 1116 0</internalNodes>
          <leafValues>0.0726691857 -0.129204318</leafValues></_>
        <_>
          <internalNodes>0 -1 1117 0.0010045832</internalNodes>
          <leafValues>-0.0110596558 0.807246149</leafValues></_>
        <_>
          <internalNodes>0 -1 1118 0.00427059783</internalNodes>
          <leafValues>-0.0676026493 0.12401066</leafValues></_>
        <_>
          <internalNodes>0 -1 1119 -0.000804341282</internalNodes>
          <leafValues>0.150083587 -0.0733561441</leafValues></_>
        <_>
          <internalNodes>0 -1 1120 -0.0593596399</internalNodes>
          <leafValues>-0.58786869 0.0141757242</leafValues></_>
        <_>
          <internalNodes>0 -1 1121 -0.0195275191</internalNodes>
          <leafValues>0.321845919 -0.0262067746</leafValues></_>
        <_>
          <internalNodes>0 -1 1122 -0.000356135453</internalNodes>
          <leafValues>-0.148358852 0.0743707791</leafValues></_>
        <_>
          <internalNodes>0 -1 1123 0.00392385013</internalNodes>
          <leafValues>0.0410480313 -0.196894437</leafValues></_>
        <_>
          <internalNodes>0 -1 1124 -0.135429353</internalNodes>
          <leafValues>-0.385064662 0.0203693397</leafValues></_>
        <_>
          <internalNodes>0 -1 1125 0.00879994314</internalNodes>
          <leafValues>-0.0461069606 0.176809847</leafValues></_>
        <_>
          <internalNodes>0 -1 1126 -0.00140291383</internalNodes>
          <leafValues>0.138401315 -0.0574650913</leafValues></_>
        <_>
          <internalNodes>0 -1 1127 -0.00170866295</internalNodes>
          <leafValues>0.0782236978 -0.100866452</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 -0.000127078296</internalNodes>
          <leafValues>-0.186620399 0.0436310023</leafValues></_>
        <_>
          <internalNodes>0 -1 1129 -0.00281359488</internalNodes>
          <leafValues>0.131153926 -0.0707804486</leafValues></_>
        <_>
          <internalNodes>0 -1 1130 0.00951354764</internalNodes>
          <leafValues>-0.0255684443 0.306113094</leafValues></_>
        <_>
          <internalNodes>0 -1 1131 0.00635792362</internalNodes>
          <leafValues>-0.0841040239 0.0991999283</leafValues></_>
        <_>
          <internalNodes>0 -1 1132 -0.0263262764</internalNodes>
          <leafValues>-0.484629571 0.0164461713</leafValues></_>
        <_>
          <internalNodes>0 -1 1133 0.00520688388</internalNodes>
          <leafValues>0.092770882 -0.0929538384</leafValues></_>
        <_>
          <internalNodes>0 -1 1134 -7.48691964e-05</internalNodes>
          <leafValues>-0.131200969 0.0581693612</leafValues></_>
        <_>
          <internalNodes>0 -1 1135 0.207547992</internalNodes>
          <leafValues>0.0254843887 -0.295717806</leafValues></_>
        <_>
          <internalNodes>0 -1 1136 -0.0207786635</internalNodes>
          <leafValues>-0.531844437 0.0135707576</leafValues></_>
        <_>
          <internalNodes>0 -1 1137 -0.000208493031</internalNodes>
          <leafValues>-0.0149332238 0.541181862</leafValues></_>
        <_>
          <internalNodes>0 -1 1138 -0.0152105372</internalNodes>
          <leafValues>0.013195511 -0.654081821</leafValues></_>
        <_>
          <internalNodes>0 -1 1128 9.56229924e-05</internalNodes>
          <leafValues>0.0390659384 -0.185494259</leafValues></_>
        <_>
          <internalNodes>0 -1 1139 5.02167641e-05</internalNodes>
          <leafValues>-0.0702463686 0.1113929</leafValues></_>
        <_>
          <internalNodes>0 -1 1140 0.000859563472</internalNodes>
          <leafValues>-0.0726190731 0.112390943</leafValues></_>
        <_>
          <internalNodes>0 -1 1141 0.0374078788</internalNodes>
          <leafValues>0.0136337467 -0.528195262</leafValues></_>
        <_>
          <internalNodes>0 -1 1142 -0.00882433727</internalNodes>
          <leafValues>0.273775369 -0.0286835376</leafValues></_>
        <_>
          <internalNodes>0 -1 1143 0</internalNodes>
          <leafValues>-0.0750994235 0.0989444926</leafValues></_>
        <_>
          <internalNodes>0 -1 1144 -0.00042863877</internalNodes>
          <leafValues>-0.173309043 0.0425071493</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 -0.000630591763</internalNodes>
          <leafValues>0.128839031 -0.0555874817</leafValues></_>
        <_>
          <internalNodes>0 -1 1145 0.000368023349</internalNodes>
          <leafValues>-0.0678754598 0.141668305</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 8.6732216e-05</internalNodes>
          <leafValues>0.0462701432 -0.189809248</leafValues></_>
        <_>
          <internalNodes>0 -1 1146 -3.53519354e-05</internalNodes>
          <leafValues>-0.16391553 0.0532239377</leafValues></_>
        <_>
          <internalNodes>0 -1 1147 0.00213614991</internalNodes>
          <leafValues>-0.059210822 0.126587272</leafValues></_>
        <_>
          <internalNodes>0 -1 1148 -0.00311045023</internalNodes>
          <leafValues>0.105512135 -0.0902336091</leafValues></_>
        <_>
          <internalNodes>0 -1 1149 0.00235243002</internalNodes>
          <leafValues>-0.0436742194 0.183187693</leafValues></_>
        <_>
          <internalNodes>0 -1 1150 -0.069099769</internalNodes>
          <leafValues>-0.0652752966 0.114646576</leafValues></_>
        <_>
          <internalNodes>0 -1 1151 -0.11309354</internalNodes>
          <leafValues>0.178689748 -0.050396163</leafValues></_>
        <_>
          <internalNodes>0 -1 1152 0.00570866745</internalNodes>
          <leafValues>-0.0445584655 0.168099955</leafValues></_>
        <_>
          <internalNodes>0 -1 1153 -0.0112731373</internalNodes>
          <leafValues>-0.0329023786 0.242936239</leafValues></_>
        <_>
          <internalNodes>0 -1 1154 0.000396457181</internalNodes>
          <leafValues>-0.0827161074 0.0898877978</leafValues></_>
        <_>
          <internalNodes>0 -1 1155 -0.000567439012</internalNodes>
          <leafValues>-0.01114388 0.7206707</leafValues></_>
        <_>
          <internalNodes>0 -1 1156 -0.00807730854</internalNodes>
          <leafValues>0.0225557629 -0.355691433</leafValues></_>
        <_>
          <internalNodes>0 -1 1157 0.101010859</internalNodes>
          <leafValues>0.0110509116 -0.615346432</leafValues></_>
        <_>
          <internalNodes>0 -1 1158 -0.00729719084</internalNodes>
          <leafValues>0.187479511 -0.0388508365</leafValues></_>
        <_>
          <internalNodes>0 -1 1159 0.13030155</internalNodes>
          <leafValues>-0.0141429696 0.46554181</leafValues></_>
        <_>
          <internalNodes>0 -1 1160 -0.0120571908</internalNodes>
          <leafValues>0.328959465 -0.0193896871</leafValues></_>
        <_>
          <internalNodes>0 -1 1161 -0.0737735108</internalNodes>
          <leafValues>-0.0325214155 0.20010291</leafValues></_>
        <_>
          <internalNodes>0 -1 1162 -0.0221543647</internalNodes>
          <leafValues>0.106746219 -0.0859223008</leafValues></_>
        <_>
          <internalNodes>0 -1 1163 -0.0183505788</internalNodes>
          <leafValues>-0.500730872 0.0157664213</leafValues></_>
        <_>
          <internalNodes>0 -1 1164 -0.00577024231</internalNodes>
          <leafValues>0.0499062166 -0.13680543</leafValues></_>
        <_>
          <internalNodes>0 -1 1165 -0.117075607</internalNodes>
          <leafValues>-0.048148334 0.162681937</leafValues></_>
        <_>
          <internalNodes>0 -1 1166 -0.368294269</internalNodes>
          <leafValues>0.227361754 -0.0365235507</leafValues></_>
        <_>
          <internalNodes>0 -1 1167 0.00193534105</internalNodes>
          <leafValues>-0.0650489256 0.124437541</leafValues></_>
        <_>
          <internalNodes>0 -1 1168 0.00354678417</internalNodes>
          <leafValues>-0.0674276128 0.104099944</leafValues></_>
        <_>
          <internalNodes>0 -1 1169 0.148578078</internalNodes>
          <leafValues>-0.0144115835 0.46293667</leafValues></_>
        <_>
          <internalNodes>0 -1 1170 -0.0005797419</internalNodes>
          <leafValues>0.163477972 -0.0416602232</leafValues></_>
        <_>
          <internalNodes>0 -1 1099 0.000310100702</internalNodes>
          <leafValues>0.0312040374 -0.224807754</leafValues></_>
        <_>
          <internalNodes>0 -1 1171 0.00146978558</internalNodes>
          <leafValues>-0.0672147572 0.0973613337</leafValues></_>
        <_>
          <internalNodes>0 -1 1172 -0.00453049131</internalNodes>
          <leafValues>0.13376902 -0.0491892807</leafValues></_>
        <_>
          <internalNodes>0 -1 1173 0.0244151149</internalNodes>
          <leafValues>0.0124874078 -0.558970094</leafValues></_>
        <_>
          <internalNodes>0 -1 1174 2.79700689e-05</internalNodes>
          <leafValues>0.0481171459 -0.133200586</leafValues></_>
        <_>
          <internalNodes>0 -1 1175 -0.000849443895</internalNodes>
          <leafValues>0.14177309 -0.0438348651</leafValues></_>
        <_>
          <internalNodes>0 -1 1176 0.00269224728</internalNodes>
          <leafValues>-0.0631874427 0.11551705</leafValues></_>
        <_>
          <internalNodes>0 -1 1177 0.0174852423</internalNodes>
          <leafValues>-0.0184066799 0.34168613</leafValues></_>
        <_>
          <internalNodes>0 -1 1178 -0.0132326595</internalNodes>
          <leafValues>-0.0210098866 0.307269096</leafValues></_>
        <_>
          <internalNodes>0 -1 1179 -0.000975278497</internalNodes>
          <leafValues>0.0206313804 -0.371393591</leafValues></_>
        <_>
          <internalNodes>0 -1 1180 0.28595984</internalNodes>
          <leafValues>0.00878483523 -0.648721039</leafValues></_>
        <_>
          <internalNodes>0 -1 1181 0.003690382</internalNodes>
          <leafValues>-0.0658802018 0.0978083089</leafValues></_>
        <_>
          <internalNodes>0 -1 1182 0.00199812581</internalNodes>
          <leafValues>0.0281625371 -0.23315306</leafValues></_>
        <_>
          <internalNodes>0 -1 1183 -0.0091788983</internalNodes>
          <leafValues>0.0134081328 -0.462647349</leafValues></_>
        <_>
          <internalNodes>0 -1 1184 -0.0639328957</internalNodes>
          <leafValues>-0.0306033306 0.23412393</leafValues></_>
        <_>
          <internalNodes>0 -1 1185 0.00242667459</internalNodes>
          <leafValues>-0.0551216304 0.115846075</leafValues></_>
        <_>
          <internalNodes>0 -1 1186 0.000643630745</internalNodes>
          <leafValues>-0.0717862472 0.090695098</leafValues></_>
        <_>
          <internalNodes>0 -1 1187 -0.0146686099</internalNodes>
          <leafValues>0.0127626751 -0.56792295</leafValues></_>
        <_>
          <internalNodes>0 -1 1188 2.70509354e-05</internalNodes>
          <leafValues>0.0520824194 -0.127053648</leafValues></_>
        <_>
          <internalNodes>0 -1 1189 0.0024066912</internalNodes>
          <leafValues>-0.059683349 0.106784269</leafValues></_>
        <_>
          <internalNodes>0 -1 1190 -0.0363511518</internalNodes>
          <leafValues>-0.118683532 0.0532205626</leafValues></_>
        <_>
          <internalNodes>0 -1 1191 2.60800771e-05</internalNodes>
          <leafValues>0.0596067384 -0.112560615</leafValues></_>
        <_>
          <internalNodes>0 -1 1192 -2.50987832e-05</internalNodes>
          <leafValues>0.0588649809 -0.109009244</leafValues></_>
        <_>
          <internalNodes>0 -1 1193 0.00273453351</internalNodes>
          <leafValues>-0.0330341049 0.225721046</leafValues></_>
        <_>
          <internalNodes>0 -1 1194 2.72388424e-05</internalNodes>
          <leafValues>0.0595635585 -0.142796263</leafValues></_>
        <_>
          <internalNodes>0 -1 1195 0.00131843914</internalNodes>
          <leafValues>-0.053105101 0.128822803</leafValues></_>
        <_>
          <internalNodes>0 -1 1196 -0.000384765124</internalNodes>
          <leafValues>-0.0112262033 0.577603281</leafValues></_>
        <_>
          <internalNodes>0 -1 1197 -0.108609982</internalNodes>
          <leafValues>-0.170721501 0.0408081301</leafValues></_>
        <_>
          <internalNodes>0 -1 1198 -0.0002728377</internalNodes>
          <leafValues>-0.205919281 0.0344207212</leafValues></_>
        <_>
          <internalNodes>0 -1 1199 3.63548897e-05</internalNodes>
          <leafValues>-0.080648683 0.0810817033</leafValues></_>
        <_>
          <internalNodes>0 -1 1200 -0.0222353488</internalNodes>
          <leafValues>-0.0587005876 0.112582475</leafValues></_>
        <_>
          <internalNodes>0 -1 1201 -0.0577550977</internalNodes>
          <leafValues>0.129955426 -0.0601282082</leafValues></_>
        <_>
          <internalNodes>0 -1 1202 0.011440686</internalNodes>
          <leafValues>-0.0235875323 0.31294328</leafValues></_>
        <_>
          <internalNodes>0 -1 1203 -0.0116588697</internalNodes>
          <leafValues>-0.010550444 0.55330354</leafValues></_>
        <_>
          <internalNodes>0 -1 1204 0.0002795615</internalNodes>
          <leafValues>-0.0945490375 0.0762529448</leafValues></_>
        <_>
          <internalNodes>0 -1 1205 0.179140016</internalNodes>
          <leafValues>-0.0444606729 0.176554993</leafValues></_>
        <_>
          <internalNodes>0 -1 1206 -0.01095354</internalNodes>
          <leafValues>0.0335959084 -0.202858075</leafValues></_>
        <_>
          <internalNodes>0 -1 1207 -0.0874574184</internalNodes>
          <leafValues>0.436431468 -0.0159717873</leafValues></_>
        <_>
          <internalNodes>0 -1 1208 0.00187985483</internalNodes>
          <leafValues>-0.0349364877 0.165895283</leafValues></_>
        <_>
          <internalNodes>0 -1 1209 0.0264112763</internalNodes>
          <leafValues>-0.0189129561 0.326537758</leafValues></_>
        <_>
          <internalNodes>0 -1 1210 -0.00150582474</internalNodes>
          <leafValues>0.0681818128 -0.0925665572</leafValues></_>
        <_>
          <internalNodes>0 -1 1211 -0.00106194429</internalNodes>
          <leafValues>0.0898399502 -0.0715186074</leafValues></_>
        <_>
          <internalNodes>0 -1 1212 0.000987515668</internalNodes>
          <leafValues>-0.0528794937 0.143377781</leafValues></_>
        <_>
          <internalNodes>0 -1 1213 -0.453460962</internalNodes>
          <leafValues>0.21592398 -0.0282758642</leafValues></_>
        <_>
          <internalNodes>0 -1 1214 -0.00960779004</internalNodes>
          <leafValues>-0.0638498664 0.119860619</leafValues></_>
        <_>
          <internalNodes>0 -1 1215 -0.0321003497</internalNodes>
          <leafValues>-0.596390784 0.0100061409</leafValues></_>
        <_>
          <internalNodes>0 -1 1216 0.00057300349</internalNodes>
          <leafValues>-0.0888950378 0.0649088323</leafValues></_>
        <_>
          <internalNodes>0 -1 1217 -0.00232301396</internalNodes>
          <leafValues>0.0820916593 -0.0909405202</leafValues></_>
        <_>
          <internalNodes>0 -1 1218 -0.0315123089</internalNodes>
          <leafValues>0.514062941 -0.0117142126</leafValues></_>
        <_>
          <internalNodes>0 -1 1219 0.0784084424</internalNodes>
          <leafValues>0.0358210169 -0.168397561</leafValues></_>
        <_>
          <internalNodes>0 -1 1220 -0.0449017547</internalNodes>
          <leafValues>0.216152608 -0.0322918445</leafValues></_>
        <_>
          <internalNodes>0 -1 1221 0.13063401</internalNodes>
          <leafValues>0.0132302325 -0.494391054</leafValues></_>
        <_>
          <internalNodes>0 -1 1222 -2.50840312e-05</internalNodes>
          <leafValues>0.0617275052 -0.100562356</leafValues></_>
        <_>
          <internalNodes>0 -1 1223 0.000449214422</internalNodes>
          <leafValues>-0.0529343411 0.114208065</leafValues></_>
        <_>
          <internalNodes>0 -1 1224 0.0107112927</internalNodes>
          <leafValues>-0.0528522767 0.140078992</leafValues></_>
        <_>
          <internalNodes>0 -1 1225 -0.0163571592</internalNodes>
          <leafValues>0.130617529 -0.0556018166</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 0.000105684157</internalNodes>
          <leafValues>0.0378458239 -0.189000621</leafValues></_>
        <_>
          <internalNodes>0 -1 1226 -0.000141294149</internalNodes>
          <leafValues>-0.186985135 0.0343531333</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 -0.00132875657</internalNodes>
          <leafValues>0.13073732 -0.0636521131</leafValues></_>
        <_>
          <internalNodes>0 -1 1227 0.000680255238</internalNodes>
          <leafValues>-0.0646274313 0.105383448</leafValues></_>
        <_>
          <internalNodes>0 -1 1228 0.0154492464</internalNodes>
          <leafValues>0.0281806979 -0.241814867</leafValues></_>
        <_>
          <internalNodes>0 -1 1229 0.0429359749</internalNodes>
          <leafValues>-0.0233043749 0.283101022</leafValues></_>
        <_>
          <internalNodes>0 -1 1230 -0.0145409321</internalNodes>
          <leafValues>-0.292664886 0.0250079408</leafValues></_>
        <_>
          <internalNodes>0 -1 1231 -0.0718519464</internalNodes>
          <leafValues>0.304898351 -0.0242168736</leafValues></_>
        <_>
          <internalNodes>0 -1 1232 0.27482</internalNodes>
          <leafValues>0.0101469643 -0.680176735</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.21265125</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1233 -0.0461234748</internalNodes>
          <leafValues>0.19069761 -0.173677698</leafValues></_>
        <_>
          <internalNodes>0 -1 1234 -0.117783666</internalNodes>
          <leafValues>0.0813581124 -0.307631522</leafValues></_>
        <_>
          <internalNodes>0 -1 1235 -0.00667510834</internalNodes>
          <leafValues>-0.0376149677 0.647148907</leafValues></_>
        <_>
          <internalNodes>0 -1 1236 -0.00691730762</internalNodes>
          <leafValues>0.365483314 -0.0485167168</leafValues></_>
        <_>
          <internalNodes>0 -1 1237 -0.0239029359</internalNodes>
          <leafValues>0.0454834141 -0.383340687</leafValues></_>
        <_>
          <internalNodes>0 -1 1238 -0.00300624757</internalNodes>
          <leafValues>-0.0281297266 0.670802474</leafValues></_>
        <_>
          <internalNodes>0 -1 1239 0.0131793544</internalNodes>
          <leafValues>-0.0779025704 0.209284589</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 0.00180246285</internalNodes>
          <leafValues>0.0437850393 -0.358020067</leafValues></_>
        <_>
          <internalNodes>0 -1 1241 0.00675311778</internalNodes>
          <leafValues>-0.0880706385 0.167802185</leafValues></_>
        <_>
          <internalNodes>0 -1 1242 0.00193370972</internalNodes>
          <leafValues>-0.139885962 0.102648519</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 0.00576540269</internalNodes>
          <leafValues>0.0341007859 -0.437822014</leafValues></_>
        <_>
          <internalNodes>0 -1 1244 -0.000216972665</internalNodes>
          <leafValues>-0.023419125 0.626804948</leafValues></_>
        <_>
          <internalNodes>0 -1 1245 -0.000211646853</internalNodes>
          <leafValues>0.0716625005 -0.177314043</leafValues></_>
        <_>
          <internalNodes>0 -1 1246 -0.0345875137</internalNodes>
          <leafValues>-0.408996612 0.0280331727</leafValues></_>
        <_>
          <internalNodes>0 -1 1247 0.0116814505</internalNodes>
          <leafValues>-0.0808014721 0.155946061</leafValues></_>
        <_>
          <internalNodes>0 -1 1248 -0.0019308005</internalNodes>
          <leafValues>0.0186531655 -0.654853106</leafValues></_>
        <_>
          <internalNodes>0 -1 1249 -0.0124717392</internalNodes>
          <leafValues>-0.0438123681 0.279361993</leafValues></_>
        <_>
          <internalNodes>0 -1 1250 -0.0726366565</internalNodes>
          <leafValues>0.0193149429 -0.584719181</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 -0.000600330299</internalNodes>
          <leafValues>-0.353886634 0.0286288764</leafValues></_>
        <_>
          <internalNodes>0 -1 1252 -0.00816272758</internalNodes>
          <leafValues>0.322021931 -0.0368516818</leafValues></_>
        <_>
          <internalNodes>0 -1 1253 0.0414177813</internalNodes>
          <leafValues>-0.0746460184 0.155867666</leafValues></_>
        <_>
          <internalNodes>0 -1 1254 -0.0123599069</internalNodes>
          <leafValues>0.420375109 -0.0249929056</leafValues></_>
        <_>
          <internalNodes>0 -1 1255 -0.0056363456</internalNodes>
          <leafValues>0.0156551469 -0.698529184</leafValues></_>
        <_>
          <internalNodes>0 -1 1256 -0.00367245101</internalNodes>
          <leafValues>-0.0397969186 0.302810639</leafValues></_>
        <_>
          <internalNodes>0 -1 1257 -0.0124408659</internalNodes>
          <leafValues>0.471411526 -0.0192041248</leafValues></_>
        <_>
          <internalNodes>0 -1 1243 -0.00134743773</internalNodes>
          <leafValues>-0.292003632 0.0358514749</leafValues></_>
        <_>
          <internalNodes>0 -1 1258 -0.240289956</internalNodes>
          <leafValues>-0.595932961 0.0150970658</leafValues></_>
        <_>
          <internalNodes>0 -1 1259 -0.000303683162</internalNodes>
          <leafValues>-0.187233791 0.0529330857</leafValues></_>
        <_>
          <internalNodes>0 -1 1260 0.010203355</internalNodes>
          <leafValues>-0.0463581532 0.224499941</leafValues></_>
        <_>
          <internalNodes>0 -1 1240 -0.0092220176</internalNodes>
          <leafValues>-0.432136953 0.0232361909</leafValues></_>
        <_>
          <internalNodes>0 -1 1261 -0.117456779</internalNodes>
          <leafValues>0.346444398 -0.0327256098</leafValues></_>
        <_>
          <internalNodes>0 -1 1262 0.0824498385</internalNodes>
          <leafValues>0.0208653435 -0.428567529</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 -0.000553241756</internalNodes>
          <leafValues>0.125618801 -0.0671595261</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 0.000455231668</internalNodes>
          <leafValues>-0.0838210359 0.182077542</leafValues></_>
        <_>
          <internalNodes>0 -1 1264 -2.67667128e-05</internalNodes>
          <leafValues>-0.140829638 0.072355099</leafValues></_>
        <_>
          <internalNodes>0 -1 1265 0.00430665724</internalNodes>
          <leafValues>0.0721163973 -0.139225557</leafValues></_>
        <_>
          <internalNodes>0 -1 1266 -0.000188154663</internalNodes>
          <leafValues>-0.176236317 0.04667693</leafValues></_>
        <_>
          <internalNodes>0 -1 1267 -0.0985000581</internalNodes>
          <leafValues>0.597154081 -0.015296882</leafValues></_>
        <_>
          <internalNodes>0 -1 1268 -0.000807878154</internalNodes>
          <leafValues>0.108570024 -0.0836687461</leafValues></_>
        <_>
          <internalNodes>0 -1 1251 0.000869183918</internalNodes>
          <leafValues>0.0305410195 -0.279627204</leafValues></_>
        <_>
          <internalNodes>0 -1 1269 0.00573199429</internalNodes>
          <leafValues>-0.0554311424 0.156975895</leafValues></_>
        <_>
          <internalNodes>0 -1 1270 0.00128449115</internalNodes>
          <leafValues>-0.00955530349 0.87526834</leafValues></_>
        <_>
          <internalNodes>0 -1 1271 -0.00157860271</internalNodes>
          <leafValues>0.142096385 -0.0556000695</leafValues></_>
        <_>
          <internalNodes>0 -1 1272 0.156105071</internalNodes>
          <leafValues>-0.0159729403 0.494545549</leafValues></_>
        <_>
          <internalNodes>0 -1 1273 -0.000654812437</internalNodes>
          <leafValues>0.10659723 -0.0805008411</leafValues></_>
        <_>
          <internalNodes>0 -1 1274 -0.0247488823</internalNodes>
          <leafValues>-0.334823966 0.0246637296</leafValues></_>
        <_>
          <internalNodes>0 -1 1275 -1.05182528</internalNodes>
          <leafValues>0.466582686 -0.0183009617</leafValues></_>
        <_>
          <internalNodes>0 -1 1276 -0.0479559228</internalNodes>
          <leafValues>0.597689629 -0.0124760382</leafValues></_>
        <_>
          <internalNodes>0 -1 1277 -0.00152026047</internalNodes>
          <leafValues>0.216016233 -0.0357768163</leafValues></_>
        <_>
          <internalNodes>0 -1 1278 -2.63674101e-05</internalNodes>
          <leafValues>0.0660426617 -0.128824338</leafValues></_>
        <_>
          <internalNodes>0 -1 1279 -0.0162865445</internalNodes>
          <leafValues>-0.0339198746 0.28411594</leafValues></_>
        <_>
          <internalNodes>0 -1 1280 0.169123873</internalNodes>
          <leafValues>-0.0247205328 0.349234223</leafValues></_>
        <_>
          <internalNodes>0 -1 1281 0.000157410628</internalNodes>
          <leafValues>0.0477518663 -0.174078703</leafValues></_>
        <_>
          <internalNodes>0 -1 1282 0.236370414</internalNodes>
          <leafValues>0.0152544258 -0.553009272</leafValues></_>
        <_>
          <internalNodes>0 -1 1283 0.0159450416</internalNodes>
          <leafValues>0.0817097649 -0.116187535</leafValues></_>
        <_>
          <internalNodes>0 -1 1284 3.06322108e-05</internalNodes>
          <leafValues>0.0698001087 -0.133329779</leafValues></_>
        <_>
          <internalNodes>0 -1 1285 -0.000672985043</internalNodes>
          <leafValues>0.0105251148 -0.775927663</leafValues></_>
        <_>
          <internalNodes>0 -1 1286 -0.00057440449</internalNodes>
          <leafValues>-0.0149625847 0.600058496</leafValues></_>
        <_>
          <internalNodes>0 -1 1287 -0.020466581</internalNodes>
          <leafValues>0.014962025 -0.563184798</leafValues></_>
        <_>
          <internalNodes>0 -1 1288 0.00584531762</internalNodes>
          <leafValues>-0.158186689 0.0469297059</leafValues></_>
        <_>
          <internalNodes>0 -1 1289 0</internalNodes>
          <leafValues>0.0819967315 -0.102392197</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 -0.0134559106</internalNodes>
          <leafValues>-0.311929703 0.0252298806</leafValues></_>
        <_>
          <internalNodes>0 -1 1291 0.0205672346</internalNodes>
          <leafValues>-0.0549233183 0.168052062</leafValues></_>
        <_>
          <internalNodes>0 -1 1292 0.0135581736</internalNodes>
          <leafValues>0.027737394 -0.28602621</leafValues></_>
        <_>
          <internalNodes>0 -1 1293 -0.00323549449</internalNodes>
          <leafValues>-0.0123622762 0.686541677</leafValues></_>
        <_>
          <internalNodes>0 -1 1294 -0.0324326232</internalNodes>
          <leafValues>0.0396032892 -0.220336139</leafValues></_>
        <_>
          <internalNodes>0 -1 1295 -0.00575143704</internalNodes>
          <leafValues>-0.0214444902 0.379477412</leafValues></_>
        <_>
          <internalNodes>0 -1 1296 -0.000704755657</internalNodes>
          <leafValues>-0.0116182128 0.573439479</leafValues></_>
        <_>
          <internalNodes>0 -1 1297 -0.0228852406</internalNodes>
          <leafValues>0.0226677693 -0.353602797</leafValues></_>
        <_>
          <internalNodes>0 -1 1298 -0.0135703338</internalNodes>
          <leafValues>-0.0311913304 0.275459319</leafValues></_>
        <_>
          <internalNodes>0 -1 1299 -0.00456689578</internalNodes>
          <leafValues>0.213195398 -0.0348861217</leafValues></_>
        <_>
          <internalNodes>0 -1 1300 -0.0176939778</internalNodes>
          <leafValues>0.0475320481 -0.192588761</leafValues></_>
        <_>
          <internalNodes>0 -1 1301 0.0478932634</internalNodes>
          <leafValues>-0.0218724459 0.374756038</leafValues></_>
        <_>
          <internalNodes>0 -1 1302 0.069562234</internalNodes>
          <leafValues>0.039333757 -0.199323222</leafValues></_>
        <_>
          <internalNodes>0 -1 1303 0.00130760157</internalNodes>
          <leafValues>-0.0848779753 0.0957703069</leafValues></_>
        <_>
          <internalNodes>0 -1 1304 -0.0933662206</internalNodes>
          <leafValues>0.609524727 -0.0127359778</leafValues></_>
        <_>
          <internalNodes>0 -1 1305 -0.145127326</internalNodes>
          <leafValues>-0.183532521 0.04146602</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 3.24704888e-05</internalNodes>
          <leafValues>0.0471916534 -0.187485427</leafValues></_>
        <_>
          <internalNodes>0 -1 1306 -0.000136039496</internalNodes>
          <leafValues>-0.229382932 0.0403459147</leafValues></_>
        <_>
          <internalNodes>0 -1 1263 -0.000413610833</internalNodes>
          <leafValues>0.118708 -0.0666057989</leafValues></_>
        <_>
          <internalNodes>0 -1 1307 -0.045568835</internalNodes>
          <leafValues>0.0173733626 -0.404435754</leafValues></_>
        <_>
          <internalNodes>0 -1 1308 -0.00142595044</internalNodes>
          <leafValues>-0.102930613 0.0710060671</leafValues></_>
        <_>
          <internalNodes>0 -1 1309 0.00342413085</internalNodes>
          <leafValues>-0.0537237339 0.157338411</leafValues></_>
        <_>
          <internalNodes>0 -1 1290 0.0178881399</internalNodes>
          <leafValues>0.0161325205 -0.474761754</leafValues></_>
        <_>
          <internalNodes>0 -1 1310 -0.00449525658</internalNodes>
          <leafValues>0.138095871 -0.051812999</leafValues></_>
        <_>
          <internalNodes>0 -1 1311 -0.0305094682</internalNodes>
          <leafValues>-0.203501865 0.0383436084</leafValues></_>
        <_>
          <internalNodes>0 -1 1312 0.0010156536</internalNodes>
          <leafValues>-0.0722754151 0.0956726372</leafValues></_>
        <_>
          <internalNodes>0 -1 1313 -0.000438597985</internalNodes>
          <leafValues>0.0604675412 -0.116172113</leafValues></_>
        <_>
          <internalNodes>0 -1 1314 -0.00154113583</internalNodes>
          <leafValues>0.129961014 -0.0544413067</leafValues></_>
        <_>
          <internalNodes>0 -1 1315 0.0270710848</internalNodes>
          <leafValues>0.0216501765 -0.343028307</leafValues></_>
        <_>
          <internalNodes>0 -1 1316 -0.00469125854</internalNodes>
          <leafValues>0.0220738091 -0.307413697</leafValues></_>
        <_>
          <internalNodes>0 -1 1317 -0.0793725252</internalNodes>
          <leafValues>-0.0949448496 0.0705677867</leafValues></_>
        <_>
          <internalNodes>0 -1 1318 0.0152038671</internalNodes>
          <leafValues>0.0486040637 -0.146484852</leafValues></_>
        <_>
          <internalNodes>0 -1 1319 0.00163332571</internalNodes>
          <leafValues>-0.0642432198 0.103929378</leafValues></_>
        <_>
          <internalNodes>0 -1 1320 -0.014287835</internalNodes>
          <leafValues>-0.0273779351 0.269819289</leafValues></_>
        <_>
          <internalNodes>0 -1 1321 -0.0389256217</internalNodes>
          <leafValues>0.521787941 -0.0133332377</leafValues></_>
        <_>
          <internalNodes>0 -1 1322 0.00964135863</internalNodes>
          <leafValues>-0.0461951606 0.154361248</leafValues></_>
        <_>
          <internalNodes>0 -1 1323 0.00164411217</internalNodes>
          <leafValues>-0.0608268492 0.10899201</leafValues></_>
        <_>
          <internalNodes>0 -1 1324 -0.000669042696</internalNodes>
          <leafValues>0.14715074 -0.0606083982</leafValues></_>
        <_>
          <internalNodes>0 -1 1325 -0.00722829392</internalNodes>
          <leafValues>0.175478905 -0.0411325321</leafValues></_>
        <_>
          <internalNodes>0 -1 1326 0.000402115169</internalNodes>
          <leafValues>0.0280059148 -0.274685413</leafValues></_>
        <_>
          <internalNodes>0 -1 1327 -0.00324299047</internalNodes>
          <leafValues>0.153907686 -0.0510846972</leafValues></_>
        <_>
          <internalNodes>0 -1 1328 -0.0694262832</internalNodes>
          <leafValues>0.216163963 -0.0320986807</leafValues></_>
        <_>
          <internalNodes>0 -1 1329 -0.00161567726</internalNodes>
          <leafValues>-0.10998334 0.0662591234</leafValues></_>
        <_>
          <internalNodes>0 -1 1330 0.000111835507</internalNodes>
          <leafValues>0.172912821 -0.0378128327</leafValues></_>
        <_>
          <internalNodes>0 -1 1331 -0.000829758879</internalNodes>
          <leafValues>0.113064803 -0.0700226128</leafValues></_>
        <_>
          <internalNodes>0 -1 1332 -0.00976090785</internalNodes>
          <leafValues>-0.209851563 0.0324181132</leafValues></_>
        <_>
          <internalNodes>0 -1 1333 0.00333653158</internalNodes>
          <leafValues>-0.0454341471 0.14851895</leafValues></_>
        <_>
          <internalNodes>0 -1 1334 -0.50130558</internalNodes>
          <leafValues>-0.0922670066 0.0789456815</leafValues></_>
        <_>
          <internalNodes>0 -1 1335 -0.0185396895</internalNodes>
          <leafValues>0.0887868553 -0.095028162</leafValues></_>
        <_>
          <internalNodes>0 -1 1336 -0.00563279958</internalNodes>
          <leafValues>-0.0103081167 0.694696903</leafValues></_>
        <_>
          <internalNodes>0 -1 1337 0.0505819544</internalNodes>
          <leafValues>-0.00617835298 0.906411946</leafValues></_>
        <_>
          <internalNodes>0 -1 1338 0.00142719154</internalNodes>
          <leafValues>-0.0565169789 0.112125911</leafValues></_>
        <_>
          <internalNodes>0 -1 1338 -0.000720456359</internalNodes>
          <leafValues>0.105020069 -0.0692835003</leafValues></_>
        <_>
          <internalNodes>0 -1 1339 0.00119968492</internalNodes>
          <leafValues>0.0198998675 -0.366453618</leafValues></_>
        <_>
          <internalNodes>0 -1 1340 -0.00154060498</internalNodes>
          <leafValues>-0.564181209 0.0110313445</leafValues></_>
        <_>
          <internalNodes>0 -1 1341 8.94845143e-05</internalNodes>
          <leafValues>0.0512640476 -0.120583303</leafValues></_>
        <_>
          <internalNodes>0 -1 1342 -0.000373563322</internalNodes>
          <leafValues>0.0971745327 -0.0644691661</leafValues></_>
        <_>
          <internalNodes>0 -1 1343 0.00175508135</internalNodes>
          <leafValues>-0.0620563738 0.14366667</leafValues></_>
        <_>
          <internalNodes>0 -1 1344 -6.56931225e-05</internalNodes>
          <leafValues>-0.172326222 0.0423909239</leafValues></_>
        <_>
          <internalNodes>0 -1 1345 -0.124332488</internalNodes>
          <leafValues>0.425783008 -0.0152392564</leafValues></_>
        <_>
          <internalNodes>0 -1 1346 0.206554964</internalNodes>
          <leafValues>0.0128790494 -0.563792706</leafValues></_>
        <_>
          <internalNodes>0 -1 1347 -0.00726436498</internalNodes>
          <leafValues>-0.111500226 0.0537345558</leafValues></_>
        <_>
          <internalNodes>0 -1 1348 0.0017583248</internalNodes>
          <leafValues>-0.0305216573 0.199604645</leafValues></_>
        <_>
          <internalNodes>0 -1 1349 7.8656376e-05</internalNodes>
          <leafValues>0.0525289997 -0.125156701</leafValues></_>
        <_>
          <internalNodes>0 -1 1350 -0.0932969451</internalNodes>
          <leafValues>0.276291579 -0.0226445161</leafValues></_>
        <_>
          <internalNodes>0 -1 1351 -2.80468957e-05</internalNodes>
          <leafValues>-0.114499576 0.0543980561</leafValues></_>
        <_>
          <internalNodes>0 -1 1352 0</internalNodes>
          <leafValues>0.0667573437 -0.0903470218</leafValues></_>
        <_>
          <internalNodes>0 -1 1353 -0.000787044759</internalNodes>
          <leafValues>0.094807364 -0.0616200753</leafValues></_>
        <_>
          <internalNodes>0 -1 1354 0.00154937536</internalNodes>
          <leafValues>-0.0512926169 0.145169228</leafValues></_>
        <_>
          <internalNodes>0 -1 1355 -0.012092486</internalNodes>
          <leafValues>-0.168135658 0.0367903598</leafValues></_>
        <_>
          <internalNodes>0 -1 1356 -0.0218489636</internalNodes>
          <leafValues>0.395588249 -0.0178701859</leafValues></_>
        <_>
          <internalNodes>0 -1 1357 -0.0796621293</internalNodes>
          <leafValues>0.186290905 -0.0382563286</leafValues></_>
        <_>
          <internalNodes>0 -1 1358 -0.306897283</internalNodes>
          <leafValues>-0.0775574669 0.100123897</leafValues></_>
        <_>
          <internalNodes>0 -1 1359 -0.0414001942</internalNodes>
          <leafValues>0.57730794 -0.011566353</leafValues></_>
        <_>
          <internalNodes>0 -1 1360 -0.0210863352</internalNodes>
          <leafValues>0.0155063076 -0.454467565</leafValues></_>
        <_>
          <internalNodes>0 -1 1361 -0.0988701433</internalNodes>
          <leafValues>0.346673459 -0.0213743355</leafValues></_>
        <_>
          <internalNodes>0 -1 1362 -0.00910142995</internalNodes>
          <leafValues>0.155951858 -0.0441643707</leafValues></_>
        <_>
          <internalNodes>0 -1 1363 -0.240717441</internalNodes>
          <leafValues>-0.295303375 0.0216237158</leafValues></_>
        <_>
          <internalNodes>0 -1 1364 -0.523634732</internalNodes>
          <leafValues>0.421227545 -0.0173150599</leafValues></_>
        <_>
          <internalNodes>0 -1 1365 0.170709461</internalNodes>
          <leafValues>-0.0153640686 0.410113335</leafValues></_>
        <_>
          <internalNodes>0 -1 1366 -0.026154168</internalNodes>
          <leafValues>-0.423229367 0.0162443072</leafValues></_>
        <_>
          <internalNodes>0 -1 1367 -0.00203154376</internalNodes>
          <leafValues>0.162374943 -0.0403777584</leafValues></_>
        <_>
          <internalNodes>0 -1 1368 -0.00107414951</internalNodes>
          <leafValues>0.102065727 -0.0611961037</leafValues></_>
        <_>
          <internalNodes>0 -1 1369 0.012132721</internalNodes>
          <leafValues>0.0118029704 -0.531698346</leafValues></_>
        <_>
          <internalNodes>0 -1 1370 0.0450440645</internalNodes>
          <leafValues>0.0104551902 -0.529812515</leafValues></_>
        <_>
          <internalNodes>0 -1 1371 0.0225708783</internalNodes>
          <leafValues>-0.01787748 0.434712261</leafValues></_>
        <_>
          <internalNodes>0 -1 1344 7.29723979e-05</internalNodes>
          <leafValues>0.0415080078 -0.15833956</leafValues></_>
        <_>
          <internalNodes>0 -1 1372 -0.00135094533</internalNodes>
          <leafValues>0.145576224 -0.0409404822</leafValues></_>
        <_>
          <internalNodes>0 -1 1373 0.0907142535</internalNodes>
          <leafValues>0.010091777 -0.667827666</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.24996948</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1374 -0.0397764035</internalNodes>
          <leafValues>0.196038991 -0.217671871</leafValues></_>
        <_>
          <internalNodes>0 -1 1375 -0.0237848759</internalNodes>
          <leafValues>0.141589642 -0.179212198</leafValues></_>
        <_>
          <internalNodes>0 -1 1376 -0.000750545063</internalNodes>
          <leafValues>-0.0299985074 0.635648012</leafValues></_>
        <_>
          <internalNodes>0 -1 1377 -2.62288268e-05</internalNodes>
          <leafValues>0.10498587 -0.161377892</leafValues></_>
        <_>
          <internalNodes>0 -1 1378 -0.212907091</internalNodes>
          <leafValues>0.314480394 -0.0475120544</leafValues></_>
        <_>
          <internalNodes>0 -1 1379 -0.0270140097</internalNodes>
          <leafValues>0.46778354 -0.0320395753</leafValues></_>
        <_>
          <internalNodes>0 -1 1380 0.00514312135</internalNodes>
          <leafValues>-0.0524540134 0.26408568</leafValues></_>
        <_>
          <internalNodes>0 -1 1381 -0.00612934958</internalNodes>
          <leafValues>0.0378695168 -0.364054382</leafValues></_>
        <_>
          <internalNodes>0 -1 1382 -0.000802903436</internalNodes>
          <leafValues>-0.0411176272 0.376680613</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 0.000874878606</internalNodes>
          <leafValues>0.0433882475 -0.283012271</leafValues></_>
        <_>
          <internalNodes>0 -1 1384 0.00792379305</internalNodes>
          <leafValues>-0.0640464425 0.18477045</leafValues></_>
        <_>
          <internalNodes>0 -1 1385 0.00158022041</internalNodes>
          <leafValues>0.032829538 -0.330260515</leafValues></_>
        <_>
          <internalNodes>0 -1 1386 0.0117740203</internalNodes>
          <leafValues>-0.0656781793 0.159649298</leafValues></_>
        <_>
          <internalNodes>0 -1 1387 -7.38682429e-05</internalNodes>
          <leafValues>0.112189054 -0.105558947</leafValues></_>
        <_>
          <internalNodes>0 -1 1388 -3.12565462e-05</internalNodes>
          <leafValues>0.068505317 -0.150670439</leafValues></_>
        <_>
          <internalNodes>0 -1 1389 -0.0269280877</internalNodes>
          <leafValues>0.553252041 -0.0184224751</leafValues></_>
        <_>
          <internalNodes>0 -1 1390 1.41462497e-05</internalNodes>
          <leafValues>-0.0115235439 0.746521533</leafValues></_>
        <_>
          <internalNodes>0 -1 1391 -0.247858942</internalNodes>
          <leafValues>0.906497359 -0.00853317603</leafValues></_>
        <_>
          <internalNodes>0 -1 1383 -0.00300366525</internalNodes>
          <leafValues>-0.563632607 0.0221536662</leafValues></_>
        <_>
          <internalNodes>0 -1 1392 -0.12662594</internalNodes>
          <leafValues>0.400388151 -0.0275219493</leafValues></_>
        <_>
          <internalNodes>0 -1 1393 -0.203827083</internalNodes>
          <leafValues>-0.103401884 0.102542967</leafValues></_>
        <_>
          <internalNodes>0 -1 1394 -0.809298038</internalNodes>
          <leafValues>0.630140126 -0.0152275292</leafValues></_>
        <_>
          <internalNodes>0 -1 1395 -0.00640458241</internalNodes>
          <leafValues>0.200164542 -0.0456781909</leafValues></_>
        <_>
          <internalNodes>0 -1 1396 -0.00122499082</internalNodes>
          <leafValues>0.148087442 -0.0581902079</leafValues></_>
        <_>
          <internalNodes>0 -1 1397 -0.0385299362</internalNodes>
          <leafValues>0.462819606 -0.0176326446</leafValues></_>
        <_>
          <internalNodes>0 -1 1398 -0.0259206593</internalNodes>
          <leafValues>-0.434302211 0.0205693878</leafValues></_>
        <_>
          <internalNodes>0 -1 1399 -0.00922581553</internalNodes>
          <leafValues>0.430938095 -0.020590838</leafValues></_>
        <_>
          <internalNodes>0 -1 1400 -0.00150317932</internalNodes>
          <leafValues>-0.00858458038 0.837254822</leafValues></_>
        <_>
          <internalNodes>0 -1 1401 -0.00189100858</internalNodes>
          <leafValues>0.0168493241 -0.537425637</leafValues></_>
        <_>
          <internalNodes>0 -1 1402 -0.00448329793</internalNodes>
          <leafValues>-0.0147924162 0.581819534</leafValues></_>
        <_>
          <internalNodes>0 -1 1403 -0.00761238858</internalNodes>
          <leafValues>-0.102003753 0.0845825896</leafValues></_>
        <_>
          <internalNodes>0 -1 1404 -0.125239104</internalNodes>
          <leafValues>0.363772959 -0.0267176963</leafValues></_>
        <_>
          <internalNodes>0 -1 1405 -0.0267272405</internalNodes>
          <leafValues>0.0137723312 -0.717920542</leafValues></_>
        <_>
          <internalNodes>0 -1 1406 -0.0141239055</internalNodes>
          <leafValues>-0.510207355 0.0138199599</leafValues></_>
        <_>
          <internalNodes>0 -1 1407 0.127046734</internalNodes>
          <leafValues>-0.0233586933 0.3269324</leafValues></_>
        <_>
          <internalNodes>0 -1 1408 0.00429539103</internalNodes>
          <leafValues>-0.0445527248 0.166415319</leafValues></_>
        <_>
          <internalNodes>0 -1 1409 -0.102924272</internalNodes>
          <leafValues>-0.0297210477 0.261631638</leafValues></_>
        <_>
          <internalNodes>0 -1 1410 -0.148481578</internalNodes>
          <leafValues>0.46277684 -0.0164694395</leafValues></_>
        <_>
          <internalNodes>0 -1 1411 0.0850549191</internalNodes>
          <leafValues>-0.0106029557 0.662366629</leafValues></_>
        <_>
          <internalNodes>0 -1 1412 -0.0168890804</internalNodes>
          <leafValues>0.0120516177 -0.721762896</leafValues></_>
        <_>
          <internalNodes>0 -1 1413 -0.0263672005</internalNodes>
          <leafValues>-0.406580716 0.0166342538</leafValues></_>
        <_>
          <internalNodes>0 -1 1414 0.160933986</internalNodes>
          <leafValues>-0.013218265 0.567617476</leafValues></_>
        <_>
          <internalNodes>0 -1 1415 3.90177811e-05</internalNodes>
          <leafValues>0.0533107668 -0.151686713</leafValues></_>
        <_>
          <internalNodes>0 -1 1416 -0.0585279688</internalNodes>
          <leafValues>0.487158328 -0.0154403923</leafValues></_>
        <_>
          <internalNodes>0 -1 1417 0.0821552575</internalNodes>
          <leafValues>0.0128784068 -0.591972649</leafValues></_>
        <_>
          <internalNodes>0 -1 1418 -0.000656131771</internalNodes>
          <leafValues>0.107692778 -0.0695454851</leafValues></_>
        <_>
          <internalNodes>0 -1 1418 0.0416816846</internalNodes>
          <leafValues>-0.0295279864 0.323624045</leafValues></_>
        <_>
          <internalNodes>0 -1 1419 -0.00140672107</internalNodes>
          <leafValues>0.114228569 -0.0680564418</leafValues></_>
        <_>
          <internalNodes>0 -1 1419 0.000889061426</internalNodes>
          <leafValues>-0.0453668907 0.17897293</leafValues></_>
        <_>
          <internalNodes>0 -1 1420 -7.43330165e-05</internalNodes>
          <leafValues>-0.178989977 0.0502987951</leafValues></_>
        <_>
          <internalNodes>0 -1 1421 -0.0357044823</internalNodes>
          <leafValues>-0.0256224219 0.319101006</leafValues></_>
        <_>
          <internalNodes>0 -1 1422 -0.0071437764</internalNodes>
          <leafValues>0.0108677913 -0.738163054</leafValues></_>
        <_>
          <internalNodes>0 -1 1423 -0.0998609811</internalNodes>
          <leafValues>0.490213066 -0.0161035582</leafValues></_>
        <_>
          <internalNodes>0 -1 1424 -0.249368995</internalNodes>
          <leafValues>-0.691695094 0.0113823656</leafValues></_>
        <_>
          <internalNodes>0 -1 1425 -0.00570061803</internalNodes>
          <leafValues>0.0239255149 -0.273704529</leafValues></_>
        <_>
          <internalNodes>0 -1 1426 -8.41154979e-05</internalNodes>
          <leafValues>-0.181828961 0.0386487618</leafValues></_>
        <_>
          <internalNodes>0 -1 1427 0.00825426541</internalNodes>
          <leafValues>-0.0289054252 0.260354519</leafValues></_>
        <_>
          <internalNodes>0 -1 1428 -0.0149359638</internalNodes>
          <leafValues>-0.0364252813 0.195986733</leafValues></_>
        <_>
          <internalNodes>0 -1 1429 0.00212192419</internalNodes>
          <leafValues>0.0267016236 -0.306251556</leafValues></_>
        <_>
          <internalNodes>0 -1 1430 -0.0005917995</internalNodes>
          <leafValues>-0.0130024347 0.525707006</leafValues></_>
        <_>
          <internalNodes>0 -1 1431 -0.00125014735</internalNodes>
          <leafValues>-0.0871920213 0.0782736987</leafValues></_>
        <_>
          <internalNodes>0 -1 1432 -0.302899748</internalNodes>
          <leafValues>0.148236275 -0.0497104116</leafValues></_>
        <_>
          <internalNodes>0 -1 1433 -0.00123082381</internalNodes>
          <leafValues>0.141819641 -0.0581916198</leafValues></_>
        <_>
          <internalNodes>0 -1 1434 0.000467065402</internalNodes>
          <leafValues>0.0319457874 -0.224803433</leafValues></_>
        <_>
          <internalNodes>0 -1 1435 0.0234714262</internalNodes>
          <leafValues>0.0236420315 -0.290466577</leafValues></_>
        <_>
          <internalNodes>0 -1 1436 0.00427915994</internalNodes>
          <leafValues>-0.0370918475 0.244782135</leafValues></_>
        <_>
          <internalNodes>0 -1 1437 0.000810027705</internalNodes>
          <leafValues>-0.0699988008 0.0923070163</leafValues></_>
        <_>
          <internalNodes>0 -1 1438 0.0682161301</internalNodes>
          <leafValues>-0.0230369437 0.317063153</leafValues></_>
        <_>
          <internalNodes>0 -1 1439 0.00125846313</internalNodes>
          <leafValues>-0.00892394874 0.691358864</leafValues></_>
        <_>
          <internalNodes>0 -1 1434 -0.000136596384</internalNodes>
          <leafValues>-0.15156579 0.0455600061</leafValues></_>
        <_>
          <internalNodes>0 -1 1440 -0.00596710294</internalNodes>
          <leafValues>0.132319093 -0.0514636002</leafValues></_>
        <_>
          <internalNodes>0 -1 1441 -0.0263141505</internalNodes>
          <leafValues>0.208856419 -0.0358796492</leafValues></_>
        <_>
          <internalNodes>0 -1 1442 -0.215275645</internalNodes>
          <leafValues>-0.403854758 0.016542783</leafValues></_>
        <_>
          <internalNodes>0 -1 1443 -0.40101248</internalNodes>
          <leafValues>0.277504534 -0.0254750345</leafValues></_>
        <_>
          <internalNodes>0 -1 1444 0.00214629062</internalNodes>
          <leafValues>-0.0328232571 0.197346285</leafValues></_>
        <_>
          <internalNodes>0 -1 1445 -0.0511073992</internalNodes>
          <leafValues>-0.545069933 0.0123496288</leafValues></_>
        <_>
          <internalNodes>0 -1 1446 0</internalNodes>
          <leafValues>0.100381397 -0.0680443943</leafValues></_>
        <_>
          <internalNodes>0 -1 1447 0.00644259667</internalNodes>
          <leafValues>0.0211683847 -0.306148738</leafValues></_>
        <_>
          <internalNodes>0 -1 1448 0.00264253793</internalNodes>
          <leafValues>-0.0865319893 0.0812716335</leafValues></_>
        <_>
          <internalNodes>0 -1 1449 -0.0482254326</internalNodes>
          <leafValues>0.595756948 -0.013036618</leafValues></_>
        <_>
          <internalNodes>0 -1 1450 -0.00655927043</internalNodes>
          <leafValues>0.154579103 -0.0432891399</leafValues></_>
        <_>
          <internalNodes>0 -1 1451 -0.102705218</internalNodes>
          <leafValues>-0.154920742 0.0443823114</leafValues></_>
        <_>
          <internalNodes>0 -1 1452 -0.0220275335</internalNodes>
          <leafValues>0.248268709 -0.0316184126</leafValues></_>
        <_>
          <internalNodes>0 -1 1453 2.69467018e-05</internalNodes>
          <leafValues>0.0505797639 -0.133368805</leafValues></_>
        <_>
          <internalNodes>0 -1 1454 -0.0551870614</internalNodes>
          <leafValues>0.247782305 -0.0266366154</leafValues></_>
        <_>
          <internalNodes>0 -1 1455 -0.0115604345</internalNodes>
          <leafValues>0.0620738715 -0.107655838</leafValues></_>
        <_>
          <internalNodes>0 -1 1456 -0.171147704</internalNodes>
          <leafValues>0.309574932 -0.0282648932</leafValues></_>
        <_>
          <internalNodes>0 -1 1457 -0.00371543993</internalNodes>
          <leafValues>0.0985267907 -0.069982782</leafValues></_>
        <_>
          <internalNodes>0 -1 1458 -0.000433511974</internalNodes>
          <leafValues>-0.1996672 0.0345639437</leafValues></_>
        <_>
          <internalNodes>0 -1 1459 0.000637570338</internalNodes>
          <leafValues>-0.0538487993 0.119026609</leafValues></_>
        <_>
          <internalNodes>0 -1 1385 -0.00273344619</internalNodes>
          <leafValues>-0.198704004 0.0331324488</leafValues></_>
        <_>
          <internalNodes>0 -1 1460 0.0017349883</internalNodes>
          <leafValues>-0.0555545129 0.12354479</leafValues></_>
        <_>
          <internalNodes>0 -1 1461 -0.00286625</internalNodes>
          <leafValues>0.136949301 -0.0570357591</leafValues></_>
        <_>
          <internalNodes>0 -1 1462 0.00354498206</internalNodes>
          <leafValues>0.0241618995 -0.280175924</leafValues></_>
        <_>
          <internalNodes>0 -1 1463 0.0514984094</internalNodes>
          <leafValues>0.0146054309 -0.408475786</leafValues></_>
        <_>
          <internalNodes>0 -1 1464 -0.000330881361</internalNodes>
          <leafValues>0.0634752735 -0.109397419</leafValues></_>
        <_>
          <internalNodes>0 -1 1440 0.00190434209</internalNodes>
          <leafValues>-0.0608843453 0.10335122</leafValues></_>
        <_>
          <internalNodes>0 -1 1465 0.0206639841</internalNodes>
          <leafValues>0.0120147336 -0.520700514</leafValues></_>
        <_>
          <internalNodes>0 -1 1466 -0.00156921754</internalNodes>
          <leafValues>0.13652271 -0.0439137481</leafValues></_>
        <_>
          <internalNodes>0 -1 1467 -0.171209693</internalNodes>
          <leafValues>-0.838161528 0.00751811964</leafValues></_>
        <_>
          <internalNodes>0 -1 1468 0.00105698267</internalNodes>
          <leafValues>0.0105157252 -0.487505376</leafValues></_>
        <_>
          <internalNodes>0 -1 1469 0.011649508</internalNodes>
          <leafValues>-0.0149354348 0.443692535</leafValues></_>
        <_>
          <internalNodes>0 -1 1470 0.174262613</internalNodes>
          <leafValues>0.0092392806 -0.724532783</leafValues></_>
        <_>
          <internalNodes>0 -1 1471 -0.0876526833</internalNodes>
          <leafValues>-0.0683737025 0.0842383578</leafValues></_>
        <_>
          <internalNodes>0 -1 1472 -0.000165336955</internalNodes>
          <leafValues>-0.109942354 0.0580777787</leafValues></_>
        <_>
          <internalNodes>0 -1 1473 -0.107499614</internalNodes>
          <leafValues>0.411259711 -0.014823989</leafValues></_>
        <_>
          <internalNodes>0 -1 1474 0.160981387</internalNodes>
          <leafValues>-0.017763298 0.311094075</leafValues></_>
        <_>
          <internalNodes>0 -1 1475 -0.0516817644</internalNodes>
          <leafValues>-0.612750173 0.0103954263</leafValues></_>
        <_>
          <internalNodes>0 -1 1476 0.0127887297</internalNodes>
          <leafValues>0.0234363899 -0.234035522</leafValues></_>
        <_>
          <internalNodes>0 -1 1477 0.00159750122</internalNodes>
          <leafValues>-0.0630560815 0.123834789</leafValues></_>
        <_>
          <internalNodes>0 -1 1478 0.000340500061</internalNodes>
          <leafValues>-0.0610251613 0.0936252698</leafValues></_>
        <_>
          <internalNodes>0 -1 1479 -0.102490142</internalNodes>
          <leafValues>-0.298444569 0.0206105877</leafValues></_>
        <_>
          <internalNodes>0 -1 1480 -0.126664519</internalNodes>
          <leafValues>0.319633454 -0.0182131696</leafValues></_>
        <_>
          <internalNodes>0 -1 1481 0.0205866545</internalNodes>
          <leafValues>0.0238304008 -0.276244462</leafValues></_>
        <_>
          <internalNodes>0 -1 1482 0.0366626829</internalNodes>
          <leafValues>-0.0256801695 0.254621118</leafValues></_>
        <_>
          <internalNodes>0 -1 1483 0.192993894</internalNodes>
          <leafValues>0.00890732929 -0.716871858</leafValues></_>
        <_>
          <internalNodes>0 -1 1484 -0.15402928</internalNodes>
          <leafValues>0.470595539 -0.0140037928</leafValues></_>
        <_>
          <internalNodes>0 -1 1485 -0.369305491</internalNodes>
          <leafValues>0.499471933 -0.00972587895</leafValues></_>
        <_>
          <internalNodes>0 -1 1486 -0.00141794968</internalNodes>
          <leafValues>0.0729601681 -0.0751315504</leafValues></_>
        <_>
          <internalNodes>0 -1 1487 0.00149707217</internalNodes>
          <leafValues>-0.0499645248 0.121040173</leafValues></_>
        <_>
          <internalNodes>0 -1 1488 0.00294666667</internalNodes>
          <leafValues>-0.0678934529 0.0913424641</leafValues></_>
        <_>
          <internalNodes>0 -1 1489 0.00178678136</internalNodes>
          <leafValues>-0.0768597126 0.0764482766</leafValues></_>
        <_>
          <internalNodes>0 -1 1490 -0.0365717076</internalNodes>
          <leafValues>0.326465249 -0.0176702011</leafValues></_>
        <_>
          <internalNodes>0 -1 1491 -0.00808804855</internalNodes>
          <leafValues>-0.456162989 0.0129332729</leafValues></_>
        <_>
          <internalNodes>0 -1 1492 0.197479337</internalNodes>
          <leafValues>-0.0155882593 0.385728568</leafValues></_>
        <_>
          <internalNodes>0 -1 1493 -0.0485318676</internalNodes>
          <leafValues>-0.273648798 0.0271092076</leafValues></_>
        <_>
          <internalNodes>0 -1 1494 -0.00155006628</internalNodes>
          <leafValues>-0.0255996436 0.235200331</leafValues></_>
        <_>
          <internalNodes>0 -1 1495 0.00923025329</internalNodes>
          <leafValues>0.0260514896 -0.217848986</leafValues></_>
        <_>
          <internalNodes>0 -1 1496 -0.00806418248</internalNodes>
          <leafValues>0.173238114 -0.0333359055</leafValues></_>
        <_>
          <internalNodes>0 -1 1497 -0.000817011693</internalNodes>
          <leafValues>0.108322494 -0.0524611324</leafValues></_>
        <_>
          <internalNodes>0 -1 1498 0.662934005</internalNodes>
          <leafValues>-0.0105693517 0.536691487</leafValues></_>
        <_>
          <internalNodes>0 -1 1499 5.50711993e-05</internalNodes>
          <leafValues>0.0461963341 -0.12279848</leafValues></_>
        <_>
          <internalNodes>0 -1 1500 -0.0934057459</internalNodes>
          <leafValues>0.0842450187 -0.0814852417</leafValues></_>
        <_>
          <internalNodes>0 -1 1501 -0.0540268458</internalNodes>
          <leafValues>-0.0674658492 0.10347566</leafValues></_>
        <_>
          <internalNodes>0 -1 1502 0.0282804146</internalNodes>
          <leafValues>-0.0130296918 0.431602538</leafValues></_>
        <_>
          <internalNodes>0 -1 1503 -0.0179836471</internalNodes>
          <leafValues>0.0549783558 -0.108195253</leafValues></_>
        <_>
          <internalNodes>0 -1 1504 -0.00851003081</internalNodes>
          <leafValues>-0.0149272401 0.486006349</leafValues></_>
        <_>
          <internalNodes>0 -1 1505 -0.00176539831</internalNodes>
          <leafValues>0.118800223 -0.0463672206</leafValues></_>
        <_>
          <internalNodes>0 -1 1506 -0.00552363228</internalNodes>
          <leafValues>0.150216997 -0.0379472226</leafValues></_>
        <_>
          <internalNodes>0 -1 1507 0.000892898184</internalNodes>
          <leafValues>-0.0715600103 0.0821637958</leafValues></_>
        <_>
          <internalNodes>0 -1 1508 0.0740696117</internalNodes>
          <leafValues>-0.0102425786 0.592392027</leafValues></_>
        <_>
          <internalNodes>0 -1 1509 -0.017850481</internalNodes>
          <leafValues>-0.0442963801 0.124371514</leafValues></_>
        <_>
          <internalNodes>0 -1 1510 -0.020078022</internalNodes>
          <leafValues>0.0458162203 -0.140279874</leafValues></_>
        <_>
          <internalNodes>0 -1 1511 -0.00238556438</internalNodes>
          <leafValues>-0.0180477742 0.365572721</leafValues></_>
        <_>
          <internalNodes>0 -1 1512 -0.082376644</internalNodes>
          <leafValues>0.401612699 -0.013427929</leafValues></_>
        <_>
          <internalNodes>0 -1 1499 -0.000662961393</internalNodes>
          <leafValues>-0.130131021 0.041999694</leafValues></_>
        <_>
          <internalNodes>0 -1 1513 4.07386906e-05</internalNodes>
          <leafValues>-0.069163762 0.0835885853</leafValues></_>
        <_>
          <internalNodes>0 -1 1514 -0.406894982</internalNodes>
          <leafValues>-0.646922529 0.00855498109</leafValues></_>
        <_>
          <internalNodes>0 -1 1515 -0.0156115843</internalNodes>
          <leafValues>-0.041278217 0.13381815</leafValues></_>
        <_>
          <internalNodes>0 -1 1516 0.000463441072</internalNodes>
          <leafValues>-0.0642836541 0.0862972736</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.25066519</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1517 -0.060222961</internalNodes>
          <leafValues>0.21420373 -0.184616268</leafValues></_>
        <_>
          <internalNodes>0 -1 1518 -0.287723094</internalNodes>
          <leafValues>0.370848417 -0.0687751174</leafValues></_>
        <_>
          <internalNodes>0 -1 1519 0</internalNodes>
          <leafValues>0.148468286 -0.121129632</leafValues></_>
        <_>
          <internalNodes>0 -1 1520 -0.00572635559</internalNodes>
          <leafValues>0.0761083961 -0.233499154</leafValues></_>
        <_>
          <internalNodes>0 -1 1521 -0.00873135403</internalNodes>
          <leafValues>-0.0311526842 0.608493507</leafValues></_>
        <_>
          <internalNodes>0 -1 1522 -0.251560211</internalNodes>
          <leafValues>0.344523281 -0.0457829759</leafValues></_>
        <_>
          <internalNodes>0 -1 1523 0.0210108235</internalNodes>
          <leafValues>-0.0644821674 0.230861172</leafValues></_>
        <_>
          <internalNodes>0 -1 1524 -0.00189792283</internalNodes>
          <leafValues>-0.0199864861 0.734348893</leafValues></_>
        <_>
          <internalNodes>0 -1 1525 -0.226594523</internalNodes>
          <leafValues>-0.773379326 0.0204999689</leafValues></_>
        <_>
          <internalNodes>0 -1 1526 -0.0047405893</internalNodes>
          <leafValues>0.332795262 -0.0381923877</leafValues></_>
        <_>
          <internalNodes>0 -1 1527 0.0357540697</internalNodes>
          <leafValues>-0.0607579872 0.197893277</leafValues></_>
        <_>
          <internalNodes>0 -1 1528 -0.000275198719</internalNodes>
          <leafValues>-0.0152694313 0.760543168</leafValues></_>
        <_>
          <internalNodes>0 -1 1529 0.00422144402</internalNodes>
          <leafValues>-0.0490811616 0.202903137</leafValues></_>
        <_>
          <internalNodes>0 -1 1530 0.00672912877</internalNodes>
          <leafValues>0.0305194054 -0.341563791</leafValues></_>
        <_>
          <internalNodes>0 -1 1531 -0.350012183</internalNodes>
          <leafValues>0.6765728 -0.0166768655</leafValues></_>
        <_>
          <internalNodes>0 -1 1532 -0.000667306711</internalNodes>
          <leafValues>0.156650364 -0.0632480755</leafValues></_>
        <_>
          <internalNodes>0 -1 1519 -0.00119947805</internalNodes>
          <leafValues>-0.20409584 0.0541076027</leafValues></_>
        <_>
          <internalNodes>0 -1 1532 0.00122297439</internalNodes>
          <leafValues>-0.0644573718 0.1604096</leafValues></_>
        <_>
          <internalNodes>0 -1 1533 5.54303078e-05</internalNodes>
          <leafValues>0.0594639331 -0.151965499</leafValues></_>
        <_>
          <internalNodes>0 -1 1534 3.4796416e-05</internalNodes>
          <leafValues>0.062170051 -0.146404788</leafValues></_>
        <_>
          <internalNodes>0 -1 1535 0.0141531453</internalNodes>
          <leafValues>-0.0215620231 0.386811614</leafValues></_>
        <_>
          <internalNodes>0 -1 1536 -0.000442006567</internalNodes>
          <leafValues>0.107761286 -0.0795040503</leafValues></_>
        <_>
          <internalNodes>0 -1 1537 -0.00335981557</internalNodes>
          <leafValues>0.159689873 -0.0547262095</leafValues></_>
        <_>
          <internalNodes>0 -1 1538 -0.350443184</internalNodes>
          <leafValues>-0.125811651 0.0755460188</leafValues></_>
        <_>
          <internalNodes>0 -1 1539 -0.00329452148</internalNodes>
          <leafValues>0.015325876 -0.58221966</leafValues></_>
        <_>
          <internalNodes>0 -1 1533 -2.85346432e-05</internalNodes>
          <leafValues>-0.147158355 0.0566929765</leafValues></_>
        <_>
          <internalNodes>0 -1 1540 0.0468718112</internalNodes>
          <leafValues>-0.0422346108 0.218243614</leafValues></_>
        <_>
          <internalNodes>0 -1 1541 -0.0106296279</internalNodes>
          <leafValues>0.097665593 -0.101915963</leafValues></_>
        <_>
          <internalNodes>0 -1 1542 0.00619464088</internalNodes>
          <leafValues>-0.0769533589 0.119755745</leafValues></_>
        <_>
          <internalNodes>0 -1 1543 0.0613643005</internalNodes>
          <leafValues>-0.0569480322 0.158551261</leafValues></_>
        <_>
          <internalNodes>0 -1 1534 -0.00183247565</internalNodes>
          <leafValues>-0.113499478 0.0721879974</leafValues></_>
        <_>
          <internalNodes>0 -1 1544 -0.00979180913</internalNodes>
          <leafValues>0.139068276 -0.0600494556</leafValues></_>
        <_>
          <internalNodes>0 -1 1545 -5.23310882e-05</internalNodes>
          <leafValues>0.0630648956 -0.144748554</leafValues></_>
        <_>
          <internalNodes>0 -1 1546 -0.211143002</internalNodes>
          <leafValues>0.0197933968 -0.396753341</leafValues></_>
        <_>
          <internalNodes>0 -1 1547 2.826126e-05</internalNodes>
          <leafValues>0.0586751178 -0.124176882</leafValues></_>
        <_>
          <internalNodes>0 -1 1548 -0.706002951</internalNodes>
          <leafValues>-0.207167462 0.0403899737</leafValues></_>
        <_>
          <internalNodes>0 -1 1549 -0.0168882255</internalNodes>
          <leafValues>-0.278110415 0.0273220129</leafValues></_>
        <_>
          <internalNodes>0 -1 1550 -0.000282465917</internalNodes>
          <leafValues>-0.0125683527 0.606639743</leafValues></_>
        <_>
          <internalNodes>0 -1 1551 0.00231274008</internalNodes>
          <leafValues>0.0281948037 -0.263546288</leafValues></_>
        <_>
          <internalNodes>0 -1 1552 0.000605720328</internalNodes>
          <leafValues>-0.0576299094 0.135139272</leafValues></_>
        <_>
          <internalNodes>0 -1 1553 -1.22273177e-05</internalNodes>
          <leafValues>0.0749825388 -0.0890074447</leafValues></_>
        <_>
          <internalNodes>0 -1 1554 -0.0187298395</internalNodes>
          <leafValues>0.188475803 -0.0368547626</leafValues></_>
        <_>
          <internalNodes>0 -1 1555 0.013999857</internalNodes>
          <leafValues>-0.0457220636 0.15151678</leafValues></_>
        <_>
          <internalNodes>0 -1 1556 5.53554455e-05</internalNodes>
          <leafValues>0.043765869 -0.166763395</leafValues></_>
        <_>
          <internalNodes>0 -1 1547 0.000825389754</internalNodes>
          <leafValues>-0.0302836001 0.251992404</leafValues></_>
        <_>
          <internalNodes>0 -1 1557 -0.118340269</internalNodes>
          <leafValues>0.377134562 -0.0173869506</leafValues></_>
        <_>
          <internalNodes>0 -1 1558 -0.00362350699</internalNodes>
          <leafValues>0.0149384094 -0.472216934</leafValues></_>
        <_>
          <internalNodes>0 -1 1559 -0.00925656129</internalNodes>
          <leafValues>-0.0611435175 0.108580641</leafValues></_>
        <_>
          <internalNodes>0 -1 1560 -0.00378144672</internalNodes>
          <leafValues>0.084666431 -0.0852578208</leafValues></_>
        <_>
          <internalNodes>0 -1 1561 -0.00830532145</internalNodes>
          <leafValues>0.195445627 -0.0383246541</leafValues></_>
        <_>
          <internalNodes>0 -1 1562 0.000127382125</internalNodes>
          <leafValues>-0.0716390237 0.105868436</leafValues></_>
        <_>
          <internalNodes>0 -1 1563 0.154592395</internalNodes>
          <leafValues>0.00902880263 -0.749845743</leafValues></_>
        <_>
          <internalNodes>0 -1 1564 -0.0179596562</internalNodes>
          <leafValues>-0.496678531 0.0117707774</leafValues></_>
        <_>
          <internalNodes>0 -1 1565 -0.00694604497</internalNodes>
          <leafValues>0.161326572 -0.0417774208</leafValues></_>
        <_>
          <internalNodes>0 -1 1556 -3.42764688e-05</internalNodes>
          <leafValues>-0.143857449 0.0445299521</leafValues></_>
        <_>
          <internalNodes>0 -1 1566 -0.087980561</internalNodes>
          <leafValues>0.469770432 -0.0156243434</leafValues></_>
        <_>
          <internalNodes>0 -1 1567 0.00313215982</internalNodes>
          <leafValues>-0.0666986182 0.0974756405</leafValues></_>
        <_>
          <internalNodes>0 -1 1568 -0.00218586018</internalNodes>
          <leafValues>0.00661358843 -1</leafValues></_>
        <_>
          <internalNodes>0 -1 1569 -0.0038357235</internalNodes>
          <leafValues>-0.0809078291 0.0773201063</leafValues></_>
        <_>
          <internalNodes>0 -1 1570 -0.0571970828</internalNodes>
          <leafValues>0.208759755 -0.0335496999</leafValues></_>
        <_>
          <internalNodes>0 -1 1571 -0.0126647772</internalNodes>
          <leafValues>0.011637697 -0.571786463</leafValues></_>
        <_>
          <internalNodes>0 -1 1572 -0.0495905578</internalNodes>
          <leafValues>-0.0731507838 0.0904705077</leafValues></_>
        <_>
          <internalNodes>0 -1 1573 -0.0175464712</internalNodes>
          <leafValues>0.0335356779 -0.213067025</leafValues></_>
        <_>
          <internalNodes>0 -1 1574 -0.00327752624</internalNodes>
          <leafValues>0.127221242 -0.0550407134</leafValues></_>
        <_>
          <internalNodes>0 -1 1575 -0.00118944352</internalNodes>
          <leafValues>0.0189873166 -0.355665177</leafValues></_>
        <_>
          <internalNodes>0 -1 1576 -0.0020511304</internalNodes>
          <leafValues>-0.0290218648 0.25555715</leafValues></_>
        <_>
          <internalNodes>0 -1 1577 0.00668699667</internalNodes>
          <leafValues>-0.0572786219 0.124017246</leafValues></_>
        <_>
          <internalNodes>0 -1 1578 -0.00151722913</internalNodes>
          <leafValues>0.124143966 -0.0534644611</leafValues></_>
        <_>
          <internalNodes>0 -1 1579 0.079329893</internalNodes>
          <leafValues>-0.0307497326 0.228148565</leafValues></_>
        <_>
          <internalNodes>0 -1 1580 -0.000879192434</internalNodes>
          <leafValues>0.0609953068 -0.130080119</leafValues></_>
        <_>
          <internalNodes>0 -1 1581 -0.00666031893</internalNodes>
          <leafValues>0.149387285 -0.0482772589</leafValues></_>
        <_>
          <internalNodes>0 -1 1582 -0.460580885</internalNodes>
          <leafValues>0.602458358 -0.0114207631</leafValues></_>
        <_>
          <internalNodes>0 -1 1583 -7.98164547e-05</internalNodes>
          <leafValues>-0.10467457 0.06814228</leafValues></_>
        <_>
          <internalNodes>0 -1 1584 -0.00207290193</internalNodes>
          <leafValues>0.114498653 -0.0566472299</leafValues></_>
        <_>
          <internalNodes>0 -1 1585 0.0019700462</internalNodes>
          <leafValues>0.0130683947 -0.481731802</leafValues></_>
        <_>
          <internalNodes>0 -1 1586 -0.0984257758</internalNodes>
          <leafValues>0.52357173 -0.0125363125</leafValues></_>
        <_>
          <internalNodes>0 -1 1587 0.0611768588</internalNodes>
          <leafValues>0.0138230687 -0.505279303</leafValues></_>
        <_>
          <internalNodes>0 -1 1588 -0.048599951</internalNodes>
          <leafValues>0.00679450389 -0.812838614</leafValues></_>
        <_>
          <internalNodes>0 -1 1589 0.0461543873</internalNodes>
          <leafValues>-0.0237372965 0.277459919</leafValues></_>
        <_>
          <internalNodes>0 -1 1590 -0.000154371577</internalNodes>
          <leafValues>-0.124857374 0.0505301468</leafValues></_>
        <_>
          <internalNodes>0 -1 1591 -0.008337887</internalNodes>
          <leafValues>0.00697125681 -0.840916753</leafValues></_>
        <_>
          <internalNodes>0 -1 1592 -0.0254791174</internalNodes>
          <leafValues>-0.024200283 0.280170113</leafValues></_>
        <_>
          <internalNodes>0 -1 1593 0.00303389784</internalNodes>
          <leafValues>0.0416081101 -0.174855381</leafValues></_>
        <_>
          <internalNodes>0 -1 1594 0.109201744</internalNodes>
          <leafValues>-0.0161697194 0.402528107</leafValues></_>
        <_>
          <internalNodes>0 -1 1595 -0.0137555096</internalNodes>
          <leafValues>0.00887958333 -0.773841977</leafValues></_>
        <_>
          <internalNodes>0 -1 1596 -0.000147934392</internalNodes>
          <leafValues>-0.0112081822 0.616983473</leafValues></_>
        <_>
          <internalNodes>0 -1 1597 -0.00555965956</internalNodes>
          <leafValues>-0.216440946 0.0278512463</leafValues></_>
        <_>
          <internalNodes>0 -1 1598 -0.00283328258</internalNodes>
          <leafValues>0.118022218 -0.0514124893</leafValues></_>
        <_>
          <internalNodes>0 -1 1599 0.00148162409</internalNodes>
          <leafValues>-0.0838665292 0.0880991146</leafValues></_>
        <_>
          <internalNodes>0 -1 1600 0.0171621218</internalNodes>
          <leafValues>0.0100946566 -0.554972291</leafValues></_>
        <_>
          <internalNodes>0 -1 1601 -0.0475519001</internalNodes>
          <leafValues>0.710632801 -0.0089369677</leafValues></_>
        <_>
          <internalNodes>0 -1 1602 -0.00131610013</internalNodes>
          <leafValues>0.0715905502 -0.0784890279</leafValues></_>
        <_>
          <internalNodes>0 -1 1603 -0.123704962</internalNodes>
          <leafValues>0.422771454 -0.0161149446</leafValues></_>
        <_>
          <internalNodes>0 -1 1604 -0.0058369399</internalNodes>
          <leafValues>0.151531324 -0.042112913</leafValues></_>
        <_>
          <internalNodes>0 -1 1605 0.196629763</internalNodes>
          <leafValues>0.00749706151 -0.805532277</leafValues></_>
        <_>
          <internalNodes>0 -1 1606 0</internalNodes>
          <leafValues>0.0575329028 -0.0988528207</leafValues></_>
        <_>
          <internalNodes>0 -1 1607 0.00115072087</internalNodes>
          <leafValues>-0.0608625486 0.0969901904</leafValues></_>
        <_>
          <internalNodes>0 -1 1608 -0.101477608</internalNodes>
          <leafValues>-0.0271083377 0.208666056</leafValues></_>
        <_>
          <internalNodes>0 -1 1609 -0.026257541</internalNodes>
          <leafValues>0.0200455133 -0.338825285</leafValues></_>
        <_>
          <internalNodes>0 -1 1610 -0.0239674486</internalNodes>
          <leafValues>0.178029239 -0.0310546327</leafValues></_>
        <_>
          <internalNodes>0 -1 1611 -0.0174627081</internalNodes>
          <leafValues>-0.426016301 0.0156822745</leafValues></_>
        <_>
          <internalNodes>0 -1 1612 -0.014682794</internalNodes>
          <leafValues>0.318284065 -0.0199560076</leafValues></_>
        <_>
          <internalNodes>0 -1 1613 -0.00880068261</internalNodes>
          <leafValues>-0.0150305964 0.353516221</leafValues></_>
        <_>
          <internalNodes>0 -1 1614 0.00344092422</internalNodes>
          <leafValues>-0.0373775102 0.148794666</leafValues></_>
        <_>
          <internalNodes>0 -1 1615 -0.00980307441</internalNodes>
          <leafValues>-0.247275934 0.0235444568</leafValues></_>
        <_>
          <internalNodes>0 -1 1616 -0.242241159</internalNodes>
          <leafValues>-0.438301265 0.0129373064</leafValues></_>
        <_>
          <internalNodes>0 -1 1617 -0.0127463583</internalNodes>
          <leafValues>-0.0950209349 0.0587344281</leafValues></_>
        <_>
          <internalNodes>0 -1 1618 -0.0434665382</internalNodes>
          <leafValues>0.554281592 -0.0108963987</leafValues></_>
        <_>
          <internalNodes>0 -1 1619 -0.0506623723</internalNodes>
          <leafValues>0.37940374 -0.0154304951</leafValues></_>
        <_>
          <internalNodes>0 -1 1620 -0.0125867035</internalNodes>
          <leafValues>-0.204880208 0.029535152</leafValues></_>
        <_>
          <internalNodes>0 -1 1621 0.000253373</internalNodes>
          <leafValues>-0.0912674442 0.0682218075</leafValues></_>
        <_>
          <internalNodes>0 -1 1622 0.0191665813</internalNodes>
          <leafValues>-0.0132962279 0.458585799</leafValues></_>
        <_>
          <internalNodes>0 -1 1623 0.0487597212</internalNodes>
          <leafValues>0.00720424252 -0.838482261</leafValues></_>
        <_>
          <internalNodes>0 -1 1624 -0.0050180438</internalNodes>
          <leafValues>0.100027062 -0.0546246953</leafValues></_>
        <_>
          <internalNodes>0 -1 1625 0.00917597581</internalNodes>
          <leafValues>-0.0878776908 0.0797648206</leafValues></_>
        <_>
          <internalNodes>0 -1 1626 0.000473763299</internalNodes>
          <leafValues>-0.0651490465 0.0878932476</leafValues></_>
        <_>
          <internalNodes>0 -1 1627 -0.0361169428</internalNodes>
          <leafValues>-0.142696992 0.0434013121</leafValues></_>
        <_>
          <internalNodes>0 -1 1628 -0.0741070211</internalNodes>
          <leafValues>0.27650696 -0.0215786435</leafValues></_>
        <_>
          <internalNodes>0 -1 1629 0.0125270374</internalNodes>
          <leafValues>0.01755023 -0.358437389</leafValues></_>
        <_>
          <internalNodes>0 -1 1630 0.0128326248</internalNodes>
          <leafValues>-0.0443790518 0.160872132</leafValues></_>
        <_>
          <internalNodes>0 -1 1631 0.00018935655</internalNodes>
          <leafValues>0.028449269 -0.212879702</leafValues></_>
        <_>
          <internalNodes>0 -1 1632 2.42395254e-05</internalNodes>
          <leafValues>-0.063329041 0.097867392</leafValues></_>
        <_>
          <internalNodes>0 -1 1633 -0.196430862</internalNodes>
          <leafValues>0.736153781 -0.00818053074</leafValues></_>
        <_>
          <internalNodes>0 -1 1634 -0.145864516</internalNodes>
          <leafValues>-0.0597235449 0.112609304</leafValues></_>
        <_>
          <internalNodes>0 -1 1635 -0.0144794676</internalNodes>
          <leafValues>0.135480419 -0.0441845655</leafValues></_>
        <_>
          <internalNodes>0 -1 1636 0.00586058572</internalNodes>
          <leafValues>-0.0229430888 0.27016753</leafValues></_>
        <_>
          <internalNodes>0 -1 1637 2.91091092e-05</internalNodes>
          <leafValues>0.0488156974 -0.12154337</leafValues></_>
        <_>
          <internalNodes>0 -1 1638 0.00990945194</internalNodes>
          <leafValues>-0.0209062286 0.263206095</leafValues></_>
        <_>
          <internalNodes>0 -1 1639 -8.48429336e-05</internalNodes>
          <leafValues>0.090098612 -0.0614901856</leafValues></_>
        <_>
          <internalNodes>0 -1 1640 0.00155264547</internalNodes>
          <leafValues>0.0206174683 -0.269103944</leafValues></_>
        <_>
          <internalNodes>0 -1 1641 -0.0376500227</internalNodes>
          <leafValues>0.15610531 -0.0428743027</leafValues></_>
        <_>
          <internalNodes>0 -1 1642 0.000303575594</internalNodes>
          <leafValues>-0.0738277733 0.0981287956</leafValues></_>
        <_>
          <internalNodes>0 -1 1643 0.0149425175</internalNodes>
          <leafValues>-0.0498993099 0.114117965</leafValues></_>
        <_>
          <internalNodes>0 -1 1644 -0.00288174488</internalNodes>
          <leafValues>0.0881584436 -0.0681648105</leafValues></_>
        <_>
          <internalNodes>0 -1 1645 0.00531754503</internalNodes>
          <leafValues>-0.0633477643 0.0974339619</leafValues></_>
        <_>
          <internalNodes>0 -1 1646 -0.0329055153</internalNodes>
          <leafValues>-0.05011243 0.1264752</leafValues></_>
        <_>
          <internalNodes>0 -1 1647 -0.0263671093</internalNodes>
          <leafValues>0.0228326526 -0.334670573</leafValues></_>
        <_>
          <internalNodes>0 -1 1648 0.0229528286</internalNodes>
          <leafValues>0.0215155594 -0.242433891</leafValues></_>
        <_>
          <internalNodes>0 -1 1649 0.00513541885</internalNodes>
          <leafValues>-0.063494198 0.0980364233</leafValues></_>
        <_>
          <internalNodes>0 -1 1631 -8.52015946e-05</internalNodes>
          <leafValues>-0.154909179 0.0370916538</leafValues></_>
        <_>
          <internalNodes>0 -1 1650 -0.180069089</internalNodes>
          <leafValues>0.444215745 -0.0143394656</leafValues></_>
        <_>
          <internalNodes>0 -1 1651 -0.0405461714</internalNodes>
          <leafValues>-0.643413663 0.00983458571</leafValues></_>
        <_>
          <internalNodes>0 -1 1652 -0.635242164</internalNodes>
          <leafValues>0.256926477 -0.0230526663</leafValues></_>
        <_>
          <internalNodes>0 -1 1653 -0.0230626464</internalNodes>
          <leafValues>-0.662914157 0.00944293942</leafValues></_>
        <_>
          <internalNodes>0 -1 1654 -0.113946907</internalNodes>
          <leafValues>-0.076614961 0.0761827454</leafValues></_>
        <_>
          <internalNodes>0 -1 1655 -0.200371593</internalNodes>
          <leafValues>0.0413730256 -0.141789153</leafValues></_>
        <_>
          <internalNodes>0 -1 1656 -0.0722673014</internalNodes>
          <leafValues>0.344429731 -0.0181707907</leafValues></_>
        <_>
          <internalNodes>0 -1 1657 -0.00578144658</internalNodes>
          <leafValues>-0.646069109 0.00918748602</leafValues></_>
        <_>
          <internalNodes>0 -1 1658 -0.215874061</internalNodes>
          <leafValues>0.351501763 -0.016768923</leafValues></_>
        <_>
          <internalNodes>0 -1 1659 -0.00233410485</internalNodes>
          <leafValues>0.147906661 -0.0372875258</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.18251753</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1660 0.0454330817</internalNodes>
          <leafValues>-0.238975435 0.205946609</leafValues></_>
        <_>
          <internalNodes>0 -1 1661 0.0271125864</internalNodes>
          <leafValues>-0.090858683 0.291285038</leafValues></_>
        <_>
          <internalNodes>0 -1 1662 -0.00418597879</internalNodes>
          <leafValues>0.109047972 -0.195824921</leafValues></_>
        <_>
          <internalNodes>0 -1 1663 -0.000506214448</internalNodes>
          <leafValues>-0.0244792216 0.768185973</leafValues></_>
        <_>
          <internalNodes>0 -1 1664 4.14096758e-05</internalNodes>
          <leafValues>-0.0912282094 0.152858198</leafValues></_>
        <_>
          <internalNodes>0 -1 1665 -5.11984254e-05</internalNodes>
          <leafValues>-0.221811041 0.0639569536</leafValues></_>
        <_>
          <internalNodes>0 -1 1666 -0.16097635</internalNodes>
          <leafValues>0.260204107 -0.0519614071</leafValues></_>
        <_>
          <internalNodes>0 -1 1667 -0.0140299927</internalNodes>
          <leafValues>0.347821146 -0.0422777832</leafValues></_>
        <_>
          <internalNodes>0 -1 1668 -0.0417707786</internalNodes>
          <leafValues>-0.0388487019 0.325918555</leafValues></_>
        <_>
          <internalNodes>0 -1 1669 -3.70247944e-05</internalNodes>
          <leafValues>0.0728176087 -0.163662642</leafValues></_>
        <_>
          <internalNodes>0 -1 1670 0.0519518778</internalNodes>
          <leafValues>-0.0358415172 0.302826881</leafValues></_>
        <_>
          <internalNodes>0 -1 1671 0.00610921672</internalNodes>
          <leafValues>-0.0895030499 0.129458189</leafValues></_>
        <_>
          <internalNodes>0 -1 1672 -2.46584896e-05</internalNodes>
          <leafValues>0.0803276151 -0.127559736</leafValues></_>
        <_>
          <internalNodes>0 -1 1673 0.00214969553</internalNodes>
          <leafValues>-0.07616207 0.122296371</leafValues></_>
        <_>
          <internalNodes>0 -1 1674 -0.115903743</internalNodes>
          <leafValues>0.366473675 -0.0261776</leafValues></_>
        <_>
          <internalNodes>0 -1 1675 0.00177658885</internalNodes>
          <leafValues>0.0231994744 -0.426613182</leafValues></_>
        <_>
          <internalNodes>0 -1 1676 0.000628792099</internalNodes>
          <leafValues>-0.0123044886 0.761042118</leafValues></_>
        <_>
          <internalNodes>0 -1 1677 0.000245161471</internalNodes>
          <leafValues>0.0344085917 -0.25525263</leafValues></_>
        <_>
          <internalNodes>0 -1 1678 0.00424924958</internalNodes>
          <leafValues>-0.0471387804 0.178443119</leafValues></_>
        <_>
          <internalNodes>0 -1 1679 -0.0509550236</internalNodes>
          <leafValues>0.390214503 -0.0220083874</leafValues></_>
        <_>
          <internalNodes>0 -1 1680 0.00157704484</internalNodes>
          <leafValues>-0.0546981543 0.165198833</leafValues></_>
        <_>
          <internalNodes>0 -1 1681 0.00574995298</internalNodes>
          <leafValues>-0.0524527766 0.166030049</leafValues></_>
        <_>
          <internalNodes>0 -1 1682 -0.00447427575</internalNodes>
          <leafValues>0.244558111 -0.0384762548</leafValues></_>
        <_>
          <internalNodes>0 -1 1665 6.57788769e-05</internalNodes>
          <leafValues>0.0507769361 -0.200568572</leafValues></_>
        <_>
          <internalNodes>0 -1 1683 -0.00227535143</internalNodes>
          <leafValues>0.211824074 -0.0399274789</leafValues></_>
        <_>
          <internalNodes>0 -1 1684 -0.0327862427</internalNodes>
          <leafValues>-0.513501704 0.0174302272</leafValues></_>
        <_>
          <internalNodes>0 -1 1685 0.23596108</internalNodes>
          <leafValues>0.00938896742 -0.694279432</leafValues></_>
        <_>
          <internalNodes>0 -1 1686 -0.120682865</internalNodes>
          <leafValues>0.361875981 -0.0229840577</leafValues></_>
        <_>
          <internalNodes>0 -1 1687 -0.0162838027</internalNodes>
          <leafValues>-0.490672439 0.0165708698</leafValues></_>
        <_>
          <internalNodes>0 -1 1688 -0.0234627947</internalNodes>
          <leafValues>0.0208184775 -0.330205917</leafValues></_>
        <_>
          <internalNodes>0 -1 1689 -0.00892644189</internalNodes>
          <leafValues>-0.0405691043 0.238568932</leafValues></_>
        <_>
          <internalNodes>0 -1 1690 -2.47079606e-05</internalNodes>
          <leafValues>0.0630142316 -0.125231147</leafValues></_>
        <_>
          <internalNodes>0 -1 1691 0.126181394</internalNodes>
          <leafValues>-0.0142950071 0.529626369</leafValues></_>
        <_>
          <internalNodes>0 -1 1692 -0.116806149</internalNodes>
          <leafValues>0.397865713 -0.018399341</leafValues></_>
        <_>
          <internalNodes>0 -1 1693 -0.000868097413</internalNodes>
          <leafValues>0.0120803714 -0.65411526</leafValues></_>
        <_>
          <internalNodes>0 -1 1694 -3.44283835e-05</internalNodes>
          <leafValues>-0.136292309 0.0502359457</leafValues></_>
        <_>
          <internalNodes>0 -1 1695 0.114104286</internalNodes>
          <leafValues>-0.0144698061 0.487077713</leafValues></_>
        <_>
          <internalNodes>0 -1 1696 -0.0648080781</internalNodes>
          <leafValues>0.734480441 -0.00834954716</leafValues></_>
        <_>
          <internalNodes>0 -1 1677 -0.000288360112</internalNodes>
          <leafValues>-0.203043848 0.0343078934</leafValues></_>
        <_>
          <internalNodes>0 -1 1697 0.000572770892</internalNodes>
          <leafValues>-0.011164207 0.662704825</leafValues></_>
        <_>
          <internalNodes>0 -1 1698 -0.00353402575</internalNodes>
          <leafValues>0.0163766909 -0.460342318</leafValues></_>
        <_>
          <internalNodes>0 -1 1699 0.00454324763</internalNodes>
          <leafValues>-0.0795152336 0.0854610726</leafValues></_>
        <_>
          <internalNodes>0 -1 1700 0.02268162</internalNodes>
          <leafValues>-0.0403523259 0.188574865</leafValues></_>
        <_>
          <internalNodes>0 -1 1701 -0.0181978941</internalNodes>
          <leafValues>-0.660287976 0.0109489392</leafValues></_>
        <_>
          <internalNodes>0 -1 1702 -0.593442857</internalNodes>
          <leafValues>-0.693651199 0.00820027851</leafValues></_>
        <_>
          <internalNodes>0 -1 1703 2.60130946e-05</internalNodes>
          <leafValues>0.0504823513 -0.135965064</leafValues></_>
        <_>
          <internalNodes>0 -1 1704 0.0011386096</internalNodes>
          <leafValues>-0.0695718601 0.0964980125</leafValues></_>
        <_>
          <internalNodes>0 -1 1705 -0.00138593011</internalNodes>
          <leafValues>-0.286579549 0.0245010871</leafValues></_>
        <_>
          <internalNodes>0 -1 1706 0.000840106863</internalNodes>
          <leafValues>-0.00989149045 0.727893353</leafValues></_>
        <_>
          <internalNodes>0 -1 1707 -0.0240918845</internalNodes>
          <leafValues>0.109091014 -0.0626150072</leafValues></_>
        <_>
          <internalNodes>0 -1 1708 -0.0493157357</internalNodes>
          <leafValues>-0.279108882 0.0287214443</leafValues></_>
        <_>
          <internalNodes>0 -1 1709 -0.205711007</internalNodes>
          <leafValues>0.416433245 -0.0167467538</leafValues></_>
        <_>
          <internalNodes>0 -1 1710 0.192577928</internalNodes>
          <leafValues>0.0113447113 -0.648044467</leafValues></_>
        <_>
          <internalNodes>0 -1 1711 -0.000631381874</internalNodes>
          <leafValues>0.0970449671 -0.0713190511</leafValues></_>
        <_>
          <internalNodes>0 -1 1712 -0.0803010464</internalNodes>
          <leafValues>0.276490808 -0.0235125665</leafValues></_>
        <_>
          <internalNodes>0 -1 1713 -0.211130351</internalNodes>
          <leafValues>-0.0468648709 0.180359408</leafValues></_>
        <_>
          <internalNodes>0 -1 1714 2.80114764e-05</internalNodes>
          <leafValues>-0.0712796822 0.0968479067</leafValues></_>
        <_>
          <internalNodes>0 -1 1715 -0.0128541086</internalNodes>
          <leafValues>0.141564935 -0.0522881709</leafValues></_>
        <_>
          <internalNodes>0 -1 1716 6.70659429e-05</internalNodes>
          <leafValues>0.0395820402 -0.177438438</leafValues></_>
        <_>
          <internalNodes>0 -1 1717 -0.0287681147</internalNodes>
          <leafValues>0.0426428318 -0.177122861</leafValues></_>
        <_>
          <internalNodes>0 -1 1718 -0.00187377352</internalNodes>
          <leafValues>0.0934669375 -0.0727523193</leafValues></_>
        <_>
          <internalNodes>0 -1 1719 0.0825132281</internalNodes>
          <leafValues>0.0298581515 -0.261205763</leafValues></_>
        <_>
          <internalNodes>0 -1 1720 -0.00103487889</internalNodes>
          <leafValues>-0.0113178156 0.614388108</leafValues></_>
        <_>
          <internalNodes>0 -1 1721 -0.19025594</internalNodes>
          <leafValues>0.0129682431 -0.54262501</leafValues></_>
        <_>
          <internalNodes>0 -1 1722 -0.0006697512</internalNodes>
          <leafValues>-0.0125695895 0.533817708</leafValues></_>
        <_>
          <internalNodes>0 -1 1723 -0.000644332904</internalNodes>
          <leafValues>0.0894514844 -0.0694221705</leafValues></_>
        <_>
          <internalNodes>0 -1 1724 -0.0453829467</internalNodes>
          <leafValues>0.701817036 -0.00869608484</leafValues></_>
        <_>
          <internalNodes>0 -1 1725 -0.0297867246</internalNodes>
          <leafValues>-0.559359372 0.0125405397</leafValues></_>
        <_>
          <internalNodes>0 -1 1726 0.0537876226</internalNodes>
          <leafValues>0.00548534095 -0.922281265</leafValues></_>
        <_>
          <internalNodes>0 -1 1727 -0.203609928</internalNodes>
          <leafValues>0.529336154 -0.0134995123</leafValues></_>
        <_>
          <internalNodes>0 -1 1728 -0.24877505</internalNodes>
          <leafValues>0.536506951 -0.0106715998</leafValues></_>
        <_>
          <internalNodes>0 -1 1729 0.000139681186</internalNodes>
          <leafValues>0.039933145 -0.161593959</leafValues></_>
        <_>
          <internalNodes>0 -1 1730 -0.177031338</internalNodes>
          <leafValues>0.648357391 -0.0105501153</leafValues></_>
        <_>
          <internalNodes>0 -1 1731 -0.0863068104</internalNodes>
          <leafValues>0.417241693 -0.0139099732</leafValues></_>
        <_>
          <internalNodes>0 -1 1732 0.17618461</internalNodes>
          <leafValues>0.00893472787 -0.739957929</leafValues></_>
        <_>
          <internalNodes>0 -1 1733 -0.0171692502</internalNodes>
          <leafValues>-0.858630896 0.00543721532</leafValues></_>
        <_>
          <internalNodes>0 -1 1734 -0.00113192829</internalNodes>
          <leafValues>0.14883928 -0.0407785475</leafValues></_>
        <_>
          <internalNodes>0 -1 1735 0.090074569</internalNodes>
          <leafValues>-0.0258302502 0.253909171</leafValues></_>
        <_>
          <internalNodes>0 -1 1729 -0.000472047133</internalNodes>
          <leafValues>-0.22231625 0.0301012658</leafValues></_>
        <_>
          <internalNodes>0 -1 1736 -0.00360497786</internalNodes>
          <leafValues>0.105235614 -0.0626815483</leafValues></_>
        <_>
          <internalNodes>0 -1 1737 0.00978047494</internalNodes>
          <leafValues>-0.0220546592 0.301722825</leafValues></_>
        <_>
          <internalNodes>0 -1 1738 -0.00294227432</internalNodes>
          <leafValues>0.130407408 -0.0498639755</leafValues></_>
        <_>
          <internalNodes>0 -1 1716 -9.22697654e-05</internalNodes>
          <leafValues>-0.185164303 0.0391906686</leafValues></_>
        <_>
          <internalNodes>0 -1 1738 0.000945817563</internalNodes>
          <leafValues>-0.0616819151 0.117136575</leafValues></_>
        <_>
          <internalNodes>0 -1 1739 -0.00328261661</internalNodes>
          <leafValues>-0.135011271 0.0511240363</leafValues></_>
        <_>
          <internalNodes>0 -1 1740 -0.0103570726</internalNodes>
          <leafValues>-0.169746563 0.040565867</leafValues></_>
        <_>
          <internalNodes>0 -1 1741 0.000473835738</internalNodes>
          <leafValues>-0.0631728843 0.105664127</leafValues></_>
        <_>
          <internalNodes>0 -1 1742 0.0010426013</internalNodes>
          <leafValues>-0.0679451972 0.096075736</leafValues></_>
        <_>
          <internalNodes>0 -1 1743 -0.071691297</internalNodes>
          <leafValues>-0.0311959647 0.216947779</leafValues></_>
        <_>
          <internalNodes>0 -1 1744 -0.00720006553</internalNodes>
          <leafValues>-0.0111313872 0.554363012</leafValues></_>
        <_>
          <internalNodes>0 -1 1745 0.0263917353</internalNodes>
          <leafValues>-0.0112251928 0.506252646</leafValues></_>
        <_>
          <internalNodes>0 -1 1746 -0.0022832565</internalNodes>
          <leafValues>-0.0894075632 0.0667051896</leafValues></_>
        <_>
          <internalNodes>0 -1 1747 -0.000393536116</internalNodes>
          <leafValues>0.0938761011 -0.0717076585</leafValues></_>
        <_>
          <internalNodes>0 -1 1748 -2.67992309e-05</internalNodes>
          <leafValues>0.0615693443 -0.0964736864</leafValues></_>
        <_>
          <internalNodes>0 -1 1749 2.61768037e-05</internalNodes>
          <leafValues>0.049216412 -0.121214993</leafValues></_>
        <_>
          <internalNodes>0 -1 1750 0.000561900903</internalNodes>
          <leafValues>-0.0495835207 0.121551454</leafValues></_>
        <_>
          <internalNodes>0 -1 1751 -0.0126454793</internalNodes>
          <leafValues>-0.443950146 0.0146230767</leafValues></_>
        <_>
          <internalNodes>0 -1 1752 -0.00136131025</internalNodes>
          <leafValues>0.120621555 -0.0520038046</leafValues></_>
        <_>
          <internalNodes>0 -1 1753 -0.0230817795</internalNodes>
          <leafValues>-0.681205451 0.00930221844</leafValues></_>
        <_>
          <internalNodes>0 -1 1754 -0.00259991875</internalNodes>
          <leafValues>-0.188477769 0.0296301246</leafValues></_>
        <_>
          <internalNodes>0 -1 1755 0.172528923</internalNodes>
          <leafValues>0.00900615193 -0.624676406</leafValues></_>
        <_>
          <internalNodes>0 -1 1756 0.280344129</internalNodes>
          <leafValues>0.00955196843 -0.543106139</leafValues></_>
        <_>
          <internalNodes>0 -1 1757 -0.0311294943</internalNodes>
          <leafValues>-0.0470875129 0.12889415</leafValues></_>
        <_>
          <internalNodes>0 -1 1758 -0.201889142</internalNodes>
          <leafValues>0.0946253315 -0.0937607214</leafValues></_>
        <_>
          <internalNodes>0 -1 1759 -5.52099373e-05</internalNodes>
          <leafValues>-0.136633888 0.0461296327</leafValues></_>
        <_>
          <internalNodes>0 -1 1760 -0.00176335173</internalNodes>
          <leafValues>0.0730185062 -0.0813889131</leafValues></_>
        <_>
          <internalNodes>0 -1 1761 0.00164913456</internalNodes>
          <leafValues>-0.0574726649 0.126001373</leafValues></_>
        <_>
          <internalNodes>0 -1 1762 0.00377303199</internalNodes>
          <leafValues>0.0293787811 -0.219140455</leafValues></_>
        <_>
          <internalNodes>0 -1 1763 -0.0960683078</internalNodes>
          <leafValues>-0.130390331 0.0439474508</leafValues></_>
        <_>
          <internalNodes>0 -1 1694 8.54834943e-05</internalNodes>
          <leafValues>0.0467545763 -0.131011039</leafValues></_>
        <_>
          <internalNodes>0 -1 1764 -0.00418918347</internalNodes>
          <leafValues>0.201558903 -0.0325989351</leafValues></_>
        <_>
          <internalNodes>0 -1 1765 -0.00248450832</internalNodes>
          <leafValues>-0.0153034246 0.379721075</leafValues></_>
        <_>
          <internalNodes>0 -1 1766 0.000671400921</internalNodes>
          <leafValues>-0.055068139 0.117623188</leafValues></_>
        <_>
          <internalNodes>0 -1 1767 0.00164995075</internalNodes>
          <leafValues>0.02018594 -0.318609864</leafValues></_>
        <_>
          <internalNodes>0 -1 1768 -0.0495369285</internalNodes>
          <leafValues>0.400535971 -0.0158451218</leafValues></_>
        <_>
          <internalNodes>0 -1 1769 8.83760586e-05</internalNodes>
          <leafValues>-0.0739431456 0.0825195238</leafValues></_>
        <_>
          <internalNodes>0 -1 1770 -0.03111564</internalNodes>
          <leafValues>-0.253751874 0.0246664602</leafValues></_>
        <_>
          <internalNodes>0 -1 1771 -0.0157572571</internalNodes>
          <leafValues>0.0171956029 -0.371162385</leafValues></_>
        <_>
          <internalNodes>0 -1 1772 -0.117121778</internalNodes>
          <leafValues>-0.0400014035 0.164448246</leafValues></_>
        <_>
          <internalNodes>0 -1 1773 -0.00775037054</internalNodes>
          <leafValues>0.0103624882 -0.687473774</leafValues></_>
        <_>
          <internalNodes>0 -1 1774 -0.00311460532</internalNodes>
          <leafValues>-0.0206595156 0.309739918</leafValues></_>
        <_>
          <internalNodes>0 -1 1775 -0.00153277954</internalNodes>
          <leafValues>0.0172966979 -0.40179953</leafValues></_>
        <_>
          <internalNodes>0 -1 1776 -0.0406380519</internalNodes>
          <leafValues>0.156433582 -0.0391436778</leafValues></_>
        <_>
          <internalNodes>0 -1 1777 0.00460316241</internalNodes>
          <leafValues>0.00858095475 -0.697674513</leafValues></_>
        <_>
          <internalNodes>0 -1 1778 0.0026706066</internalNodes>
          <leafValues>0.0550660677 -0.100869469</leafValues></_>
        <_>
          <internalNodes>0 -1 1759 5.54213366e-05</internalNodes>
          <leafValues>0.0461518392 -0.126071006</leafValues></_>
        <_>
          <internalNodes>0 -1 1779 0.00122625474</internalNodes>
          <leafValues>-0.0607527457 0.106358245</leafValues></_>
        <_>
          <internalNodes>0 -1 1780 8.97255668e-05</internalNodes>
          <leafValues>0.0383426845 -0.152665958</leafValues></_>
        <_>
          <internalNodes>0 -1 1781 0.00589024927</internalNodes>
          <leafValues>-0.0293605998 0.203932881</leafValues></_>
        <_>
          <internalNodes>0 -1 1782 2.83388508e-05</internalNodes>
          <leafValues>0.0471730605 -0.1290562</leafValues></_>
        <_>
          <internalNodes>0 -1 1783 -0.000609023205</internalNodes>
          <leafValues>-0.00963394437 0.570049405</leafValues></_>
        <_>
          <internalNodes>0 -1 1784 -0.00872951373</internalNodes>
          <leafValues>0.00966302399 -0.693939805</leafValues></_>
        <_>
          <internalNodes>0 -1 1785 -0.000357556361</internalNodes>
          <leafValues>-0.0149448588 0.413347006</leafValues></_>
        <_>
          <internalNodes>0 -1 1786 -0.00414490933</internalNodes>
          <leafValues>-0.0693328008 0.0796472058</leafValues></_>
        <_>
          <internalNodes>0 -1 1787 0.00351444469</internalNodes>
          <leafValues>-0.0278188717 0.203873292</leafValues></_>
        <_>
          <internalNodes>0 -1 1788 -0.171237856</internalNodes>
          <leafValues>0.436825603 -0.0129382964</leafValues></_>
        <_>
          <internalNodes>0 -1 1789 -0.666335344</internalNodes>
          <leafValues>-0.493460029 0.013278001</leafValues></_>
        <_>
          <internalNodes>0 -1 1790 -0.169862643</internalNodes>
          <leafValues>0.519352555 -0.0118066054</leafValues></_>
        <_>
          <internalNodes>0 -1 1791 -0.93328917</internalNodes>
          <leafValues>-0.57795161 0.0116272131</leafValues></_>
        <_>
          <internalNodes>0 -1 1792 -0.0405759439</internalNodes>
          <leafValues>0.257156163 -0.0236462671</leafValues></_>
        <_>
          <internalNodes>0 -1 1793 3.93926457e-05</internalNodes>
          <leafValues>-0.0725643858 0.076005578</leafValues></_>
        <_>
          <internalNodes>0 -1 1794 0.0577897392</internalNodes>
          <leafValues>-0.0211102441 0.296441495</leafValues></_>
        <_>
          <internalNodes>0 -1 1795 0.000150922802</internalNodes>
          <leafValues>-0.0529607534 0.113305777</leafValues></_>
        <_>
          <internalNodes>0 -1 1796 -0.00907094032</internalNodes>
          <leafValues>-0.0137353269 0.42662558</leafValues></_>
        <_>
          <internalNodes>0 -1 1797 0.0165990181</internalNodes>
          <leafValues>0.0127794826 -0.457923084</leafValues></_>
        <_>
          <internalNodes>0 -1 1798 -0.000861401088</internalNodes>
          <leafValues>-0.126782909 0.0438447408</leafValues></_>
        <_>
          <internalNodes>0 -1 1799 0.0135729378</internalNodes>
          <leafValues>-0.0233579576 0.284073621</leafValues></_>
        <_>
          <internalNodes>0 -1 1800 -0.142381519</internalNodes>
          <leafValues>0.463207155 -0.0111692213</leafValues></_>
        <_>
          <internalNodes>0 -1 1801 -0.00199402496</internalNodes>
          <leafValues>-0.189650729 0.0313355476</leafValues></_>
        <_>
          <internalNodes>0 -1 1802 0.00792703591</internalNodes>
          <leafValues>-0.0401001424 0.150449485</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.20628059</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1803 -0.133944899</internalNodes>
          <leafValues>0.216228992 -0.205064133</leafValues></_>
        <_>
          <internalNodes>0 -1 1804 -0.0471172109</internalNodes>
          <leafValues>-0.116242133 0.242454365</leafValues></_>
        <_>
          <internalNodes>0 -1 1805 -0.211333692</internalNodes>
          <leafValues>0.384161502 -0.0569924414</leafValues></_>
        <_>
          <internalNodes>0 -1 1806 3.77448378e-05</internalNodes>
          <leafValues>-0.112606853 0.170868024</leafValues></_>
        <_>
          <internalNodes>0 -1 1807 0.00563356886</internalNodes>
          <leafValues>-0.065031223 0.238866642</leafValues></_>
        <_>
          <internalNodes>0 -1 1808 -0.18454282</internalNodes>
          <leafValues>0.301389247 -0.0476456061</leafValues></_>
        <_>
          <internalNodes>0 -1 1809 0.000219327936</internalNodes>
          <leafValues>-0.0173330233 0.646550119</leafValues></_>
        <_>
          <internalNodes>0 -1 1810 0.000696289469</internalNodes>
          <leafValues>-0.0912640616 0.127894253</leafValues></_>
        <_>
          <internalNodes>0 -1 1811 -1.22493529e-05</internalNodes>
          <leafValues>0.0858888477 -0.151642874</leafValues></_>
        <_>
          <internalNodes>0 -1 1812 -0.0278918222</internalNodes>
          <leafValues>0.491330534 -0.0238611549</leafValues></_>
        <_>
          <internalNodes>0 -1 1813 -0.00198202161</internalNodes>
          <leafValues>-0.0349644981 0.312128842</leafValues></_>
        <_>
          <internalNodes>0 -1 1814 -0.00524453167</internalNodes>
          <leafValues>0.124605678 -0.0834159702</leafValues></_>
        <_>
          <internalNodes>0 -1 1815 0.000195145709</internalNodes>
          <leafValues>0.0480531827 -0.227372676</leafValues></_>
        <_>
          <internalNodes>0 -1 1816 -0.00177562144</internalNodes>
          <leafValues>0.162283435 -0.0757325292</leafValues></_>
        <_>
          <internalNodes>0 -1 1816 0.00386465527</internalNodes>
          <leafValues>-0.0638835356 0.165089026</leafValues></_>
        <_>
          <internalNodes>0 -1 1817 -0.175264657</internalNodes>
          <leafValues>0.106404081 -0.110899083</leafValues></_>
        <_>
          <internalNodes>0 -1 1818 0.00146870897</internalNodes>
          <leafValues>-0.0806190744 0.115727231</leafValues></_>
        <_>
          <internalNodes>0 -1 1819 -3.69070221e-05</internalNodes>
          <leafValues>-0.205555573 0.0473873429</leafValues></_>
        <_>
          <internalNodes>0 -1 1819 7.07960426e-05</internalNodes>
          <leafValues>0.0433357693 -0.209953204</leafValues></_>
        <_>
          <internalNodes>0 -1 1820 -0.159535259</internalNodes>
          <leafValues>-0.217999905 0.0489440598</leafValues></_>
        <_>
          <internalNodes>0 -1 1821 -0.0269354656</internalNodes>
          <leafValues>0.20864439 -0.0449910723</leafValues></_>
        <_>
          <internalNodes>0 -1 1822 0.00715403445</internalNodes>
          <leafValues>-0.0619066544 0.151604503</leafValues></_>
        <_>
          <internalNodes>0 -1 1823 -0.277072787</internalNodes>
          <leafValues>-0.506922305 0.0176736601</leafValues></_>
        <_>
          <internalNodes>0 -1 1824 -0.0646654591</internalNodes>
          <leafValues>-0.403970242 0.0185982287</leafValues></_>
        <_>
          <internalNodes>0 -1 1825 -4.99025045e-05</internalNodes>
          <leafValues>0.112878032 -0.0778957158</leafValues></_>
        <_>
          <internalNodes>0 -1 1826 0.000209498583</internalNodes>
          <leafValues>0.0448815301 -0.182901755</leafValues></_>
        <_>
          <internalNodes>0 -1 1827 -0.00147168105</internalNodes>
          <leafValues>-0.0227863062 0.337875009</leafValues></_>
        <_>
          <internalNodes>0 -1 1804 -0.0345913023</internalNodes>
          <leafValues>0.0318153054 -0.283048093</leafValues></_>
        <_>
          <internalNodes>0 -1 1828 -0.000229829529</internalNodes>
          <leafValues>-0.0143593242 0.611995101</leafValues></_>
        <_>
          <internalNodes>0 -1 1829 3.51222479e-05</internalNodes>
          <leafValues>0.0617753491 -0.117972769</leafValues></_>
        <_>
          <internalNodes>0 -1 1829 0.00075181073</internalNodes>
          <leafValues>-0.0379494578 0.262091011</leafValues></_>
        <_>
          <internalNodes>0 -1 1830 -0.0518656448</internalNodes>
          <leafValues>0.911768019 -0.00678390404</leafValues></_>
        <_>
          <internalNodes>0 -1 1831 -0.0251710825</internalNodes>
          <leafValues>-0.100211233 0.0739130974</leafValues></_>
        <_>
          <internalNodes>0 -1 1832 -0.0174992979</internalNodes>
          <leafValues>-0.248417109 0.0326360278</leafValues></_>
        <_>
          <internalNodes>0 -1 1833 -0.00248634117</internalNodes>
          <leafValues>0.070452407 -0.114565618</leafValues></_>
        <_>
          <internalNodes>0 -1 1834 -0.0554205142</internalNodes>
          <leafValues>-0.0802133977 0.115573578</leafValues></_>
        <_>
          <internalNodes>0 -1 1835 -0.00128298183</internalNodes>
          <leafValues>-0.0122614307 0.597950041</leafValues></_>
        <_>
          <internalNodes>0 -1 1836 -0.224538356</internalNodes>
          <leafValues>0.014789355 -0.55607748</leafValues></_>
        <_>
          <internalNodes>0 -1 1837 -0.111144736</internalNodes>
          <leafValues>0.514913917 -0.0146728391</leafValues></_>
        <_>
          <internalNodes>0 -1 1838 -0.00293875625</internalNodes>
          <leafValues>0.17757681 -0.0398441404</leafValues></_>
        <_>
          <internalNodes>0 -1 1839 -0.00895211101</internalNodes>
          <leafValues>0.359380662 -0.0181532931</leafValues></_>
        <_>
          <internalNodes>0 -1 1840 -0.000231627389</internalNodes>
          <leafValues>-0.17452836 0.0406617783</leafValues></_>
        <_>
          <internalNodes>0 -1 1841 -0.000418809359</internalNodes>
          <leafValues>0.115087368 -0.056354519</leafValues></_>
        <_>
          <internalNodes>0 -1 1841 0.000361612823</internalNodes>
          <leafValues>-0.0756994486 0.13164705</leafValues></_>
        <_>
          <internalNodes>0 -1 1842 9.69434041e-05</internalNodes>
          <leafValues>0.0414887965 -0.177804947</leafValues></_>
        <_>
          <internalNodes>0 -1 1842 -0.000100755431</internalNodes>
          <leafValues>-0.176859662 0.0399949998</leafValues></_>
        <_>
          <internalNodes>0 -1 1843 0.252187192</internalNodes>
          <leafValues>0.025100721 -0.286024362</leafValues></_>
        <_>
          <internalNodes>0 -1 1844 0.00462801754</internalNodes>
          <leafValues>-0.0554683246 0.123306513</leafValues></_>
        <_>
          <internalNodes>0 -1 1844 0.0559164323</internalNodes>
          <leafValues>0.0111796223 -0.615413785</leafValues></_>
        <_>
          <internalNodes>0 -1 1845 0.0209818929</internalNodes>
          <leafValues>0.0275920853 -0.228238881</leafValues></_>
        <_>
          <internalNodes>0 -1 1846 -0.124368928</internalNodes>
          <leafValues>-0.0512394495 0.151106015</leafValues></_>
        <_>
          <internalNodes>0 -1 1847 0.110864989</internalNodes>
          <leafValues>0.0130665312 -0.530635655</leafValues></_>
        <_>
          <internalNodes>0 -1 1848 0.00223142747</internalNodes>
          <leafValues>-0.0606556721 0.113118902</leafValues></_>
        <_>
          <internalNodes>0 -1 1849 -0.00873807073</internalNodes>
          <leafValues>-0.0122423396 0.555675864</leafValues></_>
        <_>
          <internalNodes>0 -1 1850 0.0136865806</internalNodes>
          <leafValues>0.041156318 -0.204655826</leafValues></_>
        <_>
          <internalNodes>0 -1 1851 0.0100041544</internalNodes>
          <leafValues>-0.0503558405 0.131082028</leafValues></_>
        <_>
          <internalNodes>0 -1 1852 -0.0777500495</internalNodes>
          <leafValues>0.34303847 -0.0199351721</leafValues></_>
        <_>
          <internalNodes>0 -1 1853 -0.294055074</internalNodes>
          <leafValues>-0.592960536 0.0130748581</leafValues></_>
        <_>
          <internalNodes>0 -1 1854 -0.231574878</internalNodes>
          <leafValues>0.16971156 -0.038216833</leafValues></_>
        <_>
          <internalNodes>0 -1 1855 -0.102924168</internalNodes>
          <leafValues>-0.153954998 0.0513370149</leafValues></_>
        <_>
          <internalNodes>0 -1 1856 -0.001347885</internalNodes>
          <leafValues>0.0171039123 -0.359941483</leafValues></_>
        <_>
          <internalNodes>0 -1 1857 -0.0122614456</internalNodes>
          <leafValues>-0.0281237997 0.239582196</leafValues></_>
        <_>
          <internalNodes>0 -1 1858 -0.0863865316</internalNodes>
          <leafValues>0.196752906 -0.0334620737</leafValues></_>
        <_>
          <internalNodes>0 -1 1859 -0.114476934</internalNodes>
          <leafValues>-0.588374972 0.0110870395</leafValues></_>
        <_>
          <internalNodes>0 -1 1860 0.00304309744</internalNodes>
          <leafValues>0.0341106281 -0.173374549</leafValues></_>
        <_>
          <internalNodes>0 -1 1861 -0.023334071</internalNodes>
          <leafValues>0.268474847 -0.0303347167</leafValues></_>
        <_>
          <internalNodes>0 -1 1862 -0.00120422733</internalNodes>
          <leafValues>0.0155175198 -0.425105065</leafValues></_>
        <_>
          <internalNodes>0 -1 1863 -0.012695279</internalNodes>
          <leafValues>-0.546375036 0.0110741025</leafValues></_>
        <_>
          <internalNodes>0 -1 1864 -0.00218497217</internalNodes>
          <leafValues>-0.017228879 0.395679176</leafValues></_>
        <_>
          <internalNodes>0 -1 1865 0.199326485</internalNodes>
          <leafValues>-0.0147358831 0.42218256</leafValues></_>
        <_>
          <internalNodes>0 -1 1866 0</internalNodes>
          <leafValues>0.052866064 -0.131289139</leafValues></_>
        <_>
          <internalNodes>0 -1 1867 -0.0104590049</internalNodes>
          <leafValues>0.266142219 -0.0253379047</leafValues></_>
        <_>
          <internalNodes>0 -1 1868 -0.0127077959</internalNodes>
          <leafValues>-0.0108900098 0.55630523</leafValues></_>
        <_>
          <internalNodes>0 -1 1869 0.064303726</internalNodes>
          <leafValues>0.0180349629 -0.359625608</leafValues></_>
        <_>
          <internalNodes>0 -1 1870 0.00538803451</internalNodes>
          <leafValues>-0.0361678004 0.195000812</leafValues></_>
        <_>
          <internalNodes>0 -1 1871 -0.160063118</internalNodes>
          <leafValues>-0.473878741 0.0131553821</leafValues></_>
        <_>
          <internalNodes>0 -1 1872 0.00562287401</internalNodes>
          <leafValues>-0.0523139536 0.121774368</leafValues></_>
        <_>
          <internalNodes>0 -1 1873 -0.0972249359</internalNodes>
          <leafValues>0.0134547362 -0.473750681</leafValues></_>
        <_>
          <internalNodes>0 -1 1874 -0.00067341316</internalNodes>
          <leafValues>-0.063179329 0.100986637</leafValues></_>
        <_>
          <internalNodes>0 -1 1875 2.87445346e-05</internalNodes>
          <leafValues>0.0519103222 -0.136721879</leafValues></_>
        <_>
          <internalNodes>0 -1 1876 -0.0755407065</internalNodes>
          <leafValues>-0.136882335 0.0481930822</leafValues></_>
        <_>
          <internalNodes>0 -1 1877 0.0200869497</internalNodes>
          <leafValues>0.0112583097 -0.591086209</leafValues></_>
        <_>
          <internalNodes>0 -1 1878 0.00984002929</internalNodes>
          <leafValues>-0.0158328544 0.504244149</leafValues></_>
        <_>
          <internalNodes>0 -1 1879 3.04005553e-05</internalNodes>
          <leafValues>0.0498032235 -0.124943405</leafValues></_>
        <_>
          <internalNodes>0 -1 1880 -0.00138527073</internalNodes>
          <leafValues>0.108033337 -0.0553474315</leafValues></_>
        <_>
          <internalNodes>0 -1 1881 0.00458507705</internalNodes>
          <leafValues>-0.0543219037 0.113975734</leafValues></_>
        <_>
          <internalNodes>0 -1 1882 -0.0180677399</internalNodes>
          <leafValues>-0.120697506 0.0607479028</leafValues></_>
        <_>
          <internalNodes>0 -1 1883 -0.060574118</internalNodes>
          <leafValues>0.641361713 -0.0104128681</leafValues></_>
        <_>
          <internalNodes>0 -1 1884 -0.00335344672</internalNodes>
          <leafValues>0.0842480734 -0.0760365874</leafValues></_>
        <_>
          <internalNodes>0 -1 1885 0.00263391854</internalNodes>
          <leafValues>-0.0602551773 0.120827615</leafValues></_>
        <_>
          <internalNodes>0 -1 1886 0.00786416605</internalNodes>
          <leafValues>0.0121869138 -0.514834762</leafValues></_>
        <_>
          <internalNodes>0 -1 1887 0.0161235258</internalNodes>
          <leafValues>0.0184873547 -0.3192119</leafValues></_>
        <_>
          <internalNodes>0 -1 1888 -0.000642127357</internalNodes>
          <leafValues>0.0967772454 -0.0625041947</leafValues></_>
        <_>
          <internalNodes>0 -1 1826 -0.000144269943</internalNodes>
          <leafValues>-0.150429189 0.0410889536</leafValues></_>
        <_>
          <internalNodes>0 -1 1889 0.0431440659</internalNodes>
          <leafValues>0.0156354215 -0.368687183</leafValues></_>
        <_>
          <internalNodes>0 -1 1890 0.0182006694</internalNodes>
          <leafValues>-0.0205264539 0.314411193</leafValues></_>
        <_>
          <internalNodes>0 -1 1891 0.134084046</internalNodes>
          <leafValues>-0.027301142 0.210896045</leafValues></_>
        <_>
          <internalNodes>0 -1 1892 0.121520676</internalNodes>
          <leafValues>0.0127241733 -0.48241213</leafValues></_>
        <_>
          <internalNodes>0 -1 1893 0.0113573056</internalNodes>
          <leafValues>-0.0392387509 0.158363476</leafValues></_>
        <_>
          <internalNodes>0 -1 1894 -0.138924181</internalNodes>
          <leafValues>-0.0721535161 0.0807456747</leafValues></_>
        <_>
          <internalNodes>0 -1 1895 -0.0115215778</internalNodes>
          <leafValues>0.0500783846 -0.154262602</leafValues></_>
        <_>
          <internalNodes>0 -1 1896 0.00051112473</internalNodes>
          <leafValues>-0.0586696826 0.111356594</leafValues></_>
        <_>
          <internalNodes>0 -1 1897 -0.00332282973</internalNodes>
          <leafValues>-0.0980616435 0.062058121</leafValues></_>
        <_>
          <internalNodes>0 -1 1898 -0.156786859</internalNodes>
          <leafValues>0.146951079 -0.0492741466</leafValues></_>
        <_>
          <internalNodes>0 -1 1899 -0.00926789828</internalNodes>
          <leafValues>-0.435706794 0.0149934823</leafValues></_>
        <_>
          <internalNodes>0 -1 1900 -0.0521661043</internalNodes>
          <leafValues>0.369981498 -0.016642658</leafValues></_>
        <_>
          <internalNodes>0 -1 1901 -3.74512711e-05</internalNodes>
          <leafValues>-0.113612011 0.0490064919</leafValues></_>
        <_>
          <internalNodes>0 -1 1902 0.0257820357</internalNodes>
          <leafValues>-0.0128795421 0.469422042</leafValues></_>
        <_>
          <internalNodes>0 -1 1903 0.0182185806</internalNodes>
          <leafValues>0.0117425993 -0.535854936</leafValues></_>
        <_>
          <internalNodes>0 -1 1888 0.000717123447</internalNodes>
          <leafValues>-0.0378953293 0.147718534</leafValues></_>
        <_>
          <internalNodes>0 -1 1904 0.00528722629</internalNodes>
          <leafValues>0.00750556169 -0.747697592</leafValues></_>
        <_>
          <internalNodes>0 -1 1905 0.0542571507</internalNodes>
          <leafValues>0.0277170278 -0.187305078</leafValues></_>
        <_>
          <internalNodes>0 -1 1906 0.0250249803</internalNodes>
          <leafValues>-0.038133543 0.162765086</leafValues></_>
        <_>
          <internalNodes>0 -1 1907 -0.00226607313</internalNodes>
          <leafValues>0.0973275602 -0.0673307478</leafValues></_>
        <_>
          <internalNodes>0 -1 1908 -0.0449763164</internalNodes>
          <leafValues>-0.0293086581 0.209508374</leafValues></_>
        <_>
          <internalNodes>0 -1 1909 0.000543894363</internalNodes>
          <leafValues>-0.0460472405 0.126177952</leafValues></_>
        <_>
          <internalNodes>0 -1 1910 -0.00230620592</internalNodes>
          <leafValues>0.12715888 -0.0461563282</leafValues></_>
        <_>
          <internalNodes>0 -1 1911 0.0150650609</internalNodes>
          <leafValues>0.0379942954 -0.204934403</leafValues></_>
        <_>
          <internalNodes>0 -1 1912 0.00578253251</internalNodes>
          <leafValues>-0.0630785152 0.0968207568</leafValues></_>
        <_>
          <internalNodes>0 -1 1913 -0.0113980817</internalNodes>
          <leafValues>-0.443696171 0.0135525353</leafValues></_>
        <_>
          <internalNodes>0 -1 1914 -0.0307933576</internalNodes>
          <leafValues>0.0126357153 -0.398259133</leafValues></_>
        <_>
          <internalNodes>0 -1 1915 -0.0122657223</internalNodes>
          <leafValues>-0.099900879 0.0538233481</leafValues></_>
        <_>
          <internalNodes>0 -1 1916 -0.0104844924</internalNodes>
          <leafValues>-0.0257898755 0.261786371</leafValues></_>
        <_>
          <internalNodes>0 -1 1917 0.00122139556</internalNodes>
          <leafValues>-0.0648793206 0.105594672</leafValues></_>
        <_>
          <internalNodes>0 -1 1918 0.00687780045</internalNodes>
          <leafValues>0.0191910602 -0.297625452</leafValues></_>
        <_>
          <internalNodes>0 -1 1919 -7.16868381e-05</internalNodes>
          <leafValues>0.0952639952 -0.063337788</leafValues></_>
        <_>
          <internalNodes>0 -1 1920 0.0574626289</internalNodes>
          <leafValues>0.00686589582 -0.843341231</leafValues></_>
        <_>
          <internalNodes>0 -1 1921 -0.0965158492</internalNodes>
          <leafValues>0.352157205 -0.0179253761</leafValues></_>
        <_>
          <internalNodes>0 -1 1922 -8.80136358e-05</internalNodes>
          <leafValues>-0.147339195 0.0400302857</leafValues></_>
        <_>
          <internalNodes>0 -1 1922 7.04381528e-05</internalNodes>
          <leafValues>0.0432833247 -0.136519879</leafValues></_>
        <_>
          <internalNodes>0 -1 1923 -0.00440162793</internalNodes>
          <leafValues>0.143873066 -0.0441026054</leafValues></_>
        <_>
          <internalNodes>0 -1 1924 -0.00148425461</internalNodes>
          <leafValues>0.109535202 -0.0553658269</leafValues></_>
        <_>
          <internalNodes>0 -1 1925 0.00622689445</internalNodes>
          <leafValues>-0.0422822721 0.158729091</leafValues></_>
        <_>
          <internalNodes>0 -1 1926 -0.155237794</internalNodes>
          <leafValues>-0.566461444 0.0113901552</leafValues></_>
        <_>
          <internalNodes>0 -1 1927 -0.00446168333</internalNodes>
          <leafValues>-0.22435461 0.0252532884</leafValues></_>
        <_>
          <internalNodes>0 -1 1841 -0.000393228314</internalNodes>
          <leafValues>0.108905733 -0.0545711182</leafValues></_>
        <_>
          <internalNodes>0 -1 1928 0.00349947065</internalNodes>
          <leafValues>-0.0359640941 0.171915248</leafValues></_>
        <_>
          <internalNodes>0 -1 1929 0.00019153126</internalNodes>
          <leafValues>-0.0773906112 0.0727058277</leafValues></_>
        <_>
          <internalNodes>0 -1 1930 -0.019314386</internalNodes>
          <leafValues>-0.00885259546 0.613722384</leafValues></_>
        <_>
          <internalNodes>0 -1 1843 -0.263257265</internalNodes>
          <leafValues>-0.284854949 0.0232481826</leafValues></_>
        <_>
          <internalNodes>0 -1 1931 0.0311945546</internalNodes>
          <leafValues>0.00938199181 -0.554376781</leafValues></_>
        <_>
          <internalNodes>0 -1 1932 9.78295138e-05</internalNodes>
          <leafValues>0.0315004848 -0.172284886</leafValues></_>
        <_>
          <internalNodes>0 -1 1933 -0.00142381038</internalNodes>
          <leafValues>0.110591918 -0.0500756167</leafValues></_>
        <_>
          <internalNodes>0 -1 1932 -3.62087158e-05</internalNodes>
          <leafValues>-0.151032746 0.0380933918</leafValues></_>
        <_>
          <internalNodes>0 -1 1934 -0.130489871</internalNodes>
          <leafValues>-0.10539335 0.0667332485</leafValues></_>
        <_>
          <internalNodes>0 -1 1935 -0.000964591978</internalNodes>
          <leafValues>-0.079369396 0.0702589229</leafValues></_>
        <_>
          <internalNodes>0 -1 1936 0.0555522442</internalNodes>
          <leafValues>-0.0490711629 0.136043355</leafValues></_>
        <_>
          <internalNodes>0 -1 1937 0.120415762</internalNodes>
          <leafValues>0.0256579109 -0.249407485</leafValues></_>
        <_>
          <internalNodes>0 -1 1938 0.0019277134</internalNodes>
          <leafValues>-0.0479848087 0.135192677</leafValues></_>
        <_>
          <internalNodes>0 -1 1939 -0.0191320181</internalNodes>
          <leafValues>-0.242059693 0.0246696882</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.20722294</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 1940 -0.00500709377</internalNodes>
          <leafValues>0.185446188 -0.251695275</leafValues></_>
        <_>
          <internalNodes>0 -1 1941 -0.0305927955</internalNodes>
          <leafValues>0.261793882 -0.10086403</leafValues></_>
        <_>
          <internalNodes>0 -1 1942 -7.42872799e-05</internalNodes>
          <leafValues>0.139355123 -0.126083732</leafValues></_>
        <_>
          <internalNodes>0 -1 1942 -0.000753253757</internalNodes>
          <leafValues>-0.176353917 0.0821673572</leafValues></_>
        <_>
          <internalNodes>0 -1 1943 -0.00494802371</internalNodes>
          <leafValues>-0.0230261311 0.661188126</leafValues></_>
        <_>
          <internalNodes>0 -1 1944 0</internalNodes>
          <leafValues>0.0896011516 -0.15587303</leafValues></_>
        <_>
          <internalNodes>0 -1 1945 0.000262662594</internalNodes>
          <leafValues>0.0339692943 -0.337247252</leafValues></_>
        <_>
          <internalNodes>0 -1 1946 -0.0192850418</internalNodes>
          <leafValues>0.341245323 -0.0357546285</leafValues></_>
        <_>
          <internalNodes>0 -1 1947 -0.336774409</internalNodes>
          <leafValues>0.280724645 -0.0487065576</leafValues></_>
        <_>
          <internalNodes>0 -1 1948 -3.92265356e-05</internalNodes>
          <leafValues>-0.0162926521 0.658158958</leafValues></_>
        <_>
          <internalNodes>0 -1 1949 -0.0126933232</internalNodes>
          <leafValues>-0.0179982167 0.489278644</leafValues></_>
        <_>
          <internalNodes>0 -1 1950 -0.0306898691</internalNodes>
          <leafValues>0.0268812273 -0.38348487</leafValues></_>
        <_>
          <internalNodes>0 -1 1951 -0.00826933328</internalNodes>
          <leafValues>-0.0269565992 0.375852019</leafValues></_>
        <_>
          <internalNodes>0 -1 1952 -0.000964493724</internalNodes>
          <leafValues>0.144286737 -0.0687565207</leafValues></_>
        <_>
          <internalNodes>0 -1 1953 -0.115775555</internalNodes>
          <leafValues>0.0215328317 -0.447626948</leafValues></_>
        <_>
          <internalNodes>0 -1 1954 0.00325403851</internalNodes>
          <leafValues>-0.0829561204 0.121752419</leafValues></_>
        <_>
          <internalNodes>0 -1 1955 0.0102989748</internalNodes>
          <leafValues>-0.0609202832 0.170831665</leafValues></_>
        <_>
          <internalNodes>0 -1 1956 0.000249959616</internalNodes>
          <leafValues>0.0318628438 -0.290344477</leafValues></_>
        <_>
          <internalNodes>0 -1 1957 -0.00578270294</internalNodes>
          <leafValues>0.0505305827 -0.162231639</leafValues></_>
        <_>
          <internalNodes>0 -1 1958 -0.00151297403</internalNodes>
          <leafValues>-0.0107166637 0.778864443</leafValues></_>
        <_>
          <internalNodes>0 -1 1959 -0.0217226408</internalNodes>
          <leafValues>-0.283057541 0.0298294071</leafValues></_>
        <_>
          <internalNodes>0 -1 1960 -0.000263449707</internalNodes>
          <leafValues>0.104790434 -0.0822271183</leafValues></_>
        <_>
          <internalNodes>0 -1 1961 -0.0414455831</internalNodes>
          <leafValues>-0.792009056 0.0109822005</leafValues></_>
        <_>
          <internalNodes>0 -1 1962 -0.350604296</internalNodes>
          <leafValues>-0.107742846 0.0765855089</leafValues></_>
        <_>
          <internalNodes>0 -1 1963 -0.23034519</internalNodes>
          <leafValues>0.344624251 -0.0254169852</leafValues></_>
        <_>
          <internalNodes>0 -1 1964 -0.0294755399</internalNodes>
          <leafValues>0.106098406 -0.0916453004</leafValues></_>
        <_>
          <internalNodes>0 -1 1965 -0.000794286025</internalNodes>
          <leafValues>0.108749151 -0.0776622295</leafValues></_>
        <_>
          <internalNodes>0 -1 1966 2.46941781e-05</internalNodes>
          <leafValues>-0.0753768086 0.117583744</leafValues></_>
        <_>
          <internalNodes>0 -1 1967 0.102060065</internalNodes>
          <leafValues>-0.0140994899 0.532433867</leafValues></_>
        <_>
          <internalNodes>0 -1 1968 0.000152288587</internalNodes>
          <leafValues>0.050072778 -0.188354865</leafValues></_>
        <_>
          <internalNodes>0 -1 1969 2.51274214e-05</internalNodes>
          <leafValues>-0.068200931 0.106525123</leafValues></_>
        <_>
          <internalNodes>0 -1 1970 -0.000313545694</internalNodes>
          <leafValues>-0.225083187 0.0359212011</leafValues></_>
        <_>
          <internalNodes>0 -1 1971 -0.000740856864</internalNodes>
          <leafValues>-0.0110983495 0.698656619</leafValues></_>
        <_>
          <internalNodes>0 -1 1972 -0.330585182</internalNodes>
          <leafValues>0.894304037 -0.00639354903</leafValues></_>
        <_>
          <internalNodes>0 -1 1973 0.0990207046</internalNodes>
          <leafValues>0.0129353907 -0.671358705</leafValues></_>
        <_>
          <internalNodes>0 -1 1974 -0.0370785296</internalNodes>
          <leafValues>0.509302318 -0.01513479</leafValues></_>
        <_>
          <internalNodes>0 -1 1975 -0.00301620224</internalNodes>
          <leafValues>0.140302882 -0.0523244701</leafValues></_>
        <_>
          <internalNodes>0 -1 1976 -0.168731079</internalNodes>
          <leafValues>0.575258851 -0.0114768809</leafValues></_>
        <_>
          <internalNodes>0 -1 1977 -5.16708824e-05</internalNodes>
          <leafValues>0.0541073829 -0.131367177</leafValues></_>
        <_>
          <internalNodes>0 -1 1978 -0.00507687079</internalNodes>
          <leafValues>0.104629084 -0.0702462345</leafValues></_>
        <_>
          <internalNodes>0 -1 1979 0.00104195019</internalNodes>
          <leafValues>-0.0544089228 0.141155273</leafValues></_>
        <_>
          <internalNodes>0 -1 1940 0.00157329557</internalNodes>
          <leafValues>-0.0679383129 0.102404095</leafValues></_>
        <_>
          <internalNodes>0 -1 1940 0.0359180868</internalNodes>
          <leafValues>0.0307915676 -0.312955588</leafValues></_>
        <_>
          <internalNodes>0 -1 1980 -0.0388024598</internalNodes>
          <leafValues>0.0208687931 -0.305311322</leafValues></_>
        <_>
          <internalNodes>0 -1 1981 -0.236128107</internalNodes>
          <leafValues>-0.0686757639 0.126618534</leafValues></_>
        <_>
          <internalNodes>0 -1 1982 -0.000201969946</internalNodes>
          <leafValues>-0.15037398 0.0477830358</leafValues></_>
        <_>
          <internalNodes>0 -1 1983 -0.0296383575</internalNodes>
          <leafValues>0.250714898 -0.0283848085</leafValues></_>
        <_>
          <internalNodes>0 -1 1984 0.000356113393</internalNodes>
          <leafValues>-0.00743900239 0.838505864</leafValues></_>
        <_>
          <internalNodes>0 -1 1985 -0.158633202</internalNodes>
          <leafValues>-0.132142931 0.0494882502</leafValues></_>
        <_>
          <internalNodes>0 -1 1986 -0.158903196</internalNodes>
          <leafValues>0.0367388129 -0.191589028</leafValues></_>
        <_>
          <internalNodes>0 -1 1987 -0.0622036457</internalNodes>
          <leafValues>0.523813367 -0.0130520631</leafValues></_>
        <_>
          <internalNodes>0 -1 1988 -0.00102320535</internalNodes>
          <leafValues>0.102018796 -0.0629465058</leafValues></_>
        <_>
          <internalNodes>0 -1 1989 0.000827879994</internalNodes>
          <leafValues>-0.0837908015 0.0747705176</leafValues></_>
        <_>
          <internalNodes>0 -1 1990 -0.031077724</internalNodes>
          <leafValues>0.21019648 -0.0325321145</leafValues></_>
        <_>
          <internalNodes>0 -1 1991 -0.0353037752</internalNodes>
          <leafValues>0.149594486 -0.0441722088</leafValues></_>
        <_>
          <internalNodes>0 -1 1992 0.000866885413</internalNodes>
          <leafValues>-0.0783034414 0.0824539587</leafValues></_>
        <_>
          <internalNodes>0 -1 1993 0.00308406167</internalNodes>
          <leafValues>-0.0569497906 0.111042812</leafValues></_>
        <_>
          <internalNodes>0 -1 1994 0.142989486</internalNodes>
          <leafValues>0.019058127 -0.353083789</leafValues></_>
        <_>
          <internalNodes>0 -1 1995 -0.256175071</internalNodes>
          <leafValues>-0.558991551 0.0104964301</leafValues></_>
        <_>
          <internalNodes>0 -1 1996 -0.0111749005</internalNodes>
          <leafValues>0.0263525508 -0.233013377</leafValues></_>
        <_>
          <internalNodes>0 -1 1997 -0.137296081</internalNodes>
          <leafValues>-0.0297743026 0.233651593</leafValues></_>
        <_>
          <internalNodes>0 -1 1998 0.00218128879</internalNodes>
          <leafValues>0.0122910189 -0.531534195</leafValues></_>
        <_>
          <internalNodes>0 -1 1999 -0.431572855</internalNodes>
          <leafValues>0.469735265 -0.0130981095</leafValues></_>
        <_>
          <internalNodes>0 -1 2000 0.00259279506</internalNodes>
          <leafValues>-0.0496007204 0.117180511</leafValues></_>
        <_>
          <internalNodes>0 -1 2001 -0.364933163</internalNodes>
          <leafValues>-0.888522863 0.00685214018</leafValues></_>
        <_>
          <internalNodes>0 -1 2002 0.0295471624</internalNodes>
          <leafValues>0.00537411263 -0.802972138</leafValues></_>
        <_>
          <internalNodes>0 -1 2003 0.0122067053</internalNodes>
          <leafValues>0.00771034695 -0.62011826</leafValues></_>
        <_>
          <internalNodes>0 -1 2004 -0.00289873919</internalNodes>
          <leafValues>-0.0131955128 0.460452527</leafValues></_>
        <_>
          <internalNodes>0 -1 2005 -0.0237577334</internalNodes>
          <leafValues>-0.547937214 0.011709596</leafValues></_>
        <_>
          <internalNodes>0 -1 2006 0.0486870892</internalNodes>
          <leafValues>-0.0321179293 0.200527817</leafValues></_>
        <_>
          <internalNodes>0 -1 2007 0.00577921141</internalNodes>
          <leafValues>-0.0502945669 0.120423801</leafValues></_>
        <_>
          <internalNodes>0 -1 2008 0.00136026333</internalNodes>
          <leafValues>0.0783862844 -0.076592356</leafValues></_>
        <_>
          <internalNodes>0 -1 2009 0.0419465378</internalNodes>
          <leafValues>0.00918278191 -0.594904125</leafValues></_>
        <_>
          <internalNodes>0 -1 2010 0.00157008972</internalNodes>
          <leafValues>0.0185241029 -0.278451413</leafValues></_>
        <_>
          <internalNodes>0 -1 2011 0.136909321</internalNodes>
          <leafValues>-0.0183849074 0.339150697</leafValues></_>
        <_>
          <internalNodes>0 -1 2012 -0.000186558173</internalNodes>
          <leafValues>-0.132217452 0.0437524989</leafValues></_>
        <_>
          <internalNodes>0 -1 2013 -0.00137776113</internalNodes>
          <leafValues>0.106252611 -0.0580266304</leafValues></_>
        <_>
          <internalNodes>0 -1 2014 -0.000310604169</internalNodes>
          <leafValues>-0.170957819 0.0431518927</leafValues></_>
        <_>
          <internalNodes>0 -1 2015 -0.300527662</internalNodes>
          <leafValues>0.555341244 -0.0115043148</leafValues></_>
        <_>
          <internalNodes>0 -1 2016 0.0266241804</internalNodes>
          <leafValues>0.0229080245 -0.324837536</leafValues></_>
        <_>
          <internalNodes>0 -1 2017 -0.00308849942</internalNodes>
          <leafValues>-0.0101797199 0.581110835</leafValues></_>
        <_>
          <internalNodes>0 -1 2018 -0.00408698758</internalNodes>
          <leafValues>0.044007156 -0.143410817</leafValues></_>
        <_>
          <internalNodes>0 -1 2019 -0.000683931517</internalNodes>
          <leafValues>0.125487328 -0.0466871969</leafValues></_>
        <_>
          <internalNodes>0 -1 2020 -0.127123564</internalNodes>
          <leafValues>-0.0487329289 0.11983791</leafValues></_>
        <_>
          <internalNodes>0 -1 2021 -0.209879816</internalNodes>
          <leafValues>0.00913947262 -0.615102112</leafValues></_>
        <_>
          <internalNodes>0 -1 2022 -0.00496799313</internalNodes>
          <leafValues>-0.384240717 0.0126930652</leafValues></_>
        <_>
          <internalNodes>0 -1 2023 -0.0211990811</internalNodes>
          <leafValues>0.217269465 -0.0261162836</leafValues></_>
        <_>
          <internalNodes>0 -1 2024 -0.262281299</internalNodes>
          <leafValues>-0.416354656 0.0135785416</leafValues></_>
        <_>
          <internalNodes>0 -1 2025 0.0305375177</internalNodes>
          <leafValues>-0.0159448795 0.403359175</leafValues></_>
        <_>
          <internalNodes>0 -1 2026 -0.206710815</internalNodes>
          <leafValues>0.522087216 -0.00972682331</leafValues></_>
        <_>
          <internalNodes>0 -1 2027 -0.00211665686</internalNodes>
          <leafValues>-0.00574189983 0.806170285</leafValues></_>
        <_>
          <internalNodes>0 -1 2028 0.000180054209</internalNodes>
          <leafValues>-0.054027196 0.0975016728</leafValues></_>
        <_>
          <internalNodes>0 -1 2029 -0.00844997726</internalNodes>
          <leafValues>0.253101528 -0.0216712914</leafValues></_>
        <_>
          <internalNodes>0 -1 2030 0.000235721789</internalNodes>
          <leafValues>0.0389684774 -0.14508386</leafValues></_>
        <_>
          <internalNodes>0 -1 2031 0.00344734546</internalNodes>
          <leafValues>-0.0438117683 0.124949746</leafValues></_>
        <_>
          <internalNodes>0 -1 2032 0.00106838462</internalNodes>
          <leafValues>-0.0775198042 0.0744054988</leafValues></_>
        <_>
          <internalNodes>0 -1 2033 -0.230432004</internalNodes>
          <leafValues>0.158688635 -0.0373591185</leafValues></_>
        <_>
          <internalNodes>0 -1 2034 -0.00620930176</internalNodes>
          <leafValues>-0.0109477211 0.478121847</leafValues></_>
        <_>
          <internalNodes>0 -1 2035 -0.0464308597</internalNodes>
          <leafValues>0.303468227 -0.0166452359</leafValues></_>
        <_>
          <internalNodes>0 -1 2036 -0.000506103854</internalNodes>
          <leafValues>-0.128174037 0.0516815335</leafValues></_>
        <_>
          <internalNodes>0 -1 2037 -0.0817530304</internalNodes>
          <leafValues>0.0853977129 -0.0646377429</leafValues></_>
        <_>
          <internalNodes>0 -1 2038 -0.10237734</internalNodes>
          <leafValues>-0.37449196 0.0184131004</leafValues></_>
        <_>
          <internalNodes>0 -1 2039 -0.0166422501</internalNodes>
          <leafValues>0.325858504 -0.0174560864</leafValues></_>
        <_>
          <internalNodes>0 -1 2040 -0.112751931</internalNodes>
          <leafValues>-0.0670813546 0.0816856325</leafValues></_>
        <_>
          <internalNodes>0 -1 2041 -0.0922431946</internalNodes>
          <leafValues>0.125837132 -0.0532585084</leafValues></_>
        <_>
          <internalNodes>0 -1 2042 -0.068864055</internalNodes>
          <leafValues>0.337596059 -0.0165627208</leafValues></_>
        <_>
          <internalNodes>0 -1 2043 -0.00920949318</internalNodes>
          <leafValues>0.0595447756 -0.0939633399</leafValues></_>
        <_>
          <internalNodes>0 -1 2044 0.135414138</internalNodes>
          <leafValues>0.0115965614 -0.446769655</leafValues></_>
        <_>
          <internalNodes>0 -1 2045 0.000271345547</internalNodes>
          <leafValues>-0.0472302623 0.111491568</leafValues></_>
        <_>
          <internalNodes>0 -1 2046 0.0259890389</internalNodes>
          <leafValues>0.00992958061 -0.557142735</leafValues></_>
        <_>
          <internalNodes>0 -1 2047 -0.0750253946</internalNodes>
          <leafValues>0.434403181 -0.0129053192</leafValues></_>
        <_>
          <internalNodes>0 -1 2048 0.00142981368</internalNodes>
          <leafValues>0.0404567495 -0.150678441</leafValues></_>
        <_>
          <internalNodes>0 -1 2049 0.0508625805</internalNodes>
          <leafValues>-0.0163433272 0.356106251</leafValues></_>
        <_>
          <internalNodes>0 -1 2050 -0.0212378018</internalNodes>
          <leafValues>0.289215952 -0.0184125938</leafValues></_>
        <_>
          <internalNodes>0 -1 2051 -0.00016516805</internalNodes>
          <leafValues>-0.129661247 0.0438397489</leafValues></_>
        <_>
          <internalNodes>0 -1 2052 0.00141213438</internalNodes>
          <leafValues>-0.0617843159 0.101266004</leafValues></_>
        <_>
          <internalNodes>0 -1 2053 -0.0540722609</internalNodes>
          <leafValues>-0.218431234 0.0272234231</leafValues></_>
        <_>
          <internalNodes>0 -1 2054 0.00412060646</internalNodes>
          <leafValues>0.181921855 -0.0347956121</leafValues></_>
        <_>
          <internalNodes>0 -1 2055 -0.00993147679</internalNodes>
          <leafValues>-0.157540753 0.0344804861</leafValues></_>
        <_>
          <internalNodes>0 -1 2056 -0.549119592</internalNodes>
          <leafValues>-0.75791806 0.00688492553</leafValues></_>
        <_>
          <internalNodes>0 -1 2057 -0.0118029471</internalNodes>
          <leafValues>0.232125953 -0.0228685718</leafValues></_>
        <_>
          <internalNodes>0 -1 2058 -0.381145924</internalNodes>
          <leafValues>0.304813087 -0.0175131448</leafValues></_>
        <_>
          <internalNodes>0 -1 2059 -0.128860742</internalNodes>
          <leafValues>-0.211642489 0.0299834814</leafValues></_>
        <_>
          <internalNodes>0 -1 2060 0.0268082581</internalNodes>
          <leafValues>-0.024746241 0.2304409</leafValues></_>
        <_>
          <internalNodes>0 -1 2061 0</internalNodes>
          <leafValues>0.0580241382 -0.0990087464</leafValues></_>
        <_>
          <internalNodes>0 -1 2062 4.01218058e-05</internalNodes>
          <leafValues>0.0385392308 -0.147040486</leafValues></_>
        <_>
          <internalNodes>0 -1 2063 -0.00118962629</internalNodes>
          <leafValues>0.121415943 -0.0427929983</leafValues></_>
        <_>
          <internalNodes>0 -1 2063 0.000310652482</internalNodes>
          <leafValues>-0.0530753694 0.10746415</leafValues></_>
        <_>
          <internalNodes>0 -1 2062 -3.18841048e-05</internalNodes>
          <leafValues>-0.162424326 0.0429782197</leafValues></_>
        <_>
          <internalNodes>0 -1 2064 -0.607038617</internalNodes>
          <leafValues>0.531022251 -0.0100503899</leafValues></_>
        <_>
          <internalNodes>0 -1 2065 7.81441486e-05</internalNodes>
          <leafValues>-0.0756865069 0.0680797026</leafValues></_>
        <_>
          <internalNodes>0 -1 2066 0.0126112616</internalNodes>
          <leafValues>-0.0158066228 0.361854017</leafValues></_>
        <_>
          <internalNodes>0 -1 2067 0.00545719266</internalNodes>
          <leafValues>-0.0822870955 0.0660542846</leafValues></_>
        <_>
          <internalNodes>0 -1 2068 0</internalNodes>
          <leafValues>0.0819551796 -0.0723363832</leafValues></_>
        <_>
          <internalNodes>0 -1 2069 -0.591430545</internalNodes>
          <leafValues>0.335780412 -0.0175516699</leafValues></_>
        <_>
          <internalNodes>0 -1 2070 -0.436355084</internalNodes>
          <leafValues>-0.600131869 0.0110204127</leafValues></_>
        <_>
          <internalNodes>0 -1 2071 -8.14824016e-05</internalNodes>
          <leafValues>-0.118528314 0.0420187078</leafValues></_>
        <_>
          <internalNodes>0 -1 2072 -0.0650534183</internalNodes>
          <leafValues>0.426657081 -0.0128136929</leafValues></_>
        <_>
          <internalNodes>0 -1 2073 -0.00229760678</internalNodes>
          <leafValues>0.136153191 -0.0400709435</leafValues></_>
        <_>
          <internalNodes>0 -1 2074 0.0025251098</internalNodes>
          <leafValues>-0.0747952014 0.069904618</leafValues></_>
        <_>
          <internalNodes>0 -1 2075 0.00311698718</internalNodes>
          <leafValues>-0.0582981743 0.0898557454</leafValues></_>
        <_>
          <internalNodes>0 -1 2076 -0.0345549732</internalNodes>
          <leafValues>-0.109109752 0.0537711382</leafValues></_>
        <_>
          <internalNodes>0 -1 2077 -0.072044</internalNodes>
          <leafValues>0.311973661 -0.0191622563</leafValues></_>
        <_>
          <internalNodes>0 -1 2078 -0.000964832143</internalNodes>
          <leafValues>-0.17573832 0.0324640349</leafValues></_>
        <_>
          <internalNodes>0 -1 2079 -0.0155006088</internalNodes>
          <leafValues>0.077162616 -0.0673274994</leafValues></_>
        <_>
          <internalNodes>0 -1 2080 -0.00455008447</internalNodes>
          <leafValues>0.214608788 -0.026238054</leafValues></_>
        <_>
          <internalNodes>0 -1 2081 -0.0909785703</internalNodes>
          <leafValues>-0.405851126 0.0137477014</leafValues></_>
        <_>
          <internalNodes>0 -1 2082 0.05898083</internalNodes>
          <leafValues>0.0171983149 -0.315015793</leafValues></_>
        <_>
          <internalNodes>0 -1 2083 0.00361563778</internalNodes>
          <leafValues>-0.0670090243 0.0836170167</leafValues></_>
        <_>
          <internalNodes>0 -1 2084 0.0314821564</internalNodes>
          <leafValues>-0.0309545137 0.167668909</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>150</maxWeakCount>
      <stageThreshold>-1.22689605</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2085 -0.0390817225</internalNodes>
          <leafValues>0.152476847 -0.241482109</leafValues></_>
        <_>
          <internalNodes>0 -1 2086 -0.0120921442</internalNodes>
          <leafValues>-0.141444728 0.211294711</leafValues></_>
        <_>
          <internalNodes>0 -1 2087 -0.000255625055</internalNodes>
          <leafValues>0.189655945 -0.102538265</leafValues></_>
        <_>
          <internalNodes>0 -1 2088 0.00741186924</internalNodes>
          <leafValues>-0.0430307612 0.346213162</leafValues></_>
        <_>
          <internalNodes>0 -1 2089 -0.0117948027</internalNodes>
          <leafValues>0.349337816 -0.0357096642</leafValues></_>
        <_>
          <internalNodes>0 -1 2090 0</internalNodes>
          <leafValues>0.0739777461 -0.159501657</leafValues></_>
        <_>
          <internalNodes>0 -1 2091 -0.000318184146</internalNodes>
          <leafValues>-0.296104729 0.0383783318</leafValues></_>
        <_>
          <internalNodes>0 -1 2092 -0.000206920624</internalNodes>
          <leafValues>-0.0166813154 0.702107251</leafValues></_>
        <_>
          <internalNodes>0 -1 2093 0</internalNodes>
          <leafValues>0.125839055 -0.0827819631</leafValues></_>
        <_>
          <internalNodes>0 -1 2094 -0.0184535962</internalNodes>
          <leafValues>0.0403290056 -0.288602382</leafValues></_>
        <_>
          <internalNodes>0 -1 2095 -0.00265688077</internalNodes>
          <leafValues>-0.0327590033 0.334323049</leafValues></_>
        <_>
          <internalNodes>0 -1 2096 0.000300613145</internalNodes>
          <leafValues>0.0438181572 -0.243689775</leafValues></_>
        <_>
          <internalNodes>0 -1 2097 -0.000915857614</internalNodes>
          <leafValues>0.0183568746 -0.488758028</leafValues></_>
        <_>
          <internalNodes>0 -1 2098 -0.000396769028</internalNodes>
          <leafValues>0.109347291 -0.0912384763</leafValues></_>
        <_>
          <internalNodes>0 -1 2099 3.48376998e-05</internalNodes>
          <leafValues>0.0639676601 -0.176622719</leafValues></_>
        <_>
          <internalNodes>0 -1 2100 -0.0979969725</internalNodes>
          <leafValues>0.240935341 -0.0429900996</leafValues></_>
        <_>
          <internalNodes>0 -1 2101 -0.00862884335</internalNodes>
          <leafValues>0.358027607 -0.0245206077</leafValues></_>
        <_>
          <internalNodes>0 -1 2102 -0.00325622899</internalNodes>
          <leafValues>-0.103953592 0.0904205739</leafValues></_>
        <_>
          <internalNodes>0 -1 2103 -0.000680192956</internalNodes>
          <leafValues>-0.0283376668 0.346932054</leafValues></_>
        <_>
          <internalNodes>0 -1 2104 3.75895652e-05</internalNodes>
          <leafValues>0.0493335091 -0.170624569</leafValues></_>
        <_>
          <internalNodes>0 -1 2105 -0.0202885531</internalNodes>
          <leafValues>0.0146167623 -0.570328772</leafValues></_>
        <_>
          <internalNodes>0 -1 2106 0.0163163245</internalNodes>
          <leafValues>-0.0353939235 0.233915359</leafValues></_>
        <_>
          <internalNodes>0 -1 2104 -7.84639342e-05</internalNodes>
          <leafValues>-0.158195913 0.0529452711</leafValues></_>
        <_>
          <internalNodes>0 -1 2107 -2.67505566e-05</internalNodes>
          <leafValues>0.113326006 -0.0775232539</leafValues></_>
        <_>
          <internalNodes>0 -1 2108 0.000945718144</internalNodes>
          <leafValues>-0.0465308763 0.19172278</leafValues></_>
        <_>
          <internalNodes>0 -1 2109 -0.0533605739</internalNodes>
          <leafValues>0.0467987731 -0.189127132</leafValues></_>
        <_>
          <internalNodes>0 -1 2110 -0.0991029665</internalNodes>
          <leafValues>0.38941735 -0.0193237979</leafValues></_>
        <_>
          <internalNodes>0 -1 2111 -0.0626634583</internalNodes>
          <leafValues>-0.0995131433 0.0904980451</leafValues></_>
        <_>
          <internalNodes>0 -1 2112 0.00181138166</internalNodes>
          <leafValues>-0.0631381944 0.141388863</leafValues></_>
        <_>
          <internalNodes>0 -1 2113 0.000421404431</internalNodes>
          <leafValues>0.0308344774 -0.255967289</leafValues></_>
        <_>
          <internalNodes>0 -1 2114 0.00102291233</internalNodes>
          <leafValues>-0.069835633 0.108314365</leafValues></_>
        <_>
          <internalNodes>0 -1 2115 -8.08464392e-05</internalNodes>
          <leafValues>-0.0103581753 0.683724046</leafValues></_>
        <_>
          <internalNodes>0 -1 2116 -0.000187385987</internalNodes>
          <leafValues>-0.184012949 0.0430321842</leafValues></_>
        <_>
          <internalNodes>0 -1 2117 -0.0577940829</internalNodes>
          <leafValues>0.41059652 -0.0180502664</leafValues></_>
        <_>
          <internalNodes>0 -1 2118 0.0114693604</internalNodes>
          <leafValues>-0.0446427464 0.147080615</leafValues></_>
        <_>
          <internalNodes>0 -1 2119 -0.00499412417</internalNodes>
          <leafValues>-0.033865802 0.209522173</leafValues></_>
        <_>
          <internalNodes>0 -1 2120 0.000640984334</internalNodes>
          <leafValues>-0.0802199692 0.089936249</leafValues></_>
        <_>
          <internalNodes>0 -1 2121 -0.044476375</internalNodes>
          <leafValues>0.331994087 -0.0214848667</leafValues></_>
        <_>
          <internalNodes>0 -1 2122 -0.000257828768</internalNodes>
          <leafValues>-0.177030504 0.0411908329</leafValues></_>
        <_>
          <internalNodes>0 -1 2123 -0.0018884684</internalNodes>
          <leafValues>0.12836422 -0.059648186</leafValues></_>
        <_>
          <internalNodes>0 -1 2124 0</internalNodes>
          <leafValues>0.0642498732 -0.102795541</leafValues></_>
        <_>
          <internalNodes>0 -1 2125 -0.718586802</internalNodes>
          <leafValues>-0.683664799 0.00956184138</leafValues></_>
        <_>
          <internalNodes>0 -1 2126 0.143865883</internalNodes>
          <leafValues>0.0112992972 -0.503999591</leafValues></_>
        <_>
          <internalNodes>0 -1 2127 -0.00177738862</internalNodes>
          <leafValues>0.121882655 -0.0575393066</leafValues></_>
        <_>
          <internalNodes>0 -1 2127 0.00329927076</internalNodes>
          <leafValues>-0.059187673 0.150773957</leafValues></_>
        <_>
          <internalNodes>0 -1 2128 0.0001668326</internalNodes>
          <leafValues>-0.112570651 0.0753507316</leafValues></_>
        <_>
          <internalNodes>0 -1 2129 0.0431446135</internalNodes>
          <leafValues>-0.0219691508 0.332708448</leafValues></_>
        <_>
          <internalNodes>0 -1 2130 -0.0583279207</internalNodes>
          <leafValues>0.341528118 -0.0217833761</leafValues></_>
        <_>
          <internalNodes>0 -1 2131 0.0499287844</internalNodes>
          <leafValues>0.00936834048 -0.808454394</leafValues></_>
        <_>
          <internalNodes>0 -1 2132 0.0028129369</internalNodes>
          <leafValues>-0.078502886 0.0864525586</leafValues></_>
        <_>
          <internalNodes>0 -1 2133 -0.00217396789</internalNodes>
          <leafValues>-0.028623879 0.261649281</leafValues></_>
        <_>
          <internalNodes>0 -1 2134 -0.00925571099</internalNodes>
          <leafValues>-0.466226876 0.0146680567</leafValues></_>
        <_>
          <internalNodes>0 -1 2135 -0.154920623</internalNodes>
          <leafValues>0.329524547 -0.0219672993</leafValues></_>
        <_>
          <internalNodes>0 -1 2136 -0.00411677081</internalNodes>
          <leafValues>0.0930140167 -0.0820391402</leafValues></_>
        <_>
          <internalNodes>0 -1 2137 0.00299188145</internalNodes>
          <leafValues>-0.064664945 0.101719931</leafValues></_>
        <_>
          <internalNodes>0 -1 2138 -0.0182133503</internalNodes>
          <leafValues>-0.508876562 0.0133030135</leafValues></_>
        <_>
          <internalNodes>0 -1 2139 0.00350609515</internalNodes>
          <leafValues>-0.055697035 0.130709186</leafValues></_>
        <_>
          <internalNodes>0 -1 2140 0.000773724867</internalNodes>
          <leafValues>-0.0789939687 0.0827961266</leafValues></_>
        <_>
          <internalNodes>0 -1 2141 -0.000427995401</internalNodes>
          <leafValues>0.122173935 -0.0640287176</leafValues></_>
        <_>
          <internalNodes>0 -1 2116 0.000722855213</internalNodes>
          <leafValues>0.0280558318 -0.239902213</leafValues></_>
        <_>
          <internalNodes>0 -1 2142 -0.106358409</internalNodes>
          <leafValues>0.00911438558 -0.659179568</leafValues></_>
        <_>
          <internalNodes>0 -1 2143 -0.000693539158</internalNodes>
          <leafValues>-0.230858952 0.0257882643</leafValues></_>
        <_>
          <internalNodes>0 -1 2144 0.00141332217</internalNodes>
          <leafValues>-0.00996491965 0.649323106</leafValues></_>
        <_>
          <internalNodes>0 -1 2145 -0.0309193041</internalNodes>
          <leafValues>-0.712679267 0.0101996502</leafValues></_>
        <_>
          <internalNodes>0 -1 2146 -0.00621195044</internalNodes>
          <leafValues>0.252719998 -0.0258673579</leafValues></_>
        <_>
          <internalNodes>0 -1 2147 0.00344124599</internalNodes>
          <leafValues>-0.0776368901 0.0775162503</leafValues></_>
        <_>
          <internalNodes>0 -1 2148 -0.0160068274</internalNodes>
          <leafValues>-0.13356179 0.0547210425</leafValues></_>
        <_>
          <internalNodes>0 -1 2149 -0.05416549</internalNodes>
          <leafValues>-0.0628061146 0.0964540988</leafValues></_>
        <_>
          <internalNodes>0 -1 2150 -0.317298561</internalNodes>
          <leafValues>0.19321911 -0.0423552394</leafValues></_>
        <_>
          <internalNodes>0 -1 2151 0.00268046907</internalNodes>
          <leafValues>0.0288186055 -0.221203238</leafValues></_>
        <_>
          <internalNodes>0 -1 2152 -0.0944252685</internalNodes>
          <leafValues>-0.1295885 0.0472686216</leafValues></_>
        <_>
          <internalNodes>0 -1 2153 -0.0192171559</internalNodes>
          <leafValues>0.0713634193 -0.11320357</leafValues></_>
        <_>
          <internalNodes>0 -1 2154 -0.00376361329</internalNodes>
          <leafValues>-0.0201450568 0.332210541</leafValues></_>
        <_>
          <internalNodes>0 -1 2155 0.0182377771</internalNodes>
          <leafValues>0.0153892413 -0.416561872</leafValues></_>
        <_>
          <internalNodes>0 -1 2156 -0.00198941119</internalNodes>
          <leafValues>-0.0521549135 0.117665932</leafValues></_>
        <_>
          <internalNodes>0 -1 2157 3.27451635e-05</internalNodes>
          <leafValues>0.0507907458 -0.131104887</leafValues></_>
        <_>
          <internalNodes>0 -1 2158 -0.178020477</internalNodes>
          <leafValues>0.527642131 -0.0116908858</leafValues></_>
        <_>
          <internalNodes>0 -1 2159 0.00104174565</internalNodes>
          <leafValues>0.0316847228 -0.202775612</leafValues></_>
        <_>
          <internalNodes>0 -1 2160 0.00392026268</internalNodes>
          <leafValues>-0.0442524329 0.137250066</leafValues></_>
        <_>
          <internalNodes>0 -1 2161 -0.113720119</internalNodes>
          <leafValues>0.0131983235 -0.500877798</leafValues></_>
        <_>
          <internalNodes>0 -1 2162 0.0702701509</internalNodes>
          <leafValues>-0.0126755424 0.567825496</leafValues></_>
        <_>
          <internalNodes>0 -1 2163 -0.000823582406</internalNodes>
          <leafValues>-0.0128424307 0.406396627</leafValues></_>
        <_>
          <internalNodes>0 -1 2164 0.338773459</internalNodes>
          <leafValues>-0.0367063358 0.172653303</leafValues></_>
        <_>
          <internalNodes>0 -1 2165 -0.0921029747</internalNodes>
          <leafValues>-0.110840604 0.0574271157</leafValues></_>
        <_>
          <internalNodes>0 -1 2122 0.000174073517</internalNodes>
          <leafValues>0.0395135991 -0.157287344</leafValues></_>
        <_>
          <internalNodes>0 -1 2166 -0.00196873816</internalNodes>
          <leafValues>0.150031433 -0.0445031486</leafValues></_>
        <_>
          <internalNodes>0 -1 2167 -0.00554473419</internalNodes>
          <leafValues>0.110555872 -0.0573138893</leafValues></_>
        <_>
          <internalNodes>0 -1 2168 -0.00683655217</internalNodes>
          <leafValues>0.00795786828 -0.76890552</leafValues></_>
        <_>
          <internalNodes>0 -1 2169 -0.00291699264</internalNodes>
          <leafValues>-0.647368252 0.00759241916</leafValues></_>
        <_>
          <internalNodes>0 -1 2170 0.000657502154</internalNodes>
          <leafValues>-0.0549435019 0.103322655</leafValues></_>
        <_>
          <internalNodes>0 -1 2171 -0.0246507786</internalNodes>
          <leafValues>0.523032069 -0.0105077345</leafValues></_>
        <_>
          <internalNodes>0 -1 2172 -0.00975527987</internalNodes>
          <leafValues>-0.106028438 0.0533017106</leafValues></_>
        <_>
          <internalNodes>0 -1 2173 -0.0910216272</internalNodes>
          <leafValues>-0.0524445437 0.116031997</leafValues></_>
        <_>
          <internalNodes>0 -1 2174 -0.391625106</internalNodes>
          <leafValues>0.0335733853 -0.194398955</leafValues></_>
        <_>
          <internalNodes>0 -1 2175 -0.0577069409</internalNodes>
          <leafValues>-0.0226381775 0.275253236</leafValues></_>
        <_>
          <internalNodes>0 -1 2176 0.0645105019</internalNodes>
          <leafValues>-0.0161049161 0.347559035</leafValues></_>
        <_>
          <internalNodes>0 -1 2177 0.00118533801</internalNodes>
          <leafValues>-0.0420019999 0.154317424</leafValues></_>
        <_>
          <internalNodes>0 -1 2178 -0.017453026</internalNodes>
          <leafValues>0.0488103442 -0.140742972</leafValues></_>
        <_>
          <internalNodes>0 -1 2179 0.000241882226</internalNodes>
          <leafValues>-0.00969677418 0.627521276</leafValues></_>
        <_>
          <internalNodes>0 -1 2180 0.00544662494</internalNodes>
          <leafValues>-0.0541373193 0.108661659</leafValues></_>
        <_>
          <internalNodes>0 -1 2181 0.00105818151</internalNodes>
          <leafValues>-0.0712554678 0.0881793052</leafValues></_>
        <_>
          <internalNodes>0 -1 2182 -0.0436004251</internalNodes>
          <leafValues>0.57395345 -0.00991968252</leafValues></_>
        <_>
          <internalNodes>0 -1 2183 0.00300153787</internalNodes>
          <leafValues>-0.0706974193 0.0810318887</leafValues></_>
        <_>
          <internalNodes>0 -1 2184 0.00336162606</internalNodes>
          <leafValues>-0.0497463644 0.105438337</leafValues></_>
        <_>
          <internalNodes>0 -1 2185 2.78728021e-05</internalNodes>
          <leafValues>0.0480461828 -0.111257426</leafValues></_>
        <_>
          <internalNodes>0 -1 2186 7.528899e-05</internalNodes>
          <leafValues>-0.0702562928 0.0802150443</leafValues></_>
        <_>
          <internalNodes>0 -1 2187 0.0550270081</internalNodes>
          <leafValues>-0.0119423401 0.508937478</leafValues></_>
        <_>
          <internalNodes>0 -1 2188 -0.00808134023</internalNodes>
          <leafValues>0.314300776 -0.0178551544</leafValues></_>
        <_>
          <internalNodes>0 -1 2189 0.0419607311</internalNodes>
          <leafValues>-0.0275450274 0.195384771</leafValues></_>
        <_>
          <internalNodes>0 -1 2190 -0.00072966516</internalNodes>
          <leafValues>0.0721672624 -0.0850743055</leafValues></_>
        <_>
          <internalNodes>0 -1 2191 -0.0661175698</internalNodes>
          <leafValues>-0.110056557 0.0616711751</leafValues></_>
        <_>
          <internalNodes>0 -1 2192 -0.000144323916</internalNodes>
          <leafValues>0.0553933121 -0.105510399</leafValues></_>
        <_>
          <internalNodes>0 -1 2193 -0.00379034039</internalNodes>
          <leafValues>-0.0782853365 0.0808632448</leafValues></_>
        <_>
          <internalNodes>0 -1 2194 -0.00783098768</internalNodes>
          <leafValues>0.158752277 -0.0361254513</leafValues></_>
        <_>
          <internalNodes>0 -1 2195 -0.0198665578</internalNodes>
          <leafValues>-0.283979982 0.0251644719</leafValues></_>
        <_>
          <internalNodes>0 -1 2196 -0.152515203</internalNodes>
          <leafValues>0.583191156 -0.0110567585</leafValues></_>
        <_>
          <internalNodes>0 -1 2197 -0.000145309546</internalNodes>
          <leafValues>-0.108038269 0.0537789278</leafValues></_>
        <_>
          <internalNodes>0 -1 2188 0.00560019445</internalNodes>
          <leafValues>-0.02396922 0.222111404</leafValues></_>
        <_>
          <internalNodes>0 -1 2198 -0.0807474256</internalNodes>
          <leafValues>0.482310086 -0.0106426626</leafValues></_>
        <_>
          <internalNodes>0 -1 2199 -0.00967391208</internalNodes>
          <leafValues>-0.254278928 0.0226400606</leafValues></_>
        <_>
          <internalNodes>0 -1 2200 0.0186200403</internalNodes>
          <leafValues>0.00548333535 -0.910536945</leafValues></_>
        <_>
          <internalNodes>0 -1 2201 -0.255602717</internalNodes>
          <leafValues>-0.53554064 0.00817150529</leafValues></_>
        <_>
          <internalNodes>0 -1 2202 -0.0640719533</internalNodes>
          <leafValues>-0.282001525 0.0188657138</leafValues></_>
        <_>
          <internalNodes>0 -1 2203 -0.0507417694</internalNodes>
          <leafValues>0.684746385 -0.00847778935</leafValues></_>
        <_>
          <internalNodes>0 -1 2204 0.0130767534</internalNodes>
          <leafValues>0.0260520019 -0.213725403</leafValues></_>
        <_>
          <internalNodes>0 -1 2205 -0.148597106</internalNodes>
          <leafValues>-0.654224753 0.00776394224</leafValues></_>
        <_>
          <internalNodes>0 -1 2206 0.00225337455</internalNodes>
          <leafValues>-0.0688401014 0.0768248513</leafValues></_>
        <_>
          <internalNodes>0 -1 2207 0.0251099244</internalNodes>
          <leafValues>0.0249944963 -0.231307909</leafValues></_>
        <_>
          <internalNodes>0 -1 2208 0.00188074273</internalNodes>
          <leafValues>-0.0726217926 0.0796537995</leafValues></_>
        <_>
          <internalNodes>0 -1 2209 -0.177730426</internalNodes>
          <leafValues>0.418635875 -0.0152692012</leafValues></_>
        <_>
          <internalNodes>0 -1 2210 -0.570439756</internalNodes>
          <leafValues>-0.0543665513 0.119438842</leafValues></_>
        <_>
          <internalNodes>0 -1 2211 -0.16655837</internalNodes>
          <leafValues>0.212324515 -0.0286749527</leafValues></_>
        <_>
          <internalNodes>0 -1 2212 0.000959941535</internalNodes>
          <leafValues>-0.0629082844 0.090727292</leafValues></_>
        <_>
          <internalNodes>0 -1 2213 3.58459401e-05</internalNodes>
          <leafValues>0.0444045402 -0.125745207</leafValues></_>
        <_>
          <internalNodes>0 -1 2214 -0.0044423826</internalNodes>
          <leafValues>0.123948276 -0.0470935963</leafValues></_>
        <_>
          <internalNodes>0 -1 2215 -0.00538801588</internalNodes>
          <leafValues>-0.525789738 0.0104914811</leafValues></_>
        <_>
          <internalNodes>0 -1 2216 -0.0303022712</internalNodes>
          <leafValues>-0.0895794556 0.0630233362</leafValues></_>
        <_>
          <internalNodes>0 -1 2217 -0.00211787457</internalNodes>
          <leafValues>-0.573136985 0.0100074857</leafValues></_>
        <_>
          <internalNodes>0 -1 2218 0.00189972634</internalNodes>
          <leafValues>-0.021240931 0.263384581</leafValues></_>
        <_>
          <internalNodes>0 -1 2219 0.000296512822</internalNodes>
          <leafValues>0.0367919765 -0.157163233</leafValues></_>
        <_>
          <internalNodes>0 -1 2220 -0.524203777</internalNodes>
          <leafValues>0.352788091 -0.0154739805</leafValues></_>
        <_>
          <internalNodes>0 -1 2221 -0.00242586294</internalNodes>
          <leafValues>0.115961678 -0.0456901379</leafValues></_>
        <_>
          <internalNodes>0 -1 2222 0.00153577724</internalNodes>
          <leafValues>0.0339635871 -0.175121784</leafValues></_>
        <_>
          <internalNodes>0 -1 2223 -0.0188124049</internalNodes>
          <leafValues>0.216503397 -0.024675943</leafValues></_>
        <_>
          <internalNodes>0 -1 2224 0.00263027614</internalNodes>
          <leafValues>-0.043322403 0.125066772</leafValues></_>
        <_>
          <internalNodes>0 -1 2225 -0.00351068773</internalNodes>
          <leafValues>0.104631856 -0.0520254523</leafValues></_>
        <_>
          <internalNodes>0 -1 2226 0</internalNodes>
          <leafValues>-0.0405540355 0.150851056</leafValues></_>
        <_>
          <internalNodes>0 -1 2227 -0.000242482813</internalNodes>
          <leafValues>0.0428983755 -0.145356536</leafValues></_>
        <_>
          <internalNodes>0 -1 2228 -0.0426181555</internalNodes>
          <leafValues>-0.0263346992 0.226575702</leafValues></_>
        <_>
          <internalNodes>0 -1 2229 0.00287431781</internalNodes>
          <leafValues>-0.0330943279 0.186224699</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>9 15 5 3 -1</_>
        <_>9 16 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 24 8 -1</_>
        <_>6 8 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 10 3 -1</_>
        <_>7 5 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 24 6 -1</_>
        <_>6 11 12 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 11 18 -1</_>
        <_>5 9 11 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 8 8 -1</_>
        <_>7 14 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 4 14 -1</_>
        <_>15 3 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 6 11 -1</_>
        <_>13 13 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 16 -1</_>
        <_>21 7 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 6 18 -1</_>
        <_>9 11 2 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 20 3 -1</_>
        <_>4 5 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 20 12 -1</_>
        <_>1 15 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 4 17 -1</_>
        <_>1 7 2 17 2</_>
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
        <_>10 5 4 13 -1</_>
        <_>11 5 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 3 2 -1</_>
        <_>1 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 6 13 -1</_>
        <_>18 3 2 13 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 8 3 8 -1</_>
        <_>0 12 3 4 2</_>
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
        <_>20 7 1 16 -1</_>
        <_>20 7 1 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 13 9 4 -1</_>
        <_>9 14 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 24 12 -1</_>
        <_>8 10 8 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 12 24 -1</_>
        <_>12 12 12 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 3 10 -1</_>
        <_>12 0 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 14 9 -1</_>
        <_>17 11 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 16 6 -1</_>
        <_>0 2 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 22 -1</_>
        <_>1 2 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 2 2 -1</_>
        <_>13 13 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 10 12 13 -1</_>
        <_>6 10 6 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 18 -1</_>
        <_>12 5 12 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 5 9 -1</_>
        <_>18 14 5 3 2</_>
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
        <_>0 20 10 4 -1</_>
        <_>5 20 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 2 12 -1</_>
        <_>19 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 14 2 -1</_>
        <_>4 15 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 10 2 -1</_>
        <_>7 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 4 20 -1</_>
        <_>21 4 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 4 22 -1</_>
        <_>21 2 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 9 4 -1</_>
        <_>6 8 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 1 4 -1</_>
        <_>1 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 15 4 -1</_>
        <_>0 15 15 2 2</_>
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
        <_>15 15 6 9 -1</_>
        <_>15 18 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 13 4 -1</_>
        <_>5 19 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 18 18 4 -1</_>
        <_>2 19 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 4 14 -1</_>
        <_>11 2 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 22 4 -1</_>
        <_>1 14 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 1 9 -1</_>
        <_>14 10 1 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 6 23 18 -1</_>
        <_>0 15 23 9 2</_>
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
        <_>15 19 8 4 -1</_>
        <_>19 19 4 4 2</_>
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
        <_>10 7 1 4 -1</_>
        <_>10 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 3 15 -1</_>
        <_>12 12 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 6 4 -1</_>
        <_>12 11 3 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 6 14 4 -1</_>
        <_>10 6 7 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 17 5 4 -1</_>
        <_>9 18 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 17 3 -1</_>
        <_>0 22 17 1 2</_>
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
        <_>22 1 2 21 -1</_>
        <_>23 1 1 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 22 4 -1</_>
        <_>0 22 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 19 8 4 -1</_>
        <_>8 20 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 3 5 -1</_>
        <_>19 2 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 2 4 -1</_>
        <_>4 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 1 16 -1</_>
        <_>12 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 12 8 -1</_>
        <_>7 8 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 14 5 -1</_>
        <_>17 10 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 10 8 -1</_>
        <_>8 2 5 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 4 9 15 -1</_>
        <_>9 9 3 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 16 2 -1</_>
        <_>3 17 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 2 12 -1</_>
        <_>7 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 6 13 -1</_>
        <_>15 11 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 4 8 -1</_>
        <_>8 15 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 4 7 -1</_>
        <_>1 8 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 3 10 -1</_>
        <_>21 10 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 4 22 -1</_>
        <_>18 13 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 18 -1</_>
        <_>12 4 12 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 14 13 -1</_>
        <_>7 11 7 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 5 4 -1</_>
        <_>9 19 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 2 6 -1</_>
        <_>15 11 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 6 2 16 -1</_>
        <_>17 6 2 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 9 2 15 -1</_>
        <_>23 9 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 15 -1</_>
        <_>11 0 2 15 2</_>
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
        <_>1 4 3 3 -1</_>
        <_>2 4 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 12 4 -1</_>
        <_>7 19 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 18 10 -1</_>
        <_>13 14 9 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 16 8 -1</_>
        <_>9 15 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 8 8 -1</_>
        <_>8 14 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 2 6 -1</_>
        <_>10 18 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 12 7 -1</_>
        <_>11 9 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 15 3 -1</_>
        <_>9 20 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 8 2 -1</_>
        <_>14 11 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 6 16 2 -1</_>
        <_>5 6 8 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 6 8 2 -1</_>
        <_>5 7 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 23 12 1 -1</_>
        <_>15 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 19 4 -1</_>
        <_>3 21 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 3 12 -1</_>
        <_>4 14 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 7 6 -1</_>
        <_>8 14 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 4 3 -1</_>
        <_>15 10 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 15 8 -1</_>
        <_>2 7 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 6 4 -1</_>
        <_>16 13 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 21 4 -1</_>
        <_>0 1 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 1 2 -1</_>
        <_>21 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 7 8 -1</_>
        <_>8 18 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 15 2 -1</_>
        <_>8 13 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 3 8 -1</_>
        <_>15 17 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 6 12 -1</_>
        <_>18 14 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 11 4 -1</_>
        <_>11 14 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 10 9 -1</_>
        <_>19 14 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 10 -1</_>
        <_>22 10 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 4 13 -1</_>
        <_>20 7 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 1 14 -1</_>
        <_>0 10 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 2 18 -1</_>
        <_>3 4 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 2 1 -1</_>
        <_>5 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 4 12 -1</_>
        <_>18 2 2 12 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 21 4 3 -1</_>
        <_>3 22 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 16 3 -1</_>
        <_>4 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 3 15 -1</_>
        <_>22 4 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 4 20 -1</_>
        <_>10 9 4 10 2</_>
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
        <_>4 10 13 12 -1</_>
        <_>4 13 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 2 15 -1</_>
        <_>18 6 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 4 9 -1</_>
        <_>21 5 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 4 15 -1</_>
        <_>21 4 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 24 13 -1</_>
        <_>6 9 12 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 6 -1</_>
        <_>8 7 8 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 4 6 -1</_>
        <_>12 10 4 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 18 6 3 -1</_>
        <_>10 19 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 9 18 -1</_>
        <_>9 10 3 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 11 18 -1</_>
        <_>4 12 11 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 3 17 -1</_>
        <_>1 5 1 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 9 -1</_>
        <_>12 12 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 6 9 -1</_>
        <_>13 11 2 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 2 4 -1</_>
        <_>11 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 16 11 4 -1</_>
        <_>7 18 11 2 2</_>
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
        <_>2 0 21 24 -1</_>
        <_>2 12 21 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 15 1 -1</_>
        <_>9 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 10 -1</_>
        <_>22 11 1 5 2</_>
        <_>23 16 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 19 6 -1</_>
        <_>0 2 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 16 6 -1</_>
        <_>4 13 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 4 2 -1</_>
        <_>11 12 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 14 10 2 -1</_>
        <_>9 15 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 12 21 -1</_>
        <_>18 3 6 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 1 3 -1</_>
        <_>0 21 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 1 4 -1</_>
        <_>3 11 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 7 3 4 -1</_>
        <_>13 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 23 6 -1</_>
        <_>0 21 23 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 13 -1</_>
        <_>22 0 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 9 2 -1</_>
        <_>2 16 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 10 2 -1</_>
        <_>7 12 10 1 2</_>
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
        <_>0 21 6 1 -1</_>
        <_>3 21 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 4 22 -1</_>
        <_>1 2 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 4 22 -1</_>
        <_>1 0 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 16 8 -1</_>
        <_>2 15 16 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 8 11 -1</_>
        <_>11 1 4 11 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 10 6 12 -1</_>
        <_>8 10 3 6 2</_>
        <_>11 16 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 10 1 -1</_>
        <_>9 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 2 4 -1</_>
        <_>13 18 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 14 -1</_>
        <_>11 0 2 14 2</_>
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
        <_>20 9 4 14 -1</_>
        <_>21 9 2 14 2</_>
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
        <_>10 16 4 6 -1</_>
        <_>10 18 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 18 6 -1</_>
        <_>9 13 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 2 12 -1</_>
        <_>14 10 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 9 10 4 -1</_>
        <_>3 10 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 21 3 3 -1</_>
        <_>21 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 18 11 3 -1</_>
        <_>3 19 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 21 4 -1</_>
        <_>3 13 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 15 2 -1</_>
        <_>9 13 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 12 12 -1</_>
        <_>18 12 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 20 12 -1</_>
        <_>7 2 10 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 10 4 -1</_>
        <_>19 20 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 4 17 -1</_>
        <_>5 0 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 7 8 -1</_>
        <_>4 9 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 4 -1</_>
        <_>0 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 8 7 -1</_>
        <_>4 15 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 1 4 -1</_>
        <_>1 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 20 10 -1</_>
        <_>7 13 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 10 2 -1</_>
        <_>6 10 5 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 18 6 4 -1</_>
        <_>8 19 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 2 21 -1</_>
        <_>0 10 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 4 24 -1</_>
        <_>2 0 2 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 14 -1</_>
        <_>0 9 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 1 20 -1</_>
        <_>0 9 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 2 2 -1</_>
        <_>19 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 6 12 -1</_>
        <_>16 13 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 6 1 -1</_>
        <_>5 23 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 14 4 -1</_>
        <_>5 7 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 5 4 -1</_>
        <_>9 7 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 14 4 -1</_>
        <_>4 1 7 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>21 2 1 22 -1</_>
        <_>21 13 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 1 12 -1</_>
        <_>16 15 1 6 2</_>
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
        <_>21 9 3 12 -1</_>
        <_>22 9 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 14 9 -1</_>
        <_>7 10 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 16 9 -1</_>
        <_>1 13 16 3 2</_>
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
        <_>8 3 15 3 -1</_>
        <_>13 4 5 1 9</_>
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
        <_>0 23 24 1 -1</_>
        <_>12 23 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 15 5 4 -1</_>
        <_>12 17 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 4 -1</_>
        <_>23 10 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 3 21 -1</_>
        <_>11 9 1 7 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 23 2 -1</_>
        <_>1 14 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 20 20 -1</_>
        <_>1 9 20 10 2</_>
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
        <_>0 11 4 8 -1</_>
        <_>1 11 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 2 1 16 -1</_>
        <_>23 10 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 4 1 -1</_>
        <_>8 12 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 7 24 14 -1</_>
        <_>6 7 12 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 21 3 -1</_>
        <_>8 5 7 3 2</_>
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
        <_>6 9 4 8 -1</_>
        <_>7 9 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 2 10 -1</_>
        <_>13 12 1 10 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 18 12 6 -1</_>
        <_>14 18 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 3 7 -1</_>
        <_>9 4 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 5 4 -1</_>
        <_>18 14 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 22 14 -1</_>
        <_>1 16 22 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 18 9 -1</_>
        <_>14 15 9 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 7 12 -1</_>
        <_>17 15 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 4 13 -1</_>
        <_>18 6 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 6 3 -1</_>
        <_>3 20 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 10 11 -1</_>
        <_>5 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 22 10 2 -1</_>
        <_>10 23 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 6 1 -1</_>
        <_>4 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 14 2 -1</_>
        <_>2 7 14 1 2</_>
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
        <_>9 19 13 3 -1</_>
        <_>9 20 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 8 6 -1</_>
        <_>14 9 8 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 8 4 15 -1</_>
        <_>4 8 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 17 3 -1</_>
        <_>5 1 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 8 12 -1</_>
        <_>7 1 4 6 2</_>
        <_>11 7 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 13 2 -1</_>
        <_>2 11 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 2 2 -1</_>
        <_>1 4 1 1 2</_>
        <_>2 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 20 4 -1</_>
        <_>0 13 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 4 20 -1</_>
        <_>2 4 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 7 2 -1</_>
        <_>6 12 7 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 16 12 8 -1</_>
        <_>8 18 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 4 19 -1</_>
        <_>6 5 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 23 2 1 -1</_>
        <_>21 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 12 16 -1</_>
        <_>8 8 6 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 23 12 -1</_>
        <_>1 13 23 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 13 1 8 -1</_>
        <_>22 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 16 1 -1</_>
        <_>14 12 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 2 8 -1</_>
        <_>14 9 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 10 4 -1</_>
        <_>6 10 10 2 2</_>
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
        <_>1 3 2 1 -1</_>
        <_>2 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 1 12 -1</_>
        <_>1 15 1 6 2</_>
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
        <_>22 4 1 3 -1</_>
        <_>22 5 1 1 2</_>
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
        <_>7 16 1 6 -1</_>
        <_>7 19 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 10 8 -1</_>
        <_>8 16 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 19 15 -1</_>
        <_>1 11 19 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 21 12 -1</_>
        <_>8 0 7 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 20 13 -1</_>
        <_>7 4 10 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 12 10 -1</_>
        <_>18 12 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 3 3 -1</_>
        <_>18 12 1 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 18 14 -1</_>
        <_>3 14 18 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 12 15 -1</_>
        <_>10 2 4 15 2</_>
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
        <_>14 1 7 12 -1</_>
        <_>14 4 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 4 13 -1</_>
        <_>3 8 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 2 19 -1</_>
        <_>2 4 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 15 4 -1</_>
        <_>5 14 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 8 4 -1</_>
        <_>13 7 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 6 -1</_>
        <_>22 11 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 18 9 -1</_>
        <_>7 17 6 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 12 4 -1</_>
        <_>5 7 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 16 4 -1</_>
        <_>5 1 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 18 3 -1</_>
        <_>6 2 6 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 1 2 -1</_>
        <_>15 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 1 -1</_>
        <_>13 0 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 2 4 -1</_>
        <_>23 20 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 20 4 -1</_>
        <_>1 12 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 23 15 1 -1</_>
        <_>11 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 6 1 -1</_>
        <_>11 9 3 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 1 2 16 -1</_>
        <_>13 1 1 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 8 2 -1</_>
        <_>2 10 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 12 6 4 -1</_>
        <_>12 12 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 5 4 15 -1</_>
        <_>4 5 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 14 4 -1</_>
        <_>1 19 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 4 21 -1</_>
        <_>7 2 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 24 4 -1</_>
        <_>0 10 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 4 10 -1</_>
        <_>14 7 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 14 10 -1</_>
        <_>7 8 7 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 24 -1</_>
        <_>22 12 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 3 12 -1</_>
        <_>6 15 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 16 18 -1</_>
        <_>7 0 8 9 2</_>
        <_>15 9 8 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 22 8 -1</_>
        <_>13 16 11 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 15 18 -1</_>
        <_>13 10 5 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 5 18 -1</_>
        <_>10 11 5 6 2</_>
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
        <_>0 3 2 17 -1</_>
        <_>1 3 1 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 6 1 -1</_>
        <_>16 5 2 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 13 17 4 -1</_>
        <_>0 14 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 17 15 3 -1</_>
        <_>10 17 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 22 3 -1</_>
        <_>0 22 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 3 1 -1</_>
        <_>13 16 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 12 -1</_>
        <_>21 8 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 19 9 -1</_>
        <_>2 18 19 3 2</_>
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
        <_>6 17 11 4 -1</_>
        <_>6 18 11 2 2</_>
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
        <_>9 10 7 2 -1</_>
        <_>9 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 7 8 -1</_>
        <_>10 10 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 3 8 -1</_>
        <_>16 14 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 6 11 -1</_>
        <_>21 13 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 19 8 5 -1</_>
        <_>20 19 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 12 9 -1</_>
        <_>6 0 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 14 22 -1</_>
        <_>2 2 7 11 2</_>
        <_>9 13 7 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 15 3 -1</_>
        <_>8 1 5 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 6 5 -1</_>
        <_>3 19 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 8 6 -1</_>
        <_>7 8 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 6 2 -1</_>
        <_>17 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 24 17 -1</_>
        <_>12 3 12 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 4 16 -1</_>
        <_>19 16 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 2 6 -1</_>
        <_>8 15 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 2 12 -1</_>
        <_>6 13 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 18 11 -1</_>
        <_>9 5 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 21 9 -1</_>
        <_>3 13 21 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 3 19 -1</_>
        <_>1 1 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 2 18 -1</_>
        <_>18 6 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 22 12 2 -1</_>
        <_>18 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 9 3 -1</_>
        <_>16 14 3 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 4 20 -1</_>
        <_>18 0 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 1 3 -1</_>
        <_>15 10 1 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 19 8 4 -1</_>
        <_>3 20 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 3 16 -1</_>
        <_>0 12 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 6 20 -1</_>
        <_>1 13 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 5 2 -1</_>
        <_>0 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 4 14 -1</_>
        <_>20 17 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 5 4 -1</_>
        <_>0 13 5 2 2</_>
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
        <_>23 17 1 3 -1</_>
        <_>23 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 4 6 -1</_>
        <_>20 8 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 4 2 1 -1</_>
        <_>22 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 4 21 -1</_>
        <_>3 3 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 14 22 -1</_>
        <_>8 2 7 11 2</_>
        <_>15 13 7 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 21 3 -1</_>
        <_>7 2 7 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 7 -1</_>
        <_>7 0 10 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 4 19 -1</_>
        <_>17 4 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 15 8 -1</_>
        <_>3 10 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 14 4 -1</_>
        <_>0 7 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 18 -1</_>
        <_>9 0 10 18 2</_>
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
        <_>8 7 4 8 -1</_>
        <_>8 9 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 13 4 -1</_>
        <_>9 5 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 2 -1</_>
        <_>23 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 1 6 -1</_>
        <_>11 19 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 8 4 -1</_>
        <_>0 16 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 16 2 8 -1</_>
        <_>23 16 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 8 -1</_>
        <_>22 10 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 8 16 -1</_>
        <_>8 0 4 8 2</_>
        <_>12 8 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 2 1 -1</_>
        <_>9 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 10 4 -1</_>
        <_>4 18 5 2 2</_>
        <_>9 20 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 1 3 -1</_>
        <_>1 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 4 2 -1</_>
        <_>11 11 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 15 16 6 -1</_>
        <_>3 17 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 6 7 -1</_>
        <_>13 7 2 7 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 22 3 2 -1</_>
        <_>17 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 4 11 -1</_>
        <_>19 11 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 22 4 1 -1</_>
        <_>21 22 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 2 8 -1</_>
        <_>6 18 2 4 2</_>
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
        <_>0 8 4 8 -1</_>
        <_>1 8 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 15 11 6 -1</_>
        <_>6 18 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 18 15 -1</_>
        <_>10 14 6 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 15 4 -1</_>
        <_>9 14 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 6 3 -1</_>
        <_>14 14 6 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>21 10 3 2 -1</_>
        <_>21 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 4 -1</_>
        <_>22 11 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 18 -1</_>
        <_>6 4 12 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 20 6 -1</_>
        <_>4 8 20 3 2</_>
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
        <_>20 9 4 9 -1</_>
        <_>21 9 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 6 3 -1</_>
        <_>14 17 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 15 4 -1</_>
        <_>3 13 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 6 2 -1</_>
        <_>1 12 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 5 2 -1</_>
        <_>1 12 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 22 4 -1</_>
        <_>2 13 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 2 4 -1</_>
        <_>7 5 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 14 4 -1</_>
        <_>7 1 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 2 2 -1</_>
        <_>4 0 1 1 2</_>
        <_>5 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 14 -1</_>
        <_>9 0 10 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 10 8 -1</_>
        <_>18 13 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 3 8 -1</_>
        <_>15 16 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 12 5 -1</_>
        <_>10 6 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 8 9 -1</_>
        <_>5 3 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 17 3 -1</_>
        <_>4 11 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 6 2 -1</_>
        <_>13 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 1 4 -1</_>
        <_>23 10 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 4 17 -1</_>
        <_>16 5 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 15 18 -1</_>
        <_>0 7 15 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 18 -1</_>
        <_>22 0 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 8 23 -1</_>
        <_>5 1 4 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 7 10 -1</_>
        <_>17 1 7 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 3 4 10 -1</_>
        <_>10 8 4 5 2</_>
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
        <_>13 3 2 4 -1</_>
        <_>13 3 1 2 2</_>
        <_>14 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 24 3 -1</_>
        <_>8 12 8 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 3 24 -1</_>
        <_>18 12 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 16 3 -1</_>
        <_>3 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 21 1 3 -1</_>
        <_>23 22 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 24 -1</_>
        <_>22 6 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 18 1 -1</_>
        <_>11 23 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 4 6 -1</_>
        <_>11 12 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 16 9 2 -1</_>
        <_>11 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 19 12 -1</_>
        <_>4 15 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 8 -1</_>
        <_>0 12 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 23 2 -1</_>
        <_>0 1 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 3 4 -1</_>
        <_>22 2 1 4 2</_>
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
        <_>2 1 21 10 -1</_>
        <_>2 6 21 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 6 9 -1</_>
        <_>15 8 6 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 14 21 4 -1</_>
        <_>2 15 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 21 6 -1</_>
        <_>3 13 21 2 2</_>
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
        <_>0 1 6 22 -1</_>
        <_>0 12 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 20 12 4 -1</_>
        <_>5 21 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 15 4 -1</_>
        <_>2 21 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 2 10 -1</_>
        <_>9 15 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 9 2 -1</_>
        <_>7 13 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 13 4 -1</_>
        <_>3 13 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 4 1 -1</_>
        <_>2 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 8 10 -1</_>
        <_>16 15 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 3 4 -1</_>
        <_>17 11 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 19 12 3 -1</_>
        <_>6 20 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 23 3 1 -1</_>
        <_>19 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 20 4 -1</_>
        <_>1 22 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 4 14 -1</_>
        <_>1 10 2 14 2</_>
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
        <_>20 11 4 11 -1</_>
        <_>21 11 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 2 6 -1</_>
        <_>9 5 2 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>19 22 4 2 -1</_>
        <_>21 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 22 -1</_>
        <_>15 0 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 17 -1</_>
        <_>15 0 9 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 3 10 -1</_>
        <_>21 13 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 3 12 -1</_>
        <_>20 15 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 3 8 -1</_>
        <_>2 4 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 5 12 -1</_>
        <_>0 14 5 6 2</_>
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
        <_>7 11 9 12 -1</_>
        <_>7 17 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 14 9 -1</_>
        <_>7 14 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 2 5 -1</_>
        <_>19 10 1 5 2</_>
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
        <_>3 0 20 4 -1</_>
        <_>3 0 10 2 2</_>
        <_>13 2 10 2 2</_>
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
        <_>4 10 4 13 -1</_>
        <_>5 10 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 9 2 -1</_>
        <_>8 10 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 6 4 -1</_>
        <_>8 7 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 6 12 -1</_>
        <_>8 10 3 6 2</_>
        <_>11 16 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 9 3 -1</_>
        <_>2 11 9 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 6 2 16 -1</_>
        <_>6 6 1 16 2</_>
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
        <_>6 16 11 4 -1</_>
        <_>6 18 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 17 8 -1</_>
        <_>1 13 17 4 2</_>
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
        <_>9 14 10 6 -1</_>
        <_>9 16 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 12 3 -1</_>
        <_>2 22 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 14 -1</_>
        <_>0 7 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 10 4 -1</_>
        <_>6 5 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 2 4 -1</_>
        <_>7 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 21 9 -1</_>
        <_>8 18 7 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 21 3 -1</_>
        <_>9 6 7 3 2</_>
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
        <_>0 0 24 7 -1</_>
        <_>6 0 12 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 7 -1</_>
        <_>7 0 10 7 2</_>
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
        <_>10 7 3 4 -1</_>
        <_>10 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 11 2 -1</_>
        <_>2 14 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 1 12 -1</_>
        <_>8 15 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 8 10 -1</_>
        <_>19 14 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 16 -1</_>
        <_>22 4 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 2 12 -1</_>
        <_>19 8 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 23 4 -1</_>
        <_>0 14 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 4 4 -1</_>
        <_>18 12 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 14 3 -1</_>
        <_>9 5 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 20 15 -1</_>
        <_>11 2 10 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 18 8 -1</_>
        <_>2 4 9 4 2</_>
        <_>11 8 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 18 2 -1</_>
        <_>13 11 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 18 -1</_>
        <_>18 4 1 18 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 0 14 12 -1</_>
        <_>6 0 7 6 2</_>
        <_>13 6 7 6 2</_>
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
        <_>22 6 2 18 -1</_>
        <_>22 6 1 9 2</_>
        <_>23 15 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 2 5 -1</_>
        <_>22 0 1 5 2</_>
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
        <_>5 4 15 15 -1</_>
        <_>10 4 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 6 2 -1</_>
        <_>17 5 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 2 20 -1</_>
        <_>0 9 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 18 19 2 -1</_>
        <_>3 19 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 5 6 -1</_>
        <_>11 19 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 4 4 -1</_>
        <_>8 11 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 4 18 -1</_>
        <_>18 4 2 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 4 4 -1</_>
        <_>5 8 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 1 16 -1</_>
        <_>2 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 5 20 -1</_>
        <_>0 14 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 4 18 -1</_>
        <_>15 3 2 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 1 -1</_>
        <_>15 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 1 -1</_>
        <_>6 2 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 2 1 -1</_>
        <_>2 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 4 5 -1</_>
        <_>2 9 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 4 2 -1</_>
        <_>4 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 3 -1</_>
        <_>9 1 7 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 4 -1</_>
        <_>3 6 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 5 8 -1</_>
        <_>14 12 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 1 9 -1</_>
        <_>16 15 1 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 11 8 2 -1</_>
        <_>16 11 8 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 9 4 7 -1</_>
        <_>18 9 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 9 1 -1</_>
        <_>6 15 3 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 19 4 4 -1</_>
        <_>7 19 2 2 2</_>
        <_>9 21 2 2 2</_>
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
        <_>0 17 4 6 -1</_>
        <_>0 20 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 12 9 -1</_>
        <_>10 11 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 12 7 -1</_>
        <_>13 12 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 12 -1</_>
        <_>8 16 8 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 23 4 1 -1</_>
        <_>3 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 4 9 -1</_>
        <_>3 7 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 4 19 -1</_>
        <_>4 1 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 12 9 -1</_>
        <_>12 17 4 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 24 9 -1</_>
        <_>8 17 8 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 18 -1</_>
        <_>21 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 5 6 -1</_>
        <_>11 11 5 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 2 2 22 -1</_>
        <_>0 13 2 11 2</_>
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
        <_>14 12 4 12 -1</_>
        <_>14 15 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 15 9 -1</_>
        <_>5 13 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 3 9 -1</_>
        <_>1 10 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 2 3 -1</_>
        <_>22 4 1 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 1 2 19 -1</_>
        <_>13 1 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 14 12 -1</_>
        <_>6 9 14 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 7 6 -1</_>
        <_>9 21 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 16 2 -1</_>
        <_>16 22 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 2 11 -1</_>
        <_>2 8 1 11 2</_>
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
        <_>0 16 24 3 -1</_>
        <_>12 16 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 12 3 -1</_>
        <_>3 10 12 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 13 2 3 -1</_>
        <_>8 14 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 2 4 -1</_>
        <_>21 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 20 10 4 -1</_>
        <_>13 22 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 3 6 -1</_>
        <_>1 2 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 4 -1</_>
        <_>2 1 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 21 4 -1</_>
        <_>0 1 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 13 -1</_>
        <_>12 4 12 13 2</_>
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
        <_>12 11 4 3 -1</_>
        <_>12 11 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 3 19 16 -1</_>
        <_>2 7 19 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 13 3 -1</_>
        <_>2 13 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 6 -1</_>
        <_>2 2 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 14 4 -1</_>
        <_>9 3 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 2 2 -1</_>
        <_>10 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 4 20 -1</_>
        <_>8 8 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 19 15 -1</_>
        <_>3 5 19 5 2</_>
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
        <_>1 12 2 2 -1</_>
        <_>1 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 8 3 -1</_>
        <_>3 9 4 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 8 4 3 -1</_>
        <_>22 8 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 4 7 -1</_>
        <_>19 8 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 5 -1</_>
        <_>21 8 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 8 15 -1</_>
        <_>19 0 4 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 2 -1</_>
        <_>1 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 9 12 -1</_>
        <_>15 13 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 3 15 -1</_>
        <_>21 14 1 5 9</_>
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
        <_>17 1 1 2 -1</_>
        <_>17 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 4 -1</_>
        <_>0 2 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 8 2 -1</_>
        <_>7 12 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 2 2 -1</_>
        <_>2 0 1 1 2</_>
        <_>3 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 2 24 -1</_>
        <_>5 12 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 8 3 -1</_>
        <_>8 21 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 9 2 -1</_>
        <_>9 14 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 20 14 -1</_>
        <_>7 1 10 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 2 4 -1</_>
        <_>19 13 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 9 1 12 -1</_>
        <_>21 9 1 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 23 18 1 -1</_>
        <_>9 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 24 16 -1</_>
        <_>0 16 24 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 3 6 -1</_>
        <_>20 11 3 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 12 10 2 -1</_>
        <_>4 12 5 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 19 12 3 -1</_>
        <_>10 19 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 16 1 -1</_>
        <_>7 1 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 8 3 -1</_>
        <_>2 5 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 6 4 -1</_>
        <_>7 6 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 3 8 -1</_>
        <_>13 14 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 9 9 -1</_>
        <_>10 18 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 2 9 -1</_>
        <_>2 13 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 4 4 16 -1</_>
        <_>18 4 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 4 5 -1</_>
        <_>15 11 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 21 -1</_>
        <_>12 2 3 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 4 11 -1</_>
        <_>13 4 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 10 5 -1</_>
        <_>6 19 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 19 4 -1</_>
        <_>5 13 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 2 2 -1</_>
        <_>0 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 7 4 -1</_>
        <_>6 13 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 4 21 -1</_>
        <_>4 9 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 2 8 -1</_>
        <_>6 14 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 12 11 -1</_>
        <_>6 11 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 1 4 -1</_>
        <_>10 7 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 21 9 1 -1</_>
        <_>9 21 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 13 -1</_>
        <_>2 10 2 13 2</_>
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
        <_>22 0 1 3 -1</_>
        <_>22 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 21 21 -1</_>
        <_>2 8 21 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 11 1 12 -1</_>
        <_>23 11 1 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 0 6 1 -1</_>
        <_>18 0 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 14 12 -1</_>
        <_>12 9 7 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 12 15 -1</_>
        <_>13 8 6 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 6 2 -1</_>
        <_>1 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 22 4 -1</_>
        <_>0 11 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 6 4 -1</_>
        <_>7 4 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 4 20 -1</_>
        <_>3 4 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 4 4 -1</_>
        <_>9 17 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 4 4 -1</_>
        <_>4 14 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 19 17 4 -1</_>
        <_>4 20 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 14 8 -1</_>
        <_>5 10 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 4 11 -1</_>
        <_>1 7 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 19 3 4 -1</_>
        <_>21 19 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 6 2 -1</_>
        <_>12 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 22 2 -1</_>
        <_>1 11 22 1 2</_>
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
        <_>4 6 2 2 -1</_>
        <_>4 6 1 1 2</_>
        <_>5 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 4 22 -1</_>
        <_>4 1 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 4 4 -1</_>
        <_>4 0 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 18 8 -1</_>
        <_>9 1 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 18 2 -1</_>
        <_>9 13 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 15 12 -1</_>
        <_>10 3 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 23 12 1 -1</_>
        <_>16 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 4 14 -1</_>
        <_>1 10 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 11 12 -1</_>
        <_>5 13 11 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 16 2 -1</_>
        <_>0 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 3 2 -1</_>
        <_>14 12 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 18 1 -1</_>
        <_>11 7 6 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>14 7 10 3 -1</_>
        <_>14 7 5 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 3 5 12 -1</_>
        <_>10 9 5 6 2</_>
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
        <_>12 8 10 15 -1</_>
        <_>17 8 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 24 10 -1</_>
        <_>6 7 12 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 10 18 -1</_>
        <_>12 7 10 6 2</_>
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
        <_>0 21 10 3 -1</_>
        <_>0 22 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 18 21 5 -1</_>
        <_>9 18 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 12 15 -1</_>
        <_>5 11 4 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 12 1 -1</_>
        <_>10 12 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 10 4 -1</_>
        <_>0 14 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 20 4 -1</_>
        <_>6 15 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 3 6 -1</_>
        <_>7 11 3 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 13 18 4 -1</_>
        <_>4 14 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 8 4 -1</_>
        <_>9 9 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 18 15 -1</_>
        <_>10 10 6 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 14 4 -1</_>
        <_>1 17 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 19 4 -1</_>
        <_>4 18 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 6 12 -1</_>
        <_>3 14 2 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 4 18 -1</_>
        <_>9 6 2 9 2</_>
        <_>11 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 12 1 12 -1</_>
        <_>23 16 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 12 20 -1</_>
        <_>6 0 6 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 20 9 -1</_>
        <_>5 6 10 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 8 2 9 -1</_>
        <_>23 8 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 2 12 -1</_>
        <_>1 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 4 1 -1</_>
        <_>18 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 3 2 -1</_>
        <_>8 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 16 9 -1</_>
        <_>1 12 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 2 12 -1</_>
        <_>3 16 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 18 8 -1</_>
        <_>6 7 9 4 2</_>
        <_>15 11 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 1 8 -1</_>
        <_>1 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 20 4 -1</_>
        <_>7 10 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 16 6 -1</_>
        <_>8 2 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 1 20 -1</_>
        <_>1 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 15 1 -1</_>
        <_>6 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 9 2 -1</_>
        <_>10 17 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 1 3 -1</_>
        <_>15 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 2 -1</_>
        <_>0 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 23 12 -1</_>
        <_>0 15 23 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 6 2 -1</_>
        <_>4 16 3 1 2</_>
        <_>7 17 3 1 2</_>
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
        <_>6 23 3 1 -1</_>
        <_>7 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 17 3 4 -1</_>
        <_>7 18 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 3 4 -1</_>
        <_>22 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 15 15 -1</_>
        <_>11 0 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 12 4 -1</_>
        <_>10 16 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 8 -1</_>
        <_>22 11 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 4 9 -1</_>
        <_>17 13 4 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 11 14 7 -1</_>
        <_>17 11 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 2 20 -1</_>
        <_>0 4 1 10 2</_>
        <_>1 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 20 -1</_>
        <_>0 10 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 22 14 -1</_>
        <_>13 5 11 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 4 10 -1</_>
        <_>4 7 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 22 4 2 -1</_>
        <_>22 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 4 4 -1</_>
        <_>18 1 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 13 1 3 -1</_>
        <_>10 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 1 3 -1</_>
        <_>1 21 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 6 2 -1</_>
        <_>10 12 2 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 4 24 9 -1</_>
        <_>0 7 24 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 18 1 6 -1</_>
        <_>20 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 6 6 -1</_>
        <_>12 9 3 6 2</_>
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
        <_>4 11 16 2 -1</_>
        <_>12 11 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>0 1 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 3 2 -1</_>
        <_>4 2 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 1 4 -1</_>
        <_>6 9 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 17 8 2 -1</_>
        <_>10 18 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 18 3 -1</_>
        <_>11 18 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 6 8 -1</_>
        <_>12 9 6 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 13 8 2 -1</_>
        <_>10 13 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 4 24 -1</_>
        <_>8 0 2 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 14 9 -1</_>
        <_>7 13 7 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 2 10 -1</_>
        <_>22 6 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 8 16 -1</_>
        <_>13 9 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 16 2 -1</_>
        <_>2 8 8 1 2</_>
        <_>10 9 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 18 6 -1</_>
        <_>10 15 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 23 10 -1</_>
        <_>0 12 23 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 4 8 -1</_>
        <_>10 11 2 4 2</_>
        <_>12 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 4 2 -1</_>
        <_>0 13 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 6 5 -1</_>
        <_>19 12 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 4 10 -1</_>
        <_>20 7 2 10 2</_>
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
        <_>7 18 1 6 -1</_>
        <_>7 21 1 3 2</_>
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
        <_>15 20 4 4 -1</_>
        <_>15 21 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 14 2 -1</_>
        <_>9 0 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 21 6 3 -1</_>
        <_>20 21 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 14 2 3 -1</_>
        <_>11 15 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 6 5 -1</_>
        <_>15 5 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 1 3 -1</_>
        <_>9 4 1 1 2</_>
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
        <_>0 3 24 14 -1</_>
        <_>8 3 8 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 18 3 -1</_>
        <_>10 2 6 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 18 24 -1</_>
        <_>0 0 9 12 2</_>
        <_>9 12 9 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 5 3 -1</_>
        <_>4 13 5 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 17 4 7 -1</_>
        <_>4 17 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 8 9 -1</_>
        <_>16 6 4 9 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 7 23 8 -1</_>
        <_>1 11 23 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 10 2 -1</_>
        <_>5 11 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 4 2 -1</_>
        <_>19 0 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 8 10 -1</_>
        <_>19 1 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 15 9 -1</_>
        <_>2 10 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 6 -1</_>
        <_>0 2 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 14 4 -1</_>
        <_>0 9 14 2 2</_>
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
        <_>4 19 11 3 -1</_>
        <_>4 20 11 1 2</_>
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
        <_>12 4 8 6 -1</_>
        <_>10 6 8 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 12 21 9 -1</_>
        <_>9 15 7 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 7 2 -1</_>
        <_>9 13 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 18 8 -1</_>
        <_>3 13 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 2 8 -1</_>
        <_>11 17 2 4 2</_>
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
        <_>0 0 21 24 -1</_>
        <_>0 8 21 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 18 -1</_>
        <_>0 7 24 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 18 5 -1</_>
        <_>9 9 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 5 4 -1</_>
        <_>12 8 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 12 -1</_>
        <_>23 9 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 7 6 -1</_>
        <_>9 11 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 2 10 -1</_>
        <_>10 9 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 3 2 -1</_>
        <_>13 10 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 2 2 -1</_>
        <_>13 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 2 4 -1</_>
        <_>6 19 1 2 2</_>
        <_>7 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 21 14 3 -1</_>
        <_>8 22 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 4 1 -1</_>
        <_>19 6 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 10 4 9 -1</_>
        <_>1 10 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 3 12 -1</_>
        <_>20 14 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 4 13 -1</_>
        <_>1 5 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 2 2 -1</_>
        <_>2 8 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 9 6 14 -1</_>
        <_>8 9 3 7 2</_>
        <_>11 16 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 10 12 -1</_>
        <_>19 5 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 4 10 -1</_>
        <_>21 10 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 4 19 -1</_>
        <_>21 5 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 4 1 -1</_>
        <_>1 18 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 19 13 4 -1</_>
        <_>2 20 13 2 2</_>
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
        <_>3 3 12 3 -1</_>
        <_>7 4 4 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 4 8 -1</_>
        <_>19 8 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 4 12 9 -1</_>
        <_>8 4 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 2 4 -1</_>
        <_>22 20 1 2 2</_>
        <_>23 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 12 22 -1</_>
        <_>2 2 6 11 2</_>
        <_>8 13 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 2 -1</_>
        <_>6 2 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 2 8 -1</_>
        <_>13 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 8 22 -1</_>
        <_>8 13 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 15 4 -1</_>
        <_>4 20 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 12 7 -1</_>
        <_>7 14 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 6 6 -1</_>
        <_>8 12 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 22 3 1 -1</_>
        <_>5 22 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 3 21 -1</_>
        <_>1 9 1 7 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 5 8 -1</_>
        <_>12 4 5 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 10 2 12 -1</_>
        <_>6 10 1 6 2</_>
        <_>7 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 13 13 8 -1</_>
        <_>5 15 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 7 4 -1</_>
        <_>17 12 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 18 12 -1</_>
        <_>9 15 6 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 12 4 -1</_>
        <_>10 18 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 4 24 -1</_>
        <_>7 8 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 12 7 -1</_>
        <_>12 0 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 10 -1</_>
        <_>7 0 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 1 2 -1</_>
        <_>0 5 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 6 6 -1</_>
        <_>6 14 6 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 12 1 4 -1</_>
        <_>22 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 10 12 -1</_>
        <_>8 2 5 6 2</_>
        <_>13 8 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 8 2 -1</_>
        <_>4 13 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 3 -1</_>
        <_>0 5 4 1 2</_>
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
        <_>14 20 5 2 -1</_>
        <_>14 21 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 9 12 -1</_>
        <_>9 3 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 12 1 -1</_>
        <_>2 3 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 18 2 1 -1</_>
        <_>1 18 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 16 1 6 -1</_>
        <_>7 19 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 4 13 -1</_>
        <_>17 11 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 2 22 -1</_>
        <_>17 1 1 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 12 2 -1</_>
        <_>7 0 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 15 8 8 -1</_>
        <_>15 17 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 5 8 -1</_>
        <_>6 16 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 20 9 -1</_>
        <_>7 9 10 9 2</_>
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
        <_>11 4 6 9 -1</_>
        <_>13 6 2 9 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 8 4 2 -1</_>
        <_>1 9 4 1 2</_>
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
        <_>10 10 8 4 -1</_>
        <_>12 10 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 4 3 -1</_>
        <_>16 10 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 11 12 9 -1</_>
        <_>4 14 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 2 18 -1</_>
        <_>11 15 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 1 3 -1</_>
        <_>0 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 4 12 -1</_>
        <_>21 10 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 3 -1</_>
        <_>0 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 4 12 -1</_>
        <_>21 10 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 2 1 -1</_>
        <_>4 23 1 1 2</_>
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
        <_>6 5 12 16 -1</_>
        <_>9 5 6 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 4 2 -1</_>
        <_>8 12 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 6 3 15 -1</_>
        <_>0 11 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 4 -1</_>
        <_>21 2 1 2 2</_>
        <_>22 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 6 22 -1</_>
        <_>18 12 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 6 -1</_>
        <_>1 8 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 23 18 1 -1</_>
        <_>12 23 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 7 2 -1</_>
        <_>4 15 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 18 8 2 -1</_>
        <_>20 18 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 19 12 5 -1</_>
        <_>12 19 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 15 8 -1</_>
        <_>3 10 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 3 4 -1</_>
        <_>9 2 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 2 -1</_>
        <_>22 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 20 14 -1</_>
        <_>7 4 10 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 2 7 -1</_>
        <_>21 12 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 13 20 -1</_>
        <_>7 9 13 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 19 1 2 -1</_>
        <_>23 20 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 8 3 -1</_>
        <_>9 21 4 3 2</_>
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
        <_>9 10 5 2 -1</_>
        <_>9 11 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 21 9 -1</_>
        <_>10 17 7 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 12 14 -1</_>
        <_>5 0 6 7 2</_>
        <_>11 7 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 23 6 1 -1</_>
        <_>16 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 21 3 -1</_>
        <_>10 2 7 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 9 15 -1</_>
        <_>11 9 3 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 8 3 -1</_>
        <_>13 8 4 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 0 12 8 -1</_>
        <_>12 0 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 20 6 4 -1</_>
        <_>16 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 3 10 -1</_>
        <_>10 14 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 17 16 3 -1</_>
        <_>3 18 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 4 22 -1</_>
        <_>15 1 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 1 8 -1</_>
        <_>17 7 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 12 5 -1</_>
        <_>13 6 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 3 2 -1</_>
        <_>20 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 16 12 -1</_>
        <_>6 13 16 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 6 5 -1</_>
        <_>12 13 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 2 9 -1</_>
        <_>22 10 1 9 2</_>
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
        <_>5 8 8 8 -1</_>
        <_>5 12 8 4 2</_>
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
        <_>7 1 2 2 -1</_>
        <_>8 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 4 9 -1</_>
        <_>22 11 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 12 2 -1</_>
        <_>4 20 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 6 10 -1</_>
        <_>8 13 3 5 2</_>
        <_>11 18 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 12 9 -1</_>
        <_>15 1 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 11 16 -1</_>
        <_>6 11 11 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 11 8 -1</_>
        <_>8 18 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 4 6 -1</_>
        <_>15 11 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 14 12 8 -1</_>
        <_>8 14 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 6 3 -1</_>
        <_>7 13 2 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 9 16 14 -1</_>
        <_>5 9 8 7 2</_>
        <_>13 16 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 6 10 -1</_>
        <_>11 2 3 5 2</_>
        <_>14 7 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 20 2 -1</_>
        <_>6 22 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 20 10 -1</_>
        <_>2 12 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 19 8 -1</_>
        <_>1 11 19 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 24 12 -1</_>
        <_>8 5 8 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 3 1 -1</_>
        <_>18 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 2 2 -1</_>
        <_>13 7 1 1 2</_>
        <_>14 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 8 4 -1</_>
        <_>11 7 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 1 2 -1</_>
        <_>12 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 11 -1</_>
        <_>2 10 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 4 15 -1</_>
        <_>3 2 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 22 2 2 -1</_>
        <_>20 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 4 22 -1</_>
        <_>1 0 2 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 1 14 -1</_>
        <_>22 9 1 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 2 3 8 -1</_>
        <_>14 3 1 8 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 12 2 5 -1</_>
        <_>23 12 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 17 2 5 -1</_>
        <_>23 17 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 3 2 21 -1</_>
        <_>21 10 2 7 2</_>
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
        <_>9 18 11 3 -1</_>
        <_>9 19 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 5 24 -1</_>
        <_>12 8 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>6 0 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 2 2 -1</_>
        <_>16 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 19 4 -1</_>
        <_>3 12 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 1 2 -1</_>
        <_>6 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 6 1 -1</_>
        <_>11 11 3 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 13 12 6 -1</_>
        <_>13 15 4 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 12 8 12 -1</_>
        <_>19 12 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 16 15 -1</_>
        <_>6 10 16 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 1 20 -1</_>
        <_>0 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 3 3 -1</_>
        <_>6 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 1 3 -1</_>
        <_>8 17 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 8 5 -1</_>
        <_>5 4 4 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 10 6 2 -1</_>
        <_>0 11 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 2 2 -1</_>
        <_>1 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 9 -1</_>
        <_>9 5 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 2 -1</_>
        <_>12 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 19 6 4 -1</_>
        <_>11 19 3 2 2</_>
        <_>14 21 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 4 7 -1</_>
        <_>17 11 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 17 2 4 -1</_>
        <_>8 18 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 5 4 -1</_>
        <_>14 21 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 6 2 -1</_>
        <_>7 5 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 4 20 -1</_>
        <_>4 4 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 4 3 -1</_>
        <_>3 4 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 18 -1</_>
        <_>14 12 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 4 2 -1</_>
        <_>12 6 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 19 8 3 -1</_>
        <_>6 20 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 18 21 3 -1</_>
        <_>9 18 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 18 11 -1</_>
        <_>10 8 6 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 20 7 -1</_>
        <_>8 9 10 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 2 4 -1</_>
        <_>20 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 12 5 -1</_>
        <_>14 9 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 10 8 -1</_>
        <_>0 18 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 13 8 8 -1</_>
        <_>10 13 4 8 2</_>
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
        <_>0 0 6 8 -1</_>
        <_>3 0 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 6 13 -1</_>
        <_>13 11 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 3 9 -1</_>
        <_>21 10 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 4 21 -1</_>
        <_>12 1 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 20 1 4 -1</_>
        <_>15 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 23 3 1 -1</_>
        <_>13 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 7 4 -1</_>
        <_>2 7 7 2 2</_>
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
        <_>10 0 2 2 -1</_>
        <_>10 0 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 1 2 18 -1</_>
        <_>10 7 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 6 15 -1</_>
        <_>9 10 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 12 12 8 -1</_>
        <_>5 16 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 2 10 -1</_>
        <_>11 17 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 3 2 -1</_>
        <_>21 6 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 12 1 -1</_>
        <_>4 10 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 10 6 3 -1</_>
        <_>5 11 2 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 11 -1</_>
        <_>22 2 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 12 13 -1</_>
        <_>7 7 6 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 7 16 -1</_>
        <_>7 12 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 14 7 -1</_>
        <_>8 4 7 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 8 8 -1</_>
        <_>8 3 4 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 0 1 4 -1</_>
        <_>13 2 1 2 2</_>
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
        <_>2 15 18 9 -1</_>
        <_>2 18 18 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 20 8 -1</_>
        <_>0 17 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 11 6 -1</_>
        <_>12 21 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 12 18 -1</_>
        <_>12 10 4 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 1 3 -1</_>
        <_>10 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 13 3 -1</_>
        <_>7 22 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 2 4 -1</_>
        <_>2 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 12 3 -1</_>
        <_>4 21 6 3 2</_>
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
        <_>7 10 1 2 -1</_>
        <_>7 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 12 6 6 -1</_>
        <_>9 12 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 17 4 6 -1</_>
        <_>22 17 2 6 2</_>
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
        <_>10 11 6 6 -1</_>
        <_>12 13 2 6 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 12 2 4 -1</_>
        <_>12 14 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 17 4 -1</_>
        <_>3 14 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 9 2 -1</_>
        <_>12 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 22 5 2 -1</_>
        <_>9 23 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 18 12 -1</_>
        <_>6 13 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 19 8 5 -1</_>
        <_>14 19 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 11 7 12 -1</_>
        <_>17 15 7 4 2</_>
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
        <_>1 7 11 10 -1</_>
        <_>1 12 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 12 2 10 -1</_>
        <_>23 12 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 3 2 -1</_>
        <_>7 12 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 3 15 -1</_>
        <_>21 14 1 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 21 8 3 -1</_>
        <_>18 21 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 4 12 -1</_>
        <_>16 1 2 12 2</_>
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
        <_>0 6 2 18 -1</_>
        <_>1 6 1 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 4 12 -1</_>
        <_>3 16 4 4 2</_>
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
        <_>0 3 18 2 -1</_>
        <_>9 3 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 15 15 -1</_>
        <_>9 5 15 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 2 12 -1</_>
        <_>2 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 20 6 2 -1</_>
        <_>4 21 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 4 1 -1</_>
        <_>22 5 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 15 7 -1</_>
        <_>5 3 5 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 8 8 -1</_>
        <_>5 2 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 21 3 3 -1</_>
        <_>17 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 10 8 -1</_>
        <_>5 16 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 17 -1</_>
        <_>1 4 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 4 6 -1</_>
        <_>1 8 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 5 16 -1</_>
        <_>0 8 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 20 12 -1</_>
        <_>2 10 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 23 6 -1</_>
        <_>1 12 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 6 2 -1</_>
        <_>14 14 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 12 4 8 -1</_>
        <_>11 12 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 3 16 -1</_>
        <_>21 5 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 7 10 -1</_>
        <_>15 13 7 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 1 4 -1</_>
        <_>20 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 8 2 -1</_>
        <_>16 6 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 6 8 16 -1</_>
        <_>9 14 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 13 4 -1</_>
        <_>7 7 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 17 4 -1</_>
        <_>4 7 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 4 18 -1</_>
        <_>5 5 2 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 6 9 -1</_>
        <_>9 6 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 3 6 -1</_>
        <_>8 9 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 1 6 -1</_>
        <_>7 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 3 5 -1</_>
        <_>2 10 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 12 9 -1</_>
        <_>3 16 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 17 3 4 -1</_>
        <_>9 19 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 14 4 -1</_>
        <_>9 19 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 6 12 -1</_>
        <_>14 10 3 6 2</_>
        <_>17 16 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 16 6 -1</_>
        <_>8 17 8 6 2</_>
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
        <_>19 9 3 3 -1</_>
        <_>20 9 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 12 12 -1</_>
        <_>9 7 6 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 5 2 -1</_>
        <_>5 7 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 2 2 -1</_>
        <_>1 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 8 17 -1</_>
        <_>4 0 4 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 2 2 -1</_>
        <_>10 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 6 4 -1</_>
        <_>8 8 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 6 14 -1</_>
        <_>8 10 3 7 2</_>
        <_>11 17 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 4 11 -1</_>
        <_>19 2 2 11 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 5 10 2 -1</_>
        <_>7 6 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 17 4 -1</_>
        <_>1 11 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 8 2 -1</_>
        <_>4 13 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 11 9 -1</_>
        <_>6 13 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 16 4 -1</_>
        <_>4 15 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 16 3 -1</_>
        <_>2 15 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 7 2 -1</_>
        <_>9 13 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 8 10 -1</_>
        <_>9 17 8 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 5 6 -1</_>
        <_>12 17 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 24 2 -1</_>
        <_>6 18 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 1 12 -1</_>
        <_>23 8 1 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>23 9 1 14 -1</_>
        <_>23 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 18 2 2 -1</_>
        <_>17 18 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 4 12 -1</_>
        <_>17 11 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 3 2 -1</_>
        <_>1 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 15 15 -1</_>
        <_>9 2 5 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 6 10 -1</_>
        <_>12 7 6 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 12 17 2 -1</_>
        <_>1 13 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 20 6 -1</_>
        <_>7 11 10 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 21 3 -1</_>
        <_>9 19 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 5 3 -1</_>
        <_>0 22 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 9 8 -1</_>
        <_>0 13 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>0 1 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 3 3 -1</_>
        <_>2 1 1 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 15 16 -1</_>
        <_>4 10 15 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 12 3 -1</_>
        <_>16 10 4 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 8 4 -1</_>
        <_>6 11 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 12 14 -1</_>
        <_>4 10 6 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 20 5 -1</_>
        <_>14 16 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 6 3 -1</_>
        <_>12 1 2 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 2 -1</_>
        <_>16 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 18 3 -1</_>
        <_>11 1 6 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 4 -1</_>
        <_>1 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 1 12 -1</_>
        <_>2 11 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 9 2 7 -1</_>
        <_>23 9 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 4 20 -1</_>
        <_>21 3 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 1 -1</_>
        <_>7 9 4 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 8 4 10 -1</_>
        <_>19 8 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 24 7 -1</_>
        <_>12 13 12 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 3 2 -1</_>
        <_>18 6 1 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 10 15 14 -1</_>
        <_>8 10 5 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 3 9 -1</_>
        <_>21 11 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 2 2 -1</_>
        <_>2 0 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 4 4 -1</_>
        <_>15 14 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 1 6 20 -1</_>
        <_>9 6 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 7 3 -1</_>
        <_>9 10 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 18 6 -1</_>
        <_>4 14 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 12 16 -1</_>
        <_>4 1 4 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 4 2 -1</_>
        <_>9 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 16 2 -1</_>
        <_>3 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 6 8 -1</_>
        <_>4 12 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 12 4 -1</_>
        <_>10 8 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 13 8 -1</_>
        <_>0 6 13 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 2 1 -1</_>
        <_>19 10 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>19 10 3 2 -1</_>
        <_>19 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 4 7 -1</_>
        <_>12 11 2 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 13 1 2 -1</_>
        <_>2 14 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 12 18 -1</_>
        <_>3 1 6 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 13 -1</_>
        <_>21 7 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 24 16 -1</_>
        <_>6 7 12 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 4 3 -1</_>
        <_>12 12 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 1 3 -1</_>
        <_>12 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 3 2 -1</_>
        <_>13 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 17 4 6 -1</_>
        <_>12 17 2 3 2</_>
        <_>14 20 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 4 7 -1</_>
        <_>10 13 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 21 14 3 -1</_>
        <_>8 22 14 1 2</_>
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
        <_>8 19 4 4 -1</_>
        <_>8 19 2 2 2</_>
        <_>10 21 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 23 2 1 -1</_>
        <_>22 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 4 -1</_>
        <_>23 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 14 4 -1</_>
        <_>1 14 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 16 4 4 -1</_>
        <_>6 17 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 23 2 1 -1</_>
        <_>2 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 19 6 4 -1</_>
        <_>21 19 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 19 2 -1</_>
        <_>1 1 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 6 -1</_>
        <_>23 3 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>0 1 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 19 12 -1</_>
        <_>2 9 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 21 4 -1</_>
        <_>3 3 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 9 2 -1</_>
        <_>7 12 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 19 1 4 -1</_>
        <_>18 19 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 15 5 8 -1</_>
        <_>4 17 5 4 2</_>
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
        <_>19 23 3 1 -1</_>
        <_>20 23 1 1 2</_>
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
        <_>2 4 1 6 -1</_>
        <_>2 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 18 6 1 -1</_>
        <_>10 18 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 1 10 -1</_>
        <_>13 15 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 2 4 -1</_>
        <_>11 15 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 2 1 18 -1</_>
        <_>17 8 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 8 4 -1</_>
        <_>11 2 8 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 3 3 8 -1</_>
        <_>11 5 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 14 8 -1</_>
        <_>7 11 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 24 9 -1</_>
        <_>12 15 12 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 12 4 -1</_>
        <_>6 3 12 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 10 3 2 -1</_>
        <_>18 11 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 16 6 -1</_>
        <_>4 3 16 3 2</_>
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
        <_>0 0 2 21 -1</_>
        <_>1 0 1 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 8 4 -1</_>
        <_>6 20 4 2 2</_>
        <_>10 22 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 9 2 -1</_>
        <_>15 3 3 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 3 1 20 -1</_>
        <_>22 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 11 6 -1</_>
        <_>7 5 11 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>14 3 2 4 -1</_>
        <_>14 3 1 2 2</_>
        <_>15 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 6 10 -1</_>
        <_>18 2 6 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 12 1 12 -1</_>
        <_>0 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 1 3 -1</_>
        <_>8 17 1 1 2</_>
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
        <_>0 1 2 10 -1</_>
        <_>1 1 1 10 2</_>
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
        <_>18 9 4 8 -1</_>
        <_>18 13 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 3 3 -1</_>
        <_>10 12 1 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 13 4 2 -1</_>
        <_>7 13 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 2 4 -1</_>
        <_>18 0 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 2 -1</_>
        <_>2 0 10 1 2</_>
        <_>12 1 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 2 2 -1</_>
        <_>6 2 1 1 2</_>
        <_>7 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 4 13 -1</_>
        <_>3 8 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 12 -1</_>
        <_>3 10 2 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 13 5 2 -1</_>
        <_>19 14 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 22 8 -1</_>
        <_>0 9 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 4 16 -1</_>
        <_>11 10 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 17 2 -1</_>
        <_>3 13 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 4 6 -1</_>
        <_>10 11 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 6 1 -1</_>
        <_>12 15 2 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 14 3 4 -1</_>
        <_>13 14 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 7 3 -1</_>
        <_>5 11 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 19 8 -1</_>
        <_>1 13 19 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 4 4 -1</_>
        <_>11 15 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 2 12 14 -1</_>
        <_>6 2 6 7 2</_>
        <_>12 9 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 20 -1</_>
        <_>10 1 1 10 2</_>
        <_>11 11 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 18 6 -1</_>
        <_>7 16 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 9 2 -1</_>
        <_>10 21 3 2 2</_>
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
        <_>21 1 3 1 -1</_>
        <_>22 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 9 12 -1</_>
        <_>7 4 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 11 22 -1</_>
        <_>7 13 11 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 9 3 -1</_>
        <_>14 2 3 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 15 9 8 -1</_>
        <_>14 17 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 18 10 -1</_>
        <_>4 0 9 5 2</_>
        <_>13 5 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 19 1 4 -1</_>
        <_>8 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 20 4 -1</_>
        <_>4 20 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 7 4 -1</_>
        <_>11 19 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 21 12 3 -1</_>
        <_>15 21 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 2 2 -1</_>
        <_>22 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 2 2 -1</_>
        <_>19 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 14 4 -1</_>
        <_>10 13 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 8 4 -1</_>
        <_>8 4 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 3 11 -1</_>
        <_>12 13 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 23 3 1 -1</_>
        <_>8 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 24 12 -1</_>
        <_>0 14 24 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 15 4 -1</_>
        <_>3 15 15 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 2 3 -1</_>
        <_>10 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 3 6 -1</_>
        <_>14 4 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 4 18 -1</_>
        <_>12 7 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 16 4 -1</_>
        <_>7 19 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 15 3 -1</_>
        <_>11 3 5 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 1 -1</_>
        <_>8 4 8 1 2</_>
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
        <_>6 21 18 3 -1</_>
        <_>12 22 6 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 8 8 -1</_>
        <_>13 12 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 2 2 -1</_>
        <_>15 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 1 4 -1</_>
        <_>3 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 11 2 -1</_>
        <_>3 11 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 1 2 -1</_>
        <_>13 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 8 2 -1</_>
        <_>7 10 4 1 2</_>
        <_>11 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 17 9 2 -1</_>
        <_>12 17 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 3 24 -1</_>
        <_>3 12 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 7 2 1 -1</_>
        <_>22 7 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 16 1 4 -1</_>
        <_>22 17 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 19 9 3 -1</_>
        <_>6 20 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 1 24 -1</_>
        <_>12 8 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 2 8 -1</_>
        <_>13 6 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 5 6 -1</_>
        <_>3 3 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 7 4 -1</_>
        <_>6 1 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 1 15 21 -1</_>
        <_>5 8 5 7 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 12 -1</_>
        <_>2 6 22 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 8 20 -1</_>
        <_>5 0 4 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 7 2 -1</_>
        <_>12 12 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 8 5 -1</_>
        <_>12 10 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 4 6 -1</_>
        <_>19 12 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 3 2 19 -1</_>
        <_>2 3 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 2 11 -1</_>
        <_>2 11 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 14 18 -1</_>
        <_>5 10 14 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 20 4 -1</_>
        <_>2 10 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 4 17 -1</_>
        <_>5 2 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 2 4 -1</_>
        <_>4 7 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 5 4 17 -1</_>
        <_>2 5 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 6 4 -1</_>
        <_>13 8 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 13 22 8 -1</_>
        <_>1 17 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 14 6 -1</_>
        <_>9 4 14 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 8 12 16 -1</_>
        <_>3 8 6 8 2</_>
        <_>9 16 6 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 2 2 -1</_>
        <_>19 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 8 2 -1</_>
        <_>7 1 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 2 2 10 -1</_>
        <_>20 2 1 10 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 10 12 10 -1</_>
        <_>5 10 6 5 2</_>
        <_>11 15 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 2 1 -1</_>
        <_>4 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 18 4 -1</_>
        <_>2 2 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 10 11 -1</_>
        <_>6 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 6 12 -1</_>
        <_>5 6 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 2 3 -1</_>
        <_>11 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 15 6 -1</_>
        <_>5 18 15 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 20 20 -1</_>
        <_>3 9 20 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 14 8 -1</_>
        <_>8 9 7 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 22 3 -1</_>
        <_>0 1 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 16 12 4 -1</_>
        <_>10 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 4 6 -1</_>
        <_>11 14 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 15 3 -1</_>
        <_>5 22 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 13 9 3 -1</_>
        <_>8 13 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 6 6 -1</_>
        <_>12 14 2 2 9</_>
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
        <_>13 10 8 9 -1</_>
        <_>15 10 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 6 11 -1</_>
        <_>21 13 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 23 8 1 -1</_>
        <_>19 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 6 3 -1</_>
        <_>11 16 2 3 2</_>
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
        <_>0 3 4 3 -1</_>
        <_>0 4 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 6 7 -1</_>
        <_>20 13 2 7 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 23 6 1 -1</_>
        <_>20 23 2 1 2</_>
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
        <_>8 3 12 9 -1</_>
        <_>12 3 4 9 2</_>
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
        <_>17 16 4 4 -1</_>
        <_>18 17 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 12 19 12 -1</_>
        <_>2 15 19 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 13 1 8 -1</_>
        <_>12 17 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 6 5 -1</_>
        <_>3 19 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 2 6 -1</_>
        <_>10 16 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 4 4 -1</_>
        <_>16 10 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 16 14 -1</_>
        <_>11 0 8 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 4 1 -1</_>
        <_>20 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 5 8 -1</_>
        <_>3 18 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 12 9 -1</_>
        <_>6 18 4 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 6 8 -1</_>
        <_>8 9 6 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 1 20 2 -1</_>
        <_>1 1 10 1 2</_>
        <_>11 2 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 1 2 -1</_>
        <_>2 3 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 0 4 3 -1</_>
        <_>9 0 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 1 4 1 -1</_>
        <_>4 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 6 8 -1</_>
        <_>13 4 6 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 3 4 19 -1</_>
        <_>21 3 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 8 6 -1</_>
        <_>7 1 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 18 6 1 -1</_>
        <_>10 18 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 2 2 -1</_>
        <_>12 11 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>19 9 4 10 -1</_>
        <_>19 9 4 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 10 2 6 -1</_>
        <_>1 10 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 9 -1</_>
        <_>23 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 21 16 -1</_>
        <_>8 7 7 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 8 6 -1</_>
        <_>15 8 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 2 2 -1</_>
        <_>5 7 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 6 1 4 -1</_>
        <_>6 8 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 1 21 -1</_>
        <_>8 7 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 15 12 -1</_>
        <_>3 4 15 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 2 3 -1</_>
        <_>17 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 12 15 -1</_>
        <_>13 0 6 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 5 6 6 -1</_>
        <_>7 5 6 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 11 1 2 -1</_>
        <_>6 12 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 22 3 2 -1</_>
        <_>6 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 17 9 2 -1</_>
        <_>13 17 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 12 4 -1</_>
        <_>8 6 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 14 11 -1</_>
        <_>17 10 7 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 2 2 -1</_>
        <_>21 9 2 1 2</_>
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
        <_>17 0 6 13 -1</_>
        <_>19 2 2 13 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 14 1 8 -1</_>
        <_>8 14 1 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 11 3 12 -1</_>
        <_>4 15 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 4 12 -1</_>
        <_>3 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 2 12 -1</_>
        <_>8 15 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 2 3 -1</_>
        <_>12 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 15 3 -1</_>
        <_>4 11 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 5 6 -1</_>
        <_>8 12 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 0 1 12 -1</_>
        <_>19 0 1 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 1 22 10 -1</_>
        <_>0 6 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 4 20 -1</_>
        <_>9 9 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 10 9 -1</_>
        <_>19 10 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 10 3 -1</_>
        <_>13 1 10 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 8 3 9 -1</_>
        <_>17 11 3 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 0 4 24 -1</_>
        <_>17 12 4 12 2</_>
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
        <_>0 3 24 2 -1</_>
        <_>8 3 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 4 6 -1</_>
        <_>5 4 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 18 4 -1</_>
        <_>1 0 9 2 2</_>
        <_>10 2 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 18 4 -1</_>
        <_>5 6 18 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 2 12 -1</_>
        <_>15 6 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 1 4 16 -1</_>
        <_>7 1 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 9 4 -1</_>
        <_>6 10 9 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 6 4 8 -1</_>
        <_>19 6 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 14 -1</_>
        <_>1 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 3 3 -1</_>
        <_>21 10 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 16 15 -1</_>
        <_>8 5 8 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 16 14 -1</_>
        <_>8 3 8 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 4 6 -1</_>
        <_>11 12 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 13 6 6 -1</_>
        <_>10 15 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 6 8 -1</_>
        <_>9 3 3 4 2</_>
        <_>12 7 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 16 11 -1</_>
        <_>11 11 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 4 2 -1</_>
        <_>10 8 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 8 1 2 -1</_>
        <_>9 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 7 4 -1</_>
        <_>8 8 7 2 2</_>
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
        <_>4 13 12 2 -1</_>
        <_>4 14 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 2 16 -1</_>
        <_>16 4 2 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 1 3 6 -1</_>
        <_>15 4 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 2 8 -1</_>
        <_>18 4 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 9 2 2 -1</_>
        <_>12 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 10 11 -1</_>
        <_>18 13 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 20 9 -1</_>
        <_>5 14 10 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 22 15 -1</_>
        <_>2 12 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 20 15 1 -1</_>
        <_>10 20 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 9 7 -1</_>
        <_>9 12 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 15 4 4 -1</_>
        <_>13 15 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 10 4 11 -1</_>
        <_>2 10 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 2 2 -1</_>
        <_>3 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 2 2 -1</_>
        <_>0 17 1 1 2</_>
        <_>1 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 2 4 -1</_>
        <_>13 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 17 4 -1</_>
        <_>3 1 17 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 4 -1</_>
        <_>4 1 20 2 2</_>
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
        <_>12 14 9 9 -1</_>
        <_>15 17 3 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 22 16 -1</_>
        <_>1 9 22 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 13 4 -1</_>
        <_>8 4 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 5 2 -1</_>
        <_>14 9 5 1 2</_>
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
        <_>6 0 18 10 -1</_>
        <_>6 0 9 5 2</_>
        <_>15 5 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 1 2 -1</_>
        <_>15 7 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>19 11 3 2 -1</_>
        <_>19 12 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 2 18 -1</_>
        <_>21 5 1 9 2</_>
        <_>22 14 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 9 2 14 -1</_>
        <_>21 9 1 7 2</_>
        <_>22 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 8 11 -1</_>
        <_>17 6 4 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 8 -1</_>
        <_>21 6 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 8 16 8 -1</_>
        <_>4 10 16 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 14 15 -1</_>
        <_>1 11 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 4 5 -1</_>
        <_>14 6 2 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 18 17 3 -1</_>
        <_>7 19 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 3 18 -1</_>
        <_>13 13 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 12 3 4 -1</_>
        <_>17 12 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 2 4 21 -1</_>
        <_>20 9 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 24 7 -1</_>
        <_>8 14 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 13 10 -1</_>
        <_>6 19 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 3 3 -1</_>
        <_>22 11 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 17 2 4 -1</_>
        <_>10 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 4 8 -1</_>
        <_>1 11 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 17 3 3 -1</_>
        <_>6 18 1 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 15 1 -1</_>
        <_>14 7 5 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 5 7 4 -1</_>
        <_>11 7 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 2 2 -1</_>
        <_>10 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 13 6 -1</_>
        <_>6 3 13 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 10 20 6 -1</_>
        <_>7 10 10 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 3 18 -1</_>
        <_>20 15 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 3 2 -1</_>
        <_>13 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 6 -1</_>
        <_>23 7 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 6 18 -1</_>
        <_>11 9 2 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 4 16 -1</_>
        <_>9 8 2 8 2</_>
        <_>11 16 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 8 2 -1</_>
        <_>8 12 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 23 12 1 -1</_>
        <_>14 23 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 3 1 -1</_>
        <_>10 19 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 22 4 2 -1</_>
        <_>19 22 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 8 5 -1</_>
        <_>13 9 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 8 1 -1</_>
        <_>4 23 4 1 2</_>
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
        <_>12 0 3 4 -1</_>
        <_>12 2 3 2 2</_>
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
        <_>9 5 1 12 -1</_>
        <_>9 11 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 6 3 -1</_>
        <_>14 14 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 9 9 -1</_>
        <_>10 5 3 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 8 12 -1</_>
        <_>5 17 8 6 2</_>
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
        <_>3 7 18 13 -1</_>
        <_>9 7 6 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 3 5 -1</_>
        <_>7 9 1 5 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 7 4 5 -1</_>
        <_>21 7 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 1 18 -1</_>
        <_>14 12 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 12 2 -1</_>
        <_>7 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 3 2 -1</_>
        <_>11 14 1 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 12 3 6 -1</_>
        <_>10 12 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 2 3 -1</_>
        <_>1 20 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 9 4 -1</_>
        <_>7 14 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 8 20 -1</_>
        <_>10 1 4 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 16 7 -1</_>
        <_>9 8 8 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 3 19 -1</_>
        <_>13 0 1 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 3 3 -1</_>
        <_>13 8 1 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 18 8 -1</_>
        <_>0 20 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 7 3 -1</_>
        <_>12 11 7 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 7 14 9 -1</_>
        <_>5 10 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 13 6 -1</_>
        <_>10 10 13 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 6 4 -1</_>
        <_>10 13 3 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 13 17 3 -1</_>
        <_>2 14 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 9 1 -1</_>
        <_>17 5 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 18 10 -1</_>
        <_>0 0 9 5 2</_>
        <_>9 5 9 5 2</_>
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
        <_>3 9 9 2 -1</_>
        <_>6 12 3 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 8 4 16 -1</_>
        <_>20 16 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 12 1 -1</_>
        <_>2 10 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 0 21 2 -1</_>
        <_>2 1 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 1 4 1 -1</_>
        <_>21 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 9 8 -1</_>
        <_>5 14 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 20 10 3 -1</_>
        <_>10 21 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 10 10 -1</_>
        <_>17 3 5 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 9 16 -1</_>
        <_>1 16 9 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 3 3 -1</_>
        <_>1 11 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 2 1 -1</_>
        <_>9 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 3 8 -1</_>
        <_>7 8 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 21 1 -1</_>
        <_>10 19 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 19 1 4 -1</_>
        <_>23 21 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 2 3 -1</_>
        <_>10 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 3 5 -1</_>
        <_>14 11 1 5 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 1 6 21 -1</_>
        <_>13 8 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 1 -1</_>
        <_>9 0 10 1 2</_>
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
        <_>5 8 6 8 -1</_>
        <_>5 12 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 10 2 -1</_>
        <_>3 12 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 2 13 -1</_>
        <_>22 5 1 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 2 10 -1</_>
        <_>18 9 2 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 19 9 2 -1</_>
        <_>9 19 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 7 4 -1</_>
        <_>14 12 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 10 20 4 -1</_>
        <_>2 11 20 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 16 5 -1</_>
        <_>11 6 8 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 2 9 21 -1</_>
        <_>8 9 3 7 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 14 2 -1</_>
        <_>6 11 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 13 12 6 -1</_>
        <_>5 13 6 3 2</_>
        <_>11 16 6 3 2</_>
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
        <_>13 15 3 4 -1</_>
        <_>13 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 12 8 -1</_>
        <_>3 15 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 2 12 -1</_>
        <_>8 13 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 4 20 -1</_>
        <_>1 1 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 6 8 -1</_>
        <_>15 3 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 1 9 -1</_>
        <_>20 13 1 3 2</_>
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
        <_>13 15 6 9 -1</_>
        <_>15 18 2 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 2 3 -1</_>
        <_>20 4 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 1 16 15 -1</_>
        <_>13 1 8 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 6 5 -1</_>
        <_>3 13 3 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 21 2 3 -1</_>
        <_>19 21 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 2 11 -1</_>
        <_>2 11 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 9 4 14 -1</_>
        <_>21 9 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 4 13 -1</_>
        <_>21 11 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 16 1 8 -1</_>
        <_>23 18 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 3 16 -1</_>
        <_>18 15 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 7 2 -1</_>
        <_>6 12 7 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 9 2 8 -1</_>
        <_>1 13 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 5 2 -1</_>
        <_>5 15 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 6 14 -1</_>
        <_>9 13 6 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 2 2 -1</_>
        <_>0 22 1 1 2</_>
        <_>1 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 4 1 -1</_>
        <_>7 19 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 0 8 12 -1</_>
        <_>15 0 4 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 6 9 -1</_>
        <_>6 3 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 1 4 -1</_>
        <_>5 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 20 8 -1</_>
        <_>2 5 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 18 6 -1</_>
        <_>9 6 6 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 8 8 -1</_>
        <_>15 8 4 4 2</_>
        <_>19 12 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 8 9 -1</_>
        <_>5 14 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 12 5 -1</_>
        <_>6 14 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 9 3 -1</_>
        <_>17 2 3 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 22 10 -1</_>
        <_>13 13 11 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 8 12 -1</_>
        <_>10 17 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 1 12 -1</_>
        <_>14 11 1 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 10 8 14 -1</_>
        <_>10 10 4 7 2</_>
        <_>14 17 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 10 22 -1</_>
        <_>8 0 5 11 2</_>
        <_>13 11 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 3 -1</_>
        <_>13 0 11 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 6 -1</_>
        <_>8 7 8 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 6 2 -1</_>
        <_>9 10 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 10 8 -1</_>
        <_>12 10 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 14 4 -1</_>
        <_>10 14 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 7 4 -1</_>
        <_>15 1 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 10 8 7 -1</_>
        <_>5 10 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 2 4 -1</_>
        <_>4 17 1 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 14 15 10 -1</_>
        <_>3 19 15 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 5 6 -1</_>
        <_>9 13 5 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 13 1 6 -1</_>
        <_>11 15 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 23 18 1 -1</_>
        <_>14 23 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 17 3 6 -1</_>
        <_>5 20 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 4 4 -1</_>
        <_>13 9 2 2 2</_>
        <_>15 11 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 18 -1</_>
        <_>8 8 8 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 1 4 -1</_>
        <_>23 5 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 18 4 -1</_>
        <_>9 19 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 18 3 -1</_>
        <_>3 16 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 12 4 -1</_>
        <_>0 0 6 2 2</_>
        <_>6 2 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 3 -1</_>
        <_>0 1 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 6 3 -1</_>
        <_>2 3 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 4 2 -1</_>
        <_>12 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 6 2 -1</_>
        <_>5 8 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 2 1 -1</_>
        <_>10 9 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 4 6 11 -1</_>
        <_>5 4 3 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 8 3 -1</_>
        <_>9 22 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 13 3 9 -1</_>
        <_>13 13 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 3 3 -1</_>
        <_>16 13 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 4 16 -1</_>
        <_>20 4 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 3 3 -1</_>
        <_>2 3 3 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 0 18 17 -1</_>
        <_>10 0 9 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 1 15 -1</_>
        <_>16 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 4 -1</_>
        <_>23 10 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 24 5 -1</_>
        <_>6 9 12 5 2</_>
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
        <_>9 1 4 2 -1</_>
        <_>9 2 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 3 -1</_>
        <_>23 1 1 1 2</_>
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
        <_>5 5 9 15 -1</_>
        <_>8 10 3 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 4 16 -1</_>
        <_>15 8 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 6 4 -1</_>
        <_>12 13 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 24 8 -1</_>
        <_>6 15 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 2 4 -1</_>
        <_>11 12 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 4 8 -1</_>
        <_>19 1 2 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 14 3 3 -1</_>
        <_>11 14 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 11 5 3 -1</_>
        <_>12 12 5 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 22 12 2 -1</_>
        <_>15 22 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 9 15 -1</_>
        <_>10 5 3 5 9</_>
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
        <_>22 1 1 4 -1</_>
        <_>22 2 1 2 2</_>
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
        <_>14 10 6 3 -1</_>
        <_>13 11 6 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 12 2 12 -1</_>
        <_>22 12 1 6 2</_>
        <_>23 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 4 14 -1</_>
        <_>22 8 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 23 9 -1</_>
        <_>1 7 23 3 2</_>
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
        <_>2 4 17 20 -1</_>
        <_>2 9 17 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 7 6 -1</_>
        <_>12 10 7 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 18 7 6 -1</_>
        <_>9 21 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 6 -1</_>
        <_>9 2 6 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 1 18 4 -1</_>
        <_>14 1 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 5 1 6 -1</_>
        <_>18 8 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 21 12 -1</_>
        <_>1 4 21 4 2</_>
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
        <_>1 0 20 24 -1</_>
        <_>1 12 20 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 12 5 -1</_>
        <_>3 19 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 3 2 -1</_>
        <_>12 16 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 6 2 -1</_>
        <_>3 22 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 6 3 -1</_>
        <_>6 12 3 3 2</_>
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
        <_>9 8 2 6 -1</_>
        <_>7 10 2 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 7 23 8 -1</_>
        <_>1 9 23 4 2</_>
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
        <_>8 0 10 18 -1</_>
        <_>8 0 5 9 2</_>
        <_>13 9 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 15 1 9 -1</_>
        <_>23 18 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 18 4 3 -1</_>
        <_>10 19 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 4 3 -1</_>
        <_>13 12 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 15 12 4 -1</_>
        <_>1 16 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 8 4 -1</_>
        <_>10 14 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 14 12 -1</_>
        <_>10 14 14 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 3 4 8 -1</_>
        <_>6 3 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 13 4 -1</_>
        <_>6 19 13 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 22 2 -1</_>
        <_>11 2 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 8 14 -1</_>
        <_>14 7 4 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 23 24 1 -1</_>
        <_>8 23 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 8 17 -1</_>
        <_>10 1 4 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 6 15 -1</_>
        <_>9 4 3 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 3 8 -1</_>
        <_>13 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 16 3 -1</_>
        <_>4 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 3 7 -1</_>
        <_>22 11 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 4 16 -1</_>
        <_>1 3 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 1 3 -1</_>
        <_>1 15 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 18 3 2 -1</_>
        <_>14 18 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 11 8 -1</_>
        <_>12 18 11 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 6 -1</_>
        <_>21 7 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 21 16 -1</_>
        <_>1 12 21 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 3 8 -1</_>
        <_>21 12 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 14 6 -1</_>
        <_>9 0 7 3 2</_>
        <_>16 3 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 23 10 -1</_>
        <_>0 8 23 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 3 4 -1</_>
        <_>0 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 4 23 -1</_>
        <_>19 0 2 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 2 -1</_>
        <_>22 7 1 1 2</_>
        <_>23 8 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 8 18 -1</_>
        <_>1 4 4 9 2</_>
        <_>5 13 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 9 3 -1</_>
        <_>6 14 3 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>8 0 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 9 12 -1</_>
        <_>13 7 9 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 4 4 -1</_>
        <_>15 1 2 2 2</_>
        <_>17 3 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 13 3 -1</_>
        <_>7 22 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 12 5 -1</_>
        <_>11 18 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 9 2 -1</_>
        <_>6 13 9 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 3 16 15 -1</_>
        <_>8 3 8 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 17 3 -1</_>
        <_>4 16 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 1 3 -1</_>
        <_>9 11 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 2 4 -1</_>
        <_>4 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 4 12 -1</_>
        <_>0 8 2 6 2</_>
        <_>2 14 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 6 5 -1</_>
        <_>7 13 2 5 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 3 4 6 -1</_>
        <_>14 3 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 6 4 -1</_>
        <_>21 1 3 4 2</_>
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
        <_>10 6 7 8 -1</_>
        <_>10 10 7 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 7 4 -1</_>
        <_>11 8 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 24 8 -1</_>
        <_>0 6 24 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 2 2 -1</_>
        <_>17 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 6 4 -1</_>
        <_>12 6 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 8 14 9 -1</_>
        <_>3 11 14 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 12 5 -1</_>
        <_>11 10 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 1 20 -1</_>
        <_>14 6 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 2 8 -1</_>
        <_>15 7 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 6 4 -1</_>
        <_>5 13 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 13 3 9 -1</_>
        <_>9 13 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 14 2 -1</_>
        <_>10 13 7 1 2</_>
        <_>17 14 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 1 8 -1</_>
        <_>5 14 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 16 24 -1</_>
        <_>0 0 8 12 2</_>
        <_>8 12 8 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 20 2 -1</_>
        <_>7 8 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 12 1 -1</_>
        <_>11 7 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 8 9 -1</_>
        <_>15 6 4 9 2</_>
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
        <_>14 0 8 2 -1</_>
        <_>16 2 4 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 0 16 1 -1</_>
        <_>7 0 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 6 8 -1</_>
        <_>2 18 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 12 6 -1</_>
        <_>4 13 6 3 2</_>
        <_>10 16 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 18 10 -1</_>
        <_>0 12 9 5 2</_>
        <_>9 17 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 2 8 -1</_>
        <_>0 18 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 12 2 -1</_>
        <_>12 10 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 9 6 8 -1</_>
        <_>16 9 6 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 14 1 8 -1</_>
        <_>14 16 1 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 12 8 12 -1</_>
        <_>17 12 4 12 2</_>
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
        <_>3 2 1 2 -1</_>
        <_>3 2 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 13 9 7 -1</_>
        <_>14 13 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 9 12 -1</_>
        <_>5 4 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 16 4 -1</_>
        <_>6 11 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 19 2 -1</_>
        <_>5 11 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 1 2 -1</_>
        <_>23 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 4 9 -1</_>
        <_>11 1 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 2 11 -1</_>
        <_>18 7 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 22 2 2 -1</_>
        <_>22 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 22 8 -1</_>
        <_>0 18 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 8 1 -1</_>
        <_>10 17 4 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 10 12 14 -1</_>
        <_>3 10 6 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 6 4 -1</_>
        <_>3 13 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 11 6 6 -1</_>
        <_>12 13 6 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 19 14 3 -1</_>
        <_>1 20 14 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 17 3 -1</_>
        <_>2 22 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 6 4 -1</_>
        <_>21 11 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 4 14 -1</_>
        <_>21 10 2 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 4 15 -1</_>
        <_>13 5 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 1 12 -1</_>
        <_>19 9 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 13 18 -1</_>
        <_>3 11 13 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 4 -1</_>
        <_>9 13 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 20 3 -1</_>
        <_>1 5 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 19 6 -1</_>
        <_>3 2 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 9 6 -1</_>
        <_>7 1 9 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 10 1 4 -1</_>
        <_>10 11 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 18 13 -1</_>
        <_>15 1 9 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 4 4 -1</_>
        <_>9 11 2 2 2</_>
        <_>11 13 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 14 2 -1</_>
        <_>2 5 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 8 6 8 -1</_>
        <_>15 8 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 15 8 -1</_>
        <_>1 4 15 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 6 4 -1</_>
        <_>13 12 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 10 2 -1</_>
        <_>5 0 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 2 2 -1</_>
        <_>0 2 1 1 2</_>
        <_>1 3 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 6 15 -1</_>
        <_>9 9 2 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 4 5 -1</_>
        <_>12 11 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 15 5 -1</_>
        <_>9 17 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 3 4 -1</_>
        <_>16 8 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 12 4 6 -1</_>
        <_>15 12 4 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 12 4 8 -1</_>
        <_>15 16 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 2 2 -1</_>
        <_>5 10 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 6 4 -1</_>
        <_>9 20 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 18 8 -1</_>
        <_>5 20 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 19 1 4 -1</_>
        <_>23 20 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 9 2 -1</_>
        <_>6 16 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 23 2 1 -1</_>
        <_>6 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 8 6 -1</_>
        <_>11 17 4 3 2</_>
        <_>15 20 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 15 20 2 -1</_>
        <_>7 15 10 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 8 1 -1</_>
        <_>10 13 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 7 4 -1</_>
        <_>0 13 7 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 6 2 -1</_>
        <_>0 14 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 3 2 -1</_>
        <_>20 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 1 18 -1</_>
        <_>0 15 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 15 9 -1</_>
        <_>13 12 5 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 4 18 -1</_>
        <_>14 15 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 23 14 1 -1</_>
        <_>8 23 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 15 3 -1</_>
        <_>5 11 15 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 3 6 -1</_>
        <_>10 11 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 8 2 4 -1</_>
        <_>21 10 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 8 16 -1</_>
        <_>12 8 8 8 2</_>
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
        <_>11 1 3 1 -1</_>
        <_>12 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 1 4 -1</_>
        <_>0 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 18 8 -1</_>
        <_>1 0 9 4 2</_>
        <_>10 4 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 2 14 -1</_>
        <_>8 12 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 20 9 1 -1</_>
        <_>7 20 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 3 3 -1</_>
        <_>0 18 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 4 24 -1</_>
        <_>22 0 2 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 11 6 8 -1</_>
        <_>13 11 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 4 5 -1</_>
        <_>2 19 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 18 12 -1</_>
        <_>8 11 6 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 2 2 -1</_>
        <_>13 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 4 18 -1</_>
        <_>20 5 2 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 19 2 5 -1</_>
        <_>23 19 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 9 6 -1</_>
        <_>9 13 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 2 9 -1</_>
        <_>11 18 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 1 18 -1</_>
        <_>23 9 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 16 11 -1</_>
        <_>9 6 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 9 12 -1</_>
        <_>16 14 3 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 4 16 -1</_>
        <_>20 2 2 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 7 6 -1</_>
        <_>8 10 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 13 15 -1</_>
        <_>4 11 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 6 2 3 -1</_>
        <_>5 6 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 4 19 -1</_>
        <_>4 2 2 19 2</_>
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
        <_>7 12 6 7 -1</_>
        <_>9 12 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 23 -1</_>
        <_>1 1 1 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 21 6 -1</_>
        <_>9 14 7 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 6 3 -1</_>
        <_>9 18 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 20 12 -1</_>
        <_>2 8 20 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 15 2 3 -1</_>
        <_>8 16 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 2 12 -1</_>
        <_>22 10 1 6 2</_>
        <_>23 16 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 4 14 -1</_>
        <_>18 9 2 7 2</_>
        <_>20 16 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 4 19 -1</_>
        <_>16 5 2 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 10 6 -1</_>
        <_>6 11 10 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 14 14 -1</_>
        <_>15 1 7 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 12 12 7 -1</_>
        <_>7 12 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 2 2 2 -1</_>
        <_>22 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 9 7 -1</_>
        <_>11 6 3 7 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 0 4 16 -1</_>
        <_>20 4 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 17 12 -1</_>
        <_>2 14 17 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 8 -1</_>
        <_>0 13 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 4 2 -1</_>
        <_>18 11 2 1 2</_>
        <_>20 12 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 6 8 -1</_>
        <_>11 9 3 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 11 12 2 -1</_>
        <_>1 12 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 16 2 -1</_>
        <_>8 12 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 19 4 -1</_>
        <_>1 1 19 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 2 6 -1</_>
        <_>13 3 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 8 15 -1</_>
        <_>17 5 4 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 18 12 6 -1</_>
        <_>10 18 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 2 4 -1</_>
        <_>15 13 2 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 7 9 9 -1</_>
        <_>13 10 9 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 3 6 -1</_>
        <_>3 3 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 1 6 -1</_>
        <_>18 9 1 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 14 6 9 -1</_>
        <_>20 17 2 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 18 2 -1</_>
        <_>5 1 18 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 5 2 -1</_>
        <_>1 9 5 1 2</_>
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
        <_>2 13 6 2 -1</_>
        <_>5 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 3 3 -1</_>
        <_>8 15 1 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 3 4 -1</_>
        <_>5 6 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>23 12 1 12 -1</_>
        <_>23 18 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 3 2 12 -1</_>
        <_>18 3 1 6 2</_>
        <_>19 9 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 9 12 -1</_>
        <_>17 3 3 12 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 1 14 22 -1</_>
        <_>12 1 7 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 13 3 -1</_>
        <_>0 20 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 19 9 -1</_>
        <_>3 17 19 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 1 4 -1</_>
        <_>18 1 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 4 13 -1</_>
        <_>3 11 2 13 2</_>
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
        <_>1 14 6 2 -1</_>
        <_>4 14 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 5 18 -1</_>
        <_>3 13 5 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 5 2 -1</_>
        <_>0 13 5 1 2</_>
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
        <_>6 16 12 3 -1</_>
        <_>9 16 6 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 19 2 2 -1</_>
        <_>0 20 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 1 4 10 -1</_>
        <_>20 1 2 10 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>21 6 2 1 -1</_>
        <_>21 6 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 6 2 6 -1</_>
        <_>22 8 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 13 3 -1</_>
        <_>7 12 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 10 12 -1</_>
        <_>6 5 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 6 -1</_>
        <_>12 3 1 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 3 4 -1</_>
        <_>12 16 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 23 6 1 -1</_>
        <_>12 23 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 2 9 -1</_>
        <_>3 10 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 4 1 -1</_>
        <_>11 3 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 7 2 7 -1</_>
        <_>22 7 1 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 0 12 3 -1</_>
        <_>11 1 4 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 2 1 -1</_>
        <_>10 2 1 1 2</_>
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
        <_>8 9 7 2 -1</_>
        <_>8 10 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 2 6 -1</_>
        <_>13 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 12 3 -1</_>
        <_>9 15 12 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 13 3 1 -1</_>
        <_>8 13 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 5 8 -1</_>
        <_>4 11 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 4 2 -1</_>
        <_>0 13 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 12 4 -1</_>
        <_>10 10 4 4 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 5 14 15 -1</_>
        <_>4 10 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 19 3 -1</_>
        <_>3 21 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 22 15 -1</_>
        <_>1 14 22 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 2 12 -1</_>
        <_>14 12 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 8 8 -1</_>
        <_>4 0 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 5 6 3 -1</_>
        <_>17 5 3 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 1 4 3 -1</_>
        <_>9 1 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 5 6 -1</_>
        <_>10 9 5 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 3 6 -1</_>
        <_>21 4 1 6 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 1 10 1 -1</_>
        <_>18 1 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 1 22 -1</_>
        <_>23 11 1 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 12 20 -1</_>
        <_>15 4 6 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 5 2 5 -1</_>
        <_>16 5 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 8 6 -1</_>
        <_>12 2 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 24 19 -1</_>
        <_>6 5 12 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 19 3 -1</_>
        <_>4 22 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 6 18 -1</_>
        <_>11 8 2 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 4 4 -1</_>
        <_>4 0 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 4 1 -1</_>
        <_>8 14 2 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 7 9 12 -1</_>
        <_>13 11 3 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 9 1 -1</_>
        <_>12 14 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 16 -1</_>
        <_>0 8 1 8 2</_>
        <_>1 16 1 8 2</_>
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
        <_>11 15 6 8 -1</_>
        <_>11 15 3 4 2</_>
        <_>14 19 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 14 2 3 -1</_>
        <_>13 15 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 4 3 -1</_>
        <_>12 10 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 2 1 4 -1</_>
        <_>0 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 4 -1</_>
        <_>0 1 24 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 19 14 -1</_>
        <_>2 12 19 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 4 19 -1</_>
        <_>15 2 2 19 2</_>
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
        <_>17 1 5 22 -1</_>
        <_>17 12 5 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 14 8 -1</_>
        <_>8 14 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 16 4 -1</_>
        <_>4 15 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 16 7 -1</_>
        <_>11 5 8 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 17 10 7 -1</_>
        <_>5 17 5 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 2 8 -1</_>
        <_>22 1 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 2 2 -1</_>
        <_>4 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 6 1 -1</_>
        <_>8 19 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 16 1 3 -1</_>
        <_>16 17 1 1 2</_>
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
        <_>16 5 2 6 -1</_>
        <_>14 7 2 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 6 12 13 -1</_>
        <_>9 6 6 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 6 1 -1</_>
        <_>8 0 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 4 6 -1</_>
        <_>15 11 2 6 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 1 22 20 -1</_>
        <_>0 6 22 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 12 2 -1</_>
        <_>7 15 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 20 15 -1</_>
        <_>0 10 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 22 2 -1</_>
        <_>12 0 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 2 2 -1</_>
        <_>11 11 1 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>19 17 3 4 -1</_>
        <_>20 18 1 4 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>22 1 2 3 -1</_>
        <_>23 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 22 2 -1</_>
        <_>1 1 11 1 2</_>
        <_>12 2 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 2 1 -1</_>
        <_>20 2 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 24 16 -1</_>
        <_>12 3 12 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 8 8 -1</_>
        <_>13 0 4 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 10 8 -1</_>
        <_>12 12 10 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 22 18 -1</_>
        <_>1 12 22 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 5 24 -1</_>
        <_>1 6 5 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 11 4 -1</_>
        <_>6 2 11 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 1 6 3 -1</_>
        <_>4 2 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 18 1 -1</_>
        <_>15 4 9 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 7 2 -1</_>
        <_>16 4 7 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 15 24 1 -1</_>
        <_>8 15 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 6 15 -1</_>
        <_>2 10 6 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 5 18 -1</_>
        <_>9 10 5 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 6 8 -1</_>
        <_>6 3 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 17 1 3 -1</_>
        <_>23 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 21 1 -1</_>
        <_>10 20 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 4 9 -1</_>
        <_>2 11 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 3 16 -1</_>
        <_>18 4 3 8 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 15 2 7 -1</_>
        <_>18 15 1 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 14 6 4 -1</_>
        <_>18 16 2 4 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 17 1 3 -1</_>
        <_>0 18 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 2 9 -1</_>
        <_>1 14 1 9 2</_>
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
        <_>0 2 18 11 -1</_>
        <_>9 2 9 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 1 6 -1</_>
        <_>0 11 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 3 3 -1</_>
        <_>14 11 3 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 8 8 6 -1</_>
        <_>8 10 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 8 8 -1</_>
        <_>0 15 8 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 3 4 -1</_>
        <_>21 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 4 18 -1</_>
        <_>10 10 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 8 4 -1</_>
        <_>8 8 8 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 16 9 -1</_>
        <_>4 6 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 14 4 -1</_>
        <_>1 11 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 2 2 -1</_>
        <_>7 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 14 8 -1</_>
        <_>4 12 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 5 1 16 -1</_>
        <_>21 13 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 6 2 -1</_>
        <_>9 6 6 1 2</_>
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
        <_>8 11 4 2 -1</_>
        <_>8 12 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 4 12 -1</_>
        <_>1 9 2 6 2</_>
        <_>3 15 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 12 22 -1</_>
        <_>3 1 6 22 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 8 7 -1</_>
        <_>5 8 4 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 4 15 -1</_>
        <_>2 9 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 4 19 -1</_>
        <_>2 2 2 19 2</_>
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
        <_>10 5 7 4 -1</_>
        <_>9 6 7 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 0 16 2 -1</_>
        <_>4 1 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 3 20 -1</_>
        <_>0 9 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 2 12 -1</_>
        <_>9 6 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 6 8 -1</_>
        <_>12 3 6 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 3 6 12 -1</_>
        <_>11 7 2 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 18 4 -1</_>
        <_>0 17 9 2 2</_>
        <_>9 19 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 6 13 -1</_>
        <_>17 0 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 0 2 3 -1</_>
        <_>22 1 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 16 1 -1</_>
        <_>12 2 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 4 4 -1</_>
        <_>11 6 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 4 18 -1</_>
        <_>7 6 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 5 1 3 -1</_>
        <_>23 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 8 6 -1</_>
        <_>4 12 8 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>16 2 1 4 -1</_>
        <_>16 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 12 -1</_>
        <_>14 9 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 4 1 20 -1</_>
        <_>23 9 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 4 1 -1</_>
        <_>9 7 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 6 12 -1</_>
        <_>2 14 2 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 3 18 -1</_>
        <_>4 11 1 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 12 2 -1</_>
        <_>2 10 6 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 17 23 3 -1</_>
        <_>0 18 23 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 2 10 -1</_>
        <_>1 9 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 4 7 -1</_>
        <_>1 6 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 8 19 -1</_>
        <_>5 5 4 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 8 21 -1</_>
        <_>6 0 4 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 3 3 -1</_>
        <_>5 4 3 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 13 21 3 -1</_>
        <_>0 14 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 8 17 -1</_>
        <_>9 2 4 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 4 6 -1</_>
        <_>9 11 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 6 4 -1</_>
        <_>9 9 6 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 1 8 -1</_>
        <_>0 17 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 8 2 -1</_>
        <_>3 1 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 12 3 -1</_>
        <_>10 19 4 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 6 16 -1</_>
        <_>18 3 2 16 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>21 0 2 4 -1</_>
        <_>21 0 1 2 2</_>
        <_>22 2 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 10 4 11 -1</_>
        <_>21 10 2 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 1 -1</_>
        <_>11 1 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 13 2 -1</_>
        <_>2 13 13 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 10 11 -1</_>
        <_>11 0 5 11 2</_>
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
        <_>8 12 10 2 -1</_>
        <_>8 12 5 1 2</_>
        <_>13 13 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 6 1 -1</_>
        <_>17 4 2 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 3 11 3 -1</_>
        <_>13 4 11 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 2 9 -1</_>
        <_>9 0 1 9 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>2 0 2 1 -1</_>
        <_>3 0 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 4 9 -1</_>
        <_>20 10 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 6 18 -1</_>
        <_>2 10 6 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 13 2 8 -1</_>
        <_>14 15 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 8 7 8 -1</_>
        <_>15 8 7 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 3 24 16 -1</_>
        <_>0 7 24 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 2 4 -1</_>
        <_>11 19 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 3 4 -1</_>
        <_>11 15 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 10 4 12 -1</_>
        <_>20 16 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 6 14 -1</_>
        <_>9 8 3 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 3 4 -1</_>
        <_>8 2 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 6 6 -1</_>
        <_>9 11 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 2 6 -1</_>
        <_>22 7 2 3 2</_>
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
        <_>10 9 4 6 -1</_>
        <_>12 9 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 12 15 -1</_>
        <_>7 10 4 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 9 2 -1</_>
        <_>13 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 12 5 -1</_>
        <_>9 16 4 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 19 3 -1</_>
        <_>4 22 19 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 3 8 -1</_>
        <_>9 14 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 2 8 -1</_>
        <_>22 11 1 4 2</_>
        <_>23 15 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 15 8 -1</_>
        <_>13 0 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 18 3 -1</_>
        <_>12 1 6 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 12 6 -1</_>
        <_>6 1 6 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 2 1 -1</_>
        <_>5 23 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 1 3 -1</_>
        <_>1 1 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 9 3 -1</_>
        <_>15 18 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 24 2 -1</_>
        <_>12 22 12 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 20 1 -1</_>
        <_>7 4 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 4 23 -1</_>
        <_>7 1 2 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 18 12 -1</_>
        <_>6 6 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 10 16 -1</_>
        <_>7 16 10 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 7 8 -1</_>
        <_>11 8 7 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 11 2 8 -1</_>
        <_>1 11 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 2 1 -1</_>
        <_>1 16 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 8 20 -1</_>
        <_>15 3 4 10 2</_>
        <_>19 13 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 2 2 4 -1</_>
        <_>22 2 1 2 2</_>
        <_>23 4 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 2 4 -1</_>
        <_>3 3 1 4 2</_>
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
        <_>12 16 6 3 -1</_>
        <_>14 16 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 11 9 12 -1</_>
        <_>10 15 3 4 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 8 10 -1</_>
        <_>19 13 4 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 1 9 -1</_>
        <_>11 12 1 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>10 11 6 3 -1</_>
        <_>13 11 3 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 16 6 -1</_>
        <_>8 5 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 1 6 -1</_>
        <_>1 11 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 4 13 -1</_>
        <_>3 10 2 13 2</_>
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
        <_>21 6 3 15 -1</_>
        <_>22 6 1 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 21 6 -1</_>
        <_>9 1 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 3 1 -1</_>
        <_>19 2 1 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 9 1 12 -1</_>
        <_>4 13 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 20 6 2 -1</_>
        <_>12 20 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 6 13 -1</_>
        <_>14 0 2 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 16 6 -1</_>
        <_>1 2 16 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 4 11 -1</_>
        <_>20 0 2 11 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 2 4 21 -1</_>
        <_>2 2 2 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 13 4 10 -1</_>
        <_>22 13 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 21 4 -1</_>
        <_>2 11 21 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 24 8 -1</_>
        <_>0 18 24 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 17 6 6 -1</_>
        <_>19 19 2 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 4 20 -1</_>
        <_>16 0 2 20 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 12 9 -1</_>
        <_>15 12 4 3 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 3 -1</_>
        <_>8 2 8 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 3 5 -1</_>
        <_>1 11 1 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 17 9 -1</_>
        <_>0 10 17 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 2 2 -1</_>
        <_>17 9 1 1 2</_>
        <_>18 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 20 10 -1</_>
        <_>2 9 20 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 4 12 -1</_>
        <_>19 11 2 6 2</_>
        <_>21 17 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 8 22 -1</_>
        <_>6 13 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 4 9 -1</_>
        <_>8 1 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 20 4 3 -1</_>
        <_>22 20 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 3 6 -1</_>
        <_>15 15 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 16 2 -1</_>
        <_>4 17 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 6 9 -1</_>
        <_>15 9 6 3 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 7 9 4 -1</_>
        <_>8 8 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 6 2 -1</_>
        <_>10 8 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 10 4 8 -1</_>
        <_>20 14 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 2 2 -1</_>
        <_>22 21 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 11 10 -1</_>
        <_>6 19 11 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 4 4 -1</_>
        <_>0 2 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 20 2 -1</_>
        <_>3 1 20 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 1 -1</_>
        <_>22 1 1 1 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 9 9 12 -1</_>
        <_>14 9 3 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 6 4 -1</_>
        <_>17 5 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 6 7 -1</_>
        <_>11 14 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 3 2 -1</_>
        <_>16 14 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 2 2 -1</_>
        <_>18 13 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 10 16 9 -1</_>
        <_>6 13 16 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 23 12 -1</_>
        <_>1 9 23 4 2</_>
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
        <_>8 10 4 8 -1</_>
        <_>10 10 2 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 18 6 -1</_>
        <_>8 10 6 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 4 12 -1</_>
        <_>9 1 2 6 2</_>
        <_>11 7 2 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 8 16 -1</_>
        <_>10 8 8 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 3 8 -1</_>
        <_>10 11 1 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 2 10 -1</_>
        <_>6 8 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 4 7 -1</_>
        <_>6 8 2 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 1 2 -1</_>
        <_>0 21 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 21 2 -1</_>
        <_>0 21 21 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 22 8 -1</_>
        <_>2 16 22 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 10 18 -1</_>
        <_>7 13 10 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 5 3 -1</_>
        <_>3 4 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 8 -1</_>
        <_>0 4 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 7 2 -1</_>
        <_>0 4 7 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 9 7 -1</_>
        <_>9 17 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 4 9 -1</_>
        <_>4 5 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 4 4 -1</_>
        <_>14 14 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 10 12 9 -1</_>
        <_>8 13 12 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 12 -1</_>
        <_>10 4 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 6 6 -1</_>
        <_>11 8 6 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 11 10 8 -1</_>
        <_>5 11 5 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 8 16 -1</_>
        <_>12 3 4 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 4 3 -1</_>
        <_>4 21 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 24 -1</_>
        <_>0 6 1 12 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 18 -1</_>
        <_>0 0 3 9 2</_>
        <_>3 9 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 6 2 -1</_>
        <_>3 4 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 10 -1</_>
        <_>5 0 3 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 8 6 -1</_>
        <_>14 0 4 3 2</_>
        <_>18 3 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 4 4 -1</_>
        <_>0 0 2 2 2</_>
        <_>2 2 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 1 22 4 -1</_>
        <_>2 1 11 2 2</_>
        <_>13 3 11 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 18 4 -1</_>
        <_>14 0 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 5 8 -1</_>
        <_>19 2 5 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>15 4 6 9 -1</_>
        <_>18 4 3 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 24 -1</_>
        <_>6 0 12 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 6 4 8 -1</_>
        <_>20 6 2 4 2</_>
        <_>22 10 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 20 24 -1</_>
        <_>7 0 10 24 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 15 4 -1</_>
        <_>10 15 5 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 3 24 -1</_>
        <_>21 12 3 12 2</_>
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
        <_>20 0 2 2 -1</_>
        <_>20 0 1 1 2</_>
        <_>21 1 1 1 2</_>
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
        <_>2 3 21 14 -1</_>
        <_>2 10 21 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 2 8 -1</_>
        <_>6 2 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 5 16 2 -1</_>
        <_>3 6 16 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 6 7 -1</_>
        <_>13 2 2 7 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 5 2 2 -1</_>
        <_>8 6 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 18 12 -1</_>
        <_>2 4 18 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 10 15 -1</_>
        <_>11 14 10 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 2 4 -1</_>
        <_>11 1 1 2 2</_>
        <_>12 3 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 8 4 -1</_>
        <_>11 12 4 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>7 17 8 2 -1</_>
        <_>7 18 8 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 6 6 -1</_>
        <_>21 12 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 8 14 -1</_>
        <_>15 9 4 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 12 16 -1</_>
        <_>9 3 6 16 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 10 6 -1</_>
        <_>12 5 10 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 13 2 4 -1</_>
        <_>18 13 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 14 12 -1</_>
        <_>8 11 7 6 2</_>
        <_>15 17 7 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 9 2 -1</_>
        <_>13 5 9 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>17 7 6 9 -1</_>
        <_>17 7 3 9 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>6 8 15 3 -1</_>
        <_>11 9 5 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 6 2 -1</_>
        <_>14 6 2 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>13 4 8 19 -1</_>
        <_>15 4 4 19 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 20 10 -1</_>
        <_>7 7 10 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 5 3 -1</_>
        <_>9 20 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 1 8 2 -1</_>
        <_>20 1 4 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 2 5 -1</_>
        <_>11 17 1 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 13 4 8 -1</_>
        <_>11 13 2 4 2</_>
        <_>13 17 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 1 4 -1</_>
        <_>5 10 1 2 2</_>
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
        <_>5 15 12 3 -1</_>
        <_>9 15 4 3 2</_>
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
        <_>13 21 10 3 -1</_>
        <_>13 22 10 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 3 3 -1</_>
        <_>11 16 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 2 2 -1</_>
        <_>1 21 1 2 2</_>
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
        <_>2 0 8 4 -1</_>
        <_>2 2 8 2 2</_>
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
        <_>13 4 3 18 -1</_>
        <_>14 10 1 6 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 3 4 -1</_>
        <_>14 22 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 18 16 6 -1</_>
        <_>7 18 8 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 3 1 -1</_>
        <_>10 19 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 3 1 2 -1</_>
        <_>23 4 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 17 3 -1</_>
        <_>0 17 17 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 2 20 -1</_>
        <_>11 7 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 5 2 -1</_>
        <_>14 1 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 22 2 -1</_>
        <_>2 1 22 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 12 -1</_>
        <_>4 6 20 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 14 3 -1</_>
        <_>10 2 7 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 7 20 13 -1</_>
        <_>5 7 10 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 1 6 -1</_>
        <_>11 18 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 2 1 -1</_>
        <_>3 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 4 13 -1</_>
        <_>3 11 2 13 2</_>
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
        <_>22 22 2 2 -1</_>
        <_>23 22 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 10 10 -1</_>
        <_>14 0 5 5 2</_>
        <_>19 5 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 10 6 6 -1</_>
        <_>12 12 6 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 10 2 6 -1</_>
        <_>11 12 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 4 3 -1</_>
        <_>11 13 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 10 6 14 -1</_>
        <_>9 10 3 7 2</_>
        <_>12 17 3 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 1 2 3 -1</_>
        <_>20 1 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 8 2 -1</_>
        <_>4 13 8 1 2</_>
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
        <_>1 4 23 20 -1</_>
        <_>1 14 23 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 3 12 20 -1</_>
        <_>3 3 6 10 2</_>
        <_>9 13 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 22 4 -1</_>
        <_>0 2 22 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 6 -1</_>
        <_>8 2 4 2 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>1 9 12 1 -1</_>
        <_>1 9 6 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>8 0 6 16 -1</_>
        <_>8 0 3 8 2</_>
        <_>11 8 3 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 12 4 12 -1</_>
        <_>20 15 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 6 6 -1</_>
        <_>11 15 2 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 1 6 -1</_>
        <_>11 19 1 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 1 6 -1</_>
        <_>4 16 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 14 10 -1</_>
        <_>4 16 14 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 6 5 -1</_>
        <_>9 12 3 5 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>3 11 12 6 -1</_>
        <_>7 13 4 2 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 2 6 -1</_>
        <_>18 16 2 3 2</_>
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
        <_>21 3 2 21 -1</_>
        <_>22 3 1 21 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 2 9 -1</_>
        <_>22 11 1 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 16 12 -1</_>
        <_>7 11 16 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 2 1 -1</_>
        <_>1 1 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>9 16 6 1 -1</_>
        <_>11 16 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 8 3 -1</_>
        <_>5 21 4 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 4 5 -1</_>
        <_>16 10 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 5 4 18 -1</_>
        <_>21 5 2 18 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 12 14 -1</_>
        <_>15 0 6 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 5 9 -1</_>
        <_>19 13 5 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 14 12 -1</_>
        <_>6 13 14 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 16 1 6 -1</_>
        <_>23 19 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 3 17 -1</_>
        <_>16 1 1 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 2 9 -1</_>
        <_>16 18 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 20 6 2 -1</_>
        <_>14 20 2 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 19 6 4 -1</_>
        <_>21 19 3 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 12 8 -1</_>
        <_>3 10 12 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 9 1 2 -1</_>
        <_>15 10 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 18 5 -1</_>
        <_>9 2 9 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 21 2 1 -1</_>
        <_>1 21 1 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>5 6 4 10 -1</_>
        <_>6 6 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 15 14 -1</_>
        <_>5 6 5 14 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 16 1 -1</_>
        <_>3 7 8 1 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>11 10 2 3 -1</_>
        <_>11 11 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 21 15 -1</_>
        <_>9 5 7 5 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 13 10 -1</_>
        <_>6 12 13 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 2 14 -1</_>
        <_>1 9 1 7 2</_>
        <_>2 16 1 7 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 4 18 -1</_>
        <_>1 0 2 9 2</_>
        <_>3 9 2 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 6 3 -1</_>
        <_>9 7 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 2 2 -1</_>
        <_>15 8 1 1 2</_>
        <_>16 9 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 2 6 -1</_>
        <_>0 11 1 3 2</_>
        <_>1 14 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 0 4 8 -1</_>
        <_>8 0 2 4 2</_>
        <_>10 4 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 7 6 -1</_>
        <_>4 4 7 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 6 12 -1</_>
        <_>9 10 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 15 23 -1</_>
        <_>14 0 5 23 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 12 9 -1</_>
        <_>15 13 4 9 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 2 8 -1</_>
        <_>12 0 2 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 4 23 4 -1</_>
        <_>0 6 23 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 3 -1</_>
        <_>1 0 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 6 3 -1</_>
        <_>13 17 2 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 16 9 8 -1</_>
        <_>13 18 9 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 3 4 -1</_>
        <_>20 13 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>14 7 2 10 -1</_>
        <_>14 12 2 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 4 15 -1</_>
        <_>20 1 2 15 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 12 10 -1</_>
        <_>12 11 6 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 2 2 -1</_>
        <_>1 9 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 1 4 3 -1</_>
        <_>21 2 2 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>18 0 6 2 -1</_>
        <_>18 0 3 2 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>20 12 3 4 -1</_>
        <_>20 13 3 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 10 10 -1</_>
        <_>11 0 5 5 2</_>
        <_>16 5 5 5 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 10 4 2 -1</_>
        <_>11 11 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 3 10 -1</_>
        <_>1 0 1 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 6 -1</_>
        <_>0 12 1 3 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 8 -1</_>
        <_>0 12 2 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 3 4 -1</_>
        <_>12 9 1 4 3</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 9 1 8 -1</_>
        <_>12 9 1 4 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>4 18 12 4 -1</_>
        <_>8 18 4 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 6 3 -1</_>
        <_>15 4 2 1 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 8 13 -1</_>
        <_>5 4 4 13 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 8 1 -1</_>
        <_>4 15 4 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 6 2 -1</_>
        <_>9 14 6 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 16 22 -1</_>
        <_>0 1 8 11 2</_>
        <_>8 12 8 11 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 2 20 -1</_>
        <_>2 14 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 8 3 -1</_>
        <_>18 14 4 3 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 13 24 8 -1</_>
        <_>6 13 12 8 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 8 7 -1</_>
        <_>16 7 4 7 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>12 14 6 8 -1</_>
        <_>12 16 6 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 4 12 -1</_>
        <_>20 14 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 13 14 4 -1</_>
        <_>3 14 14 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 23 8 -1</_>
        <_>1 20 23 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 21 18 -1</_>
        <_>1 8 21 6 2</_>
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
        <_>7 20 9 4 -1</_>
        <_>7 21 9 2 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 1 2 -1</_>
        <_>5 6 1 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 7 4 17 -1</_>
        <_>21 7 2 17 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 19 3 2 -1</_>
        <_>10 20 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 9 8 -1</_>
        <_>12 12 9 4 2</_>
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
        <_>8 21 4 2 -1</_>
        <_>8 21 2 1 2</_>
        <_>10 22 2 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 1 8 -1</_>
        <_>14 11 1 4 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 9 24 -1</_>
        <_>9 8 3 8 9</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 4 10 -1</_>
        <_>1 12 2 10 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 6 1 -1</_>
        <_>4 14 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 4 10 -1</_>
        <_>14 1 2 10 2</_>
      </rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>0 11 8 6 -1</_>
        <_>4 11 4 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 5 2 -1</_>
        <_>8 10 5 1 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 9 4 -1</_>
        <_>9 10 9 2 2</_>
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
        <_>8 0 3 18 -1</_>
        <_>8 6 3 6 2</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 3 2 -1</_>
        <_>13 13 3 1 2</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
