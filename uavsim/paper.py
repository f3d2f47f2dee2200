"""What the paper compares, by registered scheme name: its scheme and its four baselines
(every other scheme is beyond the paper). One list for the claims and the figures."""

PAPER_SCHEME = "proposed"
PAPER_BASELINES = ("pure-ppo", "ddpg", "fixed", "equal-bf")
PAPER_SCHEMES = (PAPER_SCHEME, *PAPER_BASELINES)
