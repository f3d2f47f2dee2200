"""The ``heuristic`` scheme: a strong, honest, learning-free baseline (docs/model.md §8.8).

If it does not beat ``fixed``, or breaks the constraints, the heuristic is broken and
"beats heuristic" would mean nothing."""

from __future__ import annotations

import numpy as np
import pytest

from uavsim.config import Config
from uavsim.config.loader import build_config, config_to_dict, deep_merge
from uavsim.physics.energy import energy_optimal_speed
from uavsim.runner.evaluation import eval_streams, evaluate_controller
from uavsim.schemes import get_scheme
from uavsim.schemes.heuristic import HeuristicController, HeuristicParams, capacity_kmeans
from uavsim.sim.simulator import Simulator

EPISODES = 4


def _configure(name: str, patch: dict | None = None) -> Config:
    data = config_to_dict(Config())
    if patch:
        data = deep_merge(data, patch)
    return get_scheme(name).configure(build_config(data))


def _rollout(
    cfg: Config, episodes: int, params: HeuristicParams | None = None
) -> dict[str, np.ndarray]:
    """Run the heuristic, recording violations, finiteness and the speeds of UAVs that
    are circling their hover point (the controller's orbit phase)."""
    sim = Simulator(cfg, eval_streams(episodes))
    ctrl = HeuristicController(cfg, params)
    ctrl.reset(sim)
    obs = sim.reset()
    viol = {k: 0 for k in ("boundary", "obstacle", "collision")}
    orbit_speeds: list[np.ndarray] = []
    finite = True
    sat = np.zeros(sim.B)
    untouched = True
    for _ in range(sim.n_slots):
        before = [repr(r.bit_generator.state) for r in sim.rngs]
        action = ctrl.act(obs, sim)
        # honest: the controller never draws from the simulator's streams (the fading)
        untouched &= before == [repr(r.bit_generator.state) for r in sim.rngs]
        finite &= bool(np.all(np.isfinite(action)) and np.all(np.abs(action) <= 1.0))
        orbiting = ctrl.orbiting.copy() & ~sim.state.failed
        obs, reward, _, info = sim.step(action)
        finite &= bool(np.all(np.isfinite(obs)) and np.all(np.isfinite(reward)))
        for k in viol:
            viol[k] += int(info["violations"][k].sum())
        orbit_speeds.append(info["speed"][orbiting])
        sat += info["satisfaction"].mean(-1)
    return {
        **viol,
        "orbit_speed": np.concatenate(orbit_speeds),
        "finite": finite,
        "untouched": untouched,
        "failed": sim.state.failed.sum(),
        "sat": sat / sim.n_slots,
    }


@pytest.fixture(scope="module")
def default_rollout() -> dict[str, np.ndarray]:
    return _rollout(_configure("heuristic"), EPISODES)


def test_scheme_is_registered_with_gain_association():
    scheme = get_scheme("heuristic")
    assert not scheme.learns
    cfg = scheme.configure(Config())
    assert cfg.action.association == "gain"
    assert cfg.beamforming.method == "zf-wf"
    assert cfg.action.motion


def test_no_violations_and_no_failures(default_rollout):
    r = default_rollout
    assert r["finite"]
    assert r["untouched"]
    assert r["boundary"] == 0
    assert r["obstacle"] == 0
    assert r["collision"] == 0
    assert r["failed"] == 0  # circling at v* outlasts the 200 s episode


def test_circles_at_energy_optimal_speed(default_rollout):
    speeds = default_rollout["orbit_speed"]
    assert len(speeds) > 0.6 * EPISODES * 3 * 200  # most UAV-slots are spent circling
    v_star = energy_optimal_speed()
    assert np.mean(speeds) == pytest.approx(v_star, abs=0.3)
    assert np.percentile(np.abs(speeds - v_star), 90) < 0.5  # steady, not just on average


def test_beats_fixed(default_rollout):
    # the rollout ran on the same evaluation streams (common random numbers)
    fixed = get_scheme("fixed")
    fixed_cfg = fixed.configure(Config())
    base = evaluate_controller(fixed_cfg, fixed.controller(fixed_cfg), EPISODES).metrics
    heur = default_rollout["sat"]
    assert heur.mean() > base["mean_satisfaction"].mean() + 0.2  # measured 0.86 vs 0.40
    assert np.all(heur > base["mean_satisfaction"].values)  # every single episode


@pytest.mark.parametrize(
    "patch",
    [
        {"scene": {"n_uavs": 1}, "users": {"n_users": 5}},
        {"obstacles": {"n_cylinders": 0, "n_rectangles": 0}, "users": {"indoor_fraction": 0}},
        {"obstacles": {"n_rectangles": 8}},
        {"scene": {"n_uavs": 6}},
    ],
    ids=["N1-K5", "no-obstacles", "J8", "N6"],
)
def test_odd_configs_run_clean(patch):
    patch = deep_merge(patch, {"scene": {"duration": 60.0}})
    # a lighter planner keeps this fast; the code paths are the same
    r = _rollout(_configure("heuristic", patch), 2, HeuristicParams(mc_top=8, ascent_sweeps=1))
    assert r["finite"]
    assert r["boundary"] == 0
    assert r["obstacle"] == 0
    assert r["collision"] == 0
    assert np.all(r["sat"] > 0)


def test_capacity_kmeans_respects_capacity():
    rng = np.random.default_rng(0)
    xy = np.concatenate([rng.normal(100, 10, (20, 2)), rng.normal(400, 10, (4, 2))])
    centres, labels = capacity_kmeans(xy, np.ones(len(xy)), 3, 9, seed=1, iters=10)
    assert centres.shape == (3, 2)
    assert np.all(labels >= 0)
    assert np.bincount(labels, minlength=3).max() <= 9


def test_flies_the_same_in_every_motion_mode():
    """The heuristic turns its commanded velocities into actions of the configured motion
    mode: velocity commands fly the same trajectory as its accelerations (the same
    satisfaction to the last digit kept), and the cruise commands stay within 0.01 of it,
    its orbits at V* fitting the cruise envelope, with no violation and no failure."""
    fast = HeuristicParams(mc_top=8, ascent_sweeps=1)
    base = _rollout(_configure("heuristic"), 2, fast)
    for mode, tol in (("velocity", 1e-9), ("cruise", 0.01)):
        r = _rollout(_configure("heuristic", {"action": {"motion_mode": mode}}), 2, fast)
        assert r["finite"] and r["failed"] == 0
        assert r["boundary"] == r["obstacle"] == r["collision"] == 0
        np.testing.assert_allclose(r["sat"], base["sat"], atol=tol)


def test_the_heuristics_tuning_is_a_config_section(tmp_path) -> None:
    """``--set heuristic.KEY=V`` reaches the controller, is recorded in the run's
    config.yaml, and is validated like every other key."""
    import pytest
    import yaml
    from typer.testing import CliRunner

    from uavsim.cli.main import app
    from uavsim.config import ConfigError, load_config

    cfg = load_config([], ["heuristic.orbit_radius=25", "heuristic.mc_top=0"])
    controller = HeuristicController(cfg)
    assert controller.p.orbit_radius == 25.0 and controller.p.mc_top == 0
    assert HeuristicController(load_config()).p.orbit_radius == pytest.approx(20.0)
    with pytest.raises(ConfigError, match=r"heuristic\.mc_top"):
        load_config([], ["heuristic.mc_top=-1"])
    out = tmp_path / "run"
    args = ["evaluate", "heuristic", "--preset", "smoke", "--episodes", "1", "--out", str(out)]
    res = CliRunner().invoke(app, [*args, "--set", "heuristic.orbit_radius=25"])
    assert res.exit_code == 0, res.output
    assert yaml.safe_load((out / "config.yaml").read_text())["heuristic"]["orbit_radius"] == 25.0


def test_rematch_gives_a_uav_the_hover_point_of_where_it_is_now() -> None:
    """``heuristic.rematch``: two UAVs that swap places swap hover points at the next
    slot; without it, each keeps the point matched to its start."""
    from uavsim.config import load_config
    from uavsim.sim.simulator import Simulator, make_streams

    for rematch in (False, True):
        cfg = load_config([], [f"heuristic.rematch={str(rematch).lower()}", "heuristic.mc_top=0"])
        sim = Simulator(cfg, make_streams(3, 1))
        obs = sim.reset()
        controller = HeuristicController(cfg)
        controller.reset(sim)
        obs, *_ = sim.step(controller.act(obs, sim))
        before = controller.hover.copy()
        sim.state.q[0, [0, 1]] = sim.state.q[0, [1, 0]]
        controller.act(obs, sim)
        swapped = before[0, [1, 0, 2]]
        assert np.array_equal(controller.hover[0], swapped if rematch else before[0])
