"""The benchmark scripts keep running: each one's ``main(argv)`` at a tiny size."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest
from _helpers import scripts_and_their_tests

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"
RESULTS = BENCHMARKS.parent / "results" / "benchmarks"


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
            "--scan-epochs",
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
    (row,) = out["epochs"]
    assert row["n_epochs"] == 2 and row["speedup"] == row["fps"] / out["old"]["fps"]
    printed = capsys.readouterr().out
    assert "speedup new/old" in printed
    assert "× 1 epoch: " in printed and "1 epochs" not in printed  # the old shape's one epoch


def test_the_zero_cost_env_feeds_the_learner_data_with_gradients() -> None:
    """All-zero observations and rewards give all-zero gradients (and torch's slow sqrt of
    zeros in Adam): the floor env must give every parameter a nonzero second moment."""
    from uavsim.config import load_config
    from uavsim.envs.vec_env import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer
    from uavsim.schemes import get_scheme

    script = load_script("training_fps")
    cfg = get_scheme("proposed").configure(load_config(preset="smoke"))
    venv = script.ZeroCostVecEnv(UAVNetworkVecEnv(cfg, n_envs=2, seed=0))
    model = build_model("ppo", cfg, reward_normalizer(venv, cfg, "ppo"), None)
    model.learn(2 * cfg.training.ppo.n_steps)
    opt = model.policy.optimizer
    moments = [opt.state[p]["exp_avg_sq"] for g in opt.param_groups for p in g["params"]]
    assert moments and all(bool((m > 0).any()) for m in moments)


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
    # every phase was timed, and the phases take most of the step, not more than all of it
    assert all(ms[p] > 0 for p in script.PHASES), ms
    assert 0 <= ms["rest of step"] < ms["total"]
    assert sum(ms[p] for p in [*script.PHASES, "rest of step"]) == pytest.approx(ms["total"])
    text = md.read_text()
    assert "## B = 2" in text and "| beams |" in text and "before ms/call" in text
    argv = ["--label", "after", "--steps", "3", "--repeats", "1", "--batch-sizes", "2"]
    script.main([*argv, "--json", str(js), "--md", str(md), "--keep-best"])
    again = json.loads(js.read_text())["after"]
    assert again["passes"] == 2 and [r["B"] for r in again["rows"]] == [1, 2]
    assert "after**: commit" in md.read_text() and "best of 2 passes" in md.read_text()


def test_step_profile_keeps_the_faster_row_of_each_batch_size_only_when_asked() -> None:
    merge = load_script("step_profile").merge_label

    def run(commit: str, **totals: float) -> dict:
        rows = [{"B": int(b[1:]), "ms_per_call": {"total": t}} for b, t in totals.items()]
        return {"commit": commit, "machine": "m", "rows": rows}

    def totals(r: dict) -> dict:
        return {row["B"]: row["ms_per_call"]["total"] for row in r["rows"]}

    old = run("abc", b1=1.0, b8=2.5)
    assert totals(merge(old, run("abc", b1=1.2, b8=2.0), True)) == {1: 1.0, 8: 2.0}
    assert merge(merge(old, run("abc", b1=2.0), True), run("abc", b1=2.0), True)["passes"] == 3
    assert totals(merge(old, run("abc", b1=1.2), False)) == {1: 1.2}  # replaced
    assert totals(merge(old, run("def", b1=1.2), True)) == {1: 1.2}  # other code: replaced


def test_performance_doc_tables_come_from_the_committed_benchmark_files() -> None:
    """docs/performance.md's tables are exactly what plot_throughput prints from
    results/benchmarks."""
    readme = (BENCHMARKS.parent / "docs" / "performance.md").read_text()
    start = readme.index("<!-- performance tables: generated -->") + len(
        "<!-- performance tables: generated -->"
    )
    end = readme.index("<!-- end of generated tables -->")
    script = load_script("plot_throughput")
    env, train = script.load(BENCHMARKS.parent / "results" / "benchmarks")
    assert readme[start:end].strip() == script.markdown(env, train).strip()


def test_run_rates_prices_a_committed_run_by_its_rate_class(tmp_path) -> None:
    runs = BENCHMARKS.parent / "results" / "quick" / "runs"
    out = load_script("run_rates").main(
        [str(runs / "proposed-s0"), str(runs / "ddpg-s0"), "--json", str(tmp_path / "r.json")]
    )
    classes = out["classes"]
    assert set(classes) == {"ppo", "ddpg utd 0.25"}
    assert all(c["runs"] == 1 and c["median_ratio"] > 0 for c in classes.values())
    assert json.loads((tmp_path / "r.json").read_text()) == out


def test_the_dry_run_cost_model_matches_the_committed_runs_rates() -> None:
    """The rates `--dry-run` assumes are within 20 % of the committed runs' median rates
    (results/benchmarks/run_rates.json, regenerated by benchmarks/run_rates.py)."""
    path = BENCHMARKS.parent / "results" / "benchmarks" / "run_rates.json"
    classes = json.loads(path.read_text())["classes"]
    assert {"ppo", "residual-sat", "ddpg utd 0.05"} <= set(classes)
    for key, c in classes.items():
        assert 0.8 <= c["median_ratio"] <= 1.25, (key, c)


def test_run_overhead_measures_a_tiny_real_sweep_beside_its_estimate(tmp_path) -> None:
    """The script runs (at a tiny size, so it never rots): a one-point sweep of `fixed`
    and a tiny `proposed` run, measured in a child process, beside its --dry-run
    estimate. Its times are not asserted here (a test's time depends on what else the
    machine runs); the committed measurement is, below."""
    path = tmp_path / "tiny.json"
    out = load_script("run_overhead").main(["--case", "tiny", "--json", str(path)])
    assert json.loads(path.read_text()) == out
    row = out["cases"]["tiny"]
    assert row["command"].startswith("uavsim sweep TMP/tiny.yaml --preset smoke --workers 1")
    assert row["cpu_s"] > 0 and row["wall_s"] > 0 and row["estimate_cpu_s"] > 0, row


def test_the_cost_model_is_within_2x_of_the_committed_command_times(tmp_path) -> None:
    """Today's estimate of every case of results/benchmarks/run_overhead.json (smoke
    sweeps and reproduction, single runs; regenerated by benchmarks/run_overhead.py) is
    within 2× of the CPU time it took, its wall-time estimate of the wall time, and the
    CPU-minutes that the smoke sweep and reproduction print of the time the user waits."""
    script = load_script("run_overhead")
    committed = json.loads((RESULTS / "run_overhead.json").read_text())["cases"]
    assert set(committed) == set(script.CASES)
    (tmp_path / "tiny.yaml").write_text(script.TINY_SWEEP)
    estimates = {name: script.CASES[name].estimate(tmp_path) for name in committed}
    for name, row in committed.items():
        cpu, wall = estimates[name]
        assert 0.5 <= cpu / row["cpu_s"] <= 2.0, (name, cpu, row)
        assert 0.5 <= wall / row["wall_s"] <= 2.0, (name, wall, row)
    for name in ("sweep-power", "reproduce"):  # the CPU-minutes their first line prints
        assert 0.5 <= estimates[name][0] / committed[name]["wall_s"] <= 2.0, name


def test_zf_solvers_agree_and_time_every_variant(tmp_path) -> None:
    """Every way of solving the zero-forcing systems gives zf_precoder's G⁻¹H (the
    vectorised elimination, torch's Cholesky and the numba kernels included), and each
    one is timed."""
    path = tmp_path / "zf.json"
    out = load_script("zf_solvers").main(
        ["--batch", "2", "--calls", "2", "--repeats", "1", "--json", str(path)]
    )
    assert json.loads(path.read_text()) == json.loads(json.dumps(out))
    rows = {r["variant"]: r for r in out["variants"]}
    assert len(rows) == 8 and all(r["ms_per_call"] > 0 for r in rows.values())
    devs = [r["max_rel_dev"] for r in rows.values() if r["max_rel_dev"] is not None]
    assert len(devs) == 7 and devs[0] == 0.0 and max(devs) < 1e-9
    assert sum(out["active_sizes"].values()) == out["matrices"] == 2 * 3
    assert out["step_ms_for_target"] == pytest.approx(2 * out["step_ms"]["B=1"] / 20)
    beams = out["beams"]  # the whole beams phase compiled: the same beams, and timed
    assert beams["max_rel_dev"] < 1e-9 and beams["numpy_ms"] > 0 and beams["numba_ms"] > 0
    compiled = out["step_ms_compiled_beams"]
    assert set(compiled) == {"B=1", "B=2"} and all(ms > 0 for ms in compiled.values())
    assert out["ratio_compiled_beams"] == pytest.approx(2 * out["step_ms"]["B=1"] / compiled["B=2"])


def test_compiled_beams_are_the_simulators_zero_forcing_water_filling() -> None:
    """The numba kernel behind the compiled-beams measurement computes zf_water_filling:
    the same beams on random rows and masks (dead UAVs, empty and full UAVs included), so
    the step time it gives is the step of the same simulator."""
    pytest.importorskip("numba")
    from uavsim.physics.beamforming import zf_water_filling

    zf = load_script("zf_solvers")
    beams = zf.compiled_beams(zf.numba_zf_water_filling(), 1e-9, 1e-10)
    rng = np.random.default_rng(3)
    H = rng.standard_normal((5, 3, 8, 8)) + 1j * rng.standard_normal((5, 3, 8, 8))
    valid = rng.random((5, 3, 8)) < 0.5  # at most N_r = 8 UDs per UAV, as in the simulator
    valid[0, 0], valid[0, 1] = False, True  # an empty UAV, a full one
    p_max = np.where(rng.random((5, 3)) < 0.2, 0.0, 1.0)
    ref = zf_water_filling(H, p_max, 1e-9, valid)
    W = beams(H, valid, p_max)
    assert np.abs(W - ref).max() <= 1e-10 * np.abs(ref).max()
    assert np.abs(ref).max() > 0 and not W[p_max == 0].any()


def test_the_dry_run_prices_ppo_epochs_as_measured() -> None:
    """epoch_factor reproduces, within 5 %, the time per step of each epoch count that
    training_fps.json measured, and within 10 % the training wall-time ratio of 3 to 10
    epochs in the committed ppo-epochs study; for shared-sat and residual-sat, the ratio
    of their epoch studies (which their shares are computed from)."""
    import pandas as pd

    from uavsim.runner.cost import PPO_RATE_EPOCHS, epoch_factor

    results = BENCHMARKS.parent / "results" / "benchmarks"
    train = json.loads((results / "training_fps.json").read_text())
    ref = train["new"]
    assert ref["n_epochs"] == PPO_RATE_EPOCHS and epoch_factor(PPO_RATE_EPOCHS) == 1.0
    assert train["epochs"]
    for r in train["epochs"]:
        measured = ref["fps"] / r["fps"]
        assert epoch_factor(r["n_epochs"]) == pytest.approx(measured, rel=0.05), r
    wall = pd.read_csv(results / "ppo_epochs_summary.csv").set_index("n_epochs")["wall_time_s"]
    assert epoch_factor(3) == pytest.approx(wall[3] / wall[10], rel=0.10)
    for study, cls in (("shared_sat_epochs", "shared-sat"), ("residual_epochs", "residual-sat")):
        wall = pd.read_csv(results / f"{study}_summary.csv").set_index("n_epochs")["wall_time_s"]
        assert epoch_factor(3, cls) == pytest.approx(wall[3] / wall[10], rel=0.02), study


def test_peak_rss_measures_a_training_run_in_a_child_process(tmp_path) -> None:
    """The peak RSS comes from the CLI's own process (a smoke run imports torch, so it is
    well above 100 MB), not from this test process, and is written with its budget."""
    path = tmp_path / "rss.json"
    out = load_script("peak_rss").main(["--steps", "64", "--preset", "smoke", "--json", str(path)])
    assert json.loads(path.read_text()) == out
    assert 100 < out["peak_rss_mb"] < out["budget_mb"] == 1024
    assert out["command"].startswith("uavsim train --scheme proposed --steps 64")


def test_performance_doc_quotes_the_committed_peak_rss() -> None:
    readme = (BENCHMARKS.parent / "docs" / "performance.md").read_text()
    rss = json.loads((BENCHMARKS.parent / "results/benchmarks/peak_rss.json").read_text())
    assert f"peaks at {rss['peak_rss_mb']:.0f} MB resident" in readme
    assert rss["peak_rss_mb"] < rss["budget_mb"]


def test_plot_throughput_draws_the_figure_from_the_committed_files(tmp_path, capsys) -> None:
    out = tmp_path / "throughput.png"
    text = load_script("plot_throughput").main(["--out", str(out), "--markdown"])
    assert out.stat().st_size > 10_000 and text.strip() in capsys.readouterr().out


def test_every_benchmark_script_runs_in_this_file() -> None:
    """Each script in benchmarks/ is a Python module whose main(argv) a test here calls,
    so none can rot unnoticed (a shell script cannot be called that way)."""
    scripts, called = scripts_and_their_tests(BENCHMARKS, Path(__file__), "load_script")
    assert all((BENCHMARKS / f"{s}.py").is_file() for s in scripts), scripts
    assert scripts <= called, f"benchmark scripts whose main() no test calls: {scripts - called}"


@pytest.mark.parametrize(
    ("argv", "reason"),
    [(["--steps", "0"], "--steps must be at least 1"), (["--preset", "nope"], "unknown preset")],
)
def test_peak_rss_rejects_bad_input_in_one_line(tmp_path, capsys, argv, reason) -> None:
    path = tmp_path / "rss.json"
    with pytest.raises(SystemExit) as exc:
        load_script("peak_rss").main([*argv, "--json", str(path)])
    assert exc.value.code == 2 and not path.exists()
    err = capsys.readouterr().err.strip().splitlines()
    assert ": error: " in err[-1] and reason in err[-1]


def test_the_dry_run_prices_the_imitation_warm_start_as_its_committed_runs_took() -> None:
    """The clone's rounds (warmstart.csv's wall time at its last round) of the committed
    imitation-warmstart study (the flat MLP) against the cost model, within 15 %."""
    from uavsim.config.loader import config_to_dict
    from uavsim.result_files import RunFolder, read_result_csv
    from uavsim.runner.cost import imitation_seconds

    run = BENCHMARKS.parent / "results/quick/sweeps/imitation-warmstart/imitation-sat/x0-s0"
    took = read_result_csv(run / "warmstart.csv", ["wall_time_s"], "")["wall_time_s"].iloc[-1]
    config = config_to_dict(RunFolder(run).read_config())
    assert abs(imitation_seconds("imitation-sat", config) / took - 1) < 0.15
