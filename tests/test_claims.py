"""Claim rules on synthetic result tables with known answers."""

from __future__ import annotations

import pandas as pd

from uavsim.runner.claims import (
    FAILS,
    HOLDS,
    INCONCLUSIVE,
    c2_seed_consistency,
    c9_dominance,
    steps_to_converge,
    trend_claim,
)


def sweep(values: dict[str, list[float]], xs=(1, 2, 3), seeds=(0, 1)) -> pd.DataFrame:
    rows = []
    for scheme, ys in values.items():
        for x, y in zip(xs, ys, strict=True):
            for s in seeds:
                rows.append(
                    {"x": x, "scheme": scheme, "seed": s, "mean_satisfaction": y + 0.001 * s}
                )
    return pd.DataFrame(rows)


def test_trend_claim_verdicts() -> None:
    rising = sweep({"proposed": [0.3, 0.5, 0.7], "fixed": [0.2, 0.2, 0.2]})
    assert trend_claim("C3", "rises", rising, +1).verdict == HOLDS
    assert trend_claim("C7", "falls", rising, -1).verdict == FAILS
    flat = sweep({"proposed": [0.5, 0.5, 0.5]})
    assert trend_claim("C3", "rises", flat, +1).verdict == INCONCLUSIVE
    assert trend_claim("C3", "rises", None, +1).verdict == INCONCLUSIVE


def test_dominance_counts_every_point_and_baseline() -> None:
    df = sweep({"proposed": [0.5, 0.5, 0.5], "fixed": [0.4, 0.6, 0.4], "ddpg": [0.1, 0.1, 0.1]})
    claim = c9_dominance({"uav-count": df}, None)
    assert claim.verdict == FAILS
    assert "5/6" in claim.evidence and "x=2 vs fixed" in claim.evidence
    df = sweep({"proposed": [0.5, 0.5, 0.5], "fixed": [0.4, 0.4, 0.4]})
    assert c9_dominance({"uav-count": df}, None).verdict == HOLDS


def curve(values: list[float]) -> pd.DataFrame:
    return pd.DataFrame(
        {"env_steps": [1000 * (i + 1) for i in range(len(values))], "mean_satisfaction": values}
    )


def test_convergence_step_and_seed_spread() -> None:
    step, rise = steps_to_converge(curve([0.1] * 20 + [0.5] * 80))
    assert 20_000 <= step <= 30_000 and abs(rise - 0.4) < 1e-9
    same = {"proposed": [curve([0.5] * 50), curve([0.51] * 50), curve([0.52] * 50)]}
    assert c2_seed_consistency(same).verdict == HOLDS
    apart = {"proposed": [curve([0.3] * 50), curve([0.5] * 50), curve([0.7] * 50)]}
    assert c2_seed_consistency(apart).verdict == FAILS
    assert c2_seed_consistency({"proposed": same["proposed"][:2]}).verdict == INCONCLUSIVE
