algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 8000000
seed: 0
out: agents/ppo/curriculum
n_envs: 8
policy: MlpPolicy
normalize: true
env_kwargs:
  angle_tolerance: 0.05
  velocity_tolerance: 0.05
  terminate_on_success: false
  success_bonus: 1.0
  max_episode_steps: 1200
  u_max: 4.0
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
goal_curriculum:
  mode: success
  start: 0.05
  end: 3.2
  threshold: 0.15
hyperparams:
  n_steps: 1024
  batch_size: 256
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: 0.0003
  clip_range: 0.2
  policy_kwargs: dict(log_std_init=-1.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 500000
eval_episodes: 10
checkpoint_freq: 500000
vec_env: dummy
torch_threads: 1
command: python -m training.rl.train --algo ppo --env-id Underactuated2R-v0 --total-timesteps
  8000000 --seed 0 --n-envs 8 --out /work/runs/ppo_cur4 --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --goal-curriculum success:0.05:3.2:0.15 --env-kwargs angle_tolerance=0.05 velocity_tolerance=0.05
  terminate_on_success=false success_bonus=1.0 max_episode_steps=1200 u_max=4.0 --hyperparams
  'policy_kwargs=dict(log_std_init=-1.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))'
  --eval-freq 500000 --eval-episodes 10 --checkpoint-freq 500000 --no-progress-bar
