"""``proposed-shared`` (beyond the paper): the proposed scheme with one PPO actor shared
by every UAV (``training.ppo.policy: per-uav``, see :mod:`uavsim.runner.policies`).

SPEC fixes the paper's actor as one [256, 128] MLP on the flat observation; at the quick
budget that actor keeps pushing UAVs against the box (docs/model.md §6). Sharing the
actor across UAVs lets what one UAV learns near a face serve all of them.
"""

from uavsim.schemes.base import Scheme, register

register(
    Scheme(
        "proposed-shared",
        "Proposed PPO with one actor shared by every UAV (own state + pooled UD/UAV context).",
        patch={"training": {"ppo": {"policy": "per-uav"}}},
        algo="ppo",
    )
)
