"""Where a scheme's gap to the heuristic lies: positioning and service, or staying alive.

    python studies/energy_gap.py [--episodes 20] [--out results/benchmarks]
        [--scheme LABEL=SOURCE]… [--reference LABEL] [--only LABEL]…
        [--preset quick] [--results results/PRESET] [--study-results results/benchmarks]

Each scheme (one run folder per training seed, learning-free schemes too) is evaluated
twice over the same evaluation episodes: under its run's own config, and with an
unlimited battery (``energy.battery_j`` = 1e9 J, so no UAV ever fails; a learned policy
then sees E/E_UAV ≈ 1 all episode). Against the reference scheme (default
``heuristic``), the gap splits into

- *positioning*: reference − scheme, both with the unlimited battery, and
- *energy*: the rest, (reference − scheme) − positioning, what the batteries cost the
  scheme beyond what they cost the reference,

each paired over the same episodes with the 95 % interval of ``uavsim.analysis.stats``.
A label's SOURCE names its runs by the file that made them: ``reproduce:SCHEME``, the
runs of SCHEME in ``experiments/reproduce.yaml``'s plan for ``--preset`` (in
``--results``, where ``uavsim reproduce`` writes them); ``STUDY@X``, every seed of point X
of ``experiments/studies/STUDY.yaml`` (``STUDY@X:SCHEME`` for a study of several schemes;
in ``--study-results``, where ``uavsim sweep experiments/studies/STUDY.yaml --preset
quick --results results/benchmarks`` writes them); or ``RUN[,RUN…]``, run folders.
Without ``--scheme`` it compares :data:`DEFAULT_SCHEMES`: ``heuristic``, ``plan-search``,
``proposed`` at its 1 M-step plateau with 10 epochs, ``proposed`` with 3 epochs to 8 and
16 M steps (the ``ppo-epochs-8m`` and ``ppo-epochs-16m`` studies, whose models are not
committed: their sweeps retrain them bit for bit), ``shared-sat`` at its 500 K-step quick
budget, with the cruise at V* to 500 K and 1 M steps (the ``shared-sat-cruise`` and
``shared-sat-cruise-1m`` studies) and with the cruise speed free within ±50 %
(``shared-sat-cruise-speed``), retrained the same way, ``random`` and ``fixed``.

Writes into ``--out``: ``energy_gap.csv`` (per scheme and battery: mean satisfaction with
its interval, UAV failures, first failure slot, violations, and the mean speed and power
of the UAVs while they serve), ``energy_gap_split.csv`` (per
scheme: total gap, positioning, energy, with intervals), ``energy_gap_slots.csv`` (per
scheme, battery and slot: mean satisfaction and live UAVs over seeds and episodes) and
``energy_gap.png`` (``--plot-only`` redraws it from the slots CSV). Nothing is trained
here. ``--only LABEL`` (repeatable) evaluates only those schemes and the reference and
replaces their rows in ``--out``'s CSVs, keeping every other row: a scheme retrained later
is added without the models of the others (sweep runs commit none).
"""

from __future__ import annotations

import argparse
import sys
from functools import lru_cache
from pathlib import Path

import pandas as pd

from uavsim.analysis.stats import estimate, mean_interval, score_matrix
from uavsim.config.loader import EXPERIMENTS
from uavsim.errors import UserError
from uavsim.runner.controllers import check_policy_fits, run_folder_config, scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.reproduce import PLAN_FILE, default_specs
from uavsim.runner.run_folder import atomic_write_csv
from uavsim.runner.sweep import load_sweep, sweep_specs

REPO = Path(__file__).resolve().parents[1]
UNLIMITED_J = 1e9  # no UAV drains this in an episode (the default is 20 kJ)
BATTERIES = ("own", "unlimited")
# each label's runs by the file that made them (see the docstring's SOURCE)
DEFAULT_SCHEMES = {
    "heuristic": "reproduce:heuristic",
    "plan-search": "reproduce:plan-search",
    "proposed, 10 epochs, 1 M": "reproduce:proposed",
    "proposed, 3 epochs, 8 M": "ppo-epochs-8m@3",
    "proposed, 3 epochs, 16 M": "ppo-epochs-16m@3",
    "shared-sat, 500 K": "reproduce:shared-sat",
    "shared-sat, cruise at V*, 500 K": "shared-sat-cruise@2",
    "shared-sat, cruise at V*, 1 M": "shared-sat-cruise-1m@2",
    "shared-sat, cruise V* ± 50 %, 500 K": "shared-sat-cruise-speed@1",
    "random": "reproduce:random",
    "fixed": "reproduce:fixed",
}
STUDY_FILES = EXPERIMENTS / "studies"
RETRAIN = (
    "retrain a study's with `uavsim sweep experiments/studies/STUDY.yaml --preset quick "
    "--results results/benchmarks`"
)
METRICS = ("mean_satisfaction", "uav_failures", "viol_boundary", "viol_obstacle")


def evaluate_run(run: Path, battery: str, episodes: int) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per-episode metrics and per-(episode, slot) satisfaction and live UAVs of one run."""
    sets = [f"energy.battery_j={UNLIMITED_J}"] if battery == "unlimited" else []
    sch, cfg = run_folder_config(run, sets=sets)
    controller = scheme_controller(sch, cfg, run)
    check_policy_fits(controller, cfg)
    res = evaluate_controller(cfg, controller, episodes, trajectory_episodes=episodes)
    sat = res.uds.groupby(["episode", "slot"], as_index=False)["satisfaction"].mean()
    traj = res.trajectory.sort_values(["episode", "uav", "slot"])
    before = traj.groupby(["episode", "uav"]).energy_j.shift(fill_value=cfg.energy.battery_j)
    traj = traj.assign(live_uavs=~traj.failed.astype(bool), spent_j=before - traj.energy_j)
    alive = traj.groupby(["episode", "slot"], as_index=False)["live_uavs"].sum()
    flying = traj[traj.live_uavs].groupby("episode")  # the slots a UAV serves in
    per_episode = pd.DataFrame(
        {
            "live_uav_slots": flying.size(),
            "live_uav_s": flying.size() * cfg.scene.dt,
            "live_spent_j": flying.spent_j.sum(),
            "speed_sum": flying.speed.sum(),
        }
    ).reset_index()
    metrics = res.metrics.merge(per_episode, on="episode", how="left", validate="one_to_one")
    return metrics, sat.merge(alive, on=["episode", "slot"], validate="one_to_one")


def evaluate_all(schemes: dict[str, list[Path]], episodes: int) -> tuple[pd.DataFrame, ...]:
    metrics, slots = [], []
    jobs = [(label, seed, run) for label, runs in schemes.items() for seed, run in enumerate(runs)]
    for i, (label, seed, run) in enumerate(jobs, 1):
        for battery in BATTERIES:
            m, s = evaluate_run(run, battery, episodes)
            keys = {"scheme": label, "battery": battery, "seed": seed}
            metrics.append(m.drop(columns="scheme", errors="ignore").assign(**keys))
            slots.append(s.assign(**keys))
            print(
                f"[{i}/{len(jobs)}] {label} s{seed} {battery} battery: mean satisfaction "
                f"{m.mean_satisfaction.mean():.3f}, UAV failures {m.uav_failures.mean():.2f}",
                flush=True,
            )
    return pd.concat(metrics, ignore_index=True), pd.concat(slots, ignore_index=True)


def cells(metrics: pd.DataFrame, label: str, metric: str = "mean_satisfaction"):
    g = metrics[metrics.scheme == label]
    return [score_matrix(g[g.battery == b], metric) for b in BATTERIES]


def table(metrics: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for (label, battery), g in metrics.groupby(["scheme", "battery"], sort=False):
        e = mean_interval(score_matrix(g, "mean_satisfaction"))
        rows.append(
            {
                "scheme": label,
                "battery": battery,
                "seeds": e.n_seeds,
                "episodes": e.n_episodes,
                "mean_satisfaction": e.value,
                "ci_low": e.low,
                "ci_high": e.high,
                **{m: g[m].mean() for m in METRICS[1:]},
                "first_failure_slot": g.first_failure_slot.mean(),
                # over the slots a UAV serves in (not the one it fails in): its
                # slot-end speed, and the power it draws (energy spent per second)
                "mean_speed_mps": g.speed_sum.sum() / g.live_uav_slots.sum(),
                "mean_power_w": g.live_spent_j.sum() / g.live_uav_s.sum(),
            }
        )
    return pd.DataFrame(rows)


def split(metrics: pd.DataFrame, reference: str) -> pd.DataFrame:
    """Per scheme: the reference's lead, with the unlimited battery, and the rest."""
    ref_own, ref_unl = cells(metrics, reference)
    parts = {
        "total": lambda m: m[..., 2] - m[..., 0],
        "positioning": lambda m: m[..., 3] - m[..., 1],
        "energy": lambda m: (m[..., 2] - m[..., 0]) - (m[..., 3] - m[..., 1]),
    }
    rows = []
    for label in metrics.scheme.unique():
        if label == reference:
            continue
        own, unl = cells(metrics, label)
        row: dict = {"scheme": label, "reference": reference}
        for name, combine in parts.items():
            e = estimate([own, unl, ref_own, ref_unl], combine)
            row |= {name: e.value, f"{name}_low": e.low, f"{name}_high": e.high}
        rows.append(row | {"seeds": e.n_seeds, "episodes": e.n_episodes})
    return pd.DataFrame(rows)


def per_slot(slots: pd.DataFrame) -> pd.DataFrame:
    keys = ["scheme", "battery", "slot"]
    return slots.groupby(keys, sort=False, as_index=False)[["satisfaction", "live_uavs"]].mean()


def plot(curves: pd.DataFrame, reference: str, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]  # then tab20b beyond 10
    palette += [plt.get_cmap("tab20b")(i) for i in range(0, 20, 2)]
    colours = dict(zip(curves.scheme.unique(), palette, strict=False))
    for (label, battery), g in curves.groupby(["scheme", "battery"], sort=False):
        style = {"color": colours[label], "lw": 2.0 if label == reference else 1.3}
        a.plot(g.slot, g.satisfaction, ls="-" if battery == "own" else ":", **style)
        if battery == "own":
            b.plot(g.slot, g.live_uavs, label=label, **style)
    a.set_xlabel("slot")
    a.set_ylabel("mean satisfaction over UDs, seeds and episodes")
    a.set_title("satisfaction per slot (solid: own battery, dotted: unlimited)", fontsize=10)
    b.set_xlabel("slot")
    b.set_ylabel("live UAVs (own battery)")
    b.set_title("UAVs alive per slot", fontsize=10)
    b.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # off the data
    fig.tight_layout()
    fig.savefig(out, dpi=130, metadata={"Software": None})
    plt.close(fig)


def parse_scheme(text: str) -> tuple[str, str]:
    label, sep, source = text.partition("=")
    if not sep or not label or not source:
        raise argparse.ArgumentTypeError(f"expected LABEL=SOURCE, got {text!r}")
    return label, source


@lru_cache
def _plan_runs(preset: str, results: Path) -> dict[str, list[Path]]:
    """Per scheme, its run folders in reproduce's plan for ``preset`` under ``results``."""
    out: dict[str, list[Path]] = {}
    for spec in default_specs(preset, results):
        out.setdefault(spec.scheme, []).append(spec.run_dir)
    return out


def runs_of(source: str, preset: str, results: Path, study_results: Path) -> list[Path]:
    """The run folders a SOURCE names (the module docstring); a UserError for a scheme,
    study or point that its file does not have."""
    if source.startswith("reproduce:"):
        scheme = source.removeprefix("reproduce:")
        plan = _plan_runs(preset, Path(results))
        if scheme not in plan:
            raise UserError(f"{PLAN_FILE} has no scheme {scheme!r}: {', '.join(plan)}")
        return plan[scheme]
    study, at, point = source.partition("@")
    if not at or "/" in study:
        return [Path(r) for r in source.split(",")]
    x, _, scheme = point.partition(":")
    path = STUDY_FILES / f"{study}.yaml"
    if not path.is_file():
        raise UserError(f"no study {study!r} in {STUDY_FILES}")
    try:
        at = float(x)
    except ValueError:
        raise UserError(f"{source!r}: the point {x!r} is not a number") from None
    name, sweep = load_sweep(str(path))
    specs = [
        s
        for s in sweep_specs(name, sweep, preset, study_results)
        if dict(s.tags)["x"] == at and scheme in ("", s.scheme)
    ]
    schemes = sorted({s.scheme for s in specs})
    if not schemes:
        of = f" of {scheme}" if scheme else ""
        raise UserError(f"{source!r}: {path} has no runs at x = {x}{of}")
    if len(schemes) > 1:
        raise UserError(f"{source!r}: {path} runs {', '.join(schemes)} at x = {x}: add :SCHEME")
    return [s.run_dir for s in specs]


def resolve_schemes(
    sources: dict[str, str],
    preset: str = "quick",
    results: Path | None = None,
    study_results: Path = REPO / "results" / "benchmarks",
) -> dict[str, list[Path]]:
    """Each label's run folders (:func:`runs_of`); ``results``: default results/PRESET."""
    results = REPO / "results" / preset if results is None else results
    return {k: runs_of(v, preset, results, study_results) for k, v in sources.items()}


def merge(old: pd.DataFrame, new: pd.DataFrame, known: set[str]) -> pd.DataFrame:
    """``old`` with the rows of ``new``'s schemes replaced in place (new schemes appended)
    and the rows of schemes no longer among the ``known`` labels dropped (a renamed
    label); the reference's rows come back identical, since evaluation is deterministic."""
    old = old[old.scheme.isin(known)]
    labels = list(dict.fromkeys([*old.scheme, *new.scheme]))
    kept = old[~old.scheme.isin(set(new.scheme))]
    both = pd.concat([kept, new], ignore_index=True)
    order = both.scheme.map({label: i for i, label in enumerate(labels)})
    return both.iloc[order.argsort(kind="stable")].reset_index(drop=True)


def main(argv: list[str] | None = None) -> dict[str, pd.DataFrame]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--scheme", type=parse_scheme, action="append", metavar="LABEL=SOURCE")
    ap.add_argument("--preset", default="quick", help="the preset the named runs were made with")
    ap.add_argument("--results", type=Path, help="reproduce's runs (default: results/PRESET)")
    ap.add_argument(
        "--study-results", type=Path, default=REPO / "results" / "benchmarks",
        help="where the studies were swept (--results of their `uavsim sweep`)",
    )  # fmt: skip
    ap.add_argument("--reference", default="heuristic", help="the label the gaps are against")
    ap.add_argument("--out", type=Path, default=REPO / "results" / "benchmarks")
    ap.add_argument(
        "--plot-only", action="store_true", help="redraw the figure from --out's slots CSV"
    )
    ap.add_argument(
        "--only",
        action="append",
        metavar="LABEL",
        help="evaluate only this scheme (and the reference); update its rows in --out's CSVs",
    )
    args = ap.parse_args(argv)
    if args.plot_only:
        slots_csv = args.out / "energy_gap_slots.csv"
        if not slots_csv.is_file():
            ap.error(f"no {slots_csv}: run this script without --plot-only first")
        slots = pd.read_csv(slots_csv)
        plot(slots, args.reference, args.out / "energy_gap.png")
        return {"_slots": slots}
    if args.episodes < 1:
        ap.error(f"--episodes must be at least 1 (got {args.episodes})")
    sources = dict(args.scheme) if args.scheme else DEFAULT_SCHEMES
    try:
        schemes = resolve_schemes(sources, args.preset, args.results, args.study_results)
    except UserError as e:
        ap.error(str(e))
    if args.reference not in schemes:
        ap.error(f"--reference {args.reference!r} is not a --scheme label: {sorted(schemes)}")
    if args.only:
        unknown = [label for label in args.only if label not in schemes]
        if unknown:
            ap.error(f"--only {unknown[0]!r} is not a scheme label: {sorted(schemes)}")
        if not all((args.out / f"energy_gap{x}.csv").is_file() for x in ("", "_split", "_slots")):
            ap.error(f"--only updates the CSVs in {args.out}: run without --only first")
        known = set(schemes)
        schemes = {k: v for k, v in schemes.items() if k in {args.reference, *args.only}}
    runs = [r for rs in schemes.values() for r in rs]
    missing = [str(r) for r in runs if not (r / "config.yaml").is_file()]
    if missing:
        ap.error(f"no run folder at {missing[0]}: train or sweep it first (see this script's doc)")
    try:
        for run in runs:  # every policy loads before minutes of evaluation are spent
            scheme_controller(*run_folder_config(run), run)
        metrics, slots = evaluate_all(schemes, args.episodes)
    except UserError as e:  # e.g. a sweep run without its (uncommitted) model.zip
        print(f"error: {e} (sweep runs keep no model: {RETRAIN})", file=sys.stderr)
        raise SystemExit(2) from None
    out = {"": table(metrics), "_split": split(metrics, args.reference), "_slots": per_slot(slots)}
    if args.only:
        out = {
            x: merge(pd.read_csv(args.out / f"energy_gap{x}.csv"), df, known)
            for x, df in out.items()
        }
    args.out.mkdir(parents=True, exist_ok=True)
    for suffix, df in out.items():
        atomic_write_csv(df, args.out / f"energy_gap{suffix}.csv")
    plot(out["_slots"], args.reference, args.out / "energy_gap.png")
    for r in out["_split"].itertuples():
        print(
            f"{args.reference} − {r.scheme}: total {r.total:+.3f} [{r.total_low:+.3f}, "
            f"{r.total_high:+.3f}] = positioning {r.positioning:+.3f} [{r.positioning_low:+.3f}, "
            f"{r.positioning_high:+.3f}] + energy {r.energy:+.3f} [{r.energy_low:+.3f}, "
            f"{r.energy_high:+.3f}]"
        )
    return out


if __name__ == "__main__":
    main()
