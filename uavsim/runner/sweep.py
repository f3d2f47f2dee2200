"""YAML-defined parameter sweeps (Figs. 5–10).

A sweep file in ``experiments/sweeps/NAME.yaml`` names a figure, the swept key and its
values (or explicit points, each a set of overrides), the schemes and the seeds, and
per-preset reductions. Each point × scheme × seed is one run folder under
``results/PRESET/sweeps/NAME/``; the tidy CSV ``results/PRESET/sweeps/NAME.csv`` holds
one row per finished run and is rewritten atomically after each run, so a killed sweep
loses nothing and a rerun skips what is done. Next to it, ``NAME.summary.csv`` holds the
mean over seeds of each (point, scheme) with its 95 % interval, and ``NAME.json`` the
sweep's label, the interval method, and a study's title and point labels.
:class:`uavsim.runner.sweep_run.SweepRun` runs sweeps and rewrites these files.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from uavsim.analysis.stats import METHOD
from uavsim.config.loader import (
    EXPERIMENTS,
    ConfigError,
    config_to_dict,
    known_keys,
    yaml_load,
)
from uavsim.errors import UserError, did_you_mean, suggestion
from uavsim.plotting.registry import sweep_figure_names
from uavsim.runner.run_folder import atomic_write_csv, atomic_write_text, read_manifest
from uavsim.runner.tasks import RunSpec
from uavsim.schemes import get_scheme

SWEEPS = EXPERIMENTS / "sweeps"
METRICS = [
    "mean_satisfaction",
    "mean_satisfaction_std",
    "s_total",
    "return",
    "sat_low",
    "sat_medium",
    "sat_high",
    "served_fraction",
    "blocked_fraction",
    "viol_boundary",
    "viol_obstacle",
    "viol_collision",
    "energy_used_j",
    "uav_failures",
    "first_failure_slot",
    "reassociations",
]
CSV_COLUMNS = ["sweep", "x", "scheme", "seed", *METRICS, "episodes", "config_hash", "run_dir"]


class _Strict(BaseModel):
    """Sweep-file models reject unknown keys and never change once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Point(_Strict):
    """One point of a sweep: its x value and the config overrides it applies."""

    x: float
    set: dict[str, Any] = Field(default_factory=dict)
    label: str | None = None  # a study's name of the point, its tick on the figure's x axis


class PresetReduction(_Strict):
    """What a preset changes of a sweep: fewer values, points, seeds or schemes, and
    overrides of its own (for every scheme, or for some)."""

    values: list[float] | None = Field(default=None, min_length=1)
    points: list[float] | None = Field(default=None, min_length=1)  # x values to keep
    seeds: list[int] | None = Field(default=None, min_length=1)
    schemes: list[str] | None = Field(default=None, min_length=1)
    set: dict[str, Any] = Field(default_factory=dict)  # extra overrides for this preset
    # seeds of particular schemes (e.g. fewer for costly baselines), else ``seeds``
    scheme_seeds: dict[str, list[int]] = Field(default_factory=dict)
    # extra overrides of particular schemes only, after ``set`` (say a search's budget
    # shape): the other schemes' configs stay as they are
    scheme_set: dict[str, dict[str, Any]] = Field(default_factory=dict)


class SweepFile(_Strict):
    """A sweep or study file (``experiments/sweeps``, ``experiments/studies``): the swept
    key and values, or explicit points; the schemes and seeds; per-preset reductions;
    and the evaluation split its runs are scored on."""

    figure: str | None = None  # None: a study reported as a CSV only (no paper figure)
    label: str
    title: str | None = None  # a study figure's title, in words (default: the name)
    key: str | None = None
    values: list[float] | None = Field(default=None, min_length=1)
    points: list[Point] | None = Field(default=None, min_length=1)
    schemes: list[str] = Field(min_length=1)
    seeds: list[int] = Field(min_length=1)
    set: dict[str, Any] = Field(default_factory=dict)
    presets: dict[str, PresetReduction] = Field(default_factory=dict)
    # the evaluation episodes its runs are scored on: a study that decides something
    # reads validation episodes; tables, figures and claims read test episodes
    split: Literal["test", "validation"] = "test"
    # the study's written answer, its numbers as placeholders that ``uavsim report`` fills
    # from the result files (uavsim.analysis.answers): no result typed by hand
    answer: str | None = None

    @model_validator(mode="after")
    def _shape(self) -> SweepFile:
        """A known figure, and exactly one of key + values or points."""
        if self.figure is not None and self.figure not in sweep_figure_names():
            names = ", ".join(sweep_figure_names())
            raise ValueError(f"figure must be one of {names} (or omitted)")
        if (self.key is None) == (self.points is None):
            raise ValueError("give either key + values or points")
        if self.key is not None and not self.values:
            raise ValueError("key needs a non-empty values list")
        return self

    def resolved_points(self, preset: str) -> list[Point]:
        """The points that ``preset`` runs (its values or points, else all)."""
        red = self.presets.get(preset, PresetReduction())
        if self.key is not None:
            values = red.values or self.values or []
            return [Point(x=v, set={self.key: _num(v)}) for v in values]
        pts = self.points or []
        if red.points:
            keep = set(red.points)
            pts = [p for p in pts if p.x in keep]
        return pts

    def resolved(self, preset: str) -> tuple[list[Point], list[str], list[int]]:
        """(points, schemes, seeds) that ``preset`` runs."""
        red = self.presets.get(preset, PresetReduction())
        return self.resolved_points(preset), red.schemes or self.schemes, red.seeds or self.seeds


def _num(v: float) -> int | float:
    """A whole float as an int (run folder names, override values)."""
    return int(v) if float(v).is_integer() else v


def sweep_names() -> list[str]:
    """The sweeps of ``experiments/sweeps`` by name."""
    return sorted(p.stem for p in SWEEPS.glob("*.yaml"))


def load_sweep(name_or_path: str) -> tuple[str, SweepFile]:
    """(stem, file) of a sweep named in ``experiments/sweeps`` or of a YAML path; any
    problem is a one-line UserError naming the key."""
    path = Path(name_or_path)
    if not path.suffix:
        path = SWEEPS / f"{name_or_path}.yaml"
    if not path.is_file():
        raise UserError(
            f"unknown sweep {name_or_path!r}{suggestion(name_or_path, sweep_names())}; "
            f"known sweeps: {', '.join(sweep_names())}"
        )
    try:
        data = yaml_load(path.read_text())
    except UnicodeDecodeError:
        raise UserError(f"{path}: not a text (UTF-8) YAML file") from None
    except yaml.YAMLError:
        raise UserError(f"{path}: malformed YAML") from None
    try:
        sweep = SweepFile.model_validate(data or {})
    except ValidationError as exc:
        errs = exc.errors()  # a misspelt key first: it also makes the right key "missing"
        err = next((e for e in errs if e["type"] == "extra_forbidden"), errs[0])
        loc = ".".join(str(p) for p in err["loc"])
        msg = err["msg"].removeprefix("Value error, ")
        if err["type"] == "extra_forbidden":
            known = known_keys(err["loc"][:-1], SweepFile)
            hint = did_you_mean(err["loc"][-1], known) or f"known keys: {', '.join(known)}"
            msg = f"unknown key ({hint})"
        raise UserError(f"{path}: {loc + ': ' if loc else ''}{msg}") from None
    for s in sweep.schemes:
        get_scheme(s)
    for red in sweep.presets.values():
        for s in [*(red.schemes or []), *red.scheme_seeds, *red.scheme_set]:
            get_scheme(s)
    return path.stem, sweep


def _overrides(d: dict[str, Any]) -> list[str]:
    """A mapping of key paths to values as ``--set`` strings."""
    return [
        f"{k}={yaml.safe_dump(v, default_flow_style=True).strip().removesuffix('...').strip()}"
        for k, v in d.items()
    ]


def sweep_specs(
    name: str,
    sweep: SweepFile,
    preset: str,
    results: Path,
    sets: list[str] = (),
    files: list[Path] = (),
    split: str | None = None,
) -> list[RunSpec]:
    """One RunSpec per point × scheme × seed, evaluated on ``split`` (default: the sweep
    file's). Config layers, later ones winning: default, preset, the scheme's defaults,
    ``files``, the sweep's ``set``, its preset ``set`` and ``scheme_set`` of the scheme,
    the point, ``sets``, then the scheme's patch (which none of them may contradict)."""
    points, schemes, seeds = sweep.resolved(preset)
    swept = {k for p in points for k in p.set}
    for item in sets:
        key = item.split("=", 1)[0].strip()
        if key in swept:
            raise UserError(
                f"--set {key} would override the values sweep {name} varies; "
                "drop it or sweep another key"
            )
    base_dir = results / "sweeps" / name
    specs = []
    for p in points:
        for scheme_name in schemes:
            scheme = get_scheme(scheme_name)
            red = sweep.presets.get(preset)
            for seed in red.scheme_seeds.get(scheme_name, seeds) if red else seeds:
                extra = (
                    [*_overrides(red.set), *_overrides(red.scheme_set.get(scheme_name, {}))]
                    if red
                    else []
                )
                over = [*_overrides(sweep.set), *extra, *_overrides(p.set), *sets, f"seed={seed}"]
                try:
                    cfg = scheme.load_config(files, over, preset)
                except ConfigError as exc:
                    raise UserError(f"sweep {name}, point x={p.x:g}: {exc}") from None
                run_dir = base_dir / scheme_name / f"x{_num(p.x)}-s{seed}"
                tags = (("sweep", name), ("x", p.x))
                spec = RunSpec(
                    scheme_name, run_dir, config_to_dict(cfg), tags,
                    split=split or sweep.split, preset=preset,
                )  # fmt: skip
                specs.append(spec)
    return specs


def sweep_table(name: str, specs: list[RunSpec], summaries: dict[int, dict]) -> pd.DataFrame:
    """The tidy table of the finished runs among ``specs``; ``config_hash`` is the hash in
    each run's own manifest (the config it ran with)."""
    rows = []
    for i, spec in enumerate(specs):
        if i not in summaries:
            continue
        s = summaries[i]
        tags = dict(spec.tags)
        rows.append(
            {
                "sweep": name,
                "x": tags["x"],
                "scheme": spec.scheme,
                "seed": spec.config.get("seed", 0),
                **{m: s.get(m) for m in METRICS},
                "episodes": s.get("episodes"),
                "config_hash": read_manifest(spec.run_dir).get("config_hash"),
                # relative to the CSV's folder, so results move and compare across folders
                "run_dir": spec.run_dir.relative_to(spec.run_dir.parents[2]).as_posix(),
            }
        )
    return pd.DataFrame(rows, columns=CSV_COLUMNS)


def write_sweep_csv(path: Path, table: pd.DataFrame) -> None:
    """``NAME.csv``, its rows ordered by point, scheme and seed (atomic)."""
    atomic_write_csv(table.sort_values(["x", "scheme", "seed"]), path)


def table_stem(name: str, split: str) -> str:
    """The stem of a sweep's tables: ``NAME`` on the test episodes (``NAME.csv``,
    ``NAME.summary.csv``, ``NAME.paired.csv``, ``NAME.json``), ``NAME.validation`` on the
    validation episodes."""
    return name if split == "test" else f"{name}.{split}"


def sweep_meta(name: str, sweep: SweepFile, split: str = "test") -> dict[str, Any]:
    """What ``NAME.json`` records: the x column (``label``, ``key``), the interval
    method, a study's ``title`` and point labels when its file gives them, and, off the
    test episodes, which evaluation split the tables hold."""
    meta: dict[str, Any] = {
        "sweep": name,
        "figure": sweep.figure,
        "label": sweep.label,
        "key": sweep.key,
        "interval": f"95 % interval of the mean over seeds and episodes: {METHOD}",
        **({"split": split} if split != "test" else {}),
    }
    if sweep.title:
        meta["title"] = sweep.title
    if any(p.label for p in sweep.points or []):
        meta["points"] = [{"x": p.x, "label": p.label} for p in sweep.points or []]
    return meta


def write_sweep_meta(path: Path, name: str, sweep: SweepFile, split: str = "test") -> None:
    """``NAME.json`` next to ``NAME.csv`` (:func:`sweep_meta`), for figures drawn from
    the result files alone (``uavsim plot NAME`` of any sweep)."""
    text = json.dumps(sweep_meta(name, sweep, split), indent=2, sort_keys=True) + "\n"
    atomic_write_text(path, text)
