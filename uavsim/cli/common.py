"""Options and error handling shared by every subcommand."""

from __future__ import annotations

import contextlib
import inspect
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, get_args, get_origin

import typer
from typer._click.exceptions import UsageError  # typer's own (vendored) click
from typer.core import TyperCommand

from uavsim.config import Config, ConfigError, load_config
from uavsim.errors import UserError
from uavsim.sim.layout import LayoutError

# ------------------------------------------------------------- shell completion
# `uavsim --install-completion` once; then TAB completes commands, options and these names.


def _starting(names: list[str], incomplete: str) -> list[str]:
    return [n for n in names if n.startswith(incomplete)]


def complete_learning_scheme(incomplete: str) -> list[str]:
    from uavsim.schemes import get_scheme, scheme_names

    return _starting([n for n in scheme_names() if get_scheme(n).learns], incomplete)


def complete_eval_target(incomplete: str) -> list[str]:
    """Schemes that need no training, and run folders (directories) by path."""
    from uavsim.schemes import get_scheme, scheme_names

    names = [n for n in scheme_names() if not get_scheme(n).learns]
    folders = sorted(str(p) for p in Path().glob(f"{incomplete}*") if p.is_dir())
    return _starting(names, incomplete) + folders


def complete_preset(incomplete: str) -> list[str]:
    from uavsim.config.loader import preset_names

    return _starting(preset_names(), incomplete)


def complete_sweep(incomplete: str) -> list[str]:
    from uavsim.runner.sweep import sweep_names

    return _starting(sweep_names(), incomplete)


def _registry_names() -> dict[str, str]:
    from uavsim.schemes import get_scheme, scheme_names

    names = scheme_names()
    return {
        "learning_schemes": ", ".join(n for n in names if get_scheme(n).learns),
        "untrained_schemes": ", ".join(n for n in names if not get_scheme(n).learns),
    }


def _element_label(label: str) -> str:
    """``<list[Path]>`` → ``<path>…``: the label of a variadic argument's values."""
    inner = label.strip("<>")
    if inner.startswith("list[") and inner.endswith("]"):
        inner = inner[5:-1]
    return f"<{inner.lower()}>…"


def reflow_help(text: str | None) -> str | None:
    """A docstring's paragraphs as typer should show them: typer keeps the single line
    breaks of every paragraph after the first, which a terminal narrower than the source
    re-wraps into ragged lines. Lines are joined again, except that each command example
    (a line starting with ``uavsim ``), list item (``- ``, ``* ``) or indented line keeps a
    line of its own, and a ``\b`` paragraph (click's "do not re-wrap") stays as it is."""
    if not text:
        return text
    first, *rest = inspect.cleandoc(text).split("\n\n")
    if not first.startswith("\b"):  # the command list shows the first paragraph as is
        first = " ".join(line.strip() for line in first.splitlines())
    paragraphs = [first]
    for para in rest:
        if para.startswith(("\b", "\f")):
            paragraphs.append(para)
            continue
        lines: list[str] = []
        for line in para.split("\n"):
            own = line.startswith(("uavsim ", "- ", "* ", " ", "\t"))
            if lines and not own:
                lines[-1] += " " + line.strip()
            else:
                lines.append(line)
        paragraphs.append("\n".join(lines))
    return "\n\n".join(paragraphs)


class Command(TyperCommand):
    """A subcommand whose help shows no type label on flags (a flag takes no value, so
    ``<bool>`` only confuses) and may name the registered schemes: ``{learning_schemes}``
    and ``{untrained_schemes}`` in a help text are filled in from the registry when the
    command is used, so ``uavsim --help`` and other commands never import the schemes.
    Its description is re-flowed to the terminal's width (:func:`reflow_help`)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.help = reflow_help(self.help)

    def get_params(self, ctx):  # typer's own (vendored) click types
        params = super().get_params(ctx)
        for p in params:
            if getattr(p, "is_flag", False) and p.metavar is None:
                p.metavar = ""
            if p.param_type_name == "argument" and p.nargs != 1:  # <path>… not <list[Path]>
                label = p.display_type(ctx)
                p.display_type_rich = lambda ctx, label=label: _element_label(label)
            text = getattr(p, "help", None)
            if text and "_schemes}" in text:
                p.help = text.format_map(_registry_names())
        return params

    def parse_args(self, ctx: typer.Context, args: list[str]) -> list[str]:
        """Click's usage errors (a bad number, an unknown or missing option) as one line
        on stderr and exit code 2, instead of typer's boxed usage text."""
        given = list(args)
        try:
            return super().parse_args(ctx, args)
        except UsageError as exc:
            raise fail(usage_message(self, ctx, given, exc)) from None


NUMBER_WORDS = {int: "a whole number", float: "a number"}


def number_kind(param: object) -> type | None:
    """int or float for an integer or float parameter (a list of them included), else
    None (bool, a flag's type, is not a number here)."""
    annotation = getattr(getattr(param, "type_descriptor", None), "annotation", None)
    if get_origin(annotation) in (list, tuple):
        annotation = (get_args(annotation) or (None,))[0]
    return annotation if annotation in NUMBER_WORDS else None


def _param_name(param) -> str:
    """``--steps`` for an option, ``RUN`` for an argument."""
    return param.opts[0] if param.param_type_name == "option" else param.human_readable_name


def _not_a(kind: type, text: str) -> bool:
    try:
        kind(text)
    except ValueError:
        return True
    return False


def number_message(name: str, kind: type, raw: str) -> str:
    """E.g. ``--steps expects a whole number, got '1e5' (write 100000)``."""
    msg = f"{name} expects {NUMBER_WORDS[kind]}, got {raw!r}"
    with contextlib.suppress(ValueError, OverflowError):
        if kind is int and float(raw).is_integer():
            return msg + f" (write {int(float(raw))})"
    return msg


def usage_message(command, ctx: typer.Context, args: list[str], exc: UsageError) -> str:
    """One line for a usage error of ``command`` given ``args``: a value that is not a
    number names its parameter and what it expects; any other error is click's message
    and where the command's help is."""
    param = getattr(exc, "param", None)
    if kind := number_kind(param):
        with contextlib.suppress(UsageError):  # the raw values again, unconverted
            raw = command.make_parser(ctx).parse_args(args=list(args))[0].get(param.name)
            values = raw if isinstance(raw, list | tuple) else [raw]
            bad = [v for v in values if isinstance(v, str) and _not_a(kind, v)]
            if bad:
                return number_message(_param_name(param), kind, bad[0])
    return f"{exc.format_message().rstrip('.')}; see `{ctx.command_path} --help`"


ConfigOpt = Annotated[
    list[Path] | None,
    typer.Option(
        "--config",
        "-c",
        metavar="FILE",
        help="YAML file merged over experiments/default.yaml (repeatable).",
    ),
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--set",
        "-s",
        metavar="KEY=VALUE",
        help="Override one key, e.g. --set channel.p_max_dbm=35 (repeatable).",
    ),
]

SplitOpt = Annotated[
    str | None,
    typer.Option(
        "--split",
        metavar="SPLIT",
        help="Evaluation episodes: test (every table, figure and claim) or validation "
        "(tuning and study decisions); disjoint from each other and from training.",
        show_default="test",
    ),
]

AllowDirtyOpt = Annotated[
    bool,
    typer.Option(
        "--allow-dirty", help="Write into a committed results folder from uncommitted code."
    ),
]
RestartUnfinishedOpt = Annotated[
    bool,
    typer.Option(
        "--restart-unfinished",
        help="Train runs an interrupted call left unfinished from step 0, not from "
        "their last checkpoint (bit-exact results).",
    ),
]


def check_split(split: str | None) -> None:
    """A one-line UserError for a split that is neither test nor validation."""
    from uavsim.errors import UserError, did_you_mean
    from uavsim.result_files import SPLITS

    if split is not None and split not in SPLITS:
        hint = did_you_mean(split, list(SPLITS))
        raise UserError(
            f"--split must be {' or '.join(SPLITS)}, not {split!r}{f' ({hint})' if hint else ''}"
        )


EXIT_USAGE = 2


def figures_dir(results: Path | None, preset: str) -> Path:
    """Where figures go by default: figures/PRESET beside the default results/PRESET, and
    RESULTS/figures beside any other results folder, so that drawing results from
    elsewhere (e.g. ``--results /tmp/q``) never overwrites the committed figures."""
    if results is None or results.resolve() == (Path("results") / preset).resolve():
        return Path("figures") / preset
    return results / "figures"


def fail(message: str) -> typer.Exit:
    """Print ``error: message`` on stderr; the caller raises the returned Exit(2)."""
    typer.secho(f"error: {message}", err=True, fg=typer.colors.RED)
    return typer.Exit(EXIT_USAGE)


@contextlib.contextmanager
def user_errors() -> Iterator[None]:
    """Turn every anticipated failure into one line on stderr and exit code 2."""
    try:
        yield
    except (ConfigError, LayoutError, UserError) as exc:
        raise fail(str(exc)) from None
    except KeyboardInterrupt:
        typer.secho("interrupted; finished results are kept, rerun to continue", err=True)
        sys.exit(130)


def check_batch_options(workers: int, backend: str, ray_address: str | None, dry_run: bool) -> None:
    """The options of a batch of runs (``sweep``, ``reproduce``), checked before anything is
    printed, run or written: a Ray cluster that cannot be reached fails in a second."""
    from uavsim.errors import UserError
    from uavsim.runner.tasks import check_backend

    if workers < 1:
        raise UserError("--workers must be at least 1")
    if not dry_run:
        check_backend(backend, ray_address)


PresetOpt = Annotated[
    str | None,
    typer.Option(
        "--preset",
        "-p",
        metavar="NAME",
        help="Budget preset (experiments/presets): smoke, quick, paper.",
        autocompletion=complete_preset,
    ),
]


def resolve_config(
    config: list[Path] | None, sets: list[str] | None, preset: str | None = None
) -> Config:
    return load_config(config or [], sets or [], preset=preset)
