"""CLI smoke tests via Typer's CliRunner."""

from __future__ import annotations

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
