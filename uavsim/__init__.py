"""uavsim: a simulator for UAV-assisted wireless networks with obstacles.

Layers, imports pointing one way: physics → sim → envs → schemes → runner → cli;
plotting reads result files only. ``import uavsim.envs`` registers
``uavsim/UAVNetwork-v0`` with gymnasium.
"""

__version__ = "0.1.0"
