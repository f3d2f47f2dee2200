"""Sweeps end to end on a tiny budget: CSV schema, resume after a crash, bad files."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml
from _helpers import TINY_SWEEP, TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.common import figures_dir
from uavsim.cli.main import app
from uavsim.config import load_config
from uavsim.runner.sweep import CSV_COLUMNS

runner = CliRunner()
TINY_SETS = set_args({**TINY_TRAINING, "training.total_steps": 40})


def write_sweep(path: Path, body: str) -> Path:
    path.write_text(body)
    return path


GOOD = TINY_SWEEP
# under pytest-xdist the Ray tests share one worker: a local Ray runtime started by one
# must not be the cluster that another's `--ray-address auto` finds
RAY_GROUP = pytest.mark.xdist_group("ray")


def test_sweep_end_to_end_and_plot(tmp_path, monkeypatch) -> None:
    res = runner.invoke(app, tiny_sweep_args(tmp_path))
    assert res.exit_code == 0, res.output
    csv = tmp_path / "res" / "sweeps" / "uav-count.csv"
    df = pd.read_csv(csv)
    assert list(df.columns) == CSV_COLUMNS
    assert len(df) == 4 and sorted(df["x"].unique()) == [1, 2]
    assert df["mean_satisfaction"].between(0, 1).all()
    assert df["config_hash"].nunique() == 4
    res = runner.invoke(
        app, ["plot", "fig5", "--results", str(tmp_path / "res"), "--out", str(tmp_path / "fig")]
    )
    assert res.exit_code == 0, res.output
    assert (tmp_path / "fig" / "fig5.png").is_file()
    res = runner.invoke(
        app, ["plot", "all", "--results", str(tmp_path / "res"), "--out", str(tmp_path / "all")]
    )  # only the sweep exists: `all` draws fig5 and says what it skipped
    assert res.exit_code == 0, res.output
    assert (tmp_path / "all" / "fig5.png").is_file() and "skipped fig6: missing" in res.output
    monkeypatch.chdir(tmp_path)  # no --out: beside those results, not ./figures/quick
    res = runner.invoke(app, ["plot", "fig5", "--results", "res"])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "res" / "figures" / "fig5.png").is_file()
    assert not (tmp_path / "figures").exists()
    assert figures_dir(None, "quick") == figures_dir(Path("results/quick"), "quick")
    assert figures_dir(None, "quick") == Path("figures/quick")
    assert figures_dir(Path("results/quick").resolve(), "quick") == Path("figures/quick")


def tiny_sweep_args(tmp_path: Path) -> list[str]:
    """`uavsim sweep` of the GOOD sweep file on a tiny budget, one worker."""
    sweep = write_sweep(tmp_path / "uav-count.yaml", GOOD)
    res = str(tmp_path / "res")
    return [
        "sweep",
        str(sweep),
        "--preset",
        "smoke",
        "--workers",
        "1",
        "--results",
        res,
        *TINY_SETS,
    ]


def test_sweep_resumes_after_an_interrupt(tmp_path, monkeypatch) -> None:
    import uavsim.runner.tasks as tasks

    args = tiny_sweep_args(tmp_path)
    real = tasks.execute
    calls = {"n": 0}

    def interrupted(spec):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt  # as if the process were killed mid-sweep
        return real(spec)

    monkeypatch.setattr(tasks, "execute", interrupted)
    res = runner.invoke(app, args)
    assert res.exit_code != 0
    csv = tmp_path / "res" / "sweeps" / "uav-count.csv"
    before = pd.read_csv(csv)
    assert len(before) == 2  # the two finished runs are kept
    monkeypatch.setattr(tasks, "execute", real)
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "2 already done" in res.output
    after = pd.read_csv(csv)
    assert len(after) == 4 and not after.duplicated(["x", "scheme", "seed"]).any()
    kept = after.merge(before, on=["x", "scheme", "seed"], suffixes=("", "_old"))
    assert (kept["mean_satisfaction"] == kept["mean_satisfaction_old"]).all()


def test_a_sweep_names_the_runs_that_were_resumed_from_a_checkpoint(tmp_path) -> None:
    """A resumed run matches its command only statistically; the sweep says which ones
    (a committed results folder must not take them), and says nothing without one."""
    args = tiny_sweep_args(tmp_path)
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "resumed from a checkpoint" not in res.output
    manifests = sorted((tmp_path / "res").rglob("manifest.json"))
    path = manifests[1]
    manifest = json.loads(path.read_text())
    manifest["resumes"] = [{"from_step": 20, "command": "uavsim sweep …", "git": {}}]
    path.write_text(json.dumps(manifest))
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "note: 1 run(s) resumed from a checkpoint" in res.output
    assert str(path.parent) in res.output


def test_a_failing_run_does_not_lose_the_others(tmp_path, monkeypatch) -> None:
    import uavsim.runner.tasks as tasks

    args = tiny_sweep_args(tmp_path)
    real = tasks.execute

    def failing(spec):
        if spec.scheme == "proposed" and dict(spec.tags)["x"] == 1:
            raise RuntimeError("induced failure")
        return real(spec)

    monkeypatch.setattr(tasks, "execute", failing)
    res = runner.invoke(app, args)
    assert res.exit_code == 2
    assert "1 run(s) failed" in res.output and "induced failure" in res.output
    assert "rerun the same command" in res.output and "Traceback" not in res.output
    assert len(pd.read_csv(tmp_path / "res" / "sweeps" / "uav-count.csv")) == 3
    monkeypatch.setattr(tasks, "execute", real)
    assert runner.invoke(app, args).exit_code == 0
    assert len(pd.read_csv(tmp_path / "res" / "sweeps" / "uav-count.csv")) == 4


@pytest.mark.parametrize(
    ("body", "needle"),
    [
        (GOOD + "colour: red\n", "colour: unknown key"),
        (GOOD.replace("values: [1, 2]", "values: []"), "values"),
        (GOOD.replace("[fixed, proposed]", "[fixed, nope]"), "unknown scheme 'nope'"),
        (GOOD.replace("fig5", "fig99"), "figure must be one of"),
        (GOOD.replace("key: scene.n_uavs", "key: scene.n_drones"), "scene.n_drones"),
        ("figure: [unclosed\n", "malformed YAML"),
    ],
)
def test_bad_sweep_files_are_one_line_errors(tmp_path, body, needle) -> None:
    sweep = write_sweep(tmp_path / "bad.yaml", body)
    res = runner.invoke(
        app, ["sweep", str(sweep), "--preset", "smoke", "--results", str(tmp_path / "res")]
    )
    assert res.exit_code == 2, res.output
    assert needle in res.output
    assert "Traceback" not in res.output
    assert len(res.output.strip().splitlines()) == 1


def test_unknown_sweep_name_lists_the_known_ones(tmp_path) -> None:
    res = runner.invoke(app, ["sweep", "nope", "--results", str(tmp_path)])
    assert res.exit_code == 2 and "uav-count" in res.output


def test_reproduce_dry_run_counts_runs() -> None:
    res = runner.invoke(app, ["reproduce", "--preset", "quick", "--dry-run"])
    assert res.exit_code == 0, res.output
    assert "runs" in res.output and "CPU-minutes" in res.output


@RAY_GROUP
def test_ray_backend_matches_local_backend(tmp_path) -> None:
    pytest.importorskip("ray")
    sweep = write_sweep(tmp_path / "uav-count.yaml", GOOD)  # fixed, and proposed trained
    tables = {}
    for backend in ("local", "ray"):
        res = runner.invoke(
            app,
            [
                "sweep",
                str(sweep),
                "--preset",
                "smoke",
                "--backend",
                backend,
                "--results",
                str(tmp_path / backend),
                *TINY_SETS,
            ],
        )
        assert res.exit_code == 0, res.output
        root = tmp_path / backend / "sweeps"
        files = sorted(root.glob("uav-count.*")) + sorted(root.glob("uav-count/**/eval/*"))
        tables[backend] = {str(f.relative_to(root)): f.read_bytes() for f in files}
    assert len(tables["local"]) > 4 and tables["local"] == tables["ray"]


@RAY_GROUP
def test_ray_without_a_cluster_is_a_one_line_error(tmp_path) -> None:
    pytest.importorskip("ray")
    args = tiny_sweep_args(tmp_path)
    res = runner.invoke(app, [*args, "--backend", "ray", "--ray-address", "auto"])
    assert res.exit_code == 2 and "Traceback" not in res.output
    assert "cannot reach a Ray cluster at auto" in res.output


def _closed_port() -> int:
    """A local TCP port that nothing listens on (bound, then released)."""
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@RAY_GROUP
@pytest.mark.parametrize("command", ["sweep", "reproduce"])
def test_an_unreachable_ray_address_fails_in_seconds_with_one_line(tmp_path, command) -> None:
    """An address nobody listens on: the uavsim console script stops within 30 s, with one
    line on stderr (none of Ray's own), nothing on stdout, and no results folder."""
    import shutil
    import subprocess
    import sys
    import time

    pytest.importorskip("ray")
    exe = Path(sys.executable).with_name("uavsim")
    exe = str(exe) if exe.is_file() else shutil.which("uavsim")
    address = f"127.0.0.1:{_closed_port()}"
    res_dir = tmp_path / "res"  # where tiny_sweep_args writes
    args = (
        tiny_sweep_args(tmp_path)
        if command == "sweep"
        else ["reproduce", "--preset", "smoke", "--results", str(res_dir)]
    )
    args += ["--backend", "ray", "--ray-address", address]
    t0 = time.perf_counter()
    out = subprocess.run([exe, *args], capture_output=True, text=True, timeout=30)
    took = time.perf_counter() - t0
    assert out.returncode == 2, out.stderr
    assert out.stdout == "" and len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert f"error: cannot reach a Ray cluster at {address} (connection refused)" in out.stderr
    assert "ray start --head" in out.stderr
    assert not res_dir.exists() and took < 30


@RAY_GROUP
def test_a_malformed_ray_address_is_one_line(tmp_path) -> None:
    pytest.importorskip("ray")
    res = runner.invoke(app, [*tiny_sweep_args(tmp_path), "--backend", "ray",
                              "--ray-address", "head:port"])  # fmt: skip
    assert res.exit_code == 2 and len(res.output.strip().splitlines()) == 1, res.output
    assert "--ray-address 'head:port' is not HOST:PORT" in res.output
    assert not (tmp_path / "res").exists()


@RAY_GROUP
def test_reproduce_runs_on_ray_too(tmp_path) -> None:
    pytest.importorskip("ray")
    args = ["reproduce", "--preset", "smoke", "--results", str(tmp_path / "r")]
    res = runner.invoke(app, [*args, "--backend", "ray", "--ray-address", "auto"])
    assert res.exit_code == 2 and "Traceback" not in res.output
    assert "cannot reach a Ray cluster at auto" in res.output


def test_same_sweep_twice_gives_byte_identical_csvs(tmp_path) -> None:
    """The sweep CSV has no timing column and stores run folders relative to itself, so
    the same command in two results folders writes the same bytes."""
    csvs = []
    for name in ("a", "b"):
        args = tiny_sweep_args(tmp_path)
        args[args.index("--results") + 1] = str(tmp_path / name)
        res = runner.invoke(app, args)
        assert res.exit_code == 0, res.output
        sweeps = tmp_path / name / "sweeps"
        tables = sorted(sweeps.glob("uav-count.*"))  # .csv, .summary.csv, .paired.csv, .json
        assert len(tables) == 4
        csvs.append(b"".join(f.read_bytes() for f in tables))
    assert csvs[0] == csvs[1]  # the summary's and paired table's bootstraps are seeded too
    assert b"uav-count/proposed/x1-s0" in csvs[0]


def test_rerun_with_another_config_is_refused_before_anything_runs(tmp_path) -> None:
    args = tiny_sweep_args(tmp_path)
    assert runner.invoke(app, args).exit_code == 0
    res_dir = tmp_path / "res"
    before = {p: p.read_bytes() for p in res_dir.rglob("*") if p.is_file()}
    res = runner.invoke(app, [*args, "--set", "channel.p_max_dbm=40"])
    assert res.exit_code == 2 and "Traceback" not in res.output
    assert "holds a finished run of another config (differs at channel.p_max_dbm" in res.output
    assert {p: p.read_bytes() for p in res_dir.rglob("*") if p.is_file()} == before
    res = runner.invoke(app, [*args, "--set", "channel.p_max_dbm=40", "--dry-run"])
    assert res.exit_code == 0 and "4 run folder(s) hold finished runs of another" in res.output


def test_sweep_takes_config_files_and_refuses_to_override_its_own_key(tmp_path) -> None:
    mine = tmp_path / "mine.yaml"
    mine.write_text("channel: {p_max_dbm: 35}\n")
    args = tiny_sweep_args(tmp_path)
    res = runner.invoke(app, [*args, "--config", str(mine)])
    assert res.exit_code == 0, res.output
    run_cfg = yaml.safe_load(
        (tmp_path / "res" / "sweeps" / "uav-count" / "fixed" / "x2-s0" / "config.yaml").read_text()
    )
    assert run_cfg["channel"]["p_max_dbm"] == 35 and run_cfg["scene"]["n_uavs"] == 2
    res = runner.invoke(app, [*args, "--set", "scene.n_uavs=3"])
    assert res.exit_code == 2 and "would override the values sweep uav-count varies" in res.output


def test_own_sweep_file_plots_by_name_with_its_label(tmp_path) -> None:
    sweep = write_sweep(
        tmp_path / "my-height.yaml",
        GOOD.replace("figure: fig5\n", "").replace("number of UAVs N", "my label"),
    )
    res = runner.invoke(
        app,
        ["sweep", str(sweep), "--preset", "smoke", "--workers", "1",
         "--results", str(tmp_path / "res"), *TINY_SETS],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    meta = json.loads((tmp_path / "res" / "sweeps" / "my-height.json").read_text())
    assert meta["label"] == "my label" and meta["figure"] is None
    res = runner.invoke(
        app, ["plot", "my-height", "--results", str(tmp_path / "res"), "--out", str(tmp_path)]
    )
    assert res.exit_code == 0, res.output
    assert (tmp_path / "my-height.png").is_file()


def test_a_cut_summary_is_redone_not_a_crash(tmp_path) -> None:
    args = tiny_sweep_args(tmp_path)
    assert runner.invoke(app, args).exit_code == 0
    csv = tmp_path / "res" / "sweeps" / "uav-count.csv"
    good = csv.read_bytes()
    summary = (
        tmp_path / "res" / "sweeps" / "uav-count" / "fixed" / "x1-s0" / "eval" / "summary.json"
    )
    summary.write_text(summary.read_text()[:30])
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "3 already done" in res.output
    assert csv.read_bytes() == good  # the redone evaluation gives the same numbers


def test_sweep_csv_carries_each_runs_manifest_hash_and_a_summary(tmp_path) -> None:
    res = runner.invoke(app, tiny_sweep_args(tmp_path))
    assert res.exit_code == 0, res.output
    assert "[1/4] uav-count fixed s0 x=1: mean satisfaction" in res.output  # names the sweep
    sweeps = tmp_path / "res" / "sweeps"
    df = pd.read_csv(sweeps / "uav-count.csv")
    for row in df.itertuples():
        manifest = json.loads((sweeps / row.run_dir / "manifest.json").read_text())
        assert row.config_hash == manifest["config_hash"]
    summary = pd.read_csv(sweeps / "uav-count.summary.csv")
    assert len(summary) == 4 and (summary["n_seeds"] == 1).all()
    means = df.groupby(["x", "scheme"])["mean_satisfaction"].mean().to_numpy()
    assert summary["mean"].to_numpy() == pytest.approx(means)
    assert (summary["ci_low"] <= summary["mean"]).all() and (
        summary["mean"] <= summary["ci_high"]
    ).all()
    assert "Welch" in json.loads((sweeps / "uav-count.json").read_text())["interval"]
    # per point, each scheme − proposed (a reference) over the same evaluation episodes
    paired = pd.read_csv(sweeps / "uav-count.paired.csv")
    assert list(paired[["x", "scheme", "reference"]].itertuples(index=False, name=None)) == [
        (1, "fixed", "proposed"), (2, "fixed", "proposed")
    ]  # fmt: skip
    mean = summary.set_index(["x", "scheme"])["mean"]
    for r in paired.itertuples():
        # (abs: the CSVs hold 10 significant digits, and the difference may be near 0)
        assert r.diff == pytest.approx(mean[(r.x, "fixed")] - mean[(r.x, "proposed")], abs=1e-9)
        assert r.ci_low <= r.diff <= r.ci_high


def committed_results(tmp_path: Path) -> Path:
    """A results folder tracked by git, like results/quick."""
    import subprocess

    repo = tmp_path / "repo"
    (repo / "res").mkdir(parents=True)
    (repo / "res" / "claims.md").write_text("committed\n")
    for cmd in (
        ["init", "-q"],
        ["add", "."],
        ["-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "results"],
    ):
        subprocess.run(["git", "-C", str(repo), *cmd], check=True, capture_output=True)
    return repo / "res"


def test_a_committed_results_folder_takes_no_runs_from_a_dirty_tree(tmp_path, monkeypatch) -> None:
    import uavsim.runner.sweep_run as sweep_run

    res = committed_results(tmp_path)
    sweep = write_sweep(tmp_path / "uav-count.yaml", GOOD.replace("[fixed, proposed]", "[fixed]"))
    args = ["sweep", str(sweep), "--preset", "smoke", "--workers", "1", "--results", str(res),
            *TINY_SETS]  # fmt: skip
    monkeypatch.setattr(sweep_run, "git_commit", lambda: {"commit": "abc", "dirty": True})
    out = runner.invoke(app, args)
    assert out.exit_code == 2 and "is a committed results folder" in out.output
    assert "--allow-dirty" in out.output and not (res / "sweeps").exists()
    reproduce = ["reproduce", "--preset", "smoke", "--part", "sweeps", "--results", str(res)]
    out = runner.invoke(app, reproduce)
    assert out.exit_code == 2 and "--allow-dirty" in out.output
    assert runner.invoke(app, [*args, "--allow-dirty"]).exit_code == 0
    monkeypatch.setattr(sweep_run, "git_commit", lambda: {"commit": "abc", "dirty": False})
    assert runner.invoke(app, args).exit_code == 0  # a clean tree may write
    assert sweep_run.committed_folder(res) and not sweep_run.committed_folder(tmp_path / "new")


def test_reproduce_dry_run_breaks_the_cpu_time_down(tmp_path) -> None:
    res = runner.invoke(app, ["reproduce", "--preset", "quick", "--dry-run", "--results",
                              str(tmp_path / "q")])  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "CPU-hours" in res.output and "h on 2 worker(s)" in res.output
    for part in ("default", "uav-count", "antennas", "proposed", "random"):
        assert f"\n  {part} " in res.output, part
    assert not (tmp_path / "q").exists()
    # the numbers agree with the plan and with each other
    from uavsim.runner.sweep_run import SweepRun

    head = re.search(r"(\d+) runs \(0 already done, (\d+) shared.*?about ([\d.]+) CPU-minutes",
                     res.output)  # fmt: skip
    hours, wall = map(
        float, re.search(r"about ([\d.]+) CPU-hours, ([\d.]+) h on 2", res.output).groups()
    )
    runs, shared, minutes = int(head[1]), int(head[2]), float(head[3])
    plan = SweepRun.of_reproduce("quick", tmp_path / "q", "all", [], [])
    assert runs == len(plan.specs) and runs - shared == len(plan.shared()[0])
    assert minutes / 60 == pytest.approx(hours, abs=0.01)
    assert wall == pytest.approx(hours / 2, abs=0.01)
    rows = re.findall(r"\n  (\S+) +(\d+) +([\d.]+)", res.output)
    split = next(i for i, (name, *_) in enumerate(rows) if name == "proposed")  # parts | schemes
    for table in (rows[:split], rows[split:]):
        assert sum(int(n) for _, n, _ in table) == runs - shared
        assert sum(float(h) for *_, h in table) == pytest.approx(hours, abs=0.05)


def test_plot_without_results_gives_the_sweeps_cost_and_the_smoke_preset(tmp_path) -> None:
    res = runner.invoke(app, ["plot", "fig5", "--results", str(tmp_path / "none")])
    assert res.exit_code == 2
    line = res.output.strip()
    assert len(line.splitlines()) == 1 and "Traceback" not in line
    assert f"uavsim sweep uav-count --preset quick --results {tmp_path / 'none'}" in line
    assert "CPU-" in line and "by --dry-run" in line and "--preset smoke" in line


def test_reproduce_plan_gives_per_scheme_step_budgets(tmp_path, monkeypatch) -> None:
    """experiments/reproduce.yaml may give a learning scheme its own training.total_steps;
    schemes without learning never get one."""
    from uavsim.runner import reproduce

    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "schemes: [proposed, heuristic]\n"
        "presets:\n  smoke:\n    seeds: {default: [0]}\n"
        "    steps: {proposed: 640, default: 999}\n"
    )
    monkeypatch.setattr(reproduce, "PLAN_FILE", plan)
    specs = {s.scheme: s for s in reproduce.default_specs("smoke", tmp_path)}
    assert specs["proposed"].config["training"]["total_steps"] == 640
    smoke_steps = load_config(preset="smoke").training.total_steps
    assert specs["heuristic"].config["training"]["total_steps"] == smoke_steps


def test_a_point_shared_by_two_sweeps_runs_once_and_is_copied(tmp_path) -> None:
    """Two sweeps whose points resolve to the same config (the default point every sweep
    contains) train it once; the other sweep gets a copy that names its own sweep and the
    folder it was copied from, and both CSVs report the same numbers."""
    from uavsim.runner.sweep import SweepFile, sweep_specs
    from uavsim.runner.sweep_run import SweepRun

    a = SweepFile.model_validate(yaml.safe_load(TINY_SWEEP))  # N ∈ {1, 2}
    b = a.model_copy(update={"values": [2.0]})  # N = 2 only: shared with sweep a
    sets = [f"{k}={v}" for k, v in TINY_TRAINING.items()] + ["training.total_steps=40"]
    run = SweepRun(
        "smoke",
        tmp_path,
        sweeps={
            name: (sw, sweep_specs(name, sw, "smoke", tmp_path, sets))
            for name, sw in (("sa", a), ("sb", b))
        },
    )
    unique, copies = run.shared()
    assert len(unique) == 4 and sum(len(c) for c in copies.values()) == 2
    run.run(workers=1, echo=lambda _: None)
    src = tmp_path / "sweeps" / "sa" / "proposed" / "x2-s0"
    dst = tmp_path / "sweeps" / "sb" / "proposed" / "x2-s0"
    manifest = json.loads((dst / "manifest.json").read_text())
    assert manifest["sweep"] == "sb" and manifest["copy_of"] == "../../../sa/proposed/x2-s0"
    assert (dst / "eval" / "metrics.csv").read_bytes() == (
        src / "eval" / "metrics.csv"
    ).read_bytes()
    assert not (dst / "checkpoints").exists() and (src / "checkpoints").exists()
    rows_a = pd.read_csv(tmp_path / "sweeps" / "sa.csv").query("x == 2")
    rows_b = pd.read_csv(tmp_path / "sweeps" / "sb.csv")
    assert sorted(rows_a["mean_satisfaction"]) == sorted(rows_b["mean_satisfaction"])
    assert run.todo() == []  # everything, copies included, is done


def test_reproduce_runs_sweeps_seed_major_in_figure_order(tmp_path) -> None:
    """An interrupted reproduction has the first seed of every point of Fig. 5 before
    Fig. 6's, …, and the first seed of every sweep before any sweep's second seed."""
    from uavsim.runner.sweep_run import SweepRun

    specs = SweepRun.of_reproduce("quick", tmp_path, part="sweeps").specs
    seeds = [s.config["seed"] for s in specs]
    assert seeds == sorted(seeds) and len(set(seeds)) == 3
    first = [dict(s.tags)["sweep"] for s in specs if s.config["seed"] == 0]
    order = list(dict.fromkeys(first))
    assert order[:6] == [
        "uav-count",
        "ud-count",
        "antennas",
        "power",
        "obstacle-height",
        "rect-count",
    ]
    assert set(order[6:]) == {"spectrum"}


def test_spectrum_figure_of_a_partial_sweep_draws(tmp_path) -> None:
    """An interrupted reproduction leaves the spectrum study with its orthogonal point
    only; `plot spectrum` still draws it (the shared series has no runs yet)."""
    sweeps = tmp_path / "sweeps"
    sweeps.mkdir()
    rows = [{"x": 0, "scheme": s, "seed": 0, "mean_satisfaction": m} for s, m in
            (("fixed", 0.4), ("heuristic", 0.8))]  # fmt: skip
    pd.DataFrame(rows).to_csv(sweeps / "spectrum.csv", index=False)
    res = runner.invoke(app, ["plot", "spectrum", "--results", str(tmp_path), "--out",
                              str(tmp_path / "fig")])  # fmt: skip
    assert res.exit_code == 0, res.output
    assert (tmp_path / "fig" / "spectrum.png").is_file()


@pytest.mark.parametrize(
    "path",
    sorted((Path(__file__).resolve().parents[1] / "experiments").glob("*/*.yaml")),
    ids=lambda p: p.stem,
)
def test_every_sweep_and_study_file_keeps_the_smoke_preset_tiny(path, tmp_path) -> None:
    """`--preset smoke` must train in seconds: a budget in a sweep file's global `set`
    would override the smoke preset's (put it in `presets: quick: set:` instead)."""
    if path.parent.name == "presets":
        pytest.skip("a preset, not a sweep file")
    from uavsim.runner.sweep import load_sweep, sweep_specs

    name, sweep = load_sweep(str(path))
    specs = sweep_specs(name, sweep, "smoke", tmp_path)
    smoke = load_config(preset="smoke").training.total_steps
    assert specs and all(s.config["training"]["total_steps"] <= smoke for s in specs)


@pytest.mark.parametrize(
    "path",
    sorted((Path(__file__).resolve().parents[1] / "experiments" / "sweeps").glob("*.yaml")),
    ids=lambda p: p.stem,
)
def test_paper_sweeps_train_each_scheme_at_the_default_scenarios_paper_budget(
    path, tmp_path
) -> None:
    """`--preset paper` is the full budget: every learned scheme of a sweep gets
    the step budget that experiments/reproduce.yaml gives it on the default scenario (its
    plateau, or the paper's 200 K), so the two files cannot drift apart."""
    from uavsim.runner.reproduce import load_plan
    from uavsim.runner.sweep import load_sweep, sweep_specs
    from uavsim.schemes import get_scheme

    plan = load_plan().presets["paper"]
    paper = load_config(preset="paper").training.total_steps
    name, sweep = load_sweep(str(path))
    specs = sweep_specs(name, sweep, "paper", tmp_path)
    learned = {s.scheme for s in specs if get_scheme(s.scheme).learns}
    assert "proposed" in learned
    for s in specs:
        if s.scheme in learned:
            want = plan.steps.get(s.scheme, plan.steps.get("default", paper))
            assert s.config["training"]["total_steps"] == want, (s.scheme, s.run_dir)
            assert s.config["seed"] in (0, 1, 2)
    assert {len({s.config["seed"] for s in specs if s.scheme == n}) for n in learned} == {3}


def _committed_sweeps() -> list:
    """(sweep or study file, its committed CSV, the split it was evaluated on), found as
    docs/studies.md finds them (``uavsim.analysis.report.study_files``)."""
    from uavsim.analysis.report import study_files

    repo = Path(__file__).resolve().parents[1]
    out = []
    for path in sorted((repo / "experiments").glob("*/*.yaml")):
        csv, split = study_files(path, repo / "results" / "quick")
        if csv is not None:  # id: the file and the results folder (quick or benchmarks)
            out.append(pytest.param(path, csv, split, id=f"{path.stem}-{csv.parents[1].name}"))
    return out


@pytest.mark.parametrize("path,csv,split", _committed_sweeps())
def test_committed_sweep_runs_match_what_their_file_resolves_to_today(path, csv, split) -> None:
    """Rerunning a committed sweep or study finds every run of its CSV finished: a changed
    default that the file does not pin would otherwise retrain them silently."""
    from uavsim.runner.sweep import load_sweep, sweep_specs
    from uavsim.runner.tasks import is_done

    name, sweep = load_sweep(str(path))
    root = csv.parents[1]
    listed = set(pd.read_csv(csv)["run_dir"])
    specs = [
        s for s in sweep_specs(name, sweep, "quick", root)
        if str(s.run_dir.relative_to(root / "sweeps")) in listed
    ]  # fmt: skip
    assert len(specs) == len(listed)
    assert all(is_done(s) for s in specs)  # is_done raises on a run of another config


def test_result_files_being_written_do_not_make_the_tree_dirty(tmp_path) -> None:
    """A sweep continued into a committed results folder rebuilds its committed CSV as
    runs land; that must not mark the runs after it as made from uncommitted code."""
    import subprocess

    from uavsim.runner.run_folder import git_commit

    def git(*args: str) -> None:
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)

    for rel in ("uavsim/code.py", "experiments/sweep.yaml", "results/q/s.csv", "figures/q/f.png"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text("0\n")
    git("init", "-q")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "init")
    assert git_commit(tmp_path)["dirty"] is False
    (tmp_path / "results/q/s.csv").write_text("1\n")
    (tmp_path / "figures/q/f.png").write_text("1\n")
    assert git_commit(tmp_path)["dirty"] is False
    (tmp_path / "experiments/sweep.yaml").write_text("1\n")
    assert git_commit(tmp_path)["dirty"] is True


def test_scheme_set_changes_only_its_scheme(tmp_path) -> None:
    from uavsim.errors import UserError
    from uavsim.runner.sweep import load_sweep, sweep_specs

    text = TINY_SWEEP.replace("[fixed, proposed]", "[fixed, plan-search]")
    preset = "presets:\n  smoke:\n    scheme_set: {%s: {training.plan_search.popsize: 3}}\n"
    name, sweep = load_sweep(str(write_sweep(tmp_path / "s.yaml", text + preset % "plan-search")))
    specs = sweep_specs(name, sweep, "smoke", tmp_path)
    pop = {s.scheme: s.config["training"]["plan_search"]["popsize"] for s in specs}
    assert pop == {"fixed": 4, "plan-search": 3}  # 4: the smoke preset's
    with pytest.raises(UserError, match="plan-search"):  # a misspelt scheme: did you mean
        load_sweep(str(write_sweep(tmp_path / "b.yaml", text + preset % "plan-serch")))


def test_reading_the_commit_never_writes_the_git_index(tmp_path) -> None:
    """Every manifest asks git for the commit and a dirty flag. A plain `git status`
    refreshes and rewrites the index under .git/index.lock, which a run killed mid-call
    leaves behind, blocking the user's next commit; git_commit must leave the index as is
    (and work while another git process holds the lock)."""
    import os
    import subprocess

    from uavsim.runner.run_folder import git_commit

    def git(*args: str) -> None:
        subprocess.run(["git", *args], cwd=tmp_path, check=True, capture_output=True)

    code = tmp_path / "uavsim" / "code.py"
    code.parent.mkdir()
    code.write_text("0\n")
    git("init", "-q")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "init")
    index = tmp_path / ".git" / "index"
    before = index.read_bytes()
    later = code.stat().st_mtime + 5
    os.utime(code, (later, later))  # same content, new stat: a plain status rewrites
    assert git_commit(tmp_path)["dirty"] is False
    assert index.read_bytes() == before
    (tmp_path / ".git" / "index.lock").write_text("")  # another git process at work
    assert git_commit(tmp_path)["dirty"] is False


def test_runs_training_now_are_reported_between_their_ends(tmp_path) -> None:
    """An hour-long run must not leave a sweep silent: the runs whose curve.csv is being
    written are reported with their steps, until their evaluation is written."""
    import time

    from uavsim.runner.sweep_run import SweepRun
    from uavsim.runner.tasks import Heartbeat, Progress, RunSpec, in_flight

    spec = RunSpec("proposed", tmp_path / "r", {"training": {"total_steps": 16_000_000}})
    assert in_flight([spec], 0.0) == []  # not started
    spec.run_dir.mkdir()
    (spec.run_dir / "curve.csv").write_text("env_steps,episode,mean_satisfaction\n")
    assert in_flight([spec], 0.0) == []  # no episode yet
    (spec.run_dir / "curve.csv").write_text(
        "env_steps,episode,mean_satisfaction\n12800,1,0.25\n1280000,100,0.5\n"
    )
    now = Progress(spec, 1_280_000, 16_000_000, 0.5)
    assert in_flight([spec], 0.0) == [now]
    assert in_flight([spec], time.time() + 60) == []  # not written since the batch began
    reports: list[list[Progress]] = []
    with Heartbeat([spec], reports.append, every=0.01):
        time.sleep(0.3)  # the curve was written before the heartbeat started: silent
        (spec.run_dir / "curve.csv").touch()
        time.sleep(0.3)
    assert reports and all(r == [now] for r in reports)
    count = len(reports)
    time.sleep(0.05)
    assert len(reports) == count  # the thread stopped with the block
    (spec.run_dir / "eval").mkdir()
    (spec.run_dir / "eval" / "summary.json").write_text("{}")
    assert in_flight([spec], 0.0) == []  # finished

    sweep = write_sweep(tmp_path / "uav-count.yaml", GOOD)
    run = SweepRun.of_sweep(str(sweep), "smoke", tmp_path / "res", TINY_SETS[1::2])
    run.progress_every = 0.01
    lines: list[str] = []
    run.run(echo=lines.append)
    running = [line for line in lines if line.startswith("  running uav-count proposed s0 x=")]
    assert running and all(" of 40 steps, mean satisfaction " in line for line in running)


@pytest.mark.parametrize("path,csv,split", _committed_sweeps())
def test_committed_sweep_meta_is_what_its_file_writes_today(path, csv, split) -> None:
    """A committed NAME.json (the x label, a study's title and point labels, which the
    figures read) is what the sweep or study file writes today."""
    from uavsim.runner.sweep import load_sweep, sweep_meta

    name, sweep = load_sweep(str(path))
    meta = json.loads(csv.with_suffix(".json").read_text())
    assert meta == sweep_meta(name, sweep, split=split)


STUDY = """
label: change to fixed
title: A tiny study of fixed
points:
  - {x: 0, label: "the default", set: {}}
  - {x: 1, label: "more power", set: {channel.p_max_dbm: 35}}
schemes: [fixed]
seeds: [0]
"""


def test_a_study_records_its_title_and_point_labels_and_plots_with_them(tmp_path) -> None:
    """`uavsim sweep` of a study file writes its title and point labels into NAME.json,
    and `uavsim plot NAME` draws them from there (a file without them writes neither)."""
    from uavsim.plotting.sweep_figures import any_sweep
    from uavsim.runner.sweep import load_sweep, sweep_meta

    study = write_sweep(tmp_path / "tiny-study.yaml", STUDY)
    res = runner.invoke(app, ["sweep", str(study), "--preset", "smoke", "--workers", "1",
                              "--results", str(tmp_path / "res"), *TINY_SETS])  # fmt: skip
    assert res.exit_code == 0, res.output
    meta = json.loads((tmp_path / "res" / "sweeps" / "tiny-study.json").read_text())
    assert meta["title"] == "A tiny study of fixed" and meta["key"] is None
    assert meta["points"] == [{"x": 0, "label": "the default"}, {"x": 1, "label": "more power"}]
    res = runner.invoke(app, ["plot", "tiny-study", "--results", str(tmp_path / "res"),
                              "--out", str(tmp_path / "fig")])  # fmt: skip
    assert res.exit_code == 0 and (tmp_path / "fig" / "tiny-study.png").is_file(), res.output
    ax = any_sweep(tmp_path / "res", "tiny-study").axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["the default", "more power"]
    assert ax.get_title() == "A tiny study of fixed"
    plain = write_sweep(
        tmp_path / "plain.yaml",
        STUDY.replace("title: A tiny study of fixed\n", "")
        .replace('label: "the default", ', "")
        .replace('label: "more power", ', ""),
    )
    assert {"title", "points"}.isdisjoint(sweep_meta(*load_sweep(str(plain))))


def test_outside_a_checkout_a_manifest_names_the_package_not_a_commit(tmp_path) -> None:
    """An installed wheel lives in site-packages, perhaps inside someone's own repository:
    only the root of a checkout gives a commit."""
    from uavsim.runner.run_folder import git_commit, package_versions

    inside = tmp_path / "repo" / "venv" / "site-packages"
    inside.mkdir(parents=True)
    subprocess.run(["git", "init", "-q"], cwd=tmp_path / "repo", check=True)
    version = package_versions()["uavsim"]
    for root in (inside, tmp_path / "repo" / "venv", tmp_path):
        assert git_commit(root) == {"commit": None, "dirty": None, "package": version}, root


def test_shipped_configs_are_found_in_the_checkout_or_where_the_user_says(
    tmp_path, monkeypatch
) -> None:
    from uavsim.config import loader

    assert loader.experiments_dir() == loader.EXPERIMENTS
    assert (loader.EXPERIMENTS / "default.yaml").is_file()
    monkeypatch.setenv("UAVSIM_EXPERIMENTS", str(tmp_path))
    assert loader.experiments_dir() == tmp_path.resolve()


def test_a_configs_folder_without_default_yaml_is_one_line_and_writes_nothing(
    tmp_path, monkeypatch
) -> None:
    """A wrong $UAVSIM_EXPERIMENTS (or a broken install) is an error that says what to
    do, not a silent fall-back to the models' own defaults."""
    from uavsim.config import loader

    monkeypatch.setattr(loader, "EXPERIMENTS", tmp_path / "nowhere")
    monkeypatch.setattr(loader, "DEFAULT_CONFIG", tmp_path / "nowhere" / "default.yaml")
    with pytest.raises(loader.ConfigError, match=r"no default\.yaml in .*UAVSIM_EXPERIMENTS"):
        loader.load_config()
    out = tmp_path / "out"
    res = runner.invoke(app, ["evaluate", "fixed", "--episodes", "1", "--out", str(out)])
    assert res.exit_code == 2 and "Traceback" not in res.output, res.output
    assert len(res.output.strip().splitlines()) == 1 and "no default.yaml" in res.output
    assert not out.exists()
