algo: ppo
algo_kwargs:
  batch_size: 256
  clip_range: 0.2
  ent_coef: 0.0
  gae_lambda: 0.95
  gamma: 0.99
  learning_rate: 0.0003
  n_epochs: 10
  n_steps: 256
  policy_kwargs:
    log_std_init: -1.0
    net_arch:
    - 64
    - 64
env_id: BioLoco/UBot-v0
env_kwargs:
  terrain: flat
max_episode_steps: 400
n_envs: 4
n_timesteps: 200000
normalize: true
policy: MlpPolicy
seed: 0
