"""Figures a reader can read alone: one style per scheme, the committed
scenario map, study figures with labelled points, true footnotes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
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


# ------------------------------------------------------------------ one style per scheme
BUILTIN = (
    "import json; from uavsim.schemes import get_scheme, scheme_names; "
    "print(json.dumps({n: get_scheme(n).meta.record() for n in scheme_names()}))"
)


def _builtin_metas() -> dict:
    """Each scheme uavsim registers in a fresh process (other tests here register
    plugins): its metadata as a manifest records it."""
    import json
    import subprocess
    import sys

    run = subprocess.run([sys.executable, "-c", BUILTIN], capture_output=True, text=True,
                         check=True)  # fmt: skip
    return json.loads(run.stdout)


def test_every_registered_scheme_wears_its_own_colour_and_marker() -> None:
    """Every built-in scheme (imitation-sat too) names its colour, marker, paper role and
    legend order on its Scheme, each (colour, marker) pair its own; the plugins
    registered by now wear pairs none of them has."""
    from uavsim.plotting.style import scheme_style
    from uavsim.schemes import scheme_names

    metas = _builtin_metas()
    assert "imitation-sat" in metas
    pairs = {(m["colour"], str(m["marker"])) for m in metas.values()}
    assert len(pairs) == len(metas)  # a distinct pair each
    assert sorted(m["order"] for m in metas.values()) == list(range(len(metas)))
    roles = {n: m["role"] for n, m in metas.items()}
    assert {n for n, r in roles.items() if r != "beyond"} == {
        "proposed", "pure-ppo", "ddpg", "fixed", "equal-bf", "random"
    }  # fmt: skip
    assert roles["proposed"] == "proposed" and roles["random"] == "reference"
    names = scheme_names()
    assert len({scheme_style(n) for n in names}) == len(names)


def test_the_figures_wear_the_styles_of_the_table_they_moved_from() -> None:
    """The scheme styles are today's (the table that plotting/style.py kept before they
    moved onto the Schemes): committed figures redraw the same."""
    table = {
        "proposed": ("#d62728", "o"), "pure-ppo": ("#1f77b4", "s"), "ddpg": ("#2ca02c", "D"),
        "fixed": ("#7f7f7f", "^"), "equal-bf": ("#9467bd", "v"),
        "heuristic": ("#ff7f0e", "<"), "proposed-sat": ("#17becf", ">"),
        "proposed-shared": ("#8c564b", "p"), "random": ("#bcbd22", "h"),
        "heuristic-sat": ("#000000", "H"), "residual-sat": ("#e377c2", "d"),
        "plan-search": ("#006d2c", "8"), "shared-sat": ("#98df8a", [5, 0, 180]),
    }  # fmt: skip
    metas = _builtin_metas()
    assert {n: (metas[n]["colour"], metas[n]["marker"]) for n in table} == table
    assert sorted(table, key=lambda n: metas[n]["order"]) == list(table)


def test_a_plugin_scheme_gets_a_fixed_style_that_no_listed_scheme_wears() -> None:
    """A scheme that names no style (a plugin) gets one from its name alone: the same
    in every process (not Python's salted hash), and of a colour no built-in scheme has."""
    import subprocess
    import sys

    from uavsim.plotting.style import scheme_style

    names = ["my-plugin", "proposed-v2", "zz"]
    listed = {m["colour"] for m in _builtin_metas().values()}
    for name in names:
        colour, _ = scheme_style(name)
        assert colour not in listed
    code = (
        f"from uavsim.plotting.style import scheme_style; print([scheme_style(n) for n in {names}])"
    )
    outs = {
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                       env={**__import__("os").environ, "PYTHONHASHSEED": seed}).stdout
        for seed in ("1", "2")
    }  # fmt: skip
    assert outs == {f"{[scheme_style(n) for n in names]}\n"}


def test_a_recorded_style_wins_and_travels_with_the_result_files(tmp_path) -> None:
    """A run folder's manifest records its scheme's metadata: a sweep figure of a scheme
    registered nowhere (a plugin not installed here) wears the recorded style, line and
    role; without a record, a built-in scheme wears its registered one."""
    import json

    from uavsim.plotting.sweep_figures import any_sweep

    csv = _sweep(tmp_path, "p", [(1, "gone-plugin", 0, 0.4), (2, "gone-plugin", 0, 0.5),
                                 (1, "fixed", 0, 0.2), (2, "fixed", 0, 0.3)],
                 {"key": "k", "label": "x"}, {"gone-plugin": "ppo"})  # fmt: skip
    record = {"colour": "#123456", "marker": "X", "role": "reference", "order": None}
    manifest = csv.parent / "p/gone-plugin/x1-s0/manifest.json"
    manifest.write_text(json.dumps({"algo": "ppo", "scheme_meta": record}))
    ax = any_sweep(tmp_path, "p").axes[0]
    assert _drawn_style(ax, [0.4, 0.5])[:2] == ("#123456", "X")
    assert _drawn_style(ax, [0.2, 0.3])[:2] == ("#7f7f7f", "^")
    styles = {ln.get_linestyle() for ln in ax.get_lines() if ln.get_color() == "#123456"}
    assert styles - {"None"} == {":"}  # its joining line: dotted, a reference's
    note = ax.get_legend().get_title().get_text().replace("\n", " ")
    assert "dotted: gone-plugin actions" in note and "dashed" not in note


def _sweep(
    root: Path,
    name: str,
    rows: list[tuple],
    meta: dict | None = None,
    algos: dict[str, str | None] | None = None,
) -> Path:
    """RESULTS/sweeps/NAME.csv of ``rows`` (x, scheme, seed, mean), its summary (the mean
    over seeds, interval mean − 0.05 … mean + 0.03), NAME.json (``meta``) and, for the
    schemes in ``algos``, run folders whose manifest gives the scheme's ``algo``."""
    import json

    import pandas as pd

    sweeps = root / "sweeps"
    sweeps.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(rows, columns=["x", "scheme", "seed", "mean_satisfaction"])
    df["run_dir"] = [f"{name}/{s}/x{x:g}-s{seed}" for x, s, seed, _ in rows]
    df.to_csv(sweeps / f"{name}.csv", index=False)
    g = df.groupby(["x", "scheme"])["mean_satisfaction"].agg(["mean", "count"]).reset_index()
    summary = g.rename(columns={"count": "n_seeds"}).assign(
        ci_low=g["mean"] - 0.05, ci_high=g["mean"] + 0.03
    )
    summary.to_csv(sweeps / f"{name}.summary.csv", index=False)
    if meta is not None:
        (sweeps / f"{name}.json").write_text(json.dumps(meta))
    for run_dir, scheme in zip(df["run_dir"], df["scheme"], strict=True):
        if algos and scheme in algos:
            (sweeps / run_dir).mkdir(parents=True)
            (sweeps / run_dir / "manifest.json").write_text(json.dumps({"algo": algos[scheme]}))
    return sweeps / f"{name}.csv"


def _drawn_style(ax, ys: list[float]) -> tuple:
    """(colour, marker, face colour) of the marks drawn at ``ys``."""
    from matplotlib.colors import to_hex

    for line in ax.get_lines():
        y = np.asarray(line.get_ydata(), float)
        if (
            line.get_marker() not in ("None", None, "")
            and y.shape == (len(ys),)
            and np.allclose(y, ys)
        ):
            return to_hex(line.get_color()), line.get_marker(), to_hex(line.get_mfc())
    raise AssertionError(f"no marks at {ys}")


def test_a_scheme_wears_one_style_in_figures_of_other_scheme_subsets(tmp_path) -> None:
    """heuristic is the 2nd scheme of one sweep and the 3rd of another, ddpg is in a
    sweep figure and in Fig. 4a: each wears its table style in all of them."""
    from _helpers import curve_run

    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.style import scheme_style
    from uavsim.plotting.sweep_figures import any_sweep
    from uavsim.plotting.training_figures import fig4a

    meta = {"key": "k", "label": "x"}
    _sweep(tmp_path, "a", [(1, "fixed", 0, 0.1), (1, "heuristic", 0, 0.7)], meta)
    means = {"proposed": 0.5, "ddpg": 0.3, "heuristic": 0.8}
    _sweep(tmp_path, "b", [(1, s, 0, m) for s, m in means.items()], meta)
    for name, ys in (("a", [0.7]), ("b", [0.8])):
        colour, marker, _ = _drawn_style(any_sweep(tmp_path, name).axes[0], ys)
        assert (colour, marker) == scheme_style("heuristic"), name
    colour, marker, _ = _drawn_style(any_sweep(tmp_path, "b").axes[0], [0.3])
    assert (colour, marker) == scheme_style("ddpg")
    curve_run(tmp_path / "runs" / "ddpg-s0", "ddpg", 0, np.full(10, 0.3))
    (line,) = fig4a(tmp_path, get_figure("fig4a")).axes[0].get_lines()
    assert (line.get_color(), line.get_marker()) == scheme_style("ddpg")


# ------------------------------------------------------------------ studies and intervals
STUDY_META = {
    "key": None,
    "label": "change to proposed",
    "title": "A study in words",
    "points": [{"x": 0, "label": "none"}, {"x": 1, "label": "lr 1e-4"}, {"x": 2, "label": None}],
}


def test_a_study_figure_has_labelled_points_not_joined_and_whole_intervals(tmp_path) -> None:
    """A sweep of points (key null in NAME.json) is drawn with one category per point,
    named by its label (x = … without one), titled in words, markers with error bars and
    no line between points, on a y range that holds every interval with room."""
    from uavsim.plotting.sweep_figures import any_sweep

    rows = [(x, "proposed", s, 0.9 + 0.01 * x + 0.002 * s) for x in (0, 1, 2) for s in (0, 1)]
    _sweep(tmp_path, "my-study", rows, STUDY_META)
    ax = any_sweep(tmp_path, "my-study").axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["none", "lr 1e-4", "x = 2"]
    assert ax.get_title() == "A study in words" and ax.get_xlabel() == "change to proposed"
    for line in ax.get_lines():  # marks and bar caps only
        assert len(line.get_xdata()) <= 1 or line.get_linestyle() == "None"
    lo, hi = ax.get_ylim()
    assert lo < 0.901 - 0.05 and hi > 0.921 + 0.03  # the intervals and a margin
    assert hi - lo < 0.2  # zoomed to them, not from 0


def test_one_seed_points_get_their_episode_interval_drawn_apart(tmp_path) -> None:
    """A one-seed point has its interval over episodes drawn (thin, capless bar, hollow
    marker), a point of ≥ 2 seeds a filled marker and a capped bar; the footnote says
    what n = 1 means for a learning-free scheme (fixed) and for a learned one (ddpg),
    told apart by their run folders' manifests."""
    from matplotlib.colors import to_hex

    from uavsim.plotting.style import scheme_style
    from uavsim.plotting.sweep_figures import EPISODES_BAR, SEEDS_BAR, any_sweep

    rows = [(x, "proposed", s, 0.5 + 0.1 * x) for x in (1, 2) for s in (0, 1, 2)]
    rows += [(x, "ddpg", 0, 0.3 + 0.1 * x) for x in (1, 2)]
    rows += [(x, "fixed", 0, 0.2 + 0.1 * x) for x in (1, 2)]
    algos = {"proposed": "ppo", "ddpg": "ddpg", "fixed": None}
    _sweep(tmp_path, "s", rows, {"key": "k", "label": "x"}, algos)
    ax = any_sweep(tmp_path, "s").axes[0]
    for scheme, ys, hollow in (("ddpg", [0.4, 0.5], True), ("fixed", [0.3, 0.4], True),
                               ("proposed", [0.6, 0.7], False)):  # fmt: skip
        colour, _, face = _drawn_style(ax, ys)
        assert colour == scheme_style(scheme)[0]
        assert (face == "#ffffff") == hollow, scheme
    bars = {}
    for c in ax.collections:  # the error bars: vertical segments at x = 1, 2
        for seg in c.get_segments():
            bars[tuple(np.round(seg[:, 1], 6))] = c.get_linewidth()[0]
    assert bars[(0.35, 0.43)] == EPISODES_BAR["elinewidth"]  # ddpg at x = 1: 0.4 − .05 … + .03
    assert bars[(0.55, 0.63)] == SEEDS_BAR["elinewidth"]  # proposed at x = 1
    note = ax.get_legend().get_title().get_text().replace("\n", " ")
    assert "fixed learns nothing, so the training seed does not matter" in note
    assert "ddpg learns, and one seed's interval over episodes only understates the " in note
    assert "do not learn" not in note  # the old footnote's claim about every n = 1
    keys = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "hollow: n = 1, bar over episodes only" in keys
    assert "filled: n ≥ 2, bar over seeds and episodes" in keys
    lo, hi = ax.get_ylim()
    assert lo == 0 and hi > 0.7 + 0.03
    assert to_hex(ax.get_legend().legend_handles[0].get_mfc()) == scheme_style("proposed")[0]


def test_without_run_folders_the_footnote_says_what_n_1_means_for_either_kind(tmp_path) -> None:
    from uavsim.plotting.sweep_figures import any_sweep

    _sweep(tmp_path, "s", [(1, "ddpg", 0, 0.4), (2, "ddpg", 0, 0.5)], {"key": "k", "label": "x"})
    note = any_sweep(tmp_path, "s").axes[0].get_legend().get_title().get_text()
    note = note.replace("\n", " ")
    assert "for ddpg: a learning-free scheme does not depend on the training seed; a " in note
    assert "learned one's interval over episodes only understates the seed-to-seed" in note


@pytest.mark.parametrize(
    "name",
    ["ppo-tuning", "ppo-violations", "residual-tuning", "battery-curriculum", "velocity-actions"],
)
def test_committed_study_figures_are_labelled_from_their_study_files(name) -> None:
    """The committed studies draw with the labels and title of their study YAML (read
    from NAME.json only), on a y range that holds each committed interval."""
    import pandas as pd

    from uavsim.plotting.sweep_figures import any_sweep
    from uavsim.runner.sweep import load_sweep

    _, sweep = load_sweep(str(REPO / "experiments" / "studies" / f"{name}.yaml"))
    root = REPO / "results" / "quick"
    ax = any_sweep(root, name).axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == [p.label for p in sweep.points]
    assert ax.get_title() == sweep.title and sweep.title != name
    summary = pd.read_csv(root / "sweeps" / f"{name}.summary.csv")
    lo, hi = ax.get_ylim()
    assert lo < summary["ci_low"].min() and hi > summary["ci_high"].max()
