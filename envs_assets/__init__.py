"""Robot models and scenes, shipped as package data ``bioloco_gym.envs_assets``."""
