"""Experiment runner: evaluation, training runs, run folders (above schemes and envs)."""
