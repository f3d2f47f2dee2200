"""What a batch of runs costs in CPU time, before it runs (``--dry-run``)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from uavsim.runner.tasks import RunSpec

# Training env steps per CPU second of one single-threaded worker: the medians over the
# committed quick runs (sweep points included) of env steps over the wall time in each
# run's curve.csv, two workers on the 2-core machine of the README. Measured, and checked
# against the committed runs, by benchmarks/run_rates.py (results/benchmarks/run_rates.json).
# By learner, and for the schemes whose step costs more or less than their learner's
# (residual-sat runs heuristic-sat's controller every step; pure-ppo has no water-filling;
# shared-sat is the per-UAV actor with velocity commands).
STEPS_PER_CPU_SECOND = {"ppo": 2200.0, "per-uav": 515.0}
SCHEME_STEPS_PER_CPU_SECOND = {
    "residual-sat": 1900.0,
    "pure-ppo": 3600.0,
    "shared-sat": 300.0,
    "plan-search": 5400.0,  # no gradient updates: batches of heuristic-sat scenarios
}
# DDPG: a CPU time per env step plus one per gradient update, times the update-to-data
# ratio (fitted to the runs at UTD 0.25 and 0.05: 300 and 1,200 steps/s)
DDPG_SECONDS_PER_STEP = 2.1e-4
DDPG_SECONDS_PER_UPDATE = 1.25e-2
# PPO's CPU time per env step: a part that the epochs do not change (the simulator, the
# rollout) and a part per epoch of the update, fitted to `proposed`'s flat MLP at 64 envs ×
# 32 steps by benchmarks/training_fps.py --scan-epochs 5 3 2 1 (results/benchmarks/
# training_fps.json: 0.378, 0.253, 0.212, 0.197 and 0.180 ms per step at 10, 5, 3, 2 and 1
# epochs, each within 4 % of the least-squares fit; the run before measured 0.380, 0.276,
# 0.226, 0.208 and 0.177). The rate of the `ppo` class is measured at PPO_RATE_EPOCHS
# (every committed run) and scaled by it.
PPO_SECONDS_PER_STEP_FIXED = 1.51e-4
PPO_SECONDS_PER_STEP_EPOCH = 2.22e-5
PPO_RATE_EPOCHS = 10
# Per PPO rate class: the share of its CPU time per step at PPO_RATE_EPOCHS that each
# epoch costs. The flat MLP's from the fit above; shared-sat's and residual-sat's from
# the wall times of their 3- and 10-epoch studies (results/benchmarks/
# shared_sat_epochs_summary.csv: 378 against 909 s per run; residual_epochs_summary.csv:
# 299 against 468 s), share = (1 − t₃/t₁₀)/7. Not measured: proposed-shared's per-uav
# class (priced as shared-sat, the same per-UAV actor) and pure-ppo (as the flat MLP).
# plan-search makes no gradient updates.
_FLAT_SHARE = PPO_SECONDS_PER_STEP_EPOCH / (
    PPO_SECONDS_PER_STEP_FIXED + PPO_SECONDS_PER_STEP_EPOCH * PPO_RATE_EPOCHS
)
_PER_UAV_SHARE = 0.0834
EPOCH_SHARE = {
    "ppo": _FLAT_SHARE,
    "pure-ppo": _FLAT_SHARE,
    "shared-sat": _PER_UAV_SHARE,
    "per-uav": _PER_UAV_SHARE,
    "residual-sat": 0.0514,
}
EVAL_SLOTS_PER_CPU_SECOND = 2000.0  # evaluation: batched episodes, slots of all episodes
# Fixed CPU seconds per run (folder, config, files; a worker imports torch once) and per
# training (env, model, checkpoints), measured on the idle 2-core machine of the README:
# training `proposed` for 2,048 steps took 0.88 CPU-s against 0.93 at its rate, and the
# whole smoke reproduction (62 runs, plus three processes' imports, figures and claims)
# 49 CPU-s against 48 by this model. They were 2 and 3 s, which put smoke at 4× its cost.
RUN_OVERHEAD_S = 0.5
TRAINING_OVERHEAD_S = 0.5


def rate_class(scheme: str, config: dict) -> str:
    """Which measured rate prices ``scheme``'s training: a scheme of its own, or its
    learner (``ppo``, ``per-uav``, ``ddpg``)."""
    from uavsim.schemes import get_scheme

    if scheme in SCHEME_STEPS_PER_CPU_SECOND:
        return scheme
    s = get_scheme(scheme)
    if s.algo == "ddpg":
        return "ddpg"
    if config["training"]["ppo"]["policy"] == "per-uav" or s.network is not None:
        return "per-uav"
    return "ppo"


def epoch_factor(n_epochs: int, rate_class: str = "ppo") -> float:
    """CPU time per PPO env step at ``n_epochs`` over that at PPO_RATE_EPOCHS, for one of
    the PPO rate classes of EPOCH_SHARE."""
    return 1.0 - EPOCH_SHARE[rate_class] * (PPO_RATE_EPOCHS - n_epochs)


def assumed_rate(scheme: str, config: dict) -> float:
    """Training env steps per CPU second assumed for ``scheme`` under ``config``."""
    key = rate_class(scheme, config)
    if key == "ddpg":
        utd = config["training"]["ddpg"]["utd_ratio"]
        return 1.0 / (DDPG_SECONDS_PER_STEP + utd * DDPG_SECONDS_PER_UPDATE)
    rate = SCHEME_STEPS_PER_CPU_SECOND.get(key) or STEPS_PER_CPU_SECOND[key]
    if key not in EPOCH_SHARE:  # no gradient updates
        return rate
    return rate / epoch_factor(config["training"]["ppo"]["n_epochs"], key)


def training_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds to train ``scheme`` under ``config`` (a resolved config dict)."""
    return config["training"]["total_steps"] / assumed_rate(scheme, config) + TRAINING_OVERHEAD_S


def run_seconds(spec: RunSpec) -> float:
    """Rough CPU seconds of one run: training (learning schemes) and evaluation."""
    from uavsim.schemes import get_scheme

    c = spec.config
    slots = c["training"]["eval_episodes"] * c["scene"]["duration"] / c["scene"]["dt"]
    total = slots / EVAL_SLOTS_PER_CPU_SECOND + RUN_OVERHEAD_S
    if get_scheme(spec.scheme).learns:
        total += training_seconds(spec.scheme, c)
    return total


@dataclass
class Cost:
    """CPU seconds and runs, in total and broken down by part and by scheme."""

    seconds: float = 0.0
    runs: int = 0
    by_part: dict[str, list[float]] = field(default_factory=dict)  # part → [runs, seconds]
    by_scheme: dict[str, list[float]] = field(default_factory=dict)

    @classmethod
    def of(cls, specs: Iterable[RunSpec], part_of: Callable[[RunSpec], str]) -> Cost:
        cost = cls()
        for spec in specs:
            sec = run_seconds(spec)
            cost.seconds += sec
            cost.runs += 1
            for table, key in ((cost.by_part, part_of(spec)), (cost.by_scheme, spec.scheme)):
                row = table.setdefault(key, [0, 0.0])
                row[0] += 1
                row[1] += sec
        return cost

    def lines(self, workers: int) -> list[str]:
        """The breakdown as text lines, CPU-hours (``--dry-run``)."""
        out = [
            f"  about {self.seconds / 3600:.2f} CPU-hours, "
            f"{self.seconds / 3600 / max(workers, 1):.2f} h on {workers} worker(s)"
        ]
        for title, table in (("part", self.by_part), ("scheme", self.by_scheme)):
            out.append(f"  {title:<18} {'runs':>6} {'CPU-h':>8}")
            for key, (n, sec) in sorted(table.items(), key=lambda kv: -kv[1][1]):
                out.append(f"  {key:<18} {int(n):>6} {sec / 3600:>8.2f}")
        return out
