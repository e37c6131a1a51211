algo: td3
env_id: Underactuated2R-v0
total_timesteps: 40000
seed: 2
out: agents/td3/random-goals/seed-2
n_envs: 1
policy: MlpPolicy
normalize: false
env_kwargs: {}
env_wrapper: null
goal_curriculum: null
hyperparams:
  learning_rate: 0.001
  buffer_size: 300000
  batch_size: 256
  gamma: 0.995
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[256, 256])
noise_type: normal
noise_std: 0.2
eval_freq: 20000
eval_episodes: 3
checkpoint_freq: 100000
vec_env: dummy
torch_threads: 1
command: python -m training.rl.train --algo td3 --env-id Underactuated2R-v0 --total-timesteps
  40000 --seeds 1 2 --out agents/td3/random-goals --eval-freq 20000 --eval-episodes
  3 --no-progress-bar
