"""The committed results are what today's code computes: re-evaluating a committed run
from its own folder writes its committed evaluation files byte for byte (the CSVs carry
10 significant digits, so a last-bit change shows only where it grows) when no network
is in the loop, and within the stated cross-CPU tolerance when its actions come from a
torch policy (uavsim.analysis.compare: byte for byte on the machine that made them,
within the tolerance on any other x86-64 CPU).

This is the promise behind every number in the README (a documented command regenerates
it), and the guard for work on the simulator that must not change a bit (throughput,
refactors). A change meant to alter results fails here until the results it changes are
regenerated. The runs cover a trained PPO policy (`proposed`), random flight with many
path-check violations (`random`) and the planning controller of `heuristic-sat`, whose
planner runs the simulator's own path check and ZF-with-satisfaction beams.
"""

from __future__ import annotations

import platform
from pathlib import Path

import numpy as np
import pytest

from uavsim.analysis.compare import (
    CROSS_CPU_TOLERANCE,
    EVAL_FILES,
    beyond_tolerance,
    eval_diffs,
)
from uavsim.result_files import read_result_csv
from uavsim.runner.controllers import scheme_controller, torch_in_the_loop
from uavsim.runner.evaluation import evaluate_controller, write_evaluation
from uavsim.runner.run_folder import read_manifest, read_run_config
from uavsim.schemes import get_scheme

RUNS = Path(__file__).resolve().parents[1] / "results" / "quick" / "runs"
FILES = ("metrics.csv", "trajectory.csv", "uds.csv")


NO_NETWORK = ["random-s0", "heuristic-sat-s0", "plan-search-s0"]
TORCH = ["proposed-s0", "shared-sat-s0", "ddpg-s0"]  # ddpg-s0: the largest drift measured


def _re_evaluate(folder: Path, out: Path):
    scheme = get_scheme(read_manifest(folder)["scheme"])
    cfg = read_run_config(folder)
    episodes = len((folder / "eval" / "metrics.csv").read_text().splitlines()) - 1
    res = evaluate_controller(cfg, scheme_controller(scheme, cfg, folder), episodes)
    write_evaluation(res, cfg, out, scheme.name)
    return scheme


@pytest.mark.parametrize("run", NO_NETWORK)
def test_a_committed_run_without_a_network_re_evaluates_byte_for_byte(
    run: str, tmp_path: Path
) -> None:
    folder = RUNS / run
    assert not torch_in_the_loop(_re_evaluate(folder, tmp_path))
    for name in EVAL_FILES:
        committed = (folder / "eval" / name).read_text().splitlines()
        now = (tmp_path / name).read_text().splitlines()
        pairs = zip(committed, now, strict=False)  # lengths compared below
        first = next((i for i, (a, b) in enumerate(pairs) if a != b), None)
        assert first is None and len(now) == len(committed), (
            f"{run}/eval/{name} differs from what the code computes now (line {first}, "
            f"numpy {np.__version__} on {platform.machine()}): if the change is meant to "
            "alter results, regenerate them (`uavsim reproduce --preset quick`); if not, "
            "it changed the simulator's numbers"
        )


@pytest.mark.parametrize("run", TORCH)
def test_a_committed_torch_run_re_evaluates_within_the_cross_cpu_tolerance(
    run: str, tmp_path: Path
) -> None:
    folder = RUNS / run
    assert torch_in_the_loop(_re_evaluate(folder, tmp_path))
    bad = beyond_tolerance(eval_diffs(folder / "eval", tmp_path), CROSS_CPU_TOLERANCE)
    assert not bad, (
        f"{run}: beyond the cross-CPU tolerance on {platform.processor() or platform.machine()}"
        f": {bad[:3]}; if the change is meant to alter results, regenerate them "
        "(`uavsim reproduce --preset quick`); if not, it changed the simulator's numbers"
    )


def test_the_tolerance_catches_a_change_a_torch_run_could_hide_in(tmp_path: Path) -> None:
    """The tolerance is not so loose that a real change passes: one more UD served in one
    slot, or a satisfaction off in its third decimal, is beyond it."""
    src = RUNS / "proposed-s0" / "eval"
    for name in EVAL_FILES:
        (tmp_path / name).write_bytes((src / name).read_bytes())
    assert not beyond_tolerance(eval_diffs(src, tmp_path), CROSS_CPU_TOLERANCE)
    metrics = read_result_csv(src / "metrics.csv", ["mean_satisfaction"])
    metrics.loc[3, "mean_satisfaction"] += 1e-3
    metrics.to_csv(tmp_path / "metrics.csv", index=False, float_format="%.10g")
    uds = read_result_csv(src / "uds.csv", ["serving"])
    uds.loc[100, "serving"] = (uds.loc[100, "serving"] + 1) % 3
    uds.to_csv(tmp_path / "uds.csv", index=False, float_format="%.10g")
    bad = {
        (d.file, d.column) for d in beyond_tolerance(eval_diffs(src, tmp_path), CROSS_CPU_TOLERANCE)
    }
    assert bad == {("metrics.csv", "mean_satisfaction"), ("uds.csv", "serving")}


def test_verify_reports_each_run_and_fails_on_a_changed_one(tmp_path: Path) -> None:
    """`uavsim verify`: a line per run, exit 1 when one does not reproduce, exit 2 with
    one line for a folder without an evaluation."""
    import shutil

    from typer.testing import CliRunner

    from uavsim.cli.main import app

    good = tmp_path / "random-s0"
    shutil.copytree(RUNS / "random-s0", good)
    res = CliRunner().invoke(app, ["verify", str(good), "--json", str(tmp_path / "v.json")])
    assert res.exit_code == 0 and f"{good}: byte-identical" in res.output, res.output
    metrics = good / "eval" / "metrics.csv"
    metrics.write_text(metrics.read_text().replace("random,0,0.", "random,0,1.", 1))
    res = CliRunner().invoke(app, ["verify", str(good)])
    assert res.exit_code == 1 and "DIFFERS beyond byte-identical" in res.output, res.output
    res = CliRunner().invoke(app, ["verify", str(tmp_path)])
    assert res.exit_code == 2 and "no complete evaluation" in res.output
    assert len(res.output.strip().splitlines()) == 1


RESULTS = RUNS.parents[1]
# the run folders that results are computed from (results/quick/studies is an archive of
# runs from before the regeneration, with a README on how each was made; smoke is scratch)
COMMITTED = ("quick/runs", "quick/sweeps", "benchmarks/sweeps")


def _committed(name: str) -> list[Path]:
    return sorted(p for part in COMMITTED for p in (RESULTS / part).rglob(name))


def test_every_committed_run_comes_from_a_clean_commit_in_one_go() -> None:
    """Same seed and config give the same numbers only for a run made by its command from
    a clean commit and trained without interruption: an SB3 run resumed from a checkpoint
    collects a fresh rollout where the uninterrupted run would have updated, and goes on
    only statistically alike. A resume is in the manifest (``resumes``); folders from
    before that show it in diagnostics.csv, whose rows come at one step spacing (one per
    update, or per DDPG log interval) except the last, which a resume breaks."""
    manifests = _committed("manifest.json")
    assert len(manifests) > 100
    for path in manifests:
        m = read_manifest(path.parent)
        assert m["git"]["dirty"] is False, f"{path}: made from a dirty tree; rerun it"
        assert not m.get("resumes"), f"{path}: resumed at {m['resumes']}; retrain it in one go"
    for path in _committed("diagnostics.csv"):
        steps = read_result_csv(path, ["env_steps"])["env_steps"].to_numpy()
        gaps = set(np.diff(steps[:-1]).tolist())
        assert len(gaps) <= 1, f"{path}: rows at spacings {sorted(gaps)}: resumed; retrain it"
