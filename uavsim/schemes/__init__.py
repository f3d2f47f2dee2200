"""Scheme registry. Importing this package registers every built-in scheme."""

# importing these modules registers their schemes
from uavsim.schemes import baselines, heuristic, satisfaction_aware  # noqa: F401
from uavsim.schemes.base import Controller, Scheme, get_scheme, register, scheme_names

__all__ = ["Controller", "Scheme", "get_scheme", "register", "scheme_names"]
