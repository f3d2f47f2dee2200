"""Progress display for long work: a rich bar with ETA on a terminal, periodic lines
otherwise (CI logs)."""

from __future__ import annotations

import contextlib
import sys
import time
from collections.abc import Callable, Iterator

from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn


@contextlib.contextmanager
def training_progress(total: int, label: str) -> Iterator[Callable[[int, float], None]]:
    """Yields ``update(steps_done, episode_satisfaction)``."""
    if sys.stderr.isatty():
        with Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            TextColumn("{task.completed:>8.0f}/{task.total:.0f} steps"),
            TextColumn("sat {task.fields[sat]}"),
            TimeElapsedColumn(),
            TextColumn("ETA"),
            TimeRemainingColumn(),
            transient=False,
        ) as bar:
            task = bar.add_task(label, total=total, sat="–")

            def update(done: int, sat: float) -> None:
                bar.update(task, completed=done, sat=f"{sat:.3f}")

            yield update
        return
    t0, last = time.perf_counter(), [0.0]

    def update(done: int, sat: float) -> None:
        now = time.perf_counter() - t0
        if now - last[0] >= 15 or done >= total:
            last[0] = now
            eta = now / max(done, 1) * max(total - done, 0)
            print(
                f"{label}: {done}/{total} steps, episode satisfaction {sat:.3f}, ETA {eta:.0f} s",
                file=sys.stderr,
                flush=True,
            )

    yield update


@contextlib.contextmanager
def slot_progress(total: int, label: str) -> Iterator[Callable[[int, int], None]]:
    """Yields ``update(slots_done, slots)`` for an evaluation (all episodes step at once)."""
    if sys.stderr.isatty():
        with Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            TextColumn("slot {task.completed:>4.0f}/{task.total:.0f}"),
            TimeElapsedColumn(),
            transient=True,
        ) as bar:
            task = bar.add_task(label, total=total)
            yield lambda done, _total: bar.update(task, completed=done)
        return
    t0, last = time.perf_counter(), [0.0]

    def update(done: int, slots: int) -> None:
        now = time.perf_counter() - t0
        if now - last[0] >= 15:  # a line every 15 s of a long evaluation (CI logs)
            last[0] = now
            print(f"{label}: slot {done}/{slots} ({now:.0f} s)", file=sys.stderr, flush=True)

    yield update
