run:
  out: /tmp/cc/p3-seed-2
  seed: 2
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
command: python -m training.cycle_clone --out /tmp/cc/p3-seed-2 --seed 2
rounds_done: 6
wall_time_s: 389.3
history:
- round: 0.0
  labels: 57768.0
  loss: 1.1691619578102523
  seconds: 74.32260701600171
  expert_within_0.05: 0.7986666666666666
- round: 1.0
  labels: 69049.0
  loss: 0.9089617920874182
  seconds: 109.78032342299412
  within_0.05_after_flight: 0.06
- round: 2.0
  labels: 79250.0
  loss: 0.7823036660516299
  seconds: 152.04359820199898
  within_0.05_after_flight: 0.63
- round: 3.0
  labels: 88181.0
  loss: 0.7057556284297123
  seconds: 194.1548415819998
  within_0.05_after_flight: 0.665
- round: 4.0
  labels: 96547.0
  loss: 0.6379442644802438
  seconds: 237.78035261399054
  within_0.05_after_flight: 0.74
- round: 5.0
  labels: 104807.0
  loss: 0.5735643128837054
  seconds: 310.7581085959973
  within_0.05_after_flight: 0.76
- round: 6.0
  labels: 113209.0
  loss: 0.5190266191910416
  seconds: 389.2750040969986
  within_0.05_after_flight: 0.745
