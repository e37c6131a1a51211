run:
  out: /tmp/s22/runs/r12-seed-1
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
command: python -m training.cycle_clone --out /tmp/s22/runs/r12-seed-1 --seed 1 --expert
  simulated --rounds 12
rounds_done: 12
wall_time_s: 613.0
history:
- round: 0.0
  labels: 48927.0
  loss: 1.7665662583376611
  seconds: 77.25989429799665
  expert_within_0.05: 0.8893333333333333
- round: 1.0
  labels: 58862.0
  loss: 1.5939282654606115
  seconds: 106.7171812870074
  within_0.05_after_flight: 0.085
- round: 2.0
  labels: 65205.0
  loss: 1.409359499625876
  seconds: 138.98188311900594
  within_0.05_after_flight: 0.17
- round: 3.0
  labels: 71649.0
  loss: 1.1970904042368768
  seconds: 172.00583617799566
  within_0.05_after_flight: 0.255
- round: 4.0
  labels: 78669.0
  loss: 1.0985608587220281
  seconds: 211.59381606499664
  within_0.05_after_flight: 0.47
- round: 5.0
  labels: 85530.0
  loss: 1.0388977147564753
  seconds: 255.17046298000787
  within_0.05_after_flight: 0.615
- round: 6.0
  labels: 92702.0
  loss: 0.9870723191183292
  seconds: 297.6986690000049
  within_0.05_after_flight: 0.73
- round: 7.0
  labels: 99674.0
  loss: 0.9417563208411946
  seconds: 346.5047344860068
  within_0.05_after_flight: 0.755
- round: 8.0
  labels: 106372.0
  loss: 0.9028015192618417
  seconds: 398.30663128200104
  within_0.05_after_flight: 0.81
- round: 9.0
  labels: 113045.0
  loss: 0.8696731933072559
  seconds: 452.2498328780057
  within_0.05_after_flight: 0.86
- round: 10.0
  labels: 119777.0
  loss: 0.8480525535982094
  seconds: 505.4188934880076
  within_0.05_after_flight: 0.83
- round: 11.0
  labels: 126243.0
  loss: 0.821674386145623
  seconds: 562.6257625809958
  within_0.05_after_flight: 0.88
- round: 12.0
  labels: 133069.0
  loss: 0.800214521731854
  seconds: 613.0391888820013
  within_0.05_after_flight: 0.865
