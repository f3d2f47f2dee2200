"""What the paper compares, by registered scheme name: its scheme and its four baselines;
``random`` is a reference (uniform random actions), every other scheme is beyond the
paper. One list for the claims and the figures."""

from collections.abc import Iterable

PAPER_SCHEME = "proposed"
PAPER_BASELINES = ("pure-ppo", "ddpg", "fixed", "equal-bf")
PAPER_SCHEMES = (PAPER_SCHEME, *PAPER_BASELINES)
REFERENCE = "random"  # the floor any scheme should clear; neither the paper's nor beyond it


def beyond_paper(schemes: Iterable[str]) -> list[str]:
    """The schemes among ``schemes`` beyond the paper (not in PAPER_SCHEMES, not the
    reference), sorted by name."""
    return sorted(set(schemes) - set(PAPER_SCHEMES) - {REFERENCE})
