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
