"""Schemes: how actions are chosen. A scheme is a config patch (what the env simulates,
e.g. the beamformer), optional defaults (its tuned hyperparameters, which the user may
override) plus either a learner (PPO/DDPG, trained by ``uavsim train``, with
the algorithm's default network or the scheme's own) or a controller that needs no
training. Register new schemes with :func:`register`.

A scheme also owns what the rest of uavsim knows of it: its :class:`SchemeMeta` (colour
and marker in figures, role in the paper, legend order), which every run folder's
manifest records for plotting and claims, and its :class:`CostRate` for ``--dry-run``."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from uavsim.config.loader import build_config, config_to_dict, deep_merge, load_config
from uavsim.config.models import Config
from uavsim.errors import UserError, suggestion
from uavsim.registry import SCHEME_META, SchemeMeta
from uavsim.schemes.controller import Controller
from uavsim.schemes.networks import PolicySpec
from uavsim.sim.simulator import Layouts

# A scheme's network: (the env's layouts, the scheme's config) → PolicySpec. The layouts
# say where each part of the observation and the action lives (``layouts.obs_layout``,
# ``layouts.action_layout``); schemes/networks.py holds the registered ones.
NetworkFactory = Callable[[Layouts, Config], PolicySpec]


@dataclass(frozen=True)
class CostRate:
    """What a run of the scheme costs in CPU time (``--dry-run``, runner/cost.py), where
    it differs from its learner's measured rates."""

    steps_per_cpu_second: float | None = None  # training env steps; None: its learner's
    # share of the CPU time per step at PPO_RATE_EPOCHS that each PPO epoch costs
    # (None: its learner's; without gradient updates, ignored)
    epoch_share: float | None = None
    plans: bool = False  # plans hover points once per evaluation (cost.PLAN_S)


@dataclass(frozen=True)
class Scheme:
    name: str
    summary: str
    # what makes the scheme this scheme (say its beamformer): merged over the user's
    # config; a user setting that contradicts it is an error
    patch: Mapping[str, Any] = field(default_factory=dict)
    # the scheme's tuned hyperparameters (say its learning rate): the user's files and
    # --set win over them
    defaults: Mapping[str, Any] = field(default_factory=dict)
    algo: Literal["ppo", "ddpg", "cma"] | None = None  # learner; None = no training
    controller: Callable[[Config], Controller] | None = None  # for schemes without a learner
    network: NetworkFactory | None = None  # the learner's policy; None: the algorithm's default
    # residual learning: the learner's action corrects this controller's (schemes/residual.py)
    base: Callable[[Config], Controller] | None = None
    # a warm start by imitation: the learner first clones this controller's actions
    # (behaviour cloning + DAgger, runner/imitation.py); it is not used at run time
    expert: Callable[[Config], Controller] | None = None
    # colour, marker, paper role, legend order; a missing colour or marker is drawn
    # from the name (a plugin need not pick one)
    meta: SchemeMeta = field(default_factory=SchemeMeta)
    cost: CostRate = field(default_factory=CostRate)

    def __post_init__(self) -> None:
        object.__setattr__(self, "meta", self.meta.complete(self.name))

    @property
    def learns(self) -> bool:
        return self.algo is not None

    def configure(self, cfg: Config) -> Config:
        """``cfg`` with this scheme's defaults and then its patch applied (validated again).

        A Config does not record which values were set on purpose, so both layers win
        here; :meth:`load_config` lets the user's files and overrides win over the
        defaults."""
        return build_config(deep_merge(deep_merge(config_to_dict(cfg), self.defaults), self.patch))

    def load_config(
        self,
        files: Iterable[str | Path] = (),
        overrides: Iterable[str] = (),
        preset: str | None = None,
    ) -> Config:
        """default.yaml, the preset, the scheme's defaults, the user's ``files`` and
        ``overrides``, then the scheme's patch (a contradicting user setting is an error)."""
        return load_config(
            files, overrides, preset=preset, scheme=(self.name, self.defaults, self.patch)
        )


_REGISTRY: dict[str, Scheme] = {}


def register(scheme: Scheme) -> Scheme:
    if scheme.name in _REGISTRY:
        raise ValueError(f"scheme {scheme.name!r} is registered twice")
    if (scheme.algo is None) == (scheme.controller is None):
        raise ValueError(f"scheme {scheme.name!r} needs exactly one of algo and controller")
    if scheme.network is not None and scheme.algo is None:
        raise ValueError(f"scheme {scheme.name!r} has a network but no algo to train it")
    if scheme.base is not None and scheme.algo is None:
        raise ValueError(f"scheme {scheme.name!r} has a residual base but no algo to train it")
    if scheme.expert is not None and scheme.algo != "ppo":
        raise ValueError(f"scheme {scheme.name!r} has an expert to imitate but is not PPO")
    _REGISTRY[scheme.name] = scheme
    SCHEME_META.register(scheme.name, scheme.meta)
    return scheme


def unregister(name: str) -> None:
    """Forget the scheme ``name`` (a test's plugin, cleaning up)."""
    _REGISTRY.pop(name, None)
    SCHEME_META.unregister(name)


def get_scheme(name: str) -> Scheme:
    try:
        return _REGISTRY[name]
    except KeyError:
        known = ", ".join(sorted(_REGISTRY))
        raise UserError(
            f"unknown scheme {name!r}{suggestion(name, _REGISTRY)}; known schemes: {known}"
        ) from None


def scheme_names() -> list[str]:
    return list(_REGISTRY)
