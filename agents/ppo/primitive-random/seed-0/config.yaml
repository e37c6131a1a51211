algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 1200000
seed: 0
out: /tmp/prim/random-s0
n_envs: 16
policy: MlpPolicy
normalize: true
env_kwargs:
  angle_tolerance: 0.05
  velocity_tolerance: 0.05
  terminate_on_success: false
  success_bonus: 1.0
  max_episode_steps: 1600
  velocity_limit_penalty: 10
env_wrapper: underactuated_env.wrappers.CyclePrimitive
goal_curriculum: null
hyperparams:
  n_steps: 128
  batch_size: 256
  gae_lambda: 0.95
  gamma: 0.98
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: 0.0003
  clip_range: 0.2
  policy_kwargs: dict(log_std_init=-1.5, net_arch=dict(pi=[256, 256], vf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 100000
eval_episodes: 20
checkpoint_freq: 200000
vec_env: dummy
residual: null
init_from: null
disturbance_mix: null
start_curriculum: null
torch_threads: 1
command: python -m training.rl.train --algo ppo --vec-env dummy --n-envs 16 --total-timesteps
  1200000 --seed 0 --out /tmp/prim/random-s0 --env-wrapper underactuated_env.wrappers.CyclePrimitive
  --env-kwargs angle_tolerance=0.05 velocity_tolerance=0.05 terminate_on_success=false
  success_bonus=1.0 max_episode_steps=1600 velocity_limit_penalty=10 --hyperparams
  n_steps=128 batch_size=256 n_epochs=10 gamma=0.98 'policy_kwargs=dict(log_std_init=-1.5,
  net_arch=dict(pi=[256, 256], vf=[256, 256]))' --eval-freq 100000 --eval-episodes
  20 --checkpoint-freq 200000 --torch-threads 1 --no-progress-bar
