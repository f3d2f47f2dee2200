"""Figures a reader can read alone (issue 29 §4): one style per scheme, the committed
scenario map, study figures with labelled points, true footnotes."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from uavsim.cli.main import app

REPO = Path(__file__).resolve().parents[1]
runner = CliRunner()


def test_the_committed_scenario_map_is_what_scenario_show_draws_today(tmp_path) -> None:
    """figures/scenario.png is `uavsim scenario show --out figures/scenario.png`: the
    fingerprint of the scenario it shows (obstacles, UDs, UAV starts) is today's
    default scenario's, and a redraw is byte-identical to itself."""
    from uavsim.plotting.style import figure_description

    committed = figure_description(REPO / "figures" / "scenario.png")
    assert committed and "fingerprint" in committed
    drawn = []
    for name in ("a", "b"):
        res = runner.invoke(app, ["scenario", "show", "--out", str(tmp_path / f"{name}.png")])
        assert res.exit_code == 0, res.output
        drawn.append(tmp_path / f"{name}.png")
    assert figure_description(drawn[0]) == committed
    for suffix in (".png", ".pdf"):
        a, b = (p.with_suffix(suffix).read_bytes() for p in drawn)
        assert a == b, suffix


def test_the_scenario_fingerprint_changes_with_what_the_map_shows() -> None:
    from uavsim.config.loader import load_config
    from uavsim.plotting.scenario_map import scenario_fingerprint
    from uavsim.sim.layout import sample_uav_starts, seeded_layout
    from uavsim.sim.simulator import make_streams

    def fingerprint(*sets: str, seed: int = 0) -> str:
        cfg = load_config(overrides=list(sets))
        layout = seeded_layout(cfg)
        starts = sample_uav_starts(cfg, layout, make_streams(seed, 1)[0])
        return scenario_fingerprint(cfg, layout, starts)

    base = fingerprint()
    assert fingerprint() == base
    assert fingerprint("users.layout_seed=7") != base
    assert fingerprint("obstacles.h_obs=130") != base
    assert fingerprint(seed=1) != base  # other UAV starts
