# Env configuration for training, apart from the RL hyperparameters (ppo.yml, sac.yml):
# gym.make keyword arguments and episode length, keyed by env id.

BioLoco/Lilibot-v0:
  max_episode_steps: 400        # 20 s: the trot settles within about 10 s
  env_kwargs:
    leg_config: all_elbow

BioLoco/LilibotBody-v0:
  max_episode_steps: 400
  env_kwargs:
    leg_config: all_elbow

BioLoco/DACBOTBody-v0:
  max_episode_steps: 600        # 30 s on the belt
  env_kwargs:
    belt_speed: 0.21

BioLoco/DACBOT-v0:
  max_episode_steps: 1200       # 60 s: the CPGs learn the rhythm within ~30 s
  env_kwargs:
    belt_speed: 0.21

BioLoco/PneumaticQuadruped-v0:
  max_episode_steps: 400        # 20 s of 50 ms valve windows
  env_kwargs:
    belt_speed: 0.75

BioLoco/PneumaticQuadrupedBody-v0:
  max_episode_steps: 400        # 20 s of 50 ms valve windows
  env_kwargs:
    belt_speed: 0.75

BioLoco/MLCPGQuadruped-v0:
  max_episode_steps: 400        # 20 s of 50 ms steps on flat ground (~50 strides)
  env_kwargs:
    terrain: flat

BioLoco/MLCPGQuadrupedBody-v0:
  max_episode_steps: 400
  env_kwargs:
    terrain: flat

BioLoco/UBot-v0:
  max_episode_steps: 400        # 20 s of 50 ms steps on flat ground (~32 strides)
  env_kwargs:
    terrain: flat

BioLoco/UBotBody-v0:
  max_episode_steps: 400
  env_kwargs:
    terrain: flat
