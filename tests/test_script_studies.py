"""A study made by a script of studies/ gets its section in docs/studies.md: its question
and command from the script, its files, and its summary table as the script wrote it."""

from __future__ import annotations

import re
from pathlib import Path

from uavsim.analysis.script_studies import anchor, script_study_section

ROOT = Path(__file__).resolve().parents[1]

SCRIPT = '''"""Does the thing help? One sentence of question.

    python studies/the_thing.py [--out results/quick/studies/the-thing]

More text that is not the question.
"""
'''


def test_a_script_study_section_has_its_question_command_files_and_table(tmp_path) -> None:
    scripts, folder, doc = (
        tmp_path / "studies",
        tmp_path / "res" / "the-thing",
        tmp_path / "docs" / "s.md",
    )
    scripts.mkdir()
    folder.mkdir(parents=True)
    (scripts / "the_thing.py").write_text(SCRIPT)
    (folder / "summary.csv").write_text("scheme,mean,n\nheuristic,0.82149,3\nrandom,,1\n")
    (folder / "episodes.csv").write_text("x\n1\n")
    text = "\n".join(script_study_section(folder, doc, scripts))
    assert "## the-thing (script)" in text and anchor(folder, scripts) == "the-thing-script"
    assert "**Question.** Does the thing help? One sentence of question." in text
    assert "Run: `python studies/the_thing.py [--out results/quick/studies/the-thing]`" in text
    assert "More text" not in text
    assert "[episodes.csv](../res/the-thing/episodes.csv)" in text
    assert "| heuristic | 0.821 | 3 |" in text and "| random |  | 1 |" in text


def test_a_folder_kept_without_a_script_is_read_from_its_readme(tmp_path) -> None:
    folder = tmp_path / "old-runs"
    folder.mkdir()
    (folder / "README.md").write_text("# Title\n\nWhy these runs are kept.\n\nMore.\n")
    (folder / "plateau.csv").write_text("seed,rise\n0,0.0073\n")
    text = "\n".join(script_study_section(folder, tmp_path / "s.md", tmp_path / "none"))
    assert "## old-runs (kept runs)" in text and anchor(folder, tmp_path) == "old-runs-kept-runs"
    assert "**Question.** Why these runs are kept." in text and "| 0 | 0.007 |" in text


def test_every_study_link_of_results_md_is_a_section_of_studies_md() -> None:
    results = (ROOT / "docs" / "results.md").read_text()
    headings = {
        re.sub(r"[^\w\- ]", "", h).strip().lower().replace(" ", "-")
        for h in re.findall(r"^## (.+)$", (ROOT / "docs" / "studies.md").read_text(), re.M)
    }
    anchors = re.findall(r"\(studies\.md#([\w\-]+)\)", results)
    assert anchors and set(anchors) <= headings, set(anchors) - headings
