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

Schemes register in :mod:`uavsim.schemes`; what the layers below them need to know of a
scheme (its colour and marker in figures, its role in the paper) is its
:class:`SchemeMeta`, recorded in each of its run folders' manifests and mirrored here
(:data:`SCHEME_META`) for result files that predate the record.
"""

from __future__ import annotations

import importlib
import zlib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from typing import Any, Generic, Literal, TypeVar, get_args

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

    def unregister(self, name: str) -> None:
        """Forget a registered ``name`` (a plugin unloaded, a test cleaning up); a
        built-in one is registered again when next asked for."""
        self._entries.pop(name, None)

    def names(self) -> list[str]:
        """Every name this registry can build: built-in, registered, or an installed
        plugin's entry point (not loaded by asking)."""
        return sorted({*self.builtins, *self._entries, *(ep.name for ep in self.plugins())})

    def __contains__(self, name: object) -> bool:
        # built-in and registered names first: scanning the installed entry points costs
        # ~13 ms, and every config validation asks for each of its components
        return (
            name in self.builtins
            or name in self._entries
            or any(ep.name == name for ep in self.plugins())
        )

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
        if name not in self:
            raise ValueError(self.unknown(name, key=False))
        return name

    def check_options(self, name: str, options: Mapping[str, Any]) -> None:
        """A ValueError (the config's message) if ``options`` do not fit ``name``'s
        options model. A built-in component takes none (its parameters are keys of its
        section), which is checked without importing it."""
        if name not in self:
            return  # the name's own check says so
        if name in self.builtins and name not in self._entries:
            if options:
                raise ValueError(f"{self.options_key}: {name} takes no options")
            return
        self.options(name, options)

    def options(self, name: str, raw: Mapping[str, Any]) -> BaseModel:
        """``raw`` validated by ``name``'s options model (ValueError naming the key); a
        key the model has no field for is an error even if the model allows extras."""
        model = self.get(name).options
        known = ", ".join(model.model_fields) or "none"
        fields = model.model_fields
        for key in raw:
            if key not in fields and key not in {f.alias for f in fields.values()}:
                msg = f"{name} takes no such option (its options: {known})"
                raise ValueError(f"{self.options_key}.{key}: {msg}")
        try:
            return model.model_validate(dict(raw))
        except ValidationError as exc:
            err = exc.errors()[0]
            where = ".".join([self.options_key, *(str(p) for p in err["loc"])])
            msg = err["msg"]
            if err["type"] == "extra_forbidden":  # a nested model's unknown key
                msg = f"{name} takes no such option"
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


# ------------------------------------------------------------------ scheme metadata
# A scheme's role in the paper: its proposed scheme, one of its baselines, the reference
# that any scheme should clear (uniform random actions), or beyond the paper.
Role = Literal["proposed", "baseline", "reference", "beyond"]
ROLES: tuple[str, ...] = get_args(Role)
Marker = str | tuple[int, int, int]  # a matplotlib marker: "o", or (sides, style, angle)

# The style of a scheme that names none (a plugin's), drawn from its name: colours that
# no built-in scheme wears, and markers with an inside, so that a hollow one (one seed)
# is told from a filled one.
DRAWN_COLOURS = ("#aec7e8", "#ffbb78", "#ff9896", "#c49c94", "#f7b6d2", "#dbdb8d",
                 "#9edae5", "#393b79", "#843c39", "#7b4173", "#637939", "#8c6d31")  # fmt: skip
DRAWN_MARKERS = ("o", "s", "D", "^", "v", "<", ">", "p", "h", "H", "8", "d")


@dataclass(frozen=True)
class SchemeMeta:
    """What figures and claims know of a scheme: its colour and marker (one in every
    figure), its ``role`` in the paper and its ``order`` in figure legends (None: after
    the ordered schemes, by name). ``Scheme.meta`` owns it; every run folder's manifest
    records it (``scheme_meta``), so result files carry it to the layers that cannot
    import the schemes."""

    colour: str | None = None  # None: drawn from the name
    marker: Marker | None = None  # None: drawn from the name
    role: Role = "beyond"
    order: int | None = None

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"scheme role {self.role!r} is none of {', '.join(ROLES)}")

    def complete(self, name: str) -> SchemeMeta:
        """Itself with a missing colour or marker drawn from ``name`` (the same in every
        process: not Python's salted hash)."""
        colour, marker = divmod(zlib.crc32(name.encode()), len(DRAWN_MARKERS))
        return SchemeMeta(
            self.colour or DRAWN_COLOURS[colour % len(DRAWN_COLOURS)],
            self.marker or DRAWN_MARKERS[marker],
            self.role,
            self.order,
        )

    def record(self) -> dict[str, Any]:
        """As a manifest records it (JSON)."""
        marker = list(self.marker) if isinstance(self.marker, tuple) else self.marker
        return {"colour": self.colour, "marker": marker, "role": self.role, "order": self.order}

    @classmethod
    def from_record(cls, record: Any) -> SchemeMeta | None:
        """The metadata a manifest records; None if it records none (or not readably)."""
        if not isinstance(record, Mapping):
            return None
        marker = record.get("marker")
        try:
            return cls(
                record.get("colour"),
                tuple(marker) if isinstance(marker, list) else marker,
                record.get("role", "beyond"),
                record.get("order"),
            )
        except (TypeError, ValueError):
            return None


class SchemeMetas:
    """Each registered scheme's metadata by name, filled by ``uavsim.schemes.register``.
    A name it does not hold imports ``loader`` (the schemes, and their plugins) once."""

    def __init__(self, loader: str) -> None:
        self.loader = loader
        self._metas: dict[str, SchemeMeta] = {}
        self._loaded = False

    def register(self, name: str, meta: SchemeMeta) -> None:
        self._metas[name] = meta.complete(name)

    def unregister(self, name: str) -> None:
        self._metas.pop(name, None)

    def get(self, name: str, manifest: Mapping[str, Any] | None = None) -> SchemeMeta:
        """``name``'s metadata: what ``manifest`` (of one of its run folders) records,
        else the registered scheme's, else a style drawn from its name, beyond the paper."""
        recorded = SchemeMeta.from_record((manifest or {}).get("scheme_meta"))
        if recorded is not None:
            return recorded.complete(name)
        if name not in self._metas and not self._loaded:
            self._loaded = True
            importlib.import_module(self.loader)
        return self._metas.get(name) or SchemeMeta().complete(name)


SCHEME_META = SchemeMetas("uavsim.schemes")
