out: /tmp/apg/s0
env_id: Underactuated2R-v0
seed: 0
iterations: 3000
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
checkpoint_every: 100
env_kwargs: {}
algo: ppo
method: analytic policy gradient (backpropagation through the reduced model)
normalize: false
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
iterations_done: 300
train_seconds: 893.2
sample_steps: 24576000
command: python -m training.apg --out /tmp/apg/s0 --seed 0 --iterations 3000 --batch-size
  256 --horizon 8 --checkpoint-every 100
