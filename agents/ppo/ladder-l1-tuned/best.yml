# study ppo-ladder-l1: trial 1, score 0.800002 at tolerance 0.05
Underactuated2R-v0:
  n_envs: 256
  n_timesteps: 1000000.0
  policy: MlpPolicy
  normalize: true
  n_steps: 128
  batch_size: 4096
  gae_lambda: 0.973051483418039
  gamma: 0.999
  n_epochs: 5
  ent_coef: 1.0755883172701298e-07
  learning_rate: 2.3477748125422217e-05
  clip_range: 0.1
  policy_kwargs: dict(log_std_init=-1.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))
  env_kwargs:
    goal_range: 0.2
    steering_range: 0.1
    init_velocity_range: 0.0
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
    terminate_on_success: false
    success_bonus: 1.0
    max_episode_steps: 400
    velocity_limit_penalty: 10
  env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
