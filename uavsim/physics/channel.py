"""UPA steering, Rician channel with obstacle blockage (eq. channel, docs/model.md §8.4), and the
:class:`ChannelModel` interface through which the simulator and the heuristic use it.

Channel *rows*: ``H[..., n, k, :]`` is h_{n,k}ᴴ, so UD k receives ``H[..., n, k, :] @ w``
from a beam w of UAV n. Powers in W, distances in m, gains linear unless named _db.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from uavsim.registry import CHANNEL_MODELS


@dataclass(frozen=True)
class ChannelParams:
    rho: float = 1e-3  # linear channel power gain at 1 m (−30 dB)
    path_loss_exp: float = 2.2  # β
    rician_k: float = 10.0  # ς of an unblocked link
    block_loss_db: float = 10.0  # extra loss of a blocked (NLoS) link
    antennas_x: int = 4
    antennas_y: int = 4

    @property
    def n_antennas(self) -> int:
        return self.antennas_x * self.antennas_y


def upa_steering(direction: np.ndarray, antennas_x: int, antennas_y: int) -> np.ndarray:
    """Steering vectors of a horizontal half-wavelength UPA facing the ground.

    Element (a_x, a_y) has phase −π(u_x a_x + u_y a_y), u the unit vector from the UAV to
    the UD (its direction cosines; docs/model.md §8.4 erratum: b f_c / c = ½ with c the speed of
    light). Element index = a_x·A_y + a_y (x ⊗ y). direction: (..., 3) → (..., A_x·A_y).
    The per-axis factors e^(−iπ u a) are powers of one complex exponential per axis.
    """
    ex = _powers(np.exp(-1j * np.pi * direction[..., 0]), antennas_x)  # (..., A_x)
    ey = _powers(np.exp(-1j * np.pi * direction[..., 1]), antennas_y)  # (..., A_y)
    return (ex[..., :, None] * ey[..., None, :]).reshape(*direction.shape[:-1], -1)


def _powers(z: np.ndarray, n: int) -> np.ndarray:
    """z⁰ … z^(n−1) on a new last axis, by repeated multiplication. z: (...) complex."""
    out = np.empty((*z.shape, n), dtype=complex)
    out[..., 0] = 1.0
    for i in range(1, n):
        np.multiply(out[..., i - 1], z, out=out[..., i])
    return out


def link_geometry(uav: np.ndarray, ud: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances (..., N, K) m and unit directions (..., N, K, 3) from UAVs to ground UDs.

    uav: (..., N, 3) m; ud: (..., K, 2) m (UDs stand at z = 0).
    """
    ud3 = np.concatenate([ud, np.zeros_like(ud[..., :1])], axis=-1)
    diff = ud3[..., None, :, :] - uav[..., :, None, :]
    sq = diff * diff  # the norm summed by component (no reduction over a length-3 axis)
    dist = np.maximum(np.sqrt((sq[..., 0] + sq[..., 1]) + sq[..., 2]), 1.0)
    return dist, diff / dist[..., None]


def large_scale_gain_db(dist: np.ndarray, blocked: np.ndarray, p: ChannelParams) -> np.ndarray:
    """Path loss and blockage, no fading: 10log10(ρ d^−β) − L_block·[blocked], dB."""
    return 10 * np.log10(p.rho) - 10 * p.path_loss_exp * np.log10(dist) - p.block_loss_db * blocked


def draw_fading(rng: np.random.Generator, shape: tuple[int, ...]) -> np.ndarray:
    """i.i.d. CN(0, 1) samples of ``shape`` (complex128) from float32 standard normals
    (real, imaginary) — the same numbers as one row of :func:`draw_fading_streams`."""
    g = rng.standard_normal((*shape, 2), dtype=np.float32)
    return _complex_normal(g)


def draw_fading_streams(rngs: Sequence[np.random.Generator], shape: tuple[int, ...]) -> np.ndarray:
    """CN(0, 1) samples (len(rngs), *shape): row b is ``draw_fading(rngs[b], shape)``
    (the same draws from the same stream), filled in place without per-row temporaries.
    float32 normals halve the drawing cost; the channel is built in float64."""
    g = np.empty((len(rngs), *shape, 2), dtype=np.float32)
    for row, rng in zip(g, rngs, strict=True):
        rng.standard_normal(out=row, dtype=np.float32)
    return _complex_normal(g)


def _complex_normal(g: np.ndarray) -> np.ndarray:
    """CN(0, 1) from float32 standard normals g (..., 2) holding (real, imaginary) pairs:
    reinterpreted as complex64, scaled by √½ into complex128. Returns (...)."""
    z = np.ascontiguousarray(g).view(np.complex64)[..., 0]
    out = np.empty(z.shape, dtype=np.complex128)
    np.multiply(z, np.sqrt(0.5), out=out)
    return out


def channel_rows(
    dist: np.ndarray,
    direction: np.ndarray,
    blocked: np.ndarray,
    fading: np.ndarray,
    p: ChannelParams,
) -> np.ndarray:
    """Rician channel rows h_{n,k}ᴴ (docs/model.md §8.4).

    h = √(ρ d^−β L) (√(ς/(1+ς)) a + √(1/(1+ς)) g), with ς → 0 and L = −L_block dB on
    blocked links. dist: (..., N, K) m; direction: (..., N, K, 3); blocked: (..., N, K)
    bool; fading: (..., N, K, N_r) CN(0, 1). Returns complex (..., N, K, N_r).
    """
    amp = np.sqrt(p.rho) * dist ** (-0.5 * p.path_loss_exp)  # √(ρ d^−β)
    k = p.rician_k
    block_amp = 10 ** (-p.block_loss_db / 20)
    los_w = np.where(blocked, 0.0, amp * np.sqrt(k / (1.0 + k)))  # (..., N, K)
    nlos_w = amp * np.where(blocked, block_amp, np.sqrt(1.0 / (1.0 + k)))
    h = los_w[..., None] * upa_steering(direction, p.antennas_x, p.antennas_y)
    h = h + nlos_w[..., None] * fading  # fading may broadcast over more leading axes
    return np.conj(h, out=h)


# ------------------------------------------------------------------------ the interface
@runtime_checkable
class ChannelModel(Protocol):
    """What the simulator and the heuristic ask of a channel model (``channel.model``).

    Links are batched over leading axes (..., N, K) or any other shape: dist (...) m ≥ 1,
    direction (..., 3) unit vectors UAV → UD, blocked (...) bool (the segment crosses an
    obstacle volume). The caller draws the fading, CN(0, 1) samples of
    ``fading_shape(links)`` (the simulator from each scenario's stream, the heuristic from
    its own generator), so a model never holds a generator.
    """

    @property
    def n_antennas(self) -> int:
        """N_r, the length of a channel row."""
        ...

    def large_scale_gain_db(self, dist: np.ndarray, blocked: np.ndarray) -> np.ndarray:
        """Gain without fading (...) dB: what association scores and planners see."""
        ...

    def fading_shape(self, links: tuple[int, ...]) -> tuple[int, ...]:
        """Shape of the CN(0, 1) draws that :meth:`channel_rows` needs for links of shape
        ``links``; drawn anew every slot."""
        ...

    def channel_rows(
        self, dist: np.ndarray, direction: np.ndarray, blocked: np.ndarray, fading: np.ndarray
    ) -> np.ndarray:
        """Rows h_{n,k}ᴴ (..., N_r) complex; ``fading`` may carry extra leading axes."""
        ...

    def steering(self, direction: np.ndarray) -> np.ndarray:
        """Array response a(u) (..., N_r), |a_i| = 1, oriented so that a line-of-sight row
        is ∝ aᴴ: the beam a adds coherently at the UD (used by equal beamforming)."""
        ...


@dataclass(frozen=True)
class RicianUPA:
    """Rician fading with UPA steering, path loss and blockage (``rician-upa``;
    docs/model.md §8.4)."""

    p: ChannelParams

    @property
    def n_antennas(self) -> int:
        return self.p.n_antennas

    def large_scale_gain_db(self, dist: np.ndarray, blocked: np.ndarray) -> np.ndarray:
        return large_scale_gain_db(dist, blocked, self.p)

    def fading_shape(self, links: tuple[int, ...]) -> tuple[int, ...]:
        return (*links, self.p.n_antennas)  # g ~ CN(0, I) per link

    def channel_rows(
        self, dist: np.ndarray, direction: np.ndarray, blocked: np.ndarray, fading: np.ndarray
    ) -> np.ndarray:
        return channel_rows(dist, direction, blocked, fading, self.p)

    def steering(self, direction: np.ndarray) -> np.ndarray:
        return upa_steering(direction, self.p.antennas_x, self.p.antennas_y)


ChannelFactory = Callable[..., ChannelModel]  # (ChannelParams[, options]) → model


def register_channel_model(name: str, factory: ChannelFactory, options: type | None = None) -> None:
    """Make ``channel.model: name`` build ``factory(ChannelParams)``, or with a pydantic
    ``options`` model ``factory(ChannelParams, options)`` from ``channel.options``
    (:data:`uavsim.registry.CHANNEL_MODELS`)."""
    CHANNEL_MODELS.register(name, factory, options)


def make_channel_model(
    name: str, p: ChannelParams, options: Mapping[str, Any] | None = None
) -> ChannelModel:
    """The registered model ``name`` built on ``p`` (and its ``options``). An unknown
    name first loads the plugins' entry points, then raises a :class:`UserError`."""
    return CHANNEL_MODELS.build(name, options or {}, p)


def slot_links(n_uavs: int, n_uds: int, spectrum: str) -> tuple[int, ...]:
    """The links whose fading a slot draws: one per UD (orthogonal spectrum, where only
    the serving link is ever used) or one per (UAV, UD) pair (shared)."""
    return (n_uavs, n_uds) if spectrum == "shared" else (n_uds,)


CHANNEL_MODELS.register("rician-upa", RicianUPA, summary=(RicianUPA.__doc__ or "").split("\n")[0])
