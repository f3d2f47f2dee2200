"""The paper's schemes (docs/model.md §8.8): proposed, pure-ppo, ddpg, equal-bf, fixed, and a
uniformly random controller used for calibration."""

from __future__ import annotations

import numpy as np

from uavsim.config.models import Config
from uavsim.schemes.base import CostRate, Scheme, SchemeMeta, register
from uavsim.sim.view import SimView

register(
    Scheme(
        "proposed",
        "PPO steers the UAVs and adjusts the association; ZF beams with water-filling.",
        # the default beamformer, fixed so that a run called proposed is the paper's
        # (another beamformer is another scheme: equal-bf, pure-ppo, proposed-sat)
        patch={"beamforming": {"method": "zf-wf"}},
        algo="ppo",
        meta=SchemeMeta("#d62728", "o", "proposed", 0),
    )
)
register(
    Scheme(
        "pure-ppo",
        "PPO also outputs the beamforming matrices (no ZF, no water-filling).",
        # With ~1,600 action dimensions the PPO log-ratio overflows and the policy turns
        # NaN within a few updates; a KL stop (checked before each minibatch step) keeps
        # it finite. It is the only setting that differs from `proposed`.
        patch={"beamforming": {"method": "free"}},
        defaults={"training": {"ppo": {"target_kl": 0.05}}},
        algo="ppo",
        meta=SchemeMeta("#1f77b4", "s", "baseline", 1),
        cost=CostRate(steps_per_cpu_second=3600.0),  # no water-filling
    )
)
register(
    Scheme(
        "ddpg",
        "DDPG in place of PPO, same action and ZF water-filling.",
        patch={"beamforming": {"method": "zf-wf"}},
        algo="ddpg",
        meta=SchemeMeta("#2ca02c", "D", "baseline", 2),
    )
)
register(
    Scheme(
        "equal-bf",
        "PPO trained with equal beamforming (no CSI) instead of ZF water-filling.",
        patch={"beamforming": {"method": "equal"}},
        algo="ppo",
        meta=SchemeMeta("#9467bd", "v", "baseline", 4),
    )
)


class NullController:
    """Sends empty actions: everything the scheme does lives in its config patch."""

    def __init__(self, cfg: Config):
        self.cfg = cfg

    def reset(self, sim: SimView) -> None:
        pass

    def act(self, obs: np.ndarray, sim: SimView) -> np.ndarray:
        return np.zeros((sim.B, sim.action_layout.size))


class RandomController:
    """Uniform actions in [−1, 1] from its own seeded generator."""

    def __init__(self, cfg: Config, seed: int = 12345):
        self.seed = seed
        self.rng = np.random.default_rng(seed)

    def reset(self, sim: SimView) -> None:
        self.rng = np.random.default_rng(self.seed)

    def act(self, obs: np.ndarray, sim: SimView) -> np.ndarray:
        return self.rng.uniform(-1.0, 1.0, (sim.B, sim.action_layout.size))


register(
    Scheme(
        "fixed",
        "UAVs hover at their starts; association by channel gain; ZF water-filling.",
        patch={"action": {"motion": False, "association": "gain"}},
        controller=NullController,
        meta=SchemeMeta("#7f7f7f", "^", "baseline", 3),
    )
)
register(
    Scheme(
        "random",
        "Uniformly random accelerations and association adjustments (calibration only).",
        controller=RandomController,
        meta=SchemeMeta("#bcbd22", "h", "reference", 8),
    )
)
