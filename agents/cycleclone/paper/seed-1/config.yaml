run:
  out: /tmp/cc/seed-1
  seed: 1
  episodes: 1500
  horizon: 100.0
  rounds: 6
  round_episodes: 200
  epochs: 40
  net:
  - 256
  - 256
  - 256
  learning_rate: 0.001
  batch_size: 512
  near_fraction: 0.25
command: python -m training.cycle_clone --out /tmp/cc/seed-1 --seed 1
rounds_done: 6
wall_time_s: 290.7
history:
- round: 0.0
  labels: 61439.0
  loss: 1.20257255560478
  seconds: 59.314374515990494
  expert_within_0.05: 0.7773333333333333
- round: 1.0
  labels: 71980.0
  loss: 0.9928428233315727
  seconds: 84.72132143098861
  within_0.05_after_flight: 0.19
- round: 2.0
  labels: 80371.0
  loss: 0.8775012900727239
  seconds: 114.55689338299271
  within_0.05_after_flight: 0.545
- round: 3.0
  labels: 88341.0
  loss: 0.7343615337554689
  seconds: 149.19651203899411
  within_0.05_after_flight: 0.705
- round: 4.0
  labels: 97583.0
  loss: 0.630024638370495
  seconds: 202.25906136499543
  within_0.05_after_flight: 0.73
- round: 5.0
  labels: 106751.0
  loss: 0.5534727546739047
  seconds: 248.6958640209923
  within_0.05_after_flight: 0.7
- round: 6.0
  labels: 116309.0
  loss: 0.5008772161363626
  seconds: 290.7420089919906
  within_0.05_after_flight: 0.635
