"""Imports point one way (README, Layering): each package imports only from the layers
below it, physics stays pure numpy, and plotting never simulates or trains."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "uavsim"

# Layer rank of each part of uavsim; a module may import parts of equal or lower rank.
RANK = {
    "errors": 0, "config": 0, "result_files": 0, "paper": 0, "registry": 0,
    "physics": 1, "sim": 2, "envs": 3, "schemes": 4, "runner": 5, "cli": 6,
    "plotting": 3,  # reads result files; may draw a sim Layout for `scenario show`
    "analysis": 1,  # reads result files only: claims, statistics, comparisons
}  # fmt: skip
FORBIDDEN = {
    "physics": {"gymnasium", "stable_baselines3", "matplotlib", "torch", "pandas"},
    "sim": {"gymnasium", "stable_baselines3", "matplotlib", "torch"},
    "plotting": {"gymnasium", "stable_baselines3", "torch", "uavsim.envs", "uavsim.runner"},
    "analysis": {
        "gymnasium", "stable_baselines3", "torch", "matplotlib",
        "uavsim.sim", "uavsim.envs", "uavsim.schemes", "uavsim.runner",
    },
}  # fmt: skip


def imports(path: Path, text: str | None = None) -> set[str]:
    """Every module ``path`` imports, relative imports resolved against its package, and
    each name of ``from M import name`` also as ``M.name`` (it may be a submodule, as in
    ``from uavsim import runner``). ``text``: the source, if not the file's own."""
    package = ("uavsim", *path.relative_to(PKG).parent.parts)
    out = set()
    for node in ast.walk(ast.parse(path.read_text() if text is None else text)):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else ()
            mod = ".".join([*base, *([node.module] if node.module else [])])
            out |= {mod} | {f"{mod}.{a.name}" for a in node.names}
    return out


def part_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if parts[0] == "uavsim" and len(parts) > 1 else None


MODULES = sorted(p for p in PKG.rglob("*.py"))


@pytest.mark.parametrize("path", MODULES, ids=[str(p.relative_to(PKG)) for p in MODULES])
def test_imports_point_downwards(path: Path) -> None:
    rel = path.relative_to(PKG)
    here = rel.parts[0].removesuffix(".py")
    if here not in RANK:
        return  # uavsim/__init__.py
    for mod in imports(path):
        top = mod.split(".")[0]
        assert not any(mod == f or mod.startswith(f + ".") for f in FORBIDDEN.get(here, ())), (
            f"{rel} imports {mod}"
        )
        if top == "uavsim" and (there := part_of(mod)) in RANK and there != here:
            assert RANK[there] <= RANK[here], f"{rel} ({here}) imports {mod} ({there}): upwards"


def test_relative_and_package_imports_are_resolved() -> None:
    """The layering check sees imports that do not spell out their module."""
    text = "from ..runner import stats\nfrom uavsim import runner\nfrom . import geometry\n"
    seen = imports(PKG / "physics" / "energy.py", text)
    assert {"uavsim.runner", "uavsim.runner.stats", "uavsim.physics.geometry"} <= seen
    assert part_of("uavsim.runner.stats") == "runner" and RANK["runner"] > RANK["physics"]


def test_every_part_of_uavsim_has_a_layer() -> None:
    """A new subpackage or top-level module must be given a rank, or its imports would go
    unchecked (the check skips names it cannot rank)."""
    parts = {p.name for p in PKG.iterdir() if (p / "__init__.py").is_file()}
    parts |= {p.stem for p in PKG.glob("*.py") if p.name != "__init__.py"}
    assert parts == set(RANK), parts ^ set(RANK)


def test_plotting_never_simulates() -> None:
    """plotting draws from result files: of the simulator it may use only the Layout type
    (``scenario show``), and every figure's drawing function lives in uavsim.plotting
    (the registry imports them by name, which the import check cannot see)."""
    from uavsim.plotting.registry import FIGURES

    for path in (PKG / "plotting").rglob("*.py"):
        sim = {m for m in imports(path) if m.startswith("uavsim.sim")}
        assert sim <= {"uavsim.sim.layout", "uavsim.sim.layout.Layout"}, (path.name, sim)
    assert all(f.draw_with.startswith("uavsim.plotting.") for f in FIGURES)


def test_the_readme_diagram_shows_each_part_at_its_rank() -> None:
    """README "Layering" draws every part of RANK at its rank, and no other."""
    import re

    text = (PKG.parent / "README.md").read_text()
    start = text.index("## Layering")
    begin = text.index("```\n", start) + 4
    block = text[begin : text.index("\n```", begin)]
    drawn, rank = {}, None
    for line in block.splitlines():
        if m := re.match(r" (\d)  (\w+) ", line):
            rank, part = int(m.group(1)), m.group(2)
        elif m := re.match(r" {4}(\w+) +uavsim/", line):
            part = m.group(1)
        else:
            continue
        drawn[part] = rank
    assert drawn == RANK
