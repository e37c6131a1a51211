algo: crossq
env_id: Underactuated2R-v0
total_timesteps: 150000
seed: 2
out: agents/crossq/ladder-l1/seed-2
n_envs: 8
policy: MlpPolicy
normalize: false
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
goal_curriculum: null
hyperparams:
  learning_rate: 0.001
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.995
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=dict(pi=[256, 256], qf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 100000
eval_episodes: 10
checkpoint_freq: 1000000
vec_env: native
residual: null
init_from: null
disturbance_mix: null
torch_threads: 1
command: python -m training.rl.train --algo crossq --vec-env native --n-envs 8 --total-timesteps
  150000 --seeds 0 1 2 --out agents/crossq/ladder-l1 --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --env-kwargs goal_range=0.2 steering_range=0.1 init_velocity_range=0.0 angle_tolerance=0.05
  velocity_tolerance=0.05 terminate_on_success=false success_bonus=1.0 max_episode_steps=400
  velocity_limit_penalty=10 --hyperparams gamma=0.995 learning_starts=5000 'policy_kwargs=dict(net_arch=dict(pi=[256,
  256], qf=[256, 256]))' --eval-freq 100000 --eval-episodes 10 --checkpoint-freq 1000000
  --torch-threads 1 --no-progress-bar
