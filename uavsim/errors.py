"""User-facing errors: the CLI prints their message as one line and exits with code 2."""

from __future__ import annotations

import difflib
import sys
from collections.abc import Callable, Iterable


class UserError(ValueError):
    """Something the user asked for cannot be done; the message says what to do."""


def did_you_mean(word: object, known: Iterable[str]) -> str | None:
    """``"did you mean 'x'?"`` for the known name closest to ``word``, or None."""
    close = difflib.get_close_matches(str(word), list(known), 1)
    return f"did you mean {close[0]!r}?" if close else None


def suggestion(word: object, known: Iterable[str]) -> str:
    """``" (did you mean 'x'?)"`` to append to a message about ``word``, or ``""``."""
    close = did_you_mean(word, known)
    return f" ({close})" if close else ""


def run_script(main: Callable[[], object]) -> None:
    """Run a script's ``main()`` (``studies/*.py``): a :class:`UserError` becomes one line
    on stderr and exit code 2, as the uavsim commands do."""
    try:
        main()
    except UserError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(2)
