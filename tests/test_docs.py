"""docs/model.md maps each equation to the code that computes it: every function it names
next to a file (`uavsim/….py` · `name`) is defined in that file, so the map cannot rot;
and every relative link of README.md and docs/*.md points to a file that exists."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL_MD = ROOT / "docs" / "model.md"
REFERENCE = re.compile(r"`(uavsim/[\w/]+\.py)` · ((?:`[\w.]+`(?:, )?)+)")


def defined_names(path: Path) -> set[str]:
    """Top-level functions, classes and assignments, and ``Class.member`` of ``path``."""
    names: set[str] = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            names.add(node.name)
        elif isinstance(node, ast.ClassDef):
            names.add(node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef | ast.AsyncFunctionDef):
                    names.add(f"{node.name}.{item.name}")
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    names.add(f"{node.name}.{item.target.id}")
        elif isinstance(node, ast.Assign | ast.AnnAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names |= {t.id for t in targets if isinstance(t, ast.Name)}
    return names


def references() -> list[tuple[str, str]]:
    out = []
    for path, names in REFERENCE.findall(MODEL_MD.read_text()):
        out += [(path, name) for name in re.findall(r"`([\w.]+)`", names)]
    return out


def test_model_md_names_only_code_that_exists() -> None:
    refs = references()
    assert len(refs) > 40  # the equation table and §1–§5 name many functions
    missing = [
        f"{path} · {name}"
        for path, name in refs
        if not (ROOT / path).is_file() or name not in defined_names(ROOT / path)
    ]
    assert not missing, missing


LINK = re.compile(r"\]\(([^)\s]+)\)")


def test_every_relative_link_of_the_readme_and_docs_resolves() -> None:
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    assert len(pages) > 5
    broken, checked = [], 0
    for page in pages:
        for target in LINK.findall(page.read_text()):
            if re.match(r"[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                continue  # a URL or an anchor of the same page
            checked += 1
            if not (page.parent / target.split("#")[0]).exists():
                broken.append(f"{page.relative_to(ROOT)}: {target}")
    assert checked > 50 and not broken, broken


def test_the_readme_links_every_doc() -> None:
    readme = (ROOT / "README.md").read_text()
    docs = readme[readme.index("## Documentation") :]
    for page in (ROOT / "docs").glob("*.md"):
        assert f"](docs/{page.name})" in docs, page.name


def test_the_readme_results_table_is_the_committed_evaluation_table() -> None:
    """The headline table is copied from results/quick/evaluation.md, which `uavsim
    reproduce --preset quick` writes: a regenerated table the README has not caught up
    with fails here (so does a hand-edited number)."""
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Results") : readme.index("## Schemes")]
    rows = [line for line in section.splitlines() if line.startswith("|")]
    table = (ROOT / "results" / "quick" / "evaluation.md").read_text().splitlines()
    start = table.index(rows[0])
    assert len(rows) > 10 and table[start : start + len(rows)] == rows
    assert not table[start + len(rows)].startswith("|")  # the whole table


def test_the_heuristics_description_quotes_its_config_defaults() -> None:
    """docs/model.md describes `heuristic` by its config keys and their defaults
    (`key` = value): each quoted value is the default of that key in heuristic:."""
    from uavsim.config.loader import load_config

    text = MODEL_MD.read_text()
    part = text[text.index("**`heuristic`** (") : text.index("A failed UAV gets a zero command.")]
    quoted = re.findall(r"`(\w+)` =\s+([\d.]+)", part)
    defaults = load_config().heuristic.model_dump()
    assert len(quoted) >= 15, quoted
    wrong = [(k, v, defaults.get(k)) for k, v in quoted if defaults.get(k) != float(v)]
    assert not wrong, wrong


LAYER_LINE = re.compile(r"^\s*(\d)?\s+([a-z_]+)\s+uavsim/")


def drawn_layers(text: str) -> dict[str, int]:
    """The part → rank of the layer drawing in ``text`` (a line without a rank shares the
    rank above it)."""
    drawing = text.split("```")[1]  # the first code block
    ranks, rank = {}, None
    for line in drawing.splitlines():
        if m := LAYER_LINE.match(line):
            rank = int(m.group(1)) if m.group(1) else rank
            ranks[m.group(2)] = rank
    return ranks


def test_the_layer_drawings_are_the_layering_tests_ranks() -> None:
    """README's Layering and docs/architecture.md draw the ranks that
    tests/test_layering.py enforces: a part moved in one must move in the others."""
    import test_layering

    readme = (ROOT / "README.md").read_text().split("## Layering")[1]
    page = (ROOT / "docs" / "architecture.md").read_text().split("## Layers")[1]
    assert drawn_layers(readme) == test_layering.RANK
    assert drawn_layers(page) == test_layering.RANK


def test_the_architecture_page_names_modules_that_exist() -> None:
    """Every `runner.x`, `analysis.x`, … module and `module.Name` the page names exists."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    names = set(
        re.findall(
            r"`((?:config|sim|envs|schemes|runner|analysis|plotting|result_files)"
            r"(?:\.\w+)*)`",
            text,
        )
    )
    names = {n for n in names if n.rsplit(".", 1)[-1] not in {"yaml", "csv", "json", "md"}}
    assert len(names) > 15
    for name in sorted(names):
        parts = name.split(".")
        for cut in range(len(parts), 0, -1):
            mod = ROOT / "uavsim" / Path(*parts[:cut])
            if mod.with_suffix(".py").is_file() or (mod / "__init__.py").is_file():
                break
        else:
            raise AssertionError(f"{name}: no such module")
        path = mod.with_suffix(".py") if mod.with_suffix(".py").is_file() else mod / "__init__.py"
        rest = parts[cut:]
        if rest:
            assert rest[0] in defined_names(path), f"{name}: {rest[0]} not in {path}"


def test_docs_results_md_is_what_uavsim_report_writes_from_the_committed_files() -> None:
    """docs/results.md is generated (`uavsim report --preset quick`): a changed result
    file, or an edit by hand, fails here until the page is regenerated."""
    from uavsim.analysis.report import report_markdown

    doc = ROOT / "docs" / "results.md"
    text = report_markdown(
        ROOT / "results" / "quick", "quick", doc, ROOT / "figures" / "quick",
        ROOT / "experiments" / "studies",
    )  # fmt: skip
    assert text == doc.read_text(), "run `uavsim report --preset quick`"


def test_docs_studies_md_is_what_uavsim_report_writes_from_the_committed_files() -> None:
    """docs/studies.md (one section per study file: question, file, results, answer) is
    generated too; a new study file or result fails here until it is regenerated."""
    from uavsim.analysis.report import studies_markdown

    doc = ROOT / "docs" / "studies.md"
    text = studies_markdown(
        ROOT / "results" / "quick", "quick", doc, ROOT / "figures" / "quick",
        ROOT / "experiments" / "studies",
    )  # fmt: skip
    assert text == doc.read_text(), "run `uavsim report --preset quick`"
    from uavsim.analysis.script_studies import script_studies

    files = len(list((ROOT / "experiments" / "studies").glob("*.yaml")))
    scripted = len(script_studies(ROOT / "results" / "quick", ROOT / "studies"))
    assert text.count("\n## ") == files + scripted  # a section per study file and script study


def test_docs_findings_md_is_its_template_filled_from_the_committed_files() -> None:
    """docs/findings.md is experiments/findings/quick.md with its placeholders filled by
    `uavsim report --preset quick`; the template types no result: every number with a
    decimal point or a sign is a placeholder."""
    import re

    from uavsim.analysis.answers import PLACEHOLDER
    from uavsim.analysis.report import findings_markdown

    template = ROOT / "experiments" / "findings" / "quick.md"
    text = findings_markdown(ROOT / "results" / "quick", template)
    assert text == (ROOT / "docs" / "findings.md").read_text(), "run `uavsim report --preset quick`"
    assert "{{" not in text
    prose = PLACEHOLDER.sub("", template.read_text())
    typed = re.findall(r"(?<![\w.])[+−-]?\d+\.\d+|(?<![\w.])[+−]\d+", prose)
    assert not typed, f"type these as placeholders: {typed}"
    assert len(PLACEHOLDER.findall(template.read_text())) >= 30


def test_the_calibration_table_is_the_committed_evaluation() -> None:
    """§5's calibration numbers are those of results/quick's fixed and random runs."""
    import json

    text = " ".join(MODEL_MD.read_text().split())
    runs = ROOT / "results" / "quick" / "runs"
    fixed, rand = (json.loads((runs / f"{s}-s0" / "eval" / "summary.json").read_text())
                   for s in ("fixed", "random"))  # fmt: skip
    for d, name in (
        (fixed, "`fixed` (hover at start, gain association)"),
        (rand, "`random` actions"),
    ):
        row = (f"| {name} | {d['mean_satisfaction']:.3f} ± {d['mean_satisfaction_std']:.3f} | "
               f"{d['served_fraction']:.2f} |")  # fmt: skip
        assert row in text, row
    assert f"| slot {fixed['first_failure_slot']:.0f} |" in text
    assert f"| slot {rand['first_failure_slot']:.0f} (mean) |" in text
    served = fixed["mean_satisfaction"] / fixed["served_fraction"]
    assert f"Hovering gives {fixed['mean_satisfaction']:.2f} ({served:.2f} over the slots" in text
    longer = rand["first_failure_slot"] - fixed["first_failure_slot"]
    assert f"random UAVs live {longer:.0f} slots longer" in text
