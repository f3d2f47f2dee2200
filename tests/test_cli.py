"""CLI smoke tests via Typer's CliRunner."""

from __future__ import annotations

import importlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavsim.cli.main import app

runner = CliRunner()


def _all_output(result) -> str:
    """stdout and stderr interleaved (Click ≥ 8.2 ``output`` holds both)."""
    return result.output


def test_scenario_show_writes_png(tmp_path):
    out = tmp_path / "map.png"
    result = runner.invoke(app, ["scenario", "show", "--out", str(out)])
    assert result.exit_code == 0, _all_output(result)
    assert out.is_file()
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # round(0.2·30) = 6 UDs drawn indoors, 2 outdoor draws covered by a rectangle
    assert "8 indoor" in result.output


def test_bad_override_exits_2_with_one_line_error(tmp_path):
    out = tmp_path / "map.png"
    result = runner.invoke(
        app, ["scenario", "show", "--set", "obstacles.h_obs=200", "--out", str(out)]
    )
    text = _all_output(result)
    assert result.exit_code == 2, text
    assert "obstacles.h_obs" in text
    assert "Traceback" not in text
    lines = [ln for ln in text.splitlines() if ln.strip()]
    assert len(lines) == 1, text  # one line, nothing else printed
    assert lines[0].startswith("error:") and "obstacles.h_obs" in lines[0]
    assert result.stderr.strip() == lines[0]  # on stderr
    assert not out.exists()
    # The exception did not escape as a Python exception either.
    assert result.exception is None or isinstance(result.exception, SystemExit)


def test_unknown_key_exits_2(tmp_path):
    result = runner.invoke(
        app, ["scenario", "show", "--set", "scene.nope=1", "--out", str(tmp_path / "m.png")]
    )
    text = _all_output(result)
    assert result.exit_code == 2, text
    assert "scene.nope" in text and "Traceback" not in text


SUBCOMMANDS = [
    ["train"], ["evaluate"], ["plot"], ["reproduce"], ["claims"], ["sweep"],
    ["scenario"], ["scenario", "show"], ["animate"],
]  # fmt: skip


@pytest.mark.parametrize("cmd", SUBCOMMANDS, ids=[" ".join(c) for c in SUBCOMMANDS])
def test_every_subcommand_help_has_an_example(cmd):
    res = runner.invoke(app, [*cmd, "--help"])
    assert res.exit_code == 0 and "Example" in res.output, res.output


def test_one_figure_registry_draws_every_figure_and_names_the_sweep_figures():
    """plotting/registry.py is the only list of figures: each entry's drawing function
    exists, and the sweep files may name exactly its sweep figures."""
    from uavsim.plotting.registry import FIGURES, sweep_figure_names
    from uavsim.runner.sweep import load_sweep, sweep_names

    for spec in FIGURES:
        module, func = spec.draw_with.split(":")
        assert callable(getattr(importlib.import_module(module), func)), spec.name
    assert len({f.name for f in FIGURES}) == len(FIGURES)
    named = {load_sweep(n)[1].figure for n in sweep_names()} - {None}
    assert named == set(sweep_figure_names())
    assert {f.sweep for f in FIGURES if f.sweep} <= set(sweep_names())


def test_the_cli_imports_no_matplotlib_for_completion_and_help():
    code = (
        "import sys; from uavsim.cli.main import app; from uavsim.cli.plot import "
        "complete_figure; complete_figure('fig'); from uavsim.runner.sweep import sweep_names; "
        "sweep_names(); assert 'matplotlib' not in sys.modules, 'matplotlib imported'"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


@pytest.mark.parametrize(
    ("words", "expected"),
    [
        ("uavsim pl", {"plot"}),
        ("uavsim plot fig1", {"fig10", "fig11"}),
        ("uavsim train --scheme pro", {"proposed", "proposed-sat", "proposed-shared"}),
        ("uavsim evaluate he", {"heuristic", "heuristic-sat"}),
        ("uavsim sweep uav", {"uav-count"}),
        ("uavsim reproduce --preset q", {"quick"}),
        ("uavsim reproduce --part s", {"sweeps"}),
    ],
)
def test_shell_completion(words, expected):
    """What bash gets from `uavsim --install-completion` when TAB is pressed."""
    env = {
        **os.environ,
        "_UAVSIM_COMPLETE": "complete_bash",
        "COMP_WORDS": words,
        "COMP_CWORD": str(len(words.split()) - 1),
    }
    script = Path(sys.executable).with_name("uavsim")  # the installed console script
    exe = str(script) if script.is_file() else shutil.which("uavsim")
    assert exe, "the uavsim console script is not installed (pip install -e .)"
    out = subprocess.run([exe], env=env, capture_output=True, text=True)
    assert set(out.stdout.split()) == expected, out.stderr
