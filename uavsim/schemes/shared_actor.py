"""``proposed-shared`` (beyond the paper): the proposed scheme with one PPO actor shared
by every UAV (:class:`uavsim.schemes.policies.PerUAVPolicy`).

SPEC fixes the paper's actor as one [256, 128] MLP on the flat observation; at the quick
budget that actor keeps pushing UAVs against the box (docs/model.md §6). Sharing the
actor across UAVs lets what one UAV learns near a face serve all of them.

The network is chosen by the config key ``training.ppo.policy: per-uav`` (which saved
runs and the violation study use, on any PPO scheme); :func:`shared_actor_network` is
the factory behind it, for schemes that supply it as their ``network``.
"""

from __future__ import annotations

from uavsim.config.models import Config
from uavsim.errors import UserError
from uavsim.schemes.base import PolicySpec, Scheme, register
from uavsim.sim.simulator import Simulator


def shared_actor_network(sim: Simulator, cfg: Config) -> PolicySpec:
    """PerUAVPolicy with heads for the motion and association parts of ``sim``'s action;
    the critic is the ``training.ppo.net_arch`` MLP."""
    from uavsim.schemes.policies import PerUAVPolicy  # torch only when a model is built

    lay = sim.action_layout
    if lay.beams.stop > lay.beams.start:
        raise UserError(
            "the shared actor has no head for free beams (beamforming.method=free); "
            "use another beamforming.method or the MLP policy"
        )
    p = cfg.training.ppo
    return PerUAVPolicy, {
        "obs_layout": sim.obs_layout,
        "motion": lay.motion.stop > lay.motion.start,
        "association": lay.association.stop > lay.association.start,
        "vf_arch": list(p.net_arch),
        "uav_ids": p.per_uav_ids,
        "log_std_init": p.log_std_init,
    }


register(
    Scheme(
        "proposed-shared",
        "Proposed PPO with one actor shared by every UAV (own state + pooled UD/UAV context).",
        patch={"training": {"ppo": {"policy": "per-uav"}}},
        algo="ppo",
    )
)
