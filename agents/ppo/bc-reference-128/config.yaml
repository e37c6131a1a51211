dataset: /tmp/datasets/underactuated2r/reference-v0
out: /tmp/apg/bc-ref
env_id: Underactuated2R-v0
seed: 0
epochs: 10
batch_size: 512
learning_rate: 0.001
net:
- 128
- 128
wrapper: goal-relative
log_std_init: -2.0
validation_fraction: 0.1
env_kwargs: {}
expert: null
dagger_rounds: 0
dagger_episodes: 10
dagger_horizon: 30.0
algo: ppo
method: behaviour cloning
dagger_sizes: []
normalize: false
env_wrapper: underactuated_env.wrappers.GoalRelativeObservation
transitions: 145032
command: python -m training.imitation.bc --dataset /tmp/datasets/underactuated2r/reference-v0
  --out /tmp/apg/bc-ref --seed 0 --epochs 10 --net 128 128
