"""The per-UAV actor (training.ppo.policy: per-uav): equivariance, layout, SB3 round trip."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from _helpers import TINY_TRAINING, set_args
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config import ConfigError, load_config
from uavsim.schemes.policies import PerUAVActor
from uavsim.sim.simulator import Simulator, make_streams


def _obs_and_actor(overrides=(), ids=False):
    cfg = load_config(overrides=["scene.n_uavs=3", "users.n_users=7", *overrides])
    sim = Simulator(cfg, make_streams(4, 2))
    sim.reset()
    rng = np.random.default_rng(0)
    for _ in range(3):  # move off the start so rates, velocities and energies vary
        obs, *_ = sim.step(rng.uniform(-1, 1, (2, sim.action_layout.size)))
    lay = sim.action_layout
    torch.manual_seed(0)
    has_assoc = lay.association.stop > lay.association.start
    actor = PerUAVActor(sim.obs_layout, lay.motion.stop > 0, has_assoc, uav_ids=ids)
    for p in actor.parameters():  # non-trivial weights (the heads start near zero)
        torch.nn.init.normal_(p, std=0.5)
    return sim, torch.as_tensor(obs), actor


def _permute(obs: torch.Tensor, lay, uav_perm, ud_perm) -> torch.Tensor:
    n_u = lay.n_uavs * lay.uav_features
    uavs = obs[:, 1 : 1 + n_u].reshape(-1, lay.n_uavs, lay.uav_features)[:, uav_perm]
    uds = obs[:, 1 + n_u :].reshape(-1, lay.n_uds, lay.ud_features)[:, ud_perm]
    return torch.cat([obs[:, :1], uavs.flatten(1), uds.flatten(1)], dim=1)


def test_actor_is_equivariant_to_permuting_uavs_and_uds():
    sim, obs, actor = _obs_and_actor()
    lay = sim.obs_layout
    N, K = lay.n_uavs, lay.n_uds
    uav_perm, ud_perm = [2, 0, 1], [3, 6, 0, 1, 5, 2, 4]
    out = actor(obs)
    out_p = actor(_permute(obs, lay, uav_perm, ud_perm))
    assert out.shape == (2, sim.action_layout.size)
    motion, motion_p = out[:, : 3 * N].reshape(2, N, 3), out_p[:, : 3 * N].reshape(2, N, 3)
    torch.testing.assert_close(motion[:, uav_perm], motion_p)
    assoc, assoc_p = out[:, 3 * N :].reshape(2, N, K), out_p[:, 3 * N :].reshape(2, N, K)
    torch.testing.assert_close(assoc[:, uav_perm][:, :, ud_perm], assoc_p)
    # and it is not trivially constant: different UAVs get different motion
    assert not torch.allclose(motion[:, 0], motion[:, 1])


def test_uav_ids_tell_identical_uavs_apart():
    """Two UAVs in the same state get the same motion from the equivariant actor, and
    different motions once the UAV index is an input (the default)."""
    for ids, same in ((False, True), (True, False)):
        sim, obs, actor = _obs_and_actor(ids=ids)
        lay = sim.obs_layout
        uavs = obs[:, 1 : 1 + lay.n_uavs * lay.uav_features].reshape(2, lay.n_uavs, -1).clone()
        uavs[:, 1] = uavs[:, 0]
        twin = torch.cat([obs[:, :1], uavs.flatten(1), obs[:, 1 + uavs[0].numel() :]], dim=1)
        motion = actor(twin)[:, : 3 * lay.n_uavs].reshape(2, lay.n_uavs, 3)
        assert torch.allclose(motion[:, 0], motion[:, 1]) == same


def test_actor_without_association_outputs_motion_only():
    sim, obs, actor = _obs_and_actor(["action.association=gain"])
    assert actor(obs).shape == (2, 3 * 3) == (2, sim.action_layout.size)


def test_per_uav_policy_has_no_head_for_free_beams():
    with pytest.raises(ConfigError, match=r"training\.ppo\.policy"):
        load_config(overrides=["training.ppo.policy=per-uav", "beamforming.method=free"])


@pytest.mark.parametrize("ids", [True, False])
def test_config_reaches_the_policy(ids):
    from uavsim.envs import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer

    cfg = load_config(
        overrides=["training.ppo.policy=per-uav", f"training.ppo.per_uav_ids={str(ids).lower()}",
                   "training.ppo.log_std_init=-2.0", "users.n_users=5"]
    )  # fmt: skip
    venv = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=2, seed=0), cfg)
    policy = build_model("ppo", cfg, venv, None).policy
    assert policy.mlp_extractor.actor.n_ids == (3 if ids else 0)
    torch.testing.assert_close(policy.log_std, torch.full_like(policy.log_std, -2.0))


def test_per_uav_policy_trains_saves_loads_and_evaluates(tmp_path):
    run = tmp_path / "run"
    res = CliRunner().invoke(
        app,
        ["train", "--scheme", "proposed", "--preset", "smoke", "--steps", "40",
         *set_args({**TINY_TRAINING, "training.ppo.policy": "per-uav",
                    "training.eval_episodes": 2}), "--out", str(run)],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    res = CliRunner().invoke(app, ["evaluate", str(run), "--episodes", "2"])
    assert res.exit_code == 0, res.output  # model.zip loads back into PerUAVPolicy
