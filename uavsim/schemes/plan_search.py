"""``plan-search`` (beyond the paper): heuristic-sat with its orbit centres refined by a
black-box policy search against the simulator itself.

The policy is heuristic-sat's controller (plan, guidance-field flight, zf-sat beams)
with one offset (N, 3) m added to its hover points in cluster order, before they are
matched to the UAV starts. Training (:mod:`uavsim.runner.plan_search`) searches the
offsets with CMA-ES (the ``cma`` package), scoring each candidate by its mean
satisfaction over fitting episodes drawn from the training seed; evaluation uses the
mean of the final search distribution. At offset 0 it is ``heuristic-sat``.

It learns what the heuristic's planning model gets wrong on this layout (the i.i.d. and
Monte-Carlo link models score orbit centres, the simulator scores whole episodes), not
a state-dependent policy: the offsets are constant over an episode.
"""

from __future__ import annotations

import numpy as np

from uavsim.config.models import Config
from uavsim.schemes.base import CostRate, Scheme, SchemeMeta, register
from uavsim.schemes.heuristic import HeuristicController, HeuristicParams


class PlannedController(HeuristicController):
    """``HeuristicController`` whose hover points (cluster order) are shifted by
    ``offsets``: (N, 3) m for every scenario, or (B, N, 3) m, one per scenario."""

    def __init__(
        self, cfg: Config, offsets: np.ndarray | None = None, params: HeuristicParams | None = None
    ):
        super().__init__(cfg, params)
        self.offsets = offsets

    def adjust_plan(self, hover: np.ndarray, b: int) -> np.ndarray:
        if self.offsets is None:
            return hover
        return hover + (self.offsets if self.offsets.ndim == 2 else self.offsets[b])


register(
    Scheme(
        "plan-search",
        "Black-box policy search (CMA-ES) of heuristic-sat's orbit centres against the "
        "simulator; zf-sat beams.",
        patch={"action": {"association": "gain"}, "beamforming": {"method": "zf-sat"}},
        algo="cma",
        meta=SchemeMeta("#006d2c", "8", "beyond", 11),
        # no gradient updates: batches of heuristic-sat scenarios (runner/cost.py)
        cost=CostRate(steps_per_cpu_second=5400.0, plans=True),
    )
)
