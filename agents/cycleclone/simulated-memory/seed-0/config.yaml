run:
  out: /tmp/s22/runs/mem-seed-0
  seed: 0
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
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s22/runs/mem-seed-0 --seed 0 --expert
  simulated --rounds 12 --memory --threads 1
rounds_done: 12
wall_time_s: 686.5
history:
- round: 0.0
  labels: 48136.0
  loss: 2.0205593178671264
  seconds: 85.05678320700002
  expert_within_0.05: 0.9013333333333333
- round: 1.0
  labels: 63203.0
  loss: 1.7002399150660137
  seconds: 121.72724668000001
  within_0.05_after_flight: 0.015
- round: 2.0
  labels: 69768.0
  loss: 1.5063388528606239
  seconds: 158.429448025
  within_0.05_after_flight: 0.11
- round: 3.0
  labels: 76137.0
  loss: 1.2651343489719724
  seconds: 193.01968361500002
  within_0.05_after_flight: 0.07
- round: 4.0
  labels: 82897.0
  loss: 1.1166890610952203
  seconds: 229.16318109000002
  within_0.05_after_flight: 0.145
- round: 5.0
  labels: 89897.0
  loss: 1.0258340610723662
  seconds: 270.89463926900004
  within_0.05_after_flight: 0.315
- round: 6.0
  labels: 96645.0
  loss: 0.9683788166030601
  seconds: 317.656083206
  within_0.05_after_flight: 0.555
- round: 7.0
  labels: 103219.0
  loss: 0.9270599438368285
  seconds: 375.44991868000005
  within_0.05_after_flight: 0.725
- round: 8.0
  labels: 110124.0
  loss: 0.8888959004787115
  seconds: 434.297465286
  within_0.05_after_flight: 0.72
- round: 9.0
  labels: 116837.0
  loss: 0.8600220443281353
  seconds: 494.718818679
  within_0.05_after_flight: 0.805
- round: 10.0
  labels: 123889.0
  loss: 0.8369733524697394
  seconds: 553.063769265
  within_0.05_after_flight: 0.76
- round: 11.0
  labels: 130724.0
  loss: 0.8152314988407064
  seconds: 616.169778837
  within_0.05_after_flight: 0.825
- round: 12.0
  labels: 137335.0
  loss: 0.8006495987517896
  seconds: 686.519586977
  within_0.05_after_flight: 0.835
