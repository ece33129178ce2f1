"""The preset registry: named parameter sets for controller envs, each value with where it comes from."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType


@dataclass(frozen=True, kw_only=True)
class Preset:
    """A named, sourced set of controller parameter values.

    Attributes:
        name: Preset name, after paper and year (e.g. ``lilibot_sun_2020``).
        env_id: The controller env the values are for.
        values: Physical value of every controller parameter, by ``param_names``.
        sources: Where each value comes from (seed section, reference note, or "fill-in" with the reason).
    """

    name: str
    env_id: str
    values: Mapping[str, float]
    sources: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        missing = set(self.values) - set(self.sources)
        if missing:
            raise ValueError(f"preset {self.name}: values without a source: {sorted(missing)}")
        object.__setattr__(self, "values", MappingProxyType(dict(self.values)))
        object.__setattr__(self, "sources", MappingProxyType(dict(self.sources)))


_PRESETS: dict[str, Preset] = {}
_BY_NAME: dict[str, Preset] = {}


def register_preset(preset: Preset) -> Preset:
    """Add a preset; the first one registered for an env id is its hand-tuned default."""
    _PRESETS.setdefault(preset.env_id, preset)
    _BY_NAME[preset.name] = preset
    return preset


def preset_for(env_id: str) -> Preset:
    """The hand-tuned preset of a controller env id (with or without the ``bioloco_gym:`` prefix).

    Raises:
        ValueError: if the env has no preset; the message lists the envs that have one.
    """
    key = env_id.split(":", 1)[-1]
    if key not in _PRESETS:
        raise ValueError(f"no hand-tuned preset for {env_id!r}; presets exist for {sorted(_PRESETS)}")
    return _PRESETS[key]


def preset_named(name: str) -> Preset:
    """A preset by its name (an env may offer several, e.g. the paper's weak and strong networks).

    Raises:
        ValueError: for an unknown name, listing the known ones.
    """
    if name not in _BY_NAME:
        raise ValueError(f"no preset named {name!r}; known: {sorted(_BY_NAME)}")
    return _BY_NAME[name]
