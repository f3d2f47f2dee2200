"""The study scripts of ``studies/`` keep running: each one's ``main(argv)`` at a tiny size."""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
from pathlib import Path

import pandas as pd
import pytest
from _helpers import scripts_and_their_tests

REPO = Path(__file__).resolve().parents[1]
STUDIES = REPO / "studies"
RUNS = REPO / "results" / "quick" / "runs"


def load_study(name: str):
    spec = importlib.util.spec_from_file_location(f"study_{name}", STUDIES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_eval_modes_scores_both_modes_on_both_splits(tmp_path: Path) -> None:
    args = ["--runs", str(RUNS), "--only", "proposed-s0", "--only", "ddpg-s0"]
    table = load_study("eval_modes").main([*args, "--episodes", "2", "--out", str(tmp_path)])
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert set(episodes["scheme"]) == {"proposed"}  # ddpg's actor has no Gaussian
    assert len(episodes) == 2 * 2 * 2  # splits × modes × episodes
    assert set(table["split"]) == {"validation", "test"}
    assert set(table["chosen_on_validation"]) <= {"mean", "sample"}
    valid = episodes[(episodes["split"] == "validation")].pivot(
        index="episode", columns="mode", values="mean_satisfaction"
    )
    assert (valid["mean"] != valid["sample"]).all()


def test_eval_modes_reads_a_runs_committed_episodes_in_the_mode_it_was_evaluated_with(
    tmp_path: Path,
) -> None:
    """A run evaluated by sampling (its training.eval_policy) has committed sampled test
    episodes: those are read, and its mean-action test episodes are evaluated here."""
    run = tmp_path / "runs" / "proposed-s0"
    shutil.copytree(RUNS / "proposed-s0", run)
    cfg = (run / "config.yaml").read_text()
    (run / "config.yaml").write_text(
        cfg.replace("\ntraining:\n", "\ntraining:\n  eval_policy: sample\n", 1)
    )
    metrics = pd.read_csv(run / "eval" / "metrics.csv").head(2).assign(mean_satisfaction=0.123)
    metrics.to_csv(run / "eval" / "metrics.csv", index=False)  # marked: only a read gives 0.123
    args = ["--runs", str(tmp_path / "runs"), "--episodes", "2", "--out", str(tmp_path / "o")]
    load_study("eval_modes").main(args)
    test = pd.read_csv(tmp_path / "o" / "episodes.csv").query("split == 'test'")
    by_mode = test.groupby("mode")["mean_satisfaction"]
    assert (by_mode.get_group("sample") == 0.123).all()
    assert (by_mode.get_group("mean") != 0.123).all()


def test_eval_modes_chooses_sampling_only_over_enough_seeds(tmp_path: Path) -> None:
    """A clear gain of sampling is adopted over 3 seeds, never over 1 (the committed
    summary is what its episodes give under this rule)."""
    study = load_study("eval_modes")
    rows = []
    for seed in range(3):
        for episode in range(4):
            for mode, value in (("mean", 0.5), ("sample", 0.6)):
                noise = 0.01 * ((seed * 7 + episode * 3) % 5)
                rows.append({"scheme": "a", "seed": seed, "split": "validation", "mode": mode,
                             "episode": episode, "mean_satisfaction": value + noise,
                             "uav_failures": 0})  # fmt: skip
    three = pd.DataFrame(rows)
    assert study.summary(three)["chosen_on_validation"].tolist() == ["sample"]
    one = three[three["seed"] == 0]
    assert study.summary(one)["chosen_on_validation"].tolist() == ["mean"]
    committed = RUNS.parent / "studies" / "eval-modes"
    (tmp_path / "episodes.csv").write_bytes((committed / "episodes.csv").read_bytes())
    table = study.main(["--out", str(tmp_path), "--summary-only"])
    kept = pd.read_csv(committed / "summary.csv")
    assert table["chosen_on_validation"].tolist() == kept["chosen_on_validation"].tolist()


def test_unseen_layouts_evaluates_a_trained_run_on_each_layout_beside_the_planners(
    tmp_path: Path,
) -> None:
    """A committed trained run stands in for the study's (SCHEME/xX-sS below --runs). On
    the default layout the planners play the committed test episodes: heuristic-sat's
    first two are its committed run's, number for number."""
    runs = tmp_path / "runs" / "proposed" / "x0-s0"
    shutil.copytree(RUNS / "proposed-s0", runs)
    out = tmp_path / "out"
    args = ["--runs", str(tmp_path / "runs"), "--layouts", "2018", "1", "--episodes", "2"]
    table = load_study("unseen_layouts").main([*args, "--out", str(out)])
    episodes = pd.read_csv(out / "episodes.csv")
    assert set(episodes["layout"]) == {2018, 1}
    assert set(episodes["scheme"]) == {"proposed", "heuristic", "heuristic-sat"}
    assert set(table["reference"]) == {"heuristic", "heuristic-sat"}  # plan-search: 20 eps
    assert set(table["verdict"]) == {"too few seeds"}  # one trained seed
    mine = episodes[(episodes["scheme"] == "heuristic-sat") & (episodes["layout"] == 2018)]
    committed = pd.read_csv(RUNS / "heuristic-sat-s0" / "eval" / "metrics.csv").head(2)
    assert mine["mean_satisfaction"].tolist() == committed["mean_satisfaction"].tolist()
    other = episodes[(episodes["scheme"] == "heuristic-sat") & (episodes["layout"] == 1)]
    assert other["mean_satisfaction"].tolist() != committed["mean_satisfaction"].tolist()


def test_plan_search_budget_compares_both_budgets_with_their_base(tmp_path: Path) -> None:
    results = RUNS.parent
    table = load_study("plan_search_budget").main(
        ["--results", str(results), "--episodes", "2", "--seeds", "1", "--out", str(tmp_path)]
    )
    assert len(table) == 3 and table["n_seeds"].tolist() == [1, 1, 1]
    base = table[table["budget"].str.startswith("heuristic-sat")].iloc[0]
    assert base["minus_heuristic_sat"] == 0.0
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    assert set(episodes["episode"]) == {0, 1} and episodes["mean_satisfaction"].between(0, 1).all()


@pytest.mark.parametrize(
    "study",
    [
        "rollout-shape",
        "ppo-epochs",
        "ppo-epochs-plateau",
        "ppo-epochs-4m",
        "ppo-epochs-8m",
        "ppo-epochs-16m",
        "ppo-gamma",
        "energy-shaping",
        "cruise-actions",
        "shared-sat-cruise",
        "shared-sat-cruise-1m",
        "residual-epochs",
        "shared-sat-epochs",
        "baselines-epochs",
    ],
)
def test_learning_curves_rebuild_the_committed_study_files(tmp_path, study) -> None:
    """From the committed run folders, the same curves, summary and (studies of several
    points) paired table, byte for byte; each paired interval holds its difference."""
    import pandas as pd

    results = REPO / "results" / "benchmarks"
    stem = study.replace("-", "_")
    script = load_study("learning_curves")
    script.main(["--study", study, "--out", str(tmp_path)])
    pairs = len(script.read_study(study).labels) > 1
    for part in ("curves", "summary", "paired")[: 3 if pairs else 2]:
        name = f"{stem}_{part}.csv"
        assert (tmp_path / name).read_bytes() == (results / name).read_bytes(), name
    assert (tmp_path / f"{stem}.png").stat().st_size > 10_000
    assert (tmp_path / f"{stem}_paired.csv").is_file() == pairs
    if pairs:
        paired = pd.read_csv(tmp_path / f"{stem}_paired.csv")
        assert len(paired) and (paired.ci_low <= paired.difference).all()
        assert (paired.difference <= paired.ci_high).all() and (paired.seeds == 3).all()


def test_learning_curves_without_the_study_says_which_sweep_to_run(tmp_path, capsys) -> None:
    with pytest.raises(SystemExit) as exc:
        load_study("learning_curves").main(["--study", "ppo-epochs", "--results", str(tmp_path)])
    assert exc.value.code == 2 and not any(tmp_path.iterdir())
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert "uavsim sweep experiments/studies/ppo-epochs.yaml" in err


def test_energy_gap_splits_the_lead_into_positioning_and_energy(tmp_path, capsys) -> None:
    """With a battery that runs out mid-episode (hovering `fixed` UAVs fail; the
    heuristic, which plans its energy, does not), the 'own' evaluation is `uavsim
    evaluate`'s, the unlimited one never fails, and total = positioning + energy."""
    import pandas as pd
    from typer.testing import CliRunner

    from uavsim.cli.main import app
    from uavsim.physics.energy import propulsion_power

    sets = ["--set", "scene.duration=30", "--set", "energy.battery_j=3000"]
    for scheme in ("heuristic", "fixed"):
        res = CliRunner().invoke(app, [
            "evaluate", scheme, "--preset", "smoke", "--episodes", "2",
            "--out", str(tmp_path / scheme), *sets,
        ])  # fmt: skip
        assert res.exit_code == 0, res.output
    out = load_study("energy_gap").main([
        "--episodes", "2", "--out", str(tmp_path / "gap"),
        "--scheme", f"heuristic={tmp_path / 'heuristic'}",
        "--scheme", f"fixed={tmp_path / 'fixed'},{tmp_path / 'fixed'}",
    ])  # fmt: skip
    tab = out[""].set_index(["scheme", "battery"])
    for scheme in ("heuristic", "fixed"):
        own = pd.read_csv(tmp_path / scheme / "eval" / "metrics.csv")
        assert tab.loc[(scheme, "own"), "mean_satisfaction"] == pytest.approx(
            own.mean_satisfaction.mean(), abs=1e-9
        )
        assert tab.loc[(scheme, "unlimited"), "uav_failures"] == 0
    assert tab.loc[("fixed", "own"), "uav_failures"] == 3  # 3 kJ last fewer than 30 slots
    hover_w = float(propulsion_power(0.0))  # fixed UAVs hover while they serve
    for battery in ("own", "unlimited"):
        assert tab.loc[("fixed", battery), "mean_speed_mps"] == 0
        assert tab.loc[("fixed", battery), "mean_power_w"] == pytest.approx(hover_w, rel=1e-9)
    assert 0 < tab.loc[("heuristic", "own"), "mean_power_w"] < hover_w  # it cruises
    slots = out["_slots"]
    unlimited = slots[slots.battery == "unlimited"]
    assert len(unlimited) == 2 * 30 and (unlimited.live_uavs == 3).all()
    assert slots[slots.battery == "own"].live_uavs.min() < 3
    (row,) = out["_split"].itertuples()
    own_gap = tab.loc[("heuristic", "own")] - tab.loc[("fixed", "own")]
    assert row.total == pytest.approx(own_gap.mean_satisfaction, abs=1e-12)
    assert row.total == pytest.approx(row.positioning + row.energy, abs=1e-12)
    assert row.seeds == 1 and row.episodes == 2
    for name in ("total", "positioning", "energy"):
        assert getattr(row, f"{name}_low") <= getattr(row, name) <= getattr(row, f"{name}_high")
    assert (tmp_path / "gap" / "energy_gap.png").stat().st_size > 10_000
    assert "heuristic − fixed: total" in capsys.readouterr().out
    # --only re-evaluates one scheme (and the reference) and keeps every other row
    gap = tmp_path / "gap"
    before = {p.name: p.read_bytes() for p in gap.glob("*.csv")}
    runs = [f"heuristic={tmp_path / 'heuristic'}", f"fixed={tmp_path / 'fixed'}"]
    only = ["--episodes", "2", "--out", str(gap), "--only", "again"]
    load_study("energy_gap").main([
        *only, *(a for r in runs for a in ("--scheme", r)),
        "--scheme", f"again={tmp_path / 'fixed'}",
    ])  # fmt: skip
    for name, text in before.items():  # the old rows unchanged, the new scheme appended
        lines = (gap / name).read_bytes().splitlines(keepends=True)
        assert b"".join(lines[: len(text.splitlines())]) == text, name
    split = pd.read_csv(gap / "energy_gap_split.csv").set_index("scheme")
    assert split.loc["again"].total == pytest.approx(split.loc["fixed"].total, abs=1e-12)
    load_study("energy_gap").main([
        *only, "--scheme", runs[0], "--scheme", f"again={tmp_path / 'fixed'}",
    ])  # fmt: skip
    split = pd.read_csv(gap / "energy_gap_split.csv")  # `fixed`, no longer a label, is gone
    assert list(split.scheme) == ["again"]
    assert "fixed" not in set(pd.read_csv(gap / "energy_gap.csv").scheme)
    with pytest.raises(SystemExit) as exc:
        load_study("energy_gap").main([*only[:-1], "nope", "--scheme", runs[0]])
    assert exc.value.code == 2 and "--only 'nope' is not a scheme label" in capsys.readouterr().err
    (tmp_path / "gap" / "energy_gap.png").unlink()
    load_study("energy_gap").main(["--plot-only", "--out", str(tmp_path / "gap")])
    assert (tmp_path / "gap" / "energy_gap.png").stat().st_size > 10_000  # from the CSV
    with pytest.raises(SystemExit) as exc:
        load_study("energy_gap").main(["--scheme", f"fixed={tmp_path / 'fixed'}"])
    assert exc.value.code == 2 and "--reference 'heuristic'" in capsys.readouterr().err
    # a learned run without its model (sweep runs commit none) stops before evaluating
    untrained = tmp_path / "untrained"
    shutil.copytree(tmp_path / "fixed", untrained)
    manifest = json.loads((untrained / "manifest.json").read_text())
    (untrained / "manifest.json").write_text(json.dumps(manifest | {"scheme": "proposed"}))
    argv = ["--out", str(tmp_path / "none"), "--scheme", f"heuristic={tmp_path / 'heuristic'}"]
    with pytest.raises(SystemExit) as exc:
        load_study("energy_gap").main([*argv, "--scheme", f"proposed={untrained}"])
    captured = capsys.readouterr()
    assert exc.value.code == 2 and "has no model.zip" in captured.err
    assert "uavsim sweep experiments/studies/" in captured.err
    assert "[1/" not in captured.out and not (tmp_path / "none").exists()


def test_the_committed_energy_gap_matches_the_runs_and_the_docs() -> None:
    """energy_gap.csv's own-battery means are the committed evaluations of the same run
    folders, and its split adds up."""
    import numpy as np
    import pandas as pd

    repo = REPO
    results = repo / "results" / "benchmarks"
    script = load_study("energy_gap")
    tab = pd.read_csv(results / "energy_gap.csv").set_index(["scheme", "battery"])
    for label, runs in script.resolve_schemes(script.DEFAULT_SCHEMES).items():
        evals = [pd.read_csv(r / "eval" / "metrics.csv") for r in runs]
        mean = np.mean([e.mean_satisfaction.mean() for e in evals])
        assert tab.loc[(label, "own"), "mean_satisfaction"] == pytest.approx(mean, abs=1e-9)
        assert tab.loc[(label, "unlimited"), "uav_failures"] == 0
    # the energy budget: 20 kJ over 200 slots allow a mean draw of 100 W; above it a UAV
    # runs dry by slot battery / power, so the first failure comes no later
    own = tab.xs("own", level="battery")
    budget_w = 20_000 / 200
    assert (own[own.uav_failures == 0].mean_power_w <= budget_w).all()
    failing = own[own.uav_failures == 3]
    assert len(failing) == 6 and (failing.mean_power_w > budget_w).all()
    assert (failing.first_failure_slot <= 20_000 / failing.mean_power_w + 1).all()
    split = pd.read_csv(results / "energy_gap_split.csv").set_index("scheme")
    parts = split.positioning + split.energy  # the gap splits into its two parts
    assert np.allclose(parts, split.total, atol=1e-9)


def test_energy_gap_names_its_runs_by_the_files_that_made_them(tmp_path) -> None:
    """A label's runs: a scheme of reproduce's plan, a point of a study (each seed), or
    run folders; a point or scheme its file does not have is a one-line error."""
    from uavsim.errors import UserError

    script = load_study("energy_gap")
    runs = script.resolve_schemes(
        {"h": "reproduce:heuristic", "p": "ppo-epochs-8m@3", "d": f"{tmp_path}/a,{tmp_path}/b"}
    )
    assert runs["h"] == [RUNS / "heuristic-s0"]
    study = REPO / "results" / "benchmarks" / "sweeps" / "ppo-epochs-8m" / "proposed"
    assert runs["p"] == [study / f"x3-s{s}" for s in range(3)]
    assert runs["d"] == [tmp_path / "a", tmp_path / "b"]
    for source, why in [
        ("reproduce:nope", "has no scheme 'nope'"),
        ("ppo-epochs-8m@4", "has no runs at x = 4"),
        ("ppo-epochs-8m@3:ddpg", "has no runs at x = 3 of ddpg"),
        ("baselines-epochs@3", "add :SCHEME"),
        ("nope@3", "no study 'nope'"),
    ]:
        with pytest.raises(UserError, match=re.escape(why)):
            script.resolve_schemes({"x": source})
    assert len(script.resolve_schemes({"x": "baselines-epochs@3:pure-ppo"})["x"]) == 3


def test_every_study_script_runs_in_this_file() -> None:
    """Each script in studies/ is a Python module whose main(argv) a test here calls."""
    scripts, called = scripts_and_their_tests(STUDIES, Path(__file__), "load_study")
    assert all((STUDIES / f"{s}.py").is_file() for s in scripts), scripts
    assert scripts <= called, f"study scripts whose main() no test calls: {scripts - called}"


@pytest.mark.parametrize(
    ("script", "option"),
    [("eval_modes", "--runs"), ("plan_search_budget", "--results"), ("unseen_layouts", "--runs")],
)
@pytest.mark.parametrize("folder", ["empty", "missing"])
def test_a_study_script_given_an_empty_folder_says_so_in_one_line_and_exits_2(
    tmp_path: Path, script: str, option: str, folder: str
) -> None:
    import subprocess
    import sys

    out, given = tmp_path / "out", tmp_path / folder
    if folder == "empty":
        given.mkdir()
    proc = subprocess.run(
        [sys.executable, str(STUDIES / f"{script}.py"), option, str(given), "--out", str(out)],
        capture_output=True, text=True, check=False, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith("error: ") and len(proc.stderr.strip().splitlines()) == 1
    assert "Traceback" not in proc.stderr and not out.exists()
