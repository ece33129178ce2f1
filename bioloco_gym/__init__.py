"""bioloco_gym: published bio-inspired locomotion controllers as Gymnasium envs on MuJoCo.

``import bioloco_gym`` registers every id (``BioLoco/Lilibot-v0``, ``BioLoco/LilibotBody-v0``, ...).
``bioloco_gym.hand_tuned(env)`` returns the paper's parameter values as an SB3-style policy (``hand_tuned(env,
{"name": value})`` with some replaced). Where to go next: ``bioloco_gym.claims`` measures each paper's claims (the
README's numbers; ``bioloco claims`` prints them), ``bioloco_gym.analysis`` holds the gait metrics and the claims' gait
criteria, ``bioloco_gym.bench`` the rollouts and benchmarks, ``bioloco_gym.neural`` the pure neural models, and the
``bioloco`` command the benchmark, training, evaluation, videos and env cards (``bioloco info <id>``).
"""

import mujoco

from bioloco_gym import presets as _presets  # noqa: F401  (registers the presets)
from bioloco_gym.compat import require_mujoco
from bioloco_gym.policies import HandTunedPolicy, hand_tuned
from bioloco_gym.presets import dacbot as _dacbot_presets  # noqa: F401
from bioloco_gym.presets import lilibot as _lilibot_presets  # noqa: F401
from bioloco_gym.presets import mlcpg as _mlcpg_presets  # noqa: F401
from bioloco_gym.presets import pneumatic as _pneumatic_presets  # noqa: F401
from bioloco_gym.presets import ubot as _ubot_presets  # noqa: F401
from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS, register_all

__version__ = "0.1.0"
__all__ = ["BODY_ENVS", "CONTROLLER_ENVS", "HandTunedPolicy", "hand_tuned", "__version__"]

require_mujoco(mujoco.__version__)
register_all()
