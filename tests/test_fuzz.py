"""Hypothesis fuzz over the config space: every configuration is either rejected with a
ConfigError/LayoutError (the CLI turns these into one-line errors) or runs full episodes
of the simulator and of every controller scheme with finite observations, rewards and
CSVs; and extreme parameters (EXTREMES) run clean."""

from __future__ import annotations

import math
import os
import warnings

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, note, settings
from hypothesis import strategies as st

from uavsim.config import ConfigError, load_config
from uavsim.config.models import Config
from uavsim.runner.evaluation import evaluate_controller, write_evaluation
from uavsim.schemes import get_scheme
from uavsim.sim.layout import LayoutError
from uavsim.sim.simulator import Simulator, make_streams

# Columns that are legitimately empty in metrics.csv: the mean satisfaction of an urgency
# class no UD belonged to in that episode, the first failure of an episode without one, and
# the approach statistics of an episode without a UD inside an obstacle.
MAY_BE_EMPTY = ("sat_", "first_failure", "approach_")
# CI runs a modest number of examples; for a long fuzz:
#   UAVSIM_FUZZ_EXAMPLES=2000 python -m pytest tests/test_fuzz.py
EXAMPLES = int(os.environ.get("UAVSIM_FUZZ_EXAMPLES", "40"))


def _leaves(tree: object, path: str = ""):
    if isinstance(tree, dict):
        for key, val in tree.items():
            yield from _leaves(val, f"{path}.{key}")
    else:
        yield path, np.asarray(tree)


def assert_finite_episode(cfg: Config, seed: int, n_scenarios: int = 2) -> None:
    """One full episode of random, saturated and zero actions: everything finite and in
    range, satisfaction in [0, 1], rates ≥ 0, energy within the battery."""
    sim = Simulator(cfg, make_streams(seed, n_scenarios))
    obs = sim.reset()
    rng = np.random.default_rng(seed)
    size = (n_scenarios, sim.action_layout.size)
    for t in range(sim.n_slots):
        action = [rng.uniform(-1, 1, size), np.ones(size), -np.ones(size), np.zeros(size)][t % 4]
        obs, reward, done, info = sim.step(action)
        assert np.all(np.isfinite(obs)) and np.all(np.abs(obs) <= 1), f"obs, slot {t}"
        assert np.all(np.isfinite(reward)), f"reward, slot {t}"
        for path, val in _leaves(info):
            if val.dtype.kind in "fc":
                assert np.all(np.isfinite(val)), f"info{path}, slot {t}"
        assert np.all((info["satisfaction"] >= 0) & (info["satisfaction"] <= 1))
        assert np.all(info["rate_mbps"] >= 0)
        assert np.all((info["energy_j"] >= 0) & (info["energy_j"] <= cfg.energy.battery_j))
        assert done == (t == sim.n_slots - 1)


def assert_finite_csvs(out_dir) -> None:
    metrics = pd.read_csv(out_dir / "metrics.csv")
    traj = pd.read_csv(out_dir / "trajectory.csv")
    uds = pd.read_csv(out_dir / "uds.csv")
    assert len(traj) and len(uds)
    for frame, name in ((metrics, "metrics"), (traj, "trajectory"), (uds, "uds")):
        num = frame.select_dtypes("number")
        assert not np.isinf(num.to_numpy()).any(), name
        for col in num.columns:
            if not col.startswith(MAY_BE_EMPTY):
                assert num[col].notna().all(), f"{name}.csv column {col} has empty cells"
    assert metrics["mean_satisfaction"].between(0, 1).all()


@st.composite
def overrides(draw) -> list[str]:
    """Mostly valid, sometimes impossible configurations over every model section."""
    n_obs = draw(st.integers(0, 4)), draw(st.integers(0, 4))
    h_min = draw(st.floats(10, 200))
    h_max = h_min + draw(st.floats(1, 100))
    ax, ay = draw(st.integers(1, 4)), draw(st.integers(1, 4))
    classes = draw(st.integers(1, 4))
    probs = np.array(draw(st.lists(st.floats(0.05, 1), min_size=classes, max_size=classes)))
    probs = probs / probs.sum()
    probs[-1] = 1.0 - probs[:-1].sum()
    class_list = ", ".join(
        f"{{name: c{i}, lam: {draw(st.floats(0.5, 20)):.3f}, "
        f"target_mbps: {draw(st.floats(0.1, 20)):.3f}, prob: {float(p)!r}}}"
        for i, p in enumerate(probs)
    )
    ov = {
        "scene.x_max": draw(st.floats(50, 2000)),
        "scene.y_max": draw(st.floats(50, 2000)),
        "scene.h_min": h_min,
        "scene.h_max": h_max,
        "scene.duration": draw(st.integers(1, 12)),
        "scene.n_uavs": draw(st.integers(1, 6)),
        "obstacles.n_cylinders": n_obs[0],
        "obstacles.n_rectangles": n_obs[1],
        "obstacles.h_obs": h_min + draw(st.floats(0.01, 0.99)) * (h_max - h_min),
        "obstacles.cylinder_radius": f"[{draw(st.floats(1, 20))}, {draw(st.floats(20, 60))}]",
        "obstacles.rect_half_side": f"[{draw(st.floats(1, 20))}, {draw(st.floats(20, 60))}]",
        "users.n_users": draw(st.integers(1, 60)),
        "users.indoor_fraction": draw(st.sampled_from([0.0, 0.2, 1.0])) if sum(n_obs) else 0.0,
        "users.layout": draw(st.sampled_from(["fixed", "per-episode"])),
        "users.layout_seed": draw(st.integers(0, 2**31)),
        "users.classes": f"[{class_list}]",
        "users.switch_prob": draw(st.sampled_from([0.0, 0.01, 1.0])),
        "users.shaping_c": draw(st.floats(0.01, 20)),
        "kinematics.a_max": draw(st.floats(0.1, 20)),
        "kinematics.v_max": draw(st.floats(0.1, 60)),
        "kinematics.d_min": draw(st.floats(0.1, 30)),
        "energy.battery_j": draw(st.sampled_from([1.0, 500.0, 20000.0, 1e9])),
        "channel.path_loss_exp": draw(st.floats(1.5, 6)),
        "channel.rician_k": draw(st.sampled_from([0.0, 1.0, 10.0, 1000.0])),
        "channel.block_loss_db": draw(st.floats(0, 60)),
        "channel.noise_dbm": draw(st.floats(-120, 0)),
        "channel.p_max_dbm": draw(st.floats(-30, 60)),  # 1e-6 W … 1e3 W
        "channel.antennas_x": ax,
        "channel.antennas_y": ay,
        "channel.spectrum": draw(st.sampled_from(["orthogonal", "shared"])),
        "beamforming.method": draw(
            st.sampled_from(["zf-wf", "zf-sat", "equal", "equal-ones", "free"])
        ),
        "beamforming.solver": draw(st.sampled_from(["exact", "bisection"])),
        "beamforming.capacity": draw(st.sampled_from(["null", 1, ax * ay])),
        "action.motion": draw(st.booleans()),
        "action.motion_mode": draw(st.sampled_from(["acceleration", "velocity", "cruise"])),
        "action.association": draw(st.sampled_from(["anchored", "raw", "gain"])),
        "reward.shaping": draw(st.sampled_from([0.0, 0.5])),
        "seed": draw(st.integers(0, 2**32 - 1)),
    }
    return [f"{key}={val}" for key, val in ov.items()]


def _config_or_none(ov: list[str]) -> Config | None:
    try:
        return load_config(overrides=ov)
    except ConfigError as exc:
        assert "\n" not in str(exc).strip(), "config errors are one line"
        note(f"rejected: {exc}")
        return None


@settings(max_examples=EXAMPLES, suppress_health_check=[HealthCheck.too_slow])
@given(ov=overrides())
def test_fuzz_config_space_runs_full_episodes(ov: list[str]) -> None:
    cfg = _config_or_none(ov)
    if cfg is None:
        return
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # overflow, 0/0, log(0): all errors
        try:
            assert_finite_episode(cfg, seed=cfg.seed % 1000)
        except LayoutError as exc:  # a layout that cannot be drawn: a one-line CLI error
            note(f"layout: {exc}")


@settings(max_examples=max(EXAMPLES // 3, 1), suppress_health_check=[HealthCheck.too_slow])
@given(ov=overrides(), scheme=st.sampled_from(["fixed", "random", "heuristic"]))
def test_fuzz_controller_schemes_write_finite_csvs(ov: list[str], scheme: str, tmp_path_factory):
    cfg = _config_or_none(ov)
    if cfg is None:
        return
    sch = get_scheme(scheme)
    try:
        cfg = sch.configure(cfg)
        with warnings.catch_warnings():
            warnings.simplefilter("error", RuntimeWarning)
            result = evaluate_controller(cfg, sch.controller(cfg), episodes=2)
    except (ConfigError, LayoutError) as exc:
        note(f"rejected: {exc}")
        return
    out = write_evaluation(result, cfg, tmp_path_factory.mktemp("eval"), scheme)
    assert_finite_csvs(out)


EXTREMES = {
    "p_max 1e-6 W": ["channel.p_max_dbm=-30"],
    "p_max 1e3 W": ["channel.p_max_dbm=60"],
    "all UDs indoors": ["users.indoor_fraction=1.0"],
    "N_r = 1": ["channel.antennas_x=1", "channel.antennas_y=1"],
    "one UAV": ["scene.n_uavs=1"],
    "100 UDs": ["users.n_users=100"],
    "one UD": ["users.n_users=1"],
    "no obstacles": [
        "obstacles.n_cylinders=0",
        "obstacles.n_rectangles=0",
        "users.indoor_fraction=0",
    ],
}


@pytest.mark.parametrize("method", ["zf-wf", "zf-sat", "equal", "equal-ones", "free"])
@pytest.mark.parametrize("extreme", list(EXTREMES), ids=list(EXTREMES))
def test_extreme_parameters_with_a_ud_under_a_uav(extreme: str, method: str) -> None:
    """Each extreme of EXTREMES × each beamforming method, with UAV 0 placed directly
    above UD 0 (distance h_min, elevation 90°) and UD 1 moved onto UD 0 (co-located)."""
    cfg = load_config(
        overrides=[*EXTREMES[extreme], f"beamforming.method={method}", "scene.duration=12"]
    )
    sim = Simulator(cfg, make_streams(3, 2))
    sim.reset()
    st_ = sim.state
    st_.q[:, 0, :2] = st_.ud[:, 0]
    st_.q[:, 0, 2] = cfg.scene.h_min
    if sim.K > 1:
        st_.ud[:, 1] = st_.ud[:, 0]
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        for t in range(sim.n_slots):
            action = (
                np.zeros((2, sim.action_layout.size))
                if t < 4
                else np.ones((2, sim.action_layout.size))
            )
            obs, reward, _, info = sim.step(action)
            assert np.all(np.isfinite(obs)) and np.all(np.isfinite(reward))
            assert np.all(np.isfinite(info["rate_mbps"]))
            assert np.all((info["satisfaction"] >= 0) & (info["satisfaction"] <= 1))
    assert math.isfinite(float(reward.sum()))


@pytest.mark.parametrize("extreme", list(EXTREMES), ids=list(EXTREMES))
def test_extreme_parameters_full_episode(extreme: str) -> None:
    assert_finite_episode(load_config(overrides=[*EXTREMES[extreme], "scene.duration=20"]), 0)


@pytest.mark.parametrize("scheme", ["fixed", "heuristic"])
@pytest.mark.parametrize("extreme", list(EXTREMES), ids=list(EXTREMES))
def test_controllers_write_finite_csvs_at_every_extreme(extreme, scheme, tmp_path) -> None:
    sch = get_scheme(scheme)
    cfg = sch.load_config(overrides=[*EXTREMES[extreme], "scene.duration=20"])
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        result = evaluate_controller(cfg, sch.controller(cfg), episodes=2)
    assert_finite_csvs(write_evaluation(result, cfg, tmp_path, scheme))


@pytest.mark.parametrize("scheme", ["proposed", "pure-ppo", "ddpg"])
@pytest.mark.parametrize("extreme", ["p_max 1e-6 W", "p_max 1e3 W", "N_r = 1", "100 UDs"], ids=str)
def test_learners_train_and_evaluate_finite_at_the_extremes(extreme, scheme, tmp_path) -> None:
    """A few PPO/DDPG updates at each extreme: the learning curve and the evaluation CSVs
    stay finite (rewards of O(100) penalties or 1e-12 rates must not poison training)."""
    from _helpers import TINY_TRAINING, set_args
    from typer.testing import CliRunner

    from uavsim.cli.main import app

    sets = [a for ov in EXTREMES[extreme] for a in ("--set", ov)]
    run = tmp_path / "run"
    res = CliRunner().invoke(
        app,
        ["train", "--scheme", scheme, "--preset", "smoke", "--steps", "40",
         *set_args({**TINY_TRAINING, "training.eval_episodes": 2}), *sets, "--out", str(run)],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    curve = pd.read_csv(run / "curve.csv")
    assert np.isfinite(curve.drop(columns=["wall_time_s"]).to_numpy(float)).all()
    assert_finite_csvs(run / "eval")


# ------------------------------------------------------------ input fuzz: only clean errors
KEYS = ["scene.n_uavs", "channel.p_max_dbm", "users.classes", "obstacles.cylinder_radius",
        "training.ppo.net_arch", "beamforming.capacity", "seed", "scene", "nope.deeper",
        "users.classes.0.lam", "channel", ""]  # fmt: skip
VALUES = st.one_of(
    st.text(max_size=12),
    st.integers(-(2**70), 2**70).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.sampled_from(["[", "{a: 1", "[1, 2, 3]", "{}", "null", "~", ".nan", "-.inf", "1e999",
                     "true", "!!python/object:os.system ls", "&a [*a]", "'", "0x1F", "1_000"]),
)  # fmt: skip


@settings(max_examples=EXAMPLES * 5)
@given(items=st.lists(st.tuples(st.sampled_from(KEYS), VALUES), max_size=3))
def test_fuzz_overrides_give_a_config_or_a_config_error(items) -> None:
    try:
        load_config(overrides=[f"{k}={v}" for k, v in items])
    except ConfigError as exc:
        assert str(exc) and "\n" not in str(exc).strip()


@settings(max_examples=EXAMPLES * 2, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(body=st.one_of(st.binary(max_size=200), st.text(max_size=200).map(str.encode)))
def test_fuzz_config_and_sweep_files_give_clean_errors(body: bytes, tmp_path) -> None:
    from uavsim.errors import UserError
    from uavsim.runner.sweep import load_sweep

    path = tmp_path / "fuzz.yaml"
    path.write_bytes(body)
    try:
        load_config([path])
    except ConfigError as exc:
        assert "\n" not in str(exc).strip()
    try:
        load_sweep(str(path))
    except (UserError, ConfigError) as exc:
        assert "\n" not in str(exc).strip()
