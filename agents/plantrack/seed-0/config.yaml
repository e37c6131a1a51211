run:
  out: agents/plantrack/seed-0
  planner: agents/plannet/seed-0/model.pt
  seed: 0
  rounds: 2
  episodes: 128
  horizon: 10.0
  noise: 0.003
  polish_iterations: 8
  replan_error: 0.02
  epochs: 40
  net:
  - 256
  - 256
  - 256
  learning_rate: 0.001
  batch_size: 1024
  near_fraction: 0.25
  planner_states: 8000
  planner_rounds: 3
command: python -m training.plan_track --out /tmp/s20/run_seed0 --seed 0 --rounds
  2 --episodes 128 --horizon 10
history:
- planner_round: 0.0
  own_lands: 0.119375
  landed: 0.801875
  rows: 6415.0
  loss: 0.6784589490756706
  seconds: 427.9568300450046
- planner_round: 1.0
  own_lands: 0.225125
  landed: 0.837625
  rows: 13116.0
  loss: 0.6039961290890286
  seconds: 871.1751431390003
- planner_round: 2.0
  own_lands: 0.288875
  landed: 0.85275
  rows: 19938.0
  loss: 0.5875036590184715
  seconds: 1287.4709043280018
- round: 0.0
  rows: 45453.0
  loss: 0.2308047456759482
  give_up: 0.5194376608804699
  within_0.05_in_flight: 0.2265625
  within_1e-3_in_flight: 0.2265625
  seconds: 1597.307996064992
- round: 1.0
  rows: 96387.0
  loss: 0.4067176252893246
  give_up: 0.7593036405324369
  within_0.05_in_flight: 0.0
  within_1e-3_in_flight: 0.0
  label_correction_ms: 177.96477604494675
  tracker_error_ms: 178.11605940875842
  give_up_agreement: 0.5313739348961402
  seconds: 1900.5694891049934
- round: 2.0
  rows: 147454.0
  loss: 0.4661849320225079
  give_up: 0.8282311771806801
  within_0.05_in_flight: 0.0
  within_1e-3_in_flight: 0.0
  label_correction_ms: 203.89065530864474
  tracker_error_ms: 202.39624046756649
  give_up_agreement: 0.9129574872226682
  seconds: 2203.428976049996
