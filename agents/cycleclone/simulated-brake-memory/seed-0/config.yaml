run:
  out: /tmp/s23/runs/brake20-seed-0
  seed: 0
  episodes: 1500
  horizon: 100.0
  rounds: 20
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
  brake: true
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s23/runs/brake20-seed-0 --seed
  0 --expert simulated --rounds 20 --memory --brake --threads 1
rounds_done: 20
wall_time_s: 1931.9
history:
- round: 0.0
  labels: 43090.0
  loss: 2.494904176390456
  seconds: 133.8723638650008
  expert_within_0.05: 0.9473333333333334
- round: 1.0
  labels: 53135.0
  loss: 2.4211436273866127
  seconds: 218.59464993000074
  within_0.05_after_flight: 0.01
- round: 2.0
  labels: 59979.0
  loss: 1.9462838087131358
  seconds: 288.68587128999934
  within_0.05_after_flight: 0.115
- round: 3.0
  labels: 65889.0
  loss: 1.6357232486123925
  seconds: 351.2391032550004
  within_0.05_after_flight: 0.14
- round: 4.0
  labels: 71476.0
  loss: 1.4414303884834987
  seconds: 417.7201913450008
  within_0.05_after_flight: 0.315
- round: 5.0
  labels: 77448.0
  loss: 1.3236874275347403
  seconds: 495.9011071240002
  within_0.05_after_flight: 0.64
- round: 6.0
  labels: 83646.0
  loss: 1.2402852377342453
  seconds: 595.3407690629992
  within_0.05_after_flight: 0.785
- round: 7.0
  labels: 89705.0
  loss: 1.1693453228039776
  seconds: 701.1299777709992
  within_0.05_after_flight: 0.855
- round: 8.0
  labels: 95525.0
  loss: 1.114087803907277
  seconds: 812.6962659509991
  within_0.05_after_flight: 0.885
- round: 9.0
  labels: 101381.0
  loss: 1.0803050288019964
  seconds: 936.5043762049991
  within_0.05_after_flight: 0.865
- round: 10.0
  labels: 107412.0
  loss: 1.0363544809331273
  seconds: 1058.5020888609997
  within_0.05_after_flight: 0.92
- round: 11.0
  labels: 113336.0
  loss: 1.0081597416236152
  seconds: 1166.0339954789997
  within_0.05_after_flight: 0.93
- round: 12.0
  labels: 119270.0
  loss: 0.9753100718537969
  seconds: 1261.6333229779993
  within_0.05_after_flight: 0.945
- round: 13.0
  labels: 125019.0
  loss: 0.947700556612067
  seconds: 1346.9749658790006
  within_0.05_after_flight: 0.915
- round: 14.0
  labels: 130894.0
  loss: 0.9267215593388635
  seconds: 1418.7017251609996
  within_0.05_after_flight: 0.925
- round: 15.0
  labels: 136982.0
  loss: 0.9125434235335562
  seconds: 1495.656865682
  within_0.05_after_flight: 0.95
- round: 16.0
  labels: 142941.0
  loss: 0.8961021781994336
  seconds: 1573.9870332190003
  within_0.05_after_flight: 0.935
- round: 17.0
  labels: 148762.0
  loss: 0.883649905470043
  seconds: 1653.5663495469998
  within_0.05_after_flight: 0.95
- round: 18.0
  labels: 154785.0
  loss: 0.8662531591144863
  seconds: 1742.8879527900008
  within_0.05_after_flight: 0.96
- round: 19.0
  labels: 160796.0
  loss: 0.85087791945158
  seconds: 1834.2136771679998
  within_0.05_after_flight: 0.95
- round: 20.0
  labels: 166642.0
  loss: 0.8336101094970876
  seconds: 1931.8709687089995
  within_0.05_after_flight: 0.96
