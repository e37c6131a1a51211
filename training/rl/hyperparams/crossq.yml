# rl-baselines3-zoo format (sb3-contrib's CrossQ: batch-normalized critics, no target networks;
# the zoo's defaults for continuous control).
Underactuated2R-v0: &crossq-defaults
  n_envs: 1
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: false
  learning_rate: !!float 1e-3
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.99
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], qf=[1024, 1024]))"

Underactuated2RPaper-v0:
  <<: *crossq-defaults

Underactuated2RGoal-v0:
  <<: *crossq-defaults
  policy: 'MultiInputPolicy'
  replay_buffer_class: 'HerReplayBuffer'
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future')"
  env_kwargs:
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
    max_episode_steps: 400
