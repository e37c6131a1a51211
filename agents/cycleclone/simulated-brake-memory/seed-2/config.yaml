run:
  out: /tmp/s23/runs/brake20-seed-2
  seed: 2
  episodes: 1500
  horizon: 100.0
  rounds: 20
  round_episodes: 200
  epochs: 40
  net:
  - 256
  - 256
  - 256
  learning_rate: 0.001
  batch_size: 512
  near_fraction: 0.25
  expert: simulated
  memory: true
  brake: true
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s23/runs/brake20-seed-2 --seed
  2 --expert simulated --rounds 20 --memory --brake --threads 1
rounds_done: 20
wall_time_s: 1965.0
history:
- round: 0.0
  labels: 42646.0
  loss: 2.402014904049499
  seconds: 135.1806163070014
  expert_within_0.05: 0.9386666666666666
- round: 1.0
  labels: 52907.0
  loss: 1.963459885406321
  seconds: 203.55294359400068
  within_0.05_after_flight: 0.005
- round: 2.0
  labels: 60115.0
  loss: 1.6727603010376548
  seconds: 272.4199179970001
  within_0.05_after_flight: 0.18
- round: 3.0
  labels: 66020.0
  loss: 1.4825956549437904
  seconds: 343.410635491
  within_0.05_after_flight: 0.29
- round: 4.0
  labels: 71658.0
  loss: 1.3428312151373945
  seconds: 411.165172989
  within_0.05_after_flight: 0.48
- round: 5.0
  labels: 77441.0
  loss: 1.22712484998885
  seconds: 484.77368072600075
  within_0.05_after_flight: 0.56
- round: 6.0
  labels: 83269.0
  loss: 1.138661340640477
  seconds: 582.7595333470017
  within_0.05_after_flight: 0.675
- round: 7.0
  labels: 89116.0
  loss: 1.0809563948364478
  seconds: 689.7434597660013
  within_0.05_after_flight: 0.705
- round: 8.0
  labels: 94965.0
  loss: 1.0397375500146318
  seconds: 800.9709665580012
  within_0.05_after_flight: 0.78
- round: 9.0
  labels: 100889.0
  loss: 1.0095589066959265
  seconds: 924.4330754380007
  within_0.05_after_flight: 0.935
- round: 10.0
  labels: 106716.0
  loss: 0.9798812276844571
  seconds: 1047.534711440001
  within_0.05_after_flight: 0.86
- round: 11.0
  labels: 112597.0
  loss: 0.9578163218318035
  seconds: 1160.5801707940009
  within_0.05_after_flight: 0.925
- round: 12.0
  labels: 118439.0
  loss: 0.9263587578597554
  seconds: 1261.229650014
  within_0.05_after_flight: 0.91
- round: 13.0
  labels: 124243.0
  loss: 0.9041499188351164
  seconds: 1347.120105252001
  within_0.05_after_flight: 0.925
- round: 14.0
  labels: 130023.0
  loss: 0.8954119902654325
  seconds: 1419.5508314980016
  within_0.05_after_flight: 0.935
- round: 15.0
  labels: 135933.0
  loss: 0.8779045259911415
  seconds: 1496.2261168110017
  within_0.05_after_flight: 0.925
- round: 16.0
  labels: 141923.0
  loss: 0.8730812613636144
  seconds: 1586.7715515420005
  within_0.05_after_flight: 0.925
- round: 17.0
  labels: 147829.0
  loss: 0.8643316252834834
  seconds: 1681.054835342
  within_0.05_after_flight: 0.94
- round: 18.0
  labels: 153686.0
  loss: 0.8546711370784662
  seconds: 1786.5040372560015
  within_0.05_after_flight: 0.935
- round: 19.0
  labels: 159538.0
  loss: 0.8386334237119664
  seconds: 1889.0927181720017
  within_0.05_after_flight: 0.945
- round: 20.0
  labels: 165534.0
  loss: 0.823788397460544
  seconds: 1964.9582225350005
  within_0.05_after_flight: 0.945
