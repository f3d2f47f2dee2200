"""Misspelt names get a suggestion, each error blames what the user typed, and a scheme
name finds the run folder that ``train`` wrote by default."""

from __future__ import annotations

from pathlib import Path

import pytest
from _helpers import TINY_SWEEP, TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app

runner = CliRunner()
TINY = ["--preset", "smoke", *set_args(TINY_TRAINING)]


def one_line_error(args: list[str]) -> str:
    res = runner.invoke(app, args)
    text = res.output.strip()
    assert res.exit_code == 2 and len(text.splitlines()) == 1 and "Traceback" not in text, text
    return text


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["train", "--scheme", "propsed"], "unknown scheme 'propsed' (did you mean 'proposed'?)"),
        (["evaluate", "heuristc"], "unknown scheme 'heuristc' (did you mean 'heuristic'?)"),
        (["sweep", "uav-cont", "--dry-run"], "(did you mean 'uav-count'?)"),
        (["train", "--scheme", "proposed", "--preset", "smok"], "(did you mean 'smoke'?)"),
        (["train", "--scheme", "proposed", "--steps", "-5"], "--steps must be at least 1 (got -5)"),
        (["plot", "fig12"], "unknown figure 'fig12' (did you mean 'fig11'?)"),
        (["plot", "fig4", "--results", "/none"], "unknown figure 'fig4' (did you mean 'fig4"),
        (
            ["reproduce", "--part", "defualt", "--dry-run"],
            "not 'defualt' (did you mean 'default'?)",
        ),
    ],
)
def test_names_and_options(args: list[str], needle: str) -> None:
    assert needle in one_line_error(args)


@pytest.mark.parametrize(
    ("old", "new", "needle"),
    [
        ("label:", "lable:", "lable: unknown key (did you mean 'label'?)"),
        ("seeds: [0]", "seeds: [0]\npresets: {smoke: {valuse: [1]}}",
         "presets.smoke.valuse: unknown key (did you mean 'values'?)"),
        ("key: scene.n_uavs\nvalues: [1, 2]", "points: [{x: 1, sett: {scene.n_uavs: 1}}]",
         "points.0.sett: unknown key (did you mean 'set'?)"),
        ("seeds: [0]", "seeds: [0]\nzzz: 1", "zzz: unknown key (known keys: figure, label"),
    ],
)  # fmt: skip
def test_unknown_sweep_file_keys_get_suggestions(tmp_path: Path, old, new, needle) -> None:
    assert old in TINY_SWEEP
    sweep = tmp_path / "s.yaml"
    sweep.write_text(TINY_SWEEP.replace(old, new))
    assert needle in one_line_error(["sweep", str(sweep), "--dry-run"])


def test_evaluate_a_scheme_name_finds_its_run_folder_and_configs_name_the_key(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    msg = one_line_error(["evaluate", "proposed"])
    assert "no run folder runs/proposed-s0" in msg and "uavsim train --scheme proposed" in msg
    # the whole `uavsim train`: 200 K steps at 2200 per s and 0.5 s (91.4), its evaluation
    # (1.9), files (0.3), process (2.2), torch and SB3 (4.5); runner/cost.py
    assert "(about 100 CPU-seconds; `--preset smoke` for a first look)" in msg
    msg = one_line_error(["evaluate", "proposed", "--preset", "smoke"])
    # 320 steps at 2 envs, 3.9 ms each (1.7 with the training's set-up), and the rest as
    # above (the evaluation 0.1 s): 8.8; measured 9.6 (benchmarks/run_overhead.py)
    assert "`uavsim train --scheme proposed --seed 0 --preset smoke` (about 9 CPU-seconds)" in msg
    train = ["train", "--scheme", "proposed", *TINY, "--steps", "40", "--no-evaluate"]
    assert runner.invoke(app, train).exit_code == 0  # → runs/proposed-s0
    res = runner.invoke(app, ["evaluate", "proposed", "--episodes", "1"])
    assert res.exit_code == 0, res.output
    assert "evaluating the run folder runs/proposed-s0" in res.output
    assert (tmp_path / "runs" / "proposed-s0" / "eval" / "metrics.csv").is_file()
    msg = one_line_error(["evaluate", "proposed", "--set", "seed=3"])
    assert "no run folder runs/proposed-s3 (there is runs/proposed-s0" in msg
    # another config names the first differing key
    p35 = ["--set", "channel.p_max_dbm=35"]
    msg = one_line_error([*train, "--resume", *p35])
    assert (
        "trained with another config (differs at channel.p_max_dbm (run: 30.0, now: 35.0))" in msg
    )
    msg = one_line_error(["evaluate", "runs/proposed-s0", *p35])
    assert "changed config (channel.p_max_dbm (run: 30.0, now: 35.0)) needs --out" in msg
    fixed = ["evaluate", "fixed", "--episodes", "1", "--set", "scene.duration=5"]
    assert runner.invoke(app, [*fixed, "--out", "f"]).exit_code == 0
    msg = one_line_error([*fixed, "--out", "f", *p35])
    assert "another config (differs at channel.p_max_dbm (run: 30.0, now: 35.0))" in msg


def _help(*cmd: str) -> str:
    res = runner.invoke(app, [*cmd, "--help"], env={"COLUMNS": "300"}, terminal_width=300)
    assert res.exit_code == 0, res.output
    return " ".join(res.output.split())  # rich's wrapping and box padding removed


def test_no_help_shows_python_type_labels() -> None:
    import typer.main

    group = typer.main.get_command(app)
    names = [n for n, c in group.commands.items() if not getattr(c, "commands", None)]
    assert {"train", "plot", "sweep", "animate"} <= set(names)
    for name in names:
        text = _help(name)
        assert "<bool>" not in text and "<list" not in text, name
    assert "RUN <path>… diagnostics only" in _help("plot")


def test_help_paragraphs_reflow_to_the_terminal_and_keep_each_example_line() -> None:
    """Typer keeps a docstring's single line breaks after its first paragraph; uavsim
    joins them (so an 80-column terminal shows no ragged lines) but keeps one line per
    example command."""
    import typer.main

    from uavsim.cli.common import reflow_help

    doc = """Title.

    A sentence wrapped
    in the source.

    Examples: uavsim a --x 1;
    uavsim b --y
    2
    """
    assert reflow_help(doc) == (
        "Title.\n\nA sentence wrapped in the source.\n\nExamples: uavsim a --x 1;\nuavsim b --y 2"
    )
    kept = "T.\n\n\b\nline a\nline b\n\nItems:\n- one\n- two\n  indented"  # \b: as is
    assert reflow_help(kept) == kept
    res = runner.invoke(app, ["evaluate", "--help"], env={"COLUMNS": "80"}, terminal_width=80)
    lines = [" ".join(line.split()) for line in res.output.splitlines()]
    assert "A run folder is evaluated with its own config into RUN/eval (the test" in lines
    assert any(line.startswith("--set/--config it is evaluated under") for line in lines)
    group = typer.main.get_command(app)
    for name, cmd in group.commands.items():  # every subcommand's help is reflowed
        for sub in getattr(cmd, "commands", {name: cmd}).values():
            assert reflow_help(sub.help) == sub.help, name


def test_help_lists_schemes_from_the_registry_and_shows_defaults() -> None:
    from uavsim.config import load_config
    from uavsim.schemes import get_scheme, scheme_names

    train, evaluate = _help("train"), _help("evaluate")
    learning = [n for n in scheme_names() if get_scheme(n).learns]
    assert "proposed-shared" in learning
    assert f"A learning scheme: {', '.join(learning)}." in train
    untrained = ", ".join(n for n in scheme_names() if not get_scheme(n).learns)
    assert f"needs no training ({untrained})" in evaluate
    for text in (train, evaluate):
        assert "<bool>" not in text and "<list" not in text
    cfg, smoke = load_config(), load_config(preset="smoke")
    assert f"(sets the config's seed). [default: ({cfg.seed})]" in train
    assert f"{cfg.training.total_steps} without a preset" in train
    want = (
        f"[default: (the config's training.eval_episodes: {cfg.training.eval_episodes}; "
        f"{smoke.training.eval_episodes} with --preset smoke)]"
    )
    assert want in evaluate


def test_evaluate_says_which_earlier_evaluation_it_replaced(tmp_path: Path) -> None:
    import json

    out = tmp_path / "heuristic-s0"
    args = ["evaluate", "heuristic", "--set", "scene.duration=5", "--out", str(out)]
    first = runner.invoke(app, [*args, "--episodes", "2"])
    assert first.exit_code == 0 and "replaced" not in first.output, first.output
    sat = json.loads((out / "eval" / "summary.json").read_text())["mean_satisfaction"]
    res = runner.invoke(app, [*args, "--episodes", "1"])
    assert res.exit_code == 0, res.output
    said = [line for line in res.output.splitlines() if "replaced" in line]
    assert said == [
        f"replaced the earlier evaluation of 2 episodes (mean satisfaction {sat:.3f}) in "
        f"{out / 'eval'}"
    ]
    assert json.loads((out / "eval" / "summary.json").read_text())["episodes"] == 1
    (out / "eval" / "summary.json").write_text("{cut")
    res = runner.invoke(app, [*args, "--episodes", "1"])
    assert f"replaced the earlier evaluation (its summary.json is unreadable) in {out}" in (
        res.output
    )


def test_plot_suggests_the_sweep_csvs_of_the_results_folder(tmp_path: Path) -> None:
    (tmp_path / "sweeps").mkdir()
    for name in ("my-sweep.csv", "my-sweep.summary.csv", "my-sweep.paired.csv"):
        (tmp_path / "sweeps" / name).write_text("x\n")
    msg = one_line_error(["plot", "my-swep", "--results", str(tmp_path)])
    assert "unknown figure 'my-swep' (did you mean 'my-sweep'?)" in msg
