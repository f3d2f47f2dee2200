"""A study made by a script of studies/ gets its section in docs/studies.md: its question
and command from the script, its files, and its summary table as the script wrote it."""

from __future__ import annotations

import re
from pathlib import Path

from uavsim.analysis.script_studies import script_studies, script_study_section

ROOT = Path(__file__).resolve().parents[1]

SCRIPT = '''"""Does the thing help? One sentence of question.

    python studies/the_thing.py [--out results/quick/studies/the-thing]

More text that is not the question.
"""
'''


def test_a_script_study_section_has_its_question_command_files_and_tables(tmp_path) -> None:
    scripts, results = tmp_path / "studies", tmp_path / "results" / "quick"
    folder, doc = results / "studies" / "the-thing", tmp_path / "docs" / "s.md"
    scripts.mkdir()
    folder.mkdir(parents=True)
    (scripts / "the_thing.py").write_text(SCRIPT)
    (folder / "summary.csv").write_text("scheme,mean,n\nheuristic,0.82149,3\nrandom,,1\n")
    (folder / "episodes.csv").write_text("x\n" + "1\n" * 41)  # too long to print
    [study] = script_studies(results, scripts)
    text = "\n".join(script_study_section(study, doc))
    assert "## the-thing (script)" in text and study.anchor == "the-thing-script"
    assert "**Question.** Does the thing help? One sentence of question." in text
    assert "Run: `python studies/the_thing.py [--out results/quick/studies/the-thing]`" in text
    assert "More text" not in text
    assert "[episodes.csv](../results/quick/studies/the-thing/episodes.csv)" in text
    assert "| heuristic | 0.821 | 3 |" in text and "| random |  | 1 |" in text
    assert "`summary.csv`:" in text and "`episodes.csv`:" not in text


def test_a_script_writing_into_benchmarks_is_found_by_its_csv(tmp_path) -> None:
    scripts, results = tmp_path / "studies", tmp_path / "results" / "quick"
    bench = tmp_path / "results" / "benchmarks"
    scripts.mkdir()
    bench.mkdir(parents=True)
    (scripts / "the_gap.py").write_text(SCRIPT)
    (scripts / "other.py").write_text(SCRIPT)  # wrote nothing: no section
    for name in ("the_gap.csv", "the_gap_split.csv", "other_thing.csv"):
        (bench / name).write_text("a,b\n1,0.5\n")
    [study] = script_studies(results, scripts)
    assert study.name == "the-gap" and [p.name for p in study.files] == [
        "the_gap.csv",
        "the_gap_split.csv",
    ]


def test_a_folder_kept_without_a_script_is_read_from_its_readme(tmp_path) -> None:
    results = tmp_path / "results" / "quick"
    folder = results / "studies" / "old-runs"
    folder.mkdir(parents=True)
    (folder / "README.md").write_text("# Title\n\nWhy these runs are kept.\n\nMore.\n")
    (folder / "plateau.csv").write_text("seed,rise\n0,0.0073\n")
    [study] = script_studies(results, tmp_path / "none")
    text = "\n".join(script_study_section(study, tmp_path / "s.md"))
    assert "## old-runs (kept runs)" in text and study.anchor == "old-runs-kept-runs"
    assert "**Question.** Why these runs are kept." in text and "| 0 | 0.007 |" in text


def test_every_study_link_of_results_md_is_a_section_of_studies_md() -> None:
    results = (ROOT / "docs" / "results.md").read_text()
    headings = {
        re.sub(r"[^\w\- ]", "", h).strip().lower().replace(" ", "-")
        for h in re.findall(r"^## (.+)$", (ROOT / "docs" / "studies.md").read_text(), re.M)
    }
    anchors = re.findall(r"\(studies\.md#([\w\-]+)\)", results)
    assert anchors and set(anchors) <= headings, set(anchors) - headings
