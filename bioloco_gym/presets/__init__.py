"""Hand-tuned parameter values of the seed papers, each with its source, as named presets."""

from bioloco_gym.presets.base import Preset, preset_for, preset_named

__all__ = ["Preset", "preset_for", "preset_named"]
