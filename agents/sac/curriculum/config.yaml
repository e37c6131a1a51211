algo: sac
env_id: Underactuated2R-v0
total_timesteps: 2000000
seed: 0
out: agents/sac/curriculum
n_envs: 4
policy: MlpPolicy
normalize: false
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
  learning_rate: 0.0003
  buffer_size: 1000000
  batch_size: 256
  gamma: 0.995
  tau: 0.01
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[256, 256])
noise_type: null
noise_std: 0.1
eval_freq: 250000
eval_episodes: 10
checkpoint_freq: 250000
vec_env: dummy
torch_threads: 1
command: python -m training.rl.train --algo sac --env-id Underactuated2R-v0 --total-timesteps
  2000000 --seed 0 --n-envs 4 --out /work/runs/sac_cur --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --goal-curriculum success:0.05:3.2:0.15 --env-kwargs angle_tolerance=0.05 velocity_tolerance=0.05
  terminate_on_success=false success_bonus=1.0 max_episode_steps=1200 u_max=4.0 --hyperparams
  buffer_size=1000000 --eval-freq 250000 --eval-episodes 10 --checkpoint-freq 250000
  --no-progress-bar
