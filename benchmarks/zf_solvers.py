"""What the zero-forcing solve costs at B = 64, by every way of computing it.

Zero-forcing needs G⁻¹H for each UAV's Gram matrix G = H Hᴴ + δI (its active block, c × c
with c ≤ 16 UDs). The alternatives to per-matrix inverses are Cholesky solves and an
elimination vectorised over the batch axis. This script takes the Gram matrices and
rows of a real slot at batch size B (default scenario, random actions, slot 50) and
times, in one run:

- **inverse per size** (what ``zf_precoder`` does): one ``np.linalg.inv`` per active
  size, then one batched matmul;
- **solve per size**: one ``np.linalg.solve`` per active size;
- **solve, padded**: one ``np.linalg.solve`` over the whole batch, the inactive part of
  each G set to the identity;
- **Cholesky factor only, padded**: ``np.linalg.cholesky`` over the batch, a lower bound
  for any numpy Cholesky route (numpy has no batched triangular solve);
- **Gauss–Jordan over the batch axis**: elimination without pivoting (G is Hermitian
  positive definite), one vectorised numpy pass per pivot;
- **Cholesky in torch** (a compiled-kernel reference, outside the numpy physics layer):
  ``torch.linalg.cholesky`` + ``cholesky_solve`` on one thread;
- **in numba** (compiled references too, for the question whether the physics layer
  should allow compiled kernels; numba is a dev dependency, not one of the package):
  a loop over the matrices calling LAPACK's ``np.linalg.solve`` on each active block,
  and a Cholesky factor and two substitutions per block written out in the loop (no
  per-call overhead at all: the floor of a compiled solve).

Each variant's largest deviation from the first is reported relative to max |G⁻¹H|, and
the whole ``Simulator.step`` at B and at B = 1 (the best of whole episodes) gives the
budget a 20× batched step would have to meet.

Beyond the solve, the **whole beams phase compiled**: one numba kernel computes each UAV's
zero-forcing water-filling beams from its rows (Gram matrix, Cholesky factor, both
substitutions, unit columns, gains, exact water-filling), checked against
``zf_water_filling``, timed beside it, and put into the simulator in place of its beams
(``step_ms_compiled_beams``): what compiling the largest phase alone would buy.

    python benchmarks/zf_solvers.py --json results/benchmarks/zf_solvers.json [--batch 64]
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
from uavsim.physics.beamformers import FunctionBeamformer
from uavsim.physics.beamforming import _add_to_diagonal, _inverse_of_leading_blocks
from uavsim.result_files import atomic_write_text
from uavsim.sim.simulator import Simulator, make_streams

FACTOR_ONLY = "Cholesky factor only, padded"  # a lower bound: no G⁻¹H to compare
TARGET_RATIO = 20.0  # the goal: the batched simulator at ≥ 20× the single-env loop at B = 64


def slot_beam_inputs(
    B: int, slot: int = 50, seed: int = 0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H_slots (B, N, K, N_r), valid (B, N, K), p_max (B, N) W) that the simulator's
    beamformer receives in slot ``slot`` of B scenarios (default scenario, random actions)."""
    sim = Simulator(Config(), make_streams(seed, B))
    sim.reset()
    grabbed = []
    beams = sim.beamformer
    sim.use_beamformer(
        FunctionBeamformer(lambda x: grabbed.append((x.H_slots, x.valid, x.p_max)) or beams(x))
    )
    rng = np.random.default_rng(seed)
    for _ in range(slot):
        sim.step(rng.uniform(-1.0, 1.0, (B, sim.action_layout.size)))
    return grabbed[-1]


def slot_systems(H: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(G (M, K, K), Hm (M, K, N_r), counts (M,)) of the slot rows H (B, N, K, N_r) with
    ``valid`` (B, N, K), M = B·N: each UAV's regularised Gram matrix and rows, active rows
    first, as zf_precoder builds them."""
    K, Nr = H.shape[-2:]
    order = np.argsort(~valid, axis=-1, kind="stable")
    H = np.take_along_axis(H, order[..., None], axis=-2)
    counts = valid.sum(-1).reshape(-1)
    prefix = np.arange(K) < counts[:, None]
    Hm = np.where(prefix[..., None], H.reshape(-1, K, Nr), 0.0)
    G = Hm @ np.conj(np.swapaxes(Hm, -1, -2))
    delta = 1e-10 * np.real(np.diagonal(G, axis1=-2, axis2=-1)).sum(-1) / np.maximum(counts, 1)
    _add_to_diagonal(G, np.where(prefix, delta[:, None], 0.0))
    return G, Hm, counts


def _padded(G: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """G with the identity outside each active block (the block system is unchanged)."""
    inactive = np.arange(G.shape[-1]) >= counts[:, None]
    out = G.copy()
    _add_to_diagonal(out, inactive.astype(float))
    return out


def gauss_jordan(G: np.ndarray, Hm: np.ndarray) -> np.ndarray:
    """G⁻¹Hm by Gauss–Jordan elimination vectorised over the batch axis, no pivoting
    (valid for Hermitian positive definite G). G: (M, K, K); Hm: (M, K, R)."""
    K = G.shape[-1]
    aug = np.concatenate([G, Hm], axis=-1)
    for p in range(K):
        aug[:, p] /= aug[:, p, p][:, None]
        factor = aug[:, :, p].copy()
        factor[:, p] = 0.0
        aug -= factor[:, :, None] * aug[:, p][:, None, :]
    return aug[:, :, K:]


def numba_kernels() -> tuple[Callable, Callable]:
    """(LAPACK solve per block, written-out Cholesky per block), both compiled by numba:
    f(G (M, K, K), Hm (M, K, R), counts (M,)) → G⁻¹Hm on each active block, zeros elsewhere."""
    import numba

    @numba.njit(cache=False)
    def lapack_per_block(G, Hm, counts):
        out = np.zeros_like(Hm)
        for m in range(G.shape[0]):
            c = counts[m]
            if c:
                a = np.ascontiguousarray(G[m, :c, :c])
                out[m, :c] = np.linalg.solve(a, np.ascontiguousarray(Hm[m, :c]))
        return out

    @numba.njit(cache=False)
    def cholesky_per_block(G, Hm, counts):
        M, K, R = Hm.shape
        out = np.zeros_like(Hm)
        L = np.zeros((K, K), dtype=np.complex128)
        y = np.zeros((K, R), dtype=np.complex128)
        for m in range(M):
            c = counts[m]
            for j in range(c):  # G = L Lᴴ, column by column
                d = G[m, j, j].real
                for k in range(j):
                    d -= L[j, k].real ** 2 + L[j, k].imag ** 2
                L[j, j] = np.sqrt(d)
                for i in range(j + 1, c):
                    t = G[m, i, j]
                    for k in range(j):
                        t -= L[i, k] * np.conj(L[j, k])
                    L[i, j] = t / L[j, j].real
            for i in range(c):  # L y = Hm
                for r in range(R):
                    t = Hm[m, i, r]
                    for k in range(i):
                        t -= L[i, k] * y[k, r]
                    y[i, r] = t / L[i, i].real
            for i in range(c - 1, -1, -1):  # Lᴴ x = y
                for r in range(R):
                    t = y[i, r]
                    for k in range(i + 1, c):
                        t -= np.conj(L[k, i]) * out[m, k, r]
                    out[m, i, r] = t / L[i, i].real
        return out

    return lapack_per_block, cholesky_per_block


def numba_zf_water_filling() -> Callable:
    """``zf_water_filling`` (exact water-filling) as one numba kernel over the batch:
    f(H (M, K, R), valid (M, K), p_max (M,), σ², regularization) → W (M, R, K)."""
    import numba

    @numba.njit(cache=False)
    def kernel(H, valid, p_max, noise, reg):
        M, K, R = H.shape
        W = np.zeros((M, R, K), dtype=np.complex128)
        idx = np.empty(K, dtype=np.int64)
        L = np.empty((K, K), dtype=np.complex128)
        X = np.empty((K, R), dtype=np.complex128)
        n = np.empty(K)
        for m in range(M):
            c = 0
            for k in range(K):
                if valid[m, k]:
                    idx[c] = k
                    c += 1
            if c == 0 or p_max[m] <= 0.0:
                continue
            trace = 0.0
            for i in range(c):  # G = H Hᴴ (lower half), then + δI
                for j in range(i + 1):
                    t = 0j
                    for r in range(R):
                        t += H[m, idx[i], r] * np.conj(H[m, idx[j], r])
                    L[i, j] = t
                trace += L[i, i].real
            for i in range(c):
                L[i, i] += reg * trace / c
            for j in range(c):  # Cholesky G = L Lᴴ in place
                d = L[j, j].real
                for k in range(j):
                    d -= L[j, k].real ** 2 + L[j, k].imag ** 2
                d = np.sqrt(d)
                L[j, j] = d
                for i in range(j + 1, c):
                    t = L[i, j]
                    for k in range(j):
                        t -= L[i, k] * np.conj(L[j, k])
                    L[i, j] = t / d
            for i in range(c):  # L y = H, then Lᴴ x = y: X = G⁻¹H
                for r in range(R):
                    t = H[m, idx[i], r]
                    for k in range(i):
                        t -= L[i, k] * X[k, r]
                    X[i, r] = t / L[i, i].real
            for i in range(c - 1, -1, -1):
                for r in range(R):
                    t = X[i, r]
                    for k in range(i + 1, c):
                        t -= np.conj(L[k, i]) * X[k, r]
                    X[i, r] = t / L[i, i].real
            for i in range(c):  # unit beams w_k = conj(x_k)/‖x_k‖ and gains |h_k w_k|²
                s = 0.0
                for r in range(R):
                    s += X[i, r].real ** 2 + X[i, r].imag ** 2
                norm = np.sqrt(s)
                proj = 0j
                for r in range(R):
                    X[i, r] = np.conj(X[i, r]) / norm
                    proj += H[m, idx[i], r] * X[i, r]
                n[i] = noise / (proj.real**2 + proj.imag**2)
            srt = np.sort(n[:c])  # exact water-filling, the level measured from min n_k
            cum, level = 0.0, 0.0
            for i in range(c):
                cum += srt[i] - srt[0]
                trial = (p_max[m] + cum) / (i + 1)
                if trial <= srt[i] - srt[0]:
                    break
                level = trial
            for i in range(c):
                p = level - (n[i] - srt[0])
                if p > 0.0:
                    for r in range(R):
                        W[m, r, idx[i]] = X[i, r] * np.sqrt(p)
        return W

    return kernel


def compiled_beams(kernel: Callable, noise: float, reg: float) -> FunctionBeamformer:
    """A stand-in for the simulator's beamformer (zero-forcing water-filling only) that
    runs ``kernel``: (H_slots (B, N, K, R), valid (B, N, K), p_max (B, N), ...) → (B, N,
    R, K); also callable as ``beams(H_slots, valid, p_max)``."""

    def beams(H_slots, valid, p_max, *_args, **_kwargs):
        B, N, K, R = H_slots.shape
        M = B * N
        W = kernel(H_slots.reshape(M, K, R), valid.reshape(M, K), p_max.reshape(M), noise, reg)
        return W.reshape(B, N, R, K)

    return CompiledBeams(beams)


class CompiledBeams(FunctionBeamformer):
    """:class:`FunctionBeamformer` of a ``beams(H_slots, valid, p_max)`` function."""

    def __call__(self, x, *args):
        if args:  # called as beams(H_slots, valid, p_max)
            return self.beams(x, *args)
        return self.beams(x.H_slots, x.valid, x.p_max)


def variants(G: np.ndarray, Hm: np.ndarray, counts: np.ndarray) -> dict[str, Callable]:
    """Each way of computing G⁻¹Hm (M, K, N_r), zero rows outside the active blocks."""
    import torch

    Gp = _padded(G, counts)
    sizes = sorted(set(counts.tolist()) - {0})

    def solve_per_size() -> np.ndarray:
        out = np.zeros_like(Hm)
        for c in sizes:
            sel = np.flatnonzero(counts == c)
            out[sel, :c] = np.linalg.solve(G[sel, :c, :c], Hm[sel, :c])
        return out

    def torch_cholesky() -> np.ndarray:
        L = torch.linalg.cholesky(torch.from_numpy(Gp))
        return torch.cholesky_solve(torch.from_numpy(Hm), L).numpy()

    lapack_per_block, cholesky_per_block = numba_kernels()
    return {
        "inverse per size (zf_precoder)": lambda: _inverse_of_leading_blocks(G, counts) @ Hm,
        "solve per size": solve_per_size,
        "solve, padded, one call": lambda: np.linalg.solve(Gp, Hm),
        FACTOR_ONLY: lambda: np.linalg.cholesky(Gp),
        "Gauss-Jordan over the batch axis": lambda: gauss_jordan(Gp, Hm),
        "Cholesky in torch (1 thread)": torch_cholesky,
        "LAPACK solve per matrix in numba": lambda: lapack_per_block(G, Hm, counts),
        "Cholesky per matrix in numba (written out)": lambda: cholesky_per_block(G, Hm, counts),
    }


def best_ms(fn: Callable, repeats: int, calls: int) -> float:
    """Best of ``repeats`` means over ``calls`` calls, in ms (after one warm-up call)."""
    fn()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        best = min(best, (time.perf_counter() - t0) / calls)
    return best * 1e3


def step_ms(B: int, repeats: int, seed: int = 0, beams: Callable | None = None) -> float:
    """ms per ``Simulator.step`` at batch size B, as the best of ``repeats`` whole episodes
    (random actions, a reset before each; within an episode the late slots, when random
    flight has emptied the batteries, are cheaper than the early ones). ``beams`` replaces
    the simulator's beamformer (the compiled one)."""
    sim = Simulator(Config(), make_streams(seed, B))
    if beams is not None:
        sim.use_beamformer(beams)
    acts = np.random.default_rng(seed).uniform(-1.0, 1.0, (sim.n_slots, B, sim.action_layout.size))
    best = float("inf")
    for _ in range(repeats + 1):  # the first episode warms up
        sim.reset()
        t0 = time.perf_counter()
        for a in acts:
            sim.step(a)
        best = min(best, (time.perf_counter() - t0) / sim.n_slots)
    return best * 1e3


def beams_compiled(
    H: np.ndarray, valid: np.ndarray, p_max: np.ndarray, fast: Callable, repeats: int, calls: int
) -> dict:
    """The beams phase of one slot's inputs, by ``zf_water_filling`` and by ``fast`` (the
    compiled stand-in of :func:`compiled_beams`): ms per call of each and the compiled
    beams' largest deviation relative to max |W|."""
    from uavsim.physics.beamforming import zf_water_filling

    bf, noise = Config().beamforming, Config().channel.noise_w

    def numpy_beams() -> np.ndarray:
        return zf_water_filling(H, p_max, noise, valid, bf.solver, bf.tolerance, bf.regularization)

    reference = numpy_beams()
    dev = np.abs(fast(H, valid, p_max) - reference).max() / np.abs(reference).max()
    return {
        "numpy_ms": best_ms(numpy_beams, repeats, calls),
        "numba_ms": best_ms(lambda: fast(H, valid, p_max), repeats, calls),
        "max_rel_dev": float(dev),
    }


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--batch", type=int, default=64)
    ap.add_argument("--calls", type=int, default=200, help="calls per timing")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    try:
        import numba
    except ImportError:
        ap.error("numba times the compiled references: pip install -e '.[dev]'")
    import torch

    torch.set_num_threads(1)
    cfg = Config()
    bf = cfg.beamforming
    if (bf.method, bf.solver) != ("zf-wf", "exact"):
        ap.error("the compiled beams are the default zf-wf with exact water-filling")
    H, valid, p_max = slot_beam_inputs(args.batch)
    G, Hm, counts = slot_systems(H, valid)
    cases = variants(G, Hm, counts)
    reference = next(iter(cases.values()))()
    scale = np.abs(reference).max()
    rows = []
    for name, fn in cases.items():
        dev = float(np.abs(fn() - reference).max() / scale) if name != FACTOR_ONLY else None
        rows.append(
            {
                "variant": name,
                "ms_per_call": best_ms(fn, args.repeats, args.calls),
                "max_rel_dev": dev,
            }
        )
    episodes = max(args.repeats // 2, 1)
    single, batched = step_ms(1, episodes), step_ms(args.batch, episodes)
    fast = compiled_beams(numba_zf_water_filling(), cfg.channel.noise_w, bf.regularization)
    beams = beams_compiled(H, valid, p_max, fast, args.repeats, args.calls)
    compiled = {B: step_ms(B, episodes, beams=fast) for B in sorted({1, args.batch})}
    result = {
        "batch": args.batch,
        "matrices": int(G.shape[0]),
        "active_sizes": {c: n for c, n in enumerate(np.bincount(counts).tolist()) if n},
        "variants": rows,
        "step_ms": {"B=1": single, f"B={args.batch}": batched},
        "step_ms_for_target": args.batch * single / TARGET_RATIO,
        "beams": beams,
        "step_ms_compiled_beams": {f"B={B}": ms for B, ms in compiled.items()},
        "ratio_compiled_beams": args.batch * single / compiled[args.batch],
        "meta": {
            "machine": f"{platform.machine()}, Python {platform.python_version()}, "
            f"numpy {np.__version__}, torch {torch.__version__}, numba {numba.__version__}",
            "calls": args.calls,
            "repeats": args.repeats,
        },
    }
    print(f"B = {args.batch}: {G.shape[0]} Gram matrices, active sizes {result['active_sizes']}")
    for r in rows:
        dev = "–" if r["max_rel_dev"] is None else f"{r['max_rel_dev']:.1e}"
        print(f"  {r['variant']:<44} {r['ms_per_call']:7.3f} ms   max rel. deviation {dev}")
    print(
        f"step: {single:.3f} ms at B = 1, {batched:.3f} ms at B = {args.batch}; "
        f"{TARGET_RATIO:.0f}× needs ≤ {result['step_ms_for_target']:.3f} ms per batched step"
    )
    print(
        f"beams phase: {beams['numpy_ms']:.3f} ms in numpy, {beams['numba_ms']:.3f} ms compiled "
        f"(max rel. deviation {beams['max_rel_dev']:.1e}); step with compiled beams: "
        f"{compiled[1]:.3f} ms at B = 1, {compiled[args.batch]:.3f} ms at B = {args.batch}, "
        f"{result['ratio_compiled_beams']:.1f}× the numpy single step"
    )
    if args.json:
        atomic_write_text(args.json, json.dumps(result, indent=2) + "\n")
    return result


if __name__ == "__main__":
    main()
