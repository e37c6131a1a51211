run:
  out: /tmp/cc/p3-seed-1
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
  expert: paper
command: python -m training.cycle_clone --out /tmp/cc/p3-seed-1 --seed 1
rounds_done: 6
wall_time_s: 455.4
history:
- round: 0.0
  labels: 61439.0
  loss: 1.0757313392911234
  seconds: 82.0894002510031
  expert_within_0.05: 0.7773333333333333
- round: 1.0
  labels: 72269.0
  loss: 0.8534347681095994
  seconds: 131.26875559499604
  within_0.05_after_flight: 0.455
- round: 2.0
  labels: 83380.0
  loss: 0.7268606476773458
  seconds: 183.0294790360058
  within_0.05_after_flight: 0.575
- round: 3.0
  labels: 91516.0
  loss: 0.6181382280144483
  seconds: 240.17351649199554
  within_0.05_after_flight: 0.7
- round: 4.0
  labels: 100758.0
  loss: 0.5410117619862834
  seconds: 307.2193974440015
  within_0.05_after_flight: 0.755
- round: 5.0
  labels: 110227.0
  loss: 0.49406589918861327
  seconds: 375.9106157119968
  within_0.05_after_flight: 0.625
- round: 6.0
  labels: 120109.0
  loss: 0.44930992522009544
  seconds: 455.43214231899765
  within_0.05_after_flight: 0.71
