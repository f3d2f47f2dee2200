"""Claim rules on synthetic per-episode data: each rule gives each of its three verdicts."""

from __future__ import annotations

import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from uavsim.analysis.claims import (
    BOTH,
    C10_LIMIT,
    FAILS,
    HOLDS,
    INCONCLUSIVE,
    LEARNED,
    SYSTEM,
    UNDECIDED,
    c1_convergence,
    c2_seed_consistency,
    c4_small_k,
    c6_power_gain,
    c9_dominance,
    c10_obstacles,
    claims_csv,
    claims_markdown,
    judge_all,
    steps_to_converge,
    trend_claim,
)
from uavsim.runner.evaluation import holder_gap

REPO = Path(__file__).resolve().parents[1]


def episodes(
    means: dict[str, list[float]],
    xs=(1, 2, 3, 4, 5),
    seeds=(0, 1, 2),
    n_episodes=10,
    noise=0.005,
    metric="mean_satisfaction",
    tag="",
) -> pd.DataFrame:
    """Per-episode rows: scheme at x has mean ``means[scheme][i]`` plus normal noise, the
    same episode effect for every scheme (common random numbers)."""
    rng = np.random.default_rng(0)
    ep_effect = 0.02 * rng.standard_normal(n_episodes)
    rows = []
    for scheme, ys in means.items():
        for x, y in zip(xs, ys, strict=True):
            for s in seeds:
                seed_effect = noise * rng.standard_normal()
                for j in range(n_episodes):
                    value = y + ep_effect[j] + seed_effect + noise * rng.standard_normal()
                    rows.append(
                        {
                            "x": x,
                            "scheme": scheme,
                            "seed": s,
                            "config_hash": f"{tag}{scheme}-{x}-{s}",
                            "episode": j,
                            metric: value,
                        }
                    )
    return pd.DataFrame(rows)


def line(start: float, step: float, n: int = 5) -> list[float]:
    return [start + step * i for i in range(n)]


def test_trend_rule_gives_each_verdict() -> None:
    rising = episodes({"proposed": line(0.3, 0.05), "fixed": [0.2] * 5})
    assert trend_claim("C3", "rises", rising, +1).verdict == HOLDS
    assert trend_claim("C7", "falls", rising, -1).verdict == FAILS
    flat = episodes({"proposed": [0.5] * 5}, noise=0.001)
    assert trend_claim("C3", "rises", flat, +1).verdict == FAILS  # surely short of 0.02
    at_threshold = episodes({"proposed": line(0.5, 0.005)}, noise=0.03)  # change 0.02
    claim = trend_claim("C3", "rises", at_threshold, +1)
    assert claim.verdict == INCONCLUSIVE and "fitted change" in claim.evidence
    # the data cannot decide: 3 points, 1 seed of a learned scheme, no sweep
    three = episodes({"proposed": [0.3, 0.5, 0.7]}, xs=(1, 3, 5))
    assert trend_claim("C3", "rises", three, +1).verdict == INCONCLUSIVE
    one_seed = episodes({"proposed": line(0.3, 0.05)}, seeds=(0,))
    claim = trend_claim("C3", "rises", one_seed, +1)
    assert claim.verdict == INCONCLUSIVE and "too few seeds: proposed 1" in claim.evidence
    assert trend_claim("C3", "rises", None, +1).verdict == INCONCLUSIVE


def test_small_k_rule_gives_each_verdict() -> None:
    paper = ("proposed", "pure-ppo", "ddpg", "fixed", "equal-bf")
    xs = (10, 30)

    def sweep(at_small_k: dict[str, float], **kw) -> pd.DataFrame:
        return episodes({s: [at_small_k.get(s, 0.9), 0.4] for s in paper}, xs=xs, **kw)

    assert c4_small_k(sweep({})).verdict == HOLDS
    claim = c4_small_k(sweep({"fixed": 0.5}))
    assert claim.verdict == FAILS and "fixed 0.5" in claim.evidence
    assert c4_small_k(sweep({"ddpg": 0.8}, noise=0.03)).verdict == INCONCLUSIVE
    # a learned scheme below 0.8 with one seed cannot fail the claim; a controller can
    assert c4_small_k(sweep({"ddpg": 0.5}, seeds=(0,))).verdict == INCONCLUSIVE


def judged(evidence: str, scheme: str) -> tuple[float, str]:
    """(fitted change, verdict) of ``scheme`` as the evidence of a claim reports them."""
    pattern = rf"(?:^|; |, ){re.escape(scheme)} ([+-]\d\.\d+) \[[^\]]*\](?: (\w+))?"
    m = re.search(pattern, evidence)
    assert m, f"{scheme} not judged in: {evidence}"
    return float(m.group(1)), m.group(2) or ""


def test_a_trend_random_shares_is_system_level_and_one_it_lacks_is_learned() -> None:
    """The label of a trend that holds for proposed: system-level when random meets the
    same rule, learned when proposed − random (a paired fit) lies above 0, else undecided."""
    shared = episodes({"proposed": line(0.3, 0.05), "random": line(0.3, 0.05)})
    claim = trend_claim("C3", "rises", shared, +1)
    assert (claim.verdict, claim.label) == (HOLDS, SYSTEM)
    assert claim.shown == "holds (system-level)"
    assert judged(claim.evidence, "random") == (pytest.approx(0.2, abs=0.01), HOLDS)
    lacking = episodes({"proposed": line(0.3, 0.05), "random": [0.3] * 5})
    claim = trend_claim("C3", "rises", lacking, +1)
    assert (claim.verdict, claim.label) == (HOLDS, LEARNED)
    assert judged(claim.evidence, "random") == (pytest.approx(0.0, abs=0.01), FAILS)
    assert judged(claim.evidence, "proposed − random (paired)")[0] == pytest.approx(0.2, abs=0.01)
    # random shares the trend and proposed's is steeper by a paired interval: both labels
    steeper = episodes({"proposed": line(0.3, 0.08), "random": line(0.3, 0.04)})
    assert trend_claim("C3", "rises", steeper, +1).label == BOTH
    # falling trends are signed like the claim: random falling too → system-level
    falls = episodes({"proposed": line(0.6, -0.05), "random": line(0.5, -0.05)})
    assert trend_claim("C8", "falls", falls, -1).label == SYSTEM
    falls = episodes({"proposed": line(0.6, -0.05), "random": line(0.5, 0.0)})
    assert trend_claim("C8", "falls", falls, -1).label == LEARNED
    # random at 3 of the 5 points: its trend is inconclusive and no paired fit exists
    part = episodes({"proposed": line(0.3, 0.05), "random": line(0.3, 0.05)})
    part = part[(part["scheme"] == "proposed") | part["x"].isin((1, 3, 5))]
    claim = trend_claim("C3", "rises", part, +1)
    assert (claim.verdict, claim.label) == (HOLDS, UNDECIDED)
    assert judged(claim.evidence, "random")[1] == INCONCLUSIVE
    assert "inconclusive (3 points)" in claim.evidence
    # no random in the sweep: undecided; a verdict that does not hold carries no label
    alone = episodes({"proposed": line(0.3, 0.05), "heuristic-sat": line(0.3, 0.05)})
    claim = trend_claim("C3", "rises", alone, +1)
    assert claim.label == UNDECIDED and "random not in the sweep" in claim.evidence
    assert judged(claim.evidence, "heuristic-sat")[1] == HOLDS
    flat = episodes({"proposed": [0.5] * 5, "random": [0.5] * 5}, noise=0.001)
    assert trend_claim("C3", "rises", flat, +1).shown == FAILS


def test_power_gain_is_labelled_against_randoms_gain_over_the_same_baselines() -> None:
    xs = (20, 25, 30, 35, 40)
    means = {"proposed": line(0.3, 0.1), "fixed": line(0.2, 0.05), "heuristic": line(0.2, 0.1)}
    shared = episodes({**means, "random": line(0.2, 0.1)}, xs=xs)
    claim = c6_power_gain(shared)
    assert (claim.verdict, claim.label) == (HOLDS, SYSTEM)
    assert judged(claim.evidence, "random's gain") == (pytest.approx(0.2, abs=0.02), HOLDS)
    assert judged(claim.evidence, "heuristic's gain")[1] == HOLDS
    lacking = episodes({**means, "random": line(0.2, 0.05)}, xs=xs)
    claim = c6_power_gain(lacking)
    assert (claim.verdict, claim.label) == (HOLDS, LEARNED)
    assert judged(claim.evidence, "random's gain")[1] == FAILS  # as fixed: no gain
    assert judged(claim.evidence, "proposed − random (paired)")[0] == pytest.approx(0.2, abs=0.02)


def test_falling_satisfaction_is_judged_per_scheme() -> None:
    xs = (105, 115, 125, 135, 145)
    sweep = episodes(
        {
            "proposed": line(0.6, -0.05),
            "heuristic": line(0.5, -0.05),
            "fixed": line(0.4, 0.05),
            "random": [0.3] * 5,
            "ddpg": line(0.5, -0.05),
        },
        xs=xs,
    )
    ddpg_one_seed = sweep[(sweep["scheme"] != "ddpg") | (sweep["seed"] == 0)]
    claim = trend_claim("C7", "falls", ddpg_one_seed, -1, per_scheme=True)
    assert (claim.verdict, claim.label) == (HOLDS, LEARNED)
    verdicts = {s: judged(claim.evidence, s)[1] for s in ("heuristic", "fixed", "random", "ddpg")}
    assert verdicts == {"heuristic": HOLDS, "fixed": FAILS, "random": FAILS, "ddpg": INCONCLUSIVE}
    assert "proposed (" in claim.evidence and "proposed −" in claim.evidence


def test_small_k_ignores_a_scheme_with_too_few_seeds_both_ways() -> None:
    """A learned scheme with fewer than MIN_SEEDS seeds counts toward neither verdict:
    below the level it cannot make C4 fail, above it it cannot make C4 hold."""
    paper = ("proposed", "pure-ppo", "ddpg", "fixed", "equal-bf")

    def sweep(ddpg: float) -> pd.DataFrame:
        df = episodes({s: [ddpg if s == "ddpg" else 0.9, 0.4] for s in paper}, xs=(10, 30))
        return df[(df["scheme"] != "ddpg") | (df["seed"] == 0)]

    assert c4_small_k(sweep(0.5)).verdict == INCONCLUSIVE
    claim = c4_small_k(sweep(0.9))
    assert claim.verdict == INCONCLUSIVE and "ddpg 0.9" in claim.evidence
    assert "too few seeds" in claim.evidence
    full = episodes({s: [0.9, 0.4] for s in paper}, xs=(10, 30))
    assert c4_small_k(full).verdict == HOLDS


def test_whether_a_scheme_learns_comes_from_its_runs_manifests(tmp_path) -> None:
    """A run's manifest says whether its scheme learns (``algo``: null for a controller,
    absent: counted as learned), so a controller with one seed below the level fails C4
    while a learned scheme, or one no manifest speaks for, leaves it undecided."""
    from uavsim.analysis.episodes import manifest_learns, run_episodes

    paper = ("proposed", "pure-ppo", "ddpg", "fixed", "equal-bf")
    means = {s: [0.5 if s == "fixed" else 0.9, 0.4] for s in paper}
    df = episodes(means, xs=(10, 30), seeds=(0,))
    assert c4_small_k(df).verdict == INCONCLUSIVE  # no manifests: all count as learned
    assert c4_small_k(df.assign(learns=df["scheme"] != "fixed")).verdict == FAILS
    assert c4_small_k(df.assign(learns=True)).verdict == INCONCLUSIVE
    manifests = ({"algo": None}, {"algo": "cma"}, {})
    assert [manifest_learns(m) for m in manifests] == [False, True, True]
    run = tmp_path / "fixed-s0"
    (run / "eval").mkdir(parents=True)
    (run / "eval" / "metrics.csv").write_text("scheme,episode,mean_satisfaction\nfixed,0,0.5\n")
    (run / "manifest.json").write_text('{"scheme": "fixed", "seed": 0, "algo": null}')
    assert run_episodes(run)["learns"].tolist() == [False]


def test_power_gain_rule_gives_each_verdict() -> None:
    xs = (20, 25, 30, 35, 40)
    growing = episodes({"proposed": line(0.3, 0.1), "fixed": line(0.2, 0.05)}, xs=xs)
    assert c6_power_gain(growing).verdict == HOLDS  # gain 0.1 → 0.3
    constant = episodes({"proposed": line(0.3, 0.1), "fixed": line(0.2, 0.1)}, xs=xs)
    assert c6_power_gain(constant).verdict == FAILS
    small = episodes({"proposed": line(0.3, 0.105), "fixed": line(0.2, 0.1)}, xs=xs, noise=0.03)
    assert c6_power_gain(small).verdict == INCONCLUSIVE
    assert c6_power_gain(episodes({"proposed": line(0.3, 0.1)}, xs=xs)).verdict == INCONCLUSIVE


def test_dominance_counts_unique_pairs_and_the_default_scenario() -> None:
    xs = (1, 2, 3)
    ahead = episodes({"proposed": [0.5] * 3, "fixed": [0.4] * 3, "ddpg": [0.1] * 3}, xs=xs)
    claim = c9_dominance({"uav-count": ahead}, None)
    assert claim.verdict == HOLDS and "of 6 unique" in claim.evidence
    behind = episodes({"proposed": [0.5] * 3, "fixed": [0.4, 0.6, 0.4]}, xs=xs)
    claim = c9_dominance({"uav-count": behind}, None)
    assert claim.verdict == FAILS and "uav-count x=2 vs fixed" in claim.evidence
    tie = episodes({"proposed": [0.5] * 3, "fixed": [0.4, 0.5, 0.4]}, xs=xs)
    assert c9_dominance({"uav-count": tie}, None).verdict == INCONCLUSIVE
    # the same runs (config hashes) in two sweeps count once; the default scenario counts
    default = (
        ahead[ahead["x"] == 1]
        .drop(columns="x")
        .assign(config_hash=lambda d: "d" + d.seed.astype(str))
    )
    claim = c9_dominance({"uav-count": ahead, "ud-count": ahead}, default)
    assert "of 8 unique" in claim.evidence and "(6 repeated runs left out)" in claim.evidence
    one_seed = episodes({"proposed": [0.5] * 3, "fixed": [0.4] * 3}, xs=xs, seeds=(0,))
    assert c9_dominance({"uav-count": one_seed}, None).verdict == INCONCLUSIVE


def default_runs(viol: float, ratio: float, noise: float = 0.01, seeds=(0, 1, 2)) -> pd.DataFrame:
    v = episodes({"proposed": [viol]}, xs=(0,), seeds=seeds, noise=noise, metric="viol_obstacle")
    r = episodes({"proposed": [ratio]}, xs=(0,), seeds=seeds, noise=noise, metric="approach_ratio")
    d = v.assign(approach_ratio=r["approach_ratio"], viol_boundary=0.0, viol_collision=0.0)
    return d.drop(columns="x").assign(mean_satisfaction=0.5)


def test_obstacle_rule_gives_each_verdict() -> None:
    assert c10_obstacles(default_runs(0.0, 0.5)).verdict == HOLDS
    assert c10_obstacles(default_runs(5.0, 0.5)).verdict == FAILS
    assert c10_obstacles(default_runs(0.0, 1.5)).verdict == FAILS
    assert c10_obstacles(default_runs(0.0, 1.0, noise=0.1)).verdict == INCONCLUSIVE
    assert c10_obstacles(default_runs(0.0, 0.5, seeds=(0,))).verdict == INCONCLUSIVE
    old = default_runs(0.0, 0.5).drop(columns="approach_ratio")  # written before the column
    claim = c10_obstacles(old)
    assert claim.verdict == INCONCLUSIVE and "rerun the evaluation" in claim.evidence


def test_seed_consistency_rule_gives_each_verdict() -> None:
    def seeds(means: list[float], noise: float = 0.005) -> pd.DataFrame:
        frames = [
            episodes({"proposed": [m]}, xs=(0,), seeds=(s,), noise=noise).assign(seed=s)
            for s, m in enumerate(means)
        ]
        return pd.concat(frames).drop(columns="x")

    assert c2_seed_consistency(seeds([0.50, 0.51, 0.52])).verdict == HOLDS
    assert c2_seed_consistency(seeds([0.40, 0.50, 0.60])).verdict == FAILS
    assert c2_seed_consistency(seeds([0.50, 0.52, 0.55], noise=0.05)).verdict == INCONCLUSIVE
    assert c2_seed_consistency(seeds([0.50, 0.51])).verdict == INCONCLUSIVE


def curve(values, every: int = 1000) -> pd.DataFrame:
    return pd.DataFrame(
        {"env_steps": [every * (i + 1) for i in range(len(values))], "mean_satisfaction": values}
    )


def test_convergence_step_and_rule() -> None:
    step, rise = steps_to_converge(curve([0.1] * 20 + [0.5] * 80))
    assert 20_000 <= step <= 30_000 and abs(rise - 0.4) < 1e-9
    rng = np.random.default_rng(0)

    def runs(switch: int, wobble: float) -> list[pd.DataFrame]:
        return [
            curve(list(np.r_[[0.1] * (switch + s), [0.5] * (100 - switch - s)]
                       + wobble * rng.standard_normal(100)))
            for s in range(3)
        ]  # fmt: skip

    fast, slow, shaky = runs(10, 0.001), runs(50, 0.001), runs(10, 0.2)
    assert c1_convergence({"proposed": fast, "pure-ppo": slow, "ddpg": shaky}).verdict == HOLDS
    assert c1_convergence({"proposed": slow, "pure-ppo": fast, "ddpg": shaky}).verdict == FAILS
    flat = [curve([0.1] * 100)] * 3
    assert c1_convergence({"proposed": fast, "pure-ppo": flat, "ddpg": shaky}).verdict == (
        INCONCLUSIVE
    )


def test_convergence_is_timed_at_the_common_budget() -> None:
    """proposed is fast to its first plateau but, at twice pure-ppo's budget, climbs again;
    over its own budget its 90 % point is late (the old rule: fails), cut to the common
    budget it is early."""
    rng = np.random.default_rng(1)

    def runs(values: list[float], wobble: float = 0.001) -> list[pd.DataFrame]:
        return [curve(np.r_[values] + wobble * rng.standard_normal(len(values))) for _ in range(3)]

    proposed = runs([0.1] * 10 + [0.5] * 90 + list(np.linspace(0.5, 0.9, 100)))  # 200 K steps
    pure_ppo = runs([0.1] * 50 + [0.5] * 50)  # 100 K steps
    ddpg = runs([0.3] * 100, wobble=0.2)
    claim = c1_convergence({"proposed": proposed, "pure-ppo": pure_ppo, "ddpg": ddpg})
    assert claim.verdict == HOLDS
    assert "common budget 100,000 steps" in claim.evidence
    assert "cut at the smallest final budget" in claim.rule


def test_ddpg_instability_is_the_raw_late_std() -> None:
    """A short ddpg curve (15 rows) that wobbles ±0.02: smoothed by a window of 10 it is
    flat (the old rule: fails); its raw late std is 0.02."""
    rng = np.random.default_rng(2)
    steady = [
        curve(np.r_[[0.1] * 20, [0.5] * 180] + 0.001 * rng.standard_normal(200), every=1000)
        for _ in range(3)
    ]
    slow = [
        curve(np.r_[[0.1] * 120, [0.5] * 80] + 0.001 * rng.standard_normal(200)) for _ in range(3)
    ]
    ddpg = [
        curve(0.3 + 0.02 * np.resize([1.0, -1.0], 15) * (1 + 0.1 * s), every=12_800)
        for s in range(3)
    ]  # 192 K steps: the common budget
    claim = c1_convergence({"proposed": steady, "pure-ppo": slow, "ddpg": ddpg})
    assert claim.verdict == HOLDS
    assert "common budget 192,000 steps" in claim.evidence
    assert "raw late std ddpg 0.02" in claim.evidence


def test_obstacle_rule_counts_boundary_violations_against_a_near_zero_limit() -> None:
    assert C10_LIMIT <= 0.1
    assert c10_obstacles(default_runs(0.0, 0.5)).verdict == HOLDS
    half = c10_obstacles(default_runs(0.5, 0.5))  # 0.5 per episode: not "zero"
    assert half.verdict == FAILS
    outside = default_runs(0.0, 0.5).assign(viol_boundary=lambda d: 0.5 + d.viol_obstacle)
    claim = c10_obstacles(outside)  # no obstacle violation, but leaving the box
    assert claim.verdict == FAILS
    assert "boundary 0.50 [" in claim.evidence and "collision 0.00 [" in claim.evidence
    crash = default_runs(0.0, 0.5).assign(viol_collision=lambda d: 0.5 + d.viol_obstacle)
    assert c10_obstacles(crash).verdict == FAILS
    near = default_runs(0.1, 0.5, noise=0.1)  # spans the limit
    assert c10_obstacles(near).verdict == INCONCLUSIVE


def test_holder_gap_is_the_nearest_live_uav_distance_to_ud_holding_obstacles() -> None:
    st = SimpleNamespace(
        q=np.array([[[130.0, 100.0, 120.0], [100.0, 200.0, 120.0], [105.0, 100.0, 120.0]]]),
        failed=np.array([[False, False, True]]),  # the UAV inside the cylinder has failed
        cylinders=np.array([[[100.0, 100.0, 10.0]]]),
        rects=np.array([[[300.0, 300.0, 10.0, 10.0]]]),  # holds no UD
        ud_obstacle=np.array([[0, -1, 0]]),
    )
    assert holder_gap(st) == pytest.approx([20.0])
    st.failed[:] = False
    assert holder_gap(st) == pytest.approx([0.0])  # inside the footprint counts as 0
    st.ud_obstacle[:] = -1
    assert np.isnan(holder_gap(st)).all()


def test_claims_md_is_what_the_rules_give_on_the_committed_quick_results() -> None:
    """The committed claims.md regenerates byte for byte from the committed result files,
    and with 3 seeds × 5 points the paper's trends (C3, C5, C7, C8) are decided."""
    claims = judge_all(REPO / "results" / "quick")
    text = claims_markdown(claims, "quick")
    assert text == (REPO / "results" / "quick" / "claims.md").read_text()
    assert claims_csv(claims) == (REPO / "results" / "quick" / "claims.csv").read_text()
    verdicts = {c.cid: c.verdict for c in claims}
    assert INCONCLUSIVE not in [verdicts[c] for c in ("C3", "C5", "C7", "C8")]
    assert text.count("\n| **C") == 10 and "Welch–Satterthwaite" in text


def test_default_scenario_evidence_lists_every_scheme_beyond_the_paper() -> None:
    # any scheme outside the paper's five and random is reported, e.g. a plugin's
    xs = (1, 2, 3)
    ahead = episodes({"proposed": [0.5] * 3, "fixed": [0.4] * 3}, xs=xs)
    default = episodes(
        {"proposed": [0.5], "my-plugin": [0.7], "random": [0.3], "fixed": [0.4]}, xs=(0,)
    ).drop(columns="x")
    ev = c9_dominance({"uav-count": ahead}, default).evidence
    assert "my-plugin − proposed +0.200" in ev
    assert "random − proposed" not in ev and "fixed − proposed" not in ev


def test_obstacle_evidence_lists_trained_schemes_beyond_the_paper_only() -> None:
    d = default_runs(0.0, 0.5)
    other = d.assign(scheme="my-plugin")
    both = pd.concat([d, other, d.assign(scheme="heuristic")], ignore_index=True)
    claim = c10_obstacles(both, trained=frozenset({"proposed", "my-plugin"}))
    assert "beyond the paper, my-plugin (3 seeds)" in claim.evidence
    assert "heuristic" not in claim.evidence
    assert claim.verdict == HOLDS  # judged on proposed alone


def test_manifest_preset_reads_the_field_or_else_the_recorded_command() -> None:
    from uavsim.result_files import manifest_preset

    for manifest, preset in [
        ({"command": "uavsim reproduce --preset quick --part default"}, "quick"),
        ({"command": "uavsim sweep power -p paper --workers 2"}, "paper"),
        ({"command": "uavsim train --scheme proposed --preset=smoke"}, "smoke"),
        ({"preset": None, "command": "uavsim sweep power --preset quick"}, None),  # the field
        ({"preset": "smoke", "command": "uavsim sweep power"}, "smoke"),
        ({"command": "uavsim train --scheme proposed"}, None),
        ({}, None),
    ]:
        assert manifest_preset(manifest) == preset, manifest


def test_the_committed_results_name_their_preset() -> None:
    from uavsim.analysis.claims import results_presets

    assert results_presets(REPO / "results" / "quick") == ["quick"]


def _claims(results: Path):
    from typer.testing import CliRunner

    from uavsim.cli.main import app

    return CliRunner().invoke(app, ["claims", "--results", str(results)])


def test_claims_of_a_folder_without_results_is_an_error_and_writes_nothing(tmp_path) -> None:
    for made in ((), ("runs", "sweeps")):
        for sub in made:
            (tmp_path / sub).mkdir(exist_ok=True)
        before = sorted(tmp_path.rglob("*"))
        res = _claims(tmp_path)
        assert res.exit_code == 2 and len(res.output.strip().splitlines()) == 1, res.output
        assert res.output.startswith(f"error: no results in {tmp_path}")
        assert sorted(tmp_path.rglob("*")) == before  # no claims.md


def test_claims_md_is_headed_by_the_preset_its_files_came_from(tmp_path) -> None:
    """`uavsim claims` defaults to --preset quick; a folder of smoke runs (a one-point
    sweep, an evaluation) is headed "smoke", and one that adds a run made without a preset
    says the presets are mixed."""
    from typer.testing import CliRunner

    from uavsim.cli.main import app

    runner = CliRunner()
    res_dir = tmp_path / "res"
    sweep = tmp_path / "power.yaml"
    sweep.write_text("label: P\nkey: channel.p_max_dbm\nvalues: [30]\nschemes: [fixed]\n"
                     "seeds: [0]\n")  # fmt: skip
    fast = ["--set", "scene.duration=5"]
    args = ["sweep", str(sweep), "--preset", "smoke", "--results", str(res_dir), *fast]
    assert runner.invoke(app, [*args, "--workers", "1"]).exit_code == 0
    evaluate = ["evaluate", "heuristic", "--episodes", "1", *fast, "--out"]
    res = runner.invoke(app, [*evaluate, str(res_dir / "runs" / "heuristic-s0"), "-p", "smoke"])
    assert res.exit_code == 0, res.output
    res = _claims(res_dir)
    assert res.exit_code == 0, res.output
    head = (res_dir / "claims.md").read_text().splitlines()
    assert head[0] == "# The paper's claims, tested (smoke preset)"
    assert head[2].startswith("Generated by `uavsim reproduce --preset smoke` (or `uavsim claims`)")
    res = runner.invoke(app, [*evaluate, str(res_dir / "runs" / "fixed-s0")])  # no preset
    assert res.exit_code == 0, res.output
    assert _claims(res_dir).exit_code == 0
    head = (res_dir / "claims.md").read_text().splitlines()
    assert head[0] == "# The paper's claims, tested (mixed presets: smoke, none)"
    assert head[2].startswith("Generated by `uavsim claims` from the result files")
