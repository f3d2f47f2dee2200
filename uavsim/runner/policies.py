"""Where models saved before the networks moved to :mod:`uavsim.schemes.policies` find
their policy class (SB3 stores it by module path): ``uavsim.runner.policies.PerUAVPolicy``."""

from uavsim.schemes.policies import PerUAVActor, PerUAVExtractor, PerUAVPolicy

__all__ = ["PerUAVActor", "PerUAVExtractor", "PerUAVPolicy"]
