"""``uavsim reproduce``: every run behind the default-scenario figures and table.

The plan (schemes, seeds per preset) lives in ``experiments/reproduce.yaml``. Runs go to
``results/PRESET/runs/SCHEME-sSEED``; the table to ``results/PRESET/evaluation.{csv,md}``.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from uavsim.analysis.episodes import common_episodes, run_episodes
from uavsim.analysis.tables import evaluation_table, paired_markdown, paired_table, table_markdown
from uavsim.config.loader import EXPERIMENTS, config_to_dict, yaml_load
from uavsim.errors import UserError
from uavsim.runner.run_folder import atomic_write_csv, atomic_write_text
from uavsim.runner.tasks import RunSpec
from uavsim.schemes import get_scheme

PLAN_FILE = EXPERIMENTS / "reproduce.yaml"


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
    """``evaluation.{csv,md}`` and ``evaluation_paired.csv`` of the runs of ``specs``
    (:func:`uavsim.analysis.tables.evaluation_table`, :func:`~uavsim.analysis.tables.
    paired_table`)."""
    allm = pd.concat([run_episodes(s.run_dir) for s in specs], ignore_index=True)
    table = evaluation_table(allm)
    atomic_write_csv(table, results / "evaluation.csv")
    paired = paired_table(common_episodes(allm), list(table["scheme"]))
    atomic_write_csv(paired, results / "evaluation_paired.csv")
    atomic_write_text(results / "evaluation.md", table_markdown(table) + paired_markdown(paired))
    return table
