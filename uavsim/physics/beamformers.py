"""Beamformers as components (``beamforming.method``, :data:`uavsim.registry.BEAMFORMERS`).

A beamformer turns one slot's beam inputs into every UAV's precoder. It says once, when
it is built, what it needs beyond the channel rows (the line-of-sight directions, the
UDs' target SNRs, its own part of the action), so the simulator computes those only for
the beamformers that use them and never asks for a method by name while it steps.

Shapes: B scenarios, N UAVs, K_n beam slots per UAV (``capacity``), N_r antennas.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import numpy as np

from uavsim.physics.beamforming import (
    equal_beams,
    equal_ones_beams,
    free_beams,
    steered_free_beams,
    zf_satisfaction,
    zf_water_filling,
)
from uavsim.registry import BEAMFORMERS


class BeamInputs(NamedTuple):
    """What a beamformer may use in one slot."""

    H_slots: np.ndarray  # (B, N, K_n, N_r) channel rows of each UAV's beam slots
    valid: np.ndarray  # (B, N, K_n) bool, the slot holds a served UD
    p_max: np.ndarray  # (B, N) W, 0 for a failed UAV
    noise_w: float  # W, σ² over the band
    steering: np.ndarray | None  # (B, N, K_n, N_r) LoS array responses (needs_steering)
    snr_needed: np.ndarray | None  # (B, N, K_n) linear SNR of each slot's target rate
    action: np.ndarray | None  # (B, action_size(N)) its own part of the flat action


@dataclass(frozen=True)
class BeamSetup:
    """The settings a beamformer is built from (``beamforming`` and the antennas)."""

    n_antennas: int
    capacity: int
    solver: str
    tolerance: float
    regularization: float
    free_anchor: str = "none"  # free beams: the zero action's beams (none, or steering)


class Beamformer(Protocol):
    """Each UAV's precoder (B, N, N_r, K_n) from :class:`BeamInputs`."""

    needs_steering: bool
    needs_snr: bool

    def action_size(self, n_uavs: int) -> int:
        """Entries of the flat action this beamformer reads (0: none)."""
        ...

    def __call__(self, x: BeamInputs) -> np.ndarray: ...


@dataclass(frozen=True)
class FunctionBeamformer:
    """A beamformer from a function of :class:`BeamInputs` and its needs."""

    beams: Callable[[BeamInputs], np.ndarray]
    needs_steering: bool = False
    needs_snr: bool = False
    action_entries_per_uav: int = 0

    def action_size(self, n_uavs: int) -> int:
        return n_uavs * self.action_entries_per_uav

    def __call__(self, x: BeamInputs) -> np.ndarray:
        return self.beams(x)


def zf_wf(s: BeamSetup) -> Beamformer:
    """ZF with water-filling (docs/model.md §8.5): the paper's beamformer."""
    return FunctionBeamformer(
        lambda x: zf_water_filling(
            x.H_slots, x.p_max, x.noise_w, x.valid, s.solver, s.tolerance, s.regularization
        )
    )


def zf_sat(s: BeamSetup) -> Beamformer:
    """ZF with satisfaction-aware power (beyond the paper)."""
    return FunctionBeamformer(
        lambda x: zf_satisfaction(
            x.H_slots, x.p_max, x.noise_w, x.valid, x.snr_needed, s.regularization
        ),
        needs_snr=True,
    )


def equal(s: BeamSetup) -> Beamformer:
    """Constant-modulus beams steered by geometry (no CSI; docs/model.md §8.5's revised reading)."""
    return FunctionBeamformer(lambda x: equal_beams(x.steering, x.valid, x.p_max), True)


def equal_ones(s: BeamSetup) -> Beamformer:
    """The earlier reading of equal beamforming: the same all-ones beam for every UD."""
    return FunctionBeamformer(lambda x: equal_ones_beams(x.valid, s.n_antennas, x.p_max))


def free(s: BeamSetup) -> Beamformer:
    """Pure-PPO: the action holds each UAV's complex N_r × K_n matrix (real, imaginary
    parts), scaled to P_max; with ``free_anchor: steering`` it is added to the LoS
    steering vectors first (the zero action is ``equal``'s beams)."""
    per_uav = s.n_antennas * s.capacity * 2
    steered = s.free_anchor == "steering"

    def beams(x: BeamInputs) -> np.ndarray:
        B, N = x.valid.shape[:2]
        raw = x.action.reshape(B, N, s.n_antennas, s.capacity, 2)
        raw = raw[..., 0] + 1j * raw[..., 1]
        if steered:
            return steered_free_beams(raw, x.steering, x.valid, x.p_max)
        return free_beams(raw, x.valid, x.p_max)

    return FunctionBeamformer(beams, needs_steering=steered, action_entries_per_uav=per_uav)


for _name, _factory in {
    "zf-wf": zf_wf, "zf-sat": zf_sat, "equal": equal, "equal-ones": equal_ones, "free": free,
}.items():  # fmt: skip
    BEAMFORMERS.register(_name, _factory, summary=(_factory.__doc__ or "").split("\n")[0])
