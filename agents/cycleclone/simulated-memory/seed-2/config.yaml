run:
  out: /tmp/s22/runs/mem-seed-2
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
  memory: true
  line_fraction: 0.0
command: python -m training.cycle_clone --out /tmp/s22/runs/mem-seed-2 --seed 2 --expert
  simulated --rounds 12 --memory --threads 1
rounds_done: 12
wall_time_s: 770.3
history:
- round: 0.0
  labels: 47489.0
  loss: 2.0851718220141127
  seconds: 78.52100745200005
  expert_within_0.05: 0.9073333333333333
- round: 1.0
  labels: 59504.0
  loss: 1.8248133533710624
  seconds: 111.54670482000006
  within_0.05_after_flight: 0.075
- round: 2.0
  labels: 65807.0
  loss: 1.505299292371982
  seconds: 142.82592368400014
  within_0.05_after_flight: 0.07
- round: 3.0
  labels: 72041.0
  loss: 1.2566152012389047
  seconds: 176.07544447200007
  within_0.05_after_flight: 0.145
- round: 4.0
  labels: 78594.0
  loss: 1.1433952069602267
  seconds: 218.94742599699998
  within_0.05_after_flight: 0.535
- round: 5.0
  labels: 84862.0
  loss: 1.0679871447449152
  seconds: 264.45640963000005
  within_0.05_after_flight: 0.77
- round: 6.0
  labels: 91302.0
  loss: 1.0209513022232122
  seconds: 317.1296785490001
  within_0.05_after_flight: 0.83
- round: 7.0
  labels: 99212.0
  loss: 0.9708990866208478
  seconds: 386.06248016200016
  within_0.05_after_flight: 0.805
- round: 8.0
  labels: 105607.0
  loss: 0.9237095584486225
  seconds: 467.2135506710001
  within_0.05_after_flight: 0.81
- round: 9.0
  labels: 112222.0
  loss: 0.891157513022905
  seconds: 545.7104874470001
  within_0.05_after_flight: 0.84
- round: 10.0
  labels: 119245.0
  loss: 0.8650340525572833
  seconds: 642.71271787
  within_0.05_after_flight: 0.82
- round: 11.0
  labels: 125907.0
  loss: 0.8394614180982891
  seconds: 712.092719346
  within_0.05_after_flight: 0.855
- round: 12.0
  labels: 132105.0
  loss: 0.8223011426184622
  seconds: 770.243865203
  within_0.05_after_flight: 0.87
