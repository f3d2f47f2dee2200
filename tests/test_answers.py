"""A study's written answer: placeholders filled from result files (uavsim.analysis.answers)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from uavsim.analysis.answers import fill_answer
from uavsim.errors import UserError
from uavsim.runner.sweep import load_sweep

STUDIES = Path(__file__).resolve().parents[1] / "experiments" / "studies"


@pytest.fixture
def study(tmp_path: Path) -> tuple[Path, Path]:
    """A results folder with one study's CSV, summary and points, and two runs' files."""
    sweeps = tmp_path / "sweeps"
    (sweeps / "s" / "a").mkdir(parents=True)
    csv = sweeps / "s.csv"
    pd.DataFrame(
        {
            "x": [0, 0, 1, 1],
            "scheme": ["a", "a", "a", "a"],
            "seed": [0, 1, 0, 1],
            "uav_failures": [3, 1, 0, 0],
            "run_dir": ["s/a/x0-s0"] * 4,
        }
    ).to_csv(csv, index=False)
    pd.DataFrame(
        {
            "x": [0, 1, 1],
            "scheme": ["a", "a", "b"],
            "n_seeds": [3, 3, 1],
            "mean": [0.5, 0.61234, 0.9],
            "ci_low": [0.4, 0.6, 0.85],
            "ci_high": [0.6, 0.62, 0.95],
        }
    ).to_csv(csv.with_suffix(".summary.csv"), index=False)
    pd.DataFrame(
        {
            "scheme": ["a"],
            "x": [1],
            "metric": ["mean_satisfaction"],
            "seeds": [3],
            "diff": [0.11234],
            "ci_low": [-0.0049],
            "ci_high": [0.2],
        }
    ).to_csv(csv.with_suffix(".points.csv"), index=False)
    pd.DataFrame(
        {
            "x": [1],
            "scheme": ["a"],
            "reference": ["b"],
            "min_seeds": [1],
            "diff": [-0.2],
            "ci_low": [-0.3],
            "ci_high": [-0.1],
        }
    ).to_csv(csv.with_suffix(".paired.csv"), index=False)
    for seed, kl in ((0, [1.0, 3.0]), (1, [2.0, 10.0])):
        run = sweeps / "s" / "a" / f"x1-s{seed}"
        run.mkdir()
        pd.DataFrame({"approx_kl": kl}).to_csv(run / "diagnostics.csv", index=False)
    return tmp_path, csv


def fill(text: str, study: tuple[Path, Path], learns: dict[str, bool] | None = None) -> str:
    results, csv = study
    return fill_answer(text, Path("s.yaml"), csv, results, learns)


def test_each_kind_of_placeholder_prints_the_value_the_files_hold(study) -> None:
    assert fill("{{ ci @summary x=1 scheme=a }}", study) == "0.612 [0.600, 0.620]"
    assert fill("{{ ci @points x=1 scheme=a }}", study) == "+0.112 [-0.005, +0.200]"
    assert fill("{{ cell @summary x=0 col=mean fmt=.2f }}", study) == "0.50"
    assert fill("{{ avg @csv x=0 col=uav_failures fmt=.1f }}", study) == "2.0"
    assert fill("{{ count @csv x=1 }}", study) == "2"
    # a pattern reads every run's file as one table: the median of 1, 3, 2, 10
    runs = "sweeps/s/a/x1-s*/diagnostics.csv col=approx_kl"
    assert fill(f"{{{{ median {runs} fmt=.1f }}}}", study) == "2.5"
    assert fill(f"{{{{ max {runs} fmt=.0f }}}}", study) == "10"


def test_a_selection_can_bound_a_column_and_take_any_of_several_values(study) -> None:
    # the summary's ci_low: 0.4, 0.6, 0.85; its schemes a, a, b
    assert fill("{{ count @summary ci_low>0.5 }}", study) == "2"
    assert fill("{{ count @summary ci_low<0.5 }}", study) == "1"
    assert fill("{{ count @summary ci_low>0.5 ci_high<0.9 }}", study) == "1"
    assert fill("{{ count @summary scheme=a|b }}", study) == "3"
    assert fill("{{ count @summary x=0|1 scheme=b }}", study) == "1"
    assert fill("{{ cell @summary scheme=b col=scheme fmt=s }}", study) == "b"
    # a value placed at the start of a line is no list item ("3." after a line break)
    assert fill("Rows:\n{{ count @csv x=1 }}. Next.", study) == "Rows: 2. Next."


def test_a_learned_scheme_with_one_seed_prints_too_few_seeds_and_a_planner_its_interval(
    study,
) -> None:
    assert fill("{{ ci @summary x=1 scheme=b }}", study) == "0.900 (too few seeds: 1)"
    assert fill("{{ ci @summary x=1 scheme=b }}", study, {"b": False}) == "0.900 [0.850, 0.950]"


def test_a_paired_row_against_a_planner_counts_the_learned_sides_seeds_only(study) -> None:
    """The sweep's paired row says min_seeds 1 (the planner b's one seed); a's own 3 seeds
    at that point (the summary) are what its interval rests on."""
    text = "{{ ci @paired x=1 scheme=a reference=b }}"
    assert fill(text, study, {"a": True, "b": False}) == "-0.200 [-0.300, -0.100]"
    assert fill(text, study, {"a": True, "b": True}) == "-0.200 (too few seeds: 1)"


def test_paragraphs_are_joined_into_lines_and_kept_apart(study) -> None:
    text = "One\n{{ count @csv }} rows.\n\nTwo."
    assert fill(text, study) == "One 4 rows.\n\nTwo."
    table = "Rows:\n\n  | x | n |\n  |---|---|\n  | 1 | {{ count @csv x=1 }} |\n\nEnd."
    assert fill(table, study) == "Rows:\n\n| x | n |\n|---|---|\n| 1 | 2 |\n\nEnd."
    items = "  1. **One** of\n     {{ count @csv }}.\n  2. Two\n     lines.\n\n- a\n  b\n- c"
    assert fill(items, study) == "1. **One** of 4.\n2. Two lines.\n\n- a b\n- c"


@pytest.mark.parametrize(
    ("text", "says"),
    [
        ("{{ ci @summary x=1 }}", "selects 2 rows, not 1"),
        ("{{ ci @summary x=7 scheme=a }}", "selects 0 rows, not 1"),
        ("{{ cell @summary x=0 }}", "cell needs col=COLUMN"),
        ("{{ avg @summary col=nope }}", "no column 'nope'"),
        ("{{ ci @summary colour=red }}", "no column 'colour'"),
        ("{{ mean @summary }}", "KIND one of"),
        ("{{ ci @other x=0 }}", "unknown file @other"),
        ("{{ ci studies/none.csv x=0 }}", "does not exist: run the study"),
        ("{{ ci @summary x }}", "'x' is not COLUMN=VALUE"),
        ("{{ count @summary nope>1 }}", "no column 'nope'"),
    ],
)
def test_a_placeholder_that_does_not_resolve_names_the_study_and_says_why(
    study, text: str, says: str
) -> None:
    with pytest.raises(UserError, match=r"s\.yaml: answer: ") as err:
        fill(f"Before {text} after.", study)
    assert says in str(err.value)


def test_every_committed_answer_resolves_in_the_committed_results() -> None:
    """Each study file's answer names files and rows that exist (docs/studies.md shows them;
    its own test compares the page)."""
    from uavsim.analysis.report import learned_schemes, study_files

    results = STUDIES.parents[1] / "results" / "quick"
    learns = learned_schemes(results)
    answered = 0
    for path in sorted(STUDIES.glob("*.yaml")):
        _, spec = load_sweep(str(path))
        csv, _ = study_files(path, results)
        if spec.answer is None or csv is None:
            continue
        text = fill_answer(spec.answer, path, csv, results, learns)
        assert "{{" not in text and "}}" not in text, path.name
        answered += 1
    assert answered >= 2
