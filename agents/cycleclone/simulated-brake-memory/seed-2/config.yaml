run:
  out: /tmp/s23/runs/brake-seed-2
  seed: 2
  episodes: 1500
  horizon: 100.0
  rounds: 12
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
command: python -m training.cycle_clone --out /tmp/s23/runs/brake-seed-2 --seed 2
  --expert simulated --rounds 12 --memory --brake --threads 1
rounds_done: 12
wall_time_s: 958.0
history:
- round: 0.0
  labels: 42646.0
  loss: 2.402014904049499
  seconds: 120.81849532500019
  expert_within_0.05: 0.9386666666666666
- round: 1.0
  labels: 52907.0
  loss: 1.963459885406321
  seconds: 202.8836406829996
  within_0.05_after_flight: 0.005
- round: 2.0
  labels: 60115.0
  loss: 1.6727603010376548
  seconds: 264.4074228619993
  within_0.05_after_flight: 0.18
- round: 3.0
  labels: 66020.0
  loss: 1.4825956549437904
  seconds: 329.9299699740004
  within_0.05_after_flight: 0.29
- round: 4.0
  labels: 71658.0
  loss: 1.3428312151373945
  seconds: 386.6105069280002
  within_0.05_after_flight: 0.48
- round: 5.0
  labels: 77441.0
  loss: 1.22712484998885
  seconds: 444.9716091850005
  within_0.05_after_flight: 0.56
- round: 6.0
  labels: 83269.0
  loss: 1.138661340640477
  seconds: 501.327948735001
  within_0.05_after_flight: 0.675
- round: 7.0
  labels: 89116.0
  loss: 1.0809563948364478
  seconds: 566.4202330869994
  within_0.05_after_flight: 0.705
- round: 8.0
  labels: 94965.0
  loss: 1.0397375500146318
  seconds: 636.4793168249998
  within_0.05_after_flight: 0.78
- round: 9.0
  labels: 100889.0
  loss: 1.0095589066959265
  seconds: 712.0050262709992
  within_0.05_after_flight: 0.935
- round: 10.0
  labels: 106716.0
  loss: 0.9798812276844571
  seconds: 784.3229997310009
  within_0.05_after_flight: 0.86
- round: 11.0
  labels: 112597.0
  loss: 0.9578163218318035
  seconds: 867.2905877939993
  within_0.05_after_flight: 0.925
- round: 12.0
  labels: 118439.0
  loss: 0.9263587578597554
  seconds: 957.9976434769997
  within_0.05_after_flight: 0.91
