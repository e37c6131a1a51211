# Trained into agents/sac/goal-her/ (the command below) and moved to seed-0/ when seeds 1 and 2 were added.
algo: sac
env_id: Underactuated2RGoal-v0
total_timesteps: 40000
seed: 0
out: agents/sac/goal-her/seed-0
n_envs: 1
policy: MultiInputPolicy
normalize: false
env_kwargs:
  angle_tolerance: 0.05
  velocity_tolerance: 0.05
hyperparams:
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  gamma: 0.995
  tau: 0.01
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: dict(net_arch=[256, 256])
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: dict(n_sampled_goal=4, goal_selection_strategy='future')
noise_type: null
noise_std: 0.1
eval_freq: 20000
eval_episodes: 3
checkpoint_freq: 100000
vec_env: dummy
torch_threads: 1
command: python -m training.rl.train --algo sac --env-id Underactuated2RGoal-v0 --total-timesteps
  40000 --seed 0 --out agents/sac/goal-her --eval-freq 20000 --eval-episodes
  3 --no-progress-bar
