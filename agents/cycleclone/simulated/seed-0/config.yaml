run:
  out: /tmp/s22/runs/r12-seed-0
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
command: python -m training.cycle_clone --out /tmp/s22/runs/r12-seed-0 --seed 0 --expert
  simulated --rounds 12
rounds_done: 12
wall_time_s: 616.4
history:
- round: 0.0
  labels: 48596.0
  loss: 1.9538379888866593
  seconds: 79.35711972300487
  expert_within_0.05: 0.8926666666666667
- round: 1.0
  labels: 59535.0
  loss: 1.708111288498058
  seconds: 109.56586700900516
  within_0.05_after_flight: 0.04
- round: 2.0
  labels: 66464.0
  loss: 1.5133379426895568
  seconds: 141.72575178499392
  within_0.05_after_flight: 0.15
- round: 3.0
  labels: 72693.0
  loss: 1.3187073651830508
  seconds: 174.71950208999624
  within_0.05_after_flight: 0.26
- round: 4.0
  labels: 79680.0
  loss: 1.1787524000229126
  seconds: 213.32623149199935
  within_0.05_after_flight: 0.58
- round: 5.0
  labels: 86921.0
  loss: 1.0989919578338825
  seconds: 259.3128543109924
  within_0.05_after_flight: 0.745
- round: 6.0
  labels: 93791.0
  loss: 1.054600932710446
  seconds: 302.7987474709953
  within_0.05_after_flight: 0.65
- round: 7.0
  labels: 100566.0
  loss: 1.0072437431908872
  seconds: 349.68977664099657
  within_0.05_after_flight: 0.83
- round: 8.0
  labels: 107670.0
  loss: 0.9572981386261309
  seconds: 401.56650252199324
  within_0.05_after_flight: 0.865
- round: 9.0
  labels: 114595.0
  loss: 0.9137435271772312
  seconds: 454.3367595210002
  within_0.05_after_flight: 0.825
- round: 10.0
  labels: 121913.0
  loss: 0.8811678029782286
  seconds: 505.4955264339951
  within_0.05_after_flight: 0.835
- round: 11.0
  labels: 128930.0
  loss: 0.8455654050975999
  seconds: 562.7994218149979
  within_0.05_after_flight: 0.85
- round: 12.0
  labels: 135645.0
  loss: 0.8166021032151279
  seconds: 616.3597045880015
  within_0.05_after_flight: 0.855
