run:
  out: /tmp/s22/runs/r12-seed-2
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
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s22/runs/r12-seed-2 --seed 2 --expert
  simulated --rounds 12
rounds_done: 12
wall_time_s: 453.9
history:
- round: 0.0
  labels: 48127.0
  loss: 2.0317949159246367
  seconds: 57.38331424200442
  expert_within_0.05: 0.8966666666666666
- round: 1.0
  labels: 59508.0
  loss: 1.7206508071141962
  seconds: 80.7732809529989
  within_0.05_after_flight: 0.15
- round: 2.0
  labels: 65734.0
  loss: 1.4348251937887742
  seconds: 104.69706234600744
  within_0.05_after_flight: 0.055
- round: 3.0
  labels: 72012.0
  loss: 1.2528066381192144
  seconds: 130.63159214900224
  within_0.05_after_flight: 0.165
- round: 4.0
  labels: 78689.0
  loss: 1.1201934342063837
  seconds: 158.43935426000098
  within_0.05_after_flight: 0.42
- round: 5.0
  labels: 84895.0
  loss: 1.0474439709485226
  seconds: 188.04306912000175
  within_0.05_after_flight: 0.68
- round: 6.0
  labels: 91310.0
  loss: 0.9983306916986469
  seconds: 219.60892491300183
  within_0.05_after_flight: 0.76
- round: 7.0
  labels: 98887.0
  loss: 0.9542509559030541
  seconds: 253.6504233040032
  within_0.05_after_flight: 0.805
- round: 8.0
  labels: 105413.0
  loss: 0.9124332632730844
  seconds: 289.23377453300054
  within_0.05_after_flight: 0.78
- round: 9.0
  labels: 112011.0
  loss: 0.8827777040593162
  seconds: 327.3167442970007
  within_0.05_after_flight: 0.87
- round: 10.0
  labels: 119013.0
  loss: 0.8524666254634584
  seconds: 367.20444990899705
  within_0.05_after_flight: 0.8
- round: 11.0
  labels: 125679.0
  loss: 0.8299233027122725
  seconds: 409.947268436008
  within_0.05_after_flight: 0.85
- round: 12.0
  labels: 131994.0
  loss: 0.8072113392000724
  seconds: 453.8839005810005
  within_0.05_after_flight: 0.87
