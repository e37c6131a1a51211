run:
  out: /tmp/cc/p3-seed-0
  seed: 0
  episodes: 1500
  horizon: 100.0
  rounds: 6
  round_episodes: 200
  epochs: 40
  net:
  - 256
  - 256
  - 256
  learning_rate: 0.001
  batch_size: 512
  near_fraction: 0.25
  expert: paper
command: python -m training.cycle_clone --out /tmp/cc/p3-seed-0 --seed 0
rounds_done: 6
wall_time_s: 433.3
history:
- round: 0.0
  labels: 61003.0
  loss: 1.1421393154117023
  seconds: 79.76628094400803
  expert_within_0.05: 0.782
- round: 1.0
  labels: 71386.0
  loss: 1.0007205635315064
  seconds: 125.75602582700958
  within_0.05_after_flight: 0.3
- round: 2.0
  labels: 80343.0
  loss: 0.8255828380779089
  seconds: 176.52146443699894
  within_0.05_after_flight: 0.565
- round: 3.0
  labels: 87793.0
  loss: 0.703222204912357
  seconds: 232.04594311700203
  within_0.05_after_flight: 0.69
- round: 4.0
  labels: 96163.0
  loss: 0.6043367101449386
  seconds: 296.38752555201063
  within_0.05_after_flight: 0.665
- round: 5.0
  labels: 105364.0
  loss: 0.5431927927561082
  seconds: 362.3823269410059
  within_0.05_after_flight: 0.7
- round: 6.0
  labels: 113843.0
  loss: 0.5110665217870386
  seconds: 433.28775680800027
  within_0.05_after_flight: 0.705
