"""The paper's claims C1–C10 (SPEC §10), judged from result files only.

Each check returns a verdict — holds, fails or inconclusive (missing data, or effects
smaller than the seed-to-seed spread) — and the numbers behind it. The rules are fixed
here, before looking at any result, and documented in each function.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from uavsim.result_files import (
    find_runs,
    find_training_runs,
    read_curve,
    read_result_csv,
    read_result_json,
)

PAPER_BASELINES = ("pure-ppo", "ddpg", "fixed", "equal-bf")
HOLDS, FAILS, INCONCLUSIVE = "holds", "fails", "inconclusive"


@dataclass
class Claim:
    cid: str
    text: str
    verdict: str
    evidence: str


def _smooth(curve: pd.DataFrame, window: int = 10) -> pd.DataFrame:
    c = curve[["env_steps"]].copy()
    c["sat"] = curve["mean_satisfaction"].rolling(window, min_periods=1).mean()
    return c


def steps_to_converge(curve: pd.DataFrame, frac: float = 0.9) -> tuple[float, float]:
    """First step at which the smoothed curve covers ``frac`` of its rise from the first
    5 % to the last 10 % of training; also returns that rise."""
    c = _smooth(curve)
    n = len(c)
    s0 = c["sat"].iloc[: max(1, n // 20)].mean()
    s1 = c["sat"].iloc[-max(1, n // 10) :].mean()
    rise = s1 - s0
    reached = c["env_steps"][c["sat"] >= s0 + frac * rise]
    return (float(reached.iloc[0]) if len(reached) else float("nan")), float(rise)


def late_instability(curve: pd.DataFrame) -> float:
    """Std of the smoothed curve over the last 30 % of training."""
    c = _smooth(curve)
    return float(c["sat"].iloc[-max(2, int(0.3 * len(c))) :].std(ddof=0))


def c1_convergence(curves: dict[str, list[pd.DataFrame]]) -> Claim:
    """Holds if proposed's median convergence step < pure-ppo's and ddpg's late-training
    std is > 1.5× proposed's; inconclusive if a scheme is missing or if proposed or
    pure-ppo rose < 0.02 (a flat curve has no convergence step to compare)."""
    text = "proposed converges in fewer steps than pure-ppo; ddpg does not converge stably"
    if not all(curves.get(s) for s in ("proposed", "pure-ppo", "ddpg")):
        return Claim("C1", text, INCONCLUSIVE, "needs runs of proposed, pure-ppo and ddpg")
    conv = {s: [steps_to_converge(c) for c in curves[s]] for s in ("proposed", "pure-ppo")}
    med = {s: float(np.nanmedian([x for x, _ in v])) for s, v in conv.items()}
    rise = float(np.mean([r for _, r in conv["proposed"]]))
    rise_pp = float(np.mean([r for _, r in conv["pure-ppo"]]))
    inst = {
        s: float(np.mean([late_instability(c) for c in curves[s]])) for s in ("proposed", "ddpg")
    }
    ev = (
        f"steps to 90 % of the rise: proposed {med['proposed']:.0f}, pure-ppo "
        f"{med['pure-ppo']:.0f}; rise proposed {rise:+.3f}, pure-ppo {rise_pp:+.3f}; "
        f"late std ddpg {inst['ddpg']:.4f} vs proposed {inst['proposed']:.4f}"
    )
    if rise < 0.02 or rise_pp < 0.02:
        flat = "proposed" if rise < 0.02 else "pure-ppo"
        return Claim("C1", text, INCONCLUSIVE, ev + f" ({flat} barely learns: no step to compare)")
    ok = med["proposed"] < med["pure-ppo"] and inst["ddpg"] > 1.5 * inst["proposed"]
    return Claim("C1", text, HOLDS if ok else FAILS, ev)


def c2_seed_consistency(curves: dict[str, list[pd.DataFrame]]) -> Claim:
    """Holds if the final satisfaction of ≥ 3 proposed seeds spans ≤ 0.05."""
    text = "training seeds converge to a similar range"
    finals = [
        _smooth(c)["sat"].iloc[-max(1, len(c) // 10) :].mean() for c in curves.get("proposed", [])
    ]
    if len(finals) < 3:
        return Claim("C2", text, INCONCLUSIVE, f"{len(finals)} proposed seeds (need ≥ 3)")
    span = max(finals) - min(finals)
    ev = "final satisfaction per seed " + ", ".join(f"{f:.3f}" for f in finals)
    return Claim("C2", text, HOLDS if span <= 0.05 else FAILS, ev + f"; span {span:.3f}")


def _trend(df: pd.DataFrame, scheme: str) -> tuple[float, float, float, str]:
    """Spearman ρ of per-seed satisfaction vs x, first and last means, a summary string."""
    d = df[df["scheme"] == scheme]
    rho = float(stats.spearmanr(d["x"], d["mean_satisfaction"]).statistic) if len(d) > 2 else np.nan
    m = d.groupby("x")["mean_satisfaction"].mean()
    summary = ", ".join(f"{x:g}: {v:.3f}" for x, v in m.items())
    return rho, float(m.iloc[0]), float(m.iloc[-1]), summary


def trend_claim(cid: str, text: str, df: pd.DataFrame | None, sign: int) -> Claim:
    """Holds if proposed's Spearman ρ (satisfaction vs x, over every seed) has the claimed
    sign with |ρ| ≥ 0.5 and the end points differ by more than 0.02 in that direction."""
    if df is None or "proposed" not in set(df["scheme"]):
        return Claim(cid, text, INCONCLUSIVE, "sweep not run for proposed")
    rho, first, last, summary = _trend(df, "proposed")
    others = []
    for s in sorted(set(df["scheme"]) - {"proposed"}):
        r, *_ = _trend(df, s)
        others.append(f"{s} ρ={r:+.2f}")
    ev = f"proposed ρ={rho:+.2f} ({summary}); " + "; ".join(others)
    if np.isnan(rho):
        return Claim(cid, text, INCONCLUSIVE, ev)
    ok = sign * rho >= 0.5 and sign * (last - first) > 0.02
    weak = abs(rho) < 0.5 and abs(last - first) <= 0.02
    return Claim(cid, text, HOLDS if ok else (INCONCLUSIVE if weak else FAILS), ev)


def c4_small_k(df: pd.DataFrame | None) -> Claim:
    """Holds if at the smallest K every scheme of the paper (proposed and its four
    baselines) reaches ≥ 0.8 and the spread between them is smaller there than at the
    largest K. Schemes beyond the paper are listed but not judged."""
    text = "at small K all schemes are near-optimal"
    if df is None:
        return Claim("C4", text, INCONCLUSIVE, "ud-count sweep not run")
    m = df.groupby(["x", "scheme"])["mean_satisfaction"].mean().unstack()
    lo, hi = m.index.min(), m.index.max()
    paper = [s for s in ("proposed", *PAPER_BASELINES) if s in m.columns]
    row_lo, row_hi = m.loc[lo, paper], m.loc[hi, paper]
    spread_lo = float(row_lo.max() - row_lo.min())
    spread_hi = float(row_hi.max() - row_hi.min())
    ev = (
        f"K={lo:g}: "
        + ", ".join(f"{s} {v:.3f}" for s, v in row_lo.items())
        + f" (spread {spread_lo:.3f}); K={hi:g} spread {spread_hi:.3f}"
    )
    ok = float(row_lo.min()) >= 0.8 and spread_lo < spread_hi
    return Claim("C4", text, HOLDS if ok else FAILS, ev)


def c6_power_gain(df: pd.DataFrame | None) -> Claim:
    """Holds if proposed − mean(paper baselines) has Spearman ρ ≥ 0.5 against P_max."""
    text = "the proposed scheme's gain over the baselines grows with P_max"
    if df is None or "proposed" not in set(df["scheme"]):
        return Claim("C6", text, INCONCLUSIVE, "power sweep not run for proposed")
    m = df.groupby(["x", "scheme"])["mean_satisfaction"].mean().unstack()
    base = [s for s in PAPER_BASELINES if s in m.columns]
    if not base:
        return Claim("C6", text, INCONCLUSIVE, "no paper baseline in the power sweep")
    gain = m["proposed"] - m[base].mean(axis=1)
    rho = float(stats.spearmanr(gain.index, gain.to_numpy()).statistic) if len(gain) > 2 else np.nan
    ev = (
        "gain vs "
        + "/".join(base)
        + ": "
        + ", ".join(f"{x:g} dBm {g:+.3f}" for x, g in gain.items())
    )
    if np.isnan(rho):
        return Claim("C6", text, INCONCLUSIVE, ev)
    return Claim("C6", text, HOLDS if rho >= 0.5 else FAILS, ev + f"; ρ={rho:+.2f}")


def c9_dominance(sweeps: dict[str, pd.DataFrame], table: pd.DataFrame | None) -> Claim:
    """Counts sweep points (and the default scenario) where proposed's mean is ≥ each paper
    baseline's mean minus the 95 % CI of the difference; holds only if it is at all."""
    text = "proposed ≥ every baseline at every sweep point"
    wins = total = 0
    losses: list[str] = []
    for name, df in sweeps.items():
        for x, g in df.groupby("x"):
            p = g[g["scheme"] == "proposed"]["mean_satisfaction"].to_numpy()
            if not len(p):
                continue
            for b in PAPER_BASELINES:
                v = g[g["scheme"] == b]["mean_satisfaction"].to_numpy()
                if not len(v):
                    continue
                total += 1
                diff = p.mean() - v.mean()
                se = np.sqrt(p.var(ddof=1) / len(p) if len(p) > 1 else 0.0) + (
                    np.sqrt(v.var(ddof=1) / len(v)) if len(v) > 1 else 0.0
                )
                if diff >= -1.96 * se:
                    wins += 1
                else:
                    losses.append(f"{name} x={x:g} vs {b} ({diff:+.3f})")
    extra = ""
    if table is not None:
        t = table.set_index("scheme")["mean_satisfaction"]
        beyond = [
            s
            for s in ("heuristic", "proposed-sat", "proposed-shared")
            if s in t.index and "proposed" in t.index
        ]
        extra = "; default scenario, beyond the paper: " + ", ".join(
            f"{s} {t[s]:.3f} vs proposed {t['proposed']:.3f}" for s in beyond
        )
    if total == 0:
        return Claim("C9", text, INCONCLUSIVE, "no sweep points with proposed and a baseline")
    ev = f"proposed not worse at {wins}/{total} (point, baseline) pairs"
    if losses:
        ev += "; worse at " + "; ".join(losses[:8]) + (" …" if len(losses) > 8 else "")
    return Claim("C9", text, HOLDS if wins == total else FAILS, ev + extra)


def approach_ratio(run_dir: Path) -> float:
    """Mean over recorded episodes of (distance from the nearest live UAV to each
    UD-holding obstacle in the last half of the episode) / (that distance at slot 1)."""
    fix = f"rerun `uavsim evaluate {run_dir}`"
    traj = read_result_csv(run_dir / "eval" / "trajectory.csv", ["episode", "x", "y"], fix)
    lay = read_result_json(run_dir / "eval" / "layout.json", fix)
    holders = sorted({o for o in lay["ud_obstacle"] if o >= 0})
    shapes = [("c", c) for c in lay["cylinders"]] + [("r", r) for r in lay["rects"]]
    ratios = []
    for _, ep in traj.groupby("episode"):

        def dist(frame: pd.DataFrame) -> float:
            out = []
            for o in holders:
                kind, s = shapes[o]
                dx, dy = frame["x"] - s[0], frame["y"] - s[1]
                if kind == "c":
                    d = np.maximum(np.hypot(dx, dy) - s[2], 0)
                else:
                    d = np.hypot(np.maximum(abs(dx) - s[2], 0), np.maximum(abs(dy) - s[3], 0))
                out.append(float(np.min(d)))
            return float(np.mean(out)) if out else np.nan

        first = ep[ep["slot"] == ep["slot"].min()]
        late = ep[ep["slot"] > ep["slot"].max() / 2]
        late_d = np.mean([dist(f) for _, f in late[~late["failed"]].groupby("slot")])
        ratios.append(late_d / max(dist(first), 1.0))
    return float(np.mean(ratios)) if ratios else float("nan")


def c10_obstacles(table: pd.DataFrame | None, runs_root: Path) -> Claim:
    """Holds if proposed has < 1 obstacle violation per episode in evaluation and its UAVs
    end closer to UD-holding obstacles than they start (approach ratio < 1)."""
    text = "trained UAVs avoid obstacles and approach obstacles that hold UDs"
    if table is None or "proposed" not in set(table["scheme"]):
        return Claim("C10", text, INCONCLUSIVE, "no evaluated proposed run")
    rows = table.set_index("scheme")

    def evidence(scheme: str) -> tuple[float, float, str]:
        row = rows.loc[scheme]
        runs = [r.path for r in find_runs(runs_root, (scheme,))] if runs_root.is_dir() else []
        ratio = float(np.nanmean([approach_ratio(r) for r in runs])) if runs else float("nan")
        ev = (
            f"obstacle violations {row['viol_obstacle']:.2f} per episode (boundary "
            f"{row['viol_boundary']:.2f}, collision {row['viol_collision']:.2f}); approach "
            f"ratio {ratio:.2f} (late / initial distance to UD-holding obstacles)"
        )
        return float(row["viol_obstacle"]), ratio, ev

    viol, ratio, ev = evidence("proposed")
    if "proposed-shared" in rows.index:
        ev += "; beyond the paper, proposed-shared: " + evidence("proposed-shared")[2]
    ok = viol < 1.0 and ratio < 1.0
    return Claim("C10", text, HOLDS if ok else FAILS, ev)


def judge_all(results: Path) -> list[Claim]:
    """Every claim from ``results`` (runs/, evaluation.csv, sweeps/*.csv)."""

    curves: dict[str, list[pd.DataFrame]] = {}
    runs_root = results / "runs"
    if runs_root.is_dir():
        for r in find_training_runs(runs_root):
            curves.setdefault(r.scheme, []).append(read_curve(r))
    evaluation = results / "evaluation.csv"
    table = read_result_csv(evaluation, ["scheme"]) if evaluation.is_file() else None
    sweeps = {}
    for name in ("uav-count", "ud-count", "antennas", "power", "obstacle-height", "rect-count"):
        p = results / "sweeps" / f"{name}.csv"
        if p.is_file():
            df = read_result_csv(p, ["x", "scheme", "seed", "mean_satisfaction"])
            if not df.empty:
                sweeps[name] = df
    return [
        c1_convergence(curves),
        c2_seed_consistency(curves),
        trend_claim("C3", "satisfaction rises with N", sweeps.get("uav-count"), +1),
        c4_small_k(sweeps.get("ud-count")),
        trend_claim("C5", "satisfaction rises with N_r", sweeps.get("antennas"), +1),
        c6_power_gain(sweeps.get("power")),
        trend_claim("C7", "satisfaction falls with H_obs", sweeps.get("obstacle-height"), -1),
        trend_claim("C8", "satisfaction falls with J", sweeps.get("rect-count"), -1),
        c9_dominance(sweeps, table),
        c10_obstacles(table, runs_root),
    ]


def claims_markdown(claims: list[Claim], preset: str) -> str:
    lines = [
        f"# The paper's claims, tested ({preset} preset)",
        "",
        "Generated by `uavsim reproduce --preset " + preset + "` from the result files in this "
        "folder; rules in `uavsim/runner/claims.py`. *inconclusive* means missing data or "
        "an effect within the seed-to-seed spread.",
        "",
        "| claim | verdict | evidence |",
        "|---|---|---|",
    ]
    for c in claims:
        lines.append(f"| **{c.cid}** {c.text} | {c.verdict} | {c.evidence} |")
    return "\n".join(lines) + "\n"
