"""Schemes beyond the paper that build on the heuristic or aim past it.

- ``heuristic-sat``: the learning-free ``heuristic`` with satisfaction-aware power
  (``beamforming.method: zf-sat``). A baseline: the strongest scheme without learning.
- ``residual-sat``: **residual learning** over ``heuristic-sat``. PPO's action is a
  correction to the heuristic's accelerations (±``training.residual.motion``·a_max)
  and gain-anchored association adjustments (±``training.residual.association``·10 dB),
  with the paper's [256, 128] MLP (faster to train than the shared per-UAV actor; rates
  in runner/cost.py) and a 17× smaller learning rate (3e-5) than the paper's, so that PPO's
  updates stay small corrections; at r = 0 it is ``heuristic-sat`` (schemes/residual.py).
- ``shared-sat``: the purely learned counterpart, reported beside it: the per-UAV shared
  actor with velocity-command actions (the same kinematics, another parametrisation) and
  zf-sat beams, learning everything from scratch.
"""

from __future__ import annotations

from uavsim.schemes.base import CostRate, Scheme, SchemeMeta, register
from uavsim.schemes.heuristic import HeuristicController
from uavsim.schemes.networks import per_uav_network

register(
    Scheme(
        "heuristic-sat",
        "The heuristic with satisfaction-aware power (zf-sat): the strongest scheme "
        "without learning.",
        patch={"action": {"association": "gain"}, "beamforming": {"method": "zf-sat"}},
        controller=HeuristicController,
        meta=SchemeMeta("#000000", "H", "beyond", 9),
        cost=CostRate(plans=True),
    )
)
register(
    Scheme(
        "residual-sat",
        "Residual learning: PPO corrects heuristic-sat's accelerations and adjusts its "
        "gain-anchored association.",
        patch={"action": {"association": "anchored"}, "beamforming": {"method": "zf-sat"}},
        # small steps, so that the policy stays near its base: at the paper's lr 5e-4 it drifts
        # away (the residual-tuning study: experiments/studies/residual-tuning.yaml,
        # docs/model.md §6)
        defaults={"training": {"ppo": {"log_std_init": -1.5, "learning_rate": 3e-5}}},
        algo="ppo",
        base=HeuristicController,
        meta=SchemeMeta("#e377c2", "d", "beyond", 10),
        # heuristic-sat's controller runs every step (rates: runner/cost.py)
        cost=CostRate(steps_per_cpu_second=1900.0, epoch_share=0.0514, plans=True),
    )
)
register(
    Scheme(
        "shared-sat",
        "Purely learned: the shared per-UAV PPO actor with velocity commands and zf-sat "
        "beams (no heuristic).",
        patch={"beamforming": {"method": "zf-sat"}},
        # a default, not a patch: studies may give it another motion action (shared-sat-cruise)
        defaults={"action": {"motion_mode": "velocity"}},
        algo="ppo",
        network=per_uav_network,
        meta=SchemeMeta("#98df8a", (5, 0, 180), "beyond", 12),  # a pentagon, point down
        cost=CostRate(steps_per_cpu_second=300.0),  # the per-UAV actor, velocity commands
    )
)
