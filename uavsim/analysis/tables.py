"""The evaluation table of the default scenario and the paired tables of sweeps and
studies, from per-episode evaluation results (:mod:`uavsim.analysis.episodes`).

``uavsim reproduce`` writes the first as ``evaluation.{csv,md}`` and
``evaluation_paired.csv``; a sweep writes ``NAME.paired.csv`` and a study of points
``NAME.points.csv`` (:mod:`uavsim.runner.sweep_run`).
"""

from __future__ import annotations

import pandas as pd

from uavsim.analysis.episodes import cells, common_episodes, learned, summarize
from uavsim.analysis.stats import (
    METHOD,
    MIN_SEEDS,
    difference_range,
    interval_text,
    paired_difference,
    score_matrix,
)

TABLE_COLUMNS = [
    "mean_satisfaction",
    "sat_low",
    "sat_medium",
    "sat_high",
    "served_fraction",
    "viol_boundary",
    "viol_obstacle",
    "viol_collision",
    "uav_failures",
    "first_failure_slot",
    "energy_used_j",
]


def evaluation_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scheme: the mean over seeds of each run's mean over the evaluation episodes,
    with its 95 % interval over seeds and episodes (:mod:`uavsim.analysis.stats`), and the
    std over all evaluation episodes of all seeds; best scheme first. ``episodes``: every
    run's episodes (:func:`uavsim.analysis.episodes.run_episodes`)."""
    g = episodes.groupby("scheme", sort=False)
    table = g[TABLE_COLUMNS].mean()
    ci = summarize(common_episodes(episodes), ["scheme"]).set_index("scheme")
    table.insert(1, "ci_low", ci["ci_low"])
    table.insert(2, "ci_high", ci["ci_high"])
    table.insert(3, "std_satisfaction", g["mean_satisfaction"].std(ddof=0))
    table.insert(0, "episodes", g.size())
    table.insert(0, "seeds", g["seed"].nunique())
    learns = learned(episodes)
    table.insert(0, "learns", [learns.get(s, True) for s in table.index])
    return table.sort_values("mean_satisfaction", ascending=False).reset_index()


# each scheme is compared, over the shared evaluation episodes, with these references
REFERENCES = ("heuristic-sat", "heuristic", "proposed")


def paired_table(df: pd.DataFrame, order: list[str]) -> pd.DataFrame:
    """scheme − reference mean satisfaction over the same evaluation episodes (common
    random numbers), with its 95 % interval, for every scheme (in ``order``) and every
    reference present."""
    by = cells(df, "mean_satisfaction", ["scheme"])
    learns = learned(df)
    rows = []
    for ref in (r for r in REFERENCES if (r,) in by):
        for scheme in order:
            if scheme == ref or (scheme,) not in by:
                continue
            d = paired_difference(by[(scheme,)], by[(ref,)], difference_range("mean_satisfaction"))
            # the fewest seeds of a learned side (a side that does not learn: any count)
            sides = [(s, by[(s,)].shape[0]) for s in (scheme, ref) if learns.get(s, True)]
            n = min((k for _, k in sides), default=MIN_SEEDS)
            rows.append([scheme, ref, n, d.value, d.low, d.high])
    return pd.DataFrame(
        rows, columns=["scheme", "reference", "learned_seeds", "diff", "ci_low", "ci_high"]
    )


POINT_METRICS = ("mean_satisfaction", "uav_failures", "violations")


def points_table(episodes: pd.DataFrame, reference: float) -> pd.DataFrame:
    """A study's points against its ``reference`` point (its first), per scheme: each
    metric of :data:`POINT_METRICS` (``violations``: violating events of every kind per
    episode) at x − at the reference over the same seeds and evaluation episodes, with
    its 95 % interval. ``episodes``: the study's episodes (columns x, scheme, seed,
    episode and the metrics of metrics.csv)."""
    df = episodes.assign(
        violations=episodes[["viol_boundary", "viol_obstacle", "viol_collision"]].sum(axis=1)
    )
    rows = []
    for scheme, g in df.groupby("scheme", sort=False):
        ref = g[g["x"] == reference]
        if ref.empty:
            continue
        for x, at in g[g["x"] != reference].groupby("x", sort=True):
            seeds = sorted(set(at["seed"]) & set(ref["seed"]))
            a, b = at[at["seed"].isin(seeds)], ref[ref["seed"].isin(seeds)]
            for metric in POINT_METRICS:
                d = paired_difference(
                    score_matrix(a, metric), score_matrix(b, metric), difference_range(metric)
                )
                rows.append([scheme, x, reference, metric, d.n_seeds, d.value, d.low, d.high])
    columns = ["scheme", "x", "reference", "metric", "seeds", "diff", "ci_low", "ci_high"]
    return pd.DataFrame(rows, columns=columns)


def paired_markdown(t: pd.DataFrame) -> str:
    if t.empty:
        return ""
    refs = list(dict.fromkeys(t["reference"]))
    head = "\n| scheme | " + " | ".join(f"− {r} [95 % interval]" for r in refs) + " |\n"
    head += "|---|" + "---|" * len(refs) + "\n"
    rows = []
    for scheme, g in t.groupby("scheme", sort=False):
        cell = {
            r.reference: interval_text(r.diff, r.ci_low, r.ci_high, r.learned_seeds, spec="+.3f")
            for r in g.itertuples()
        }
        rows.append(f"| {scheme} | " + " | ".join(cell.get(r, "–") for r in refs) + " |")
    foot = (
        "\nPaired differences of mean satisfaction over the same evaluation episodes (every "
        "scheme plays the same starts, fading and urgency changes), same interval method; an "
        'interval above 0 means the scheme beats the reference on this scenario. "Too few '
        f'seeds": a learned side with fewer than {MIN_SEEDS} training seeds.\n'
    )
    return head + "\n".join(rows) + "\n" + foot


def table_markdown(t: pd.DataFrame) -> str:
    head = (
        "| scheme | seeds × episodes | mean satisfaction [95 % interval] | low / medium / high "
        "| served | violations b / o / c per episode | UAV failures | first failure (slot) |\n"
        "|---|---|---|---|---|---|---|---|\n"
    )
    rows = []
    for r in t.itertuples():
        ff = "–" if pd.isna(r.first_failure_slot) else f"{r.first_failure_slot:.0f}"
        rows.append(
            f"| {r.scheme} | {r.seeds} × {r.episodes // max(r.seeds, 1)} | "
            f"{interval_text(r.mean_satisfaction, r.ci_low, r.ci_high, r.seeds, r.learns)} | "
            f"{r.sat_low:.2f} / {r.sat_medium:.2f} / {r.sat_high:.2f} | {r.served_fraction:.2f} | "
            f"{r.viol_boundary:.1f} / {r.viol_obstacle:.1f} / {r.viol_collision:.1f} | "
            f"{r.uav_failures:.2f} | {ff} |"
        )
    foot = (
        "\nMean satisfaction: S_total/(K·T), the mean over seeds of each run's mean over the "
        f"evaluation episodes. 95 % interval: {METHOD}, inside [0, 1]. A learned scheme "
        f'with fewer than {MIN_SEEDS} training seeds shows "too few seeds" instead: its '
        "interval would not cover the seed-to-seed spread. A scheme that does not learn "
        "plays the same policy with every seed, so its interval covers the evaluation "
        "episodes. Violations: UAV-slots per episode.\n"
    )
    return head + "\n".join(rows) + "\n" + foot
