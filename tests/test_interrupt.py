"""Ctrl-C or SIGTERM during ``uavsim train`` saves a checkpoint and names the command that
continues the run; the resume says where it starts."""

from __future__ import annotations

import json
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.runner.checkpoints import saved_checkpoints

runner = CliRunner()
# no periodic checkpoint: whatever checkpoint exists after the signal, the signal saved
ARGS = [
    "train", "--scheme", "proposed", "--preset", "smoke",
    *set_args({**TINY_TRAINING, "training.checkpoint_every": 10**6}), "--no-evaluate",
]  # fmt: skip
STEPS = 600  # a few seconds: the signal comes at step 20, long before the end


def _interrupted_training(run: Path, sig: int) -> tuple[int, str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "uavsim.cli.main", *ARGS, "--steps", str(STEPS), "--out", str(run)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.time() + 120
    while not (run / "curve.csv").is_file():  # the first episode ended: inside learn()
        assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
        time.sleep(0.05)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


def test_sigint_saves_a_checkpoint_and_the_printed_command_resumes(tmp_path: Path) -> None:
    run = tmp_path / "run"
    code, err = _interrupted_training(run, signal.SIGINT)
    assert code == 130, err
    (_, steps), *older = saved_checkpoints(run)
    assert not older and 0 < steps < STEPS
    assert not (run / "model.zip").exists()  # not mistaken for a finished run
    assert f"interrupted at step {steps}" in err
    cmd = shlex.split(err.split("continue with: ")[1].strip())
    assert cmd[:2] == ["uavsim", "train"] and cmd[-1] == "--resume"
    assert cmd[cmd.index("--out") + 1] == str(run) and cmd[cmd.index("--steps") + 1] == str(STEPS)
    again = runner.invoke(app, cmd[1:-1])  # the same command without --resume is refused
    assert again.exit_code == 2 and f"checkpoint at step {steps}); add --resume" in again.output
    before = pd.read_csv(run / "curve.csv")
    res = runner.invoke(app, cmd[1:])
    assert res.exit_code == 0, res.output
    assert f"resuming {run} from step {steps}" in res.output
    assert "statistically, not bit for bit" in " ".join(res.output.split())
    assert json.loads((run / "model.json").read_text())["steps"] >= STEPS
    after = pd.read_csv(run / "curve.csv")
    kept = before[before["env_steps"] <= steps]
    pd.testing.assert_frame_equal(after.iloc[: len(kept)], kept, check_dtype=False)  # kept
    assert after["episode"].tolist() == list(range(1, len(after) + 1))
    assert after["env_steps"].iloc[len(kept)] > steps


def test_sigterm_saves_a_checkpoint_too(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """In-process: the progress callback, called at the first episode end inside learn(),
    sends SIGTERM to this process (the handler is installed there)."""
    import contextlib
    import os

    from uavsim.cli import train_eval

    @contextlib.contextmanager
    def terminate_at_first_episode(total, label):
        yield lambda steps, sat: os.kill(os.getpid(), signal.SIGTERM)

    monkeypatch.setattr(train_eval, "training_progress", terminate_at_first_episode)
    handler = signal.getsignal(signal.SIGTERM)
    run = tmp_path / "run"
    res = runner.invoke(app, [*ARGS, "--steps", str(STEPS), "--out", str(run)])
    assert res.exit_code == 128 + signal.SIGTERM, res.output
    (_, steps), *older = saved_checkpoints(run)
    assert not older and 0 < steps < STEPS
    assert f"interrupted at step {steps}" in res.output and "--resume" in res.output
    assert signal.getsignal(signal.SIGTERM) is handler  # the previous handler is back


def test_resume_without_a_checkpoint_says_so(tmp_path: Path) -> None:
    fresh = tmp_path / "fresh"
    res = runner.invoke(app, [*ARGS, "--steps", "40", "--out", str(fresh), "--resume"])
    assert res.exit_code == 0, res.output
    assert f"nothing to resume in {fresh} (no checkpoint); training from step 0" in res.output
    stray = tmp_path / "stray"
    stray.mkdir()
    (stray / "notes.txt").write_text("not a run")
    res = runner.invoke(app, [*ARGS, "--steps", "40", "--out", str(stray), "--resume"])
    assert res.exit_code == 0, res.output
    assert f"no checkpoint in {stray / 'checkpoints'} to resume from; training from step 0" in (
        res.output
    )
