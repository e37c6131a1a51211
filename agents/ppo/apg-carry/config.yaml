out: /tmp/apg/v4
env_id: Underactuated2R-v0
seed: 1
iterations: 1500
batch_size: 256
horizon: 8.0
learning_rate: 0.0005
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
carry_fraction: 0.5
action_noise: 0.0
init_from: /tmp/apg/v2_snap/model.zip
checkpoint_every: 50
env_kwargs: {}
algo: ppo
method: analytic policy gradient (backpropagation through the reduced model)
normalize: false
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
iterations_done: 650
train_seconds: 1979.2
sample_steps: 53248000
command: python -m training.apg --out /tmp/apg/v4 --seed 1 --iterations 1500 --batch-size
  256 --horizon 8 --net 128 128 --init-from /tmp/apg/v2_snap/model.zip --carry-fraction
  0.5 --learning-rate 5e-4 --checkpoint-every 50
