"""Training curricula (beyond the paper): settings of the training env that move with the
training progress. Evaluation envs are built fresh from the config and never see them."""

from __future__ import annotations

from stable_baselines3.common.callbacks import BaseCallback

from uavsim.config.models import Config


def battery_factor(cfg: Config, steps: int) -> float:
    """The multiple of energy.battery_j that training episodes start with after ``steps``
    env steps: ``battery_start`` at 0, moving linearly to 1 at ``until`` × total_steps."""
    c = cfg.training.curriculum
    progress = min(steps / (c.until * cfg.training.total_steps), 1.0)
    return c.battery_start + (1.0 - c.battery_start) * progress


def set_battery(venv, cfg: Config, steps: int) -> None:
    """The training simulator's battery for the episodes it resets from now on (the
    batched env's ``set_battery``, through any wrappers)."""
    venv.env_method("set_battery", cfg.energy.battery_j * battery_factor(cfg, steps), indices=[0])


class BatteryCurriculum(BaseCallback):
    """Sets the training simulator's battery for the episodes it resets from now on."""

    def __init__(self, cfg: Config):
        super().__init__()
        self.cfg = cfg

    def _on_step(self) -> bool:
        set_battery(self.training_env, self.cfg, self.num_timesteps)
        return True


def curriculum_callbacks(cfg: Config, venv=None, steps: int = 0) -> list[BaseCallback]:
    """The callbacks of the curricula ``cfg`` asks for (none by default). Given the training
    ``venv``, the schedule's value at ``steps`` is set on it now, so that the episodes SB3
    resets before its first callback (at the start of ``learn``) have it too."""
    if cfg.training.curriculum.battery_start == 1.0:
        return []
    if venv is not None:
        set_battery(venv, cfg, steps)
    return [BatteryCurriculum(cfg)]
