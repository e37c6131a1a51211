out: /tmp/apg/v2
env_id: Underactuated2R-v0
seed: 0
iterations: 2000
batch_size: 256
horizon: 8.0
learning_rate: 0.001
grad_clip: 1.0
net:
- 128
- 128
near_fraction: 0.25
near_range: 0.3
velocity_weight: 0.5
smoothing: 0.001
speed_margin: 0.8
speed_penalty: 10.0
init_from: /tmp/apg/bc-ref/model.zip
checkpoint_every: 50
env_kwargs: {}
algo: ppo
method: analytic policy gradient (backpropagation through the reduced model)
normalize: false
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
iterations_done: 350
train_seconds: 998.3
sample_steps: 28672000
command: python -m training.apg --out /tmp/apg/v2 --seed 0 --iterations 2000 --batch-size
  256 --horizon 8 --net 128 128 --init-from /tmp/apg/bc-ref/model.zip --checkpoint-every
  50
