"""What the paper compares: its proposed scheme and its baselines, told by each scheme's
role (``Scheme.meta.role``, :class:`~uavsim.registry.SchemeMeta`); a ``reference`` scheme
(``random``: uniform random actions) is neither the paper's nor beyond it, every other
scheme is beyond the paper. The claims and the figures read the roles from result files:
the metadata each run folder's manifest records (:func:`recorded_metas`), else the
registered scheme's (files from before manifests recorded it)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

from uavsim.registry import SCHEME_META, SchemeMeta
from uavsim.result_files import RunFolder, read_result_json

Metas = Mapping[str, SchemeMeta]


def recorded_metas(
    results: Path, parts: Iterable[str] = ("runs", "sweeps")
) -> dict[str, SchemeMeta]:
    """Each scheme's metadata as the first of its run folders below ``results/PART``
    records it (:meth:`~uavsim.registry.SchemeMetas.get`)."""
    out: dict[str, SchemeMeta] = {}
    for part in parts:
        for path in sorted((Path(results) / part).rglob(RunFolder.MANIFEST)):
            manifest = read_result_json(path, "retrain that run or restore the file")
            name = manifest.get("scheme")
            if isinstance(name, str) and name not in out:
                out[name] = SCHEME_META.get(name, manifest)
    return out


def meta_of(scheme: str, metas: Metas | None = None) -> SchemeMeta:
    """``scheme``'s metadata in ``metas``, else the registered scheme's."""
    return (metas or {}).get(scheme) or SCHEME_META.get(scheme)


def _of_role(schemes: Iterable[str], roles: tuple[str, ...], metas: Metas | None) -> list[str]:
    """The schemes of ``roles`` in legend order (then by name)."""
    found = {s: meta_of(s, metas) for s in set(schemes)}
    chosen = [s for s, m in found.items() if m.role in roles]
    return sorted(chosen, key=lambda s: (found[s].order is None, found[s].order or 0, s))


def paper_schemes(schemes: Iterable[str], metas: Metas | None = None) -> list[str]:
    """The paper's schemes among ``schemes``: its proposed scheme and its baselines."""
    return _of_role(schemes, ("proposed", "baseline"), metas)


def paper_baselines(schemes: Iterable[str], metas: Metas | None = None) -> list[str]:
    """The paper's baselines among ``schemes``, in legend order."""
    return _of_role(schemes, ("baseline",), metas)


def references(schemes: Iterable[str], metas: Metas | None = None) -> list[str]:
    """The reference schemes among ``schemes`` (the floor any scheme should clear)."""
    return _of_role(schemes, ("reference",), metas)


def beyond_paper(schemes: Iterable[str], metas: Metas | None = None) -> list[str]:
    """The schemes among ``schemes`` beyond the paper, sorted by name."""
    return sorted(_of_role(schemes, ("beyond",), metas))
