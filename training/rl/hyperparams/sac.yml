Underactuated2R-v0: &sac-defaults
  n_envs: 1
  n_timesteps: !!float 1e5
  policy: 'MlpPolicy'
  normalize: false
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  gamma: 0.995
  tau: 0.01
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256])"

Underactuated2RPaper-v0:
  <<: *sac-defaults

# Goal-conditioned variant with HER; success is learned at a coarse tolerance (0.05 rad, rad/s).
Underactuated2RGoal-v0:
  <<: *sac-defaults
  policy: 'MultiInputPolicy'
  replay_buffer_class: 'HerReplayBuffer'
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future')"
  env_kwargs:
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
