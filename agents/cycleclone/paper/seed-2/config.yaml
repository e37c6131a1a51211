run:
  out: /tmp/cc/seed-2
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
command: python -m training.cycle_clone --out /tmp/cc/seed-2 --seed 2
rounds_done: 6
wall_time_s: 259.4
history:
- round: 0.0
  labels: 57768.0
  loss: 1.1021893622389527
  seconds: 48.54190412898606
  expert_within_0.05: 0.7986666666666666
- round: 1.0
  labels: 71514.0
  loss: 0.9354156106997981
  seconds: 75.3984384219948
  within_0.05_after_flight: 0.175
- round: 2.0
  labels: 81795.0
  loss: 0.7937109748048781
  seconds: 106.38858567699208
  within_0.05_after_flight: 0.61
- round: 3.0
  labels: 90679.0
  loss: 0.7041034111609421
  seconds: 140.87525456098956
  within_0.05_after_flight: 0.66
- round: 4.0
  labels: 99086.0
  loss: 0.6265449677812912
  seconds: 177.74310326199338
  within_0.05_after_flight: 0.755
- round: 5.0
  labels: 107006.0
  loss: 0.5632403368054467
  seconds: 215.99693352199392
  within_0.05_after_flight: 0.7
- round: 6.0
  labels: 115277.0
  loss: 0.5086927775920874
  seconds: 259.4140916149918
  within_0.05_after_flight: 0.675
