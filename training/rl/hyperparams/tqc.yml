# rl-baselines3-zoo format (sb3-contrib's TQC). The goal variant follows the zoo's robotics recipe
# (HER with the 'future' strategy and 4 sampled goals, tau 0.05) with three changes:
# - gamma 0.99, not 0.95: 0.95 discounts a goal 100 steps (2.5 s, a short maneuver) away to 0.6% of its
#   value, so the sparse -1/0 return could not tell "reached in 2.5 s" from "never"; 0.99 keeps 37%;
# - 2x256 networks and batch 256, not 3x512 and 2048: on one CPU core the recipe made fewer than 5
#   env steps/s once learning started (no log line in 6 min), which would take days for 1M steps;
# - episodes of 10 s (400 steps): the minimum-time maneuvers take 1.4-5 s.
Underactuated2R-v0: &tqc-defaults
  n_envs: 1
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: false
  learning_rate: !!float 1e-3
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.99
  tau: 0.005
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256], n_critics=2)"

Underactuated2RPaper-v0:
  <<: *tqc-defaults

Underactuated2RGoal-v0:
  <<: *tqc-defaults
  policy: 'MultiInputPolicy'
  tau: 0.05
  learning_starts: 10000
  replay_buffer_class: 'HerReplayBuffer'
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future')"
  env_kwargs:
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
    max_episode_steps: 400
