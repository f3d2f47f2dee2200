"""Keep freed memory for reuse instead of returning it to the OS (glibc only).

A batched slot allocates and frees dozens of temporaries of 0.1–2 MB. glibc serves
blocks above its mmap threshold with fresh pages and trims the heap top when it frees
them, so each temporary page-faults anew: about 900 page faults per ZF call at B = 64,
a third of the step. Raising the trim and mmap thresholds lets freed blocks be reused.
Nothing changes numerically; peak memory stays bounded by the largest working set.
Set ``UAVSIM_MALLOC_TUNING=0`` to leave the allocator alone.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

_M_TRIM_THRESHOLD = -1
_M_TOP_PAD = -2
_M_MMAP_THRESHOLD = -3
_TRIM_BYTES = 256 * 2**20  # free heap top kept before trimming
_TOP_PAD_BYTES = 16 * 2**20  # extra heap requested per growth
_MMAP_BYTES = 32 * 2**20  # blocks below this come from the (reused) heap

_done = False


def keep_freed_memory() -> bool:
    """Tune glibc's malloc once per process; True if it was tuned (now or before)."""
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux") or os.environ.get("UAVSIM_MALLOC_TUNING") == "0":
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # not glibc (e.g. musl)
        return False
    ok = all(
        mallopt(param, value) == 1
        for param, value in (
            (_M_TRIM_THRESHOLD, _TRIM_BYTES),
            (_M_TOP_PAD, _TOP_PAD_BYTES),
            (_M_MMAP_THRESHOLD, _MMAP_BYTES),
        )
    )
    _done = ok
    return ok
