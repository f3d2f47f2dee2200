"""Extension points of the learners: a scheme's own network, the
algorithm table, and a plugin that ships a network."""

from __future__ import annotations

from importlib.metadata import EntryPoint

import pytest
from _helpers import TINY_TRAINING, set_args
from stable_baselines3 import PPO
from stable_baselines3.common.policies import ActorCriticPolicy
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config import load_config
from uavsim.envs import UAVNetworkVecEnv
from uavsim.errors import UserError
from uavsim.runner.learners import build_model, load_model, reward_normalizer
from uavsim.schemes import get_scheme, load_plugins
from uavsim.schemes.base import Scheme, register


@pytest.fixture(scope="module")
def venv():
    cfg = load_config(overrides=["users.n_users=5"])
    return cfg, reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=2, seed=0), cfg)


def test_an_unknown_algorithm_is_rejected_not_turned_into_ddpg(venv, tmp_path) -> None:
    cfg, env = venv
    with pytest.raises(UserError, match=r"unknown learning algorithm 'a2c'.*known: ppo, ddpg"):
        build_model("a2c", cfg, env)
    with pytest.raises(UserError, match="unknown learning algorithm 'a2c'"):
        load_model("a2c", tmp_path / "model.zip")


def test_the_schemes_network_gets_the_layouts_and_reaches_sb3(venv) -> None:
    cfg, env = venv
    seen = {}

    def narrow(sim, cfg_):
        seen["obs"], seen["cfg"] = sim.obs_layout.size, cfg_
        return ActorCriticPolicy, {"net_arch": [16], "log_std_init": -2.0}

    model = build_model("ppo", cfg, env, None, narrow)
    assert seen == {"obs": env.observation_space.shape[0], "cfg": cfg}
    assert isinstance(model, PPO)
    assert model.policy.mlp_extractor.policy_net[0].out_features == 16
    assert (model.policy.log_std.detach() == -2.0).all()
    # without one, the config's training.ppo.policy picks the network (the paper's MLP here)
    default = build_model("ppo", cfg, env)
    assert default.policy.mlp_extractor.policy_net[0].out_features == 256


def test_ddpg_takes_a_schemes_network_too(venv) -> None:
    cfg, env = venv
    model = build_model("ddpg", cfg, env, None, lambda sim, c: ("MlpPolicy", {"net_arch": [8]}))
    assert model.actor.mu[0].out_features == 8


def test_a_network_needs_a_learner() -> None:
    with pytest.raises(ValueError, match="network but no algo"):
        register(Scheme("net-no-algo", "x", controller=object, network=lambda s, c: None))


def test_log_std_init_association_sets_the_association_part_or_says_why_not(venv) -> None:
    class NoLogStd(ActorCriticPolicy):
        def _build(self, lr_schedule) -> None:
            super()._build(lr_schedule)
            del self.log_std

    cfg, env = venv
    ppo = cfg.training.ppo.model_copy(update={"log_std_init_association": -3.0})
    cfg = cfg.model_copy(update={"training": cfg.training.model_copy(update={"ppo": ppo})})
    model = build_model("ppo", cfg, env)
    assoc = env.get_attr("sim")[0].action_layout.association
    assert (model.policy.log_std[assoc] == -3.0).all()
    assert (model.policy.log_std[: assoc.start] == ppo.log_std_init).all()
    with pytest.raises(UserError, match=r"log_std_init_association.*NoLogStd has none"):
        build_model("ppo", cfg, env, None, lambda sim, c: (NoLogStd, {}))


PLUGIN = '''
from stable_baselines3.common.policies import ActorCriticPolicy
from uavsim.schemes.base import Scheme, register


class PluginPolicy(ActorCriticPolicy):
    """A network shipped by a plugin: a narrow tanh MLP."""

    def __init__(self, *args, width: int, **kwargs):
        super().__init__(*args, net_arch=[width, width], **kwargs)


def plugin_network(sim, cfg):
    return PluginPolicy, {"width": 12}


register(Scheme("plugin-net", "PPO on a plugin's network", algo="ppo", network=plugin_network))
'''


def test_an_entry_point_plugin_ships_a_network(tmp_path, monkeypatch) -> None:
    """A plugin package's scheme trains its own policy class; the saved model names the
    class by its module path, so `evaluate` loads it back."""
    (tmp_path / "net_plugin_mod.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert load_plugins([EntryPoint("net", "net_plugin_mod", "uavsim.schemes")]) == ["net"]
    assert get_scheme("plugin-net").network is not None
    run = tmp_path / "run"
    res = CliRunner().invoke(
        app,
        ["train", "--scheme", "plugin-net", "--preset", "smoke", "--steps", "40",
         *set_args({**TINY_TRAINING, "training.eval_episodes": 1}), "--out", str(run)],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    policy = load_model("ppo", run / "model.zip").policy
    assert type(policy).__name__ == "PluginPolicy" and type(policy).__module__ == "net_plugin_mod"
    assert policy.mlp_extractor.policy_net[0].out_features == 12
    res = CliRunner().invoke(app, ["evaluate", str(run), "--episodes", "1"])
    assert res.exit_code == 0, res.output


def test_the_shared_actor_network_refuses_free_beams() -> None:
    from uavsim.schemes.networks import per_uav_network

    cfg = load_config(overrides=["users.n_users=4", "beamforming.method=free"])
    env = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=1, seed=0), cfg)
    with pytest.raises(UserError, match=r"no head for free beams"):
        build_model("ppo", cfg, env, None, per_uav_network)


def test_linear_learning_rate_schedule_decays_to_zero() -> None:
    from uavsim.runner.learners import learning_rate

    sched = learning_rate(5e-4, "linear")
    # SB3 passes progress_remaining: 1 at the start of training, 0 at the end
    assert sched(1.0) == pytest.approx(5e-4)
    assert sched(0.5) == pytest.approx(2.5e-4)
    assert sched(0.0) == pytest.approx(0.0)
    assert learning_rate(5e-4, "constant") == 5e-4
