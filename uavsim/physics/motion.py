"""Motion actions as components (``action.motion_mode``, :data:`uavsim.registry.MOTION_ACTIONS`).

A motion action says what each UAV's three action entries u ∈ [−1, 1]³ ask of the
autopilot (:meth:`MotionAction.acceleration`, then projected onto ‖a‖ ≤ a_max by
:func:`~uavsim.physics.kinematics.step_kinematics`), and, for controllers that plan a
velocity (the heuristic), its inverse: the action that flies a commanded velocity
(:meth:`MotionAction.command`). Shapes (..., N, 3); m, m/s, m/s².
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from uavsim.physics.energy import PropulsionParams, energy_optimal_speed
from uavsim.physics.kinematics import CruiseEnvelope, cruise_acceleration, cruise_command
from uavsim.registry import MOTION_ACTIONS


@dataclass(frozen=True)
class MotionSetup:
    """What a motion action is built from."""

    a_max: float  # m/s²
    v_max: float  # m/s
    dt: float  # s
    lo: np.ndarray  # (3,) m, the box's low corner
    hi: np.ndarray  # (3,) m, its high corner
    propulsion: PropulsionParams
    cruise_speed_range: float  # of ``action.cruise_speed_range``


class MotionAction(Protocol):
    def acceleration(self, q: np.ndarray, v: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The acceleration the action u asks for (before the a_max projection)."""
        ...

    def command(
        self, q: np.ndarray, v: np.ndarray, v_des: np.ndarray, failed: np.ndarray
    ) -> np.ndarray:
        """The action (..., N, 3) in [−1, 1] whose flight follows ``v_des``."""
        ...


@dataclass(frozen=True)
class Acceleration:
    """docs/model.md §8.2: the action is a/a_max."""

    s: MotionSetup

    def acceleration(self, q, v, u):
        return self.s.a_max * u

    def command(self, q, v, v_des, failed):
        a = np.where(failed[..., None], 0.0, (v_des - v) / self.s.dt)
        norm = np.linalg.norm(a, axis=-1, keepdims=True)
        return a * np.minimum(1.0, self.s.a_max / np.maximum(norm, 1e-12)) / self.s.a_max


@dataclass(frozen=True)
class Velocity:
    """A commanded velocity v/v_max, tracked with a = (v_cmd − v)/δt."""

    s: MotionSetup

    def acceleration(self, q, v, u):
        return (self.s.v_max * u - v) / self.s.dt

    def command(self, q, v, v_des, failed):
        return v_des / self.s.v_max


@dataclass(frozen=True)
class Cruise:
    """(turn, speed, climb) about a level flight at the energy-optimal speed V*
    (:func:`~uavsim.physics.kinematics.cruise_acceleration`, beyond the paper)."""

    envelope: CruiseEnvelope

    def acceleration(self, q, v, u):
        return cruise_acceleration(q, v, u, self.envelope)

    def command(self, q, v, v_des, failed):
        return cruise_command(q, v, v_des, self.envelope)


def cruise(s: MotionSetup) -> Cruise:
    v_star = energy_optimal_speed(s.propulsion, s.v_max)
    home = 0.5 * (s.lo + s.hi)
    return Cruise(CruiseEnvelope(home, v_star, s.cruise_speed_range, s.a_max, s.v_max, s.dt))


MOTION_ACTIONS.register("acceleration", Acceleration, summary=Acceleration.__doc__)
MOTION_ACTIONS.register("velocity", Velocity, summary=Velocity.__doc__)
MOTION_ACTIONS.register("cruise", cruise, summary=(Cruise.__doc__ or "").split("\n")[0])
