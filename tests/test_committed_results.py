"""The committed results are what today's code computes: re-evaluating a committed run
from its own folder writes its committed evaluation files byte for byte (the CSVs carry
10 significant digits, so a last-bit change shows only where it grows).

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

from uavsim.result_files import read_result_csv
from uavsim.runner.evaluation import evaluate_controller, write_evaluation
from uavsim.runner.run_folder import read_manifest, read_run_config
from uavsim.runner.training import scheme_controller
from uavsim.schemes import get_scheme

RUNS = Path(__file__).resolve().parents[1] / "results" / "quick" / "runs"
FILES = ("metrics.csv", "trajectory.csv", "uds.csv")


@pytest.mark.parametrize("run", ["proposed-s0", "random-s0", "heuristic-sat-s0"])
def test_a_committed_run_re_evaluates_to_its_committed_files(run: str, tmp_path: Path) -> None:
    folder = RUNS / run
    scheme = get_scheme(read_manifest(folder)["scheme"])
    cfg = read_run_config(folder)
    episodes = len((folder / "eval" / "metrics.csv").read_text().splitlines()) - 1
    res = evaluate_controller(cfg, scheme_controller(scheme, cfg, folder), episodes)
    write_evaluation(res, cfg, tmp_path, scheme.name)
    for name in FILES:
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
