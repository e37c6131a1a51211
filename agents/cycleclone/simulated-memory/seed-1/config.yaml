run:
  out: /tmp/s22/runs/mem-seed-1
  seed: 1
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
command: python -m training.cycle_clone --out /tmp/s22/runs/mem-seed-1 --seed 1 --expert
  simulated --rounds 12 --memory --threads 1
rounds_done: 12
wall_time_s: 662.1
history:
- round: 0.0
  labels: 48428.0
  loss: 1.944980998766691
  seconds: 82.20441503400002
  expert_within_0.05: 0.9006666666666666
- round: 1.0
  labels: 58504.0
  loss: 1.650552614074586
  seconds: 116.07569619999998
  within_0.05_after_flight: 0.045
- round: 2.0
  labels: 64911.0
  loss: 1.4338381735034964
  seconds: 148.40471285400002
  within_0.05_after_flight: 0.07
- round: 3.0
  labels: 71021.0
  loss: 1.2546878611869763
  seconds: 187.00964806200005
  within_0.05_after_flight: 0.215
- round: 4.0
  labels: 77814.0
  loss: 1.121269287959978
  seconds: 224.792261182
  within_0.05_after_flight: 0.45
- round: 5.0
  labels: 84982.0
  loss: 1.0435982765973784
  seconds: 267.628879163
  within_0.05_after_flight: 0.555
- round: 6.0
  labels: 92128.0
  loss: 0.9766718904439589
  seconds: 312.591104046
  within_0.05_after_flight: 0.795
- round: 7.0
  labels: 98977.0
  loss: 0.9399035946199392
  seconds: 369.24393670499995
  within_0.05_after_flight: 0.77
- round: 8.0
  labels: 105679.0
  loss: 0.904275778749321
  seconds: 424.89214114099997
  within_0.05_after_flight: 0.87
- round: 9.0
  labels: 112229.0
  loss: 0.8717086171880608
  seconds: 480.556219978
  within_0.05_after_flight: 0.835
- round: 10.0
  labels: 119191.0
  loss: 0.8434862595589203
  seconds: 535.868997823
  within_0.05_after_flight: 0.84
- round: 11.0
  labels: 125763.0
  loss: 0.8182173841102715
  seconds: 593.3533058969999
  within_0.05_after_flight: 0.89
- round: 12.0
  labels: 132342.0
  loss: 0.7926449039057659
  seconds: 662.091740307
  within_0.05_after_flight: 0.85
