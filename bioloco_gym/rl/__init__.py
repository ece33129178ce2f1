"""RL baselines: training, evaluation and learning curves on stable-baselines3."""
