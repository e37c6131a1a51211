- iteration: 0
  cost: 2.0241611003875732
  grad_norm: 102.79010009765625
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 2.7719022329999916
- iteration: 1
  cost: 1.8741129636764526
  grad_norm: 70.31768798828125
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 6.002762332999964
- iteration: 2
  cost: 1.7812342643737793
  grad_norm: 43.569419860839844
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 9.41237088899993
- iteration: 3
  cost: 1.6888277530670166
  grad_norm: 31.730304718017578
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 12.116175399999975
- iteration: 4
  cost: 1.7173302173614502
  grad_norm: 28.066980361938477
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 14.622323188999871
- iteration: 5
  cost: 1.6620572805404663
  grad_norm: 15.072949409484863
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 17.040638799999897
- iteration: 6
  cost: 1.6806244850158691
  grad_norm: 18.454557418823242
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 19.422042637999994
- iteration: 7
  cost: 1.621126651763916
  grad_norm: 13.569655418395996
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 21.37286971599997
- iteration: 8
  cost: 1.703741192817688
  grad_norm: 8.654026985168457
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 23.652583450999828
- iteration: 9
  cost: 1.6359189748764038
  grad_norm: 19.60264015197754
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 26.005884110999887
- iteration: 10
  cost: 1.5644265413284302
  grad_norm: 9.412138938903809
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 28.84902151899996
- iteration: 11
  cost: 1.6016535758972168
  grad_norm: 9.003674507141113
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 31.82339633599986
- iteration: 12
  cost: 1.5767850875854492
  grad_norm: 12.579523086547852
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 34.4998538169998
- iteration: 13
  cost: 1.574446201324463
  grad_norm: 12.309246063232422
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 37.35435686799997
- iteration: 14
  cost: 1.6864616870880127
  grad_norm: 17.680418014526367
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 40.429622326999834
- iteration: 15
  cost: 1.528120994567871
  grad_norm: 10.198960304260254
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 43.109567438999875
- iteration: 16
  cost: 1.6597020626068115
  grad_norm: 16.58060646057129
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 45.83015364799985
- iteration: 17
  cost: 1.5412882566452026
  grad_norm: 12.65893840789795
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 48.55155468499993
- iteration: 18
  cost: 1.5485180616378784
  grad_norm: 6.729746341705322
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 51.42109092399983
- iteration: 19
  cost: 1.5003550052642822
  grad_norm: 7.130681991577148
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 54.56093146999979
- iteration: 20
  cost: 1.4636884927749634
  grad_norm: 10.975127220153809
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 57.544912539999814
- iteration: 21
  cost: 1.510748267173767
  grad_norm: 19.753820419311523
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 60.59733515599987
- iteration: 22
  cost: 1.623109221458435
  grad_norm: 15.170905113220215
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 63.633374099999855
- iteration: 23
  cost: 1.473516821861267
  grad_norm: 13.940470695495605
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 66.58307679299992
- iteration: 24
  cost: 1.4763164520263672
  grad_norm: 13.273719787597656
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 69.92080915199995
- iteration: 25
  cost: 1.4816371202468872
  grad_norm: 14.58041000366211
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 73.3585474959998
- iteration: 26
  cost: 1.412819504737854
  grad_norm: 11.906509399414062
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 76.53754407499991
- iteration: 27
  cost: 1.4274123907089233
  grad_norm: 22.86789321899414
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 79.76929272099983
- iteration: 28
  cost: 1.3980209827423096
  grad_norm: 5.720620632171631
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 82.84618659399985
- iteration: 29
  cost: 1.3291172981262207
  grad_norm: 3.549861192703247
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 85.85886775999984
- iteration: 30
  cost: 1.5459967851638794
  grad_norm: 6.6739091873168945
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 88.86113527799989
- iteration: 31
  cost: 1.4165433645248413
  grad_norm: 7.541749954223633
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 91.82271128499997
- iteration: 32
  cost: 1.369399070739746
  grad_norm: 4.703593730926514
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 94.89013020099992
- iteration: 33
  cost: 1.42734694480896
  grad_norm: 10.884645462036133
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 97.0149037619999
- iteration: 34
  cost: 1.2725517749786377
  grad_norm: 7.181206226348877
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 99.69372373399983
- iteration: 35
  cost: 1.3698650598526
  grad_norm: 4.074307441711426
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 103.366509683
- iteration: 36
  cost: 1.354634165763855
  grad_norm: 7.53604793548584
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 107.42808292999985
- iteration: 37
  cost: 1.3308056592941284
  grad_norm: 5.644837379455566
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 110.74586949899981
- iteration: 38
  cost: 1.347287893295288
  grad_norm: 6.975643634796143
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 113.74481298399996
- iteration: 39
  cost: 1.2468304634094238
  grad_norm: 12.098801612854004
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 117.23753844599992
- iteration: 40
  cost: 1.2971893548965454
  grad_norm: 7.301400184631348
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 120.46405255699983
- iteration: 41
  cost: 1.3007655143737793
  grad_norm: 5.1492533683776855
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 123.35277810899993
- iteration: 42
  cost: 1.308698296546936
  grad_norm: 9.390636444091797
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 125.68618511599993
- iteration: 43
  cost: 1.3108571767807007
  grad_norm: 3.5783872604370117
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 127.92429649099995
- iteration: 44
  cost: 1.273661494255066
  grad_norm: 5.706146717071533
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 130.97788287899994
- iteration: 45
  cost: 1.2600058317184448
  grad_norm: 3.1431725025177
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 133.3855268499999
- iteration: 46
  cost: 1.2959541082382202
  grad_norm: 8.964508056640625
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 135.43937091899988
- iteration: 47
  cost: 1.2198352813720703
  grad_norm: 5.762595176696777
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 137.77700834799998
- iteration: 48
  cost: 1.2918232679367065
  grad_norm: 4.067925453186035
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 140.84202141299988
- iteration: 49
  cost: 1.3121097087860107
  grad_norm: 9.803028106689453
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 143.97587226799988
- iteration: 50
  cost: 1.2180697917938232
  grad_norm: 6.549816131591797
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 147.0348894289998
- iteration: 51
  cost: 1.253098487854004
  grad_norm: 4.186978340148926
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 149.62636036999993
- iteration: 52
  cost: 1.1563796997070312
  grad_norm: 4.110873222351074
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 152.3764091449998
- iteration: 53
  cost: 1.2241363525390625
  grad_norm: 3.861431837081909
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 154.77781869599994
- iteration: 54
  cost: 1.253851056098938
  grad_norm: 2.1076834201812744
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 157.35400871299998
- iteration: 55
  cost: 1.1742702722549438
  grad_norm: 3.1057095527648926
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 159.50294622499996
- iteration: 56
  cost: 1.2505241632461548
  grad_norm: 2.571969509124756
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 162.468286219
- iteration: 57
  cost: 1.2016345262527466
  grad_norm: 2.863182306289673
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 166.1446862559999
- iteration: 58
  cost: 1.2458890676498413
  grad_norm: 9.528053283691406
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 170.2113067969999
- iteration: 59
  cost: 1.1963516473770142
  grad_norm: 2.5659241676330566
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 174.06504699899983
- iteration: 60
  cost: 1.1231415271759033
  grad_norm: 1.8230875730514526
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 177.53477733199998
- iteration: 61
  cost: 1.2093275785446167
  grad_norm: 36.78068542480469
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 180.19086502799996
- iteration: 62
  cost: 1.23995840549469
  grad_norm: 2.8007636070251465
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 183.09056847499983
- iteration: 63
  cost: 1.1857000589370728
  grad_norm: 2.086491823196411
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 185.68812961599997
- iteration: 64
  cost: 1.1631555557250977
  grad_norm: 4.128604888916016
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 188.8429674539998
- iteration: 65
  cost: 1.1695622205734253
  grad_norm: 2.413731336593628
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 192.1730469539998
- iteration: 66
  cost: 1.1296619176864624
  grad_norm: 1.4065876007080078
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 195.536800697
- iteration: 67
  cost: 1.2140101194381714
  grad_norm: 1.4368823766708374
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 198.9305341759998
- iteration: 68
  cost: 1.2199201583862305
  grad_norm: 3.383876323699951
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 201.9135809129998
- iteration: 69
  cost: 1.2121928930282593
  grad_norm: 2.942621946334839
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 205.04616578299988
- iteration: 70
  cost: 1.18677818775177
  grad_norm: 2.78322172164917
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 208.03853864799999
- iteration: 71
  cost: 1.2410534620285034
  grad_norm: 1.8350197076797485
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 211.18302235099986
- iteration: 72
  cost: 1.175235390663147
  grad_norm: 0.905809760093689
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 214.1527972519998
- iteration: 73
  cost: 1.1140679121017456
  grad_norm: 1.2832956314086914
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 217.2491161989999
- iteration: 74
  cost: 1.2191193103790283
  grad_norm: 1.3045998811721802
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 219.62849150299985
- iteration: 75
  cost: 1.1769222021102905
  grad_norm: 0.7658766508102417
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 222.48224987699996
- iteration: 76
  cost: 1.1671135425567627
  grad_norm: 1.8201723098754883
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 225.37509158699982
- iteration: 77
  cost: 1.2417018413543701
  grad_norm: 2.0784108638763428
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 228.10054362999995
- iteration: 78
  cost: 1.2098485231399536
  grad_norm: 35.767574310302734
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 230.83123801399984
- iteration: 79
  cost: 1.1553199291229248
  grad_norm: 0.904532790184021
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 233.6154411829998
- iteration: 80
  cost: 1.2066510915756226
  grad_norm: 4.170024871826172
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 236.59229426599995
- iteration: 81
  cost: 1.2567309141159058
  grad_norm: 8.663934707641602
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 239.36250632999986
- iteration: 82
  cost: 1.1655455827713013
  grad_norm: 4.095637798309326
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 242.17762516999983
- iteration: 83
  cost: 1.232447624206543
  grad_norm: 7.191242694854736
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 244.98213422499998
- iteration: 84
  cost: 1.1203827857971191
  grad_norm: 30.004207611083984
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 247.98163080799986
- iteration: 85
  cost: 1.123033046722412
  grad_norm: 1.2702544927597046
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 250.5049976539999
- iteration: 86
  cost: 1.2948790788650513
  grad_norm: 1.916685700416565
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 253.0440598619998
- iteration: 87
  cost: 1.267245888710022
  grad_norm: 1.292686104774475
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 255.3531314259999
- iteration: 88
  cost: 1.1875419616699219
  grad_norm: 2.5506322383880615
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 257.80205515199987
- iteration: 89
  cost: 1.1732423305511475
  grad_norm: 2.7916159629821777
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 260.29955598599986
- iteration: 90
  cost: 1.2002214193344116
  grad_norm: 0.957454264163971
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 263.3397978119999
- iteration: 91
  cost: 1.212825894355774
  grad_norm: 1.0526293516159058
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 266.3966971519999
- iteration: 92
  cost: 1.1533273458480835
  grad_norm: 2.119819402694702
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 269.60149275799995
- iteration: 93
  cost: 1.2601099014282227
  grad_norm: 9.082152366638184
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 272.6941314339999
- iteration: 94
  cost: 1.134376049041748
  grad_norm: 3.1334123611450195
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 275.63263603899986
- iteration: 95
  cost: 1.1566979885101318
  grad_norm: 2.490469455718994
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 278.8016507709999
- iteration: 96
  cost: 1.1593564748764038
  grad_norm: 3.155876636505127
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 281.701923846
- iteration: 97
  cost: 1.2068753242492676
  grad_norm: 0.9649257659912109
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 284.887207173
- iteration: 98
  cost: 1.0771113634109497
  grad_norm: 1.1716090440750122
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 288.2682764049998
- iteration: 99
  cost: 1.2656055688858032
  grad_norm: 0.8562124371528625
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 291.4092047209999
- iteration: 100
  cost: 1.1621270179748535
  grad_norm: 1.5685157775878906
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 294.42624451999995
- iteration: 101
  cost: 1.096991777420044
  grad_norm: 0.7189181447029114
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 297.80531461299984
- iteration: 102
  cost: 1.1276692152023315
  grad_norm: 3.1390936374664307
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 300.881129312
- iteration: 103
  cost: 1.1604955196380615
  grad_norm: 4.147643566131592
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 303.84464339299984
- iteration: 104
  cost: 1.1183711290359497
  grad_norm: 1.5047281980514526
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 306.8542376199998
- iteration: 105
  cost: 1.1385973691940308
  grad_norm: 19.387039184570312
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 309.7857948179999
- iteration: 106
  cost: 1.5211832523345947
  grad_norm: 30.20779800415039
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 312.3766205889999
- iteration: 107
  cost: 1.3426501750946045
  grad_norm: 15.683968544006348
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 314.9972181859998
- iteration: 108
  cost: 1.3782087564468384
  grad_norm: 13.634142875671387
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 317.86475772099993
- iteration: 109
  cost: 1.4440333843231201
  grad_norm: 300.8787841796875
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 320.769195977
- iteration: 110
  cost: 1.433851718902588
  grad_norm: 16.365718841552734
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 323.4262877059998
- iteration: 111
  cost: 1.2665834426879883
  grad_norm: 29.112682342529297
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 326.32204295999986
- iteration: 112
  cost: 1.2774388790130615
  grad_norm: 3.645364761352539
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 329.2446465679998
- iteration: 113
  cost: 1.4386810064315796
  grad_norm: 4.564273834228516
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 332.1171504529998
- iteration: 114
  cost: 1.6075528860092163
  grad_norm: 18.521446228027344
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 335.16360125999995
- iteration: 115
  cost: 1.5103085041046143
  grad_norm: 10.723733901977539
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 337.9084826159999
- iteration: 116
  cost: 1.3110853433609009
  grad_norm: 7.52653169631958
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 340.93031061299985
- iteration: 117
  cost: 1.528395175933838
  grad_norm: 11.86541748046875
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 343.7863888579998
- iteration: 118
  cost: 1.3390716314315796
  grad_norm: 118.68788146972656
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 346.99575082499996
- iteration: 119
  cost: 1.5530461072921753
  grad_norm: 20.532917022705078
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 350.3128532609999
- iteration: 120
  cost: 1.444490671157837
  grad_norm: 6.39449405670166
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 353.5425525439998
- iteration: 121
  cost: 1.4849584102630615
  grad_norm: 6.61672306060791
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 356.5448378159999
- iteration: 122
  cost: 1.265594720840454
  grad_norm: 9.38198184967041
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 359.9007131359999
- iteration: 123
  cost: 1.370622992515564
  grad_norm: 90.64080047607422
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 363.36206696299996
- iteration: 124
  cost: 1.4858821630477905
  grad_norm: 104.25304412841797
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 366.864980158
- iteration: 125
  cost: 1.4650946855545044
  grad_norm: 13.705256462097168
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 369.5075060229999
- iteration: 126
  cost: 1.2582123279571533
  grad_norm: 10.351787567138672
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 372.3695842579998
- iteration: 127
  cost: 1.2611345052719116
  grad_norm: 5.499464511871338
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 375.8434233459998
- iteration: 128
  cost: 1.1762208938598633
  grad_norm: 2.7165403366088867
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 378.5451905169998
- iteration: 129
  cost: 1.0856751203536987
  grad_norm: 1.4045592546463013
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 381.1669484099998
- iteration: 130
  cost: 1.1316297054290771
  grad_norm: 1.528055191040039
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 384.11144685399995
- iteration: 131
  cost: 1.182478904724121
  grad_norm: 1.6951042413711548
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 387.112632804
- iteration: 132
  cost: 1.2141573429107666
  grad_norm: 2.8390488624572754
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 390.307830362
- iteration: 133
  cost: 1.1322883367538452
  grad_norm: 0.9775050282478333
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 393.21546156499994
- iteration: 134
  cost: 1.1575627326965332
  grad_norm: 0.6741997599601746
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 395.86680634699997
- iteration: 135
  cost: 1.1504449844360352
  grad_norm: 0.7658387422561646
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 399.0786631029998
- iteration: 136
  cost: 1.24374520778656
  grad_norm: 1.9899814128875732
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 402.4848316399998
- iteration: 137
  cost: 1.1971187591552734
  grad_norm: 2.8938724994659424
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 405.14168915899995
- iteration: 138
  cost: 1.1057466268539429
  grad_norm: 4.392451763153076
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 408.38782731699985
- iteration: 139
  cost: 1.1373714208602905
  grad_norm: 0.9945693016052246
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 410.71700606499985
- iteration: 140
  cost: 1.1444144248962402
  grad_norm: 4.467451095581055
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 413.3441051929999
- iteration: 141
  cost: 1.2567195892333984
  grad_norm: 0.7049822807312012
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 416.477400366
- iteration: 142
  cost: 1.161620855331421
  grad_norm: 4.427691459655762
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 419.3125940489999
- iteration: 143
  cost: 1.1355259418487549
  grad_norm: 2.296196937561035
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 421.7402184959999
- iteration: 144
  cost: 1.2489206790924072
  grad_norm: 15.680599212646484
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 424.01976607899996
- iteration: 145
  cost: 1.0638477802276611
  grad_norm: 0.759954571723938
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 426.70966052699987
- iteration: 146
  cost: 1.5086649656295776
  grad_norm: 73.47969818115234
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 428.8355289509998
- iteration: 147
  cost: 1.1607369184494019
  grad_norm: 1.1735777854919434
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 431.16946930799986
- iteration: 148
  cost: 1.189134955406189
  grad_norm: 13.49329662322998
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 433.3768218959999
- iteration: 149
  cost: 1.169156789779663
  grad_norm: 3.76187801361084
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 435.59406658299986
- iteration: 150
  cost: 1.2071032524108887
  grad_norm: 4.367120742797852
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 438.1382860209999
- iteration: 151
  cost: 1.072957992553711
  grad_norm: 0.9674878120422363
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 440.1513936839999
- iteration: 152
  cost: 1.1828354597091675
  grad_norm: 0.9855046272277832
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 442.858467195
- iteration: 153
  cost: 1.3220694065093994
  grad_norm: 7.26699686050415
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 446.208047461
- iteration: 154
  cost: 1.2027807235717773
  grad_norm: 1.1742023229599
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 449.37242825299995
- iteration: 155
  cost: 1.18992280960083
  grad_norm: 0.7647634744644165
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 451.47786360299983
- iteration: 156
  cost: 1.2087385654449463
  grad_norm: 4.127180099487305
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 454.586139882
- iteration: 157
  cost: 1.15464448928833
  grad_norm: 3.3429746627807617
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 456.85046478999993
- iteration: 158
  cost: 1.1662505865097046
  grad_norm: 1.9653037786483765
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 460.1828171719999
- iteration: 159
  cost: 1.1600010395050049
  grad_norm: 2.638718366622925
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 463.3989063239999
- iteration: 160
  cost: 1.1717888116836548
  grad_norm: 7.751352787017822
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 466.1878148369999
- iteration: 161
  cost: 1.017365574836731
  grad_norm: 0.6966444849967957
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 468.565975622
- iteration: 162
  cost: 1.1399163007736206
  grad_norm: 5.534637451171875
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 471.10744086599993
- iteration: 163
  cost: 1.2335673570632935
  grad_norm: 0.7914437651634216
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 473.99630297399995
- iteration: 164
  cost: 1.2302417755126953
  grad_norm: 8.696524620056152
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 476.5475426659998
- iteration: 165
  cost: 1.1177741289138794
  grad_norm: 1.2840709686279297
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 479.1402442639999
- iteration: 166
  cost: 1.1018304824829102
  grad_norm: 0.9468843936920166
  final_below_0.05: 0.06640625
  final_below_0.001: 0.0
  seconds: 482.107850699
- iteration: 167
  cost: 1.2086747884750366
  grad_norm: 8.34836196899414
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 484.95035149399996
- iteration: 168
  cost: 1.1266077756881714
  grad_norm: 1.9375853538513184
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 487.0290366429999
- iteration: 169
  cost: 1.1867401599884033
  grad_norm: 4.761477470397949
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 488.92858474699983
- iteration: 170
  cost: 1.1439405679702759
  grad_norm: 1.6227984428405762
  final_below_0.05: 0.04296875
  final_below_0.001: 0.0
  seconds: 490.8158905749999
- iteration: 171
  cost: 1.2362974882125854
  grad_norm: 0.9101803302764893
  final_below_0.05: 0.046875
  final_below_0.001: 0.0
  seconds: 494.0988345689998
- iteration: 172
  cost: 1.0753694772720337
  grad_norm: 4.297900199890137
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 497.51157612099996
- iteration: 173
  cost: 1.2112071514129639
  grad_norm: 2.8755955696105957
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 502.034844217
- iteration: 174
  cost: 1.0785890817642212
  grad_norm: 5.615241050720215
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 506.4236198909998
- iteration: 175
  cost: 1.030997633934021
  grad_norm: 4.418307304382324
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 509.40692584499993
- iteration: 176
  cost: 1.1826986074447632
  grad_norm: 9.678046226501465
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 511.2538053579999
- iteration: 177
  cost: 1.1969062089920044
  grad_norm: 2.4096148014068604
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 513.103306256
- iteration: 178
  cost: 1.1224220991134644
  grad_norm: 0.5606395602226257
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 515.0163200899999
- iteration: 179
  cost: 1.1716465950012207
  grad_norm: 7.26188850402832
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 517.161437669
- iteration: 180
  cost: 1.2010953426361084
  grad_norm: 1.2309523820877075
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 519.4041139139999
- iteration: 181
  cost: 1.3301323652267456
  grad_norm: 7.017805099487305
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 521.751047385
- iteration: 182
  cost: 1.1870722770690918
  grad_norm: 0.8418591022491455
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 524.2218975549999
- iteration: 183
  cost: 1.1557403802871704
  grad_norm: 19.699995040893555
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 526.8550792789999
- iteration: 184
  cost: 1.2130303382873535
  grad_norm: 2.3315987586975098
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 529.7189420509999
- iteration: 185
  cost: 1.1412467956542969
  grad_norm: 5.286587238311768
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 532.0212812809998
- iteration: 186
  cost: 1.2294083833694458
  grad_norm: 8.354363441467285
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 534.7395346259998
- iteration: 187
  cost: 1.17299485206604
  grad_norm: 2.0192935466766357
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 536.969346438
- iteration: 188
  cost: 1.089701771736145
  grad_norm: 1.2846574783325195
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 539.186943125
- iteration: 189
  cost: 1.1835907697677612
  grad_norm: 2.9286229610443115
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 541.400608169
- iteration: 190
  cost: 1.2478541135787964
  grad_norm: 5.505524635314941
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 544.039657115
- iteration: 191
  cost: 1.1650218963623047
  grad_norm: 3.5511810779571533
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 546.364959585
- iteration: 192
  cost: 1.176781415939331
  grad_norm: 19.544065475463867
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 549.353547703
- iteration: 193
  cost: 1.2227941751480103
  grad_norm: 8.396960258483887
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 551.6653695539999
- iteration: 194
  cost: 1.1632267236709595
  grad_norm: 1.3912588357925415
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 554.4271375039998
- iteration: 195
  cost: 1.1414899826049805
  grad_norm: 0.5557832717895508
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 557.8190643859998
- iteration: 196
  cost: 1.0327463150024414
  grad_norm: 0.6634496450424194
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 560.1625227699999
- iteration: 197
  cost: 1.0354746580123901
  grad_norm: 0.6402751207351685
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 563.1245587589999
- iteration: 198
  cost: 1.2050776481628418
  grad_norm: 0.6283596158027649
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 566.1040233889998
- iteration: 199
  cost: 1.101757526397705
  grad_norm: 0.7380418181419373
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 568.7706773479999
- iteration: 200
  cost: 1.183419942855835
  grad_norm: 0.540162205696106
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 570.9241789579999
- iteration: 201
  cost: 1.1261533498764038
  grad_norm: 2.8671298027038574
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 573.4288485449999
- iteration: 202
  cost: 1.142686128616333
  grad_norm: 3.716853618621826
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 575.223333101
- iteration: 203
  cost: 1.1670019626617432
  grad_norm: 2.8268444538116455
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 577.164447768
- iteration: 204
  cost: 1.180300235748291
  grad_norm: 4.184818267822266
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 579.6380030209998
- iteration: 205
  cost: 1.198661208152771
  grad_norm: 5.237882137298584
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 581.9845835389999
- iteration: 206
  cost: 1.1279840469360352
  grad_norm: 15.960569381713867
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 585.3082778759999
- iteration: 207
  cost: 1.2160975933074951
  grad_norm: 3.2249040603637695
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 587.7783119659998
- iteration: 208
  cost: 1.224381923675537
  grad_norm: 1.285818099975586
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 590.0621530009998
- iteration: 209
  cost: 1.1920685768127441
  grad_norm: 1.8143779039382935
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 592.4982294259999
- iteration: 210
  cost: 1.192091464996338
  grad_norm: 24.550764083862305
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 595.1335024609998
- iteration: 211
  cost: 1.1771336793899536
  grad_norm: 1.4037367105484009
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 597.1768307119999
- iteration: 212
  cost: 1.2225563526153564
  grad_norm: 5.270020961761475
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 599.753126417
- iteration: 213
  cost: 1.1432955265045166
  grad_norm: 11.799057960510254
  final_below_0.05: 0.05859375
  final_below_0.001: 0.0
  seconds: 602.5012758609998
- iteration: 214
  cost: 1.10362708568573
  grad_norm: 0.6966547966003418
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 605.889598153
- iteration: 215
  cost: 1.2165151834487915
  grad_norm: 5.807172775268555
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 608.7783394449998
- iteration: 216
  cost: 1.2711929082870483
  grad_norm: 73.9116439819336
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 611.5475547199999
- iteration: 217
  cost: 1.1636897325515747
  grad_norm: 1.4040387868881226
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 613.9975929549998
- iteration: 218
  cost: 1.1053013801574707
  grad_norm: 1.3186264038085938
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 616.1200546719999
- iteration: 219
  cost: 1.167582631111145
  grad_norm: 0.9508668780326843
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 619.3663368699999
- iteration: 220
  cost: 1.1880838871002197
  grad_norm: 0.7858451008796692
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 622.2990756429999
- iteration: 221
  cost: 1.1023938655853271
  grad_norm: 1.9832980632781982
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 625.1363847629998
- iteration: 222
  cost: 1.1708216667175293
  grad_norm: 1.283573031425476
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 628.1398826989998
- iteration: 223
  cost: 1.128379464149475
  grad_norm: 1.3226397037506104
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 630.7681814159998
- iteration: 224
  cost: 1.1516011953353882
  grad_norm: 0.6366884708404541
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 633.6653621529999
- iteration: 225
  cost: 1.0998890399932861
  grad_norm: 0.6314557790756226
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 636.212065148
- iteration: 226
  cost: 1.2344633340835571
  grad_norm: 0.6016122698783875
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 638.7420162909998
- iteration: 227
  cost: 1.2315640449523926
  grad_norm: 0.9258998036384583
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 642.1760578629999
- iteration: 228
  cost: 1.183436632156372
  grad_norm: 1.2119933366775513
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 645.0267927279999
- iteration: 229
  cost: 1.1400675773620605
  grad_norm: 0.9658610820770264
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 647.547657483
- iteration: 230
  cost: 1.103662371635437
  grad_norm: 3.789313554763794
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 650.366866052
- iteration: 231
  cost: 1.1230019330978394
  grad_norm: 46.09082794189453
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 653.2398629209999
- iteration: 232
  cost: 1.1533026695251465
  grad_norm: 1.845292329788208
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 656.631082205
- iteration: 233
  cost: 1.1923975944519043
  grad_norm: 0.5567772388458252
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 659.606369462
- iteration: 234
  cost: 1.219053030014038
  grad_norm: 2.0669586658477783
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 662.3350417129998
- iteration: 235
  cost: 1.2474067211151123
  grad_norm: 0.6262310743331909
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 665.130136906
- iteration: 236
  cost: 1.1745952367782593
  grad_norm: 0.6614149808883667
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 668.7546850639999
- iteration: 237
  cost: 1.1180362701416016
  grad_norm: 0.49385952949523926
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 671.7851634010001
- iteration: 238
  cost: 1.1907224655151367
  grad_norm: 0.5974745154380798
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 674.194327513
- iteration: 239
  cost: 1.1395759582519531
  grad_norm: 3.508763313293457
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 677.1947195639998
- iteration: 240
  cost: 1.1846791505813599
  grad_norm: 0.6354073286056519
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 680.1843512389999
- iteration: 241
  cost: 1.1243321895599365
  grad_norm: 0.6502719521522522
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 683.1123048689999
- iteration: 242
  cost: 1.1183295249938965
  grad_norm: 0.6507955193519592
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 686.3530671769997
- iteration: 243
  cost: 1.117862343788147
  grad_norm: 1.744163155555725
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 688.5670287679998
- iteration: 244
  cost: 1.1206505298614502
  grad_norm: 0.7939297556877136
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 691.5974349800001
- iteration: 245
  cost: 1.5247244834899902
  grad_norm: 8.957881927490234
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 694.7646253109999
- iteration: 246
  cost: 1.2006090879440308
  grad_norm: 2.2934272289276123
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 697.603288219
- iteration: 247
  cost: 1.0805606842041016
  grad_norm: 27.809240341186523
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 700.6338383919999
- iteration: 248
  cost: 1.1277449131011963
  grad_norm: 21.571020126342773
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 703.1252258019997
- iteration: 249
  cost: 1.1309868097305298
  grad_norm: 4.810503005981445
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 706.2048569179999
- iteration: 250
  cost: 1.1328420639038086
  grad_norm: 0.47381144762039185
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 708.6556807569998
- iteration: 251
  cost: 1.054870843887329
  grad_norm: 0.5023489594459534
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 711.732051408
- iteration: 252
  cost: 1.1681849956512451
  grad_norm: 29.933469772338867
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 714.899627001
- iteration: 253
  cost: 1.068664312362671
  grad_norm: 1.18758225440979
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 718.4583049629998
- iteration: 254
  cost: 1.0757561922073364
  grad_norm: 0.39227616786956787
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 723.820706926
- iteration: 255
  cost: 1.0714229345321655
  grad_norm: 2.078357696533203
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 729.149434314
- iteration: 256
  cost: 1.0833547115325928
  grad_norm: 1.7260384559631348
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 735.3157423569999
- iteration: 257
  cost: 1.026125192642212
  grad_norm: 1.0009723901748657
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 738.621513375
- iteration: 258
  cost: 1.0558586120605469
  grad_norm: 2.044999837875366
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 742.0310383959998
- iteration: 259
  cost: 1.1815776824951172
  grad_norm: 9.69365119934082
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 745.072834375
- iteration: 260
  cost: 1.0779927968978882
  grad_norm: 1.5977636575698853
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 748.9160666639998
- iteration: 261
  cost: 1.1367461681365967
  grad_norm: 0.22117364406585693
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 753.152212107
- iteration: 262
  cost: 1.1009114980697632
  grad_norm: 0.2740163207054138
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 759.375538216
- iteration: 263
  cost: 1.0355101823806763
  grad_norm: 0.7190054655075073
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 764.3953540249997
- iteration: 264
  cost: 1.1279656887054443
  grad_norm: 0.6122628450393677
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 767.1174791289998
- iteration: 265
  cost: 1.0380185842514038
  grad_norm: 2.4496712684631348
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 770.0918640439997
- iteration: 266
  cost: 1.0326887369155884
  grad_norm: 0.6789460182189941
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 773.6758220489999
- iteration: 267
  cost: 1.2247365713119507
  grad_norm: 4.278517246246338
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 776.8582202360001
- iteration: 268
  cost: 1.0574522018432617
  grad_norm: 17.978609085083008
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 780.2530597799998
- iteration: 269
  cost: 1.1120952367782593
  grad_norm: 0.598936915397644
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 782.8862379969999
- iteration: 270
  cost: 1.180467128753662
  grad_norm: 16.143020629882812
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 785.8437257379999
- iteration: 271
  cost: 1.1423323154449463
  grad_norm: 0.5564025640487671
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 789.2193204439998
- iteration: 272
  cost: 1.0847599506378174
  grad_norm: 0.33667322993278503
  final_below_0.05: 0.05078125
  final_below_0.001: 0.0
  seconds: 792.201123519
- iteration: 273
  cost: 1.1912345886230469
  grad_norm: 15.605244636535645
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 795.3541661709999
- iteration: 274
  cost: 1.1115949153900146
  grad_norm: 0.5528244972229004
  final_below_0.05: 0.0390625
  final_below_0.001: 0.0
  seconds: 798.5229964069997
- iteration: 275
  cost: 1.1389636993408203
  grad_norm: 1.3300285339355469
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 801.8504884739998
- iteration: 276
  cost: 1.3147614002227783
  grad_norm: 56.905391693115234
  final_below_0.05: 0.03125
  final_below_0.001: 0.0
  seconds: 804.737591114
- iteration: 277
  cost: 1.2122207880020142
  grad_norm: 1.99118173122406
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 807.720110381
- iteration: 278
  cost: 1.1388481855392456
  grad_norm: 0.6823881268501282
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 811.1847489669997
- iteration: 279
  cost: 1.122310996055603
  grad_norm: 0.7672580480575562
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 816.0269605239998
- iteration: 280
  cost: 1.344077706336975
  grad_norm: 40.947879791259766
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 820.8303471389997
- iteration: 281
  cost: 1.1963279247283936
  grad_norm: 9.31849193572998
  final_below_0.05: 0.03515625
  final_below_0.001: 0.0
  seconds: 825.971950846
- iteration: 282
  cost: 1.1877162456512451
  grad_norm: 8.4788236618042
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 830.7890307679997
- iteration: 283
  cost: 1.1061294078826904
  grad_norm: 12.012128829956055
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 834.728464817
- iteration: 284
  cost: 1.094957709312439
  grad_norm: 5.509212017059326
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 839.212009046
- iteration: 285
  cost: 1.1823921203613281
  grad_norm: 1.8500964641571045
  final_below_0.05: 0.0234375
  final_below_0.001: 0.0
  seconds: 844.255393448
- iteration: 286
  cost: 1.0800104141235352
  grad_norm: 0.8578410148620605
  final_below_0.05: 0.02734375
  final_below_0.001: 0.0
  seconds: 848.38587626
- iteration: 287
  cost: 1.1536290645599365
  grad_norm: 1.056300401687622
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 851.0825135709999
- iteration: 288
  cost: 1.1812688112258911
  grad_norm: 1.676582932472229
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 854.3699523839998
- iteration: 289
  cost: 1.1537367105484009
  grad_norm: 0.6076323986053467
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 857.1911511349997
- iteration: 290
  cost: 1.1506292819976807
  grad_norm: 0.41354209184646606
  final_below_0.05: 0.015625
  final_below_0.001: 0.0
  seconds: 860.5012188389999
- iteration: 291
  cost: 1.2532317638397217
  grad_norm: 1.335504174232483
  final_below_0.05: 0.01171875
  final_below_0.001: 0.0
  seconds: 863.3934321519998
- iteration: 292
  cost: 1.1148242950439453
  grad_norm: 0.46539488434791565
  final_below_0.05: 0.01953125
  final_below_0.001: 0.0
  seconds: 866.488793283
- iteration: 293
  cost: 1.2074886560440063
  grad_norm: 1.2228565216064453
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 869.1854211570001
- iteration: 294
  cost: 1.1401262283325195
  grad_norm: 36.94919967651367
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 871.9996390680001
- iteration: 295
  cost: 1.185036063194275
  grad_norm: 1.0500727891921997
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 874.7952337969998
- iteration: 296
  cost: 1.244279384613037
  grad_norm: 7.768305778503418
  final_below_0.05: 0.0
  final_below_0.001: 0.0
  seconds: 878.740104532
- iteration: 297
  cost: 1.22284996509552
  grad_norm: 0.8731570839881897
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 883.5064025710001
- iteration: 298
  cost: 1.06044340133667
  grad_norm: 0.55748051404953
  final_below_0.05: 0.0078125
  final_below_0.001: 0.0
  seconds: 888.4296878019998
- iteration: 299
  cost: 1.1217193603515625
  grad_norm: 1.0713711977005005
  final_below_0.05: 0.00390625
  final_below_0.001: 0.0
  seconds: 893.2470597109998
