"""Typed configuration: pydantic models and the YAML loader."""

from uavsim.config.loader import (
    DEFAULT_CONFIG,
    ConfigError,
    build_config,
    config_hash,
    config_to_dict,
    load_config,
    parse_override,
)
from uavsim.config.models import Config

__all__ = [
    "DEFAULT_CONFIG",
    "Config",
    "ConfigError",
    "build_config",
    "config_hash",
    "config_to_dict",
    "load_config",
    "parse_override",
]
