run:
  out: /tmp/s19/runs/final-0
  seed: 0
  episodes: 1500
  horizon: 100.0
  rounds: 3
  round_episodes: 200
  epochs: 60
  net:
  - 512
  - 512
  - 512
  learning_rate: 0.001
  batch_size: 1024
  near_fraction: 0.25
  max_len: 160
  expert_noise: 0.0
command: python -m training.chunking --out /tmp/s19/runs/final-0 --seed 0 --episodes
  1500 --horizon 100 --rounds 3 --round-episodes 200 --epochs 60 --threads 2 --expert-noise
  0
rounds_done: 2
wall_time_s: 1284.0
history:
- round: 0.0
  labels: 40670.0
  loss: 1.905497193037511
  seconds: 235.96719505299552
  expert_within_0.05: 0.9886666666666667
- round: 1.0
  labels: 71605.0
  loss: 1.256399928686897
  seconds: 820.187623136997
  within_0.05_after_flight: 0.0
- round: 2.0
  labels: 89625.0
  loss: 0.984220550116801
  seconds: 1283.9998248849952
  within_0.05_after_flight: 0.0
