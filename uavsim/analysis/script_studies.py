"""A section of docs/studies.md for a study made by a script of ``studies/`` rather than
by a study file: its question and command from the script's docstring (or the folder's
README.md), links to its files, and its summary table as the script wrote it.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path

import pandas as pd

SUMMARY_FILES = ("summary.csv", "plateau.csv")  # the table a study folder answers with


def _link(path: Path, doc: Path, text: str) -> str:
    return f"[{text}]({os.path.relpath(path, doc.parent)})"


def _paragraphs(text: str) -> list[str]:
    return [" ".join(p.split()) for p in text.split("\n\n") if p.strip()]


def script_of(folder: Path, scripts: Path) -> Path | None:
    """``studies/NAME.py`` for the folder ``results/P/studies/NAME-WITH-DASHES``."""
    path = scripts / f"{folder.name.replace('-', '_')}.py"
    return path if path.is_file() else None


def question_and_command(folder: Path, scripts: Path) -> tuple[str, str | None]:
    """The script docstring's first paragraph and its usage line, or, for a folder kept
    without a script, the first paragraph of its README.md after the title."""
    script = script_of(folder, scripts)
    if script is not None:
        doc = ast.get_docstring(ast.parse(script.read_text())) or ""
        first, *rest = _paragraphs(doc) or [""]
        usage = next((p for p in rest if p.startswith("python ")), None)
        return first, usage
    readme = folder / "README.md"
    if readme.is_file():
        body = [p for p in _paragraphs(readme.read_text()) if not p.startswith("#")]
        return (body[0] if body else ""), None
    return "", None


def _cell(value: object) -> str:
    if isinstance(value, float):
        return "" if pd.isna(value) else f"{value:.3f}"
    return str(value)


def summary_table(csv: Path) -> list[str]:
    """``csv`` as a markdown table, floats to 3 decimals (the values the script wrote)."""
    df = pd.read_csv(csv)
    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |" for row in df.itertuples(False)]
    return lines


def heading(folder: Path, scripts: Path) -> str:
    """The section's title: the folder's name and what made it."""
    return f"{folder.name} ({'script' if script_of(folder, scripts) else 'kept runs'})"


def anchor(folder: Path, scripts: Path) -> str:
    """The section's anchor in docs/studies.md, as GitHub's markdown renders it."""
    return heading(folder, scripts).lower().replace(" ", "-").replace("(", "").replace(")", "")


def script_study_section(folder: Path, doc: Path, scripts: Path) -> list[str]:
    """The lines of ``folder``'s section in docs/studies.md."""
    question, command = question_and_command(folder, scripts)
    script = script_of(folder, scripts)
    lines = ["", f"## {heading(folder, scripts)}", ""]
    lines += [f"**Question.** {question or 'see its files.'}", ""]
    if script is not None:
        run = f" Run: `{command}`" if command else ""
        lines += [f"**Script.** {_link(script, doc, f'studies/{script.name}')}.{run}", ""]
    files = sorted(p for p in folder.iterdir() if p.is_file())
    lines.append("**Results.** " + ", ".join(_link(p, doc, p.name) for p in files) + ".")
    summary = next((folder / n for n in SUMMARY_FILES if (folder / n).is_file()), None)
    if summary is not None:
        lines += ["", f"**Answer** (`{summary.name}`).", "", *summary_table(summary)]
    return lines
