"""One batch of runs into one results folder: ``uavsim sweep`` and ``uavsim reproduce``.

A :class:`SweepRun` holds the default-scenario runs of ``reproduce`` (table, Figs. 4 and
11) and/or the runs of sweeps, prices them (``--dry-run``), refuses to add runs made from
uncommitted code to a committed results folder, runs them on any backend, and after each
finished run rewrites its sweep's ``NAME.csv`` and ``NAME.summary.csv``; at the end the
evaluation table. Finished runs are skipped, so an interrupted batch is simply rerun.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from uavsim.analysis.episodes import common_episodes, run_episodes, summarize
from uavsim.analysis.tables import paired_table, points_table
from uavsim.config.loader import preset_path
from uavsim.errors import UserError, suggestion
from uavsim.result_files import RunFolder
from uavsim.runner.cost import REPORT_S, Cost
from uavsim.runner.reproduce import default_specs, write_table
from uavsim.runner.run_folder import (
    atomic_write_csv,
    atomic_write_text,
    git_commit,
    read_manifest,
)
from uavsim.runner.sweep import (
    SweepFile,
    load_sweep,
    sweep_names,
    sweep_specs,
    sweep_table,
    table_stem,
    write_sweep_csv,
    write_sweep_meta,
)
from uavsim.runner.tasks import Backend, Progress, RunSpec, is_done, read_summary, run_all

DEFAULT = "default"  # the part name of the default-scenario runs
PARTS = ("all", DEFAULT, "sweeps")  # reproduce --part


def committed_folder(path: Path) -> bool:
    """``path`` holds files tracked by git (a committed results folder, results/quick)."""
    path = Path(path)
    if not path.is_dir():
        return False
    try:
        out = subprocess.run(
            ["git", "-C", str(path), "ls-files", "--", "."],
            capture_output=True,
            text=True,
            timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return False
    return out.returncode == 0 and bool(out.stdout.strip())


def resumed_runs(specs: Sequence[RunSpec]) -> list[Path]:
    """The finished run folders among ``specs`` whose manifest records a resume."""
    return [
        s.run_dir
        for s in specs
        if RunFolder(s.run_dir).manifest.is_file() and read_manifest(s.run_dir).get("resumes")
    ]


def resumed_note(folders: Sequence[Path]) -> str:
    """What a sweep says at its end about runs that were resumed from a checkpoint."""
    listed = ", ".join(str(f) for f in folders[:5]) + (" …" if len(folders) > 5 else "")
    return (
        f"note: {len(folders)} run(s) resumed from a checkpoint (their manifest's `resumes`): "
        "they match an uninterrupted run statistically, not bit for bit; for bit-exact "
        "results (a committed results folder needs them) rerun with --restart-unfinished "
        f"after an interruption, or delete and rerun: {listed}"
    )


def copy_run(src: RunSpec, dst: RunSpec) -> None:
    """Give ``dst`` (the same scheme and config as ``src``) the finished run of ``src``:
    its files without the checkpoints, its manifest naming ``dst``'s sweep tags and the
    folder it was copied from (``copy_of``, relative to ``dst``'s folder)."""
    if dst.run_dir.exists():
        shutil.rmtree(dst.run_dir)
    ignore = shutil.ignore_patterns(RunFolder.CHECKPOINTS)
    shutil.copytree(src.run_dir, dst.run_dir, ignore=ignore)
    path = RunFolder(dst.run_dir).manifest
    manifest = json.loads(path.read_text())
    manifest.update(dict(dst.tags))
    manifest["copy_of"] = os.path.relpath(src.run_dir, dst.run_dir)
    atomic_write_text(path, json.dumps(manifest, indent=2, sort_keys=True))


def figure_order(stem: str, sweep: SweepFile) -> tuple[int, str]:
    """Sweeps in the paper's figure order (fig5 … fig10, then the rest by name), so that an
    interrupted reproduction has the first seed of Fig. 5 before that of Fig. 10."""
    fig = sweep.figure or ""
    return (int(fig[3:]) if fig[3:].isdigit() else 99, stem)


def steps_text(n: int) -> str:
    """Env steps for a progress line: 640, 200 K, 1.23 M, 16 M."""
    if n >= 1_000_000:
        return f"{n / 1e6:.3g} M"
    return f"{n / 1e3:.3g} K" if n >= 10_000 else str(n)


@dataclass
class SweepRun:
    preset: str
    results: Path
    default: list[RunSpec] = field(default_factory=list)
    sweeps: dict[str, tuple[SweepFile, list[RunSpec]]] = field(default_factory=dict)
    progress_every: float = 300.0  # seconds between the lines of the runs training now
    reports: bool = False  # the command draws figures and claims after its runs (reproduce)
    _episodes: dict[Path, pd.DataFrame] = field(default_factory=dict, repr=False)

    @classmethod
    def of_sweep(
        cls,
        name_or_path: str,
        preset: str,
        results: Path,
        sets: Sequence[str] = (),
        files: Sequence[Path] = (),
        split: str | None = None,
    ) -> SweepRun:
        """The runs of one sweep file, evaluated on ``split`` (default: the file's own)."""
        preset_path(preset)  # unknown presets stop here, with the known ones listed
        stem, sweep = load_sweep(name_or_path)
        specs = sweep_specs(stem, sweep, preset, results, list(sets), list(files), split)
        return cls(preset, results, sweeps={stem: (sweep, specs)})

    @classmethod
    def of_reproduce(
        cls,
        preset: str,
        results: Path,
        part: str = "all",
        sets: Sequence[str] = (),
        files: Sequence[Path] = (),
    ) -> SweepRun:
        """``part``: all, default (the default scenario) or sweeps."""
        if part not in PARTS:
            raise UserError(
                f"--part must be all, default or sweeps, not {part!r}{suggestion(part, PARTS)}"
            )
        preset_path(preset)
        default = (
            default_specs(preset, results, list(sets), list(files)) if part != "sweeps" else []
        )
        loaded = [load_sweep(name) for name in (sweep_names() if part != DEFAULT else [])]
        sweeps = {
            stem: (sweep, sweep_specs(stem, sweep, preset, results, list(sets), list(files)))
            for stem, sweep in sorted(loaded, key=lambda s: figure_order(*s))
        }
        return cls(preset, results, default, sweeps, reports=True)

    @property
    def specs(self) -> list[RunSpec]:
        """The default runs, then the sweeps' runs seed-major (every point of every sweep
        gets its first seed before any gets a second one), sweeps in figure order."""
        swept = [s for _, specs in self.sweeps.values() for s in specs]
        return self.default + sorted(swept, key=lambda s: s.config["seed"])

    def shared(self) -> tuple[list[RunSpec], dict[Path, list[RunSpec]]]:
        """(the runs to execute, copies): a run whose scheme and resolved config equal an
        earlier spec's (the default point that several sweeps share) is not trained again;
        it becomes a copy of that run's folder once the run has finished."""
        first: dict[str, RunSpec] = {}
        copies: dict[Path, list[RunSpec]] = {}
        unique = []
        for spec in self.specs:
            key = spec.scheme + json.dumps(spec.config, sort_keys=True)
            if key in first:
                copies.setdefault(first[key].run_dir, []).append(spec)
            else:
                first[key] = spec
                unique.append(spec)
        return unique, copies

    def part_of(self, spec: RunSpec) -> str:
        return dict(spec.tags).get("sweep", DEFAULT)

    def todo(self) -> list[RunSpec]:
        """The runs not finished yet (one per shared config, :meth:`shared`). A finished
        run of another config in a run folder is a UserError, raised here, before anything
        runs."""
        unique, copies = self.shared()
        for spec in unique:  # check the copies' folders too
            for c in copies.get(spec.run_dir, []):
                is_done(c)
        return [s for s in unique if not is_done(s)]

    def pending(self) -> tuple[list[RunSpec], list[RunSpec]]:
        """(the runs not finished yet, those among them whose folder holds a finished run
        of another config): ``--dry-run`` counts and names them, a real run stops at the
        first (:meth:`todo`)."""
        todo, clash = [], []
        for s in self.shared()[0]:
            try:
                if not is_done(s):
                    todo.append(s)
            except UserError:
                todo.append(s)
                clash.append(s)
        return todo, clash

    def unfinished(self) -> list[RunSpec]:
        """The runs to execute whose folder holds a training that never finished (no final
        model: an earlier call was interrupted), of this spec's config."""
        from uavsim.config.loader import build_config
        from uavsim.schemes import get_scheme

        out = []
        for spec in self.todo():
            folder = RunFolder(spec.run_dir)
            if get_scheme(spec.scheme).learns and folder.has_files() and not folder.has_model():
                folder.check_config(build_config(spec.config), "resume")  # never another's
                out.append(spec)
        return out

    def restart_unfinished(self, echo: Callable[[str], None] = print) -> list[Path]:
        """Empty the folders of :meth:`unfinished` runs, so that each trains from step 0 in
        one go instead of resuming from its last checkpoint (a committed results folder
        needs runs trained in one go: bit for bit what an uninterrupted call makes)."""
        folders = [s.run_dir for s in self.unfinished()]
        for folder in folders:
            shutil.rmtree(folder)
        if folders:
            listed = ", ".join(str(f) for f in folders[:5]) + (" …" if len(folders) > 5 else "")
            echo(f"restarting {len(folders)} unfinished run(s) from step 0: {listed}")
        return folders

    def cost(self, specs: Sequence[RunSpec] | None = None) -> Cost:
        report = REPORT_S if self.reports else 0.0
        return Cost.of(self.todo() if specs is None else specs, self.part_of, report)

    def check_provenance(self, allow_dirty: bool) -> None:
        """Runs made from uncommitted code go into a committed results folder only with
        ``allow_dirty``: their manifests could not name the code that made them."""
        if allow_dirty or not committed_folder(self.results):
            return
        if git_commit().get("dirty"):
            raise UserError(
                f"{self.results} is a committed results folder and the working tree has "
                "uncommitted changes (git status): commit them first, so every run's "
                "manifest names the code that made it, or pass --allow-dirty"
            )

    def run(
        self,
        workers: int = 1,
        backend: Backend = "local",
        ray_address: str | None = None,
        echo: Callable[[str], None] = print,
    ) -> pd.DataFrame | None:
        """Run every spec; returns the evaluation table of the default runs (if any)."""
        for stem, (sweep, _) in self.sweeps.items():
            write_sweep_meta(self._csv(stem).with_suffix(".json"), stem, sweep, self._split(stem))
        specs = self.specs
        unique, copies = self.shared()
        finished: dict[Path, dict] = {}
        t0 = time.perf_counter()

        def record(spec: RunSpec, summary: dict) -> None:
            finished[spec.run_dir] = summary
            if (part := self.part_of(spec)) != DEFAULT:
                self._rewrite(part, finished)
            echo(
                f"[{len(finished)}/{len(specs)}] {spec.label}: mean satisfaction "
                f"{summary['mean_satisfaction']:.3f} ({time.perf_counter() - t0:.0f} s)"
            )

        def fill_copies(spec: RunSpec) -> list[RunSpec]:
            """Copy ``spec``'s finished run into those of its copies that lack it."""
            for copy in copies.get(spec.run_dir, []):
                if not is_done(copy):
                    copy_run(spec, copy)
            return copies.get(spec.run_dir, [])

        def done(spec: RunSpec, summary: dict) -> None:
            record(spec, summary)
            for copy in fill_copies(spec):
                record(copy, read_summary(copy))

        for spec in unique:  # copies of runs finished before this batch started
            if spec.run_dir in copies and is_done(spec):
                fill_copies(spec)

        def running(rows: list[Progress]) -> None:
            for r in rows:
                echo(
                    f"  running {r.spec.label}: {steps_text(r.env_steps)} of "
                    f"{steps_text(r.total_steps)} steps, mean satisfaction "
                    f"{r.mean_satisfaction:.3f} ({time.perf_counter() - t0:.0f} s)"
                )

        run_all(
            unique, workers, done, backend, ray_address,
            on_progress=running, progress_every=self.progress_every,
        )  # fmt: skip
        if resumed := resumed_runs(unique):
            echo(resumed_note(resumed))
        for stem in self.sweeps:
            csv = self._csv(stem)
            tables = ", ".join(str(csv.with_suffix(s)) for s in (".summary.csv", ".paired.csv"))
            echo(f"wrote {csv}, {tables} and {csv.with_suffix('.json')}")
        if not self.default:
            return None
        table = write_table(self.default, self.results)
        echo(f"wrote {self.results}/evaluation.csv, evaluation_paired.csv and evaluation.md")
        return table

    def _split(self, stem: str) -> str:
        specs = self.sweeps[stem][1]
        return specs[0].split if specs else "test"

    def _csv(self, stem: str) -> Path:
        """``NAME.csv``, or ``NAME.validation.csv`` for the validation episodes: the
        suffixes of the other tables follow (``.summary.csv``, ``.paired.csv``, ``.json``)."""
        return self.results / "sweeps" / f"{table_stem(stem, self._split(stem))}.csv"

    def _rewrite(self, stem: str, finished: dict[Path, dict]) -> None:
        """``NAME.csv`` (one row per finished run), ``NAME.summary.csv`` (per point and
        scheme: mean over seeds, 95 % interval over seeds and episodes) and
        ``NAME.paired.csv`` (per point: each scheme − heuristic-sat, heuristic and proposed
        where present, over the same evaluation episodes, with its interval) and, for a
        study of ``points``, ``NAME.points.csv`` (per scheme: each point − the first, in
        satisfaction, failures and violations, paired over seeds and episodes)."""
        specs = self.sweeps[stem][1]
        done = {i: finished[s.run_dir] for i, s in enumerate(specs) if s.run_dir in finished}
        frames = []
        for i in done:
            spec = specs[i]
            if spec.run_dir not in self._episodes:
                ep = run_episodes(spec.run_dir, spec.split).assign(x=dict(spec.tags)["x"])
                self._episodes[spec.run_dir] = ep
            frames.append(self._episodes[spec.run_dir])
        episodes = pd.concat(frames, ignore_index=True)
        summary = summarize(episodes, ["x", "scheme"])
        summary.insert(0, "sweep", stem)
        atomic_write_csv(summary, self._csv(stem).with_suffix(".summary.csv"))
        order = list(dict.fromkeys(s.scheme for s in specs))
        paired = [
            paired_table(common_episodes(g), order).assign(x=x)
            for x, g in episodes.groupby("x", sort=True)
        ]
        paired_all = pd.concat(paired, ignore_index=True)
        paired_all.insert(0, "sweep", stem)
        paired_all.insert(1, "x", paired_all.pop("x"))
        atomic_write_csv(paired_all, self._csv(stem).with_suffix(".paired.csv"))
        sweep = self.sweeps[stem][0]
        if sweep.points:  # a study: every point against its first
            points = points_table(episodes, sweep.resolved_points(self.preset)[0].x)
            points.insert(0, "sweep", stem)
            atomic_write_csv(points, self._csv(stem).with_suffix(".points.csv"))
        write_sweep_csv(self._csv(stem), sweep_table(stem, specs, done))
