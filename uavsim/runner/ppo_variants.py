"""SB3's PPO with two optional changes to how it learns (beyond the paper, both off by
default, and then bit for bit SB3's PPO):

- ``value_epochs``: the critic takes more passes over each rollout than the actor. After
  SB3's ``n_epochs`` joint epochs, ``value_epochs − n_epochs`` more epochs minimise the
  value loss alone (the actor's parameters get no gradient, so the optimiser leaves them).
- ``motion_std_final``: the Gaussian's standard deviation of the acceleration entries is
  not learned but scheduled, linearly from ``exp(log_std_init)`` at the first rollout to
  ``motion_std_final`` at the last, so that late in training the mean action, which
  evaluation plays, must carry the speed that sampling found.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch
from stable_baselines3 import PPO
from torch.nn.functional import mse_loss

from uavsim.errors import UserError


class ScheduledPPO(PPO):
    """PPO with extra critic epochs and a scheduled motion std (see the module doc)."""

    def __init__(
        self,
        *args: Any,
        value_epochs: int | None = None,
        motion_std_final: float | None = None,
        motion_slice: tuple[int, int] | None = None,
        **kwargs: Any,
    ) -> None:
        self.value_epochs = value_epochs
        self.motion_std_final = motion_std_final
        self.motion_slice = motion_slice
        self.motion_std_start: float | None = None
        super().__init__(*args, **kwargs)

    def _setup_model(self) -> None:
        super()._setup_model()
        if self.motion_std_final is None:
            return
        log_std = getattr(self.policy, "log_std", None)
        if not isinstance(log_std, torch.nn.Parameter) or self.motion_slice is None:
            raise UserError(
                "training.ppo.motion_std_final needs a policy with a log_std parameter; "
                f"{type(self.policy).__name__} has none (leave the key unset)"
            )
        lo, hi = self.motion_slice
        self.motion_std_start = math.exp(float(log_std[lo].detach()))
        mask = torch.ones_like(log_std)
        mask[lo:hi] = 0.0
        # the motion entries get no gradient, so Adam never moves them between the sets
        log_std.register_hook(lambda grad: grad * mask)

    def motion_std(self) -> float:
        """The scheduled std of the acceleration entries at the current step."""
        assert self.motion_std_start is not None and self.motion_std_final is not None
        done = min(1.0, self.num_timesteps / max(1, self._total_timesteps))
        return self.motion_std_start + (self.motion_std_final - self.motion_std_start) * done

    def collect_rollouts(self, env, callback, rollout_buffer, n_rollout_steps) -> bool:
        if self.motion_std_final is not None:
            lo, hi = self.motion_slice  # type: ignore[misc]
            with torch.no_grad():
                self.policy.log_std[lo:hi] = math.log(self.motion_std())
            self.logger.record("train/motion_std", self.motion_std())
        return super().collect_rollouts(env, callback, rollout_buffer, n_rollout_steps)

    def train(self) -> None:
        super().train()
        extra = (self.value_epochs or self.n_epochs) - self.n_epochs
        if extra <= 0:
            return
        self.policy.set_training_mode(True)
        losses = []
        for _ in range(extra):
            for batch in self.rollout_buffer.get(self.batch_size):
                values = self.policy.predict_values(batch.observations).flatten()
                loss = self.vf_coef * mse_loss(batch.returns, values)
                self.policy.optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
                self.policy.optimizer.step()
                losses.append(loss.item() / self.vf_coef)
        self.logger.record("train/value_loss_extra", float(np.mean(losses)))
