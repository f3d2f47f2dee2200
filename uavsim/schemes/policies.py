"""Policy networks that schemes supply (:attr:`uavsim.schemes.base.Scheme.network`).

``PerUAVPolicy``: one actor shared by every UAV (beyond the paper; the ``proposed-shared``
scheme, or ``training.ppo.policy: per-uav``).

The paper's PPO reads the flat observation with one MLP, so the same situation (a UAV
near a face, a UD close by) must be learnt once per UAV index, from a reward that sums
every UAV's penalties. Here every UAV n runs the same networks on its own view:

* pair encoder φ over (UAV n, UD k): n's own features, UD k's position relative to n and
  its distance, urgency, rate, satisfaction and indoor flag → e_nk;
* neighbour encoder χ over (UAV n, UAV m ≠ n): m's position and velocity relative to n,
  m alive → pooled by the mean;
* UAV encoder ψ on [t/T, n's features, mean_k e_nk, max_k e_nk, neighbours, one-hot n]
  → u_n (the one-hot only with ``training.ppo.per_uav_ids``, the default);
* heads: motion_n = W_m u_n (3 values), association_nk = w_a·[u_n, e_nk] (1 value).

So the actor is equivariant to permuting UDs, and to permuting UAVs without the one-hot
(which is what lets twin UAVs collide, docs/model.md §6); its output is laid out like
the env's action (all motion, n-major, then all association, n-major). The critic is the
usual MLP on the flat observation. The Gaussian's log std stays one parameter per action
dimension, as in SB3's MlpPolicy.
"""

from __future__ import annotations

import itertools
from typing import Any

import torch
from gymnasium import spaces
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn

from uavsim.sim.simulator import ObsLayout


def _mlp(sizes: list[int]) -> nn.Sequential:
    layers: list[nn.Module] = []
    for a, b in itertools.pairwise(sizes):
        layers += [nn.Linear(a, b), nn.Tanh()]
    return nn.Sequential(*layers)


class PerUAVActor(nn.Module):
    """obs (B, obs_size) → action means (B, action_size)."""

    def __init__(
        self,
        layout: ObsLayout,
        motion: bool,
        association: bool,
        hidden: int = 64,
        uav_ids: bool = True,
    ):
        super().__init__()
        self.layout, self.motion, self.association = layout, motion, association
        # a one-hot UAV index breaks the symmetry between UAVs in the same situation, which
        # a purely equivariant deterministic policy would steer to the same place
        self.n_ids = layout.n_uavs if uav_ids else 0
        f_u, f_d = layout.uav_features, layout.ud_features
        self.pair = _mlp([f_u + 1 + f_d, hidden, hidden])  # + distance
        self.neighbour = _mlp([2 * 3 + 1, hidden])  # relative position, velocity; alive
        self.uav = _mlp([1 + f_u + 2 * hidden + hidden + self.n_ids, hidden, hidden])
        self.motion_head = nn.Linear(hidden, 3)
        self.assoc_head = nn.Linear(2 * hidden, 1)
        self.init_heads()

    def init_heads(self) -> None:
        """SB3's small init of the action net: the policy starts near zero mean."""
        for head in (self.motion_head, self.assoc_head):
            nn.init.orthogonal_(head.weight, gain=0.01)
            nn.init.zeros_(head.bias)

    def split(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        lay = self.layout
        n_u = lay.n_uavs * lay.uav_features
        t = obs[:, :1]
        uavs = obs[:, 1 : 1 + n_u].reshape(-1, lay.n_uavs, lay.uav_features)
        uds = obs[:, 1 + n_u :].reshape(-1, lay.n_uds, lay.ud_features)
        return t, uavs, uds

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        t, uavs, uds = self.split(obs)
        B, N, K = obs.shape[0], self.layout.n_uavs, self.layout.n_uds
        pos, vel, alive = uavs[..., :3], uavs[..., 3:6], uavs[..., 7:8]
        # (UAV n, UD k) pairs: UD position relative to the UAV, on the normalised map
        rel = uds[:, None, :, :2] - pos[:, :, None, :2]  # (B, N, K, 2)
        dist = rel.norm(dim=-1, keepdim=True)
        pair_in = torch.cat(
            [
                uavs[:, :, None, :].expand(B, N, K, -1),
                rel,
                dist,
                uds[:, None, :, 2:].expand(B, N, K, -1),
            ],
            dim=-1,
        )
        e = self.pair(pair_in)  # (B, N, K, h)
        # (UAV n, UAV m) pairs, m ≠ n, mean-pooled (zero for a single UAV)
        nb_in = torch.cat(
            [
                pos[:, None, :, :] - pos[:, :, None, :],
                vel[:, None, :, :] - vel[:, :, None, :],
                alive[:, None, :, :].expand(B, N, N, 1),
            ],
            dim=-1,
        )
        others = 1.0 - torch.eye(N, device=obs.device)[None, :, :, None]
        nb = (self.neighbour(nb_in) * others).sum(2) / max(N - 1, 1)  # (B, N, h)
        ids = torch.eye(N, device=obs.device)[None].expand(B, N, N)[..., : self.n_ids]
        u = self.uav(
            torch.cat([t[:, None, :].expand(B, N, 1), uavs, e.mean(2), e.amax(2), nb, ids], dim=-1)
        )  # (B, N, h)
        parts = []
        if self.motion:
            parts.append(self.motion_head(u).reshape(B, N * 3))
        if self.association:
            pair_u = torch.cat([u[:, :, None, :].expand(B, N, K, -1), e], dim=-1)
            parts.append(self.assoc_head(pair_u).reshape(B, N * K))
        return torch.cat(parts, dim=-1)


class PerUAVExtractor(nn.Module):
    """SB3's mlp_extractor slot: the actor's 'latent' is already the action mean."""

    def __init__(self, actor: PerUAVActor, obs_size: int, net_arch: list[int], action_size: int):
        super().__init__()
        self.actor = actor
        self.critic = _mlp([obs_size, *net_arch])
        self.latent_dim_pi = action_size
        self.latent_dim_vf = net_arch[-1]

    def forward(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.forward_actor(features), self.forward_critic(features)

    def forward_actor(self, features: torch.Tensor) -> torch.Tensor:
        return self.actor(features)

    def forward_critic(self, features: torch.Tensor) -> torch.Tensor:
        return self.critic(features)


class PerUAVPolicy(ActorCriticPolicy):
    """SB3 ActorCriticPolicy whose actor is :class:`PerUAVActor`.

    policy_kwargs: ``obs_layout`` (ObsLayout), ``motion`` and ``association`` (which
    action parts exist), ``vf_arch`` (critic MLP sizes), ``uav_ids`` (index input)."""

    def __init__(
        self,
        observation_space: spaces.Box,
        action_space: spaces.Box,
        lr_schedule: Any,
        *,
        obs_layout: ObsLayout | list[int],
        motion: bool,
        association: bool,
        vf_arch: list[int],
        uav_ids: bool = True,
        **kwargs: Any,
    ):
        # saved models keep policy_kwargs as JSON, which turns the NamedTuple into a list
        self._actor_args = (ObsLayout(*obs_layout), motion, association)
        self._uav_ids = uav_ids
        self._vf_arch = list(vf_arch)
        super().__init__(observation_space, action_space, lr_schedule, **kwargs)

    def _build_mlp_extractor(self) -> None:
        actor = PerUAVActor(*self._actor_args, uav_ids=self._uav_ids)
        self.mlp_extractor = PerUAVExtractor(
            actor, self.features_dim, self._vf_arch, self.action_space.shape[0]
        )

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)  # (its orthogonal init also reaches the heads)
        self.action_net = nn.Identity()  # the actor's heads already give the action mean
        self.mlp_extractor.actor.init_heads()
        self.optimizer = self.optimizer_class(
            self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs
        )
