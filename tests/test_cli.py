"""CLI smoke tests via Typer's CliRunner."""

from __future__ import annotations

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
    assert "6 indoor" in result.output  # round(0.2·30) indoor UDs of the default layout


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
    ["scenario"], ["scenario", "show"],
]  # fmt: skip


@pytest.mark.parametrize("cmd", SUBCOMMANDS, ids=[" ".join(c) for c in SUBCOMMANDS])
def test_every_subcommand_help_has_an_example(cmd):
    res = runner.invoke(app, [*cmd, "--help"])
    assert res.exit_code == 0 and "Example" in res.output, res.output


def test_figure_names_match_the_registry():
    from uavsim.cli.plot import FIGURES, figure_registry

    assert tuple(figure_registry()) == FIGURES


@pytest.mark.parametrize(
    ("words", "expected"),
    [
        ("uavsim pl", {"plot"}),
        ("uavsim plot fig1", {"fig10", "fig11"}),
        ("uavsim train --scheme pro", {"proposed", "proposed-sat", "proposed-shared"}),
        ("uavsim evaluate he", {"heuristic"}),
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
