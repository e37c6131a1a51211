algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 5000000
seed: 0
out: /tmp/l0/c0
n_envs: 256
policy: MlpPolicy
normalize: true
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
  angle_weight: 10
  velocity_weight: 1
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
goal_curriculum: null
hyperparams:
  n_steps: 128
  batch_size: 4096
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 5
  ent_coef: 0.0
  learning_rate: 0.0003
  clip_range: 0.2
  policy_kwargs: dict(log_std_init=-1.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 1000000
eval_episodes: 10
checkpoint_freq: 1000000
vec_env: native
residual: null
init_from: null
disturbance_mix: null
torch_threads: 1
command: python -m training.rl.train --algo ppo --vec-env native --n-envs 256 --total-timesteps
  5000000 --seed 0 --out /tmp/l0/c0 --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --env-kwargs goal_range=0.2 steering_range=0.1 init_velocity_range=0.0 angle_tolerance=0.05
  velocity_tolerance=0.05 terminate_on_success=false success_bonus=1.0 max_episode_steps=400
  velocity_limit_penalty=10 angle_weight=10 velocity_weight=1 --hyperparams n_steps=128
  batch_size=4096 n_epochs=5 gamma=0.995 'policy_kwargs=dict(log_std_init=-1.0, net_arch=dict(pi=[256,
  256], vf=[256, 256]))' --eval-freq 1000000 --eval-episodes 10 --checkpoint-freq
  1000000 --torch-threads 1 --no-progress-bar
