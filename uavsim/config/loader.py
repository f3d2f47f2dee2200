"""Load a :class:`Config` from YAML files and ``key.path=value`` overrides.

Every failure is a :class:`ConfigError` whose message is one line naming the key path,
so the CLI can print it and exit with code 2 instead of a traceback.
"""

from __future__ import annotations

import copy
import hashlib
import json
import os
import re
import typing
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from uavsim.config.models import Config
from uavsim.errors import did_you_mean, suggestion


def experiments_dir() -> Path:
    """Where the shipped configs live (default.yaml, presets/, sweeps/, studies/,
    reproduce.yaml): ``$UAVSIM_EXPERIMENTS`` if set, else the checkout's ``experiments/``
    (a source tree or an editable install), else the copy a wheel carries inside the
    package (setup.py)."""
    if env := os.environ.get("UAVSIM_EXPERIMENTS"):
        return Path(env).expanduser().resolve()
    checkout = Path(__file__).resolve().parents[2] / "experiments"
    if (checkout / "default.yaml").is_file():
        return checkout
    return Path(__file__).resolve().parents[1] / "experiments"


EXPERIMENTS = experiments_dir()
DEFAULT_CONFIG = EXPERIMENTS / "default.yaml"
PRESETS = EXPERIMENTS / "presets"


class ConfigError(ValueError):
    """A configuration problem, phrased as one line for the user."""


class YamlLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """SafeLoader (libyaml's, 8× faster, where PyYAML has it) that also reads 1e-9 and 1E6
    as floats (YAML 1.2), not strings."""


YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+][0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def yaml_load(text: str):
    return yaml.load(text, Loader=YamlLoader)  # a SafeLoader subclass: no arbitrary objects


def _read_yaml(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise ConfigError(f"config file not found: {path}")
    try:
        data = yaml_load(path.read_text())
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text (UTF-8) YAML file") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise ConfigError(f"{path}: malformed YAML{where}; fix the syntax and retry") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(
            f"{path}: top level must be a mapping of sections, got {type(data).__name__}"
        )
    return data


def deep_merge(base: Mapping[str, Any], update: Mapping[str, Any]) -> dict[str, Any]:
    """Recursively merge ``update`` into a copy of ``base`` (mappings merge, others replace)."""
    out = copy.deepcopy(dict(base))
    for key, val in update.items():
        if isinstance(val, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = deep_merge(out[key], val)
        else:
            out[key] = copy.deepcopy(val)
    return out


def parse_override(item: str) -> dict[str, Any]:
    """``"channel.p_max_dbm=35"`` → ``{"channel": {"p_max_dbm": 35}}`` (value parsed as YAML)."""
    key, sep, raw = item.partition("=")
    key = key.strip()
    if not sep or not key or any(not part for part in key.split(".")):
        raise ConfigError(f"--set {item!r}: expected KEY.PATH=VALUE, e.g. channel.p_max_dbm=35")
    try:
        value = yaml_load(raw) if raw.strip() else None
    except yaml.YAMLError:
        raise ConfigError(f"--set {item!r}: value is not valid YAML") from None
    nested: dict[str, Any] = {}
    cur = nested
    parts = key.split(".")
    for part in parts[:-1]:
        cur = cur.setdefault(part, {})
    cur[parts[-1]] = value
    return nested


# Values the code derives: writing one in YAML is an error that says what to set instead.
DERIVED_KEYS = {
    "channel.n_antennas": "channel.antennas_x and channel.antennas_y (N_r = A_x·A_y)",
    "scene.n_slots": "scene.duration and scene.dt (slots = T/δt)",
    "channel.noise_w": "channel.noise_dbm",
    "channel.p_max_w": "channel.p_max_dbm",
    "channel.rho_lin": "channel.rho_db",
    "obstacles.n_obstacles": "obstacles.n_cylinders and obstacles.n_rectangles",
    "users.n_indoor": "users.indoor_fraction",
    "capacity": "beamforming.capacity",
}


def _inner_model(annotation: Any) -> tuple[Any, bool]:
    """The pydantic model inside a field annotation (itself, or inside Optional, list or
    dict values), and whether a dict key comes before it in an error location."""
    if hasattr(annotation, "model_fields"):
        return annotation, False
    for arg in typing.get_args(annotation):
        model, keyed = _inner_model(arg)
        if model is not None:
            return model, keyed or typing.get_origin(annotation) is dict
    return None, False


def known_keys(loc: tuple, root: Any = Config) -> list[str]:
    """The keys the pydantic model ``root`` accepts at ``loc`` (list indices and the keys
    of ``dict[str, Model]`` fields step into the items)."""
    model: Any = root
    keyed = False  # the next part is a dict key
    for part in loc:
        if isinstance(part, int) or keyed:
            keyed = False
            continue
        field = model.model_fields.get(part) if hasattr(model, "model_fields") else None
        if field is None:
            return []
        model, keyed = _inner_model(field.annotation)
        if model is None:
            return []
    return list(model.model_fields)


def _format_validation_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    msg = err["msg"]
    if err["type"] == "extra_forbidden" and loc in DERIVED_KEYS:
        msg = f"derived by the code, not set; set {DERIVED_KEYS[loc]} instead"
    elif err["type"] == "extra_forbidden":
        hint = did_you_mean(err["loc"][-1], known_keys(err["loc"][:-1]))
        hint = hint or "check experiments/default.yaml"
        msg = f"unknown key ({hint})"
    elif msg.startswith("Value error, "):
        msg = msg.removeprefix("Value error, ")
        key, sep, rest = msg.partition(": ")
        if sep and key.startswith(f"{loc}.") and " " not in key:  # names a deeper key
            loc, msg = key, rest  # say a component's option: channel.options.x
    more = len(exc.errors()) - 1
    tail = f" (+{more} more)" if more else ""
    got = err.get("input")
    shown = (
        ""
        if err["type"] in ("extra_forbidden", "value_error") or isinstance(got, dict)
        else (f" (got {got!r})")
    )
    where = f" at {loc}" if loc else ""
    return f"config error{where}: {msg}{shown}{tail}"


def build_config(data: Mapping[str, Any]) -> Config:
    try:
        return Config.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(_format_validation_error(exc)) from None


def preset_names() -> list[str]:
    return sorted(p.stem for p in PRESETS.glob("*.yaml"))


def preset_path(name: str) -> Path:
    path = PRESETS / f"{name}.yaml"
    if not path.is_file():
        known = ", ".join(preset_names()) or "none found"
        raise ConfigError(
            f"unknown preset {name!r}{suggestion(name, preset_names())}; known presets: {known}"
        )
    return path


def load_config(
    files: Iterable[str | Path] = (),
    overrides: Iterable[str] = (),
    *,
    preset: str | None = None,
    base: Mapping[str, Any] | None = None,
    scheme: tuple[str, Mapping[str, Any], Mapping[str, Any]] | None = None,
) -> Config:
    """Merge default.yaml, the preset, ``files`` in order, then ``overrides``; validate once.

    ``scheme = (name, defaults, fixed)`` layers a scheme's settings: its ``defaults`` (tuned
    hyperparameters) go under the user's ``files`` and ``overrides``, which win over them;
    its ``fixed`` keys (what makes the scheme that scheme) go over everything, and a user
    setting that contradicts one is a ConfigError."""
    if base is None:
        if not DEFAULT_CONFIG.is_file():  # a wrong $UAVSIM_EXPERIMENTS, or a broken install
            raise ConfigError(
                f"no default.yaml in {EXPERIMENTS}; point UAVSIM_EXPERIMENTS at a copy of "
                "uavsim's experiments/ folder, or unset it"
            )
        base = _read_yaml(DEFAULT_CONFIG)
    data: dict[str, Any] = dict(base)
    if preset is not None:
        data = deep_merge(data, _read_yaml(preset_path(preset)))
    user: dict[str, Any] = {}
    for f in files:
        user = deep_merge(user, _read_yaml(Path(f)))
    for item in overrides:
        user = deep_merge(user, parse_override(item))
    if scheme is not None:
        name, defaults, fixed = scheme
        data = deep_merge(data, defaults)
        mine = dict(flat_items(user))
        for key, value in flat_items(fixed):
            if key in mine and mine[key] != value:
                raise ConfigError(
                    f"{key}: scheme {name} fixes it to {value!r} (that is what the scheme "
                    f"is), not {mine[key]!r}; drop that setting or choose another scheme"
                )
        user = deep_merge(user, fixed)
    return build_config(deep_merge(data, user))


def flat_items(tree: Mapping[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    """(dotted key path, leaf value) of a nested mapping."""
    for key, val in tree.items():
        path = f"{prefix}{key}"
        if isinstance(val, Mapping) and val:
            yield from flat_items(val, path + ".")
        else:
            yield path, val


def config_to_dict(cfg: Config) -> dict[str, Any]:
    return cfg.model_dump(mode="json")


def first_difference(a: Config, b: Config, names: tuple[str, str] = ("run", "now")) -> str | None:
    """The dotted key path of the first value where ``a`` and ``b`` differ, with both values
    labelled by ``names`` (default: ``a`` is a run's config, ``b`` the one asked for now),
    e.g. "channel.p_max_dbm (run: 30.0, now: 35.0)"; None if they are equal."""

    def walk(x: Any, y: Any, path: str) -> str | None:
        if isinstance(x, dict) and isinstance(y, dict):
            for key in sorted(set(x) | set(y)):
                if (found := walk(x.get(key), y.get(key), f"{path}.{key}".lstrip("."))) is not None:
                    return found
            return None
        return None if x == y else f"{path} ({names[0]}: {x!r}, {names[1]}: {y!r})"

    return walk(config_to_dict(a), config_to_dict(b), "")


def config_hash(cfg: Config) -> str:
    """Short stable hash of the resolved config (identifies a sweep point)."""
    blob = json.dumps(config_to_dict(cfg), sort_keys=True).encode()
    return hashlib.sha256(blob).hexdigest()[:12]
