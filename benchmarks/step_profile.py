"""Where `Simulator.step` spends its time: the share of each named phase at B = 1, 8, 64.

Every phase of :meth:`uavsim.sim.simulator.Simulator.step` is a method of the simulator
or a step of its service (:mod:`uavsim.sim.service`); this script wraps each one with a
timer (on the instance, or in the service module), steps the default configuration with random
actions (generated before timing, after a warm-up, resets included), and reports ms per
call and the share of the step per phase. "rest of step" is what the step does between
phases (action clipping, urgency update, state commit).

    python benchmarks/step_profile.py --label after [--json F] [--md F] [--steps N]

``--json`` merges this run's rows under ``--label`` into F (other labels are kept), and
``--md`` renders every label of F as one markdown table per batch size. With
``--keep-best``, a label measured again at the same commit keeps, per batch size, the
faster of its stored and its new row: this VM's speed drifts by ~5–10 % over minutes, so
"before" and "after" are compared by the best of several passes run alternately.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from uavsim.config import Config
from uavsim.result_files import atomic_write_text
from uavsim.runner.run_folder import git_commit
from uavsim.sim import service
from uavsim.sim.simulator import Simulator, make_streams

# phase label → what it times, in the order step() calls them: Simulator methods, and
# "service.NAME" for the steps of uavsim.sim.service.serve
PHASES = {
    "fading draw": ("_draw_slot_noise",),
    "motion": ("_move",),
    "energy": ("_spend_energy",),
    "geometry and blockage": ("_links",),
    "association": ("service.associate",),
    "channel rows": ("service.slot_rows",),
    "beams": ("service.beams",),
    "SINR/rates": ("service.slot_rates", "_satisfaction"),
    "violations": ("_violations",),
    "reward": ("_reward",),
    "info": ("_info",),
    "observation": ("observe",),
}
BATCH_SIZES = (1, 8, 64)


def _timed(fn: Callable, acc: dict, key: str) -> Callable:
    def wrapper(*args, **kwargs):
        t0 = time.perf_counter()
        out = fn(*args, **kwargs)
        acc[key] += time.perf_counter() - t0
        return out

    return wrapper


def profile(B: int, n_steps: int, repeats: int, seed: int = 0) -> dict:
    """Best-of-``repeats`` phase times of ``n_steps`` calls at batch size B (ms per call)."""
    sim = Simulator(Config(), make_streams(seed, B))
    acc = dict.fromkeys(PHASES, 0.0)
    originals = {name: getattr(service, name) for name in _service_steps()}
    for label, names in PHASES.items():
        for name in names:
            if name.startswith("service."):
                key = name.removeprefix("service.")
                setattr(service, key, _timed(originals[key], acc, label))
            else:
                setattr(sim, name, _timed(getattr(sim, name), acc, label))
    try:
        return _profile(sim, acc, B, n_steps, repeats, seed)
    finally:
        for name, fn in originals.items():
            setattr(service, name, fn)


def _service_steps() -> list[str]:
    return [n.removeprefix("service.") for ns in PHASES.values() for n in ns if "." in n]


def _profile(sim: Simulator, acc: dict, B: int, n_steps: int, repeats: int, seed: int) -> dict:
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, (n_steps, B, sim.action_layout.size))
    best: dict | None = None
    for _ in range(repeats + 1):  # the first pass is the warm-up
        sim.reset()
        for key in acc:
            acc[key] = 0.0
        t0 = time.perf_counter()
        for t, a in enumerate(actions):
            if t and t % sim.n_slots == 0:
                sim.reset()
            sim.step(a)
        total = time.perf_counter() - t0
        run = {"total": total, **acc}
        if best is None or total < best["total"]:
            best = dict(run)
    assert best is not None
    ms = {k: 1e3 * v / n_steps for k, v in best.items()}
    ms["rest of step"] = ms["total"] - sum(ms[k] for k in PHASES)
    return {"B": B, "steps": n_steps, "ms_per_call": ms}


def _git_commit() -> str:
    """The short commit of the package's repository, "+dirty" if its code differs."""
    git = git_commit()
    if not git["commit"]:
        return "unknown"
    return git["commit"][:7] + ("+dirty" if git["dirty"] else "")


def merge_label(old: dict | None, new: dict, keep_best: bool) -> dict:
    """The stored measurement of one label after this run: ``new``, or with ``keep_best``
    and the same commit, the faster row of the two per batch size (``passes`` counts
    the runs merged)."""
    if not keep_best or old is None or old["commit"] != new["commit"]:
        return new | {"passes": 1}
    rows = {r["B"]: r for r in old["rows"]}
    for r in new["rows"]:
        kept = rows.get(r["B"])
        if kept is None or r["ms_per_call"]["total"] < kept["ms_per_call"]["total"]:
            rows[r["B"]] = r
    passes = old.get("passes", 1) + 1
    return new | {"rows": sorted(rows.values(), key=lambda r: r["B"]), "passes": passes}


def render_markdown(runs: dict) -> str:
    """One table per batch size: ms per call and share of the step, per label."""
    labels = list(runs)
    lines = [
        "# `Simulator.step` profile by phase",
        "",
        "Written by `python benchmarks/step_profile.py --label LABEL --json "
        "results/benchmarks/step_profile.json --md results/benchmarks/step_profile.md`; "
        "default configuration (N = 3, K = 30, N_r = 16, orthogonal spectrum, ZF "
        "water-filling), random actions, best of the repeats.",
        "",
    ]
    for label in labels:
        r = runs[label]
        passes = r.get("passes", 1)
        best = f", best of {passes} passes" if passes > 1 else ""
        lines.append(f"- **{label}**: commit {r['commit']}, {r['machine']}{best}")
    sizes = [r["B"] for r in runs[labels[0]]["rows"]]
    for B in (b for b in sizes if all(any(x["B"] == b for x in runs[la]["rows"]) for la in labels)):
        lines += ["", f"## B = {B}", ""]
        head = "| phase |" + "".join(f" {lab} ms/call | {lab} share |" for lab in labels)
        lines += [head, "|---|" + "---|---|" * len(labels)]
        rows = {lab: next(x for x in runs[lab]["rows"] if x["B"] == B) for lab in labels}
        for phase in [*PHASES, "rest of step", "total"]:
            cells = []
            for lab in labels:
                ms = rows[lab]["ms_per_call"]
                cells.append(f" {ms[phase]:.3f} | {100 * ms[phase] / ms['total']:.0f} % |")
            name = f"**{phase}**" if phase == "total" else phase
            lines.append(f"| {name} |" + "".join(cells))
        per_slot = " · ".join(
            f"{lab}: {1e3 * rows[lab]['ms_per_call']['total'] / B:.1f} µs" for lab in labels
        )
        lines += ["", f"Per scenario-slot: {per_slot}."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--label", default="now", help="name of this measurement (e.g. before)")
    ap.add_argument("--steps", type=int, default=400, help="calls per timing and batch size")
    ap.add_argument("--repeats", type=int, default=3, help="timings per batch size (best kept)")
    ap.add_argument("--batch-sizes", type=int, nargs="+", default=list(BATCH_SIZES))
    ap.add_argument("--json", type=Path, default=None, help="merge the rows into this file")
    ap.add_argument("--md", type=Path, default=None, help="render every label of --json here")
    ap.add_argument(
        "--keep-best",
        action="store_true",
        help="keep the faster of the stored and the new row per batch size (same commit)",
    )
    args = ap.parse_args(argv)
    rows = [profile(B, args.steps, args.repeats) for B in args.batch_sizes]
    for r in rows:
        ms = r["ms_per_call"]
        print(f"B = {r['B']}: {ms['total']:.3f} ms/call")
        for phase in [*PHASES, "rest of step"]:
            print(f"  {phase:<24}{ms[phase]:8.3f} ms {100 * ms[phase] / ms['total']:5.1f} %")
    if args.json is not None:
        runs = json.loads(args.json.read_text()) if args.json.is_file() else {}
        this = {
            "commit": _git_commit(),
            "machine": f"{platform.machine()}, {platform.python_version()}, numpy {np.__version__}",
            "rows": rows,
        }
        runs[args.label] = merge_label(runs.get(args.label), this, args.keep_best)
        atomic_write_text(args.json, json.dumps(runs, indent=2) + "\n")
        if args.md is not None:
            atomic_write_text(args.md, render_markdown(runs))


if __name__ == "__main__":
    main()
