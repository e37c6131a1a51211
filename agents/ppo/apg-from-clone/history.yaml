- iteration: 0
  cost: 1.4457595348358154
  grad_norm: 6.149153232574463
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 2.041368926999894
- iteration: 1
  cost: 1.4506518840789795
  grad_norm: 3.983595371246338
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 4.183044771999903
- iteration: 2
  cost: 1.2800647020339966
  grad_norm: 2.7838761806488037
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 6.56986107900002
- iteration: 3
  cost: 1.293342113494873
  grad_norm: 9.399065971374512
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 8.532168605000152
- iteration: 4
  cost: 1.2179003953933716
  grad_norm: 4.829894542694092
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 10.917409948000113
- iteration: 5
  cost: 1.346685767173767
  grad_norm: 0.8355493545532227
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 13.330959432000327
- iteration: 6
  cost: 1.340137004852295
  grad_norm: 0.573020875453949
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 16.141803084999992
- iteration: 7
  cost: 1.2429949045181274
  grad_norm: 0.892004668712616
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 18.286405919000117
- iteration: 8
  cost: 1.3409857749938965
  grad_norm: 0.7402428388595581
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 20.85082718800004
- iteration: 9
  cost: 1.239961862564087
  grad_norm: 1.1094207763671875
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 24.080395555999985
- iteration: 10
  cost: 1.194132924079895
  grad_norm: 0.7072321772575378
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 27.35355609499993
- iteration: 11
  cost: 1.179395318031311
  grad_norm: 0.4166103005409241
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 30.631452895000166
- iteration: 12
  cost: 1.201728343963623
  grad_norm: 0.4886696934700012
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 33.13997561699989
- iteration: 13
  cost: 1.16496741771698
  grad_norm: 0.2761344611644745
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 35.23984558000029
- iteration: 14
  cost: 1.2689939737319946
  grad_norm: 0.6090844869613647
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 38.3973794540002
- iteration: 15
  cost: 1.1511362791061401
  grad_norm: 1.393631935119629
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 40.273584417000166
- iteration: 16
  cost: 1.224756121635437
  grad_norm: 2.476926326751709
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 42.67198155799997
- iteration: 17
  cost: 1.156596302986145
  grad_norm: 0.49603620171546936
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 45.912913244000265
- iteration: 18
  cost: 1.2287514209747314
  grad_norm: 1.331918716430664
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 48.21970090500008
- iteration: 19
  cost: 1.2252182960510254
  grad_norm: 0.7551188468933105
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 53.15211840000029
- iteration: 20
  cost: 1.1675539016723633
  grad_norm: 0.9618759751319885
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 57.575048399000025
- iteration: 21
  cost: 1.1270511150360107
  grad_norm: 0.6271654367446899
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 63.72893829600025
- iteration: 22
  cost: 1.2330842018127441
  grad_norm: 0.866558849811554
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 70.11188027700018
- iteration: 23
  cost: 1.0854657888412476
  grad_norm: 0.9751814007759094
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 74.5976654670003
- iteration: 24
  cost: 1.1310633420944214
  grad_norm: 2.8556323051452637
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 77.30002117100003
- iteration: 25
  cost: 1.1781790256500244
  grad_norm: 1.5047844648361206
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 79.97283553200032
- iteration: 26
  cost: 1.105202317237854
  grad_norm: 1.719160795211792
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 81.94772418899993
- iteration: 27
  cost: 1.140604019165039
  grad_norm: 1.0289210081100464
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 84.67310630100019
- iteration: 28
  cost: 1.1288357973098755
  grad_norm: 1.232720971107483
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 88.55040342600023
- iteration: 29
  cost: 1.057791829109192
  grad_norm: 0.54731285572052
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 90.6634384859999
- iteration: 30
  cost: 1.2532809972763062
  grad_norm: 4.598121643066406
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 92.69167185200013
- iteration: 31
  cost: 1.1672247648239136
  grad_norm: 0.8510783910751343
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 95.49362107700017
- iteration: 32
  cost: 1.1223161220550537
  grad_norm: 0.7027314901351929
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 99.03561269000011
- iteration: 33
  cost: 1.2237513065338135
  grad_norm: 3.489248037338257
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 103.03633880000007
- iteration: 34
  cost: 1.113816261291504
  grad_norm: 1.4933319091796875
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 106.61839117199997
- iteration: 35
  cost: 1.1561155319213867
  grad_norm: 0.7502661347389221
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 110.4042545960001
- iteration: 36
  cost: 1.189192295074463
  grad_norm: 0.7569928169250488
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 113.74800995000032
- iteration: 37
  cost: 1.1413226127624512
  grad_norm: 0.35698002576828003
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 116.17386980800029
- iteration: 38
  cost: 1.156630039215088
  grad_norm: 1.2826117277145386
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 118.17213324600016
- iteration: 39
  cost: 1.0546942949295044
  grad_norm: 0.9715232849121094
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 120.74787660500033
- iteration: 40
  cost: 1.1399651765823364
  grad_norm: 2.663266897201538
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 124.37358513800018
- iteration: 41
  cost: 1.1188567876815796
  grad_norm: 0.3973485231399536
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 127.12409718200024
- iteration: 42
  cost: 1.1879514455795288
  grad_norm: 1.6289314031600952
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 129.79616308899995
- iteration: 43
  cost: 1.1974278688430786
  grad_norm: 0.8333272337913513
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 132.33029305800028
- iteration: 44
  cost: 1.0999457836151123
  grad_norm: 0.72283536195755
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 135.26050412099994
- iteration: 45
  cost: 1.1044604778289795
  grad_norm: 0.7258511185646057
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 138.04182641800026
- iteration: 46
  cost: 1.1285864114761353
  grad_norm: 0.6098156571388245
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 140.1807089660001
- iteration: 47
  cost: 1.059459924697876
  grad_norm: 0.6581521034240723
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 142.49819798399994
- iteration: 48
  cost: 1.150574803352356
  grad_norm: 1.4555474519729614
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 145.2586611380002
- iteration: 49
  cost: 1.170055866241455
  grad_norm: 0.8141121864318848
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 147.38402964500028
- iteration: 50
  cost: 1.0873790979385376
  grad_norm: 0.9871087074279785
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 150.02708602500024
- iteration: 51
  cost: 1.104948878288269
  grad_norm: 0.8922609686851501
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 152.80252849599992
- iteration: 52
  cost: 1.04623544216156
  grad_norm: 1.7814205884933472
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 155.576317217
- iteration: 53
  cost: 1.1204216480255127
  grad_norm: 4.080846786499023
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 158.12901777800016
- iteration: 54
  cost: 1.1401478052139282
  grad_norm: 0.5665203928947449
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 160.9311948110003
- iteration: 55
  cost: 1.0809574127197266
  grad_norm: 5.793789386749268
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 163.57328996800015
- iteration: 56
  cost: 1.1483184099197388
  grad_norm: 5.778672218322754
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 166.22410836300014
- iteration: 57
  cost: 1.0883547067642212
  grad_norm: 0.9623504281044006
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 168.7936336329999
- iteration: 58
  cost: 1.1917012929916382
  grad_norm: 2.2751305103302
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 171.65576646099998
- iteration: 59
  cost: 1.1485228538513184
  grad_norm: 36.086849212646484
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 174.386260278
- iteration: 60
  cost: 1.1311235427856445
  grad_norm: 1.2387027740478516
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 177.05611093000016
- iteration: 61
  cost: 1.1663084030151367
  grad_norm: 2.859926223754883
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 179.40759215900016
- iteration: 62
  cost: 1.1987138986587524
  grad_norm: 2.3967039585113525
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 182.41341524400013
- iteration: 63
  cost: 1.140431523323059
  grad_norm: 2.9891717433929443
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 185.5729298619999
- iteration: 64
  cost: 1.0935959815979004
  grad_norm: 1.405318260192871
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 188.52347547499994
- iteration: 65
  cost: 1.045167088508606
  grad_norm: 1.034249186515808
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 191.27572277300033
- iteration: 66
  cost: 1.0771855115890503
  grad_norm: 0.8905178308486938
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 194.06687571400016
- iteration: 67
  cost: 1.1210508346557617
  grad_norm: 0.5615103840827942
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 197.18353933000026
- iteration: 68
  cost: 1.161238193511963
  grad_norm: 1.7570850849151611
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 200.12619115200005
- iteration: 69
  cost: 1.1317099332809448
  grad_norm: 0.5974807143211365
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 202.9290038260001
- iteration: 70
  cost: 1.1039713621139526
  grad_norm: 1.4507102966308594
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 205.63212748000024
- iteration: 71
  cost: 1.180642008781433
  grad_norm: 0.3726867735385895
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 208.28872433000015
- iteration: 72
  cost: 1.1025599241256714
  grad_norm: 0.4520784020423889
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 210.62309360100016
- iteration: 73
  cost: 1.0316400527954102
  grad_norm: 0.5042784214019775
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 213.01487353500033
- iteration: 74
  cost: 1.159417748451233
  grad_norm: 0.771391749382019
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 215.749826494
- iteration: 75
  cost: 1.0951837301254272
  grad_norm: 40.47428512573242
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 218.9773578620002
- iteration: 76
  cost: 1.0703582763671875
  grad_norm: 0.3978564143180847
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 221.4757503579999
- iteration: 77
  cost: 1.1861460208892822
  grad_norm: 0.5629594922065735
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 224.33416797900009
- iteration: 78
  cost: 1.1250168085098267
  grad_norm: 1.9799619913101196
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 226.7837818789999
- iteration: 79
  cost: 1.1028711795806885
  grad_norm: 2.3507368564605713
  final_below_0.05: 0.03515625
  final_below_0.001: 0.00390625
  seconds: 229.803144513
- iteration: 80
  cost: 1.0702043771743774
  grad_norm: 1.5401439666748047
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 232.69236482299993
- iteration: 81
  cost: 1.1476536989212036
  grad_norm: 0.6267603635787964
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 234.7724908549999
- iteration: 82
  cost: 1.1268974542617798
  grad_norm: 1.581761121749878
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 237.54028982399996
- iteration: 83
  cost: 1.122612714767456
  grad_norm: 0.2350744903087616
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 240.14058374900014
- iteration: 84
  cost: 1.0404809713363647
  grad_norm: 0.8082627058029175
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 242.82986203100018
- iteration: 85
  cost: 1.0469692945480347
  grad_norm: 1.245236873626709
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 245.92139340099993
- iteration: 86
  cost: 1.190832495689392
  grad_norm: 0.7131161689758301
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 248.5050565810002
- iteration: 87
  cost: 1.1583404541015625
  grad_norm: 0.4413266181945801
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 251.157752867
- iteration: 88
  cost: 1.10769522190094
  grad_norm: 0.3862074017524719
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 253.74355399700016
- iteration: 89
  cost: 1.0975985527038574
  grad_norm: 0.44172215461730957
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 256.60975987200027
- iteration: 90
  cost: 1.1221331357955933
  grad_norm: 0.7131344079971313
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 258.9704756860001
- iteration: 91
  cost: 1.1605515480041504
  grad_norm: 0.3646478056907654
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 260.84210009900016
- iteration: 92
  cost: 1.0860705375671387
  grad_norm: 0.6494536995887756
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 263.06348427800003
- iteration: 93
  cost: 1.1203999519348145
  grad_norm: 0.3428078889846802
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 265.8178218150001
- iteration: 94
  cost: 1.0402618646621704
  grad_norm: 0.7171599864959717
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 268.36826369100027
- iteration: 95
  cost: 1.0390348434448242
  grad_norm: 0.45187219977378845
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 271.1983730910001
- iteration: 96
  cost: 1.1333218812942505
  grad_norm: 0.36530905961990356
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 273.861991577
- iteration: 97
  cost: 1.0907959938049316
  grad_norm: 0.8440346121788025
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 276.2394516590002
- iteration: 98
  cost: 1.0274618864059448
  grad_norm: 0.5261257886886597
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 278.7915370370001
- iteration: 99
  cost: 1.2164701223373413
  grad_norm: 4.7763543128967285
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 281.0930656170003
- iteration: 100
  cost: 1.0920512676239014
  grad_norm: 5.020617961883545
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 283.7685890980001
- iteration: 101
  cost: 1.0490241050720215
  grad_norm: 1.9096869230270386
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 286.3686648830003
- iteration: 102
  cost: 1.0957531929016113
  grad_norm: 0.6481490135192871
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 289.6400048180003
- iteration: 103
  cost: 1.0978282690048218
  grad_norm: 1.167863368988037
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 292.56761289099995
- iteration: 104
  cost: 1.0604941844940186
  grad_norm: 4.013524055480957
  final_below_0.05: 0.09375
  final_below_0.001: 0.0
  seconds: 294.94433093099997
- iteration: 105
  cost: 1.1055426597595215
  grad_norm: 13.494194030761719
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 297.6707020880003
- iteration: 106
  cost: 1.2352677583694458
  grad_norm: 0.7999535799026489
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 300.642922905
- iteration: 107
  cost: 1.117321252822876
  grad_norm: 0.6460281014442444
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 303.681091292
- iteration: 108
  cost: 1.1338858604431152
  grad_norm: 2.9845786094665527
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 306.561770066
- iteration: 109
  cost: 1.1288039684295654
  grad_norm: 0.3619080185890198
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 309.2450652890002
- iteration: 110
  cost: 1.175584316253662
  grad_norm: 0.7258451581001282
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 311.6475848509999
- iteration: 111
  cost: 1.0304330587387085
  grad_norm: 0.2795765995979309
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 314.3247193020002
- iteration: 112
  cost: 1.0302984714508057
  grad_norm: 0.4247977137565613
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 316.891130903
- iteration: 113
  cost: 1.1493319272994995
  grad_norm: 0.38974761962890625
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 319.9756029959999
- iteration: 114
  cost: 1.1002933979034424
  grad_norm: 1.1244006156921387
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 323.16002707200005
- iteration: 115
  cost: 1.1096999645233154
  grad_norm: 0.6266279816627502
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 326.07420299800015
- iteration: 116
  cost: 1.0874278545379639
  grad_norm: 0.9375883936882019
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 328.9509395089999
- iteration: 117
  cost: 1.1043775081634521
  grad_norm: 2.5212011337280273
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 332.41553238899996
- iteration: 118
  cost: 1.0760992765426636
  grad_norm: 0.5402663350105286
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 335.3852765720003
- iteration: 119
  cost: 1.113057255744934
  grad_norm: 0.7311367988586426
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 338.5383060490003
- iteration: 120
  cost: 1.0849435329437256
  grad_norm: 93.64656066894531
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 341.98318977200006
- iteration: 121
  cost: 1.1438517570495605
  grad_norm: 5.997303485870361
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 345.2641492040002
- iteration: 122
  cost: 1.0496163368225098
  grad_norm: 1.5138293504714966
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 348.3719252750002
- iteration: 123
  cost: 1.1277027130126953
  grad_norm: 0.3255690634250641
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 350.9716595310001
- iteration: 124
  cost: 1.2351630926132202
  grad_norm: 1.6978399753570557
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 354.3003170940001
- iteration: 125
  cost: 1.1292816400527954
  grad_norm: 0.34218278527259827
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 357.1416508410002
- iteration: 126
  cost: 1.0752232074737549
  grad_norm: 4.317033290863037
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 360.07761546300026
- iteration: 127
  cost: 1.1007575988769531
  grad_norm: 1.3630609512329102
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 363.3335411140001
- iteration: 128
  cost: 1.064367651939392
  grad_norm: 0.24588538706302643
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 366.56789920300025
- iteration: 129
  cost: 1.013185739517212
  grad_norm: 0.22847925126552582
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 370.18310141500024
- iteration: 130
  cost: 1.0085281133651733
  grad_norm: 0.5523338913917542
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 373.19574460900003
- iteration: 131
  cost: 1.1021294593811035
  grad_norm: 0.36456143856048584
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 376.21312197099996
- iteration: 132
  cost: 1.1343070268630981
  grad_norm: 0.6667245030403137
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 379.40372083500006
- iteration: 133
  cost: 1.0496797561645508
  grad_norm: 3.5598645210266113
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 382.9573003170003
- iteration: 134
  cost: 1.0948007106781006
  grad_norm: 0.6205846071243286
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 386.1802731370003
- iteration: 135
  cost: 1.0818885564804077
  grad_norm: 0.37655556201934814
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 389.2345558410002
- iteration: 136
  cost: 1.139123797416687
  grad_norm: 0.31519749760627747
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 391.9953266810003
- iteration: 137
  cost: 1.1081043481826782
  grad_norm: 0.35663893818855286
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 395.28430620300014
- iteration: 138
  cost: 1.0575623512268066
  grad_norm: 0.4363824725151062
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 398.463391538
- iteration: 139
  cost: 1.057542324066162
  grad_norm: 1.0994490385055542
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 401.54029173300023
- iteration: 140
  cost: 1.0989166498184204
  grad_norm: 0.5904386043548584
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 404.4870867230002
- iteration: 141
  cost: 1.1810896396636963
  grad_norm: 1.5487781763076782
  final_below_0.05: 0.03125
  final_below_0.001: 0.00390625
  seconds: 407.56266400799996
- iteration: 142
  cost: 1.0276693105697632
  grad_norm: 3.351003646850586
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 410.26231819600025
- iteration: 143
  cost: 1.07780921459198
  grad_norm: 3.6450047492980957
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 413.38723102099993
- iteration: 144
  cost: 1.1846258640289307
  grad_norm: 0.8266894817352295
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 416.4620825239999
- iteration: 145
  cost: 1.0537511110305786
  grad_norm: 0.28522756695747375
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 419.1503407140003
- iteration: 146
  cost: 1.1212657690048218
  grad_norm: 3.451169013977051
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 422.6046721120001
- iteration: 147
  cost: 1.111435890197754
  grad_norm: 15.351561546325684
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 425.5794952179999
- iteration: 148
  cost: 1.108247995376587
  grad_norm: 1.6173036098480225
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 428.37977614500005
- iteration: 149
  cost: 1.0354276895523071
  grad_norm: 2.136523962020874
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 431.470143302
- iteration: 150
  cost: 1.112672209739685
  grad_norm: 0.32894301414489746
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 434.622591029
- iteration: 151
  cost: 1.0024614334106445
  grad_norm: 0.217530757188797
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 437.51181608800016
- iteration: 152
  cost: 1.0986636877059937
  grad_norm: 0.9545355439186096
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 439.7234767939999
- iteration: 153
  cost: 1.1853067874908447
  grad_norm: 0.34618741273880005
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 441.9581981219999
- iteration: 154
  cost: 1.1174553632736206
  grad_norm: 0.2609269320964813
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 444.52063421799994
- iteration: 155
  cost: 1.1291015148162842
  grad_norm: 0.730937123298645
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 447.47454913
- iteration: 156
  cost: 1.1147804260253906
  grad_norm: 0.748709499835968
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 449.67136621200007
- iteration: 157
  cost: 1.0518091917037964
  grad_norm: 2.02468204498291
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 452.46879492100015
- iteration: 158
  cost: 1.113250494003296
  grad_norm: 0.6204674243927002
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 455.07598828300024
- iteration: 159
  cost: 1.0633522272109985
  grad_norm: 0.6008321642875671
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 457.48540108099996
- iteration: 160
  cost: 1.1357401609420776
  grad_norm: 0.4039531350135803
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 459.7399466320003
- iteration: 161
  cost: 0.9445716142654419
  grad_norm: 0.901245653629303
  final_below_0.05: 0.07421875
  final_below_0.001: 0.00390625
  seconds: 461.78732806300013
- iteration: 162
  cost: 1.0745577812194824
  grad_norm: 0.48813480138778687
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 463.91112603500005
- iteration: 163
  cost: 1.1710054874420166
  grad_norm: 0.5179661512374878
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 466.37848553999993
- iteration: 164
  cost: 1.1581703424453735
  grad_norm: 2.327039957046509
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 469.28762413899994
- iteration: 165
  cost: 1.0386755466461182
  grad_norm: 0.3715163469314575
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 472.3847332290002
- iteration: 166
  cost: 1.0795308351516724
  grad_norm: 6.641171455383301
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 475.5791186040001
- iteration: 167
  cost: 1.1382981538772583
  grad_norm: 0.32390040159225464
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 478.54505287300026
- iteration: 168
  cost: 1.0884329080581665
  grad_norm: 0.7183629274368286
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 481.2924342660003
- iteration: 169
  cost: 1.102994441986084
  grad_norm: 0.4072073996067047
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 483.6926565900003
- iteration: 170
  cost: 1.0673038959503174
  grad_norm: 0.5679036378860474
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 487.21022292199996
- iteration: 171
  cost: 1.1777013540267944
  grad_norm: 0.8187665939331055
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 489.8238746850002
- iteration: 172
  cost: 0.9977843761444092
  grad_norm: 0.3488832414150238
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 492.56488224700024
- iteration: 173
  cost: 1.1077625751495361
  grad_norm: 0.5644437670707703
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 495.92910525000025
- iteration: 174
  cost: 1.046942949295044
  grad_norm: 1.0382792949676514
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 499.02486860499994
- iteration: 175
  cost: 0.9689565896987915
  grad_norm: 1.9303137063980103
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 501.9201876510001
- iteration: 176
  cost: 1.1110538244247437
  grad_norm: 0.3583816885948181
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 504.7346504010002
- iteration: 177
  cost: 1.080664038658142
  grad_norm: 1.3534386157989502
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 508.17608198000016
- iteration: 178
  cost: 1.044291615486145
  grad_norm: 0.43175721168518066
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 511.60574902999997
- iteration: 179
  cost: 1.0499621629714966
  grad_norm: 0.6029564738273621
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 514.907795994
- iteration: 180
  cost: 1.1270352602005005
  grad_norm: 1.4961509704589844
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 517.3415358880002
- iteration: 181
  cost: 1.20069420337677
  grad_norm: 2.110487937927246
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 520.580493893
- iteration: 182
  cost: 1.106162428855896
  grad_norm: 58.784393310546875
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 524.4528826340002
- iteration: 183
  cost: 1.1229326725006104
  grad_norm: 1.7058302164077759
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 528.7515298860003
- iteration: 184
  cost: 1.1893022060394287
  grad_norm: 0.6788153648376465
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 532.939380329
- iteration: 185
  cost: 1.1837940216064453
  grad_norm: 5.906848907470703
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 538.6154760889999
- iteration: 186
  cost: 1.2159723043441772
  grad_norm: 14.382691383361816
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 544.582731983
- iteration: 187
  cost: 1.1002306938171387
  grad_norm: 8.996529579162598
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 549.221868267
- iteration: 188
  cost: 1.107143521308899
  grad_norm: 15.352217674255371
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 553.2787214730001
- iteration: 189
  cost: 1.1351512670516968
  grad_norm: 4.221776008605957
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 557.5016642390001
- iteration: 190
  cost: 1.1415824890136719
  grad_norm: 3.1398444175720215
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 564.1748595030003
- iteration: 191
  cost: 1.1107414960861206
  grad_norm: 4.717297077178955
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 570.523000957
- iteration: 192
  cost: 1.0879265069961548
  grad_norm: 4.244729995727539
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 573.4547589910003
- iteration: 193
  cost: 1.1277834177017212
  grad_norm: 2.384098768234253
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 576.4399070190002
- iteration: 194
  cost: 1.0801525115966797
  grad_norm: 4.563952922821045
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 579.9055530830001
- iteration: 195
  cost: 1.1162060499191284
  grad_norm: 8.15186882019043
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 582.4421552680001
- iteration: 196
  cost: 1.0010645389556885
  grad_norm: 1.1391502618789673
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 584.8117359749999
- iteration: 197
  cost: 0.992978572845459
  grad_norm: 1.6578410863876343
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 587.8519859060002
- iteration: 198
  cost: 1.205594778060913
  grad_norm: 2.318716287612915
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 590.8463122530002
- iteration: 199
  cost: 1.0284862518310547
  grad_norm: 1.1483618021011353
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 594.008827358
- iteration: 200
  cost: 1.1766040325164795
  grad_norm: 4.590341567993164
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 597.3070560820001
- iteration: 201
  cost: 1.0883440971374512
  grad_norm: 2.3256566524505615
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 600.0775457970003
- iteration: 202
  cost: 1.1008459329605103
  grad_norm: 2.9495437145233154
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 603.0360777860001
- iteration: 203
  cost: 1.0927802324295044
  grad_norm: 1.7277134656906128
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 606.3974879739999
- iteration: 204
  cost: 1.1261006593704224
  grad_norm: 0.732740581035614
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 609.267730348
- iteration: 205
  cost: 1.144762635231018
  grad_norm: 0.7974343299865723
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 611.9040324940001
- iteration: 206
  cost: 1.0237913131713867
  grad_norm: 0.48425424098968506
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 614.668586748
- iteration: 207
  cost: 1.115309238433838
  grad_norm: 2.801751136779785
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 617.133463658
- iteration: 208
  cost: 1.1641298532485962
  grad_norm: 0.8836113214492798
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 620.1979268519999
- iteration: 209
  cost: 1.0913575887680054
  grad_norm: 0.3665522336959839
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 623.430541101
- iteration: 210
  cost: 1.0964994430541992
  grad_norm: 0.9182359576225281
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 626.580208284
- iteration: 211
  cost: 1.1518175601959229
  grad_norm: 0.4799039959907532
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 629.7221491979999
- iteration: 212
  cost: 1.1711453199386597
  grad_norm: 102.36103057861328
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 633.1742736780002
- iteration: 213
  cost: 1.1074767112731934
  grad_norm: 4.688426971435547
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 636.3596227890002
- iteration: 214
  cost: 1.0467900037765503
  grad_norm: 0.36465972661972046
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 639.3198557770002
- iteration: 215
  cost: 1.124165415763855
  grad_norm: 7.206945419311523
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 642.0698042540002
- iteration: 216
  cost: 1.017846941947937
  grad_norm: 28.385847091674805
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 644.6082297580001
- iteration: 217
  cost: 1.1139805316925049
  grad_norm: 0.9937959313392639
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 648.1696825429999
- iteration: 218
  cost: 1.1089023351669312
  grad_norm: 1.2073979377746582
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 651.4908718720003
- iteration: 219
  cost: 1.0903884172439575
  grad_norm: 17.914852142333984
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 653.877570738
- iteration: 220
  cost: 1.2597596645355225
  grad_norm: 10.539302825927734
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 655.9085153670003
- iteration: 221
  cost: 1.1551305055618286
  grad_norm: 2.3744680881500244
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 658.129980999
- iteration: 222
  cost: 1.1144542694091797
  grad_norm: 1.4821816682815552
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 660.4801170850001
- iteration: 223
  cost: 1.0235633850097656
  grad_norm: 0.5717476606369019
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 662.6716726720001
- iteration: 224
  cost: 1.0793665647506714
  grad_norm: 0.5839591026306152
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 665.3500504839999
- iteration: 225
  cost: 1.0889915227890015
  grad_norm: 3.83760404586792
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 668.3573850339999
- iteration: 226
  cost: 1.1278220415115356
  grad_norm: 4.149204254150391
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 671.1078367150003
- iteration: 227
  cost: 1.2110025882720947
  grad_norm: 0.9553638100624084
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 673.6862838940001
- iteration: 228
  cost: 1.1257612705230713
  grad_norm: 1.0263197422027588
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 675.7256758140002
- iteration: 229
  cost: 1.060498833656311
  grad_norm: 5.219284534454346
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 678.015205184
- iteration: 230
  cost: 1.0034362077713013
  grad_norm: 0.8360324501991272
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 680.7377567379999
- iteration: 231
  cost: 1.0791327953338623
  grad_norm: 0.7434163093566895
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 683.2488981400002
- iteration: 232
  cost: 1.0468945503234863
  grad_norm: 1.0739991664886475
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 685.8150068240002
- iteration: 233
  cost: 1.153540015220642
  grad_norm: 2.724810838699341
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 688.491473482
- iteration: 234
  cost: 1.1750330924987793
  grad_norm: 1.6073278188705444
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 691.8114391070003
- iteration: 235
  cost: 1.1826717853546143
  grad_norm: 1.186194658279419
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 694.833159843
- iteration: 236
  cost: 1.0979305505752563
  grad_norm: 1.6883502006530762
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 697.5815275160003
- iteration: 237
  cost: 1.0765491724014282
  grad_norm: 1.5578293800354004
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 699.696214003
- iteration: 238
  cost: 1.12495756149292
  grad_norm: 0.36038339138031006
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 702.8375340729999
- iteration: 239
  cost: 1.0875420570373535
  grad_norm: 4.009844779968262
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 705.9389680220002
- iteration: 240
  cost: 1.0942447185516357
  grad_norm: 1.3696507215499878
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 708.8180428579999
- iteration: 241
  cost: 1.0833232402801514
  grad_norm: 0.7282686233520508
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 711.759601449
- iteration: 242
  cost: 1.0543688535690308
  grad_norm: 0.8793268203735352
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 714.1689346080002
- iteration: 243
  cost: 1.0801745653152466
  grad_norm: 1.0592883825302124
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 716.9500873259999
- iteration: 244
  cost: 1.0154346227645874
  grad_norm: 1.2148743867874146
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 719.6603888600002
- iteration: 245
  cost: 1.1940393447875977
  grad_norm: 2.7626686096191406
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 722.6612556320001
- iteration: 246
  cost: 1.1087121963500977
  grad_norm: 0.9260755181312561
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 725.5186360880002
- iteration: 247
  cost: 0.991883397102356
  grad_norm: 1.9331104755401611
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 728.5511564150002
- iteration: 248
  cost: 1.0613731145858765
  grad_norm: 1.4791033267974854
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 731.4530363640001
- iteration: 249
  cost: 1.0612419843673706
  grad_norm: 0.5940656661987305
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 733.9332164289999
- iteration: 250
  cost: 1.0908012390136719
  grad_norm: 0.765984058380127
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 736.1468928849999
- iteration: 251
  cost: 1.0371285676956177
  grad_norm: 0.5837482810020447
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 739.570143984
- iteration: 252
  cost: 1.099080204963684
  grad_norm: 1.5363667011260986
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 743.1865219609999
- iteration: 253
  cost: 1.0857983827590942
  grad_norm: 4.2974066734313965
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 746.7797697360002
- iteration: 254
  cost: 1.0498310327529907
  grad_norm: 5.387633323669434
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 749.2978795040003
- iteration: 255
  cost: 0.9930533766746521
  grad_norm: 0.6863278746604919
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 751.2208717890003
- iteration: 256
  cost: 1.041266679763794
  grad_norm: 1.0493818521499634
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 753.179543708
- iteration: 257
  cost: 0.98186856508255
  grad_norm: 4.7828545570373535
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 756.3127214810002
- iteration: 258
  cost: 0.9892756938934326
  grad_norm: 0.26613500714302063
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 759.3825323420001
- iteration: 259
  cost: 1.0648047924041748
  grad_norm: 4.4366984367370605
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 761.9594345240002
- iteration: 260
  cost: 1.0340418815612793
  grad_norm: 0.7437386512756348
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 764.219869348
- iteration: 261
  cost: 1.0960925817489624
  grad_norm: 1.5900622606277466
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 766.5888572640001
- iteration: 262
  cost: 1.0598556995391846
  grad_norm: 34.039886474609375
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 769.7435192920002
- iteration: 263
  cost: 0.9930971264839172
  grad_norm: 0.7508789300918579
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 772.975519179
- iteration: 264
  cost: 1.0437753200531006
  grad_norm: 7.332703113555908
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 774.7531447730003
- iteration: 265
  cost: 1.0350438356399536
  grad_norm: 2.081312894821167
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 776.5812439599999
- iteration: 266
  cost: 0.9739609956741333
  grad_norm: 0.3175960183143616
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 779.4479989050001
- iteration: 267
  cost: 1.1871213912963867
  grad_norm: 6.91784143447876
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 782.1774366510003
- iteration: 268
  cost: 0.9982860684394836
  grad_norm: 0.7332144975662231
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 784.1697745790002
- iteration: 269
  cost: 1.1046454906463623
  grad_norm: 1.3159810304641724
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 787.3828090430002
- iteration: 270
  cost: 1.055338978767395
  grad_norm: 1.1322625875473022
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 789.6256549760001
- iteration: 271
  cost: 1.099998950958252
  grad_norm: 0.8102605938911438
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 792.8815531650002
- iteration: 272
  cost: 1.026773452758789
  grad_norm: 0.39509308338165283
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 795.4858722180002
- iteration: 273
  cost: 1.0706522464752197
  grad_norm: 0.4227081537246704
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 798.2940741080001
- iteration: 274
  cost: 1.0173029899597168
  grad_norm: 1.1109176874160767
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 800.372722909
- iteration: 275
  cost: 1.0722399950027466
  grad_norm: 2.827378749847412
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 802.7221445260002
- iteration: 276
  cost: 1.0675790309906006
  grad_norm: 0.42200058698654175
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 805.2688341950002
- iteration: 277
  cost: 1.137274980545044
  grad_norm: 0.3917306065559387
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 808.1910863749999
- iteration: 278
  cost: 1.03245210647583
  grad_norm: 2.0324923992156982
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 810.5438834900001
- iteration: 279
  cost: 1.0474377870559692
  grad_norm: 0.836757242679596
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 813.1212278920002
- iteration: 280
  cost: 1.0514771938323975
  grad_norm: 0.3811190724372864
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 815.828232754
- iteration: 281
  cost: 1.1162846088409424
  grad_norm: 0.7463707327842712
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 817.8997190650002
- iteration: 282
  cost: 1.0681949853897095
  grad_norm: 1.0214039087295532
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 820.5604454590002
- iteration: 283
  cost: 1.093342661857605
  grad_norm: 5.267512798309326
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 823.5356175900001
- iteration: 284
  cost: 1.0593606233596802
  grad_norm: 4.463450908660889
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 826.378970583
- iteration: 285
  cost: 1.0959805250167847
  grad_norm: 18.82473373413086
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 828.940478338
- iteration: 286
  cost: 1.0337809324264526
  grad_norm: 29.276296615600586
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 830.9007869659999
- iteration: 287
  cost: 1.1061947345733643
  grad_norm: 1.7460654973983765
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 833.029072453
- iteration: 288
  cost: 1.1390533447265625
  grad_norm: 0.8684855103492737
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 834.9969242550001
- iteration: 289
  cost: 1.081382155418396
  grad_norm: 0.42417699098587036
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 837.202402509
- iteration: 290
  cost: 1.0650404691696167
  grad_norm: 0.8515345454216003
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 839.4767029630002
- iteration: 291
  cost: 1.1832712888717651
  grad_norm: 0.9552432894706726
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 842.1515512370001
- iteration: 292
  cost: 1.030395269393921
  grad_norm: 0.531996488571167
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 844.6421577230003
- iteration: 293
  cost: 1.095868706703186
  grad_norm: 0.878854513168335
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 846.9285650090001
- iteration: 294
  cost: 1.0302966833114624
  grad_norm: 0.7185038924217224
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 849.7102170850003
- iteration: 295
  cost: 1.1009577512741089
  grad_norm: 0.4582606554031372
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 852.6148365200002
- iteration: 296
  cost: 1.0076820850372314
  grad_norm: 0.8235569000244141
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 854.821696685
- iteration: 297
  cost: 1.139481782913208
  grad_norm: 3.3325448036193848
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 856.920742233
- iteration: 298
  cost: 1.0096231698989868
  grad_norm: 0.4842146933078766
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 859.7537829490002
- iteration: 299
  cost: 1.0421117544174194
  grad_norm: 1.4649797677993774
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 861.6426495240003
- iteration: 300
  cost: 1.038818359375
  grad_norm: 0.777826189994812
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 863.7629429640001
- iteration: 301
  cost: 1.0489729642868042
  grad_norm: 5.58963680267334
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 866.0320584260003
- iteration: 302
  cost: 1.0511400699615479
  grad_norm: 1.0049632787704468
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 868.6032602390001
- iteration: 303
  cost: 1.1034369468688965
  grad_norm: 0.5360841751098633
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 870.9979961960003
- iteration: 304
  cost: 1.1067416667938232
  grad_norm: 1.0079478025436401
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 873.4430936970002
- iteration: 305
  cost: 1.0419371128082275
  grad_norm: 0.6217975616455078
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 876.3941465810003
- iteration: 306
  cost: 1.0308994054794312
  grad_norm: 3.741509437561035
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 879.4752101419999
- iteration: 307
  cost: 1.0409942865371704
  grad_norm: 0.6396529674530029
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 882.3058649550003
- iteration: 308
  cost: 1.0742621421813965
  grad_norm: 0.33288371562957764
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 884.9948194399999
- iteration: 309
  cost: 1.0421955585479736
  grad_norm: 1.3866112232208252
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 887.22940883
- iteration: 310
  cost: 0.9987740516662598
  grad_norm: 0.6624295115470886
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 889.2406386120001
- iteration: 311
  cost: 1.0792497396469116
  grad_norm: 1.0995618104934692
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 891.8415343460001
- iteration: 312
  cost: 1.1150490045547485
  grad_norm: 0.6639938950538635
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 894.8261714949999
- iteration: 313
  cost: 1.115625262260437
  grad_norm: 1.4187017679214478
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 896.9182583639999
- iteration: 314
  cost: 1.0258702039718628
  grad_norm: 36.625362396240234
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 898.9868288880002
- iteration: 315
  cost: 1.1184149980545044
  grad_norm: 29.276290893554688
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 901.2895041380002
- iteration: 316
  cost: 1.151241660118103
  grad_norm: 2.7020366191864014
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 903.598117904
- iteration: 317
  cost: 1.0972079038619995
  grad_norm: 1.7545783519744873
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 905.8494575039999
- iteration: 318
  cost: 1.1544151306152344
  grad_norm: 6.0202317237854
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 908.7807686800002
- iteration: 319
  cost: 1.1527562141418457
  grad_norm: 9.712485313415527
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 911.174751174
- iteration: 320
  cost: 1.1113191843032837
  grad_norm: 1.70088529586792
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 913.1724570260003
- iteration: 321
  cost: 1.0692291259765625
  grad_norm: 3.3519132137298584
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 915.423883599
- iteration: 322
  cost: 1.0619739294052124
  grad_norm: 1.1679517030715942
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 917.8230540200002
- iteration: 323
  cost: 1.1096552610397339
  grad_norm: 2.3252124786376953
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 919.6903975770001
- iteration: 324
  cost: 1.1605967283248901
  grad_norm: 0.8023377060890198
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 922.5255905980002
- iteration: 325
  cost: 1.0578491687774658
  grad_norm: 0.9920089244842529
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 925.5285449450002
- iteration: 326
  cost: 1.1393166780471802
  grad_norm: 1.0281916856765747
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 928.3177714630001
- iteration: 327
  cost: 1.0384526252746582
  grad_norm: 2.3311192989349365
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 930.911279935
- iteration: 328
  cost: 0.9873414635658264
  grad_norm: 1.3522734642028809
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 933.9244768080002
- iteration: 329
  cost: 1.1247799396514893
  grad_norm: 1.5263190269470215
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 936.957921277
- iteration: 330
  cost: 1.078003168106079
  grad_norm: 0.7162378430366516
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 939.7278827610003
- iteration: 331
  cost: 1.0406219959259033
  grad_norm: 1.4545706510543823
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 942.594664576
- iteration: 332
  cost: 1.0389071702957153
  grad_norm: 1.1578279733657837
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 945.7483893570002
- iteration: 333
  cost: 1.1130326986312866
  grad_norm: 0.5144945383071899
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 948.8597958549999
- iteration: 334
  cost: 1.0678722858428955
  grad_norm: 0.636157751083374
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 951.925243525
- iteration: 335
  cost: 1.0928455591201782
  grad_norm: 1.351845383644104
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 955.195957717
- iteration: 336
  cost: 1.0543605089187622
  grad_norm: 2.544384241104126
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 958.515410861
- iteration: 337
  cost: 1.086334228515625
  grad_norm: 1.1890387535095215
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 961.575932193
- iteration: 338
  cost: 1.0514975786209106
  grad_norm: 0.7097607254981995
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 964.437567427
- iteration: 339
  cost: 1.007348895072937
  grad_norm: 0.9487237930297852
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 967.270437743
- iteration: 340
  cost: 1.0580483675003052
  grad_norm: 1.1200743913650513
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 970.589275754
- iteration: 341
  cost: 1.1413309574127197
  grad_norm: 1.0714746713638306
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 973.4931822620001
- iteration: 342
  cost: 0.9871958494186401
  grad_norm: 0.31385350227355957
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 976.9183138870003
- iteration: 343
  cost: 0.9839396476745605
  grad_norm: 0.44894924759864807
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 979.9367075539999
- iteration: 344
  cost: 1.1055924892425537
  grad_norm: 2.066333055496216
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 982.7751890530003
- iteration: 345
  cost: 1.047423243522644
  grad_norm: 1.0872712135314941
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 985.5139929219999
- iteration: 346
  cost: 1.03763747215271
  grad_norm: 22.42911148071289
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 988.8443995850002
- iteration: 347
  cost: 1.0464987754821777
  grad_norm: 0.6977441906929016
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 992.2476844040002
- iteration: 348
  cost: 1.0816441774368286
  grad_norm: 52.2785758972168
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 995.3423084730002
- iteration: 349
  cost: 1.0735783576965332
  grad_norm: 1.8456571102142334
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 998.346949793
- iteration: 350
  cost: 1.0590871572494507
  grad_norm: 1.5849785804748535
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1001.6480693480003
- iteration: 351
  cost: 1.1155617237091064
  grad_norm: 0.5513820052146912
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1004.929876741
- iteration: 352
  cost: 1.1112024784088135
  grad_norm: 0.495026558637619
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1008.0878990410001
- iteration: 353
  cost: 1.099111557006836
  grad_norm: 0.8726329207420349
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1011.0597484909999
- iteration: 354
  cost: 1.0099995136260986
  grad_norm: 0.18368680775165558
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 1013.5747759400001
- iteration: 355
  cost: 1.027669072151184
  grad_norm: 0.7193556427955627
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1016.53628398
- iteration: 356
  cost: 1.0384345054626465
  grad_norm: 1.582040786743164
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1019.5737152649999
- iteration: 357
  cost: 1.0260670185089111
  grad_norm: 1.9508411884307861
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1023.035601049
- iteration: 358
  cost: 1.0325013399124146
  grad_norm: 6.2031049728393555
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1025.968010053
- iteration: 359
  cost: 1.1096118688583374
  grad_norm: 5.732870578765869
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1029.2489865780003
- iteration: 360
  cost: 1.0055915117263794
  grad_norm: 0.6901965737342834
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1033.279440662
- iteration: 361
  cost: 1.1164286136627197
  grad_norm: 0.9351662993431091
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1037.0140197720002
- iteration: 362
  cost: 1.181822419166565
  grad_norm: 1.047613501548767
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1040.326644271
- iteration: 363
  cost: 0.987377405166626
  grad_norm: 1.6062421798706055
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1043.3799941860002
- iteration: 364
  cost: 1.0652308464050293
  grad_norm: 1.9006551504135132
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1046.3228046240001
- iteration: 365
  cost: 1.0188497304916382
  grad_norm: 0.8744657635688782
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1049.6361660350003
- iteration: 366
  cost: 1.1221684217453003
  grad_norm: 0.8001937866210938
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1052.655277018
- iteration: 367
  cost: 1.0692620277404785
  grad_norm: 1.2110766172409058
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1055.640853549
- iteration: 368
  cost: 1.1241512298583984
  grad_norm: 7.592082500457764
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1058.541713144
- iteration: 369
  cost: 1.04889976978302
  grad_norm: 1.3679900169372559
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1061.9164259170002
- iteration: 370
  cost: 1.1222662925720215
  grad_norm: 5.608625888824463
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1065.3610788260003
- iteration: 371
  cost: 1.0607595443725586
  grad_norm: 3.582843780517578
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1068.721061147
- iteration: 372
  cost: 1.1300044059753418
  grad_norm: 4.466954231262207
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1072.132447898
- iteration: 373
  cost: 1.0524754524230957
  grad_norm: 2.453167676925659
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1075.6494494110002
- iteration: 374
  cost: 1.0846725702285767
  grad_norm: 3.5982120037078857
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1078.272710322
- iteration: 375
  cost: 1.143660306930542
  grad_norm: 3.4825291633605957
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1080.8687001970002
- iteration: 376
  cost: 0.9749736189842224
  grad_norm: 0.4905717372894287
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1084.1312093430001
- iteration: 377
  cost: 1.0210230350494385
  grad_norm: 0.3200624883174896
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1087.3346392880003
- iteration: 378
  cost: 0.9613027572631836
  grad_norm: 0.44307780265808105
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1090.448451106
- iteration: 379
  cost: 1.0446710586547852
  grad_norm: 0.42592018842697144
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1093.742166298
- iteration: 380
  cost: 1.0979663133621216
  grad_norm: 0.4390430748462677
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1097.311591051
- iteration: 381
  cost: 0.9994706511497498
  grad_norm: 1.1711984872817993
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1100.8005420960003
- iteration: 382
  cost: 0.998084306716919
  grad_norm: 0.7699025869369507
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1104.795359327
- iteration: 383
  cost: 1.12522554397583
  grad_norm: 8.985045433044434
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1108.176807759
- iteration: 384
  cost: 1.106412410736084
  grad_norm: 0.8272582292556763
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1111.5587714389999
- iteration: 385
  cost: 1.0523662567138672
  grad_norm: 0.5791615843772888
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1114.7065684540003
- iteration: 386
  cost: 1.1197361946105957
  grad_norm: 0.8018553853034973
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1118.2507115610001
- iteration: 387
  cost: 1.0456733703613281
  grad_norm: 0.884080171585083
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1121.4472303870002
- iteration: 388
  cost: 1.0545512437820435
  grad_norm: 0.39026421308517456
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1124.622418674
- iteration: 389
  cost: 1.0235236883163452
  grad_norm: 0.512656569480896
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1128.2874211590001
- iteration: 390
  cost: 1.1039280891418457
  grad_norm: 6.876277446746826
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1132.7558368990003
- iteration: 391
  cost: 0.9985418915748596
  grad_norm: 0.35833635926246643
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1138.114203305
- iteration: 392
  cost: 1.0882000923156738
  grad_norm: 0.9939999580383301
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1142.8276400120003
- iteration: 393
  cost: 1.071596384048462
  grad_norm: 0.9364135265350342
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1147.3120342440002
- iteration: 394
  cost: 1.043765902519226
  grad_norm: 0.7689335346221924
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1152.054819764
- iteration: 395
  cost: 1.059678077697754
  grad_norm: 1.2705342769622803
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1157.469428932
- iteration: 396
  cost: 1.0768053531646729
  grad_norm: 0.6954339146614075
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1161.219677644
- iteration: 397
  cost: 1.0697455406188965
  grad_norm: 2.860386848449707
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1163.9099812590002
- iteration: 398
  cost: 1.0276788473129272
  grad_norm: 2.6132028102874756
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1166.204492982
- iteration: 399
  cost: 1.030295729637146
  grad_norm: 15.633376121520996
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1169.3191352180002
- iteration: 400
  cost: 1.0265429019927979
  grad_norm: 4.635228157043457
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1172.946264736
- iteration: 401
  cost: 1.022276520729065
  grad_norm: 3.2430648803710938
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1175.6337744420002
- iteration: 402
  cost: 1.025786280632019
  grad_norm: 9.635270118713379
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1179.493884849
- iteration: 403
  cost: 1.1217668056488037
  grad_norm: 1.258598804473877
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1182.943780299
- iteration: 404
  cost: 1.1280757188796997
  grad_norm: 2.2001919746398926
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1186.9795558620003
- iteration: 405
  cost: 1.0971159934997559
  grad_norm: 7.894556522369385
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1191.3648997220002
- iteration: 406
  cost: 1.113150954246521
  grad_norm: 0.9700841307640076
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1196.2183972110001
- iteration: 407
  cost: 1.1161998510360718
  grad_norm: 0.9909428358078003
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1200.600442285
- iteration: 408
  cost: 1.0746512413024902
  grad_norm: 0.5269594192504883
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1205.073247507
- iteration: 409
  cost: 1.0535262823104858
  grad_norm: 1.0347460508346558
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1208.0140489680002
- iteration: 410
  cost: 1.0499800443649292
  grad_norm: 1.217322826385498
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1210.375853334
- iteration: 411
  cost: 1.051509976387024
  grad_norm: 1.881145715713501
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 1212.6996932310003
- iteration: 412
  cost: 0.9975034594535828
  grad_norm: 1.3516912460327148
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1216.337234742
- iteration: 413
  cost: 1.0151783227920532
  grad_norm: 2.0447895526885986
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1220.79246624
- iteration: 414
  cost: 1.068331003189087
  grad_norm: 0.6614910364151001
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1225.0300056770002
- iteration: 415
  cost: 1.0903809070587158
  grad_norm: 0.7378580570220947
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1229.405459401
- iteration: 416
  cost: 0.9991255402565002
  grad_norm: 0.5017386674880981
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1232.097499513
- iteration: 417
  cost: 1.0198510885238647
  grad_norm: 2.0513856410980225
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1235.7964359970001
- iteration: 418
  cost: 1.071781039237976
  grad_norm: 1.6308246850967407
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1239.4602791080001
- iteration: 419
  cost: 1.0004100799560547
  grad_norm: 4.480221271514893
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1243.052200566
- iteration: 420
  cost: 0.9626388549804688
  grad_norm: 1.8596969842910767
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1246.6961654710003
- iteration: 421
  cost: 1.0251331329345703
  grad_norm: 0.4821213483810425
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1250.100735911
- iteration: 422
  cost: 1.0239989757537842
  grad_norm: 0.6550726890563965
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1252.741399905
- iteration: 423
  cost: 1.0610307455062866
  grad_norm: 0.435686320066452
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1255.280563533
- iteration: 424
  cost: 1.0018759965896606
  grad_norm: 0.7003840804100037
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1257.642949098
- iteration: 425
  cost: 1.0663360357284546
  grad_norm: 0.8161085844039917
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1260.0286601120001
- iteration: 426
  cost: 1.028377652168274
  grad_norm: 0.719550371170044
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1263.043098743
- iteration: 427
  cost: 0.995818018913269
  grad_norm: 1.2963396310806274
  final_below_0.05: 0.09375
  final_below_0.001: 0.0
  seconds: 1264.859946433
- iteration: 428
  cost: 1.0201919078826904
  grad_norm: 0.20574791729450226
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1266.7128918399999
- iteration: 429
  cost: 0.9831311702728271
  grad_norm: 1.2094038724899292
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1269.2251582520003
- iteration: 430
  cost: 0.9881048798561096
  grad_norm: 1.6290520429611206
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 1271.9406299400002
- iteration: 431
  cost: 1.0791095495224
  grad_norm: 4.601424694061279
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1274.7033462990003
- iteration: 432
  cost: 0.9930292367935181
  grad_norm: 0.5654228329658508
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1276.79534849
- iteration: 433
  cost: 0.9695607423782349
  grad_norm: 0.6639373302459717
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1279.17332476
- iteration: 434
  cost: 1.0417059659957886
  grad_norm: 0.3664994537830353
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1282.000930735
- iteration: 435
  cost: 1.0185141563415527
  grad_norm: 0.4653976857662201
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1284.8405221140001
- iteration: 436
  cost: 1.0623167753219604
  grad_norm: 0.610141396522522
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1288.1033696650002
- iteration: 437
  cost: 0.9879209995269775
  grad_norm: 1.8021727800369263
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1290.968115993
- iteration: 438
  cost: 1.0152740478515625
  grad_norm: 1.3007217645645142
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1293.773125306
- iteration: 439
  cost: 1.1142561435699463
  grad_norm: 1.0319823026657104
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1296.769125493
- iteration: 440
  cost: 1.0786323547363281
  grad_norm: 0.9592828750610352
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1299.6616955140003
- iteration: 441
  cost: 1.0487148761749268
  grad_norm: 3.5575857162475586
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1302.7159130560003
- iteration: 442
  cost: 1.09947669506073
  grad_norm: 8.216093063354492
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1306.134113083
- iteration: 443
  cost: 1.0122261047363281
  grad_norm: 0.37187260389328003
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1309.822387405
- iteration: 444
  cost: 1.0287046432495117
  grad_norm: 1.805874228477478
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1312.976247039
- iteration: 445
  cost: 1.146158218383789
  grad_norm: 3.2211287021636963
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1316.0343870360002
- iteration: 446
  cost: 0.9654488563537598
  grad_norm: 0.3721161484718323
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1318.9793644380002
- iteration: 447
  cost: 1.0499927997589111
  grad_norm: 0.6777518391609192
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1322.175352408
- iteration: 448
  cost: 0.9970169067382812
  grad_norm: 0.6175867915153503
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1324.774817348
- iteration: 449
  cost: 1.0355770587921143
  grad_norm: 0.37301546335220337
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1327.805657113
- iteration: 450
  cost: 1.0099008083343506
  grad_norm: 0.44223323464393616
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1331.125332514
- iteration: 451
  cost: 1.1135190725326538
  grad_norm: 0.6437698006629944
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1334.3647741950003
- iteration: 452
  cost: 0.987203061580658
  grad_norm: 2.852634906768799
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1337.936704567
- iteration: 453
  cost: 1.0077768564224243
  grad_norm: 8.518759727478027
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1340.6705760580003
- iteration: 454
  cost: 1.0399073362350464
  grad_norm: 0.9293282628059387
  final_below_0.05: 0.03125
  final_below_0.001: 0.00390625
  seconds: 1343.304652078
- iteration: 455
  cost: 1.0442020893096924
  grad_norm: 0.5239469408988953
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1346.2143030390002
- iteration: 456
  cost: 1.154085636138916
  grad_norm: 10.47409725189209
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1350.267672933
- iteration: 457
  cost: 0.9764278531074524
  grad_norm: 1.699087381362915
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1353.249478102
- iteration: 458
  cost: 0.9920687675476074
  grad_norm: 1.1906510591506958
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1356.2699920650002
- iteration: 459
  cost: 1.049401879310608
  grad_norm: 1.1499910354614258
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1358.674388377
- iteration: 460
  cost: 1.0105482339859009
  grad_norm: 0.6264246106147766
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1361.281055983
- iteration: 461
  cost: 1.0118684768676758
  grad_norm: 0.4617142677307129
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1364.5299965060003
- iteration: 462
  cost: 1.1156768798828125
  grad_norm: 0.5759082436561584
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1367.5944054780002
- iteration: 463
  cost: 0.9817119836807251
  grad_norm: 0.4987258315086365
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1370.7553198200003
- iteration: 464
  cost: 1.0893208980560303
  grad_norm: 1.554616093635559
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1373.796242513
- iteration: 465
  cost: 0.9870091080665588
  grad_norm: 0.6730300784111023
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1377.1714690090002
- iteration: 466
  cost: 1.062569260597229
  grad_norm: 2.803558826446533
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1380.2259302870002
- iteration: 467
  cost: 1.0741612911224365
  grad_norm: 3.8696534633636475
  final_below_0.05: 0.09375
  final_below_0.001: 0.0
  seconds: 1383.3091997750003
- iteration: 468
  cost: 1.0060352087020874
  grad_norm: 0.2423776388168335
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1386.2798231470001
- iteration: 469
  cost: 1.1232246160507202
  grad_norm: 0.6564525961875916
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1388.9520556960001
- iteration: 470
  cost: 1.1375418901443481
  grad_norm: 3.674166440963745
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1392.031585011
- iteration: 471
  cost: 1.060070514678955
  grad_norm: 1.2527995109558105
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1394.8442912670002
- iteration: 472
  cost: 1.112349033355713
  grad_norm: 3.2558207511901855
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1397.7096008010003
- iteration: 473
  cost: 1.0909817218780518
  grad_norm: 0.7197852730751038
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1400.7487526130003
- iteration: 474
  cost: 1.0302183628082275
  grad_norm: 0.8333624601364136
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1404.1015093750002
- iteration: 475
  cost: 0.9738835096359253
  grad_norm: 1.0185282230377197
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1407.07824605
- iteration: 476
  cost: 1.1048643589019775
  grad_norm: 0.7980671525001526
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1410.065966872
- iteration: 477
  cost: 1.0070688724517822
  grad_norm: 0.6118259429931641
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1413.504188812
- iteration: 478
  cost: 0.9880474805831909
  grad_norm: 0.6487697958946228
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1417.12423622
- iteration: 479
  cost: 0.9860117435455322
  grad_norm: 0.6496713757514954
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1420.6175662760002
- iteration: 480
  cost: 0.9632862210273743
  grad_norm: 0.7694770097732544
  final_below_0.05: 0.08984375
  final_below_0.001: 0.0
  seconds: 1423.6304561020002
- iteration: 481
  cost: 0.9934577345848083
  grad_norm: 0.5736966729164124
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1426.497977855
- iteration: 482
  cost: 1.0627119541168213
  grad_norm: 0.4886404573917389
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1428.971274473
- iteration: 483
  cost: 1.1252405643463135
  grad_norm: 0.7691285014152527
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1432.1733000039999
- iteration: 484
  cost: 1.0125969648361206
  grad_norm: 0.38111642003059387
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1436.083957845
- iteration: 485
  cost: 0.9389590620994568
  grad_norm: 0.4839107394218445
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1439.304451897
- iteration: 486
  cost: 1.008592963218689
  grad_norm: 0.46562811732292175
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1442.2806761710003
- iteration: 487
  cost: 1.0336703062057495
  grad_norm: 0.5383993983268738
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1445.1316021540001
- iteration: 488
  cost: 1.102209210395813
  grad_norm: 8.118831634521484
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1448.438659464
- iteration: 489
  cost: 0.9838841557502747
  grad_norm: 1.0962095260620117
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1451.676145288
- iteration: 490
  cost: 1.1186212301254272
  grad_norm: 1.564947485923767
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1454.9130277910003
- iteration: 491
  cost: 1.0855664014816284
  grad_norm: 2.41471004486084
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1457.403276466
- iteration: 492
  cost: 0.989091157913208
  grad_norm: 12.85566520690918
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1460.2338082780002
- iteration: 493
  cost: 1.0321900844573975
  grad_norm: 3.1245641708374023
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1462.9962878219999
- iteration: 494
  cost: 0.9891865253448486
  grad_norm: 0.8488833904266357
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1465.7861220100003
- iteration: 495
  cost: 1.0933560132980347
  grad_norm: 1.2075258493423462
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1468.7295121460002
- iteration: 496
  cost: 1.0179961919784546
  grad_norm: 1.318638801574707
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1472.1372563570003
- iteration: 497
  cost: 1.0366989374160767
  grad_norm: 0.3157377243041992
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1475.4790936140002
- iteration: 498
  cost: 1.0951513051986694
  grad_norm: 1.5988043546676636
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1477.8338609940001
- iteration: 499
  cost: 1.0359325408935547
  grad_norm: 0.30892571806907654
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1480.633565821
- iteration: 500
  cost: 1.0315803289413452
  grad_norm: 0.5401907563209534
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1483.7701054480003
- iteration: 501
  cost: 0.9467776417732239
  grad_norm: 0.32703956961631775
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1486.7514169410001
- iteration: 502
  cost: 0.9869773387908936
  grad_norm: 0.25083696842193604
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1489.6790269870003
- iteration: 503
  cost: 1.04538094997406
  grad_norm: 2.856374979019165
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1492.079923375
- iteration: 504
  cost: 0.9992017149925232
  grad_norm: 1.065285086631775
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1495.247766349
- iteration: 505
  cost: 1.0202491283416748
  grad_norm: 0.7363487482070923
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1498.781413235
- iteration: 506
  cost: 1.0114816427230835
  grad_norm: 0.7674292325973511
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1501.44041286
- iteration: 507
  cost: 1.0710619688034058
  grad_norm: 1.3740240335464478
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1504.053506226
- iteration: 508
  cost: 1.055923342704773
  grad_norm: 1.7103843688964844
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1506.560499009
- iteration: 509
  cost: 0.992804765701294
  grad_norm: 0.7584531307220459
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1509.289011591
- iteration: 510
  cost: 0.9733087420463562
  grad_norm: 1.4288127422332764
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1511.9664709910003
- iteration: 511
  cost: 1.0825563669204712
  grad_norm: 0.9595968127250671
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1514.0445548830003
- iteration: 512
  cost: 1.005204677581787
  grad_norm: 2.9196205139160156
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1516.703977452
- iteration: 513
  cost: 1.0615626573562622
  grad_norm: 3.698518753051758
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1518.656575953
- iteration: 514
  cost: 1.0100170373916626
  grad_norm: 13.489301681518555
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1521.739522675
- iteration: 515
  cost: 1.0601402521133423
  grad_norm: 4.822474956512451
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1524.9068232630002
- iteration: 516
  cost: 1.022731900215149
  grad_norm: 8.561603546142578
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1527.3332561350003
- iteration: 517
  cost: 1.0399967432022095
  grad_norm: 5.738313674926758
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1530.175579147
- iteration: 518
  cost: 1.1040233373641968
  grad_norm: 2.192258358001709
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1533.2495166060003
- iteration: 519
  cost: 1.0456629991531372
  grad_norm: 4.1165452003479
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1535.524435239
- iteration: 520
  cost: 1.0587090253829956
  grad_norm: 0.6087952852249146
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1537.5394087610002
- iteration: 521
  cost: 1.0803581476211548
  grad_norm: 1.9342379570007324
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1539.611477344
- iteration: 522
  cost: 1.0592525005340576
  grad_norm: 1.3623138666152954
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1541.5638863490003
- iteration: 523
  cost: 1.0017998218536377
  grad_norm: 0.5051993727684021
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1544.2176033690002
- iteration: 524
  cost: 1.0274556875228882
  grad_norm: 0.758461594581604
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1546.899545796
- iteration: 525
  cost: 1.067925214767456
  grad_norm: 1.2498748302459717
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1549.7552775200002
- iteration: 526
  cost: 1.0675055980682373
  grad_norm: 0.5048471093177795
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1552.681141913
- iteration: 527
  cost: 1.059038758277893
  grad_norm: 0.8249605298042297
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1555.6778135080003
- iteration: 528
  cost: 0.9933357834815979
  grad_norm: 0.9500735402107239
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1558.542567932
- iteration: 529
  cost: 1.025658130645752
  grad_norm: 0.5844333171844482
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 1561.394737867
- iteration: 530
  cost: 1.1190747022628784
  grad_norm: 0.5714358687400818
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1564.2924842950001
- iteration: 531
  cost: 1.124586582183838
  grad_norm: 2.975297212600708
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1567.505403223
- iteration: 532
  cost: 1.0969945192337036
  grad_norm: 1.3090524673461914
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1570.326579211
- iteration: 533
  cost: 1.0115406513214111
  grad_norm: 0.4094449281692505
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1572.980034751
- iteration: 534
  cost: 1.037306785583496
  grad_norm: 1.6698106527328491
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1575.6153274930002
- iteration: 535
  cost: 1.0030289888381958
  grad_norm: 1.2504003047943115
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1578.189589385
- iteration: 536
  cost: 0.961536169052124
  grad_norm: 0.2831968665122986
  final_below_0.05: 0.046875
  final_below_0.001: 0.00390625
  seconds: 1581.266774835
- iteration: 537
  cost: 1.0415396690368652
  grad_norm: 2.709493637084961
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1584.3277538750003
- iteration: 538
  cost: 1.09822416305542
  grad_norm: 1.3866902589797974
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1587.103128109
- iteration: 539
  cost: 1.0449702739715576
  grad_norm: 1.0255873203277588
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1590.1341271830001
- iteration: 540
  cost: 1.1258138418197632
  grad_norm: 4.964183330535889
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1593.2595558850003
- iteration: 541
  cost: 1.0748034715652466
  grad_norm: 0.5603615045547485
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1595.860596089
- iteration: 542
  cost: 1.0034635066986084
  grad_norm: 6.600701332092285
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1598.7603850270002
- iteration: 543
  cost: 1.0745007991790771
  grad_norm: 3.3651609420776367
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1601.647236505
- iteration: 544
  cost: 1.1061606407165527
  grad_norm: 5.842809200286865
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1604.8393539070003
- iteration: 545
  cost: 1.0052601099014282
  grad_norm: 4.567095756530762
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1608.0837528840002
- iteration: 546
  cost: 1.0371809005737305
  grad_norm: 1.139121651649475
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1611.2632358350002
- iteration: 547
  cost: 1.0204192399978638
  grad_norm: 1.0751553773880005
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1614.5824695280003
- iteration: 548
  cost: 1.0747672319412231
  grad_norm: 0.7300201654434204
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1617.8408825330002
- iteration: 549
  cost: 0.9795634746551514
  grad_norm: 0.9273394346237183
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1621.3063737070001
- iteration: 550
  cost: 1.0440670251846313
  grad_norm: 1.2678529024124146
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1624.83863845
- iteration: 551
  cost: 1.115956425666809
  grad_norm: 0.29043909907341003
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1627.921039029
- iteration: 552
  cost: 0.9977542757987976
  grad_norm: 1.1942065954208374
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1631.0492221560003
- iteration: 553
  cost: 1.0363993644714355
  grad_norm: 0.3902277946472168
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1634.677102531
- iteration: 554
  cost: 1.0354450941085815
  grad_norm: 0.5465334057807922
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1637.9113123420002
- iteration: 555
  cost: 1.117427945137024
  grad_norm: 3.151901960372925
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1640.7330709130001
- iteration: 556
  cost: 0.9777100682258606
  grad_norm: 2.077144145965576
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1644.220343029
- iteration: 557
  cost: 1.1072876453399658
  grad_norm: 0.45291033387184143
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1647.1358133010003
- iteration: 558
  cost: 1.0801411867141724
  grad_norm: 0.8685104250907898
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1650.3035726990001
- iteration: 559
  cost: 1.0629907846450806
  grad_norm: 1.090828537940979
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1653.5118117820002
- iteration: 560
  cost: 1.0462188720703125
  grad_norm: 3.4673140048980713
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1656.9616322410002
- iteration: 561
  cost: 1.141979455947876
  grad_norm: 3.1011908054351807
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1660.569738007
- iteration: 562
  cost: 0.9895844459533691
  grad_norm: 1.0643069744110107
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1664.111486574
- iteration: 563
  cost: 1.0444711446762085
  grad_norm: 2.1019766330718994
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1667.5159981730003
- iteration: 564
  cost: 1.0195949077606201
  grad_norm: 1.2753971815109253
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1670.4590344150001
- iteration: 565
  cost: 1.0416979789733887
  grad_norm: 0.46327343583106995
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1673.9801125620002
- iteration: 566
  cost: 1.056412935256958
  grad_norm: 0.7002357840538025
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1677.4456167910002
- iteration: 567
  cost: 1.071993112564087
  grad_norm: 1.2809419631958008
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1680.817633618
- iteration: 568
  cost: 1.0188995599746704
  grad_norm: 2.572871685028076
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 1684.2500662930001
- iteration: 569
  cost: 1.0286118984222412
  grad_norm: 1.306335687637329
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1688.128237497
- iteration: 570
  cost: 0.9902236461639404
  grad_norm: 7.6848978996276855
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1691.7695501400003
- iteration: 571
  cost: 1.081802248954773
  grad_norm: 0.17531567811965942
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1695.2756922999997
- iteration: 572
  cost: 1.1045955419540405
  grad_norm: 0.7178824543952942
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1698.319778434
- iteration: 573
  cost: 1.1374177932739258
  grad_norm: 0.762718915939331
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1701.6846752009997
- iteration: 574
  cost: 1.0385245084762573
  grad_norm: 0.5813599228858948
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1704.9876810430005
- iteration: 575
  cost: 0.9849961996078491
  grad_norm: 0.8639100193977356
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1708.1356425579997
- iteration: 576
  cost: 0.963760495185852
  grad_norm: 0.33478260040283203
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1711.2915541789998
- iteration: 577
  cost: 1.0726430416107178
  grad_norm: 0.28678885102272034
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1714.1746303480004
- iteration: 578
  cost: 1.044700264930725
  grad_norm: 1.1905776262283325
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1717.085772945
- iteration: 579
  cost: 1.0363267660140991
  grad_norm: 0.8728398680686951
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1720.2804293990002
- iteration: 580
  cost: 1.0910859107971191
  grad_norm: 0.3426612913608551
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1723.8826604180003
- iteration: 581
  cost: 1.1264609098434448
  grad_norm: 0.6865728497505188
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1727.3882896659998
- iteration: 582
  cost: 1.0205334424972534
  grad_norm: 2.89762282371521
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1730.6284316709998
- iteration: 583
  cost: 1.08284592628479
  grad_norm: 0.7809919118881226
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1733.7857835040004
- iteration: 584
  cost: 1.0122804641723633
  grad_norm: 2.381756067276001
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1737.2588857190003
- iteration: 585
  cost: 0.9965818524360657
  grad_norm: 0.4251035749912262
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1740.7216257250002
- iteration: 586
  cost: 1.1103659868240356
  grad_norm: 3.80187726020813
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1743.9212929140003
- iteration: 587
  cost: 0.9361732006072998
  grad_norm: 20.621557235717773
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1747.1990858589998
- iteration: 588
  cost: 1.0712716579437256
  grad_norm: 2.881929874420166
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1750.467298259
- iteration: 589
  cost: 1.0664188861846924
  grad_norm: 1.4315744638442993
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1753.8450116290005
- iteration: 590
  cost: 1.1248222589492798
  grad_norm: 1.5735985040664673
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1757.4421955240005
- iteration: 591
  cost: 1.0211398601531982
  grad_norm: 0.6492456197738647
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1760.6887188250003
- iteration: 592
  cost: 1.1164759397506714
  grad_norm: 0.40983226895332336
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1763.6607591230004
- iteration: 593
  cost: 0.9916822910308838
  grad_norm: 0.4343940019607544
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1766.605935769
- iteration: 594
  cost: 1.0341986417770386
  grad_norm: 1.1574406623840332
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1769.8246527390002
- iteration: 595
  cost: 0.9619265198707581
  grad_norm: 0.3446049988269806
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1773.1059176240005
- iteration: 596
  cost: 1.0353691577911377
  grad_norm: 0.7674093842506409
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1776.3217559559998
- iteration: 597
  cost: 0.9830496907234192
  grad_norm: 0.49973687529563904
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1779.3290544689999
- iteration: 598
  cost: 1.0180492401123047
  grad_norm: 0.7199411392211914
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1782.5511188560004
- iteration: 599
  cost: 1.0755887031555176
  grad_norm: 1.1813591718673706
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1785.5192697009998
- iteration: 600
  cost: 1.0510715246200562
  grad_norm: 0.6592634320259094
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1788.5850860520004
- iteration: 601
  cost: 0.9833851456642151
  grad_norm: 0.7908720374107361
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1791.594441401
- iteration: 602
  cost: 1.041326642036438
  grad_norm: 0.925747811794281
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1794.8028150760001
- iteration: 603
  cost: 1.096700668334961
  grad_norm: 0.6749858856201172
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1798.0373950510002
- iteration: 604
  cost: 0.9887337684631348
  grad_norm: 0.3611893653869629
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1801.0434171699999
- iteration: 605
  cost: 0.9783470630645752
  grad_norm: 0.43166279792785645
  final_below_0.05: 0.09765625
  final_below_0.001: 0.0
  seconds: 1804.0345569829997
- iteration: 606
  cost: 1.1203854084014893
  grad_norm: 17.66474723815918
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1807.5384806230004
- iteration: 607
  cost: 1.078242301940918
  grad_norm: 5.671574592590332
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1810.7739424720003
- iteration: 608
  cost: 1.000382661819458
  grad_norm: 0.9850547909736633
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1813.4373410059998
- iteration: 609
  cost: 1.10177481174469
  grad_norm: 0.6883357167243958
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1816.4948492180001
- iteration: 610
  cost: 1.0625853538513184
  grad_norm: 0.44430091977119446
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1819.4992079180001
- iteration: 611
  cost: 0.9857465624809265
  grad_norm: 24.405975341796875
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1822.7954954030001
- iteration: 612
  cost: 1.042811393737793
  grad_norm: 0.7239687442779541
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1826.0443839990003
- iteration: 613
  cost: 1.0480234622955322
  grad_norm: 1.217017650604248
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1829.4265125370002
- iteration: 614
  cost: 1.0732111930847168
  grad_norm: 0.30488526821136475
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1832.556110597
- iteration: 615
  cost: 1.0733742713928223
  grad_norm: 0.4401766061782837
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1835.3475517180004
- iteration: 616
  cost: 1.05059814453125
  grad_norm: 6.763238906860352
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1838.3059201400001
- iteration: 617
  cost: 1.010730266571045
  grad_norm: 2.879169225692749
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1841.236222515
- iteration: 618
  cost: 0.9616723656654358
  grad_norm: 0.5509791374206543
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1844.5799655350002
- iteration: 619
  cost: 1.0825217962265015
  grad_norm: 0.8532441258430481
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1847.571413746
- iteration: 620
  cost: 0.9904788136482239
  grad_norm: 0.6650803089141846
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1851.2384672560001
- iteration: 621
  cost: 0.9928731322288513
  grad_norm: 0.25245577096939087
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1854.599101189
- iteration: 622
  cost: 1.0837210416793823
  grad_norm: 2.6552188396453857
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1857.7355342359997
- iteration: 623
  cost: 1.0193045139312744
  grad_norm: 0.3925124406814575
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1860.8030368990003
- iteration: 624
  cost: 0.9969469308853149
  grad_norm: 7.488562107086182
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1863.206092546
- iteration: 625
  cost: 0.9954696297645569
  grad_norm: 0.9845890998840332
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1865.8745016860003
- iteration: 626
  cost: 1.0348126888275146
  grad_norm: 0.33023324608802795
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1868.8846495819998
- iteration: 627
  cost: 1.063474178314209
  grad_norm: 0.7985665202140808
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1872.0873759770002
- iteration: 628
  cost: 1.054705023765564
  grad_norm: 7.305426597595215
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1874.9721511819998
- iteration: 629
  cost: 1.0536803007125854
  grad_norm: 1.114794135093689
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1877.7422120219999
- iteration: 630
  cost: 0.9612478017807007
  grad_norm: 0.6937071681022644
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1879.7595387370002
- iteration: 631
  cost: 1.0738608837127686
  grad_norm: 1.6575015783309937
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1881.7925671740004
- iteration: 632
  cost: 1.0210041999816895
  grad_norm: 0.3723367750644684
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1885.076153172
- iteration: 633
  cost: 0.9962133765220642
  grad_norm: 0.9502907991409302
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1888.659804682
- iteration: 634
  cost: 1.0308308601379395
  grad_norm: 0.401388019323349
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1892.33238737
- iteration: 635
  cost: 0.9908460378646851
  grad_norm: 1.043580174446106
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1895.8516858600005
- iteration: 636
  cost: 1.1084856986999512
  grad_norm: 0.7659093737602234
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1898.7921861570003
- iteration: 637
  cost: 1.0150704383850098
  grad_norm: 0.8565455079078674
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1901.4576494929997
- iteration: 638
  cost: 1.0366086959838867
  grad_norm: 0.7812060117721558
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 1904.1428546380002
- iteration: 639
  cost: 1.138105869293213
  grad_norm: 2.311149835586548
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1906.955749228
- iteration: 640
  cost: 1.0115232467651367
  grad_norm: 2.2715134620666504
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1909.5375167029997
- iteration: 641
  cost: 1.050430417060852
  grad_norm: 0.26466161012649536
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1912.3443144900002
- iteration: 642
  cost: 1.0375707149505615
  grad_norm: 0.6421523094177246
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1915.429701829
- iteration: 643
  cost: 0.9717655181884766
  grad_norm: 0.9739280343055725
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 1918.1855700960004
- iteration: 644
  cost: 1.0475906133651733
  grad_norm: 0.46497842669487
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1920.7775607419999
- iteration: 645
  cost: 0.9904099702835083
  grad_norm: 1.5440270900726318
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1923.6526320909998
- iteration: 646
  cost: 1.0617798566818237
  grad_norm: 0.46518078446388245
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 1926.8208345190005
- iteration: 647
  cost: 1.0935561656951904
  grad_norm: 0.29414641857147217
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1929.8312176360005
- iteration: 648
  cost: 1.034424066543579
  grad_norm: 0.7748860716819763
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1932.6496410720001
- iteration: 649
  cost: 1.049228549003601
  grad_norm: 0.5171436071395874
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1935.640833644
- iteration: 650
  cost: 1.054357886314392
  grad_norm: 1.0617231130599976
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 1939.3374123080002
- iteration: 651
  cost: 1.015419363975525
  grad_norm: 6.416032314300537
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1942.4898638109999
- iteration: 652
  cost: 0.9890045523643494
  grad_norm: 0.26921743154525757
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1945.7888564880004
- iteration: 653
  cost: 1.0405693054199219
  grad_norm: 2.599226236343384
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1948.9999774549997
- iteration: 654
  cost: 1.0519332885742188
  grad_norm: 6.208056449890137
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1952.1360811639997
- iteration: 655
  cost: 1.062258005142212
  grad_norm: 4.981871604919434
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1955.5274397600006
- iteration: 656
  cost: 1.0521845817565918
  grad_norm: 3.16157603263855
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1958.7327520039998
- iteration: 657
  cost: 1.0380890369415283
  grad_norm: 11.725667953491211
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1962.212828027
- iteration: 658
  cost: 1.1069170236587524
  grad_norm: 1.2732980251312256
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1965.4518960579999
- iteration: 659
  cost: 1.0160213708877563
  grad_norm: 1.0837370157241821
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1968.7959965380005
- iteration: 660
  cost: 1.0533134937286377
  grad_norm: 8.575338363647461
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1971.7075694530004
- iteration: 661
  cost: 1.0409297943115234
  grad_norm: 0.416845440864563
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1974.710180475
- iteration: 662
  cost: 0.9818536639213562
  grad_norm: 0.6200719475746155
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1977.8176590390003
- iteration: 663
  cost: 1.0159529447555542
  grad_norm: 0.6350285410881042
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1980.666181304
- iteration: 664
  cost: 1.0051127672195435
  grad_norm: 0.799834132194519
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1983.7658650510002
- iteration: 665
  cost: 1.0744937658309937
  grad_norm: 1.180364727973938
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1986.6181969110003
- iteration: 666
  cost: 1.0013731718063354
  grad_norm: 1.6362324953079224
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1989.9392767549998
- iteration: 667
  cost: 1.0054978132247925
  grad_norm: 1.6943284273147583
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1994.3089296320004
- iteration: 668
  cost: 1.050990343093872
  grad_norm: 14.874018669128418
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1998.7919748639997
- iteration: 669
  cost: 1.0803792476654053
  grad_norm: 2.096428871154785
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2003.4438379530002
- iteration: 670
  cost: 1.0058460235595703
  grad_norm: 0.6513268351554871
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2008.2761382750004
- iteration: 671
  cost: 1.0146833658218384
  grad_norm: 0.23899665474891663
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2012.774088366
- iteration: 672
  cost: 1.05840003490448
  grad_norm: 0.5086644291877747
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2018.036574834
- iteration: 673
  cost: 1.0452157258987427
  grad_norm: 0.6669827103614807
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2023.0187418759997
- iteration: 674
  cost: 1.112255334854126
  grad_norm: 1.0397517681121826
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2027.0749615740006
- iteration: 675
  cost: 0.9764067530632019
  grad_norm: 0.982541024684906
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2030.2938974449999
- iteration: 676
  cost: 0.9868967533111572
  grad_norm: 0.7814009785652161
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2033.5113656230005
- iteration: 677
  cost: 0.9483810067176819
  grad_norm: 0.511913001537323
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2037.0068362820002
- iteration: 678
  cost: 1.081559419631958
  grad_norm: 0.3587830364704132
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2040.2521801009998
- iteration: 679
  cost: 1.0006260871887207
  grad_norm: 0.5748584270477295
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2043.6653709950006
- iteration: 680
  cost: 1.1366199254989624
  grad_norm: 0.682081401348114
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2046.9844523319998
- iteration: 681
  cost: 0.946999728679657
  grad_norm: 2.4926862716674805
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2050.5170282990002
- iteration: 682
  cost: 1.0116541385650635
  grad_norm: 0.4168877899646759
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2053.8662899270003
- iteration: 683
  cost: 1.058415174484253
  grad_norm: 2.3458375930786133
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2057.225679006
- iteration: 684
  cost: 1.0266228914260864
  grad_norm: 0.4957168698310852
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2060.2602440170003
- iteration: 685
  cost: 1.0441234111785889
  grad_norm: 0.39282870292663574
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2063.505464735
- iteration: 686
  cost: 1.0648137331008911
  grad_norm: 0.437024861574173
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 2066.614193292
- iteration: 687
  cost: 1.0573517084121704
  grad_norm: 1.0986655950546265
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2069.761265659
- iteration: 688
  cost: 1.0514177083969116
  grad_norm: 0.5676333904266357
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2073.129942714
- iteration: 689
  cost: 1.0364348888397217
  grad_norm: 1.1113157272338867
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2076.4120811370003
- iteration: 690
  cost: 1.0090231895446777
  grad_norm: 1.9060559272766113
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2079.8978500250005
- iteration: 691
  cost: 0.9959285259246826
  grad_norm: 0.25976184010505676
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2083.130763385
- iteration: 692
  cost: 1.082065463066101
  grad_norm: 1.467657208442688
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2086.380700416
- iteration: 693
  cost: 1.0491796731948853
  grad_norm: 1.454887866973877
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2089.57554366
- iteration: 694
  cost: 1.0536046028137207
  grad_norm: 1.0975251197814941
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2092.8853269210003
- iteration: 695
  cost: 1.0442601442337036
  grad_norm: 0.4557816684246063
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2096.005379753
- iteration: 696
  cost: 1.0802102088928223
  grad_norm: 0.8354978561401367
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2098.926360869
- iteration: 697
  cost: 1.0824373960494995
  grad_norm: 0.4102839231491089
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2101.8086232220003
- iteration: 698
  cost: 0.9587813019752502
  grad_norm: 1.816519021987915
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2105.051529319
- iteration: 699
  cost: 1.0184601545333862
  grad_norm: 0.5023217797279358
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2108.05794719
- iteration: 700
  cost: 1.0125176906585693
  grad_norm: 1.475261926651001
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 2111.5067140640003
- iteration: 701
  cost: 0.9699363112449646
  grad_norm: 1.3998863697052002
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2114.876806784
- iteration: 702
  cost: 1.0298347473144531
  grad_norm: 0.7528356909751892
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2118.2647734990005
- iteration: 703
  cost: 1.0739079713821411
  grad_norm: 2.7728259563446045
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2121.5258014480005
- iteration: 704
  cost: 1.0903860330581665
  grad_norm: 10.421710968017578
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2124.329906356
- iteration: 705
  cost: 1.0350953340530396
  grad_norm: 1.243546724319458
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2127.2360853150003
- iteration: 706
  cost: 1.02326238155365
  grad_norm: 2.0130770206451416
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2130.099671909
- iteration: 707
  cost: 1.0156861543655396
  grad_norm: 0.7313124537467957
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2133.222176718
- iteration: 708
  cost: 1.002913475036621
  grad_norm: 1.6086251735687256
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2136.4554941260003
- iteration: 709
  cost: 0.9858139157295227
  grad_norm: 0.5342546105384827
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2139.579835279
- iteration: 710
  cost: 1.0359371900558472
  grad_norm: 1.8509001731872559
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2142.603882497
- iteration: 711
  cost: 1.0099546909332275
  grad_norm: 0.45812350511550903
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2145.872401072
- iteration: 712
  cost: 1.015020728111267
  grad_norm: 0.3819837272167206
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2149.008925219
- iteration: 713
  cost: 1.1194664239883423
  grad_norm: 0.7813085913658142
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2151.645780361
- iteration: 714
  cost: 0.956289529800415
  grad_norm: 0.5516201257705688
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2154.494012573
- iteration: 715
  cost: 1.0238696336746216
  grad_norm: 0.30154094099998474
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2157.192550308
- iteration: 716
  cost: 0.8805569410324097
  grad_norm: 0.37884438037872314
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 2160.7288641040004
- iteration: 717
  cost: 1.062700629234314
  grad_norm: 3.015801191329956
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2163.5964419620004
- iteration: 718
  cost: 1.045741319656372
  grad_norm: 0.574209988117218
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2166.2396905530004
- iteration: 719
  cost: 1.015303611755371
  grad_norm: 1.756150484085083
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2169.358164864
- iteration: 720
  cost: 1.0712202787399292
  grad_norm: 0.5666776299476624
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2173.106011422
- iteration: 721
  cost: 1.085186243057251
  grad_norm: 0.5142024159431458
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2176.5752402050002
- iteration: 722
  cost: 1.0256437063217163
  grad_norm: 0.9656110405921936
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2179.450526156
- iteration: 723
  cost: 0.8761994242668152
  grad_norm: 0.8511279225349426
  final_below_0.05: 0.09375
  final_below_0.001: 0.0
  seconds: 2181.3980950160003
- iteration: 724
  cost: 1.013092041015625
  grad_norm: 0.285317987203598
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2183.8284999959997
- iteration: 725
  cost: 0.994927167892456
  grad_norm: 0.5056484341621399
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2186.548252652
- iteration: 726
  cost: 0.9659260511398315
  grad_norm: 0.3042243421077728
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2189.4941961160002
- iteration: 727
  cost: 0.958721399307251
  grad_norm: 24.394073486328125
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2192.3811083480005
- iteration: 728
  cost: 1.0642412900924683
  grad_norm: 0.3970204293727875
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2194.996897328
- iteration: 729
  cost: 1.0201127529144287
  grad_norm: 0.7225098609924316
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2198.109303581
- iteration: 730
  cost: 1.0760226249694824
  grad_norm: 1.9500337839126587
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2201.0341081369997
- iteration: 731
  cost: 1.0554964542388916
  grad_norm: 0.8599600195884705
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2203.775287701
- iteration: 732
  cost: 0.9608891010284424
  grad_norm: 1.60399329662323
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2206.4594277180004
- iteration: 733
  cost: 1.0360523462295532
  grad_norm: 0.8185746669769287
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2210.053936808
- iteration: 734
  cost: 0.9583748579025269
  grad_norm: 0.7737600803375244
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2213.0247645730005
- iteration: 735
  cost: 0.9083005785942078
  grad_norm: 3.5466980934143066
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2216.141568823
- iteration: 736
  cost: 0.9623391032218933
  grad_norm: 0.819789707660675
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2218.9049063560005
- iteration: 737
  cost: 1.0507420301437378
  grad_norm: 3.97485613822937
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2222.079955002
- iteration: 738
  cost: 0.983571469783783
  grad_norm: 6.900409698486328
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2225.2125129329997
- iteration: 739
  cost: 1.0557469129562378
  grad_norm: 2.7701332569122314
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2228.3007580000003
- iteration: 740
  cost: 1.0083370208740234
  grad_norm: 1.1639626026153564
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2231.470660958
- iteration: 741
  cost: 1.1798853874206543
  grad_norm: 1.1021472215652466
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2234.328654664
- iteration: 742
  cost: 0.8789141178131104
  grad_norm: 0.5688497424125671
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2237.683789936
- iteration: 743
  cost: 1.0028589963912964
  grad_norm: 1.3426176309585571
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2240.9329381280004
- iteration: 744
  cost: 1.037197470664978
  grad_norm: 1.0027744770050049
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2244.0712145919997
- iteration: 745
  cost: 0.9473738074302673
  grad_norm: 1.3588367700576782
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2247.1660567400004
- iteration: 746
  cost: 1.045812726020813
  grad_norm: 5.61683988571167
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2249.9506072100003
- iteration: 747
  cost: 1.167267084121704
  grad_norm: 6.407278537750244
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2252.979860351
- iteration: 748
  cost: 1.158035397529602
  grad_norm: 8.635533332824707
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2255.1880882699998
- iteration: 749
  cost: 1.103676438331604
  grad_norm: 2.964708089828491
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2258.1615100790004
- iteration: 750
  cost: 1.000533103942871
  grad_norm: 1.7066991329193115
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2261.6440728750003
- iteration: 751
  cost: 1.0951454639434814
  grad_norm: 1.2267067432403564
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2264.672662381
- iteration: 752
  cost: 1.0689657926559448
  grad_norm: 3.8795201778411865
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2267.4593193809997
- iteration: 753
  cost: 1.0209541320800781
  grad_norm: 5.779695987701416
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2269.6253286150004
- iteration: 754
  cost: 1.044167160987854
  grad_norm: 1.0705150365829468
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2272.028622539
- iteration: 755
  cost: 1.0443754196166992
  grad_norm: 3.2421107292175293
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2274.9975910069998
- iteration: 756
  cost: 1.0339975357055664
  grad_norm: 0.5989652276039124
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2277.553064097
- iteration: 757
  cost: 1.099449634552002
  grad_norm: 0.5512658357620239
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 2279.776042445
- iteration: 758
  cost: 1.0030810832977295
  grad_norm: 1.0124844312667847
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2282.1998818350003
- iteration: 759
  cost: 0.8869719505310059
  grad_norm: 1.566265344619751
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2284.443655457
- iteration: 760
  cost: 0.9897919297218323
  grad_norm: 0.9445815682411194
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2287.3449911850003
- iteration: 761
  cost: 0.9934080839157104
  grad_norm: 1.0537527799606323
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2289.358843815
- iteration: 762
  cost: 1.0980006456375122
  grad_norm: 1.7734357118606567
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2291.6769968690005
- iteration: 763
  cost: 0.9841008186340332
  grad_norm: 1.5706570148468018
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2293.8312693850003
- iteration: 764
  cost: 0.9305433034896851
  grad_norm: 0.45975902676582336
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2296.549618729
- iteration: 765
  cost: 0.9149518609046936
  grad_norm: 1.0247447490692139
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2298.8103949530005
- iteration: 766
  cost: 1.0546669960021973
  grad_norm: 1.549120545387268
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2301.104697674
- iteration: 767
  cost: 1.0521705150604248
  grad_norm: 0.8758916854858398
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2304.19399721
- iteration: 768
  cost: 1.0125224590301514
  grad_norm: 0.37312474846839905
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2306.8163031000004
- iteration: 769
  cost: 1.0348610877990723
  grad_norm: 1.0572421550750732
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2309.5573002720002
- iteration: 770
  cost: 1.0331193208694458
  grad_norm: 1.004957675933838
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2312.2362946499998
- iteration: 771
  cost: 1.024144172668457
  grad_norm: 0.901905357837677
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2314.982416402
- iteration: 772
  cost: 1.0849668979644775
  grad_norm: 0.4316367208957672
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2317.5101558880006
- iteration: 773
  cost: 1.0558099746704102
  grad_norm: 1.1774452924728394
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2320.6548495240004
- iteration: 774
  cost: 1.0112767219543457
  grad_norm: 0.6827577948570251
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2323.6219173990003
- iteration: 775
  cost: 1.0531895160675049
  grad_norm: 0.8046277761459351
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2326.232281787
- iteration: 776
  cost: 1.044289469718933
  grad_norm: 0.59202641248703
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2328.894790603
- iteration: 777
  cost: 1.0767192840576172
  grad_norm: 1.5485457181930542
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2331.52481128
- iteration: 778
  cost: 1.0255078077316284
  grad_norm: 2.348668336868286
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2334.4739328220003
- iteration: 779
  cost: 1.0415040254592896
  grad_norm: 0.6832946538925171
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2337.1344634489997
- iteration: 780
  cost: 1.0684782266616821
  grad_norm: 1.8832980394363403
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2339.729403806
- iteration: 781
  cost: 1.030083417892456
  grad_norm: 2.3242738246917725
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2342.655335104
- iteration: 782
  cost: 1.0053740739822388
  grad_norm: 1.202513337135315
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2345.84924132
- iteration: 783
  cost: 1.0337047576904297
  grad_norm: 1.2187058925628662
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2348.782670308
- iteration: 784
  cost: 0.9844681620597839
  grad_norm: 0.5946465730667114
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2352.0466096050004
- iteration: 785
  cost: 1.0771125555038452
  grad_norm: 2.4265706539154053
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2354.986329499
- iteration: 786
  cost: 0.9996563196182251
  grad_norm: 0.8626036047935486
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2358.0851991689997
- iteration: 787
  cost: 0.9864417314529419
  grad_norm: 1.3860663175582886
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2361.477191614
- iteration: 788
  cost: 0.9693592190742493
  grad_norm: 0.7029159665107727
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2364.6277920760003
- iteration: 789
  cost: 0.9654320478439331
  grad_norm: 1.0571088790893555
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2367.495352461
- iteration: 790
  cost: 1.0108996629714966
  grad_norm: 1.1116414070129395
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2370.648893988
- iteration: 791
  cost: 0.9614270329475403
  grad_norm: 1.5510644912719727
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2373.453150149
- iteration: 792
  cost: 1.0350019931793213
  grad_norm: 0.44095179438591003
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2376.9841040849997
- iteration: 793
  cost: 1.0569878816604614
  grad_norm: 3.132753372192383
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2380.282009894
- iteration: 794
  cost: 1.0532833337783813
  grad_norm: 3.6256518363952637
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2383.3385630559997
- iteration: 795
  cost: 1.1343259811401367
  grad_norm: 0.759929895401001
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2386.5673453990003
- iteration: 796
  cost: 1.024405837059021
  grad_norm: 2.849154233932495
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2389.8096927200004
- iteration: 797
  cost: 1.0241632461547852
  grad_norm: 0.36099234223365784
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2393.1404811680004
- iteration: 798
  cost: 1.0137673616409302
  grad_norm: 1.3083022832870483
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2396.1658805120005
- iteration: 799
  cost: 0.9975071549415588
  grad_norm: 1.2497003078460693
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2398.906123009
- iteration: 800
  cost: 1.0207332372665405
  grad_norm: 1.6192055940628052
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2401.7481512080003
- iteration: 801
  cost: 1.0729912519454956
  grad_norm: 0.7026589512825012
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2404.715002807
- iteration: 802
  cost: 0.9916122555732727
  grad_norm: 30.53765106201172
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2407.88920753
- iteration: 803
  cost: 0.939004123210907
  grad_norm: 0.7989000082015991
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2411.049931646
- iteration: 804
  cost: 0.9867238998413086
  grad_norm: 51.06015396118164
  final_below_0.05: 0.0546875
  final_below_0.001: 0.00390625
  seconds: 2414.2044795600004
- iteration: 805
  cost: 1.0429015159606934
  grad_norm: 0.7728764414787292
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2416.865909073
- iteration: 806
  cost: 1.023725986480713
  grad_norm: 0.5085580945014954
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2419.69540968
- iteration: 807
  cost: 0.9626241326332092
  grad_norm: 1.0714219808578491
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2422.9073984140005
- iteration: 808
  cost: 0.9802883863449097
  grad_norm: 1.0766581296920776
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2426.1892453810005
- iteration: 809
  cost: 0.9785783886909485
  grad_norm: 0.386356383562088
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2429.720693774
- iteration: 810
  cost: 1.0303195714950562
  grad_norm: 1.114093542098999
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2432.938476462
- iteration: 811
  cost: 1.0360225439071655
  grad_norm: 0.7817089557647705
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2435.6113267700002
- iteration: 812
  cost: 1.056559681892395
  grad_norm: 0.7196786403656006
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2438.5111054179997
- iteration: 813
  cost: 1.0614542961120605
  grad_norm: 2.004310369491577
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2441.036557374
- iteration: 814
  cost: 1.0419236421585083
  grad_norm: 0.3684718906879425
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2443.753508437
- iteration: 815
  cost: 0.9993661642074585
  grad_norm: 0.5290486216545105
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2446.675379702
- iteration: 816
  cost: 1.0876305103302002
  grad_norm: 0.378633052110672
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2449.133022868
- iteration: 817
  cost: 1.0425941944122314
  grad_norm: 0.42810550332069397
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2451.460719216
- iteration: 818
  cost: 1.0051627159118652
  grad_norm: 2.1237549781799316
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2454.6413558700006
- iteration: 819
  cost: 1.0438753366470337
  grad_norm: 1.017099142074585
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2457.363128334
- iteration: 820
  cost: 1.0353583097457886
  grad_norm: 0.9407528638839722
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2459.881413151
- iteration: 821
  cost: 1.0498405694961548
  grad_norm: 0.7913796305656433
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2462.4704489349997
- iteration: 822
  cost: 0.9806352257728577
  grad_norm: 0.9972384572029114
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2465.495713106
- iteration: 823
  cost: 1.0403320789337158
  grad_norm: 0.5118710398674011
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2467.960811301
- iteration: 824
  cost: 0.9334089159965515
  grad_norm: 0.563730776309967
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2470.5640593850003
- iteration: 825
  cost: 1.0137441158294678
  grad_norm: 2.1546425819396973
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2472.6487664260003
- iteration: 826
  cost: 1.0525844097137451
  grad_norm: 2.384922742843628
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2474.5016875789997
- iteration: 827
  cost: 1.0441908836364746
  grad_norm: 0.8021167516708374
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2477.165812485
- iteration: 828
  cost: 0.9916415810585022
  grad_norm: 3.6890084743499756
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2479.8379580010005
- iteration: 829
  cost: 1.0659641027450562
  grad_norm: 1.6380668878555298
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2482.4158342299997
- iteration: 830
  cost: 1.027356743812561
  grad_norm: 2.9870901107788086
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2484.9871153920003
- iteration: 831
  cost: 0.9075007438659668
  grad_norm: 0.8308946490287781
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2487.849614166
- iteration: 832
  cost: 1.0706835985183716
  grad_norm: 0.6348956227302551
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2491.0567840539998
- iteration: 833
  cost: 1.0815634727478027
  grad_norm: 0.9937582015991211
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2493.610662604
- iteration: 834
  cost: 1.0505422353744507
  grad_norm: 0.46748849749565125
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2496.0456874970005
- iteration: 835
  cost: 1.0464729070663452
  grad_norm: 0.5469194650650024
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2499.0815371870003
- iteration: 836
  cost: 1.0569831132888794
  grad_norm: 0.7049804925918579
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2502.129206079
- iteration: 837
  cost: 1.0161558389663696
  grad_norm: 0.9030677676200867
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2505.251351965
- iteration: 838
  cost: 1.0847911834716797
  grad_norm: 0.6038596630096436
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2507.420200363
- iteration: 839
  cost: 0.994627833366394
  grad_norm: 0.5407237410545349
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2509.9383374930003
- iteration: 840
  cost: 0.9609202146530151
  grad_norm: 1.9322943687438965
  final_below_0.05: 0.08984375
  final_below_0.001: 0.0
  seconds: 2513.0965090420004
- iteration: 841
  cost: 1.073578119277954
  grad_norm: 1.018856406211853
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2516.0336857170005
- iteration: 842
  cost: 1.003722906112671
  grad_norm: 0.5027449727058411
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2519.093416898
- iteration: 843
  cost: 0.9985148906707764
  grad_norm: 0.643192708492279
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2521.8091786800005
- iteration: 844
  cost: 0.9724085927009583
  grad_norm: 0.2676747441291809
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2525.0394957420003
- iteration: 845
  cost: 1.0492486953735352
  grad_norm: 0.6127855777740479
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2528.5060394190004
- iteration: 846
  cost: 1.0645661354064941
  grad_norm: 1.5528817176818848
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2531.3909476340004
- iteration: 847
  cost: 1.0093399286270142
  grad_norm: 0.8043116331100464
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2534.6590438660005
- iteration: 848
  cost: 1.0601048469543457
  grad_norm: 1.6673184633255005
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2537.977400123
- iteration: 849
  cost: 0.9976230263710022
  grad_norm: 0.9301244020462036
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2540.898563621
- iteration: 850
  cost: 1.0728405714035034
  grad_norm: 1.5413011312484741
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2544.1456718380005
- iteration: 851
  cost: 1.041467308998108
  grad_norm: 5.117369174957275
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2547.214349875
- iteration: 852
  cost: 0.9811937808990479
  grad_norm: 0.8940731287002563
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2550.143852921
- iteration: 853
  cost: 1.0029557943344116
  grad_norm: 0.6488845348358154
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2552.796506848
- iteration: 854
  cost: 1.0472840070724487
  grad_norm: 1.5210680961608887
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2555.7940650460005
- iteration: 855
  cost: 0.983906090259552
  grad_norm: 2.106184959411621
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2558.6188558720005
- iteration: 856
  cost: 1.0248067378997803
  grad_norm: 1.4884248971939087
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2561.8001236
- iteration: 857
  cost: 1.029878854751587
  grad_norm: 0.7882614731788635
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2564.9567507829997
- iteration: 858
  cost: 1.0389595031738281
  grad_norm: 1.2001794576644897
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2567.9739354330004
- iteration: 859
  cost: 1.0291650295257568
  grad_norm: 1.7848975658416748
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2571.1416355600004
- iteration: 860
  cost: 0.9979575872421265
  grad_norm: 0.5489098429679871
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2574.223271174
- iteration: 861
  cost: 1.056402325630188
  grad_norm: 0.4535387456417084
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2577.4595419300003
- iteration: 862
  cost: 1.0569226741790771
  grad_norm: 0.8226208686828613
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2580.3671032720003
- iteration: 863
  cost: 0.9944047331809998
  grad_norm: 0.45749467611312866
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2582.9884408059997
- iteration: 864
  cost: 1.079111933708191
  grad_norm: 0.3422296345233917
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2585.3775417160005
- iteration: 865
  cost: 0.8924176692962646
  grad_norm: 0.8092273473739624
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2587.935636833
- iteration: 866
  cost: 1.037711501121521
  grad_norm: 2.1420645713806152
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2590.948587674
- iteration: 867
  cost: 0.9668999314308167
  grad_norm: 1.4025452136993408
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2593.258780491
- iteration: 868
  cost: 0.9835253357887268
  grad_norm: 0.7335820198059082
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2596.383784066
- iteration: 869
  cost: 1.063899040222168
  grad_norm: 0.49888893961906433
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2599.4094535960003
- iteration: 870
  cost: 0.9977617859840393
  grad_norm: 5.105453014373779
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2603.0143156700005
- iteration: 871
  cost: 1.0688507556915283
  grad_norm: 0.49761074781417847
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2605.942313443
- iteration: 872
  cost: 1.0166782140731812
  grad_norm: 0.7460022568702698
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2608.825034726
- iteration: 873
  cost: 0.9789594411849976
  grad_norm: 0.37302160263061523
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2611.4213982110005
- iteration: 874
  cost: 1.0273215770721436
  grad_norm: 0.30469492077827454
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2614.681590032
- iteration: 875
  cost: 0.930595874786377
  grad_norm: 0.7934287786483765
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2617.9192154780003
- iteration: 876
  cost: 0.9922892451286316
  grad_norm: 0.5381395816802979
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2621.325336225
- iteration: 877
  cost: 0.9667057991027832
  grad_norm: 0.7306502461433411
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2624.633624072
- iteration: 878
  cost: 1.071434497833252
  grad_norm: 0.36006879806518555
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2627.668009866
- iteration: 879
  cost: 1.0605762004852295
  grad_norm: 0.295528769493103
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2630.9332761220003
- iteration: 880
  cost: 0.9807901978492737
  grad_norm: 0.9524257183074951
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2634.060855998
- iteration: 881
  cost: 1.04868745803833
  grad_norm: 0.4670223593711853
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2637.1352671760005
- iteration: 882
  cost: 1.0692511796951294
  grad_norm: 0.32088515162467957
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2639.7354101769997
- iteration: 883
  cost: 1.0587141513824463
  grad_norm: 0.29677075147628784
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2642.7986705660005
- iteration: 884
  cost: 0.9436637759208679
  grad_norm: 0.49963653087615967
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2645.6268125160004
- iteration: 885
  cost: 1.0456079244613647
  grad_norm: 1.2120500802993774
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2648.7282999649997
- iteration: 886
  cost: 0.9662371277809143
  grad_norm: 1.6390494108200073
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2651.963617173
- iteration: 887
  cost: 0.9819256067276001
  grad_norm: 0.4549899399280548
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2655.2266105260005
- iteration: 888
  cost: 1.0087971687316895
  grad_norm: 0.7846353650093079
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2657.9118623390004
- iteration: 889
  cost: 0.998568058013916
  grad_norm: 3.834975242614746
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2660.4013187689998
- iteration: 890
  cost: 0.9848824739456177
  grad_norm: 1.3472838401794434
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2663.610583715
- iteration: 891
  cost: 1.0373454093933105
  grad_norm: 1.2730681896209717
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2666.5782533580004
- iteration: 892
  cost: 1.052841067314148
  grad_norm: 0.6451424956321716
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2669.3063481260006
- iteration: 893
  cost: 0.9871976375579834
  grad_norm: 1.1587462425231934
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2672.428253291
- iteration: 894
  cost: 1.0556793212890625
  grad_norm: 0.9197914600372314
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2675.554788218
- iteration: 895
  cost: 1.0404144525527954
  grad_norm: 1.1107065677642822
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2678.863455967
- iteration: 896
  cost: 1.0519369840621948
  grad_norm: 0.6918517351150513
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2682.371628815
- iteration: 897
  cost: 0.967846155166626
  grad_norm: 0.9145928025245667
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2685.7421756960002
- iteration: 898
  cost: 1.084853172302246
  grad_norm: 1.2702323198318481
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2689.1487924330004
- iteration: 899
  cost: 0.9985435009002686
  grad_norm: 0.3434719741344452
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2692.4710398059997
- iteration: 900
  cost: 1.0524400472640991
  grad_norm: 0.24177636206150055
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2696.541782247
- iteration: 901
  cost: 0.9872944355010986
  grad_norm: 0.5049104690551758
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2699.870868694
- iteration: 902
  cost: 0.9694024920463562
  grad_norm: 1.6531022787094116
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2703.810874416
- iteration: 903
  cost: 0.9784520268440247
  grad_norm: 0.4826063811779022
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2707.1962008910004
- iteration: 904
  cost: 1.0349177122116089
  grad_norm: 0.41063523292541504
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2711.2359790689998
- iteration: 905
  cost: 1.0091514587402344
  grad_norm: 0.5832810997962952
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2714.3838325200004
- iteration: 906
  cost: 0.9716092348098755
  grad_norm: 0.4944464862346649
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2717.5328243659997
- iteration: 907
  cost: 1.0104316473007202
  grad_norm: 1.524507999420166
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2720.6572829389997
- iteration: 908
  cost: 0.9756348133087158
  grad_norm: 0.6285027861595154
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2724.103244633
- iteration: 909
  cost: 1.064106822013855
  grad_norm: 0.6848909854888916
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2727.731091195
- iteration: 910
  cost: 1.0335668325424194
  grad_norm: 2.569110631942749
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2731.091900888
- iteration: 911
  cost: 1.064306378364563
  grad_norm: 0.9922914505004883
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2734.4150849770003
- iteration: 912
  cost: 0.9581968784332275
  grad_norm: 1.1807979345321655
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2737.8248076480004
- iteration: 913
  cost: 1.134901523590088
  grad_norm: 0.513744592666626
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2741.290970913
- iteration: 914
  cost: 0.9910521507263184
  grad_norm: 1.6176807880401611
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2744.3011770969997
- iteration: 915
  cost: 0.9442285299301147
  grad_norm: 1.4263893365859985
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2747.293562305
- iteration: 916
  cost: 0.9810636043548584
  grad_norm: 0.6332805752754211
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2750.7027338529997
- iteration: 917
  cost: 1.0155093669891357
  grad_norm: 0.7701895833015442
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2753.96143062
- iteration: 918
  cost: 1.0106605291366577
  grad_norm: 1.6415635347366333
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2756.942851588
- iteration: 919
  cost: 0.9635223746299744
  grad_norm: 0.6302276849746704
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2760.259566257
- iteration: 920
  cost: 1.011730432510376
  grad_norm: 1.1274107694625854
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2763.692600671
- iteration: 921
  cost: 1.09172785282135
  grad_norm: 0.6057840585708618
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2767.068862137
- iteration: 922
  cost: 1.0413075685501099
  grad_norm: 1.378914713859558
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2770.767536671
- iteration: 923
  cost: 1.0516542196273804
  grad_norm: 1.5694220066070557
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2774.197279432
- iteration: 924
  cost: 0.9387646913528442
  grad_norm: 1.281207799911499
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2777.420423003
- iteration: 925
  cost: 1.0936108827590942
  grad_norm: 0.4224538505077362
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2780.6544196040004
- iteration: 926
  cost: 0.998976469039917
  grad_norm: 0.2436583936214447
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2784.1170016730002
- iteration: 927
  cost: 0.9715592265129089
  grad_norm: 0.4463339149951935
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2787.274328509
- iteration: 928
  cost: 1.0669008493423462
  grad_norm: 1.0404515266418457
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2790.5700940750003
- iteration: 929
  cost: 1.007318139076233
  grad_norm: 0.902655303478241
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2793.684879259
- iteration: 930
  cost: 1.0167193412780762
  grad_norm: 0.7156888246536255
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2797.1194902790003
- iteration: 931
  cost: 1.0869414806365967
  grad_norm: 3.2493152618408203
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2800.002344562
- iteration: 932
  cost: 0.9700961709022522
  grad_norm: 0.8241719007492065
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2802.952902909
- iteration: 933
  cost: 0.9893699288368225
  grad_norm: 1.1146738529205322
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2806.222781814
- iteration: 934
  cost: 1.046663761138916
  grad_norm: 1.2107768058776855
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2809.295042599
- iteration: 935
  cost: 1.0276721715927124
  grad_norm: 0.8850341439247131
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2812.53465967
- iteration: 936
  cost: 0.9780856370925903
  grad_norm: 0.7782273888587952
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2815.2692205129997
- iteration: 937
  cost: 0.9955176115036011
  grad_norm: 0.8192428350448608
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2818.2349229869997
- iteration: 938
  cost: 0.9398573637008667
  grad_norm: 0.801938533782959
  final_below_0.05: 0.0859375
  final_below_0.001: 0.0
  seconds: 2821.4074932060003
- iteration: 939
  cost: 1.0032392740249634
  grad_norm: 1.4491721391677856
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2824.8409977809997
- iteration: 940
  cost: 1.0927400588989258
  grad_norm: 2.0416972637176514
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2828.012099466
- iteration: 941
  cost: 0.9947621822357178
  grad_norm: 0.477154403924942
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2831.1935066349997
- iteration: 942
  cost: 1.0333751440048218
  grad_norm: 0.6851776242256165
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2833.9869100260003
- iteration: 943
  cost: 0.985342264175415
  grad_norm: 0.5257592797279358
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2837.1886890450005
- iteration: 944
  cost: 1.001233696937561
  grad_norm: 0.4170929789543152
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2839.7774978939997
- iteration: 945
  cost: 0.9815950393676758
  grad_norm: 0.3664725720882416
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2842.7833344950004
- iteration: 946
  cost: 1.0349775552749634
  grad_norm: 0.4707416296005249
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2845.943890425
- iteration: 947
  cost: 1.0108745098114014
  grad_norm: 0.9822537302970886
  final_below_0.05: 0.07421875
  final_below_0.001: 0.00390625
  seconds: 2849.4668188410005
- iteration: 948
  cost: 0.9508923888206482
  grad_norm: 1.6213806867599487
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2852.5996699220004
- iteration: 949
  cost: 1.024262547492981
  grad_norm: 0.9440020322799683
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2855.5096302620004
- iteration: 950
  cost: 0.9989203810691833
  grad_norm: 1.1082333326339722
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2859.1559653020004
- iteration: 951
  cost: 0.9210320115089417
  grad_norm: 0.7382510900497437
  final_below_0.05: 0.09765625
  final_below_0.001: 0.0
  seconds: 2862.526473561
- iteration: 952
  cost: 1.0318169593811035
  grad_norm: 1.7139285802841187
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2865.479025957
- iteration: 953
  cost: 1.0165165662765503
  grad_norm: 0.9353376626968384
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2868.4602008540005
- iteration: 954
  cost: 0.9265859127044678
  grad_norm: 1.0588560104370117
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2871.269350161
- iteration: 955
  cost: 1.0205575227737427
  grad_norm: 3.906290054321289
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2874.172564361
- iteration: 956
  cost: 1.0149933099746704
  grad_norm: 1.1682369709014893
  final_below_0.05: 0.08984375
  final_below_0.001: 0.00390625
  seconds: 2877.2083882630004
- iteration: 957
  cost: 1.0791499614715576
  grad_norm: 17.185544967651367
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2880.30680287
- iteration: 958
  cost: 1.1167649030685425
  grad_norm: 7.466796398162842
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2883.3955291700004
- iteration: 959
  cost: 1.0132417678833008
  grad_norm: 1.5261906385421753
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2886.0712029320002
- iteration: 960
  cost: 1.031799554824829
  grad_norm: 1.2561911344528198
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2889.202347642
- iteration: 961
  cost: 1.0855844020843506
  grad_norm: 1.0898710489273071
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2892.303044118
- iteration: 962
  cost: 0.9830799698829651
  grad_norm: 3.0030341148376465
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2895.222874336
- iteration: 963
  cost: 1.0046722888946533
  grad_norm: 0.41405031085014343
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2898.035036472
- iteration: 964
  cost: 0.9916674494743347
  grad_norm: 1.085411787033081
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2900.837653159
- iteration: 965
  cost: 1.0176888704299927
  grad_norm: 8.661397933959961
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 2903.7954881000005
- iteration: 966
  cost: 0.9928225874900818
  grad_norm: 0.492737352848053
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2906.6708885260005
- iteration: 967
  cost: 0.965092658996582
  grad_norm: 0.5157604813575745
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 2909.550701817
- iteration: 968
  cost: 1.1141610145568848
  grad_norm: 0.8215622305870056
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2912.5708179840003
- iteration: 969
  cost: 0.967252254486084
  grad_norm: 0.4478248059749603
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2916.0746109190004
- iteration: 970
  cost: 0.9951959252357483
  grad_norm: 4.399923324584961
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2918.988719258
- iteration: 971
  cost: 0.9050240516662598
  grad_norm: 0.1701667755842209
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2922.0948034660005
- iteration: 972
  cost: 1.0778740644454956
  grad_norm: 1.1885651350021362
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2925.0085006239997
- iteration: 973
  cost: 1.0867735147476196
  grad_norm: 0.7279986143112183
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2928.844321425
- iteration: 974
  cost: 0.9836655855178833
  grad_norm: 0.39719292521476746
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 2932.2136531570004
- iteration: 975
  cost: 1.0058084726333618
  grad_norm: 0.39063724875450134
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2935.4025887730004
- iteration: 976
  cost: 1.027113914489746
  grad_norm: 0.7231594324111938
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2938.562967201
- iteration: 977
  cost: 1.062303066253662
  grad_norm: 3.166501045227051
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 2941.774145014
- iteration: 978
  cost: 1.0160419940948486
  grad_norm: 1.3688501119613647
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2945.3118867370003
- iteration: 979
  cost: 1.070822834968567
  grad_norm: 0.5998281240463257
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2948.906648321
- iteration: 980
  cost: 0.9775640368461609
  grad_norm: 5.562530517578125
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2952.2016838279997
- iteration: 981
  cost: 1.041864275932312
  grad_norm: 0.8972296714782715
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 2955.32767228
- iteration: 982
  cost: 1.0124218463897705
  grad_norm: 3.414428234100342
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2958.40872466
- iteration: 983
  cost: 1.055550217628479
  grad_norm: 0.3525603413581848
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2961.26484814
- iteration: 984
  cost: 1.0393397808074951
  grad_norm: 0.6775990128517151
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2964.463847176
- iteration: 985
  cost: 0.9447205662727356
  grad_norm: 0.28860557079315186
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 2967.218810587
- iteration: 986
  cost: 0.9483815431594849
  grad_norm: 0.9366337656974792
  final_below_0.05: 0.078125
  final_below_0.001: 0.0
  seconds: 2970.0986867050005
- iteration: 987
  cost: 1.0377219915390015
  grad_norm: 0.7457311749458313
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 2973.0380585760004
- iteration: 988
  cost: 0.981917142868042
  grad_norm: 0.5423346757888794
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 2976.4183950240003
- iteration: 989
  cost: 1.0166698694229126
  grad_norm: 3.751082420349121
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 2979.0099097869997
- iteration: 990
  cost: 0.9066834449768066
  grad_norm: 1.0478674173355103
  final_below_0.05: 0.09375
  final_below_0.001: 0.0
  seconds: 2981.6927532730006
- iteration: 991
  cost: 0.9862223267555237
  grad_norm: 0.38922420144081116
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 2985.109834893
- iteration: 992
  cost: 0.996295690536499
  grad_norm: 1.2812799215316772
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 2988.289164817
- iteration: 993
  cost: 0.9855099320411682
  grad_norm: 9.423108100891113
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 2991.4637193460003
- iteration: 994
  cost: 1.0084720849990845
  grad_norm: 1.1412290334701538
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 2994.5882068440005
- iteration: 995
  cost: 1.0594369173049927
  grad_norm: 1.2849845886230469
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 2997.089976743
- iteration: 996
  cost: 1.0953691005706787
  grad_norm: 0.8266863822937012
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 2999.199597781
- iteration: 997
  cost: 0.9823573231697083
  grad_norm: 8.976799964904785
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 3001.1002134970004
- iteration: 998
  cost: 0.9517183303833008
  grad_norm: 7.706671714782715
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 3003.769081798
- iteration: 999
  cost: 1.0200213193893433
  grad_norm: 9.875809669494629
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3005.92713319
- iteration: 1000
  cost: 1.0743385553359985
  grad_norm: 1.3509150743484497
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3008.4274408870006
- iteration: 1001
  cost: 1.1221473217010498
  grad_norm: 0.9664677381515503
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 3010.6847157660004
- iteration: 1002
  cost: 0.9606505036354065
  grad_norm: 1.0497639179229736
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 3013.172612882
- iteration: 1003
  cost: 0.965154230594635
  grad_norm: 0.4036671817302704
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 3016.2591081890005
- iteration: 1004
  cost: 1.0477604866027832
  grad_norm: 0.9134570956230164
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 3019.5714349299997
- iteration: 1005
  cost: 1.0742946863174438
  grad_norm: 1.819029688835144
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3023.0516953280003
- iteration: 1006
  cost: 0.9891653060913086
  grad_norm: 0.6387378573417664
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 3025.635582909
- iteration: 1007
  cost: 1.036381483078003
  grad_norm: 0.48079797625541687
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 3028.362257705
- iteration: 1008
  cost: 1.0148773193359375
  grad_norm: 0.6769552826881409
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 3031.0162957969997
- iteration: 1009
  cost: 0.9623562097549438
  grad_norm: 1.2004354000091553
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 3034.3986036120004
- iteration: 1010
  cost: 0.9674148559570312
  grad_norm: 0.8221946358680725
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 3038.0125986900002
- iteration: 1011
  cost: 1.001211166381836
  grad_norm: 0.4559876620769501
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 3041.262756676
- iteration: 1012
  cost: 0.9834821224212646
  grad_norm: 0.7795505523681641
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3044.2287951910002
- iteration: 1013
  cost: 1.0604164600372314
  grad_norm: 0.6071820259094238
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3046.34726932
- iteration: 1014
  cost: 0.970954418182373
  grad_norm: 0.8933619260787964
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 3048.388433172
- iteration: 1015
  cost: 1.0129671096801758
  grad_norm: 0.533553957939148
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 3050.337672173
- iteration: 1016
  cost: 1.0090761184692383
  grad_norm: 0.6360062956809998
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3053.33579533
- iteration: 1017
  cost: 0.9556141495704651
  grad_norm: 2.5567867755889893
  final_below_0.05: 0.08203125
  final_below_0.001: 0.0
  seconds: 3056.4065882530003
- iteration: 1018
  cost: 1.03907310962677
  grad_norm: 0.4981810748577118
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3060.0666821330005
- iteration: 1019
  cost: 0.9708564877510071
  grad_norm: 10.217862129211426
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 3062.9513861040004
- iteration: 1020
  cost: 0.9702507853507996
  grad_norm: 3.374363660812378
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3066.229846681
- iteration: 1021
  cost: 1.0702155828475952
  grad_norm: 1.830817461013794
  final_below_0.05: 0.07421875
  final_below_0.001: 0.0
  seconds: 3069.330611415
- iteration: 1022
  cost: 0.9960874915122986
  grad_norm: 1.7287172079086304
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 3072.3639864650004
- iteration: 1023
  cost: 1.0575450658798218
  grad_norm: 0.723900318145752
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3075.193450674
- iteration: 1024
  cost: 0.9116733074188232
  grad_norm: 0.2586868703365326
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 3077.604871036
- iteration: 1025
  cost: 0.9230310320854187
  grad_norm: 1.0987951755523682
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3080.115190437
- iteration: 1026
  cost: 0.9702584743499756
  grad_norm: 0.960166871547699
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3083.4088328320004
- iteration: 1027
  cost: 1.0528841018676758
  grad_norm: 0.641822338104248
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 3086.635680288
- iteration: 1028
  cost: 1.0116565227508545
  grad_norm: 0.39176130294799805
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3089.760619081
- iteration: 1029
  cost: 0.9840576648712158
  grad_norm: 0.45934560894966125
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 3092.7742445370004
- iteration: 1030
  cost: 0.9160007834434509
  grad_norm: 1.2973755598068237
  final_below_0.05: 0.09765625
  final_below_0.001: 0.0
  seconds: 3096.1627563950005
- iteration: 1031
  cost: 1.005884051322937
  grad_norm: 0.3903144896030426
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3099.2657206129998
- iteration: 1032
  cost: 0.9718458652496338
  grad_norm: 14.466455459594727
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3101.897795903
- iteration: 1033
  cost: 1.009919285774231
  grad_norm: 23.150867462158203
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3104.481135536
- iteration: 1034
  cost: 0.9825976490974426
  grad_norm: 0.49365317821502686
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3106.873087723
- iteration: 1035
  cost: 1.0572149753570557
  grad_norm: 0.3503439128398895
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 3109.904581394
- iteration: 1036
  cost: 1.0313347578048706
  grad_norm: 1.9430757761001587
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3113.289683037
- iteration: 1037
  cost: 1.007095456123352
  grad_norm: 0.42458516359329224
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3116.3605000449998
- iteration: 1038
  cost: 1.045539140701294
  grad_norm: 0.46043089032173157
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3119.461381057
- iteration: 1039
  cost: 1.02943754196167
  grad_norm: 0.3835022747516632
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 3122.784050923
- iteration: 1040
  cost: 1.0291776657104492
  grad_norm: 0.6283279657363892
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 3126.13265589
- iteration: 1041
  cost: 0.9713007211685181
  grad_norm: 0.43849238753318787
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 3129.3238222190002
- iteration: 1042
  cost: 0.9845148324966431
  grad_norm: 0.5492616891860962
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 3132.2716353880005
- iteration: 1043
  cost: 0.9941266775131226
  grad_norm: 4.227912902832031
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 3135.4844887030004
- iteration: 1044
  cost: 1.0332640409469604
  grad_norm: 0.5498107075691223
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 3138.2686387920003
- iteration: 1045
  cost: 1.0219768285751343
  grad_norm: 0.668131411075592
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 3141.1845084140004
- iteration: 1046
  cost: 0.946800708770752
  grad_norm: 0.5473595261573792
  final_below_0.05: 0.0703125
  final_below_0.001: 0.0
  seconds: 3144.4457439010002
- iteration: 1047
  cost: 1.0967673063278198
  grad_norm: 2.177222490310669
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 3147.128366774
- iteration: 1048
  cost: 1.0946478843688965
  grad_norm: 0.7571592926979065
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 3150.2699017269997
- iteration: 1049
  cost: 0.9471167325973511
  grad_norm: 1.0253045558929443
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 3153.191093368
