"""The scaling figure and docs/performance.md's tables, from results/benchmarks/*.json.

Reads what `env_throughput.py` and `training_fps.py` wrote (nothing is measured here):

    python benchmarks/plot_throughput.py [--results results/benchmarks] \\
        [--out figures/benchmarks/throughput.png] [--markdown]

Left: env steps/s of the batched env against B (and the single-env loop). Right: PPO
training env steps/s against n_envs at a fixed rollout size, with the old and the new
default shapes marked. ``--markdown`` prints docs/performance.md's performance tables.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def load(results: Path) -> tuple[dict, dict]:
    env = json.loads((results / "env_throughput.json").read_text())
    train = json.loads((results / "training_fps.json").read_text())
    return env, train


def epochs(n: int) -> str:
    return f"{n} epoch" if n == 1 else f"{n} epochs"


def markdown(env: dict, train: dict) -> str:
    """The two tables of docs/performance.md (env scaling, training throughput)."""
    rows = env["rows"]
    single = rows[0]
    lines = [
        "| batched env (`UAVNetworkVecEnv`), default scenario | env steps/s | × single env loop |",
        "|---|---|---|",
        f"| single `UAVNetworkEnv` in a Python loop | {single['steps_per_s']:,.0f} | 1.00 |",
    ]
    lines += [
        f"| B = {r['B']} | {r['steps_per_s']:,.0f} | {r['ratio_vs_single']:.2f} |" for r in rows[1:]
    ]
    lines += [
        "",
        "| PPO training of `proposed` (1 torch thread) | env steps/s | zero-cost floor | "
        "ratio to floor |",
        "|---|---|---|---|",
    ]
    for name in ("old", "new"):
        r = train[name]
        shape = f"{r['n_envs']} envs × {r['n_steps']} steps × {epochs(r['n_epochs'])}"
        lines.append(
            f"| {name} default: {shape} | {r['fps']:,.0f} | {r['floor_fps']:,.0f} | "
            f"{r['fps_over_floor']:.2f} |"
        )
    new = train["new"]
    for r in train.get("epochs", []):  # what fewer epochs would buy (not a default)
        shape = f"{new['n_envs']} envs × {new['n_steps']} steps × {epochs(r['n_epochs'])}"
        lines.append(
            f"| not a default: {shape} | {r['fps']:,.0f} | {r['floor_fps']:,.0f} | "
            f"{r['fps_over_floor']:.2f} |"
        )
    d = train["ddpg"]
    lines.append(
        f"| DDPG, utd 1, {d['n_envs']} envs | {d['fps']:,.0f} | {d['floor_fps']:,.0f} | "
        f"{d['fps_over_floor']:.2f} |"
    )
    lines += ["", f"Speedup of the new PPO default over the old: {train['speedup']:.2f}×"]
    fewer = [f"{r['speedup']:.2f}× at {epochs(r['n_epochs'])}" for r in train.get("epochs", [])]
    lines[-1] += f" ({', '.join(fewer)})." if fewer else "."
    return "\n".join(lines)


def draw(env: dict, train: dict, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.6))
    rows = env["rows"]
    batched = rows[1:]
    a.loglog(
        [r["B"] for r in batched],
        [r["steps_per_s"] for r in batched],
        "o-",
        label="batched env, one call per B scenarios",
    )
    a.axhline(rows[0]["steps_per_s"], color="grey", ls="--", label="single env in a loop")
    a.set_xlabel("scenarios per call B")
    a.set_ylabel("env steps/s")
    a.set_title("Simulator throughput")
    a.legend(fontsize=8, loc="lower right")
    scan = train.get("scan") or []
    if scan:
        b.semilogx(
            [r["n_envs"] for r in scan],
            [r["fps"] for r in scan],
            "o-",
            label="PPO, fixed rollout size",
        )

    def mark(x: float, y: float, marker: str, label: str, **style) -> None:
        b.plot(x, y, marker, ms=8, label=label, **style)

    for name, marker in (("old", "s"), ("new", "D")):
        r = train[name]
        shape = f"{r['n_envs']}×{r['n_steps']}, {epochs(r['n_epochs'])}"
        mark(r["n_envs"], r["fps"], marker, f"{name} default ({shape})")
        mark(r["n_envs"], r["floor_fps"], marker, f"{name}: zero-cost env floor", mfc="none")
    new = train["new"]
    for r, marker in zip(train.get("epochs", []), "^v<>", strict=False):
        shape = f"{new['n_envs']}×{new['n_steps']}, {epochs(r['n_epochs'])}"
        mark(new["n_envs"], r["fps"], marker, f"{shape} (not a default)")
    b.set_xlabel("envs per rollout n_envs")
    b.set_ylabel("training env steps/s")
    b.set_title("PPO training throughput (proposed)")
    b.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # off the data
    fig.suptitle(env.get("meta", {}).get("machine", ""), fontsize=8, y=0.02)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130, metadata={"Software": None})
    plt.close(fig)


def main(argv: list[str] | None = None) -> str:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=REPO / "results" / "benchmarks")
    ap.add_argument("--out", type=Path, default=REPO / "figures" / "benchmarks" / "throughput.png")
    ap.add_argument(
        "--markdown", action="store_true", help="print the tables of docs/performance.md"
    )
    args = ap.parse_args(argv)
    env, train = load(args.results)
    draw(env, train, args.out)
    text = markdown(env, train)
    if args.markdown:
        print(text)
    return text


if __name__ == "__main__":
    main()
