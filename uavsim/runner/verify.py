"""Re-evaluate finished run folders and compare them with their own evaluation files.

What ``uavsim verify`` prints: a run without a network in the loop must re-evaluate
byte for byte, one whose actions come from torch within the cross-CPU tolerance
(:mod:`uavsim.analysis.compare`).
"""

from __future__ import annotations

import platform
import tempfile
from dataclasses import dataclass
from pathlib import Path

from uavsim.analysis.compare import (
    CROSS_CPU_TOLERANCE,
    EVAL_FILES,
    ColumnDiff,
    beyond_tolerance,
    eval_diffs,
)
from uavsim.errors import UserError
from uavsim.result_files import RunFolder
from uavsim.runner.controllers import scheme_controller, torch_in_the_loop
from uavsim.runner.evaluation import evaluate_controller, write_evaluation
from uavsim.runner.run_folder import read_manifest, read_run_config
from uavsim.schemes import get_scheme


@dataclass(frozen=True)
class Verdict:
    run: Path
    scheme: str
    torch: bool  # actions from a torch policy: the tolerance applies
    diffs: list[ColumnDiff]  # every differing column

    @property
    def beyond(self) -> list[ColumnDiff]:
        return beyond_tolerance(self.diffs, CROSS_CPU_TOLERANCE if self.torch else {})

    @property
    def ok(self) -> bool:
        return not self.beyond

    def line(self) -> str:
        """One line for the terminal."""
        if not self.diffs:
            return f"{self.run}: byte-identical"
        worst = max(self.diffs, key=lambda d: d.scaled)
        where = f"{worst.file} {worst.column}, {worst.rows} row(s): scaled {worst.scaled:.2g}"
        if self.ok:
            return f"{self.run}: within the cross-CPU tolerance (largest: {where})"
        need = "byte-identical (no network in the loop)" if not self.torch else "the tolerance"
        return f"{self.run}: DIFFERS beyond {need} (largest: {where})"


def verify_run(run_dir: Path) -> Verdict:
    """Re-evaluate ``run_dir`` on its own config and episodes and compare with its
    ``eval/`` files."""
    run_dir = Path(run_dir)
    ev = RunFolder(run_dir).eval()
    if not ev.has_tables():
        raise UserError(
            f"{run_dir} has no complete evaluation ({', '.join(EVAL_FILES)} in "
            f"{ev.path.name}/) to verify; run `uavsim evaluate {run_dir}` first"
        )
    scheme = get_scheme(read_manifest(run_dir)["scheme"])
    cfg = read_run_config(run_dir)
    episodes = len(ev.metrics.read_text().splitlines()) - 1
    res = evaluate_controller(cfg, scheme_controller(scheme, cfg, run_dir), episodes)
    with tempfile.TemporaryDirectory() as tmp:
        write_evaluation(res, cfg, Path(tmp), scheme.name)
        diffs = eval_diffs(ev.path, Path(tmp))
    return Verdict(run_dir, scheme.name, torch_in_the_loop(scheme), diffs)


def machine() -> dict[str, str]:
    """The CPU a verification ran on (vendor, model, torch's CPU code path)."""
    info = {"machine": platform.machine(), "python": platform.python_version()}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("vendor_id", "model name"):
                info.setdefault(key.strip().replace(" ", "_"), value.strip())
    except OSError:
        info["processor"] = platform.processor()
    import torch

    info["torch"] = torch.__version__
    info["torch_cpu_capability"] = torch.backends.cpu.get_cpu_capability()
    return info
