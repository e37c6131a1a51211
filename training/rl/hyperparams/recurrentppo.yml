# rl-baselines3-zoo format (sb3-contrib's RecurrentPPO, an LSTM actor and critic): the policy can
# remember where it is in a maneuver, which a feedforward policy must read off the state.
Underactuated2R-v0: &recurrentppo-defaults
  n_envs: 8
  n_timesteps: !!float 2e6
  policy: 'MlpLstmPolicy'
  normalize: true
  n_steps: 512
  batch_size: 512
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: !!float 3e-4
  clip_range: 0.2
  policy_kwargs: "dict(lstm_hidden_size=128, net_arch=dict(pi=[128], vf=[128]))"

Underactuated2RPaper-v0:
  <<: *recurrentppo-defaults

Underactuated2RGoal-v0:
  <<: *recurrentppo-defaults
  policy: 'MultiInputLstmPolicy'
  env_kwargs:
    angle_tolerance: 0.05
    velocity_tolerance: 0.05
