run:
  out: /tmp/s23/runs/brake20-seed-1
  seed: 1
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
command: python -m training.cycle_clone --out /tmp/s23/runs/brake20-seed-1 --seed
  1 --expert simulated --rounds 20 --memory --brake --threads 1
rounds_done: 20
wall_time_s: 1988.1
history:
- round: 0.0
  labels: 43228.0
  loss: 2.230095911679021
  seconds: 137.21457517400086
  expert_within_0.05: 0.9473333333333334
- round: 1.0
  labels: 53039.0
  loss: 2.2431666227700418
  seconds: 238.6548369709999
  within_0.05_after_flight: 0.015
- round: 2.0
  labels: 60117.0
  loss: 1.8515088745705222
  seconds: 302.94223740599955
  within_0.05_after_flight: 0.21
- round: 3.0
  labels: 65907.0
  loss: 1.5759473124193897
  seconds: 369.79155743000047
  within_0.05_after_flight: 0.13
- round: 4.0
  labels: 71567.0
  loss: 1.3899942762583504
  seconds: 438.66910063400064
  within_0.05_after_flight: 0.355
- round: 5.0
  labels: 77331.0
  loss: 1.294210477769926
  seconds: 521.0438845799999
  within_0.05_after_flight: 0.5
- round: 6.0
  labels: 83328.0
  loss: 1.2611747091999435
  seconds: 620.9698234740008
  within_0.05_after_flight: 0.74
- round: 7.0
  labels: 89259.0
  loss: 1.2269370082587732
  seconds: 725.0955789090003
  within_0.05_after_flight: 0.73
- round: 8.0
  labels: 94946.0
  loss: 1.1739715465028229
  seconds: 837.3632677550013
  within_0.05_after_flight: 0.87
- round: 9.0
  labels: 100772.0
  loss: 1.1318911538725784
  seconds: 958.3809455660012
  within_0.05_after_flight: 0.885
- round: 10.0
  labels: 106751.0
  loss: 1.0947287018684968
  seconds: 1082.028991614001
  within_0.05_after_flight: 0.87
- round: 11.0
  labels: 112651.0
  loss: 1.0680014973908967
  seconds: 1186.5634844310007
  within_0.05_after_flight: 0.875
- round: 12.0
  labels: 118335.0
  loss: 1.0364061594523168
  seconds: 1281.9604430970012
  within_0.05_after_flight: 0.855
- round: 13.0
  labels: 124248.0
  loss: 1.002378360961549
  seconds: 1367.981573258001
  within_0.05_after_flight: 0.875
- round: 14.0
  labels: 130086.0
  loss: 0.9707454730586376
  seconds: 1448.5133754390008
  within_0.05_after_flight: 0.91
- round: 15.0
  labels: 135871.0
  loss: 0.938770670039881
  seconds: 1535.1387659709999
  within_0.05_after_flight: 0.89
- round: 16.0
  labels: 141573.0
  loss: 0.9100379139915626
  seconds: 1625.0395254220002
  within_0.05_after_flight: 0.885
- round: 17.0
  labels: 147285.0
  loss: 0.8835072872368127
  seconds: 1722.7922953649995
  within_0.05_after_flight: 0.935
- round: 18.0
  labels: 153124.0
  loss: 0.8938002377099986
  seconds: 1826.3635104200002
  within_0.05_after_flight: 0.93
- round: 19.0
  labels: 159042.0
  loss: 0.85519157508686
  seconds: 1923.3068776110013
  within_0.05_after_flight: 0.905
- round: 20.0
  labels: 165067.0
  loss: 0.8318180556503617
  seconds: 1988.04090688
  within_0.05_after_flight: 0.935
