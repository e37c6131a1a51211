- iteration: 0
  cost: 1.045697808265686
  grad_norm: 2.651761293411255
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 3.0755593610001597
- iteration: 1
  cost: 1.0891698598861694
  grad_norm: 0.5888833403587341
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 7.30054642999994
- iteration: 2
  cost: 1.0888729095458984
  grad_norm: 0.7682868242263794
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 10.338685292999799
- iteration: 3
  cost: 1.1995903253555298
  grad_norm: 1.5064617395401
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 14.759425775000182
- iteration: 4
  cost: 1.3118547201156616
  grad_norm: 9.897629737854004
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 18.707259826000154
- iteration: 5
  cost: 1.8448179960250854
  grad_norm: 22.776052474975586
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 21.96685007899987
- iteration: 6
  cost: 1.439521074295044
  grad_norm: 9.80832576751709
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 25.672719424000206
- iteration: 7
  cost: 1.1805400848388672
  grad_norm: 5.361311435699463
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 29.281347188999916
- iteration: 8
  cost: 1.204306960105896
  grad_norm: 5.021223068237305
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 33.04495778599994
- iteration: 9
  cost: 1.1683367490768433
  grad_norm: 1.409096360206604
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 36.62365111899999
- iteration: 10
  cost: 1.2565630674362183
  grad_norm: 1.734543800354004
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 39.46917621500006
- iteration: 11
  cost: 1.2477582693099976
  grad_norm: 1.05990731716156
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 42.13791968199985
- iteration: 12
  cost: 1.2014484405517578
  grad_norm: 1.3459943532943726
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 44.881420358000014
- iteration: 13
  cost: 1.1502002477645874
  grad_norm: 1.118232250213623
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 47.39872821400013
- iteration: 14
  cost: 1.1435555219650269
  grad_norm: 0.9466308951377869
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 49.62311008400002
- iteration: 15
  cost: 1.2343850135803223
  grad_norm: 1.5083856582641602
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 51.54845307599999
- iteration: 16
  cost: 1.219842791557312
  grad_norm: 0.9658432602882385
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 53.4260337579999
- iteration: 17
  cost: 1.1979326009750366
  grad_norm: 0.6916359066963196
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 55.42295411799978
- iteration: 18
  cost: 1.2681407928466797
  grad_norm: 1.4738097190856934
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 58.03712327099993
- iteration: 19
  cost: 1.2008085250854492
  grad_norm: 0.8136613368988037
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 60.14337374900015
- iteration: 20
  cost: 1.2259790897369385
  grad_norm: 1.7855859994888306
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 62.521660752000116
- iteration: 21
  cost: 1.2284173965454102
  grad_norm: 0.8706438541412354
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 65.37934146099997
- iteration: 22
  cost: 1.2153273820877075
  grad_norm: 2.805589437484741
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 68.11592656999983
- iteration: 23
  cost: 1.1842910051345825
  grad_norm: 0.4830862581729889
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 71.09845333200019
- iteration: 24
  cost: 1.144490122795105
  grad_norm: 2.7925984859466553
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 73.82160935899992
- iteration: 25
  cost: 1.2251935005187988
  grad_norm: 1.3182218074798584
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 76.91294525300009
- iteration: 26
  cost: 1.1566754579544067
  grad_norm: 11.653228759765625
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 80.23343040200007
- iteration: 27
  cost: 1.1745069026947021
  grad_norm: 1.1047166585922241
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 83.77722818099983
- iteration: 28
  cost: 1.178063988685608
  grad_norm: 2.487365245819092
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 86.4574504520001
- iteration: 29
  cost: 1.1688028573989868
  grad_norm: 7.723866939544678
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 89.36169972400012
- iteration: 30
  cost: 1.2479701042175293
  grad_norm: 2.3753063678741455
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 92.39297769099994
- iteration: 31
  cost: 1.1362125873565674
  grad_norm: 0.674768328666687
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 95.30223280900009
- iteration: 32
  cost: 1.1720422506332397
  grad_norm: 0.372684508562088
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 98.7819889020002
- iteration: 33
  cost: 1.1356656551361084
  grad_norm: 1.6721967458724976
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 102.26679142700004
- iteration: 34
  cost: 1.1448686122894287
  grad_norm: 1.0468101501464844
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 105.30673564500012
- iteration: 35
  cost: 1.218091607093811
  grad_norm: 0.48190945386886597
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 108.23519374099988
- iteration: 36
  cost: 1.193091869354248
  grad_norm: 1.4121824502944946
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 111.00875094699995
- iteration: 37
  cost: 1.2622143030166626
  grad_norm: 1.5566524267196655
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 114.1455459230001
- iteration: 38
  cost: 1.252811312675476
  grad_norm: 174.22189331054688
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 117.43625817300017
- iteration: 39
  cost: 1.2041095495224
  grad_norm: 1.2644959688186646
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 120.36432323300005
- iteration: 40
  cost: 1.1860430240631104
  grad_norm: 0.9184619188308716
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 123.35045213900003
- iteration: 41
  cost: 1.1682872772216797
  grad_norm: 0.7640741467475891
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 126.86652911800002
- iteration: 42
  cost: 1.191872239112854
  grad_norm: 3.5408475399017334
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 129.82456947499986
- iteration: 43
  cost: 1.223549723625183
  grad_norm: 4.002037525177002
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 132.56676263999998
- iteration: 44
  cost: 1.2593629360198975
  grad_norm: 4.8771748542785645
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 135.3300172280001
- iteration: 45
  cost: 1.2714956998825073
  grad_norm: 24.438892364501953
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 138.04070440499981
- iteration: 46
  cost: 1.2038050889968872
  grad_norm: 29.392738342285156
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 141.07552600600002
- iteration: 47
  cost: 1.2404603958129883
  grad_norm: 3.740379571914673
  final_below_0.05: 0.0390625
  final_below_0.001: 0.00390625
  seconds: 143.84988729999986
- iteration: 48
  cost: 1.2061370611190796
  grad_norm: 4.69075345993042
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 146.39528293400008
- iteration: 49
  cost: 1.2654025554656982
  grad_norm: 9.320080757141113
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 149.71153083699983
- iteration: 50
  cost: 1.2792644500732422
  grad_norm: 6.699459552764893
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 153.0829023350002
- iteration: 51
  cost: 1.2551844120025635
  grad_norm: 32.03248977661133
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 155.90341436800009
- iteration: 52
  cost: 1.2466399669647217
  grad_norm: 0.5618769526481628
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 158.877940588
- iteration: 53
  cost: 1.2392714023590088
  grad_norm: 1.3942924737930298
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 162.27747569599978
- iteration: 54
  cost: 1.1836503744125366
  grad_norm: 1.2191821336746216
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 166.0782958660002
- iteration: 55
  cost: 1.2123632431030273
  grad_norm: 2.6304497718811035
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 169.536928129
- iteration: 56
  cost: 1.249423861503601
  grad_norm: 1.1219125986099243
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 172.86165323800014
- iteration: 57
  cost: 1.252305030822754
  grad_norm: 0.6929459571838379
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 176.0368479079998
- iteration: 58
  cost: 1.2866947650909424
  grad_norm: 0.7574402093887329
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 178.97987983199982
- iteration: 59
  cost: 1.1938667297363281
  grad_norm: 0.9634384512901306
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 182.14051796600006
- iteration: 60
  cost: 1.2160183191299438
  grad_norm: 1.2347086668014526
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 185.38208320000012
- iteration: 61
  cost: 1.2294782400131226
  grad_norm: 1.0010703802108765
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 188.31553405800014
- iteration: 62
  cost: 1.2372196912765503
  grad_norm: 0.5814679265022278
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 191.325961688
- iteration: 63
  cost: 1.2178317308425903
  grad_norm: 0.8261092305183411
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 194.0629673049998
- iteration: 64
  cost: 1.2083277702331543
  grad_norm: 0.42178499698638916
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 197.04196670300007
- iteration: 65
  cost: 1.2429152727127075
  grad_norm: 1.3377736806869507
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 200.163026834
- iteration: 66
  cost: 1.2259416580200195
  grad_norm: 1.04271399974823
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 203.3513756289999
- iteration: 67
  cost: 1.1605452299118042
  grad_norm: 0.30092257261276245
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 206.84423556299998
- iteration: 68
  cost: 1.2165449857711792
  grad_norm: 4.682143688201904
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 210.05871942600015
- iteration: 69
  cost: 1.1882466077804565
  grad_norm: 9.226061820983887
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 213.2202268699998
- iteration: 70
  cost: 1.2406439781188965
  grad_norm: 5.154812335968018
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 216.2956189470001
- iteration: 71
  cost: 1.295898199081421
  grad_norm: 3.058025360107422
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 219.18490264599995
- iteration: 72
  cost: 1.2265284061431885
  grad_norm: 2.5529637336730957
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 222.794434465
- iteration: 73
  cost: 1.2113420963287354
  grad_norm: 2.5571813583374023
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 226.0075250650002
- iteration: 74
  cost: 1.214577317237854
  grad_norm: 1.3891280889511108
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 229.7794473680001
- iteration: 75
  cost: 1.1867249011993408
  grad_norm: 0.7620341777801514
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 233.03529754800002
- iteration: 76
  cost: 1.2010241746902466
  grad_norm: 13.744341850280762
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 236.7138398410002
- iteration: 77
  cost: 1.2118101119995117
  grad_norm: 0.40371641516685486
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 240.0165292900001
- iteration: 78
  cost: 1.2529966831207275
  grad_norm: 1.3492714166641235
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 243.41676549300018
- iteration: 79
  cost: 1.1628406047821045
  grad_norm: 0.5739796757698059
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 246.52577095900006
- iteration: 80
  cost: 1.2217836380004883
  grad_norm: 1.1171178817749023
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 250.2590096949998
- iteration: 81
  cost: 1.1452455520629883
  grad_norm: 1.2218215465545654
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 253.4481289559999
- iteration: 82
  cost: 1.1678301095962524
  grad_norm: 0.5258595943450928
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 255.8886468400001
- iteration: 83
  cost: 1.2353484630584717
  grad_norm: 2.970017910003662
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 258.2268059369999
- iteration: 84
  cost: 1.3152722120285034
  grad_norm: 2.0894525051116943
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 260.5714435730001
- iteration: 85
  cost: 1.2080470323562622
  grad_norm: 0.8014159798622131
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 263.72898060199987
- iteration: 86
  cost: 1.2204700708389282
  grad_norm: 0.5818170309066772
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 266.4002068049999
- iteration: 87
  cost: 1.2630674839019775
  grad_norm: 0.3814108669757843
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 268.9337888260002
- iteration: 88
  cost: 1.1945492029190063
  grad_norm: 0.37041565775871277
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 271.687558478
- iteration: 89
  cost: 1.2290469408035278
  grad_norm: 8.0326566696167
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 274.55453155199984
- iteration: 90
  cost: 1.1723079681396484
  grad_norm: 0.4930948317050934
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 277.4533496089998
- iteration: 91
  cost: 1.1557085514068604
  grad_norm: 0.39035147428512573
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 280.44566561700003
- iteration: 92
  cost: 1.2172412872314453
  grad_norm: 2.9205331802368164
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 283.30274670200015
- iteration: 93
  cost: 1.2276833057403564
  grad_norm: 1.0615283250808716
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 286.58300774500003
- iteration: 94
  cost: 1.188370704650879
  grad_norm: 0.3352120816707611
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 289.8942467659999
- iteration: 95
  cost: 1.1677343845367432
  grad_norm: 2.6006522178649902
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 293.171606719
- iteration: 96
  cost: 1.2138378620147705
  grad_norm: 0.4902622103691101
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 295.9408745730002
- iteration: 97
  cost: 1.2320975065231323
  grad_norm: 0.5082689523696899
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 298.42589048599984
- iteration: 98
  cost: 1.2858240604400635
  grad_norm: 1.074689269065857
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 301.9600375189998
- iteration: 99
  cost: 1.1802403926849365
  grad_norm: 0.40836301445961
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 304.6894674109999
- iteration: 100
  cost: 1.1371617317199707
  grad_norm: 0.3997584879398346
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 306.60149535599976
- iteration: 101
  cost: 1.1754010915756226
  grad_norm: 0.3735916018486023
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 309.35063337400015
- iteration: 102
  cost: 1.2172636985778809
  grad_norm: 0.7027835249900818
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 312.4480297619998
- iteration: 103
  cost: 1.2581615447998047
  grad_norm: 1.0558174848556519
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 315.54905310999993
- iteration: 104
  cost: 1.2950011491775513
  grad_norm: 9.69686222076416
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 318.572150167
- iteration: 105
  cost: 1.2521014213562012
  grad_norm: 6.479813575744629
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 321.43201262699995
- iteration: 106
  cost: 1.1942567825317383
  grad_norm: 0.8709708452224731
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 323.6000978840002
- iteration: 107
  cost: 1.2275378704071045
  grad_norm: 1.8998180627822876
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 325.9267683789999
- iteration: 108
  cost: 1.2570401430130005
  grad_norm: 2.958721399307251
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 328.96526065399985
- iteration: 109
  cost: 1.1736416816711426
  grad_norm: 2.3150055408477783
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 331.8686219699998
- iteration: 110
  cost: 1.260733962059021
  grad_norm: 3.902343988418579
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 334.94677305000005
- iteration: 111
  cost: 1.2500265836715698
  grad_norm: 1.3621734380722046
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 337.88864520000016
- iteration: 112
  cost: 1.2257368564605713
  grad_norm: 1.583553433418274
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 340.8153734319999
- iteration: 113
  cost: 1.1986737251281738
  grad_norm: 0.7470590472221375
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 343.2677309259998
- iteration: 114
  cost: 1.182328224182129
  grad_norm: 51.172550201416016
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 345.855542325
- iteration: 115
  cost: 1.2541865110397339
  grad_norm: 1.4870842695236206
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 348.57171987699985
- iteration: 116
  cost: 1.2241227626800537
  grad_norm: 3.0865039825439453
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 351.79984946700006
- iteration: 117
  cost: 1.2315006256103516
  grad_norm: 7.051100254058838
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 354.7338918649998
- iteration: 118
  cost: 1.2466968297958374
  grad_norm: 0.8600510358810425
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 357.70951496099997
- iteration: 119
  cost: 1.3082058429718018
  grad_norm: 6.469547748565674
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 360.6779223479998
- iteration: 120
  cost: 1.239554524421692
  grad_norm: 12.820578575134277
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 363.56295325200017
- iteration: 121
  cost: 1.284095048904419
  grad_norm: 3.969165563583374
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 366.7382039969998
- iteration: 122
  cost: 1.2441084384918213
  grad_norm: 0.4947883188724518
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 369.85867708700016
- iteration: 123
  cost: 1.2486681938171387
  grad_norm: 0.9390811324119568
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 372.577955363
- iteration: 124
  cost: 1.2877370119094849
  grad_norm: 1.0148555040359497
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 375.33630245799986
- iteration: 125
  cost: 1.260764718055725
  grad_norm: 1.109410047531128
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 378.06920687599995
- iteration: 126
  cost: 1.2343398332595825
  grad_norm: 1.0583171844482422
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 381.12712916400005
- iteration: 127
  cost: 1.293243646621704
  grad_norm: 2.0353355407714844
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 383.94341766800017
- iteration: 128
  cost: 1.2650058269500732
  grad_norm: 0.506132960319519
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 386.805518355
- iteration: 129
  cost: 1.2504229545593262
  grad_norm: 0.9034014940261841
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 389.62249303499993
- iteration: 130
  cost: 1.2717719078063965
  grad_norm: 1.4035791158676147
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 393.0310147639998
- iteration: 131
  cost: 1.2896617650985718
  grad_norm: 27.888465881347656
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 395.93031924299976
- iteration: 132
  cost: 1.3181090354919434
  grad_norm: 0.7747474312782288
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 399.09942563699997
- iteration: 133
  cost: 1.263598918914795
  grad_norm: 1.3438658714294434
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 402.082458889
- iteration: 134
  cost: 1.240844488143921
  grad_norm: 33.51122283935547
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 405.0089256609999
- iteration: 135
  cost: 1.2408158779144287
  grad_norm: 1.1517467498779297
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 408.4006213389998
- iteration: 136
  cost: 1.226446270942688
  grad_norm: 1.4382398128509521
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 411.772950952
- iteration: 137
  cost: 1.3057563304901123
  grad_norm: 14.3223876953125
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 414.8510240259998
- iteration: 138
  cost: 1.2919155359268188
  grad_norm: 3.5103869438171387
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 418.3429514019999
- iteration: 139
  cost: 1.282055139541626
  grad_norm: 1.1978380680084229
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 422.11734334599987
- iteration: 140
  cost: 1.3437445163726807
  grad_norm: 2.0913262367248535
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 425.99196717799987
- iteration: 141
  cost: 1.3333146572113037
  grad_norm: 0.3418442904949188
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 429.0351728310002
- iteration: 142
  cost: 1.2594505548477173
  grad_norm: 1.3107876777648926
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 432.08424074699997
- iteration: 143
  cost: 1.2659432888031006
  grad_norm: 1.2760372161865234
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 435.38434251399985
- iteration: 144
  cost: 1.293855905532837
  grad_norm: 1.0101375579833984
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 438.4786781019998
- iteration: 145
  cost: 1.3674975633621216
  grad_norm: 0.8399666547775269
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 441.47805887799996
- iteration: 146
  cost: 1.2632313966751099
  grad_norm: 8.811765670776367
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 444.55942099899994
- iteration: 147
  cost: 1.2768727540969849
  grad_norm: 0.6824922561645508
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 448.041719028
- iteration: 148
  cost: 1.246518611907959
  grad_norm: 6.762479305267334
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 451.41548530599994
- iteration: 149
  cost: 1.2194827795028687
  grad_norm: 1.4922590255737305
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 454.76938267800006
- iteration: 150
  cost: 1.3223598003387451
  grad_norm: 5.678940296173096
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 458.340204911
- iteration: 151
  cost: 1.3355705738067627
  grad_norm: 0.4807593524456024
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 461.7038714209998
- iteration: 152
  cost: 1.2620328664779663
  grad_norm: 2.4029741287231445
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 465.189628526
- iteration: 153
  cost: 1.3114744424819946
  grad_norm: 4.24683141708374
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 468.457974036
- iteration: 154
  cost: 1.2558891773223877
  grad_norm: 2.753990888595581
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 472.09040730900006
- iteration: 155
  cost: 1.3301385641098022
  grad_norm: 3.8222804069519043
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 476.23277307299986
- iteration: 156
  cost: 1.326692819595337
  grad_norm: 0.8451374173164368
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 480.0257410889999
- iteration: 157
  cost: 1.309948444366455
  grad_norm: 3.061631917953491
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 483.20025234700006
- iteration: 158
  cost: 1.266670823097229
  grad_norm: 2.811917781829834
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 486.1604981299997
- iteration: 159
  cost: 1.3384555578231812
  grad_norm: 31.68484878540039
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 489.49766464799995
- iteration: 160
  cost: 1.2031673192977905
  grad_norm: 2.755972146987915
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 492.49145555199993
- iteration: 161
  cost: 1.2383575439453125
  grad_norm: 5.971301555633545
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 495.9337252530004
- iteration: 162
  cost: 1.2149280309677124
  grad_norm: 1.0056123733520508
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 498.9254864309996
- iteration: 163
  cost: 1.2632982730865479
  grad_norm: 0.3010232746601105
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 502.1173225550001
- iteration: 164
  cost: 1.2564986944198608
  grad_norm: 0.8100560307502747
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 504.9741776869996
- iteration: 165
  cost: 1.2827562093734741
  grad_norm: 0.757900595664978
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 508.52097657299964
- iteration: 166
  cost: 1.3064624071121216
  grad_norm: 0.5352595448493958
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 512.0761081250002
- iteration: 167
  cost: 1.315887451171875
  grad_norm: 0.7585854530334473
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 515.409720269
- iteration: 168
  cost: 1.2610911130905151
  grad_norm: 0.9602401256561279
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 518.7837710699996
- iteration: 169
  cost: 1.2056922912597656
  grad_norm: 1.4302210807800293
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 522.130690297
- iteration: 170
  cost: 1.297249674797058
  grad_norm: 0.6076204180717468
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 525.7045521999999
- iteration: 171
  cost: 1.2975841760635376
  grad_norm: 0.4468619227409363
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 528.9551529560003
- iteration: 172
  cost: 1.2342275381088257
  grad_norm: 1.3438445329666138
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 532.4845563339995
- iteration: 173
  cost: 1.2908562421798706
  grad_norm: 0.8809978365898132
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 535.878321663
- iteration: 174
  cost: 1.2708696126937866
  grad_norm: 0.45795711874961853
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 539.5749317460004
- iteration: 175
  cost: 1.271637201309204
  grad_norm: 0.7468386888504028
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 542.7064881180004
- iteration: 176
  cost: 1.2314941883087158
  grad_norm: 0.5225039124488831
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 545.8405327459996
- iteration: 177
  cost: 1.1964503526687622
  grad_norm: 1.1831855773925781
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 548.9998013329996
- iteration: 178
  cost: 1.2614316940307617
  grad_norm: 1.8608125448226929
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 552.029550022
- iteration: 179
  cost: 1.259140133857727
  grad_norm: 4.731831073760986
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 555.6516929489999
- iteration: 180
  cost: 1.2501215934753418
  grad_norm: 1.9873207807540894
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 558.869811517
- iteration: 181
  cost: 1.2783520221710205
  grad_norm: 2.9646823406219482
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 561.9808288160002
- iteration: 182
  cost: 1.271410346031189
  grad_norm: 1.9273900985717773
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 564.8345659099996
- iteration: 183
  cost: 1.2351982593536377
  grad_norm: 1.795128345489502
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 567.9691913469997
- iteration: 184
  cost: 1.2780439853668213
  grad_norm: 1.0696232318878174
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 570.9634789020001
- iteration: 185
  cost: 1.2579913139343262
  grad_norm: 1.5151866674423218
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 574.2764875510002
- iteration: 186
  cost: 1.3217259645462036
  grad_norm: 1.1650261878967285
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 577.609950606
- iteration: 187
  cost: 1.2751460075378418
  grad_norm: 2.5867600440979004
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 581.3775111799996
- iteration: 188
  cost: 1.3977692127227783
  grad_norm: 1.7850042581558228
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 584.5919038210004
- iteration: 189
  cost: 1.3744561672210693
  grad_norm: 6.561742782592773
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 588.4388609240004
- iteration: 190
  cost: 1.3491137027740479
  grad_norm: 14.528657913208008
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 591.521769946
- iteration: 191
  cost: 1.440759539604187
  grad_norm: 5.2514967918396
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 594.5144260119996
- iteration: 192
  cost: 1.3423502445220947
  grad_norm: 1.083936095237732
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 597.8495759489997
- iteration: 193
  cost: 1.3538614511489868
  grad_norm: 1.2796727418899536
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 600.7243380589998
- iteration: 194
  cost: 1.3054293394088745
  grad_norm: 0.9715982675552368
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 604.0163745720001
- iteration: 195
  cost: 1.3357832431793213
  grad_norm: 1.6854491233825684
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 606.9679398669996
- iteration: 196
  cost: 1.3134074211120605
  grad_norm: 4.370227813720703
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 610.001848758
- iteration: 197
  cost: 1.3436836004257202
  grad_norm: 0.6212670803070068
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 613.4702930590001
- iteration: 198
  cost: 1.274062991142273
  grad_norm: 1.2528083324432373
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 616.6081887589999
- iteration: 199
  cost: 1.258938193321228
  grad_norm: 2.6273398399353027
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 619.5524129289997
- iteration: 200
  cost: 1.3228076696395874
  grad_norm: 1.4513185024261475
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 622.6102834499998
- iteration: 201
  cost: 1.2727222442626953
  grad_norm: 1.6883563995361328
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 625.7176078339999
- iteration: 202
  cost: 1.2468149662017822
  grad_norm: 0.46771886944770813
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 628.706154044
- iteration: 203
  cost: 1.3487274646759033
  grad_norm: 0.5531285405158997
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 631.9394675040003
- iteration: 204
  cost: 1.2645961046218872
  grad_norm: 1.1538113355636597
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 634.9807994729999
- iteration: 205
  cost: 1.2527285814285278
  grad_norm: 1.3687809705734253
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 638.180449169
- iteration: 206
  cost: 1.3223227262496948
  grad_norm: 1.3217682838439941
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 641.4071247729999
- iteration: 207
  cost: 1.3008705377578735
  grad_norm: 0.5933289527893066
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 644.517828213
- iteration: 208
  cost: 1.2871822118759155
  grad_norm: 1.0355669260025024
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 647.6682170490003
- iteration: 209
  cost: 1.2510986328125
  grad_norm: 1.3698844909667969
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 650.8245595589997
- iteration: 210
  cost: 1.284720778465271
  grad_norm: 1.0737000703811646
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 653.2939420370003
- iteration: 211
  cost: 1.2707183361053467
  grad_norm: 0.7144888043403625
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 655.9404598880001
- iteration: 212
  cost: 1.275490403175354
  grad_norm: 0.6828798055648804
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 658.7774294110004
- iteration: 213
  cost: 1.2701160907745361
  grad_norm: 2.052224636077881
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 662.132098479
- iteration: 214
  cost: 1.3210437297821045
  grad_norm: 2.5647621154785156
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 664.6188332559996
- iteration: 215
  cost: 1.3082337379455566
  grad_norm: 1.6680713891983032
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 667.7813391119998
- iteration: 216
  cost: 1.3254337310791016
  grad_norm: 0.43447133898735046
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 670.6004296399997
- iteration: 217
  cost: 1.2700647115707397
  grad_norm: 0.8642664551734924
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 673.732309729
- iteration: 218
  cost: 1.2826346158981323
  grad_norm: 0.3092638850212097
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 677.2363079090001
- iteration: 219
  cost: 1.349853277206421
  grad_norm: 0.48253488540649414
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 680.3569414599997
- iteration: 220
  cost: 1.3418371677398682
  grad_norm: 1.1613507270812988
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 683.0820018679997
- iteration: 221
  cost: 1.2927457094192505
  grad_norm: 1.43244206905365
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 685.3446324099996
- iteration: 222
  cost: 1.2768843173980713
  grad_norm: 1.5918742418289185
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 687.9955241520001
- iteration: 223
  cost: 1.2664600610733032
  grad_norm: 0.5725873708724976
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 690.4399916419998
- iteration: 224
  cost: 1.3116486072540283
  grad_norm: 1.1036159992218018
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 693.336481323
- iteration: 225
  cost: 1.3533008098602295
  grad_norm: 0.6251010894775391
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 696.2799455479999
- iteration: 226
  cost: 1.3337174654006958
  grad_norm: 0.3103845715522766
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 699.0785094249995
- iteration: 227
  cost: 1.2871570587158203
  grad_norm: 2.278564214706421
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 702.1980731189997
- iteration: 228
  cost: 1.2572277784347534
  grad_norm: 0.4063873887062073
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 705.5368573120004
- iteration: 229
  cost: 1.2518675327301025
  grad_norm: 14.763566970825195
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 709.0671447269997
- iteration: 230
  cost: 1.2842991352081299
  grad_norm: 0.38382166624069214
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 712.522173503
- iteration: 231
  cost: 1.2302850484848022
  grad_norm: 2.556976795196533
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 715.7346548300002
- iteration: 232
  cost: 1.2180397510528564
  grad_norm: 0.7941907644271851
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 719.1309257470002
- iteration: 233
  cost: 1.2320003509521484
  grad_norm: 0.964051365852356
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 721.8453221890004
- iteration: 234
  cost: 1.2578620910644531
  grad_norm: 1.5829412937164307
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 725.1225625890002
- iteration: 235
  cost: 1.251028299331665
  grad_norm: 0.49941354990005493
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 728.6779840440004
- iteration: 236
  cost: 1.2371718883514404
  grad_norm: 1.3044813871383667
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 731.7525433190003
- iteration: 237
  cost: 1.2122753858566284
  grad_norm: 0.32672014832496643
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 734.9355529530003
- iteration: 238
  cost: 1.3006742000579834
  grad_norm: 0.3960266709327698
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 738.0428130970004
- iteration: 239
  cost: 1.2703853845596313
  grad_norm: 0.46388542652130127
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 741.3261817969997
- iteration: 240
  cost: 1.2606253623962402
  grad_norm: 1.1400030851364136
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 745.2255263139996
- iteration: 241
  cost: 1.3064076900482178
  grad_norm: 0.37769609689712524
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 748.4117549940001
- iteration: 242
  cost: 1.2211039066314697
  grad_norm: 1.2689003944396973
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 751.7642331340003
- iteration: 243
  cost: 1.214831829071045
  grad_norm: 0.5200756192207336
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 755.0159112700003
- iteration: 244
  cost: 1.3072563409805298
  grad_norm: 1.1624200344085693
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 758.5130698450002
- iteration: 245
  cost: 1.2131649255752563
  grad_norm: 1.3393820524215698
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 761.6580968859998
- iteration: 246
  cost: 1.2555315494537354
  grad_norm: 0.581581175327301
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 764.769311946
- iteration: 247
  cost: 1.2867642641067505
  grad_norm: 1.7101401090621948
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 768.0289914559999
- iteration: 248
  cost: 1.2820700407028198
  grad_norm: 0.2237723171710968
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 771.3711348770003
- iteration: 249
  cost: 1.2356339693069458
  grad_norm: 0.5976254343986511
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 774.622825206
- iteration: 250
  cost: 1.2767561674118042
  grad_norm: 0.3427487313747406
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 777.63461448
- iteration: 251
  cost: 1.3112623691558838
  grad_norm: 2.468370199203491
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 781.8535426279996
- iteration: 252
  cost: 1.2726283073425293
  grad_norm: 2.031792163848877
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 785.7052810269997
- iteration: 253
  cost: 1.2701127529144287
  grad_norm: 1.0091384649276733
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 790.4852761900001
- iteration: 254
  cost: 1.2397410869598389
  grad_norm: 0.6480454802513123
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 795.2215154739997
- iteration: 255
  cost: 1.2949638366699219
  grad_norm: 0.19204476475715637
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 800.3316083039999
- iteration: 256
  cost: 1.3589330911636353
  grad_norm: 1.1334818601608276
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 805.1471766920004
- iteration: 257
  cost: 1.2606409788131714
  grad_norm: 1.0796014070510864
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 810.0675597509999
- iteration: 258
  cost: 1.334518551826477
  grad_norm: 1.0538513660430908
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 814.5416591180001
- iteration: 259
  cost: 1.3355159759521484
  grad_norm: 0.5619394779205322
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 817.7073409499999
- iteration: 260
  cost: 1.3739429712295532
  grad_norm: 0.6798114776611328
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 820.5951043690002
- iteration: 261
  cost: 1.3139457702636719
  grad_norm: 0.809661865234375
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 823.8029940759998
- iteration: 262
  cost: 1.3662657737731934
  grad_norm: 0.2872784435749054
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 827.5150464349999
- iteration: 263
  cost: 1.2568529844284058
  grad_norm: 0.7140617966651917
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 830.666175118
- iteration: 264
  cost: 1.3092788457870483
  grad_norm: 0.563477098941803
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 833.8360641190002
- iteration: 265
  cost: 1.250223994255066
  grad_norm: 0.3673499822616577
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 837.131809388
- iteration: 266
  cost: 1.2951351404190063
  grad_norm: 0.34331437945365906
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 840.6865740909998
- iteration: 267
  cost: 1.2535535097122192
  grad_norm: 0.5508182048797607
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 844.1452822769998
- iteration: 268
  cost: 1.2529277801513672
  grad_norm: 1.3178684711456299
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 847.2458759000001
- iteration: 269
  cost: 1.2485029697418213
  grad_norm: 0.4406365156173706
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 850.0541175039998
- iteration: 270
  cost: 1.2751188278198242
  grad_norm: 0.36869242787361145
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 853.1601547749997
- iteration: 271
  cost: 1.2948817014694214
  grad_norm: 1.0078437328338623
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 856.7225900519998
- iteration: 272
  cost: 1.2836235761642456
  grad_norm: 0.49286743998527527
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 859.9701364310004
- iteration: 273
  cost: 1.1749250888824463
  grad_norm: 0.6058622598648071
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 863.143514935
- iteration: 274
  cost: 1.2684812545776367
  grad_norm: 0.7670578956604004
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 866.4602967290002
- iteration: 275
  cost: 1.235062599182129
  grad_norm: 0.6001742482185364
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 869.969455466
- iteration: 276
  cost: 1.3080779314041138
  grad_norm: 0.26454418897628784
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 873.1789831750002
- iteration: 277
  cost: 1.27470064163208
  grad_norm: 0.2472643256187439
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 876.4115966919999
- iteration: 278
  cost: 1.2934973239898682
  grad_norm: 0.799496054649353
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 879.813241977
- iteration: 279
  cost: 1.2987176179885864
  grad_norm: 1.5138658285140991
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 883.1135120899999
- iteration: 280
  cost: 1.289375901222229
  grad_norm: 1.1188666820526123
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 886.7164550850002
- iteration: 281
  cost: 1.2786750793457031
  grad_norm: 1.1117711067199707
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 890.1339727320001
- iteration: 282
  cost: 1.2560677528381348
  grad_norm: 1.002859115600586
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 893.3883765700002
- iteration: 283
  cost: 1.2636617422103882
  grad_norm: 1.6987718343734741
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 896.3753948639996
- iteration: 284
  cost: 1.2845991849899292
  grad_norm: 0.7951663732528687
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 898.997425007
- iteration: 285
  cost: 1.1987833976745605
  grad_norm: 0.5744502544403076
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 902.2541483040004
- iteration: 286
  cost: 1.3077961206436157
  grad_norm: 1.7208976745605469
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 905.470902774
- iteration: 287
  cost: 1.3000646829605103
  grad_norm: 2.0013716220855713
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 908.1666237569998
- iteration: 288
  cost: 1.3177225589752197
  grad_norm: 0.8234744668006897
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 910.7792678710002
- iteration: 289
  cost: 1.2678050994873047
  grad_norm: 1.3521411418914795
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 914.2576305299999
- iteration: 290
  cost: 1.25176203250885
  grad_norm: 0.3935794234275818
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 916.8967350499997
- iteration: 291
  cost: 1.2502104043960571
  grad_norm: 0.47367507219314575
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 919.3578358900004
- iteration: 292
  cost: 1.314292073249817
  grad_norm: 0.4835387170314789
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 923.1108788519996
- iteration: 293
  cost: 1.30419921875
  grad_norm: 1.0145893096923828
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 926.8470970750004
- iteration: 294
  cost: 1.226172685623169
  grad_norm: 0.9595645070075989
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 930.1379623519997
- iteration: 295
  cost: 1.2533742189407349
  grad_norm: 0.5113177299499512
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 933.0168253009997
- iteration: 296
  cost: 1.2622349262237549
  grad_norm: 0.46899107098579407
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 936.2310341780003
- iteration: 297
  cost: 1.2718175649642944
  grad_norm: 1.163425326347351
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 939.1105769710002
- iteration: 298
  cost: 1.2470132112503052
  grad_norm: 0.6063984632492065
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 942.622790767
- iteration: 299
  cost: 1.3166239261627197
  grad_norm: 2.767064332962036
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 945.6209487790002
- iteration: 300
  cost: 1.2975260019302368
  grad_norm: 0.3456164598464966
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 948.5399317889996
- iteration: 301
  cost: 1.3116066455841064
  grad_norm: 1.0379270315170288
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 951.4371510179999
- iteration: 302
  cost: 1.2670081853866577
  grad_norm: 3.093302011489868
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 954.1723498669999
- iteration: 303
  cost: 1.2353137731552124
  grad_norm: 0.7486453652381897
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 957.2579966330004
- iteration: 304
  cost: 1.2856431007385254
  grad_norm: 2.098888397216797
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 960.1961934700003
- iteration: 305
  cost: 1.234544277191162
  grad_norm: 0.8712140321731567
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 963.155937081
- iteration: 306
  cost: 1.2844882011413574
  grad_norm: 7.8457350730896
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 966.2627604050003
- iteration: 307
  cost: 1.2848514318466187
  grad_norm: 1.3298286199569702
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 968.7986538409996
- iteration: 308
  cost: 1.349041223526001
  grad_norm: 1.694692850112915
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 971.4603104990001
- iteration: 309
  cost: 1.2434159517288208
  grad_norm: 2.823333978652954
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 974.0481519940004
- iteration: 310
  cost: 1.3225926160812378
  grad_norm: 1.2791416645050049
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 976.2916372460004
- iteration: 311
  cost: 1.2949031591415405
  grad_norm: 0.4515523314476013
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 979.3597855500002
- iteration: 312
  cost: 1.2388466596603394
  grad_norm: 1.0800284147262573
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 981.8198852619998
- iteration: 313
  cost: 1.2412989139556885
  grad_norm: 1.2104061841964722
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 984.7610412779995
- iteration: 314
  cost: 1.2955063581466675
  grad_norm: 0.3407565653324127
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 987.674137389
- iteration: 315
  cost: 1.2925320863723755
  grad_norm: 0.9815788269042969
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 990.8462314440003
- iteration: 316
  cost: 1.311715841293335
  grad_norm: 0.9512284994125366
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 993.91310067
- iteration: 317
  cost: 1.3201671838760376
  grad_norm: 2.080204963684082
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 997.1267007850001
- iteration: 318
  cost: 1.3218501806259155
  grad_norm: 0.6959809064865112
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1000.1113621000004
- iteration: 319
  cost: 1.2911943197250366
  grad_norm: 2.5000228881835938
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1003.3429190260003
- iteration: 320
  cost: 1.273742437362671
  grad_norm: 2.098496675491333
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1006.3461070109997
- iteration: 321
  cost: 1.3216524124145508
  grad_norm: 0.9321990609169006
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1009.3971216769996
- iteration: 322
  cost: 1.2414828538894653
  grad_norm: 2.3857100009918213
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1012.3892500729999
- iteration: 323
  cost: 1.2930006980895996
  grad_norm: 0.6247585415840149
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1015.3420302759996
- iteration: 324
  cost: 1.2326743602752686
  grad_norm: 1.3706815242767334
  final_below_0.05: 0.0625
  final_below_0.001: 0.0
  seconds: 1018.6211799049997
- iteration: 325
  cost: 1.2822545766830444
  grad_norm: 0.731924295425415
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1021.8865601750003
- iteration: 326
  cost: 1.3212449550628662
  grad_norm: 0.8308200240135193
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1024.7862047219996
- iteration: 327
  cost: 1.2820078134536743
  grad_norm: 1.540866732597351
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1027.7883586179996
- iteration: 328
  cost: 1.2731578350067139
  grad_norm: 8.266200065612793
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1031.3343387900004
- iteration: 329
  cost: 1.3019729852676392
  grad_norm: 9.853334426879883
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1034.5532628680003
- iteration: 330
  cost: 1.3345035314559937
  grad_norm: 0.6530616879463196
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1037.9304772409996
- iteration: 331
  cost: 1.2656735181808472
  grad_norm: 2.6702656745910645
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1041.4081342079999
- iteration: 332
  cost: 1.294014811515808
  grad_norm: 1.1900264024734497
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1044.2315284859997
- iteration: 333
  cost: 1.1856544017791748
  grad_norm: 0.5219199657440186
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1047.0161188809998
- iteration: 334
  cost: 1.3149032592773438
  grad_norm: 0.5280064940452576
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1049.8373546410003
- iteration: 335
  cost: 1.2790294885635376
  grad_norm: 1.2269424200057983
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1052.4705699679998
- iteration: 336
  cost: 1.3225715160369873
  grad_norm: 1.827840805053711
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1055.3150471890003
- iteration: 337
  cost: 1.2941131591796875
  grad_norm: 8.50251579284668
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1058.4787997430003
- iteration: 338
  cost: 1.3009895086288452
  grad_norm: 1.1468710899353027
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1061.2440731460001
- iteration: 339
  cost: 1.2391977310180664
  grad_norm: 0.34278765320777893
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1064.239726873
- iteration: 340
  cost: 1.3158317804336548
  grad_norm: 0.766258180141449
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1066.6806998299999
- iteration: 341
  cost: 1.2816733121871948
  grad_norm: 1.4404789209365845
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1069.2005571560003
- iteration: 342
  cost: 1.3369684219360352
  grad_norm: 3.6367270946502686
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1071.4369223169997
- iteration: 343
  cost: 1.250366449356079
  grad_norm: 0.6737961769104004
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1073.779316706
- iteration: 344
  cost: 1.3848057985305786
  grad_norm: 0.6526176929473877
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1076.2622426099997
- iteration: 345
  cost: 1.3568984270095825
  grad_norm: 0.7472738027572632
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1078.6688168950004
- iteration: 346
  cost: 1.2493112087249756
  grad_norm: 2.1567487716674805
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1081.3229466989997
- iteration: 347
  cost: 1.2846640348434448
  grad_norm: 2.4965548515319824
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1084.381020492
- iteration: 348
  cost: 1.268481731414795
  grad_norm: 3.434187889099121
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1086.8045945040003
- iteration: 349
  cost: 1.2831569910049438
  grad_norm: 1.461828351020813
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1089.1926976630002
- iteration: 350
  cost: 1.29286789894104
  grad_norm: 8.480727195739746
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1092.7541218340002
- iteration: 351
  cost: 1.2916767597198486
  grad_norm: 1.2666348218917847
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1096.3431721079996
- iteration: 352
  cost: 1.315805196762085
  grad_norm: 3.135100841522217
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1099.5796711020002
- iteration: 353
  cost: 1.2495307922363281
  grad_norm: 0.33162742853164673
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 1101.8121443139999
- iteration: 354
  cost: 1.319010615348816
  grad_norm: 0.8536115288734436
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1103.7443691110002
- iteration: 355
  cost: 1.2954597473144531
  grad_norm: 4.44944953918457
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1105.9981019079996
- iteration: 356
  cost: 1.3034940958023071
  grad_norm: 2.3000857830047607
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1108.0757019330003
- iteration: 357
  cost: 1.2882949113845825
  grad_norm: 0.5640712380409241
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1110.1841357049998
- iteration: 358
  cost: 1.3550379276275635
  grad_norm: 1.1008511781692505
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1112.6821501929999
- iteration: 359
  cost: 1.316481113433838
  grad_norm: 3.409242868423462
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1115.2420453140003
- iteration: 360
  cost: 1.3365864753723145
  grad_norm: 1.214702844619751
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1117.7224472059997
- iteration: 361
  cost: 1.370489478111267
  grad_norm: 6.694060802459717
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1120.855471801
- iteration: 362
  cost: 1.3315720558166504
  grad_norm: 2.1330654621124268
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1123.155907853
- iteration: 363
  cost: 1.3191455602645874
  grad_norm: 2.9635565280914307
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1126.0475404770004
- iteration: 364
  cost: 1.2652010917663574
  grad_norm: 0.31300118565559387
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1129.1689562239999
- iteration: 365
  cost: 1.315342664718628
  grad_norm: 3.1549453735351562
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1132.5168704959997
- iteration: 366
  cost: 1.331373691558838
  grad_norm: 1.326236367225647
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1135.618006867
- iteration: 367
  cost: 1.274750828742981
  grad_norm: 1.0111939907073975
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1138.640337236
- iteration: 368
  cost: 1.2991321086883545
  grad_norm: 1.0164741277694702
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1141.6864279580004
- iteration: 369
  cost: 1.3600560426712036
  grad_norm: 0.9075497984886169
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1145.474673189
- iteration: 370
  cost: 1.3099582195281982
  grad_norm: 1.0430357456207275
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1148.5621673489995
- iteration: 371
  cost: 1.3422731161117554
  grad_norm: 3.477996826171875
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1151.7764429509998
- iteration: 372
  cost: 1.2872852087020874
  grad_norm: 2.7085700035095215
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1154.7699682769999
- iteration: 373
  cost: 1.351345181465149
  grad_norm: 0.47052237391471863
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1157.7985925080002
- iteration: 374
  cost: 1.3519185781478882
  grad_norm: 0.8558611273765564
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1160.908082473
- iteration: 375
  cost: 1.2925267219543457
  grad_norm: 1.9461219310760498
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1163.7849754870003
- iteration: 376
  cost: 1.3005552291870117
  grad_norm: 1.123706579208374
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1167.0169134280004
- iteration: 377
  cost: 1.2670581340789795
  grad_norm: 2.3229105472564697
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1170.1236726329998
- iteration: 378
  cost: 1.3065167665481567
  grad_norm: 3.730574607849121
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1173.5205267430001
- iteration: 379
  cost: 1.2831997871398926
  grad_norm: 2.2365942001342773
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1176.3225415309998
- iteration: 380
  cost: 1.2812483310699463
  grad_norm: 0.9786597490310669
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1179.4385770600002
- iteration: 381
  cost: 1.3736470937728882
  grad_norm: 9.18262767791748
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1182.4359906569998
- iteration: 382
  cost: 1.326471209526062
  grad_norm: 2.978451728820801
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1185.559025951
- iteration: 383
  cost: 1.3325146436691284
  grad_norm: 1.0735197067260742
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1188.2157732039996
- iteration: 384
  cost: 1.3085639476776123
  grad_norm: 3.7799110412597656
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1190.7967752739996
- iteration: 385
  cost: 1.297802209854126
  grad_norm: 1.6005504131317139
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1193.8760272379996
- iteration: 386
  cost: 1.2852846384048462
  grad_norm: 2.101564407348633
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1196.8318374930004
- iteration: 387
  cost: 1.3186386823654175
  grad_norm: 4.503207683563232
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1200.2394049430004
- iteration: 388
  cost: 1.3334523439407349
  grad_norm: 3.2263617515563965
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1203.260457636
- iteration: 389
  cost: 1.290547251701355
  grad_norm: 2.0428924560546875
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1205.8238693519997
- iteration: 390
  cost: 1.34865140914917
  grad_norm: 5.167858600616455
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1208.8245768159995
- iteration: 391
  cost: 1.3073904514312744
  grad_norm: 1.3538225889205933
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1212.0368488100003
- iteration: 392
  cost: 1.3158531188964844
  grad_norm: 0.6910610795021057
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1215.0707833389997
- iteration: 393
  cost: 1.301001787185669
  grad_norm: 0.8468695878982544
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1218.0412254000003
- iteration: 394
  cost: 1.3421375751495361
  grad_norm: 0.7973116040229797
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1221.2695721769996
- iteration: 395
  cost: 1.320854902267456
  grad_norm: 2.6487772464752197
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1224.5378269470002
- iteration: 396
  cost: 1.296592354774475
  grad_norm: 1.178053379058838
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1227.2792591549996
- iteration: 397
  cost: 1.3097758293151855
  grad_norm: 0.6062730550765991
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1229.7219186350003
- iteration: 398
  cost: 1.3611048460006714
  grad_norm: 5.716772079467773
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1232.4611846910002
- iteration: 399
  cost: 1.2732336521148682
  grad_norm: 1.261047601699829
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1234.9342669569996
- iteration: 400
  cost: 1.3062490224838257
  grad_norm: 0.7817372679710388
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1237.1660810840003
- iteration: 401
  cost: 1.3459546566009521
  grad_norm: 20.383460998535156
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1239.9879201450003
- iteration: 402
  cost: 1.3642336130142212
  grad_norm: 1.0340912342071533
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1243.0387432819998
- iteration: 403
  cost: 1.3643945455551147
  grad_norm: 1.0078591108322144
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1246.3732510749996
- iteration: 404
  cost: 1.3034179210662842
  grad_norm: 3.824962615966797
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1248.6067214369996
- iteration: 405
  cost: 1.3524260520935059
  grad_norm: 1.4788838624954224
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1250.5827641790002
- iteration: 406
  cost: 1.3369063138961792
  grad_norm: 1.9272665977478027
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1253.048984047
- iteration: 407
  cost: 1.3904469013214111
  grad_norm: 0.6276755332946777
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1255.8681641720004
- iteration: 408
  cost: 1.3306372165679932
  grad_norm: 1.1575486660003662
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1258.558424236
- iteration: 409
  cost: 1.2799917459487915
  grad_norm: 3.14085054397583
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1260.6747064749998
- iteration: 410
  cost: 1.3259427547454834
  grad_norm: 22.01875114440918
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1263.1397645440002
- iteration: 411
  cost: 1.2871991395950317
  grad_norm: 0.8063473105430603
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1265.724304579
- iteration: 412
  cost: 1.3208411931991577
  grad_norm: 3.5641355514526367
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1268.6921912690004
- iteration: 413
  cost: 1.339524507522583
  grad_norm: 5.495339870452881
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1271.756280101
- iteration: 414
  cost: 1.2814221382141113
  grad_norm: 1.662198543548584
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1274.5495875309998
- iteration: 415
  cost: 1.3333207368850708
  grad_norm: 0.6506785750389099
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1276.8240606689997
- iteration: 416
  cost: 1.3860540390014648
  grad_norm: 0.9373146295547485
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1278.9191878700003
- iteration: 417
  cost: 1.3248921632766724
  grad_norm: 2.451601982116699
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1281.8027626940002
- iteration: 418
  cost: 1.238173007965088
  grad_norm: 3.0677361488342285
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1284.7941153559996
- iteration: 419
  cost: 1.3666267395019531
  grad_norm: 0.6755251884460449
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1287.7349574339996
- iteration: 420
  cost: 1.2757835388183594
  grad_norm: 2.421293258666992
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1289.838862353
- iteration: 421
  cost: 1.376029133796692
  grad_norm: 5.829341411590576
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1292.8569113539997
- iteration: 422
  cost: 1.2942687273025513
  grad_norm: 1.9107627868652344
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1295.2611191019996
- iteration: 423
  cost: 1.3539552688598633
  grad_norm: 2.6549675464630127
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1298.1170096739997
- iteration: 424
  cost: 1.3599212169647217
  grad_norm: 1.4197503328323364
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1301.1209273670001
- iteration: 425
  cost: 1.3494505882263184
  grad_norm: 2.123117446899414
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1304.128253371
- iteration: 426
  cost: 1.3177902698516846
  grad_norm: 1.0091018676757812
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1307.7061635259997
- iteration: 427
  cost: 1.3743277788162231
  grad_norm: 4.463991641998291
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1310.846082379
- iteration: 428
  cost: 1.3753834962844849
  grad_norm: 1.8741610050201416
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1313.8911016519996
- iteration: 429
  cost: 1.349084496498108
  grad_norm: 3.1245524883270264
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1316.901950933
- iteration: 430
  cost: 1.4141534566879272
  grad_norm: 2.7165894508361816
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1320.269536531
- iteration: 431
  cost: 1.3656840324401855
  grad_norm: 1.960227608680725
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1323.151617765
- iteration: 432
  cost: 1.3582361936569214
  grad_norm: 1.8455814123153687
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1325.9705167729999
- iteration: 433
  cost: 1.3607841730117798
  grad_norm: 1.0843199491500854
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1328.8161458140003
- iteration: 434
  cost: 1.367669939994812
  grad_norm: 0.8923918604850769
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1331.8361447810003
- iteration: 435
  cost: 1.3126758337020874
  grad_norm: 3.8953094482421875
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1335.0117219080003
- iteration: 436
  cost: 1.3248001337051392
  grad_norm: 2.3056352138519287
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1337.788999982
- iteration: 437
  cost: 1.3022801876068115
  grad_norm: 1.448746681213379
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1340.0050051950002
- iteration: 438
  cost: 1.346018671989441
  grad_norm: 3.152106761932373
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1343.1068393940004
- iteration: 439
  cost: 1.3166754245758057
  grad_norm: 0.45704638957977295
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1346.850187907
- iteration: 440
  cost: 1.3337883949279785
  grad_norm: 14.018088340759277
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1349.624700065
- iteration: 441
  cost: 1.3249225616455078
  grad_norm: 3.450843095779419
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1353.2067792059997
- iteration: 442
  cost: 1.4074236154556274
  grad_norm: 1.465338945388794
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1356.5794320570003
- iteration: 443
  cost: 1.3009549379348755
  grad_norm: 0.7912572622299194
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1360.125287885
- iteration: 444
  cost: 1.3317726850509644
  grad_norm: 0.957974374294281
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1363.0877835860001
- iteration: 445
  cost: 1.3469427824020386
  grad_norm: 1.5813961029052734
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1365.971366846
- iteration: 446
  cost: 1.3009763956069946
  grad_norm: 1.554791808128357
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1369.0086995069996
- iteration: 447
  cost: 1.3734767436981201
  grad_norm: 3.8327152729034424
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1372.3282864310004
- iteration: 448
  cost: 1.3281660079956055
  grad_norm: 1.019431710243225
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1375.3802596039995
- iteration: 449
  cost: 1.3425520658493042
  grad_norm: 0.8034641742706299
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1378.191282273
- iteration: 450
  cost: 1.3747159242630005
  grad_norm: 2.097719669342041
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1381.127227559
- iteration: 451
  cost: 1.353887915611267
  grad_norm: 3.6949710845947266
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1383.9244123609997
- iteration: 452
  cost: 1.3019980192184448
  grad_norm: 2.3962221145629883
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1387.0080004860001
- iteration: 453
  cost: 1.3854162693023682
  grad_norm: 1.7350406646728516
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1390.2589772370002
- iteration: 454
  cost: 1.3353137969970703
  grad_norm: 1.578056812286377
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1393.0489761139997
- iteration: 455
  cost: 1.3606419563293457
  grad_norm: 8.467361450195312
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1395.8238555799999
- iteration: 456
  cost: 1.3727320432662964
  grad_norm: 7.128909587860107
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1399.111817684
- iteration: 457
  cost: 1.330031156539917
  grad_norm: 3.2034730911254883
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1402.183834081
- iteration: 458
  cost: 1.3301740884780884
  grad_norm: 6.809733867645264
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1405.5210297539998
- iteration: 459
  cost: 1.3236522674560547
  grad_norm: 1.0309224128723145
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1408.7325670310001
- iteration: 460
  cost: 1.2687278985977173
  grad_norm: 0.6487396955490112
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1411.839615979
- iteration: 461
  cost: 1.3366655111312866
  grad_norm: 0.76051265001297
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1415.273421668
- iteration: 462
  cost: 1.284781575202942
  grad_norm: 0.4366427958011627
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1418.5035614669996
- iteration: 463
  cost: 1.3520594835281372
  grad_norm: 2.4344584941864014
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1421.7497472149998
- iteration: 464
  cost: 1.3889045715332031
  grad_norm: 0.401899516582489
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1425.2124754879997
- iteration: 465
  cost: 1.314543604850769
  grad_norm: 9.071528434753418
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1428.592315936
- iteration: 466
  cost: 1.325618863105774
  grad_norm: 0.46397316455841064
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1431.8164539110003
- iteration: 467
  cost: 1.3044687509536743
  grad_norm: 1.756093144416809
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1435.5501399060004
- iteration: 468
  cost: 1.2672871351242065
  grad_norm: 3.3009679317474365
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1438.6956979329998
- iteration: 469
  cost: 1.331961989402771
  grad_norm: 0.812844455242157
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1441.7017988400003
- iteration: 470
  cost: 1.3226264715194702
  grad_norm: 2.0434730052948
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1445.0074799590002
- iteration: 471
  cost: 1.2581262588500977
  grad_norm: 1.1005001068115234
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1447.8675230480003
- iteration: 472
  cost: 1.3740447759628296
  grad_norm: 2.4654414653778076
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1450.8834384780002
- iteration: 473
  cost: 1.3160151243209839
  grad_norm: 13.30872631072998
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1453.7289066269996
- iteration: 474
  cost: 1.2911702394485474
  grad_norm: 3.9587650299072266
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1456.535842313
- iteration: 475
  cost: 1.3353983163833618
  grad_norm: 6.752249240875244
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1459.3691535560001
- iteration: 476
  cost: 1.4006820917129517
  grad_norm: 30.88100242614746
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1462.6180457689998
- iteration: 477
  cost: 1.3851968050003052
  grad_norm: 10.332365989685059
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1465.5661220820002
- iteration: 478
  cost: 1.4166686534881592
  grad_norm: 3.917175769805908
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1468.6596822660003
- iteration: 479
  cost: 1.395382046699524
  grad_norm: 26.765926361083984
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1471.9581587860002
- iteration: 480
  cost: 1.3516385555267334
  grad_norm: 4.259073734283447
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1475.2925416950002
- iteration: 481
  cost: 1.4082624912261963
  grad_norm: 0.9585654139518738
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1478.3882285070003
- iteration: 482
  cost: 1.3401046991348267
  grad_norm: 0.515713632106781
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1481.588006594
- iteration: 483
  cost: 1.3579611778259277
  grad_norm: 1.8860951662063599
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1485.1089074780002
- iteration: 484
  cost: 1.3388406038284302
  grad_norm: 0.813353955745697
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1488.8297722819998
- iteration: 485
  cost: 1.3581676483154297
  grad_norm: 4.031113624572754
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1492.7949646320003
- iteration: 486
  cost: 1.3562930822372437
  grad_norm: 2.2368526458740234
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1496.017062852
- iteration: 487
  cost: 1.3699100017547607
  grad_norm: 1.0656150579452515
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1499.3427368310004
- iteration: 488
  cost: 1.2936710119247437
  grad_norm: 0.7716336846351624
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1502.6306118510001
- iteration: 489
  cost: 1.2998710870742798
  grad_norm: 1.630197525024414
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1505.7345580809997
- iteration: 490
  cost: 1.4010170698165894
  grad_norm: 1.6634433269500732
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1509.1232793709996
- iteration: 491
  cost: 1.3391807079315186
  grad_norm: 1.4537172317504883
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1512.4156311959996
- iteration: 492
  cost: 1.3492240905761719
  grad_norm: 14.342059135437012
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1516.0503485319996
- iteration: 493
  cost: 1.3105486631393433
  grad_norm: 3.322199583053589
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1519.5229938310003
- iteration: 494
  cost: 1.339879035949707
  grad_norm: 1.7315664291381836
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1522.8988063759998
- iteration: 495
  cost: 1.2655704021453857
  grad_norm: 55.521446228027344
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1526.2672055599996
- iteration: 496
  cost: 1.3604809045791626
  grad_norm: 16.601036071777344
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1529.405381595
- iteration: 497
  cost: 1.3383054733276367
  grad_norm: 0.7555459141731262
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1532.61356893
- iteration: 498
  cost: 1.3240214586257935
  grad_norm: 9.764627456665039
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1535.7072027430004
- iteration: 499
  cost: 1.3258819580078125
  grad_norm: 0.4076813757419586
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1539.0304558819998
- iteration: 500
  cost: 1.3191487789154053
  grad_norm: 1.1527000665664673
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1542.9740712820003
- iteration: 501
  cost: 1.3855119943618774
  grad_norm: 1.017229437828064
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1546.685332989
- iteration: 502
  cost: 1.363210916519165
  grad_norm: 0.9926465749740601
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1550.046124126
- iteration: 503
  cost: 1.363762617111206
  grad_norm: 7.934268474578857
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1553.5007114139999
- iteration: 504
  cost: 1.3443996906280518
  grad_norm: 0.5757563710212708
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1557.0473556309998
- iteration: 505
  cost: 1.3592296838760376
  grad_norm: 2.855738639831543
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1560.710411606
- iteration: 506
  cost: 1.3555707931518555
  grad_norm: 5.817498683929443
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1563.9621860629995
- iteration: 507
  cost: 1.3763575553894043
  grad_norm: 2.6723809242248535
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1567.2037443629997
- iteration: 508
  cost: 1.337883710861206
  grad_norm: 39.12730407714844
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1570.6228377549996
- iteration: 509
  cost: 1.3062392473220825
  grad_norm: 5.7261199951171875
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1574.162228882
- iteration: 510
  cost: 1.3951127529144287
  grad_norm: 8.596431732177734
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1577.8145743619998
- iteration: 511
  cost: 1.4086395502090454
  grad_norm: 1.4397225379943848
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1581.0928442220002
- iteration: 512
  cost: 1.3442286252975464
  grad_norm: 5.985109806060791
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1584.0433863389999
- iteration: 513
  cost: 1.3621762990951538
  grad_norm: 1.2909313440322876
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1587.3771276440002
- iteration: 514
  cost: 1.3596502542495728
  grad_norm: 0.7699176073074341
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1590.771097877
- iteration: 515
  cost: 1.4016649723052979
  grad_norm: 1.5389336347579956
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1594.1431680750002
- iteration: 516
  cost: 1.3342630863189697
  grad_norm: 1.2958837747573853
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1596.8862509379996
- iteration: 517
  cost: 1.3908874988555908
  grad_norm: 0.5559035539627075
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1600.043727053
- iteration: 518
  cost: 1.355316400527954
  grad_norm: 0.6392838358879089
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1603.3895451540002
- iteration: 519
  cost: 1.3080860376358032
  grad_norm: 2.676584005355835
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1606.4604550969998
- iteration: 520
  cost: 1.4636372327804565
  grad_norm: 5.852648735046387
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1609.7619680999996
- iteration: 521
  cost: 1.3534282445907593
  grad_norm: 5.100102424621582
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1612.7518957900002
- iteration: 522
  cost: 1.3542746305465698
  grad_norm: 0.5353178381919861
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1615.8906606990004
- iteration: 523
  cost: 1.2820285558700562
  grad_norm: 2.697814702987671
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1619.0248574830002
- iteration: 524
  cost: 1.3415604829788208
  grad_norm: 1.5447617769241333
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1622.505505909
- iteration: 525
  cost: 1.3630064725875854
  grad_norm: 1.7647775411605835
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 1625.272786085
- iteration: 526
  cost: 1.2348889112472534
  grad_norm: 3.65842866897583
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1627.9373023950002
- iteration: 527
  cost: 1.2630891799926758
  grad_norm: 3.2802038192749023
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1630.8777454049996
- iteration: 528
  cost: 1.325768232345581
  grad_norm: 1.3818742036819458
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1633.7727864489998
- iteration: 529
  cost: 1.3200514316558838
  grad_norm: 1.9562022686004639
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1636.9451679840004
- iteration: 530
  cost: 1.2612587213516235
  grad_norm: 4.018815517425537
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1639.6929936610004
- iteration: 531
  cost: 1.2969311475753784
  grad_norm: 19.435537338256836
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1643.3151896569998
- iteration: 532
  cost: 1.292358160018921
  grad_norm: 0.5231950879096985
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1646.6168609879996
- iteration: 533
  cost: 1.2888439893722534
  grad_norm: 5.068593978881836
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1650.030980593
- iteration: 534
  cost: 1.322353482246399
  grad_norm: 17.2384090423584
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1653.114403699
- iteration: 535
  cost: 1.3425551652908325
  grad_norm: 1.7949193716049194
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1656.1536404400003
- iteration: 536
  cost: 1.3691034317016602
  grad_norm: 1.884284496307373
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1659.2668258040003
- iteration: 537
  cost: 1.3484902381896973
  grad_norm: 2.459869384765625
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1662.2570691259998
- iteration: 538
  cost: 1.3747425079345703
  grad_norm: 2.5866222381591797
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1665.105046009
- iteration: 539
  cost: 1.3025684356689453
  grad_norm: 2.9384725093841553
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1667.7411130640003
- iteration: 540
  cost: 1.4298205375671387
  grad_norm: 1.085203766822815
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1670.67183776
- iteration: 541
  cost: 1.3798191547393799
  grad_norm: 6.740625858306885
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1673.6592035060003
- iteration: 542
  cost: 1.3215785026550293
  grad_norm: 1.2290679216384888
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1677.015174475
- iteration: 543
  cost: 1.3412824869155884
  grad_norm: 1.2092828750610352
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1680.2893971960002
- iteration: 544
  cost: 1.3256022930145264
  grad_norm: 0.884929358959198
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1683.22866427
- iteration: 545
  cost: 1.2995790243148804
  grad_norm: 0.36158838868141174
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1686.306222108
- iteration: 546
  cost: 1.391943335533142
  grad_norm: 1.3935322761535645
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 1689.057512341
- iteration: 547
  cost: 1.283063292503357
  grad_norm: 0.5558537840843201
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1692.152175053
- iteration: 548
  cost: 1.3568822145462036
  grad_norm: 1.0030766725540161
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1695.1440810220001
- iteration: 549
  cost: 1.3441379070281982
  grad_norm: 3.893751382827759
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1698.433739567
- iteration: 550
  cost: 1.3665987253189087
  grad_norm: 3.597393751144409
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1701.6186881169997
- iteration: 551
  cost: 1.3052717447280884
  grad_norm: 1.1057789325714111
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1704.84588653
- iteration: 552
  cost: 1.3451142311096191
  grad_norm: 0.9939528703689575
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1708.0162404829998
- iteration: 553
  cost: 1.340264916419983
  grad_norm: 0.40547293424606323
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1710.918698736
- iteration: 554
  cost: 1.310648798942566
  grad_norm: 1.0457756519317627
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1713.5557816250002
- iteration: 555
  cost: 1.3361307382583618
  grad_norm: 2.465951919555664
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1716.3245608930001
- iteration: 556
  cost: 1.2896159887313843
  grad_norm: 0.9122998118400574
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1719.4155799419996
- iteration: 557
  cost: 1.3090447187423706
  grad_norm: 1.9469505548477173
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1722.6639591720004
- iteration: 558
  cost: 1.355747938156128
  grad_norm: 3.9034905433654785
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1726.2913823910003
- iteration: 559
  cost: 1.3253023624420166
  grad_norm: 0.996667742729187
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1729.3329245839996
- iteration: 560
  cost: 1.3129791021347046
  grad_norm: 1.4317307472229004
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1732.6066198360004
- iteration: 561
  cost: 1.327736496925354
  grad_norm: 1.687894582748413
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1736.0118831250002
- iteration: 562
  cost: 1.239978313446045
  grad_norm: 14.153849601745605
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1739.1710763399997
- iteration: 563
  cost: 1.2995448112487793
  grad_norm: 1.4476001262664795
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1742.6632055339996
- iteration: 564
  cost: 1.2833375930786133
  grad_norm: 0.33058008551597595
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1745.6924156329997
- iteration: 565
  cost: 1.3014129400253296
  grad_norm: 0.3978637456893921
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1748.8459400689999
- iteration: 566
  cost: 1.3087174892425537
  grad_norm: 9.081315040588379
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1751.4465849919998
- iteration: 567
  cost: 1.2878258228302002
  grad_norm: 0.5317503809928894
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1754.9819200929996
- iteration: 568
  cost: 1.292974829673767
  grad_norm: 1.9214231967926025
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1758.1435051030003
- iteration: 569
  cost: 1.3275933265686035
  grad_norm: 1.023834228515625
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1760.953566319
- iteration: 570
  cost: 1.2697254419326782
  grad_norm: 1.1204901933670044
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1763.9320150639996
- iteration: 571
  cost: 1.3210248947143555
  grad_norm: 0.5451256036758423
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1767.0995595490003
- iteration: 572
  cost: 1.3072872161865234
  grad_norm: 2.0259251594543457
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 1769.4877890649996
- iteration: 573
  cost: 1.3172718286514282
  grad_norm: 2.6811258792877197
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1771.8064537480004
- iteration: 574
  cost: 1.3505994081497192
  grad_norm: 1.2109065055847168
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1774.4493390979997
- iteration: 575
  cost: 1.338819980621338
  grad_norm: 1.3042296171188354
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1777.4300316999997
- iteration: 576
  cost: 1.3076249361038208
  grad_norm: 0.6036116480827332
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1780.595182356
- iteration: 577
  cost: 1.3774473667144775
  grad_norm: 0.6366686820983887
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1782.6446465119998
- iteration: 578
  cost: 1.3534663915634155
  grad_norm: 5.525219440460205
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1784.6545504180003
- iteration: 579
  cost: 1.3134617805480957
  grad_norm: 1.2225360870361328
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1787.790534543
- iteration: 580
  cost: 1.3414170742034912
  grad_norm: 0.5007758140563965
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1791.283472604
- iteration: 581
  cost: 1.3355910778045654
  grad_norm: 2.749666213989258
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1794.0673837650002
- iteration: 582
  cost: 1.3679718971252441
  grad_norm: 3.347198247909546
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1796.8085799809996
- iteration: 583
  cost: 1.2917060852050781
  grad_norm: 1.513636827468872
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1799.439138195
- iteration: 584
  cost: 1.3368752002716064
  grad_norm: 51.19139099121094
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1802.8841136700003
- iteration: 585
  cost: 1.3457818031311035
  grad_norm: 1.4991087913513184
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1806.1474612479997
- iteration: 586
  cost: 1.2864460945129395
  grad_norm: 0.4242480993270874
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1809.068877179
- iteration: 587
  cost: 1.312375783920288
  grad_norm: 0.5348637700080872
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1811.7640684890002
- iteration: 588
  cost: 1.3131297826766968
  grad_norm: 1.45731520652771
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1814.87232975
- iteration: 589
  cost: 1.3993120193481445
  grad_norm: 5.491185665130615
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1817.3490267850002
- iteration: 590
  cost: 1.357746958732605
  grad_norm: 1.3543944358825684
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1820.3262150660003
- iteration: 591
  cost: 1.303130865097046
  grad_norm: 0.5505359768867493
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1822.8000973930002
- iteration: 592
  cost: 1.2696752548217773
  grad_norm: 6.508340358734131
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1825.482960796
- iteration: 593
  cost: 1.3190395832061768
  grad_norm: 75.98933410644531
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1827.6969762079998
- iteration: 594
  cost: 1.3983888626098633
  grad_norm: 1.127773642539978
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1830.079514342
- iteration: 595
  cost: 1.356400489807129
  grad_norm: 1.2160046100616455
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1832.2503482330003
- iteration: 596
  cost: 1.3546699285507202
  grad_norm: 0.5218141078948975
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1834.2669832299998
- iteration: 597
  cost: 1.3419716358184814
  grad_norm: 2.7015185356140137
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1836.6645198180004
- iteration: 598
  cost: 1.321962594985962
  grad_norm: 0.9920879006385803
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1839.650766445
- iteration: 599
  cost: 1.3456506729125977
  grad_norm: 0.6780139207839966
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1842.106986543
- iteration: 600
  cost: 1.3379817008972168
  grad_norm: 0.9736975431442261
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1844.6231160979996
- iteration: 601
  cost: 1.3973710536956787
  grad_norm: 0.4262548089027405
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1847.2892337820003
- iteration: 602
  cost: 1.3814666271209717
  grad_norm: 2.0325980186462402
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1850.1654326549997
- iteration: 603
  cost: 1.3335158824920654
  grad_norm: 0.7720306515693665
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1852.9354055000003
- iteration: 604
  cost: 1.3498438596725464
  grad_norm: 0.7066406011581421
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1855.187912288
- iteration: 605
  cost: 1.370309591293335
  grad_norm: 1.5300294160842896
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1858.544971849
- iteration: 606
  cost: 1.342740535736084
  grad_norm: 6.700287818908691
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1861.6508597390002
- iteration: 607
  cost: 1.303056240081787
  grad_norm: 2.4394054412841797
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1863.7416442169997
- iteration: 608
  cost: 1.3244715929031372
  grad_norm: 1.6093077659606934
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1865.7626914969997
- iteration: 609
  cost: 1.359694480895996
  grad_norm: 1.3045673370361328
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 1868.8358573799997
- iteration: 610
  cost: 1.3256683349609375
  grad_norm: 2.745927333831787
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1871.1726993080001
- iteration: 611
  cost: 1.3528988361358643
  grad_norm: 1.958932638168335
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1874.5501959900002
- iteration: 612
  cost: 1.3299305438995361
  grad_norm: 0.87433260679245
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1877.5911887040002
- iteration: 613
  cost: 1.3041449785232544
  grad_norm: 0.48037540912628174
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1879.9997980750004
- iteration: 614
  cost: 1.327193021774292
  grad_norm: 2.0224311351776123
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1882.625579222
- iteration: 615
  cost: 1.3322073221206665
  grad_norm: 3.6545441150665283
  final_below_0.05: 0.0546875
  final_below_0.001: 0.0
  seconds: 1886.1257385339995
- iteration: 616
  cost: 1.2760571241378784
  grad_norm: 0.455073744058609
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1888.153968863
- iteration: 617
  cost: 1.3591052293777466
  grad_norm: 2.1056976318359375
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1890.5894375990001
- iteration: 618
  cost: 1.3426746129989624
  grad_norm: 1.2186541557312012
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1892.766720042
- iteration: 619
  cost: 1.347448468208313
  grad_norm: 0.7475690245628357
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 1895.105487029
- iteration: 620
  cost: 1.2845301628112793
  grad_norm: 2.1133885383605957
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1897.935472917
- iteration: 621
  cost: 1.356745958328247
  grad_norm: 0.8375093936920166
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1900.5446254729995
- iteration: 622
  cost: 1.3376222848892212
  grad_norm: 0.7694628834724426
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 1903.3936570039996
- iteration: 623
  cost: 1.319362998008728
  grad_norm: 1.688878059387207
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1906.1765264320002
- iteration: 624
  cost: 1.2675373554229736
  grad_norm: 1.938715934753418
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1908.2275582080001
- iteration: 625
  cost: 1.2618889808654785
  grad_norm: 0.34190016984939575
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1911.3856489460004
- iteration: 626
  cost: 1.3528892993927002
  grad_norm: 4.408280849456787
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1913.6762599439999
- iteration: 627
  cost: 1.2566354274749756
  grad_norm: 0.9789003729820251
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 1915.6302017730004
- iteration: 628
  cost: 1.3146095275878906
  grad_norm: 2.1175460815429688
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1917.795116845
- iteration: 629
  cost: 1.3636692762374878
  grad_norm: 1.1500670909881592
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1920.98569976
- iteration: 630
  cost: 1.3880547285079956
  grad_norm: 0.5461480021476746
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1923.0084824249998
- iteration: 631
  cost: 1.2520419359207153
  grad_norm: 1.7901313304901123
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1924.9631705040001
- iteration: 632
  cost: 1.2891888618469238
  grad_norm: 2.1162068843841553
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1926.9798048399998
- iteration: 633
  cost: 1.2596924304962158
  grad_norm: 2.496605396270752
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 1930.3202829279999
- iteration: 634
  cost: 1.3465911149978638
  grad_norm: 1.1612811088562012
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1933.5747500340003
- iteration: 635
  cost: 1.2975720167160034
  grad_norm: 14.000828742980957
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1936.6499826319996
- iteration: 636
  cost: 1.2734397649765015
  grad_norm: 2.2690443992614746
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1939.49769543
- iteration: 637
  cost: 1.2907809019088745
  grad_norm: 3.2207491397857666
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1942.7178861740003
- iteration: 638
  cost: 1.325905203819275
  grad_norm: 19.816043853759766
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1945.363062689
- iteration: 639
  cost: 1.3031519651412964
  grad_norm: 3.7754366397857666
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1948.0905541359998
- iteration: 640
  cost: 1.2483420372009277
  grad_norm: 1.3392949104309082
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 1951.140671149
- iteration: 641
  cost: 1.3175015449523926
  grad_norm: 378.5194396972656
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 1953.578085393
- iteration: 642
  cost: 1.2802098989486694
  grad_norm: 5.1438727378845215
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1956.4475300909999
- iteration: 643
  cost: 1.324259638786316
  grad_norm: 6.45980978012085
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1959.64153342
- iteration: 644
  cost: 1.3813297748565674
  grad_norm: 9.627707481384277
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 1962.7612988829997
- iteration: 645
  cost: 1.3567469120025635
  grad_norm: 31.24403190612793
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1965.9099774610004
- iteration: 646
  cost: 1.3451913595199585
  grad_norm: 4.348440647125244
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 1969.9321216440003
- iteration: 647
  cost: 1.2482613325119019
  grad_norm: 0.9481437802314758
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1973.075388194
- iteration: 648
  cost: 1.286867618560791
  grad_norm: 1.393908977508545
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 1976.2891463550004
- iteration: 649
  cost: 1.3151839971542358
  grad_norm: 6.870793342590332
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 1979.218468772
