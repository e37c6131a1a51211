algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 1500000
seed: 0
out: agents/ppo/random-goals
n_envs: 8
policy: MlpPolicy
normalize: true
env_kwargs: {}
hyperparams:
  n_steps: 1024
  batch_size: 256
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 10
  ent_coef: 0.0
  learning_rate: 0.0003
  clip_range: 0.2
  policy_kwargs: dict(net_arch=dict(pi=[256, 256], vf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 150000
eval_episodes: 5
checkpoint_freq: 100000
vec_env: dummy
torch_threads: 1
command: python -m training.rl.train --algo ppo --env-id Underactuated2R-v0 --total-timesteps
  1500000 --seed 0 --n-envs 8 --out agents/ppo/random-goals --eval-freq 150000
  --eval-episodes 5 --no-progress-bar
