run:
  out: /tmp/bb/runs/pn0
  seed: 0
  episodes: 400
  horizon: 6.0
  rounds: 4
  round_episodes: 256
  label_every: 4
  fresh: 400
  polish_iterations: 10
  epochs: 30
  net:
  - 512
  - 512
  - 512
  learning_rate: 0.001
  batch_size: 1024
  near_fraction: 0.25
command: python -m training.plan_net --out /tmp/bb/runs/pn0 --seed 0 --episodes 400
  --rounds 4 --round-episodes 256 --epochs 30 --threads 2
history:
- round: 0.0
  rows: 57210.0
  loss: 0.5091188918208559
  seconds: 324.9132168549986
- round: 1.0
  rows: 58257.0
  states: 72570.0
  loss: 0.3984097452650053
  within_0.05_after_flight: 0.0546875
  seconds: 545.3242647749976
- round: 2.0
  rows: 60066.0
  states: 87930.0
  loss: 0.321789772746383
  within_0.05_after_flight: 0.05078125
  seconds: 788.1732006719976
- round: 3.0
  rows: 62064.0
  states: 103290.0
  loss: 0.26030932097559156
  within_0.05_after_flight: 0.04296875
  seconds: 1129.3028977219983
- round: 4.0
  rows: 63796.0
  states: 118650.0
  loss: 0.21356125198469558
  within_0.05_after_flight: 0.04296875
  seconds: 1581.974675090998
