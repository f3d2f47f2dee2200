"""``proposed-sat`` (beyond the paper): the proposed PPO scheme with satisfaction-aware
power allocation in place of sum-rate water-filling (``beamforming.method: zf-sat``).

Water-filling maximises the sum rate, but satisfaction saturates at each UD's target:
rate above target is almost worthless and rate just below it is worth little. Serving
the cheapest UDs to their targets first, and zero-forcing only among them, targets the
objective directly (see :func:`uavsim.physics.beamforming.satisfaction_power`).
"""

from uavsim.schemes.base import Scheme, SchemeMeta, register

register(
    Scheme(
        "proposed-sat",
        "Proposed PPO with satisfaction-aware power allocation (targets met cheapest first).",
        patch={"beamforming": {"method": "zf-sat"}},
        algo="ppo",
        meta=SchemeMeta("#17becf", ">", "beyond", 6),
    )
)
