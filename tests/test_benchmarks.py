"""The benchmark scripts keep running: each one's ``main(argv)`` at a tiny size."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


def load_script(name: str):
    spec = importlib.util.spec_from_file_location(f"bench_{name}", BENCHMARKS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_training_fps_runs_on_the_real_and_the_zero_cost_env(tmp_path, capsys) -> None:
    out = load_script("training_fps").main(
        [
            "--steps",
            "64",
            "--preset",
            "smoke",
            "--old",
            "2,20,1",
            "--scan-n-envs",
            "2",
            "--json",
            str(tmp_path / "fps.json"),
        ]
    )
    assert (tmp_path / "fps.json").is_file()
    assert out["old"]["n_envs"] == 2 and out["old"]["n_steps"] == 20
    for case in ("old", "new", "ddpg"):
        for key in ("fps", "floor_fps", "fps_over_floor"):
            assert math.isfinite(out[case][key]) and out[case][key] > 0, (case, key)
    assert out["speedup"] == out["new"]["fps"] / out["old"]["fps"]
    assert len(out["scan"]) == 1 and out["scan"][0]["fps"] > 0
    assert "speedup new/old" in capsys.readouterr().out


def test_env_throughput_measures_every_batch_size(tmp_path) -> None:
    path = tmp_path / "env.json"
    load_script("env_throughput").main(
        [
            "--steps",
            "16",
            "--repeats",
            "1",
            "--warmup",
            "2",
            "--batch-sizes",
            "1",
            "4",
            "--json",
            str(path),
        ]
    )
    rows = json.loads(path.read_text())["rows"]
    assert [r["B"] for r in rows] == [1, 1, 4]  # the single env, then each batch size
    assert all(math.isfinite(r["steps_per_s"]) and r["steps_per_s"] > 0 for r in rows)
    assert rows[0]["ratio_vs_single"] == 1.0


def test_step_profile_times_every_phase_and_renders_markdown(tmp_path) -> None:
    script = load_script("step_profile")
    js, md = tmp_path / "p.json", tmp_path / "p.md"
    for label in ("before", "after"):
        script.main(
            [
                "--label",
                label,
                "--steps",
                "3",
                "--repeats",
                "1",
                "--batch-sizes",
                "1",
                "2",
                "--json",
                str(js),
                "--md",
                str(md),
            ]
        )
    runs = json.loads(js.read_text())
    assert list(runs) == ["before", "after"]
    ms = runs["after"]["rows"][0]["ms_per_call"]
    assert set(script.PHASES) <= set(ms) and ms["total"] > 0
    # the phases and the rest add up to the step
    assert sum(ms[p] for p in [*script.PHASES, "rest of step"]) == pytest.approx(ms["total"])
    text = md.read_text()
    assert "## B = 2" in text and "| beams |" in text and "before ms/call" in text


def test_readme_performance_tables_come_from_the_committed_benchmark_files() -> None:
    """The README's tables are exactly what plot_throughput prints from results/benchmarks."""
    readme = (BENCHMARKS.parent / "README.md").read_text()
    start = readme.index("<!-- performance tables: generated -->") + len(
        "<!-- performance tables: generated -->"
    )
    end = readme.index("<!-- end of generated tables -->")
    script = load_script("plot_throughput")
    env, train = script.load(BENCHMARKS.parent / "results" / "benchmarks")
    assert readme[start:end].strip() == script.markdown(env, train).strip()
