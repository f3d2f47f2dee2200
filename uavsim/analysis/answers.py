"""A study's written answer with its numbers filled in from the result files.

A study file may carry ``answer:``, prose whose numbers are placeholders, so that no result
is typed by hand: ``uavsim report`` fills them from the files and a test regenerates the
page. A placeholder is ``{{ KIND FILE COLUMN=VALUE ... [col=C] [fmt=F] }}``:

- ``ci``: the selected row's value with its 95 % interval, as the tables print it
  ("0.536 [0.516, 0.556]", or "(too few seeds: n)" below 3 seeds). The value is ``col``
  (default ``mean``, else ``diff``), the bounds ``ci_low`` and ``ci_high``; differences
  print their sign.
- ``cell``: one value of the selected row (``col``, required).
- ``avg``, ``median``, ``min``, ``max``: that statistic of ``col`` over every selected
  row (say a metric over seeds, or a diagnostic over every update of every run).
- ``count``: how many rows are selected.

``FILE`` is one of the study's own files (``@csv``, ``@summary``, ``@paired``,
``@points``) or a path below the preset's results folder (``studies/NAME/summary.csv``);
a path with ``*`` reads every file it matches as one table (each run's
``sweeps/NAME/SCHEME/x1-s*/diagnostics.csv``).
The selection ``COLUMN=VALUE`` compares numbers as numbers; ``COLUMN>VALUE`` and
``COLUMN<VALUE`` select by a bound (``count … ci_low>0``: the rows whose interval lies
above 0), ``COLUMN=A|B`` by any of its values; ``ci`` and ``cell`` need exactly one
row. ``fmt`` is a Python format spec (default ``.3f``; ``+.3f`` for a difference; ``.0f``
for a count; ``s`` for text, such as a verdict of ``claims.csv``).
"""

from __future__ import annotations

import re
import shlex
from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from uavsim.analysis.stats import interval_text
from uavsim.errors import UserError

PLACEHOLDER = re.compile(r"\{\{(.*?)\}\}", re.S)
STATISTICS = {"avg": "mean", "median": "median", "min": "min", "max": "max"}
KINDS = ("ci", "cell", "count", *STATISTICS)
OWN_FILES = {"@csv": ".csv", "@summary": ".summary.csv", "@paired": ".paired.csv",
             "@points": ".points.csv"}  # fmt: skip
SEED_COLUMNS = ("n_seeds", "min_seeds", "seeds", "learned_seeds")  # seeds a row's interval rests on


def _table(name: str, csv: Path, results: Path) -> pd.DataFrame:
    """The table a placeholder names: one of the study's own files (``@summary``), a file
    below ``results``, or every file a pattern with ``*`` matches there, as one table."""
    if name.startswith("@") and name not in OWN_FILES:
        raise ValueError(f"unknown file {name}: use one of {', '.join(OWN_FILES)} or a path")
    if name == "@csv":
        paths = [csv]
    elif name in OWN_FILES:
        paths = [csv.with_suffix(OWN_FILES[name])]
    elif "*" in name:
        paths = sorted(results.glob(name))
    else:
        paths = [results / name]
    if not paths or not all(p.is_file() for p in paths):
        missing = next((p for p in paths if not p.is_file()), results / name)
        raise ValueError(f"{missing} does not exist: run the study (its command is in its header)")
    return pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)


CONDITION = re.compile(r"([^=<>]+)([=<>])(.*)", re.S)


def _select(df: pd.DataFrame, where: list[tuple[str, str, str]]) -> pd.DataFrame:
    """The rows of ``df`` that meet every ``(column, op, value)`` of ``where``: ``=``
    equals one of the values ``A|B`` (numbers as numbers), ``<`` and ``>`` compare with
    a number."""
    keep = pd.Series(True, index=df.index)
    for column, op, value in where:
        if column not in df.columns:
            raise ValueError(f"no column {column!r} (columns: {', '.join(df.columns)})")
        numeric = pd.api.types.is_numeric_dtype(df[column])
        if op == "=":  # A|B: any of them
            values = value.split("|")
            if numeric:
                keep &= df[column].isin([float(v) for v in values])
            else:
                keep &= df[column].astype(str).isin(values)
        else:  # a missing or non-numeric value is not selected
            number = pd.to_numeric(df[column], errors="coerce")
            keep &= number < float(value) if op == "<" else number > float(value)
    return df[keep]


def _one(rows: pd.DataFrame) -> pd.Series:
    if len(rows) != 1:
        raise ValueError(f"selects {len(rows)} rows, not 1: narrow it with COLUMN=VALUE")
    return rows.iloc[0]


def _own_seeds(csv: Path, row: pd.Series) -> int:
    """The seeds of a paired row's own scheme at its point (the study's summary): its
    ``min_seeds`` also counts the reference's, one for a planner."""
    summary = pd.read_csv(csv.with_suffix(".summary.csv"))
    own = _select(summary, [("x", "=", str(row["x"])), ("scheme", "=", str(row["scheme"]))])
    return int(own["n_seeds"].iloc[0]) if len(own) == 1 else int(row["min_seeds"])


def fill_placeholder(
    text: str, csv: Path, results: Path, learns: Mapping[str, bool] | None = None
) -> str:
    """The value that one placeholder's ``text`` (between the braces) names. ``learns``
    says which schemes learn: only theirs print "too few seeds" (as the tables do)."""
    words = shlex.split(text)
    if len(words) < 2 or words[0] not in KINDS:
        raise ValueError(f"write {{{{ KIND FILE COLUMN=VALUE ... }}}}, KIND one of {KINDS}")
    kind, name, *pairs = words
    opts: dict[str, str] = {}
    where: list[tuple[str, str, str]] = []
    for pair in pairs:
        match = CONDITION.fullmatch(pair)
        if not match:
            raise ValueError(f"{pair!r} is not COLUMN=VALUE, COLUMN<VALUE or COLUMN>VALUE")
        column, op, value = match.groups()
        if column in ("col", "fmt") and op == "=":
            opts[column] = value
        else:
            where.append((column, op, value))
    col, fmt = opts.get("col"), opts.get("fmt")
    rows = _select(_table(name, csv, results), where)
    if kind == "count":
        return f"{len(rows):{fmt or '.0f'}}"
    if kind == "ci":
        row = _one(rows)
        col = col or ("mean" if "mean" in row.index else "diff")
        fmt = fmt or ("+.3f" if col == "diff" else ".3f")
        seeds = next((int(row[c]) for c in SEED_COLUMNS if c in row.index), 99)
        learned = (learns or {}).get(str(row.get("scheme")), True)
        if name == "@paired" and not (learns or {}).get(str(row.get("reference")), True):
            seeds = _own_seeds(csv, row)  # a planner's one seed is no shortage of seeds
        return interval_text(row[col], row["ci_low"], row["ci_high"], seeds, learned, fmt)
    if col is None:
        raise ValueError(f"{kind} needs col=COLUMN")
    if col not in rows.columns:
        raise ValueError(f"no column {col!r} (columns: {', '.join(rows.columns)})")
    if kind == "cell":
        return f"{_one(rows)[col]:{fmt or '.3f'}}"
    if rows.empty:
        raise ValueError("selects no rows")
    return f"{getattr(rows[col], STATISTICS[kind])():{fmt or '.3f'}}"


def fill_answer(
    answer: str, study: Path, csv: Path, results: Path, learns: Mapping[str, bool] | None = None
) -> str:
    """``answer`` with every placeholder filled from the files of the study ``study``
    (its sweep CSV ``csv``, results folder ``results``), its paragraphs each on one line
    (a markdown table keeps its rows, a list its items).
    A placeholder that does not resolve is an error naming the study and the placeholder."""

    def one(match: re.Match[str]) -> str:
        try:
            return fill_placeholder(match.group(1), csv, results, learns)
        except (ValueError, KeyError) as exc:
            raise UserError(f"{study.name}: answer: {match.group(0)}: {exc}") from None

    paragraphs = re.split(r"\n\s*\n", answer.strip())  # laid out before it is filled, so
    # that a value at the start of a line ("156.") is no list item
    return PLACEHOLDER.sub(one, "\n\n".join(_paragraph(p) for p in paragraphs))


LIST_ITEM = re.compile(r"(?:\d+\.|[-*]) ")


def _paragraph(text: str) -> str:
    """A paragraph on one line; a markdown table (every line starts with |) keeps its rows;
    a list (its first line starts with ``1. `` or ``- ``) keeps one line per item."""
    lines = [line.strip() for line in text.strip().splitlines()]
    if all(line.startswith("|") for line in lines):
        return "\n".join(lines)
    if LIST_ITEM.match(lines[0]):
        items: list[list[str]] = []
        for line in lines:
            if LIST_ITEM.match(line) or not items:
                items.append([])
            items[-1].append(line)
        return "\n".join(" ".join(" ".join(item).split()) for item in items)
    return " ".join(text.split())
