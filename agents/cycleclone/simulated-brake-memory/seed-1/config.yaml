run:
  out: /tmp/s23/runs/brake-seed-1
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
  brake: true
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s23/runs/brake-seed-1 --seed 1
  --expert simulated --rounds 12 --memory --brake --threads 1
rounds_done: 12
wall_time_s: 965.2
history:
- round: 0.0
  labels: 43228.0
  loss: 2.230095911679021
  seconds: 122.79608899999948
  expert_within_0.05: 0.9473333333333334
- round: 1.0
  labels: 53039.0
  loss: 2.2431666227700418
  seconds: 234.95330642499903
  within_0.05_after_flight: 0.015
- round: 2.0
  labels: 60117.0
  loss: 1.8515088745705222
  seconds: 294.75284490800004
  within_0.05_after_flight: 0.21
- round: 3.0
  labels: 65907.0
  loss: 1.5759473124193897
  seconds: 349.28835127899947
  within_0.05_after_flight: 0.13
- round: 4.0
  labels: 71567.0
  loss: 1.3899942762583504
  seconds: 405.86928309999894
  within_0.05_after_flight: 0.355
- round: 5.0
  labels: 77331.0
  loss: 1.294210477769926
  seconds: 461.1346309620003
  within_0.05_after_flight: 0.5
- round: 6.0
  labels: 83328.0
  loss: 1.2611747091999435
  seconds: 517.3637134219989
  within_0.05_after_flight: 0.74
- round: 7.0
  labels: 89259.0
  loss: 1.2269370082587732
  seconds: 581.6148376729998
  within_0.05_after_flight: 0.73
- round: 8.0
  labels: 94946.0
  loss: 1.1739715465028229
  seconds: 650.4592664659995
  within_0.05_after_flight: 0.87
- round: 9.0
  labels: 100772.0
  loss: 1.1318911538725784
  seconds: 722.4385520039996
  within_0.05_after_flight: 0.885
- round: 10.0
  labels: 106751.0
  loss: 1.0947287018684968
  seconds: 795.2709257999995
  within_0.05_after_flight: 0.87
- round: 11.0
  labels: 112651.0
  loss: 1.0680014973908967
  seconds: 878.5491347709994
  within_0.05_after_flight: 0.875
- round: 12.0
  labels: 118335.0
  loss: 1.0364061594523168
  seconds: 965.213351155
  within_0.05_after_flight: 0.855
