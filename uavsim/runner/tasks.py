"""Run specifications and their execution: serially, in a local process pool, or on Ray.

A :class:`RunSpec` names one (scheme, resolved config) pair and its run folder.
:func:`execute` is idempotent: a finished run is skipped, an interrupted training resumes
from its last checkpoint, a missing evaluation is redone. So a killed batch of runs is
simply started again.
"""

from __future__ import annotations

import contextlib
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any, Literal

THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


@dataclass(frozen=True)
class RunSpec:
    scheme: str
    run_dir: Path
    config: dict[str, Any]  # the resolved config, scheme patch already applied
    tags: tuple[tuple[str, Any], ...] = ()  # e.g. (("sweep", "uav-count"), ("value", 3))
    split: str = "test"  # the evaluation episodes: test, or validation (studies)
    preset: str | None = None  # the budget preset the config was made with (its manifest's)

    @property
    def label(self) -> str:
        """E.g. ``antennas fixed s0 x=4`` (sweep, scheme, seed, point)."""
        tags = dict(self.tags)
        words = [str(tags.pop("sweep"))] if "sweep" in tags else []
        words += [self.scheme, f"s{self.config.get('seed', 0)}"]
        words += [f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in tags.items()]
        return " ".join(words)


def is_done(spec: RunSpec) -> bool:
    """The run folder holds a finished evaluation of exactly this spec's config.

    A finished folder of another config (say the same sweep rerun with another ``--set``)
    is a UserError, raised before anything runs: its numbers must not be reported under
    the new config, and it is never overwritten."""
    from uavsim.config.loader import build_config
    from uavsim.errors import UserError
    from uavsim.result_files import RunFolder

    folder = RunFolder(spec.run_dir)
    if read_summary(spec) is None:
        trained = folder.has_model()
        if spec.split != "test" and read_summary(spec, "test") is not None and not trained:
            from uavsim.schemes import get_scheme

            if get_scheme(spec.scheme).learns:
                raise UserError(
                    f"{spec.run_dir} is finished but keeps no model to evaluate on the "
                    f"{spec.split} episodes (sweep folders do not keep models); "
                    "pass another --results folder to train it again"
                )
        return False

    folder.check_config(build_config(spec.config), "sweep")
    return True


def read_summary(spec: RunSpec, split: str | None = None) -> dict[str, Any] | None:
    """The run's ``summary.json`` of the evaluation on ``split`` (default: the spec's),
    or None if it is missing or unreadable (a cut file is redone: evaluation is
    deterministic, so redoing it loses nothing)."""
    from uavsim.result_files import RunFolder

    return RunFolder(spec.run_dir).eval(split or spec.split).read_summary()


def execute(spec: RunSpec) -> dict[str, Any]:
    """Train (if the scheme learns and no model exists) and evaluate one run."""
    from uavsim.config.loader import build_config
    from uavsim.result_files import RunFolder
    from uavsim.runner.controllers import scheme_controller
    from uavsim.runner.evaluation import evaluate_controller, write_evaluation
    from uavsim.runner.run_folder import write_manifest
    from uavsim.runner.training import train
    from uavsim.schemes import get_scheme

    if is_done(spec):
        return read_summary(spec)
    cfg = build_config(spec.config)
    scheme = get_scheme(spec.scheme)
    extra = {"preset": spec.preset, **dict(spec.tags)}
    if scheme.learns:
        train(scheme, cfg, spec.run_dir, resume=True, extra_manifest=extra)
    elif spec.split == "test" or not RunFolder(spec.run_dir).manifest.is_file():
        # a validation evaluation of a finished run leaves its manifest as it is
        write_manifest(spec.run_dir, cfg, scheme.name, {"algo": None, **extra})
    controller = scheme_controller(scheme, cfg, spec.run_dir)
    res = evaluate_controller(cfg, controller, cfg.training.eval_episodes, split=spec.split)
    write_evaluation(res, cfg, RunFolder(spec.run_dir).eval_dir(spec.split), scheme.name)
    return read_summary(spec)


@dataclass(frozen=True)
class Progress:
    """How far an unfinished run's training has got: the last row of its curve.csv."""

    spec: RunSpec
    env_steps: int
    total_steps: int
    mean_satisfaction: float


def in_flight(specs: Sequence[RunSpec], since: float) -> list[Progress]:
    """The unfinished specs whose curve.csv was written at or after ``since`` (a
    ``time.time()``), i.e. those training now, on any backend whose run folders this
    process sees. Cheap: one stat per spec, and a read of the curves written since."""
    from uavsim.errors import UserError
    from uavsim.result_files import RunFolder, read_result_csv

    out = []
    for spec in specs:
        curve = RunFolder(spec.run_dir).curve
        try:
            if curve.stat().st_mtime < since or read_summary(spec) is not None:
                continue
            rows = read_result_csv(curve, ["env_steps", "mean_satisfaction"])
        except (OSError, UserError):  # not started yet, or cut
            continue
        if rows.empty:  # no episode yet
            continue
        last = rows.iloc[-1]
        total = int(spec.config.get("training", {}).get("total_steps", 0))
        out.append(Progress(spec, int(last.env_steps), total, float(last.mean_satisfaction)))
    return out


class Heartbeat:
    """Calls ``report(in_flight(specs, start))`` every ``every`` seconds on a daemon
    thread while the block runs, so that a batch of hour-long runs is not silent between
    their ends (nothing is reported while no run has written a curve)."""

    def __init__(
        self, specs: Sequence[RunSpec], report: Callable[[list[Progress]], None], every: float
    ):
        self.specs, self.report, self.every = list(specs), report, every
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._beat, daemon=True)

    def _beat(self) -> None:
        start = time.time()
        while not self._stop.wait(self.every):
            rows = in_flight(self.specs, start)
            if rows:
                self.report(rows)

    def __enter__(self) -> Heartbeat:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def _init_worker(parent: int) -> None:
    """One torch thread per worker; and a worker whose sweep process is gone (killed by
    SIGKILL or SIGTERM, which the pool cannot see) exits within a second instead of
    training on into run folders that a rerun would then resume from."""
    import torch

    torch.set_num_threads(1)

    def exit_with_parent() -> None:
        while os.getppid() == parent:  # reparented once the parent dies
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=exit_with_parent, name="exit-with-parent", daemon=True).start()


Backend = Literal["local", "ray"]
Outcome = Iterator[tuple[int, Callable[[], dict[str, Any]]]]  # (spec index, its result)


def run_all(
    specs: Sequence[RunSpec],
    workers: int = 1,
    on_done: Callable[[RunSpec, dict[str, Any]], None] | None = None,
    backend: Backend = "local",
    address: str | None = None,
    retries: int = 2,
    on_progress: Callable[[list[Progress]], None] | None = None,
    progress_every: float = 300.0,
) -> list[dict[str, Any]]:
    """Execute every spec (finished ones are skipped) and return their summaries in order.

    ``backend="local"`` runs ``workers`` processes (serially in this process for one
    worker or one run); BLAS and torch use one thread per worker so the cores are not
    oversubscribed. ``backend="ray"`` runs each spec as a Ray task with ``retries``
    retries on a local Ray runtime (``address=None``) or a cluster (``"auto"``, or
    HEAD:6379); run folders must then be on storage every node sees. ``on_done`` is
    called in this process for every finished spec, in completion order. A failed run
    does not lose the others: the failures are raised together at the end.
    ``on_progress``, if given, gets the :class:`Progress` of the runs training now every
    ``progress_every`` seconds (:class:`Heartbeat`)."""
    results: dict[int, dict[str, Any]] = {}
    failures: list[str] = []
    todo = [i for i, s in enumerate(specs) if not is_done(s)]

    def collect(i: int, result: Callable[[], dict[str, Any]]) -> None:
        try:
            results[i] = result()
        except Exception as exc:  # one failed run must not lose the others
            failures.append(_failure(specs[i], getattr(exc, "cause", None) or exc))
            return
        if on_done:
            on_done(specs[i], results[i])

    waiting = set(todo)
    for i, s in enumerate(specs):
        if i not in waiting:
            collect(i, lambda s=s: read_summary(s))
    if backend == "ray":
        outcomes = _ray(specs, todo, address, retries)
    elif workers <= 1 or len(todo) <= 1:
        outcomes = ((i, lambda s=specs[i]: execute(s)) for i in todo)
    else:
        outcomes = _pool(specs, todo, workers)
    beat = Heartbeat([specs[i] for i in todo], on_progress, progress_every) if on_progress else None
    with beat or contextlib.nullcontext():
        for i, result in outcomes:
            collect(i, result)
    _raise_failures(failures)
    return [results[i] for i in range(len(specs))]


def _pool(specs: Sequence[RunSpec], todo: list[int], workers: int) -> Outcome:
    saved = {v: os.environ.get(v) for v in THREAD_VARS}
    os.environ.update({v: "1" for v in THREAD_VARS})
    try:
        with ProcessPoolExecutor(
            workers, get_context("spawn"), initializer=_init_worker, initargs=(os.getpid(),)
        ) as pool:
            pending = {pool.submit(execute, specs[i]): i for i in todo}
            while pending:
                finished, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    yield pending.pop(fut), fut.result
    finally:
        for v, old in saved.items():
            if old is None:
                os.environ.pop(v, None)
            else:
                os.environ[v] = old


RAY_CONNECT_TIMEOUT_S = 5.0  # a head that does not answer the probe within this is unreachable
RAY_PORTS = {"": 6379, "ray://": 10001}  # a GCS head's and a Ray Client server's default port


def ray_endpoint(address: str | None) -> tuple[str, int] | None:
    """The (host, port) that ``ray.init(address=address)`` connects to, or None for a
    local runtime or an ``auto`` address that Ray finds by itself. As ray.init, a set
    RAY_ADDRESS stands in for no address and for ``auto``."""
    from uavsim.errors import UserError

    if address in (None, "auto", "local"):
        address = os.environ.get("RAY_ADDRESS") or None
        if address in (None, "auto", "local"):
            return None
    scheme = "ray://" if address.startswith("ray://") else ""
    host, colon, port = address.removeprefix(scheme).rstrip("/").rpartition(":")
    if not colon:
        host, port = port, str(RAY_PORTS[scheme])
    if not host or not port.isdigit():
        raise UserError(
            f"--ray-address {address!r} is not HOST:PORT, ray://HOST:PORT or auto "
            "(e.g. --ray-address 10.0.0.5:6379)"
        )
    return host.strip("[]"), int(port)


def check_ray(address: str | None) -> None:
    """Fail fast, as a UserError, when Ray is missing or its cluster cannot be reached:
    a TCP connection to the head's port, so that an address nobody listens on costs a
    fraction of a second, not Ray's minutes of retries and log lines."""
    import socket

    from uavsim.errors import UserError

    try:
        import ray  # noqa: F401
    except ImportError:
        raise UserError("the ray backend needs Ray: pip install -e '.[ray]'") from None
    endpoint = ray_endpoint(address)
    if endpoint is None:
        return
    try:
        socket.create_connection(endpoint, timeout=RAY_CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        why = (
            f"no answer within {RAY_CONNECT_TIMEOUT_S:g} s"
            if isinstance(exc, TimeoutError)
            else (exc.strerror or type(exc).__name__).lower()
        )
        raise ray_unreachable(address, why) from None


def ray_unreachable(address: str | None, why: str) -> Exception:
    """The UserError for a Ray cluster that cannot be reached (the caller raises it)."""
    from uavsim.errors import UserError

    return UserError(
        f"cannot reach a Ray cluster at {address or 'local'} ({why}); start one with "
        "`ray start --head` and pass its address, or drop --ray-address to run Ray locally"
    )


def check_backend(backend: Backend, address: str | None) -> None:
    """Refuse, before anything runs or is written, a backend that cannot run."""
    if backend == "ray":
        check_ray(address)


def _ray(specs: Sequence[RunSpec], todo: list[int], address: str | None, retries: int) -> Outcome:
    import logging

    check_ray(address)
    import ray

    started = not ray.is_initialized()
    if started:
        try:
            ray.init(
                address=address,
                include_dashboard=False,
                log_to_driver=False,
                logging_level=logging.ERROR,  # no "Connecting to existing Ray cluster" lines
                runtime_env={"env_vars": {v: "1" for v in THREAD_VARS}},
            )
        except (ConnectionError, RuntimeError, ValueError) as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise ray_unreachable(address, first) from None
    try:
        task = ray.remote(num_cpus=1, max_retries=retries)(execute)
        refs = {task.remote(specs[i]): i for i in todo}
        while refs:
            ready, _ = ray.wait(list(refs), num_returns=1)
            yield refs.pop(ready[0]), lambda ref=ready[0]: ray.get(ref)
    finally:
        if started:
            ray.shutdown()


def _failure(spec: RunSpec, exc: BaseException) -> str:
    """One failed run, as the failure report lists it."""
    return f"{spec.run_dir} ({type(exc).__name__}: {exc})"


def _raise_failures(failures: list[str]) -> None:
    if failures:
        from uavsim.errors import UserError

        shown = "; ".join(f[:200] for f in failures[:3])
        more = f" (+{len(failures) - 3} more)" if len(failures) > 3 else ""
        raise UserError(
            f"{len(failures)} run(s) failed: {shown}{more}; finished runs are kept, "
            "rerun the same command to retry the rest"
        )
