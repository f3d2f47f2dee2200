"""What each phase of :meth:`Simulator.step` hands to the next (small NamedTuples).

Shapes: B scenarios, N UAVs, K UDs, I cylinders, J rectangles, K_n = capacity, N_r
antennas. Units: m, m/s, J, W, Mbit/s.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class SlotNoise(NamedTuple):
    """Every random draw of one slot (docs/model.md §8.4, §8.6), drawn before the slot
    is simulated."""

    fading: np.ndarray  # (B, K, N_r) or, shared spectrum, (B, N, K, N_r) CN(0, 1)
    switch: np.ndarray  # (B, K) bool, the UD redraws its urgency class this slot
    redraw: np.ndarray  # (B, K) int, the class it would redraw


class Motion(NamedTuple):
    """The slot's flight (docs/model.md §8.2): where the UAVs end and how fast they flew."""

    q_start: np.ndarray  # (B, N, 3) m, positions at the start of the slot
    q: np.ndarray  # (B, N, 3) m, positions at the end (clamped to the box)
    v: np.ndarray  # (B, N, 3) m/s, velocities at the end
    overshoot: np.ndarray  # (B, N) m, distance outside the box before clamping
    mean_speed: np.ndarray  # (B, N) m/s, the slot's mean speed


class Energy(NamedTuple):
    """Batteries after the slot (docs/model.md §8.3)."""

    energy: np.ndarray  # (B, N) J
    failed: np.ndarray  # (B, N) bool, failed by the end of this slot
    newly_failed: np.ndarray  # (B, N) bool, failed in this slot
    flew: np.ndarray  # (B, N) bool, alive at the start of the slot (it moved)

    @property
    def alive(self) -> np.ndarray:
        return ~self.failed


class Links(NamedTuple):
    """Large-scale UAV–UD link state from the slot-end positions (docs/model.md §8.4)."""

    dist: np.ndarray  # (B, N, K) m, ≥ 1
    direction: np.ndarray  # (B, N, K, 3) unit vectors UAV → UD
    blocked: np.ndarray  # (B, N, K) bool, NLoS through an obstacle
    gain_db: np.ndarray  # (B, N, K) dB, path loss and blockage, no fading


class Beams(NamedTuple):
    """Each UAV's served UDs in beam slots, their channel rows and precoders
    (docs/model.md §8.5)."""

    ud_idx: np.ndarray  # (B, N, K_n) int, the UD in each beam slot (0 where invalid)
    valid: np.ndarray  # (B, N, K_n) bool
    H_slots: np.ndarray  # (B, N, K_n, N_r) channel rows of each UAV's UDs
    W: np.ndarray  # (B, N, N_r, K_n) precoders
    H_all: np.ndarray | None  # (B, N, K, N_r) every link's rows (shared spectrum), else None


class Service(NamedTuple):
    """What each UD got this slot (docs/model.md §8.4–8.6)."""

    serving: np.ndarray  # (B, K) int, serving UAV or −1
    rate: np.ndarray  # (B, K) Mbit/s
    sat: np.ndarray  # (B, K) satisfaction, 0 if unserved


class Violations(NamedTuple):
    """Constraint violations of the slot (docs/model.md §8.2), for UAVs that flew in it."""

    overshoot: np.ndarray  # (B, N) m, boundary overshoot before clamping
    cyl_depth: np.ndarray  # (B, N, I) m, intrusion into each cylinder
    rect_depth: np.ndarray  # (B, N, J) m, intrusion into each rectangle
    pair_dist: np.ndarray  # (B, N, N) m, UAV–UAV distances
    pair_close: np.ndarray  # (B, N, N) bool, a flying pair closer than d_min
    d_min: float  # m

    @property
    def boundary(self) -> np.ndarray:
        """(B, N) bool."""
        return self.overshoot > 0

    @property
    def obstacle(self) -> np.ndarray:
        """(B, N) bool, inside some obstacle volume."""
        return (self.cyl_depth > 0).any(-1) | (self.rect_depth > 0).any(-1)

    @property
    def collision(self) -> np.ndarray:
        """(B, N) bool, closer than d_min to another flying UAV."""
        return self.pair_close.any(-1)

    @property
    def violating(self) -> np.ndarray:
        """(B, N) bool, any of the three."""
        return self.kinds()["violating"]

    def kinds(self) -> dict[str, np.ndarray]:
        """Each kind's (B, N) bool and ``violating``, any of them, each computed once."""
        k = {"boundary": self.boundary, "obstacle": self.obstacle, "collision": self.collision}
        return k | {"violating": k["boundary"] | k["obstacle"] | k["collision"]}
