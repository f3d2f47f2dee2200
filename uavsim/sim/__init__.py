"""Scenario layouts and the batched simulator (pure numpy, above uavsim.physics)."""

from uavsim.sim.layout import Layout, LayoutError, sample_layout, sample_uav_starts
from uavsim.sim.simulator import Simulator, make_streams

__all__ = [
    "Layout",
    "LayoutError",
    "Simulator",
    "make_streams",
    "sample_layout",
    "sample_uav_starts",
]
