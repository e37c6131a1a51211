algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 5000000
seed: 0
out: agents/ppo/ladder-l1-tuned/seed-0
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
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
goal_curriculum: null
hyperparams:
  n_steps: 128
  batch_size: 4096
  gae_lambda: 0.973051483418039
  gamma: 0.999
  n_epochs: 5
  ent_coef: 1.0755883172701298e-07
  learning_rate: 2.3477748125422217e-05
  clip_range: 0.1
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
  5000000 --seeds 0 1 2 --out agents/ppo/ladder-l1-tuned --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --env-kwargs goal_range=0.2 steering_range=0.1 init_velocity_range=0.0 angle_tolerance=0.05
  velocity_tolerance=0.05 terminate_on_success=false success_bonus=1.0 max_episode_steps=400
  velocity_limit_penalty=10 --hyperparams learning_rate=2.3477748125422217e-05 gamma=0.999
  gae_lambda=0.973051483418039 ent_coef=1.0755883172701298e-07 clip_range=0.1 n_epochs=5
  n_steps=128 batch_size=4096 'policy_kwargs=dict(log_std_init=-1.0, net_arch=dict(pi=[256,
  256], vf=[256, 256]))' --eval-freq 1000000 --eval-episodes 10 --checkpoint-freq
  1000000 --torch-threads 1 --no-progress-bar
