"""What a batch of runs costs in CPU time, before it runs (``--dry-run``)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from uavsim.runner.tasks import RunSpec

# Training env steps per CPU second of one worker at the default scenario, measured from
# the wall_time_s of the committed quick runs (results/quick/runs/*/curve.csv, two
# single-threaded workers on the 2-core machine of the README): by learner, and for the
# schemes whose step costs more (residual-sat runs heuristic-sat's controller every step;
# shared-sat is the per-UAV actor with velocity commands).
STEPS_PER_CPU_SECOND = {"ppo": 1900.0, "per-uav": 515.0, "ddpg": 300.0}
SCHEME_STEPS_PER_CPU_SECOND = {"residual-sat": 950.0, "shared-sat": 290.0}
DDPG_MEASURED_UTD = 0.25  # the update-to-data ratio of that DDPG measurement
EVAL_SLOTS_PER_CPU_SECOND = 2000.0  # evaluation: batched episodes, slots of all episodes
RUN_OVERHEAD_S = 2.0  # start-up, files


def training_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds to train ``scheme`` under ``config`` (a resolved config dict)."""
    from uavsim.schemes import get_scheme

    algo = get_scheme(scheme).algo
    t = config["training"]
    if scheme in SCHEME_STEPS_PER_CPU_SECOND:
        rate = SCHEME_STEPS_PER_CPU_SECOND[scheme]
    elif algo == "ddpg":  # gradient updates dominate: the time scales with the UTD ratio
        rate = STEPS_PER_CPU_SECOND["ddpg"] * DDPG_MEASURED_UTD / max(t["ddpg"]["utd_ratio"], 0.05)
    elif t["ppo"]["policy"] == "per-uav" or get_scheme(scheme).network is not None:
        rate = STEPS_PER_CPU_SECOND["per-uav"]
    else:
        rate = STEPS_PER_CPU_SECOND["ppo"]
    return t["total_steps"] / rate + 3.0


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
