"""One owner of a run folder's layout (uavsim/result_files.py: RunFolder, EvalFolder):
no other module spells a run-folder file name, and the one config-clash check says what
each of its callers (a resumed training, a sweep, an evaluation) said before."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config.loader import config_to_dict
from uavsim.errors import UserError
from uavsim.result_files import CLASHES, EvalFolder, RunFolder, atomic_write_text
from uavsim.runner.run_folder import check_training_folder, write_manifest
from uavsim.runner.tasks import RunSpec, is_done
from uavsim.schemes import get_scheme

PKG = Path(__file__).resolve().parents[1] / "uavsim"
OWNER = PKG / "result_files.py"
TOO_GENERIC = {RunFolder.TENSORBOARD}  # "tb" is also SB3's run name inside tb/


def file_names() -> set[str]:
    """Every file and folder name the owner defines (its upper-case str attributes)."""
    names = {
        value
        for cls in (RunFolder, EvalFolder)
        for key, value in vars(cls).items()
        if key.isupper() and isinstance(value, str)
    }
    return names - TOO_GENERIC


def docstrings(tree: ast.AST) -> set[int]:
    """The ids of the docstring nodes of ``tree``."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            first = node.body[0] if node.body else None
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant):
                out.add(id(first.value))
    return out


def path_literals(text: str, names: set[str]) -> list[str]:
    """The string constants of ``text`` (docstrings aside, f-string parts included) that
    name one of ``names`` as a path: the name itself, or a path ending in it
    (``eval/metrics.csv``). A sentence that mentions a name is not a path."""
    tree = ast.parse(text)
    skip = docstrings(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in skip:
            value = node.value
            if value.split() == [value] and value.rstrip("/").split("/")[-1] in names:
                found.append(value)
    return found


def test_the_scan_sees_names_paths_and_f_string_parts() -> None:
    text = (
        '"""Writes curve.csv."""\n'
        'a = "curve.csv"\nb = run / "eval" / "metrics.csv"\nc = f"{run}/eval/uds.csv"\n'
        'd = f"{run} has no model.zip; retrain"\ne = "runs/x/manifest.json"\n'
    )
    found = sorted(path_literals(text, file_names()))
    assert found == ["/eval/uds.csv", "curve.csv", "eval", "metrics.csv", "runs/x/manifest.json"]


@pytest.mark.parametrize(
    "path",
    sorted(p for p in PKG.rglob("*.py") if p != OWNER),
    ids=lambda p: str(p.relative_to(PKG)),
)
def test_run_folder_files_are_named_only_by_their_owner(path: Path) -> None:
    """Every module names a run folder's files through RunFolder/EvalFolder."""
    found = path_literals(path.read_text(), file_names())
    assert not found, f"{path.relative_to(PKG)} spells {found}: use uavsim.result_files.RunFolder"


def test_the_owner_defines_the_folder_format() -> None:
    """The names are the folder format: committed results under results/ are read by
    them (changing one breaks every run folder made before)."""
    run = RunFolder("r")
    assert (run.config.name, run.manifest.name, run.curve.name) == (
        "config.yaml", "manifest.json", "curve.csv"
    )  # fmt: skip
    assert (run.model.name, run.plan.name, run.model_info.name) == (
        "model.zip", "plan.json", "model.json"
    )  # fmt: skip
    assert run.eval_dir() == Path("r/eval") and run.eval_dir("validation") == Path(
        "r/eval-validation"
    )
    assert run.metrics("validation") == Path("r/eval-validation/metrics.csv")
    assert run.checkpoint(40) == Path("r/checkpoints/step_000000040.zip")
    assert EvalFolder.TABLES == ("metrics.csv", "trajectory.csv", "uds.csv")
    committed = sorted(Path(__file__).resolve().parents[1].glob("results/*/runs/*/manifest.json"))
    if committed:  # a committed run folder has every file its RunFolder names
        folder = RunFolder(committed[0].parent)
        assert folder.config.is_file() and folder.eval().has_tables()
        assert folder.eval().read_summary() is not None


# --- the one config-clash check, from its three callers' points of view -------------------


def config(scheme: str = "fixed", *sets: str):
    return get_scheme(scheme).load_config(overrides=["scene.duration=10", *sets], preset="smoke")


def folder_of(tmp_path: Path, cfg, scheme: str = "fixed") -> RunFolder:
    """A run folder of ``cfg``: its config.yaml and manifest (nothing trained)."""
    write_manifest(tmp_path / "run", cfg, scheme, {"algo": None})
    return RunFolder(tmp_path / "run")


P35 = "channel.p_max_dbm=35"
DIFFERS = "another config (differs at channel.p_max_dbm (run: 30.0, now: 35.0)); "


@pytest.mark.parametrize(
    ("clash", "message", "budget_may_change", "needs_config"),
    [
        ("resume", "was trained with " + DIFFERS
         + "resume it with that config or train into another --out", True, False),
        ("sweep", "holds a finished run of " + DIFFERS
         + "pass another --results folder or move that one away", False, True),
        ("evaluate", "holds an evaluation of " + DIFFERS
         + "pass another --out (the folder is left as it is)", False, False),
    ],
)  # fmt: skip
def test_check_config(tmp_path, clash, message, budget_may_change, needs_config) -> None:
    cfg = config()
    folder = folder_of(tmp_path, cfg)
    folder.check_config(cfg, clash)  # its own config: fine
    with pytest.raises(UserError) as err:
        folder.check_config(config("fixed", P35), clash)
    assert str(err.value) == f"{folder.path} {message}"
    budget = config("fixed", "training.total_steps=999")
    if budget_may_change:
        folder.check_config(budget, clash)
    else:
        with pytest.raises(UserError, match=r"differs at training\.total_steps"):
            folder.check_config(budget, clash)
    folder.config.unlink()
    if needs_config:
        with pytest.raises(UserError, match=r"has no config\.yaml; it is not a complete run"):
            folder.check_config(cfg, clash)
    else:
        folder.check_config(config("fixed", P35), clash)  # nothing to clash with
    assert set(CLASHES) == {"resume", "sweep", "evaluate"}


def test_resumed_training_uses_the_check(tmp_path) -> None:
    """``train --resume`` into a folder of another config (check_training_folder)."""
    cfg = config("proposed")
    folder = folder_of(tmp_path, cfg, "proposed")
    kw = {"model_file": RunFolder.MODEL, "interrupted": None, "target_steps": 80}
    with pytest.raises(UserError, match=r"was trained with another config \(differs at channel"):
        check_training_folder(folder.path, config("proposed", P35), resume=True, **kw)
    more = config("proposed", "training.total_steps=999")  # a larger budget resumes
    assert check_training_folder(folder.path, more, resume=True, **kw) is False
    with pytest.raises(UserError, match="is not empty; use --resume"):  # no check without it
        check_training_folder(folder.path, config("proposed", P35), resume=False, **kw)


def test_sweep_uses_the_check(tmp_path) -> None:
    """A sweep's finished run folder of another config (tasks.is_done)."""
    cfg = config()
    folder = folder_of(tmp_path, cfg)
    spec = RunSpec("fixed", folder.path, config_to_dict(config("fixed", P35)))
    assert is_done(spec) is False  # not evaluated: no finished run to clash with
    atomic_write_text(folder.eval().summary, json.dumps({"episodes": 1}))
    with pytest.raises(UserError, match=r"holds a finished run of another config \(differs"):
        is_done(spec)
    assert is_done(RunSpec("fixed", folder.path, config_to_dict(cfg))) is True


def test_evaluate_uses_the_check(tmp_path, monkeypatch) -> None:
    """``evaluate SCHEME --out DIR`` into a folder of another config: one line, the folder
    left as it is."""
    monkeypatch.chdir(tmp_path)
    folder = folder_of(tmp_path, config())
    before = {p: p.read_bytes() for p in folder.path.rglob("*")}
    args = ["evaluate", "fixed", "--preset", "smoke", "--set", "scene.duration=10"]
    res = CliRunner().invoke(app, [*args, "--set", P35, "--out", str(folder.path)])
    text = res.output.strip()
    assert res.exit_code == 2 and len(text.splitlines()) == 1, text
    assert f"{folder.path} holds an evaluation of {DIFFERS}pass another --out" in text
    assert {p: p.read_bytes() for p in folder.path.rglob("*")} == before
