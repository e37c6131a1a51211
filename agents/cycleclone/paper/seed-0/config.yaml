run:
  out: /tmp/cc/seed-0
  seed: 0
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
command: python -m training.cycle_clone --out /tmp/cc/seed-0 --seed 0
rounds_done: 6
wall_time_s: 308.5
history:
- round: 0.0
  labels: 61003.0
  loss: 1.179365459775158
  seconds: 59.130400008987635
  expert_within_0.05: 0.782
- round: 1.0
  labels: 76799.0
  loss: 0.8202326123289976
  seconds: 87.50937317599892
  within_0.05_after_flight: 0.01
- round: 2.0
  labels: 86665.0
  loss: 0.7005108259508671
  seconds: 119.43048046299373
  within_0.05_after_flight: 0.335
- round: 3.0
  labels: 95043.0
  loss: 0.6377265014608602
  seconds: 159.6313104449946
  within_0.05_after_flight: 0.66
- round: 4.0
  labels: 103264.0
  loss: 0.5676791570967552
  seconds: 216.24773801398987
  within_0.05_after_flight: 0.71
- round: 5.0
  labels: 112198.0
  loss: 0.5206287103438008
  seconds: 262.1614920229913
  within_0.05_after_flight: 0.695
- round: 6.0
  labels: 120440.0
  loss: 0.48309631702393957
  seconds: 308.53555185798905
  within_0.05_after_flight: 0.685
