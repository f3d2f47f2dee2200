"""metrics.csv by hand: the per-episode evaluation metrics of a scheme whose answer is
known in closed form (``fixed``: every UAV hovers where it starts)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from uavsim.runner.evaluation import evaluate_controller
from uavsim.schemes import get_scheme

P_HOVER_W = 59.03 + 79.07  # P(0) = P0 + Pi (energy.py's rotary-wing defaults)


def _fixed_metrics(overrides: list[str]):
    scheme = get_scheme("fixed")
    cfg = scheme.load_config(overrides=["scene.duration=20", *overrides])
    return cfg, evaluate_controller(cfg, scheme.controller(cfg), 2).metrics


def test_hovering_uavs_serve_everyone_spend_hover_power_and_keep_their_distance():
    cfg, m = _fixed_metrics(["energy.battery_j=1e9"])
    N, T, dt = cfg.scene.n_uavs, cfg.scene.n_slots, cfg.scene.dt
    assert T == 20 and cfg.users.n_users <= N * 16  # capacity for every UD
    np.testing.assert_allclose(m["served_fraction"], 1.0)
    np.testing.assert_allclose(m["energy_used_j"], N * T * P_HOVER_W * dt, rtol=1e-9)  # 1e9 − E
    assert (m["uav_failures"] == 0).all() and m["first_failure_slot"].isna().all()
    assert (m["reassociations"] >= 0).all()
    # nobody moves: the holders' distance in the last half is the first slot's
    np.testing.assert_allclose(m["approach_late_m"], m["approach_start_m"], rtol=1e-12)
    start = m["approach_start_m"].to_numpy()
    np.testing.assert_allclose(m["approach_ratio"], start / np.maximum(start, 1.0))
    assert (start > 1.0).any()  # so the ratio is 1 there, not 0/1
    assert m["mean_satisfaction"].between(0.0, 1.0).all()


def test_the_first_failure_is_the_slot_the_hover_power_empties_the_battery():
    battery = 2000.0  # J: 2000 / 138.1 W = 14.5 slots of hover
    _, m = _fixed_metrics([f"energy.battery_j={battery}"])
    assert (m["first_failure_slot"] == math.ceil(battery / P_HOVER_W)).all()  # slot 15
    assert (m["uav_failures"] == 3).all()
    np.testing.assert_allclose(m["energy_used_j"], 3 * battery)  # every battery emptied
    # every UD is served until the batteries empty; a UAV that fails in a slot serves
    # no one in it (docs/model.md §8.3), so slots 1–14 of 20
    assert m["served_fraction"].to_numpy() == pytest.approx(14 / 20)


def test_holder_gap_and_approach_ratio_by_hand():
    """A cylinder (0, 0, R 10) and a square (100, 0, half-sides 10), each holding a UD;
    UAVs at (30, 0) and (100, 50): the nearest live UAV is 20 m from the cylinder and
    40 m from the square (mean 30 m); with the second UAV failed, 20 and 60 m."""
    from types import SimpleNamespace

    from uavsim.runner.evaluation import approach_columns, holder_gap

    st = SimpleNamespace(
        q=np.array([[[30.0, 0.0, 110.0], [100.0, 50.0, 110.0]]] * 2),
        failed=np.array([[False, False], [False, True]]),
        cylinders=np.array([[[0.0, 0.0, 10.0]]] * 2),
        rects=np.array([[[100.0, 0.0, 10.0, 10.0]]] * 2),
        ud_obstacle=np.array([[0, 1, -1]] * 2),  # UD 0 in the cylinder, UD 1 in the square
    )
    np.testing.assert_allclose(holder_gap(st), [30.0, 40.0])
    st.ud_obstacle = np.array([[-1, 1, -1], [-1, -1, -1]])  # only the square; then no holder
    np.testing.assert_allclose(holder_gap(st), [40.0, np.nan])
    cols = approach_columns(np.array([10.0, 0.5]), np.array([[5.0, 5.0], [1.0, 3.0]]))
    np.testing.assert_allclose(cols["approach_late_m"], [5.0, 2.0])
    np.testing.assert_allclose(cols["approach_ratio"], [0.5, 2.0])  # late / max(start, 1 m)


def test_summary_json_is_standard_json_with_null_for_metrics_that_do_not_apply(tmp_path):
    """No failure in any episode: first_failure_slot is null, not NaN (which JSON lacks)."""
    import json

    from uavsim.runner.evaluation import write_evaluation

    scheme = get_scheme("fixed")
    cfg = scheme.load_config(overrides=["scene.duration=5", "energy.battery_j=1e9"])
    res = evaluate_controller(cfg, scheme.controller(cfg), 2)
    text = (write_evaluation(res, cfg, tmp_path, "fixed") / "summary.json").read_text()

    def reject(name: str):
        raise AssertionError(f"non-standard JSON constant {name}")

    summary = json.loads(text, parse_constant=reject)
    assert summary["first_failure_slot"] is None and summary["uav_failures"] == 0.0
