"""Sections of docs/studies.md for the studies made by a script of ``studies/`` rather
than by a study file: each one's question and command from the script's docstring (or,
for runs kept without a script, from their folder's README.md), links to its files, and
its small tables as the script wrote them.

A script study's files are either a folder ``results/P/studies/NAME`` or, for a script
writing into ``results/benchmarks``, the files ``results/benchmarks/STEM*`` beside its
``STEM.csv`` (``energy_gap.py`` → ``energy_gap.csv``, ``energy_gap_split.csv``, …).
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from uavsim.analysis.markdown import link as _link

MAX_TABLE_ROWS = 40  # a longer CSV (one row per episode or slot) is linked, not printed


@dataclass(frozen=True)
class ScriptStudy:
    name: str  # the folder's name, or the script's stem with dashes
    files: tuple[Path, ...]
    script: Path | None  # studies/NAME.py, if the checkout has it
    readme: Path | None  # the folder's README.md, for runs kept without a script

    @property
    def heading(self) -> str:
        return f"{self.name} ({'script' if self.script else 'kept runs'})"

    @property
    def anchor(self) -> str:
        """The section's anchor in docs/studies.md, as GitHub renders the heading."""
        return self.heading.lower().replace(" ", "-").replace("(", "").replace(")", "")


def script_studies(results: Path, scripts: Path) -> list[ScriptStudy]:
    """The folders of ``results/studies`` and the flat outputs in ``results/benchmarks``
    of every script of ``scripts`` (studies/*.py) that wrote one."""
    out = []
    for folder in sorted(p for p in (results / "studies").glob("*") if p.is_dir()):
        script = scripts / f"{folder.name.replace('-', '_')}.py"
        readme = folder / "README.md"
        out.append(ScriptStudy(
            folder.name, tuple(sorted(p for p in folder.iterdir() if p.is_file())),
            script if script.is_file() else None, readme if readme.is_file() else None,
        ))  # fmt: skip
    benchmarks = results.parent / "benchmarks"
    for script in sorted(scripts.glob("*.py")):
        if (benchmarks / f"{script.stem}.csv").is_file():
            files = sorted(
                p for p in benchmarks.glob(f"{script.stem}*") if p.suffix in (".csv", ".png")
            )
            out.append(ScriptStudy(script.stem.replace("_", "-"), tuple(files), script, None))
    return out


def _paragraphs(text: str) -> list[str]:
    return [" ".join(p.split()) for p in text.split("\n\n") if p.strip()]


def question_and_command(study: ScriptStudy) -> tuple[str, str | None]:
    """The script docstring's first paragraph and its usage line, or the first paragraph
    of the kept folder's README.md after its title."""
    if study.script is not None:
        doc = ast.get_docstring(ast.parse(study.script.read_text())) or ""
        first, *rest = _paragraphs(doc) or [""]
        return first, next((p for p in rest if p.startswith("python ")), None)
    if study.readme is not None:
        body = [p for p in _paragraphs(study.readme.read_text()) if not p.startswith("#")]
        return (body[0] if body else ""), None
    return "", None


def _cell(value: object) -> str:
    if isinstance(value, float):
        return "" if pd.isna(value) else f"{value:.3f}"
    return str(value)


def csv_table(csv: Path) -> list[str]:
    """``csv`` as a markdown table, floats to 3 decimals (the values the script wrote)."""
    df = pd.read_csv(csv)
    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |" for row in df.itertuples(False)]
    return lines


def _rows(csv: Path) -> int:
    with csv.open() as f:
        return sum(1 for _ in f) - 1


def script_study_section(study: ScriptStudy, doc: Path) -> list[str]:
    """The lines of ``study``'s section in docs/studies.md (``doc``)."""
    question, command = question_and_command(study)
    lines = ["", f"## {study.heading}", "", f"**Question.** {question or 'see its files.'}", ""]
    if study.script is not None:
        run = f" Run: `{command}`" if command else ""
        link = _link(study.script, doc, f"studies/{study.script.name}")
        lines += [f"**Script.** {link}.{run}", ""]
    lines.append("**Results.** " + ", ".join(_link(p, doc, p.name) for p in study.files) + ".")
    tables = [p for p in study.files if p.suffix == ".csv" and _rows(p) <= MAX_TABLE_ROWS]
    if tables:
        lines += ["", "**Answer.**"]
    for csv in tables:
        lines += ["", f"`{csv.name}`:", "", *csv_table(csv)]
    return lines
