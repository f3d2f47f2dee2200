"""Registries of components: the name a config key gives → what implements it.

Four kinds of component are chosen by name in the config, each with a section of its
own for a plugin's parameters:

- channel model: ``channel.model``, options ``channel.options``, plugins in the
  entry-point group ``uavsim.channel_models``;
- beamformer: ``beamforming.method``, ``beamforming.options``, ``uavsim.beamformers``;
- motion action: ``action.motion_mode``, ``action.motion_options``,
  ``uavsim.motion_actions``;
- policy network: ``training.ppo.policy``, ``training.ppo.policy_options``,
  ``uavsim.policy_networks``.

A component registers a factory and, optionally, a pydantic model of its options; the
config validates the name and the options against the registry, so a misspelt name or a
bad option is a one-line config error naming its key. Built-in components are known by
name here and registered by the module that implements them (imported on first use), so
this module, like the config, imports nothing above it. A plugin registers from its own
module (:meth:`Registry.register`), or declares an entry point in its ``pyproject.toml``
that is loaded when its name is first asked for.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError

from uavsim.errors import UserError, did_you_mean

T = TypeVar("T")


class NoOptions(BaseModel):
    """The options of a component that takes none: an empty section."""

    model_config = ConfigDict(extra="forbid", frozen=True)


@dataclass(frozen=True)
class Entry(Generic[T]):
    name: str
    factory: Callable[..., T]
    options: type[BaseModel]  # its own config section (NoOptions: none)
    summary: str = ""


class Registry(Generic[T]):
    """Named factories of one kind of component.

    ``builtins`` maps each built-in name to the module that registers it, imported the
    first time the name is asked for; ``group`` is the entry-point group of plugins."""

    def __init__(self, kind: str, key: str, options_key: str, group: str,
                 builtins: Mapping[str, str]) -> None:  # fmt: skip
        self.kind, self.key, self.options_key, self.group = kind, key, options_key, group
        self.builtins = dict(builtins)
        self._entries: dict[str, Entry[T]] = {}
        self._plugins: Iterable[EntryPoint] | None = None  # tests may replace them

    def register(
        self,
        name: str,
        factory: Callable[..., T],
        options: type[BaseModel] | None = None,
        summary: str = "",
    ) -> Callable[..., T]:
        """Make ``name`` build ``factory``; ``options``: the pydantic model of its config
        section. Registering a name again replaces it (a reloaded plugin module)."""
        self._entries[name] = Entry(name, factory, options or NoOptions, summary)
        return factory

    def names(self) -> list[str]:
        """Every name this registry can build: built-in, registered, or an installed
        plugin's entry point (not loaded by asking)."""
        return sorted({*self.builtins, *self._entries, *(ep.name for ep in self.plugins())})

    def __contains__(self, name: object) -> bool:
        return name in self.names()

    def plugins(self) -> Iterable[EntryPoint]:
        return entry_points(group=self.group) if self._plugins is None else self._plugins

    def get(self, name: str) -> Entry[T]:
        if name not in self._entries and name in self.builtins:
            importlib.import_module(self.builtins[name])
        if name not in self._entries:
            for ep in self.plugins():
                if ep.name == name:
                    loaded = ep.load()
                    if name not in self._entries:  # an entry point may name the factory
                        self.register(name, loaded, getattr(loaded, "Options", None))
        if name not in self._entries:
            raise UserError(self.unknown(name))
        return self._entries[name]

    def unknown(self, name: str, key: bool = True) -> str:
        """The one-line error for a name that is not registered (``key``: led by the
        config key, for errors raised outside the config)."""
        known = self.names()
        hint = did_you_mean(name, known)
        return (
            (f"{self.key} = {name!r}" if key else repr(name))
            + f" is not a registered {self.kind}"
            + (f" ({hint})" if hint else "")
            + f"; known: {', '.join(known)}"
        )

    def check_name(self, name: str) -> str:
        """``name``, or a ValueError (the config's message) if it is not registered."""
        if name not in self.names():
            raise ValueError(self.unknown(name, key=False))
        return name

    def check_options(self, name: str, options: Mapping[str, Any]) -> None:
        """A ValueError (the config's message) if ``options`` do not fit ``name``'s
        options model. A built-in component takes none (its parameters are keys of its
        section), which is checked without importing it."""
        if name not in self.names():
            return  # the name's own check says so
        if name in self.builtins and name not in self._entries:
            if options:
                raise ValueError(f"{self.options_key}: {name} takes no options")
            return
        self.options(name, options)

    def options(self, name: str, raw: Mapping[str, Any]) -> BaseModel:
        """``raw`` validated by ``name``'s options model (ValueError naming the key)."""
        model = self.get(name).options
        try:
            return model.model_validate(dict(raw))
        except ValidationError as exc:
            err = exc.errors()[0]
            where = ".".join([self.options_key, *(str(p) for p in err["loc"])])
            msg = err["msg"]
            if err["type"] == "extra_forbidden":
                known = ", ".join(model.model_fields) or "none"
                msg = f"{name} takes no such option (its options: {known})"
            raise ValueError(f"{where}: {msg}") from None

    def build(self, name: str, raw_options: Mapping[str, Any], *args: Any) -> T:
        """``factory(*args)``, or ``factory(*args, options)`` for a component with
        options of its own."""
        entry = self.get(name)
        if entry.options is NoOptions:
            return entry.factory(*args)
        return entry.factory(*args, self.options(name, raw_options))


CHANNEL_MODELS: Registry[Any] = Registry(
    "channel model", "channel.model", "channel.options", "uavsim.channel_models",
    {"rician-upa": "uavsim.physics.channel"},
)  # fmt: skip
BEAMFORMERS: Registry[Any] = Registry(
    "beamformer", "beamforming.method", "beamforming.options", "uavsim.beamformers",
    dict.fromkeys(("zf-wf", "zf-sat", "equal", "equal-ones", "free"), "uavsim.physics.beamformers"),
)  # fmt: skip
MOTION_ACTIONS: Registry[Any] = Registry(
    "motion action", "action.motion_mode", "action.motion_options", "uavsim.motion_actions",
    dict.fromkeys(("acceleration", "velocity", "cruise"), "uavsim.physics.motion"),
)  # fmt: skip
POLICY_NETWORKS: Registry[Any] = Registry(
    "policy network", "training.ppo.policy", "training.ppo.policy_options",
    "uavsim.policy_networks", dict.fromkeys(("mlp", "per-uav"), "uavsim.schemes.networks"),
)  # fmt: skip
