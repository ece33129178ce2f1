"""RL baselines: zoo-format hyperparameters and reference agents (``bioloco_gym.agents``)."""
