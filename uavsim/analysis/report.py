"""``docs/results.md`` from the result files of one preset (``uavsim report``): the
evaluation table of the default scenario, the claims with their labels, the sweeps (every
point's mean with its interval, the budget and which runs had plateaued) and an index of
the studies. Nothing in it is typed by hand; a test regenerates it and compares.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from uavsim.analysis.answers import fill_answer
from uavsim.analysis.budgets import budget_note, learned_runs
from uavsim.analysis.markdown import link as _link
from uavsim.analysis.script_studies import script_studies, script_study_section
from uavsim.analysis.stats import MIN_SEEDS, interval_text
from uavsim.config.loader import yaml_load
from uavsim.errors import UserError
from uavsim.result_files import RunFolder, read_result_csv, read_result_json

PAPER_SWEEPS = ("uav-count", "ud-count", "antennas", "power", "obstacle-height", "rect-count")
BEYOND_SWEEPS = ("spectrum",)


def provenance(results: Path) -> str:
    """How many run folders made the files, from how many commits, and whether every
    manifest is clean and trained in one go."""
    manifests = [
        read_result_json(m, "retrain that run or restore the file")
        for part in ("runs", "sweeps")
        for m in sorted((results / part).rglob(RunFolder.MANIFEST))
    ]
    commits = {(m.get("git") or {}).get("commit") for m in manifests}
    dirty = sum(bool((m.get("git") or {}).get("dirty")) for m in manifests)
    resumed = sum(bool(m.get("resumes")) for m in manifests)
    return (
        f"{len(manifests)} run folders (`runs/` and `sweeps/`), made from {len(commits)} "
        f"commit(s); {dirty} from a dirty tree, {resumed} resumed from a checkpoint."
    )


def claims_table(results: Path) -> list[str]:
    """Claim, statement and verdict of each row of ``claims.md`` (its numbers and rules
    stay there)."""
    path = results / "claims.md"
    if not path.is_file():
        return ["No `claims.md` yet: `uavsim claims --results RESULTS` writes it."]
    rows = ["| claim | verdict |", "|---|---|"]
    for line in path.read_text().splitlines():
        if line.startswith("| **C"):
            cells = [c.strip() for c in line.strip("|").split(" | ")]
            rows.append(f"| {cells[0]} | {cells[1]} |")
    return rows


def _learns(csv: Path, df: pd.DataFrame) -> dict[str, bool]:
    """Per scheme of a sweep CSV, whether it learns (its first run's manifest)."""
    out = {}
    for scheme, rows in df.groupby("scheme"):
        manifest = RunFolder(csv.parent / str(rows["run_dir"].iloc[0])).read_manifest()
        out[scheme] = manifest.get("algo") is not None
    return out


def learned_schemes(results: Path) -> dict[str, bool]:
    """Per scheme in any sweep of ``results``, whether it learns (one manifest each)."""
    out: dict[str, bool] = {}
    for csv in sorted((results / "sweeps").glob("*.csv")):
        if csv.name.count(".") > 1 and not csv.name.endswith(".validation.csv"):
            continue  # a summary, paired or points file
        df = read_result_csv(csv, ["scheme", "run_dir"], "rerun the sweep")
        todo = df[~df["scheme"].isin(list(out))]
        if not todo.empty:
            out.update(_learns(csv, todo))
    return out


def sweep_section(results: Path, name: str, doc: Path, figures: Path) -> list[str]:
    """One sweep: what it varies, its figure, seeds and budget, and a table of every
    scheme's mean satisfaction per point with its interval."""
    csv = results / "sweeps" / f"{name}.csv"
    meta = read_result_json(csv.with_suffix(".json"), f"run `uavsim sweep {name}`")
    df = read_result_csv(csv, ["x", "scheme", "seed", "run_dir"], f"run `uavsim sweep {name}`")
    summary = read_result_csv(
        csv.with_suffix(".summary.csv"), ["x", "scheme", "n_seeds", "mean", "ci_low", "ci_high"]
    )
    learns = _learns(csv, df)
    label = str(meta.get("label", "x")).replace("$", "")
    fig = figures / f"{meta.get('figure') or name}.png"
    head = f"### {name}: {label} ({meta.get('key')})"
    lines = [head, ""]
    where = _link(fig, doc, "figure") if fig.is_file() else "no figure"
    lines.append(
        f"{len(df)} runs, {_link(csv, doc)} ({where}); " + budget_note(learned_runs(csv, df)) + "."
    )
    xs = sorted(summary["x"].unique())
    lines += ["", "| scheme | " + " | ".join(f"{x:g}" for x in xs) + " |"]
    lines.append("|---|" + "---|" * len(xs))
    for scheme, g in summary.groupby("scheme", sort=False):
        by = g.set_index("x")
        cells = [
            interval_text(
                by.at[x, "mean"], by.at[x, "ci_low"], by.at[x, "ci_high"],
                int(by.at[x, "n_seeds"]), learns.get(scheme, True),
            )
            if x in by.index else "–"
            for x in xs
        ]  # fmt: skip
        lines.append(f"| {scheme} | " + " | ".join(cells) + " |")
    return lines


def study_index(results: Path, studies: Path, doc: Path, figures: Path) -> list[str]:
    """Every study file of ``studies`` with its question (title), the episodes it reads
    and its result files in ``results`` (or that it has none yet)."""
    rows = ["| study | question | episodes | result files |", "|---|---|---|---|"]
    for path in sorted(studies.glob("*.yaml")):
        spec = yaml_load(path.read_text()) or {}
        found, split = study_files(path, results, spec)
        csv = found or results / "sweeps" / f"{path.stem}.csv"
        files = []
        for suffix in (".csv", ".summary.csv", ".paired.csv", ".points.csv"):
            p = csv.with_suffix(suffix) if suffix != ".csv" else csv
            if p.is_file():
                files.append(_link(p, doc, suffix.lstrip(".")))
        fig = figures / f"{path.stem}.png"
        if fig.is_file():
            files.append(_link(fig, doc, "figure"))
        title = str(spec.get("title") or spec.get("label") or path.stem).replace("|", "/")
        rows.append(
            f"| [{path.stem}](studies.md#{path.stem}) | {title} | {split} | "
            + (", ".join(files) or "not run into these results")
            + " |"
        )
    scripted = script_studies(results, study_scripts(studies))
    if scripted:
        rows += [
            "",
            "Studies made by a script of `studies/` (each has its section in studies.md):",
            "",
        ]
        rows += [f"- [{s.name}](studies.md#{s.anchor}): "
                 + ", ".join(_link(p, doc, p.name) for p in s.files) for s in scripted]  # fmt: skip
    return rows


def study_scripts(studies: Path) -> Path:
    """The checkout's ``studies/`` scripts beside ``experiments/studies``."""
    return studies.parent.parent / "studies"


def _question(text: str) -> str:
    """A study file's header comment (its question and how to run it), as one text."""
    lines = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        lines.append(line.lstrip("#").strip())
    return " ".join(x for x in lines if x)


def study_files(path: Path, results: Path, spec: dict | None = None) -> tuple[Path | None, str]:
    """(the study's CSV in results/PRESET or results/benchmarks, or None; its split).
    ``spec``: the study file already parsed, else it is read here."""
    if spec is None:
        spec = yaml_load(path.read_text()) or {}
    split = spec.get("split", "test")
    stem = path.stem + ("" if split == "test" else f".{split}")
    for root in (results, results.parent / "benchmarks"):
        csv = root / "sweeps" / f"{stem}.csv"
        if csv.is_file():
            return csv, split
    return None, split


def _answer(csv: Path, points: list[dict] | None) -> list[str]:
    """Each scheme's mean satisfaction per point with its interval (labels from the study
    file's ``points``, else from the JSON its run wrote), and, where the study writes
    them, each point against its first."""
    meta = read_result_json(csv.with_suffix(".json"), "rerun the study")
    summary = read_result_csv(
        csv.with_suffix(".summary.csv"), ["x", "scheme", "n_seeds", "mean", "ci_low", "ci_high"]
    )
    df = read_result_csv(csv, ["x", "scheme", "seed", "run_dir"], "rerun the study")
    learns = _learns(csv, df)
    labels = {float(q["x"]): q.get("label") for q in points or meta.get("points") or []}
    name = lambda x: labels.get(float(x)) or f"{meta.get('key') or 'x'} = {x:g}"  # noqa: E731
    lines = ["| point | scheme | seeds | mean satisfaction [95 %] |", "|---|---|---|---|"]
    for r in summary.sort_values(["x", "scheme"]).itertuples():
        text = interval_text(
            r.mean, r.ci_low, r.ci_high, int(r.n_seeds), learns.get(r.scheme, True)
        )
        lines.append(f"| {name(r.x)} | {r.scheme} | {r.n_seeds} | {text} |")
    points = csv.with_suffix(".points.csv")
    if points.is_file():
        t = read_result_csv(points, ["scheme", "x", "reference", "metric", "seeds", "diff"])
        lines += ["", "| point − first point | scheme | metric | difference [95 %] |",
                  "|---|---|---|---|"]  # fmt: skip
        for r in t.itertuples():
            text = interval_text(r.diff, r.ci_low, r.ci_high, int(r.seeds), spec="+.3f")
            lines.append(f"| {name(r.x)} | {r.scheme} | {r.metric} | {text} |")
    return lines


def studies_markdown(
    results: Path, preset: str, doc: Path, figures: Path, studies: Path,
    learns: dict[str, bool] | None = None,
) -> str:  # fmt: skip
    """docs/studies.md: one section per study file: its question, its file, its result
    files and figure, and its answer as tables from the files. ``learns``: the schemes
    that learn (:func:`learned_schemes`), read here if an answer needs it."""
    lines = [
        "# Studies",
        "",
        f"Generated by `uavsim report --preset {preset}` from the study files in "
        f"{_link(studies, doc)} and their results; do not edit: a test regenerates this "
        "page and compares. Each study changes one thing per point; what each answer "
        "means: [model.md §6](model.md#6-known-limitations) and §7.",
    ]
    for path in sorted(studies.glob("*.yaml")):
        text = path.read_text()
        spec = yaml_load(text) or {}
        csv, split = study_files(path, results, spec)
        lines += ["", f"## {path.stem}", "", f"**Question.** {_question(text)}", ""]
        lines.append(f"**File.** {_link(path, doc)} ({split} episodes).")
        if csv is None:
            lines += ["", "**Answer.** Not run into these results: run the command above."]
            continue
        files = [_link(csv, doc)] + [
            _link(csv.with_suffix(x), doc, x.lstrip("."))
            for x in (".summary.csv", ".paired.csv", ".points.csv")
            if csv.with_suffix(x).is_file()
        ]
        fig = figures / f"{path.stem}.png"
        lines += ["", "**Results.** " + ", ".join(files)
                  + (f"; {_link(fig, doc, 'figure')}" if fig.is_file() else "") + "."]  # fmt: skip
        answer = spec.get("answer")
        lines += ["", "**Answer.**", ""]
        if answer:
            if learns is None:  # read once per page, and only if a study has an answer
                learns = learned_schemes(results)
            lines += [fill_answer(str(answer), path, csv, results, learns), ""]
        lines += _answer(csv, spec.get("points"))
    for study in script_studies(results, study_scripts(studies)):
        lines += script_study_section(study, doc)
    return "\n".join(lines).rstrip() + "\n"


def report_markdown(results: Path, preset: str, doc: Path, figures: Path, studies: Path) -> str:
    """The whole of ``doc`` (docs/results.md) from ``results`` (results/PRESET)."""
    evaluation = results / "evaluation.md"
    if not evaluation.is_file():
        raise UserError(f"no {evaluation}; run `uavsim reproduce --preset {preset}` first")
    lines = [
        f"# Results of the {preset} preset",
        "",
        f"Generated by `uavsim report --preset {preset}` from the files in "
        f"{_link(results, doc)}; do not edit: a test regenerates this page and compares. "
        f"What the numbers mean, scheme by scheme and study by study: "
        f"[model.md §6](model.md#6-known-limitations). {provenance(results)}",
        "",
        "## Default scenario",
        "",
        f"From {_link(evaluation, doc)} (and {_link(results / 'evaluation_paired.csv', doc)}).",
        "",
        evaluation.read_text().strip(),
        "",
        "## The paper's claims",
        "",
        f"Verdicts from {_link(results / 'claims.md', doc)}, which gives each rule and its "
        f"numbers. A learned scheme with fewer than {MIN_SEEDS} training seeds cannot "
        "decide a claim.",
        "",
        *claims_table(results),
        "",
        "## Sweeps",
        "",
    ]
    for name in (*PAPER_SWEEPS, *BEYOND_SWEEPS):
        if (results / "sweeps" / f"{name}.csv").is_file():
            lines += [*sweep_section(results, name, doc, figures), ""]
    lines += [
        "## Studies",
        "",
        "Each study file changes one thing per point; run it by `uavsim sweep "
        f"experiments/studies/NAME.yaml --preset {preset}`.",
        "",
        *study_index(results, studies, doc, figures),
    ]
    return "\n".join(lines).rstrip() + "\n"


def findings_template(studies: Path, preset: str) -> Path:
    """The prose of docs/findings.md for ``preset``: ``experiments/findings/PRESET.md``,
    beside ``studies`` (experiments/studies)."""
    return studies.parent / "findings" / f"{preset}.md"


def findings_markdown(results: Path, template: Path, learns: dict[str, bool] | None = None) -> str:
    """docs/findings.md: ``template``'s prose with every placeholder filled from the files
    below ``results`` (its links are written for docs/); ``learns`` as for
    :func:`studies_markdown`."""
    if learns is None:
        learns = learned_schemes(results)
    text = fill_answer(template.read_text(), template, results / "evaluation.csv", results, learns)
    return text.rstrip() + "\n"


def write_report(results: Path, preset: str, doc: Path, figures: Path, studies: Path) -> list[Path]:
    """``doc`` (docs/results.md), docs/studies.md beside it, and docs/findings.md if the
    preset has a findings template (:func:`findings_template`)."""
    doc.parent.mkdir(parents=True, exist_ok=True)
    learns = learned_schemes(results)  # read once for both pages that fill placeholders
    pages = {doc: report_markdown(results, preset, doc, figures, studies)}
    page = doc.with_name("studies.md")
    pages[page] = studies_markdown(results, preset, page, figures, studies, learns)
    if (template := findings_template(studies, preset)).is_file():
        pages[doc.with_name("findings.md")] = findings_markdown(results, template, learns)
    for path, text in pages.items():  # every page is filled before one is written
        path.write_text(text)
    return list(pages)
