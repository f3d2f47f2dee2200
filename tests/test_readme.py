"""The README's code stays true: the 'Adding a scheme' snippet registers a working scheme."""

from __future__ import annotations

import re
from pathlib import Path

from uavsim.config import Config
from uavsim.envs import UAVNetworkEnv
from uavsim.schemes import get_scheme, scheme_names

README = Path(__file__).resolve().parents[1] / "README.md"


def test_adding_a_scheme_snippet_works() -> None:
    text = README.read_text()
    section = text[text.index("### Adding a scheme") :]
    snippet = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(snippet, "README.md", "exec"), {})
    assert "my-scheme" in scheme_names()
    scheme = get_scheme("my-scheme")
    cfg = scheme.configure(Config())
    assert cfg.channel.spectrum == "shared" and cfg.action.assoc_scale_db == 20.0
    assert cfg.training.ppo.learning_rate == 1e-4
    assert (
        scheme.load_config(overrides=["training.ppo.learning_rate=3e-4"]).training.ppo.learning_rate
        == 3e-4
    )
    assert scheme.learns
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    env.step(env.action_space.sample())


def test_a_scheme_with_its_own_network_snippet_works() -> None:
    """The second snippet of 'Adding a scheme': PPO built on the scheme's network."""
    from uavsim.envs import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer

    text = README.read_text()
    start = text.index("### Adding a scheme")
    section = text[start : text.index("\n## ", start)]
    snippet = re.findall(r"```python\n(.*?)```", section, re.S)[1]
    exec(compile(snippet, "README.md", "exec"), {"__name__": "readme_network"})
    scheme = get_scheme("uav-only")
    cfg = scheme.configure(Config(**{"users": {"n_users": 5}}))
    venv = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=2, seed=0), cfg)
    model = build_model(scheme.algo, cfg, venv, None, scheme.network)
    extractor = model.policy.features_extractor
    assert type(extractor).__name__ == "TimeAndUAVs"
    assert extractor.n == 1 + 3 * 8 < venv.observation_space.shape[0]  # N = 3 UAVs
    assert model.policy.mlp_extractor.policy_net[0].in_features == extractor.n
    model.learn(2 * cfg.training.ppo.n_steps)  # it trains


def test_schemes_from_installed_plugins_are_registered(tmp_path, monkeypatch) -> None:
    """A package of your own declares `[project.entry-points."uavsim.schemes"]
    mine = "my_pkg.schemes"`; importing uavsim.schemes loads it."""
    from importlib.metadata import EntryPoint

    from uavsim.schemes import load_plugins

    (tmp_path / "my_plugin_mod.py").write_text(
        "from uavsim.schemes.base import Scheme, register\n"
        "register(Scheme('plugin-scheme', 'a plugin', patch={}, algo='ppo'))\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    ep = EntryPoint("mine", "my_plugin_mod", "uavsim.schemes")
    assert load_plugins([ep]) == ["mine"]
    assert get_scheme("plugin-scheme").learns


def test_adding_a_channel_model_snippet_works(monkeypatch) -> None:
    """'Adding a channel model': the snippet's Rayleigh model drives a Simulator."""
    import numpy as np

    from uavsim.registry import CHANNEL_MODELS
    from uavsim.sim.simulator import Simulator, make_streams

    monkeypatch.setattr(CHANNEL_MODELS, "_entries", dict(CHANNEL_MODELS._entries))
    text = README.read_text()
    start = text.index("### Adding a channel model")
    section = text[start : text.index("\n## ", start)]
    snippet = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(snippet, "README.md", "exec"), {"__name__": "readme_channel"})
    sim = Simulator(Config(**{"channel": {"model": "rayleigh"}}), make_streams(0, 2))
    assert type(sim.channel).__name__ == "Rayleigh"
    dist, blocked = np.array([10.0, 100.0]), np.array([False, True])
    # ρ = −30 dB, β = 2.2, L = 10 dB: −52 dB at 10 m, −84 dB at 100 m behind an obstacle
    np.testing.assert_allclose(sim.channel.large_scale_gain_db(dist, blocked), [-52.0, -84.0])
    no_fading = np.zeros((2, sim.Nr))  # no line of sight: nothing without the fading
    rows = sim.channel.channel_rows(dist, np.zeros((2, 3)), blocked, no_fading)
    assert rows.shape == (2, 16) and np.all(rows == 0)
    sim.reset()
    _, reward, _, info = sim.step(np.zeros((2, sim.action_layout.size)))
    assert np.all(np.isfinite(reward)) and info["rate_mbps"].max() > 0
