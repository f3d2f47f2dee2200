"""What a batch of runs costs in CPU time, before it runs (``--dry-run``)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

from uavsim.runner.tasks import RunSpec

# Training env steps per CPU second of one single-threaded worker, by learner: the median
# over the committed quick runs (sweep points included) of env steps over the wall time in
# each run's curve.csv, two workers on the 2-core machine of the README. Measured, and
# checked against the committed runs, by benchmarks/run_rates.py
# (results/benchmarks/run_rates.json). A scheme whose step costs more or less than its
# learner's gives its own rate in its ``Scheme.cost`` (residual-sat runs heuristic-sat's
# controller every step; pure-ppo has no water-filling; shared-sat is the per-UAV actor
# with velocity commands; plan-search makes batches of heuristic-sat scenarios).
STEPS_PER_CPU_SECOND = {"ppo": 2200.0, "per-uav": 515.0}
# DDPG: a CPU time per env step plus one per gradient update, times the update-to-data
# ratio, fitted to the committed runs at two UTD ratios and checked by
# benchmarks/run_rates.py
DDPG_SECONDS_PER_STEP = 2.1e-4
DDPG_SECONDS_PER_UPDATE = 1.25e-2
# PPO's CPU time per env step: a part that the epochs do not change (the simulator, the
# rollout) and a part per epoch of the update, a least-squares fit over epoch counts for
# `proposed`'s flat MLP at 64 envs × 32 steps, measured by benchmarks/training_fps.py
# --scan-epochs (results/benchmarks/training_fps.json). The rate of the `ppo` class is
# measured at PPO_RATE_EPOCHS (every committed run) and scaled by it.
PPO_SECONDS_PER_STEP_FIXED = 1.51e-4
PPO_SECONDS_PER_STEP_EPOCH = 2.22e-5
PPO_RATE_EPOCHS = 10
# Per PPO learner: the share of its CPU time per step at PPO_RATE_EPOCHS that each epoch
# costs. The flat MLP's from the fit above; the per-UAV actor's from the wall times t₃, t₁₀
# per run of shared-sat's 3- and 10-epoch studies
# (results/benchmarks/shared_sat_epochs_summary.csv), share = (1 − t₃/t₁₀)/7; residual-sat's
# own share (its ``Scheme.cost``) likewise from residual_epochs_summary.csv. Not measured:
# proposed-shared (priced as shared-sat, the same per-UAV actor) and pure-ppo (as the flat
# MLP). plan-search makes no gradient updates.
_FLAT_SHARE = PPO_SECONDS_PER_STEP_EPOCH / (
    PPO_SECONDS_PER_STEP_FIXED + PPO_SECONDS_PER_STEP_EPOCH * PPO_RATE_EPOCHS
)
EPOCH_SHARE = {"ppo": _FLAT_SHARE, "per-uav": 0.0834}
# The fixed costs of a command besides training, which dominate short commands (a smoke
# sweep or reproduction priced by training steps and evaluation slots alone comes out far
# too cheap). Measured by benchmarks/run_overhead.py: it runs real commands (smoke sweeps,
# the smoke reproduction, single runs) and keeps their CPU and wall times, and the
# machine's load and speed, beside this model's estimates in
# results/benchmarks/run_overhead.json; a test keeps each estimate within 2× of its
# measurement, and runs a tiny sweep to check. Its machine is slower than that of the
# training rates above.
PROCESS_START_S = 2.2  # a uavsim process: the interpreter, the CLI, the schemes, the config
BATCH_START_S = 2.0  # sweep and reproduce: pandas, the runner, every run's config resolved
RUN_STACK_S = 4.5  # torch and SB3, and a process's first training (one-time set-up)
WORKER_START_S = 7.0  # a pool worker: a fresh interpreter that imports all of these
RUN_OVERHEAD_S = 0.3  # per run: config, manifest (git, package versions), files, sweep tables
TRAINING_OVERHEAD_S = 0.5  # per training: env, model, checkpoints, curve and diagnostics
# Per step of the batched training env (all its envs together: the simulator's slot, the
# policy's forward pass, SB3's bookkeeping). The rates above are at RATE_N_ENVS envs, which
# share it; fewer envs (the smoke preset's 2) share it less, so an env step costs more than
# the rates alone say.
VEC_STEP_S = 7.5e-3
RATE_N_ENVS = 64
# Evaluation runs every episode at once in one batched simulator: a cost per slot, and a
# smaller one per episode and slot; the heuristic's hover-point planning takes PLAN_S once
# per evaluation, in every scheme that plans (``Scheme.cost.plans``: residual-sat and
# plan-search plan as heuristic-sat does).
EVAL_SECONDS_PER_SLOT = 3.5e-3
EVAL_SECONDS_PER_EPISODE_SLOT = 0.3e-3
PLAN_S = 1.5
# reproduce, after its runs: the evaluation table, 10 figures (matplotlib's import
# included) and the claims
REPORT_S = 16.0
SB3_LEARNERS = ("ppo", "ddpg")  # their env steps go through the batched training env
# The imitation warm start (imitation-sat, training.imitation) before PPO: each of its
# rounds flies its episodes (a rollout, IMITATION_ROLLOUT_S per env step) and then fits the
# clone for its epochs over all data so far (per sample and epoch, by policy class), so
# round r costs rollout + epochs · (r + 1) · samples per round · that. Fitted to the
# rounds' wall times in warmstart.csv of the committed imitation studies (5 rounds × 64
# episodes, 20 epochs): the flat MLP's clone 229 s (imitation-warmstart), the per-UAV
# actor's 1,029–1,037 s (imitation-shared).
IMITATION_ROLLOUT_S = 1.5e-4
IMITATION_FIT_S = {"ppo": 5.7e-5, "per-uav": 2.65e-4}


def _learner_class(scheme: str, config: dict) -> str:
    """The learner whose measured rate prices ``scheme``: ``ppo``, ``per-uav``, ``ddpg``."""
    from uavsim.schemes import get_scheme

    s = get_scheme(scheme)
    if s.algo == "ddpg":
        return "ddpg"
    if config["training"]["ppo"]["policy"] == "per-uav" or s.network is not None:
        return "per-uav"
    return "ppo"


def rate_class(scheme: str, config: dict) -> str:
    """Which measured rate prices ``scheme``'s training: a scheme of its own (its
    ``Scheme.cost`` gives a rate), or its learner (``ppo``, ``per-uav``, ``ddpg``)."""
    from uavsim.schemes import get_scheme

    if get_scheme(scheme).cost.steps_per_cpu_second is not None:
        return scheme
    return _learner_class(scheme, config)


def epoch_share(rate_class: str, config: dict | None = None) -> float | None:
    """The share of a PPO rate class's CPU time per step that each epoch costs: a PPO
    learner's, or a scheme's own (else its learner's, under ``config``: the default
    config's if None); None for a scheme without gradient updates."""
    if rate_class in EPOCH_SHARE:
        return EPOCH_SHARE[rate_class]
    from uavsim.schemes import get_scheme

    s = get_scheme(rate_class)
    if s.algo != "ppo":
        return None
    if s.cost.epoch_share is not None:
        return s.cost.epoch_share
    if config is None:
        from uavsim.config.loader import config_to_dict

        config = config_to_dict(s.load_config())
    return EPOCH_SHARE[_learner_class(rate_class, config)]


def epoch_factor(n_epochs: int, rate_class: str = "ppo") -> float:
    """CPU time per PPO env step at ``n_epochs`` over that at PPO_RATE_EPOCHS, for a PPO
    rate class (a learner of EPOCH_SHARE, or a scheme of its own rate)."""
    return 1.0 - (epoch_share(rate_class) or 0.0) * (PPO_RATE_EPOCHS - n_epochs)


def assumed_rate(scheme: str, config: dict) -> float:
    """Training env steps per CPU second assumed for ``scheme`` under ``config``."""
    from uavsim.schemes import get_scheme

    key = rate_class(scheme, config)
    if key == "ddpg":
        utd = config["training"]["ddpg"]["utd_ratio"]
        return 1.0 / (DDPG_SECONDS_PER_STEP + utd * DDPG_SECONDS_PER_UPDATE)
    rate = get_scheme(scheme).cost.steps_per_cpu_second or STEPS_PER_CPU_SECOND[key]
    share = epoch_share(key, config)
    if share is None:  # no gradient updates
        return rate
    return rate / (1.0 - share * (PPO_RATE_EPOCHS - config["training"]["ppo"]["n_epochs"]))


def training_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds to train ``scheme`` under ``config`` (a resolved config dict)."""
    from uavsim.schemes import get_scheme

    per_step = 1.0 / assumed_rate(scheme, config)
    if get_scheme(scheme).algo in SB3_LEARNERS:
        per_step += VEC_STEP_S * (1.0 / config["training"]["n_envs"] - 1.0 / RATE_N_ENVS)
    total = config["training"]["total_steps"] * per_step + TRAINING_OVERHEAD_S
    if get_scheme(scheme).expert is not None:
        total += imitation_seconds(scheme, config)
    return total


def imitation_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds of the imitation warm start (behaviour cloning and DAgger rounds)
    of a scheme with an expert, under ``config``."""
    im = config["training"]["imitation"]
    slots = config["scene"]["duration"] / config["scene"]["dt"]
    samples = im["episodes"] * slots  # per round
    rounds = im["rounds"]
    fit = IMITATION_FIT_S["per-uav" if _learner_class(scheme, config) == "per-uav" else "ppo"]
    rollout = rounds * samples * IMITATION_ROLLOUT_S
    return rollout + im["epochs"] * samples * fit * rounds * (rounds + 1) / 2


def evaluation_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds of a run's evaluation (all episodes at once)."""
    slots = config["scene"]["duration"] / config["scene"]["dt"]
    episodes = config["training"]["eval_episodes"]
    from uavsim.schemes import get_scheme

    plan = PLAN_S if get_scheme(scheme).cost.plans else 0.0
    return plan + slots * (EVAL_SECONDS_PER_SLOT + episodes * EVAL_SECONDS_PER_EPISODE_SLOT)


def run_seconds(spec: RunSpec) -> float:
    """Rough CPU seconds of one run: training (learning schemes), evaluation and files."""
    from uavsim.schemes import get_scheme

    total = RUN_OVERHEAD_S + evaluation_seconds(spec.scheme, spec.config)
    if get_scheme(spec.scheme).learns:
        total += training_seconds(spec.scheme, spec.config)
    return total


def command_seconds(scheme: str, config: dict) -> float:
    """Rough CPU seconds of ``uavsim train`` (with its evaluation) or ``uavsim evaluate``
    of one run: its process, torch and SB3 for a learning scheme, the run."""
    from uavsim.schemes import get_scheme

    stack = RUN_STACK_S if get_scheme(scheme).learns else 0.0
    return PROCESS_START_S + stack + run_seconds(RunSpec(scheme, Path(), config))


@dataclass
class Cost:
    """CPU seconds and runs, in total and broken down by part and by scheme; the processes
    that run them (:meth:`processes`) and ``report``, what the command does after its runs
    (reproduce's figures), come on top."""

    seconds: float = 0.0  # the runs'
    runs: int = 0
    longest: float = 0.0  # the longest run's
    report: float = 0.0
    by_part: dict[str, list[float]] = field(default_factory=dict)  # part → [runs, seconds]
    by_scheme: dict[str, list[float]] = field(default_factory=dict)

    @classmethod
    def of(
        cls, specs: Iterable[RunSpec], part_of: Callable[[RunSpec], str], report: float = 0.0
    ) -> Cost:
        cost = cls(report=report)
        for spec in specs:
            sec = run_seconds(spec)
            cost.seconds += sec
            cost.runs += 1
            cost.longest = max(cost.longest, sec)
            for table, key in ((cost.by_part, part_of(spec)), (cost.by_scheme, spec.scheme)):
                row = table.setdefault(key, [0, 0.0])
                row[0] += 1
                row[1] += sec
        return cost

    def pool(self, workers: int) -> int:
        """Worker processes that run the runs (0: the command's own process runs them, as
        tasks.run_all does for one worker or one run)."""
        return min(workers, self.runs) if workers > 1 and self.runs > 1 else 0

    def processes(self, workers: int) -> float:
        """CPU seconds of starting the command's process and the workers, or of the run
        stack in the command's own process."""
        start = PROCESS_START_S + BATCH_START_S
        if not self.runs:
            return start
        pool = self.pool(workers)
        return start + (pool * WORKER_START_S if pool else RUN_STACK_S)

    def total(self, workers: int) -> float:
        """CPU seconds of the whole command."""
        return self.seconds + self.processes(workers) + self.report

    def wall(self, workers: int) -> float:
        """Seconds the command takes on ``workers`` cores: its start, the workers' start
        (at once), the runs spread over the workers but never less than the longest, the
        report."""
        pool = self.pool(workers)
        start = PROCESS_START_S + BATCH_START_S
        start += (WORKER_START_S if pool else RUN_STACK_S) if self.runs else 0.0
        return start + max(self.seconds / max(pool, 1), self.longest) + self.report

    def lines(self, workers: int) -> list[str]:
        """The breakdown as text lines, CPU-hours (``--dry-run``); ``overhead`` is the
        processes' start and the report."""
        overhead = self.processes(workers) + self.report
        out = [
            f"  about {self.total(workers) / 3600:.2f} CPU-hours, "
            f"{self.wall(workers) / 3600:.2f} h on {workers} worker(s)"
        ]
        for title, table in (("part", self.by_part), ("scheme", self.by_scheme)):
            out.append(f"  {title:<18} {'runs':>6} {'CPU-h':>8}")
            for key, (n, sec) in sorted(table.items(), key=lambda kv: -kv[1][1]):
                out.append(f"  {key:<18} {int(n):>6} {sec / 3600:>8.2f}")
            out.append(f"  {'overhead':<18} {'-':>6} {overhead / 3600:>8.2f}")
        return out
