"""Markdown pieces shared by the generated pages (docs/results.md, docs/studies.md)."""

from __future__ import annotations

import os
from pathlib import Path


def link(path: Path, doc: Path, text: str | None = None) -> str:
    """A markdown link from the page ``doc`` to ``path``, shown as ``text`` (default: the
    relative path, as code)."""
    rel = os.path.relpath(path, doc.parent)
    return f"[{text or f'`{rel}`'}]({rel})"
