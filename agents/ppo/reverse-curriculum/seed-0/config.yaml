algo: ppo
env_id: Underactuated2R-v0
total_timesteps: 16000000
seed: 0
out: agents/ppo/reverse-curriculum/seed-0
n_envs: 256
policy: MlpPolicy
normalize: true
env_kwargs:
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
  gae_lambda: 0.95
  gamma: 0.995
  n_epochs: 5
  ent_coef: 0.0
  learning_rate: 0.0003
  clip_range: 0.2
  policy_kwargs: dict(log_std_init=-2.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))
noise_type: null
noise_std: 0.1
eval_freq: 2000000
eval_episodes: 10
checkpoint_freq: 1000000
vec_env: native
residual: null
init_from: null
disturbance_mix: null
start_curriculum:
  path: /tmp/rc/arcs-starts.npz
  lead: 0.25
  threshold: 0.5
torch_threads: 1
command: python -m training.train --algo ppo --vec-env native --n-envs 256 --total-timesteps
  16000000 --seed 0 --out /tmp/rc/runs/seed-0 --env-wrapper underactuated_env.wrappers.GoalRelativeObservation
  --start-curriculum /tmp/rc/arcs-starts.npz:0.25:0.5 --env-kwargs angle_tolerance=0.05
  velocity_tolerance=0.05 terminate_on_success=false success_bonus=1.0 max_episode_steps=400
  velocity_limit_penalty=10 --hyperparams n_steps=128 batch_size=4096 n_epochs=5 gamma=0.995
  'policy_kwargs=dict(log_std_init=-2.0, net_arch=dict(pi=[256, 256], vf=[256, 256]))'
  --eval-freq 2000000 --eval-episodes 10 --checkpoint-freq 1000000 --no-progress-bar
stopped:
  timesteps: 9999360
  kept: checkpoints/model_9999360_steps.zip (and its vecnormalize)
  wall_time_s: 2714
  scratch_out: /tmp/rc/runs/seed-0
  curriculum_lead_s: 1.569
  own_share: 0.0
  rollout_success_rate: 0.34
  why: stopped at the 10M-step checkpoint when the session's budget ran out; the curriculum
    had stalled
