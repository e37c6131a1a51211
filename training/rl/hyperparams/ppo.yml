# rl-baselines3-zoo format: one entry per env id. Keys other than the zoo's own
# (n_envs, n_timesteps, policy, normalize, env_kwargs) go to the algorithm's constructor.
Underactuated2R-v0: &ppo-defaults
  n_envs: 8
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: true
  n_steps: 1024
  batch_size: 256
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: !!float 3e-4
  clip_range: 0.2
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], vf=[256, 256]))"

Underactuated2RPaper-v0:
  <<: *ppo-defaults
