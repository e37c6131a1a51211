run:
  out: /tmp/s23/runs/brake-seed-0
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
  brake: true
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s23/runs/brake-seed-0 --seed 0
  --expert simulated --rounds 12 --memory --brake --threads 1
rounds_done: 12
wall_time_s: 961.5
history:
- round: 0.0
  labels: 43090.0
  loss: 2.494904176390456
  seconds: 120.75958100699972
  expert_within_0.05: 0.9473333333333334
- round: 1.0
  labels: 53135.0
  loss: 2.4211436273866127
  seconds: 215.6651462509999
  within_0.05_after_flight: 0.01
- round: 2.0
  labels: 59979.0
  loss: 1.9462838087131358
  seconds: 277.0332739059995
  within_0.05_after_flight: 0.115
- round: 3.0
  labels: 65889.0
  loss: 1.6357232486123925
  seconds: 334.18729261299995
  within_0.05_after_flight: 0.14
- round: 4.0
  labels: 71476.0
  loss: 1.4414303884834987
  seconds: 391.09723868199944
  within_0.05_after_flight: 0.315
- round: 5.0
  labels: 77448.0
  loss: 1.3236874275347403
  seconds: 451.40950972599967
  within_0.05_after_flight: 0.64
- round: 6.0
  labels: 83646.0
  loss: 1.2402852377342453
  seconds: 508.45572514099877
  within_0.05_after_flight: 0.785
- round: 7.0
  labels: 89705.0
  loss: 1.1693453228039776
  seconds: 571.9302452489992
  within_0.05_after_flight: 0.855
- round: 8.0
  labels: 95525.0
  loss: 1.114087803907277
  seconds: 642.297180517
  within_0.05_after_flight: 0.885
- round: 9.0
  labels: 101381.0
  loss: 1.0803050288019964
  seconds: 716.0408344949992
  within_0.05_after_flight: 0.865
- round: 10.0
  labels: 107412.0
  loss: 1.0363544809331273
  seconds: 787.5840314369998
  within_0.05_after_flight: 0.92
- round: 11.0
  labels: 113336.0
  loss: 1.0081597416236152
  seconds: 871.6153871329989
  within_0.05_after_flight: 0.93
- round: 12.0
  labels: 119270.0
  loss: 0.9753100718537969
  seconds: 961.5349893160001
  within_0.05_after_flight: 0.945
