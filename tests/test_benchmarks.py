"""The benchmark scripts keep running: each one's ``main(argv)`` at a tiny size."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


def load_script(name: str):
    spec = importlib.util.spec_from_file_location(f"bench_{name}", BENCHMARKS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_training_fps_runs_on_the_real_and_the_zero_cost_env(tmp_path, capsys) -> None:
    out = load_script("training_fps").main(
        ["--steps", "64", "--preset", "smoke", "--json", str(tmp_path / "fps.json")]
    )
    assert out["steps"] == 64 and (tmp_path / "fps.json").is_file()
    for key in ("proposed_fps", "zero_cost_fps", "ratio"):
        assert math.isfinite(out[key]) and out[key] > 0, key
    assert "zero-cost env" in capsys.readouterr().out
