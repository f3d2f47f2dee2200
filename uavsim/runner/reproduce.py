"""``uavsim reproduce``: every run behind the default-scenario figures and table.

The plan (schemes, seeds per preset) lives in ``experiments/reproduce.yaml``. Runs go to
``results/PRESET/runs/SCHEME-sSEED``; the table to ``results/PRESET/evaluation.{csv,md}``.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from uavsim.config.loader import EXPERIMENTS, config_to_dict, yaml_load
from uavsim.errors import UserError
from uavsim.runner.episodes import cells, common_episodes, run_episodes, summarize
from uavsim.runner.run_folder import atomic_write_csv, atomic_write_text
from uavsim.runner.stats import METHOD, paired_difference, score_matrix
from uavsim.runner.tasks import RunSpec
from uavsim.schemes import get_scheme

PLAN_FILE = EXPERIMENTS / "reproduce.yaml"
TABLE_COLUMNS = [
    "mean_satisfaction",
    "sat_low",
    "sat_medium",
    "sat_high",
    "served_fraction",
    "viol_boundary",
    "viol_obstacle",
    "viol_collision",
    "uav_failures",
    "first_failure_slot",
    "energy_used_j",
]


class PresetPlan(BaseModel):
    model_config = ConfigDict(extra="forbid")
    seeds: dict[str, list[int]] = Field(min_length=1)
    # training.total_steps per learning scheme (``default`` for the rest); none: the preset's
    steps: dict[str, int] = Field(default_factory=dict)

    def seeds_of(self, scheme: str) -> list[int]:
        return self.seeds.get(scheme, self.seeds.get("default", [0]))

    def steps_of(self, scheme: str) -> list[str]:
        """The --set override of the scheme's step budget, if the plan gives one."""
        steps = self.steps.get(scheme, self.steps.get("default"))
        return [] if steps is None else [f"training.total_steps={steps}"]


class Plan(BaseModel):
    model_config = ConfigDict(extra="forbid")
    schemes: list[str] = Field(min_length=1)
    presets: dict[str, PresetPlan]


def load_plan(path: Path | None = None) -> Plan:
    path = PLAN_FILE if path is None else path
    try:
        plan = Plan.model_validate(yaml_load(path.read_text()))
    except (yaml.YAMLError, ValidationError) as exc:
        raise UserError(f"{path}: invalid plan ({str(exc).splitlines()[0]})") from None
    for s in plan.schemes:
        get_scheme(s)
    return plan


def default_specs(
    preset: str, results: Path, sets: list[str] = (), files: list[Path] = ()
) -> list[RunSpec]:
    plan = load_plan()
    if preset not in plan.presets:
        raise UserError(f"{PLAN_FILE} has no plan for preset {preset!r}")
    specs = []
    for name in plan.schemes:
        scheme = get_scheme(name)
        budget = plan.presets[preset].steps_of(name) if scheme.learns else []
        for seed in plan.presets[preset].seeds_of(name):
            overrides = [*budget, *sets, f"seed={seed}"]
            cfg = scheme.load_config(files, overrides, preset)
            run_dir = results / "runs" / f"{name}-s{seed}"
            specs.append(RunSpec(name, run_dir, config_to_dict(cfg), preset=preset))
    return specs


def write_table(specs: list[RunSpec], results: Path) -> pd.DataFrame:
    """Per scheme: the mean over seeds of each run's mean over the evaluation episodes,
    with its 95 % interval over seeds and episodes (:mod:`uavsim.runner.stats`), and the
    std over all evaluation episodes of all seeds."""
    allm = pd.concat([run_episodes(s.run_dir) for s in specs], ignore_index=True)
    g = allm.groupby("scheme", sort=False)
    table = g[TABLE_COLUMNS].mean()
    ci = summarize(common_episodes(allm), ["scheme"]).set_index("scheme")
    table.insert(1, "ci_low", ci["ci_low"])
    table.insert(2, "ci_high", ci["ci_high"])
    table.insert(3, "std_satisfaction", g["mean_satisfaction"].std(ddof=0))
    table.insert(0, "episodes", g.size())
    table.insert(0, "seeds", g["seed"].nunique())
    table = table.sort_values("mean_satisfaction", ascending=False).reset_index()
    atomic_write_csv(table, results / "evaluation.csv")
    paired = paired_table(common_episodes(allm), list(table["scheme"]))
    atomic_write_csv(paired, results / "evaluation_paired.csv")
    atomic_write_text(results / "evaluation.md", table_markdown(table) + paired_markdown(paired))
    return table


# each scheme is compared, over the shared evaluation episodes, with these references
REFERENCES = ("heuristic-sat", "heuristic", "proposed")


def paired_table(df: pd.DataFrame, order: list[str]) -> pd.DataFrame:
    """scheme − reference mean satisfaction over the same evaluation episodes (common
    random numbers), with its 95 % interval, for every scheme (in ``order``) and every
    reference present."""
    by = cells(df, "mean_satisfaction", ["scheme"])
    rows = []
    for ref in (r for r in REFERENCES if (r,) in by):
        for scheme in order:
            if scheme == ref or (scheme,) not in by:
                continue
            d = paired_difference(by[(scheme,)], by[(ref,)])
            rows.append([scheme, ref, d.n_seeds, d.value, d.low, d.high])
    return pd.DataFrame(
        rows, columns=["scheme", "reference", "min_seeds", "diff", "ci_low", "ci_high"]
    )


POINT_METRICS = ("mean_satisfaction", "uav_failures", "violations")


def points_table(episodes: pd.DataFrame, reference: float) -> pd.DataFrame:
    """A study's points against its ``reference`` point (its first), per scheme: each
    metric of :data:`POINT_METRICS` (``violations``: violating events of every kind per
    episode) at x − at the reference over the same seeds and evaluation episodes, with
    its 95 % interval. ``episodes``: the study's episodes (columns x, scheme, seed,
    episode and the metrics of metrics.csv)."""
    df = episodes.assign(
        violations=episodes[["viol_boundary", "viol_obstacle", "viol_collision"]].sum(axis=1)
    )
    rows = []
    for scheme, g in df.groupby("scheme", sort=False):
        ref = g[g["x"] == reference]
        if ref.empty:
            continue
        for x, at in g[g["x"] != reference].groupby("x", sort=True):
            seeds = sorted(set(at["seed"]) & set(ref["seed"]))
            a, b = at[at["seed"].isin(seeds)], ref[ref["seed"].isin(seeds)]
            for metric in POINT_METRICS:
                d = paired_difference(score_matrix(a, metric), score_matrix(b, metric))
                rows.append([scheme, x, reference, metric, d.n_seeds, d.value, d.low, d.high])
    columns = ["scheme", "x", "reference", "metric", "seeds", "diff", "ci_low", "ci_high"]
    return pd.DataFrame(rows, columns=columns)


def paired_markdown(t: pd.DataFrame) -> str:
    if t.empty:
        return ""
    refs = list(dict.fromkeys(t["reference"]))
    head = "\n| scheme | " + " | ".join(f"− {r} [95 % interval]" for r in refs) + " |\n"
    head += "|---|" + "---|" * len(refs) + "\n"
    rows = []
    for scheme, g in t.groupby("scheme", sort=False):
        cell = {
            r.reference: f"{r.diff:+.3f} [{r.ci_low:+.3f}, {r.ci_high:+.3f}]"
            for r in g.itertuples()
        }
        rows.append(f"| {scheme} | " + " | ".join(cell.get(r, "–") for r in refs) + " |")
    foot = (
        "\nPaired differences of mean satisfaction over the same evaluation episodes (every "
        "scheme plays the same starts, fading and urgency changes), same interval method; an "
        "interval above 0 means the scheme beats the reference on this scenario.\n"
    )
    return head + "\n".join(rows) + "\n" + foot


def table_markdown(t: pd.DataFrame) -> str:
    head = (
        "| scheme | seeds × episodes | mean satisfaction [95 % interval] | low / medium / high "
        "| served | violations b / o / c per episode | UAV failures | first failure (slot) |\n"
        "|---|---|---|---|---|---|---|---|\n"
    )
    rows = []
    for r in t.itertuples():
        ff = "–" if pd.isna(r.first_failure_slot) else f"{r.first_failure_slot:.0f}"
        rows.append(
            f"| {r.scheme} | {r.seeds} × {r.episodes // max(r.seeds, 1)} | "
            f"{r.mean_satisfaction:.3f} [{r.ci_low:.3f}, {r.ci_high:.3f}] | "
            f"{r.sat_low:.2f} / {r.sat_medium:.2f} / {r.sat_high:.2f} | {r.served_fraction:.2f} | "
            f"{r.viol_boundary:.1f} / {r.viol_obstacle:.1f} / {r.viol_collision:.1f} | "
            f"{r.uav_failures:.2f} | {ff} |"
        )
    foot = (
        "\nMean satisfaction: S_total/(K·T), the mean over seeds of each run's mean over the "
        f"evaluation episodes. 95 % interval: {METHOD}. With one seed of a learned scheme the "
        "interval covers the evaluation episodes only, not the seed-to-seed spread. "
        "Violations: UAV-slots per episode.\n"
    )
    return head + "\n".join(rows) + "\n" + foot
