Underactuated2R-v0: &td3-defaults
  n_envs: 1
  n_timesteps: !!float 1e5
  policy: 'MlpPolicy'
  normalize: false
  learning_rate: !!float 1e-3
  buffer_size: 300000
  batch_size: 256
  gamma: 0.995
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  noise_type: 'normal'
  noise_std: 0.2
  policy_kwargs: "dict(net_arch=[256, 256])"

Underactuated2RPaper-v0:
  <<: *td3-defaults

Underactuated2RGoal-v0:
  <<: *td3-defaults
  policy: 'MultiInputPolicy'
  replay_buffer_class: 'HerReplayBuffer'
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future')"
  env_kwargs:
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
