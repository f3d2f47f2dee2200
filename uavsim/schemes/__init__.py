"""Scheme registry. Importing this package registers every built-in scheme, then the
schemes of installed plugins: any package that declares an entry point in the group
``uavsim.schemes`` (its module calls :func:`register` on import)."""

from importlib.metadata import entry_points

from uavsim.registry import SchemeMeta

# importing these modules registers their schemes
from uavsim.schemes import (  # noqa: F401
    baselines,
    beyond_heuristic,
    heuristic,
    imitation,
    plan_search,
    satisfaction_aware,
    shared_actor,
)
from uavsim.schemes.base import (
    Controller,
    CostRate,
    Scheme,
    get_scheme,
    register,
    scheme_names,
    unregister,
)

PLUGIN_GROUP = "uavsim.schemes"


def load_plugins(found=None) -> list[str]:
    """Import every plugin module of :data:`PLUGIN_GROUP`; returns their names."""
    found = entry_points(group=PLUGIN_GROUP) if found is None else found
    for ep in found:
        ep.load()
    return [ep.name for ep in found]


load_plugins()

__all__ = [
    "Controller",
    "CostRate",
    "Scheme",
    "SchemeMeta",
    "get_scheme",
    "load_plugins",
    "register",
    "scheme_names",
    "unregister",
]
