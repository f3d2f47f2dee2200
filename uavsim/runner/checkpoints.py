"""Checkpoints and interrupts: SIGINT/SIGTERM end a training at the next step with a
checkpoint saved there; the newest readable checkpoint is where a resume starts.
"""

from __future__ import annotations

import contextlib
import json
import pickle
import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecNormalize

from uavsim.envs.vec_env import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.result_files import RunFolder, atomic_write_text


class TrainingInterrupted(KeyboardInterrupt):
    """Training stopped on SIGINT or SIGTERM after saving a checkpoint at ``steps``."""

    def __init__(self, run_dir: Path, steps: int, signum: int):
        super().__init__(run_dir, steps, signum)  # args: picklable across worker processes
        self.run_dir, self.steps, self.signum = Path(run_dir), steps, signum


class StopOnSignal(BaseCallback):
    """Ends ``learn`` at the next env step after SIGINT or SIGTERM, so that the caller can
    save a checkpoint there; a second signal stops at once (KeyboardInterrupt)."""

    def __init__(self) -> None:
        super().__init__()
        self.signum: int | None = None

    def _on_step(self) -> bool:
        return self.signum is None

    def _handle(self, signum: int, frame) -> None:
        if self.signum is not None:
            raise KeyboardInterrupt
        self.signum = signum
        print(
            f"\n{signal.Signals(signum).name}: saving a checkpoint after this step "
            "(Ctrl-C again stops at once)",
            file=sys.stderr,
            flush=True,
        )

    @contextlib.contextmanager
    def installed(self) -> Iterator[None]:
        """Catch SIGINT and SIGTERM inside the block (main thread only: signal handlers
        cannot be set elsewhere, e.g. in a Ray worker thread)."""
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        old = {s: signal.signal(s, self._handle) for s in (signal.SIGINT, signal.SIGTERM)}
        try:
            yield
        finally:
            for s, handler in old.items():
                signal.signal(s, handler)


# checkpoints kept per run: the newest, and two to fall back on should it be unreadable
# (a 1 M-step run would otherwise keep 50 of about 2.5 MB)
KEEP_CHECKPOINTS = 3


def save_checkpoint(model: BaseAlgorithm, run_dir: Path, steps: int) -> None:
    """Save ``model`` (and its VecNormalize statistics) as ``checkpoints/step_N.zip`` and
    delete all but the newest :data:`KEEP_CHECKPOINTS`."""
    folder = RunFolder(run_dir)
    folder.checkpoints.mkdir(parents=True, exist_ok=True)
    path = folder.checkpoint(steps)
    tmp = folder.checkpoints / f".tmp_{steps:09d}.zip"
    model.save(tmp)
    norm = model.get_vec_normalize_env()
    if norm is not None:
        norm.save(str(folder.normalizer(path)))
    tmp.replace(path)
    atomic_write_text(folder.checkpoint_pointer, json.dumps({"steps": steps, "file": path.name}))
    for old, _ in folder.saved_checkpoints()[KEEP_CHECKPOINTS:]:  # the newest few suffice
        folder.normalizer(old).unlink(missing_ok=True)
        old.unlink(missing_ok=True)


def saved_checkpoints(run_dir: Path) -> list[tuple[Path, int]]:
    """Every ``checkpoints/step_*.zip`` of ``run_dir`` as (path, steps), newest first.

    Read from the file names (``latest.json`` is only a pointer for people), so a lost or
    corrupted pointer never hides the checkpoints themselves."""
    return RunFolder(run_dir).saved_checkpoints()


def load_checkpoint(algo: str, run_dir: Path, base: UAVNetworkVecEnv):
    """The newest checkpoint of ``run_dir`` that loads, as (model, steps), or None if the
    folder has none. A corrupted newest checkpoint falls back to the one before it (with a
    warning); nothing is deleted."""
    found = saved_checkpoints(run_dir)
    for path, steps in found:
        try:
            venv = VecNormalize.load(str(RunFolder.normalizer(path)), base)
            from uavsim.runner.learners import load_model

            return load_model(algo, path, venv), steps
        except (UserError, OSError, EOFError, pickle.UnpicklingError, ValueError) as exc:
            reason = exc if isinstance(exc, UserError) else type(exc).__name__
            print(f"warning: skipping unreadable checkpoint {path.name}: {reason}", file=sys.stderr)
    if found:
        raise UserError(
            f"no checkpoint in {RunFolder(run_dir).checkpoints} can be read; "
            "train into another --out (this folder is left as it is)"
        )
    return None
