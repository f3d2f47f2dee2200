"""``proposed-shared`` (beyond the paper): the proposed scheme with one PPO actor shared
by every UAV (:class:`uavsim.schemes.policies.PerUAVPolicy`).

docs/model.md §8.7 fixes the paper's actor as one [256, 128] MLP on the flat
observation; at the quick budget that actor keeps pushing UAVs against the box (docs/model.md §6).
Sharing the
actor across UAVs lets what one UAV learns near a face serve all of them.

The network is chosen by the config key ``training.ppo.policy: per-uav`` (which saved
runs and the violation study use, on any PPO scheme); its factory is
:func:`uavsim.schemes.networks.per_uav_network`.
"""

from __future__ import annotations

from uavsim.schemes.base import Scheme, SchemeMeta, register

register(
    Scheme(
        "proposed-shared",
        "Proposed PPO with one actor shared by every UAV (own state + pooled UD/UAV context).",
        patch={"training": {"ppo": {"policy": "per-uav"}}},
        algo="ppo",
        meta=SchemeMeta("#8c564b", "p", "beyond", 7),
    )
)
