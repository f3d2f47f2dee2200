"""Policy networks as components (``training.ppo.policy``, :data:`uavsim.registry.POLICY_NETWORKS`).

A network factory takes the env's layouts (``layouts.obs_layout``, ``layouts.action_layout``:
where each part of the observation and the action lives) and the scheme's config, and
returns what SB3 takes: a policy class (or its registered name) and its
``policy_kwargs``. A scheme may also bring a factory of its own (``Scheme.network``).
This module imports no torch: a factory imports its policy class when a model is built.
"""

from __future__ import annotations

from typing import Any

from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.registry import POLICY_NETWORKS
from uavsim.sim.simulator import Layouts

# (SB3 policy class or its registered name such as "MlpPolicy", policy_kwargs), exactly
# what SB3's PPO(policy, env, policy_kwargs=...) / DDPG(...) take
PolicySpec = tuple[Any, dict[str, Any]]


def mlp_network(layouts: Layouts, cfg: Config) -> PolicySpec:
    """The paper's PPO policy (docs/model.md §8.7): separate π and V MLPs
    (``training.ppo.net_arch``) on the flat observation, a diagonal Gaussian with one log std per
    action dimension."""
    p = cfg.training.ppo
    net = {"pi": list(p.net_arch), "vf": list(p.net_arch)}
    return "MlpPolicy", {"net_arch": net, "log_std_init": p.log_std_init}


def per_uav_network(layouts: Layouts, cfg: Config) -> PolicySpec:
    """:class:`~uavsim.schemes.policies.PerUAVPolicy`, one actor shared by every UAV
    (beyond the paper), with heads for the motion and association parts of the action;
    the critic is the ``training.ppo.net_arch`` MLP."""
    from uavsim.schemes.policies import PerUAVPolicy  # torch only when a model is built

    lay = layouts.action_layout
    if lay.beams.stop > lay.beams.start:
        raise UserError(
            "the shared actor has no head for free beams (beamforming.method=free); "
            "use another beamforming.method or the MLP policy"
        )
    p = cfg.training.ppo
    return PerUAVPolicy, {
        "obs_layout": layouts.obs_layout,
        "motion": lay.motion.stop > lay.motion.start,
        "association": lay.association.stop > lay.association.start,
        "vf_arch": list(p.net_arch),
        "uav_ids": p.per_uav_ids,
        "log_std_init": p.log_std_init,
    }


def ppo_network(layouts: Layouts, cfg: Config) -> PolicySpec:
    """The network ``training.ppo.policy`` names, with its ``policy_options``."""
    p = cfg.training.ppo
    return POLICY_NETWORKS.build(p.policy, p.policy_options, layouts, cfg)


POLICY_NETWORKS.register("mlp", mlp_network, summary="docs/model.md §8.7's [256, 128] MLPs")
POLICY_NETWORKS.register("per-uav", per_uav_network, summary="one actor shared by every UAV")
