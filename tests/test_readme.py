"""The documented code stays true: each snippet of docs/extending.md ("Adding a component",
linked from the README) registers a working component (and is forgotten after its test)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from uavsim.config import Config, ConfigError, load_config
from uavsim.envs import UAVNetworkEnv
from uavsim.registry import BEAMFORMERS, CHANNEL_MODELS, MOTION_ACTIONS, POLICY_NETWORKS
from uavsim.schemes import get_scheme, scheme_names, unregister

EXTENDING = Path(__file__).resolve().parents[1] / "docs" / "extending.md"
SMALL = ["users.n_users=5", "scene.duration=10"]


def snippets(heading: str) -> list[str]:
    """The python blocks of ``## heading`` in docs/extending.md ("Adding a component")."""
    part = EXTENDING.read_text()
    assert part.startswith("# Adding a component")
    start = part.index(f"\n## {heading}\n")
    end = part.find("\n## ", start + 1)
    return re.findall(r"```python\n(.*?)```", part[start : end if end > 0 else None], re.S)


def run(snippet: str, name: str) -> dict:
    namespace = {"__name__": name}
    # dont_inherit: the snippet runs without this module's __future__ imports
    exec(compile(snippet, "docs/extending.md", "exec", dont_inherit=True), namespace)
    return namespace


@pytest.fixture
def clean(monkeypatch):
    """What a snippet registers is forgotten after the test."""
    from uavsim.plotting import registry as figures

    for reg in (CHANNEL_MODELS, BEAMFORMERS, MOTION_ACTIONS, POLICY_NETWORKS):
        monkeypatch.setattr(reg, "_entries", dict(reg._entries))
    monkeypatch.setattr(figures, "_REGISTERED", dict(figures._REGISTERED))
    added = set(scheme_names())
    yield
    for name in set(scheme_names()) - added:
        unregister(name)


def test_every_component_kind_has_its_snippet() -> None:
    for heading in ("A scheme", "A channel model", "A beamformer", "A motion action",
                    "A policy network", "A figure"):  # fmt: skip
        assert snippets(heading), heading


def test_the_scheme_snippet_works(clean) -> None:
    run(snippets("A scheme")[0], "readme_scheme")
    scheme = get_scheme("my-scheme")
    cfg = scheme.configure(Config())
    assert cfg.channel.spectrum == "shared" and cfg.action.assoc_scale_db == 20.0
    assert cfg.training.ppo.learning_rate == 1e-4
    lr = scheme.load_config(overrides=["training.ppo.learning_rate=3e-4"]).training.ppo
    assert lr.learning_rate == 3e-4
    assert scheme.learns and scheme.meta.colour == "#3182bd" and scheme.meta.role == "beyond"
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    env.step(env.action_space.sample())


def test_the_scheme_with_its_own_network_snippet_works(clean) -> None:
    from uavsim.envs import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer

    run(snippets("A scheme")[1], "readme_network")
    scheme = get_scheme("uav-only")
    cfg = scheme.configure(Config(**{"users": {"n_users": 5}}))
    venv = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=2, seed=0), cfg)
    model = build_model(scheme.algo, cfg, venv, None, scheme.network)
    extractor = model.policy.features_extractor
    assert type(extractor).__name__ == "TimeAndUAVs"
    assert extractor.n == 1 + 3 * 8 < venv.observation_space.shape[0]  # N = 3 UAVs
    assert model.policy.mlp_extractor.policy_net[0].in_features == extractor.n
    model.learn(2 * cfg.training.ppo.n_steps)  # it trains


def test_schemes_from_installed_plugins_are_registered(tmp_path, monkeypatch, clean) -> None:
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


def test_the_channel_model_snippet_works(clean) -> None:
    from uavsim.sim.simulator import Simulator, make_streams

    run(snippets("A channel model")[0], "readme_channel")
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
    cfg = load_config(overrides=["channel.model=rayleigh", "channel.options.extra_loss_db=3"])
    lossy = Simulator(cfg, make_streams(0, 1)).channel
    np.testing.assert_allclose(lossy.large_scale_gain_db(dist, blocked), [-55.0, -87.0])
    with pytest.raises(ConfigError, match=r"^config error at channel\.options\.extra_loss_db: "):
        load_config(overrides=["channel.model=rayleigh", "channel.options.extra_loss_db=-3"])


def _steps(overrides: list[str], n: int = 3):
    env = UAVNetworkEnv(load_config(overrides=[*SMALL, *overrides]))
    env.reset(seed=0)
    for _ in range(n):
        _, reward, *_ = env.step(env.action_space.sample())
        assert np.isfinite(reward)
    return env


def test_the_beamformer_snippet_works(clean) -> None:
    run(snippets("A beamformer")[0], "readme_beamformer")
    env = _steps(["beamforming.method=zf-share", "beamforming.options.share=0.25"])
    assert type(env.unwrapped.sim.beamformer).__name__ == "FunctionBeamformer"
    with pytest.raises(ConfigError, match=r"at beamforming\.options\.shar: zf-share takes no"):
        load_config(overrides=["beamforming.method=zf-share", "beamforming.options.shar=1"])


def test_the_motion_action_snippet_works(clean) -> None:
    run(snippets("A motion action")[0], "readme_motion")
    env = _steps(["action.motion_mode=gentle", "action.motion_options.gain=0.25"])
    assert type(env.unwrapped.sim.motion).__name__ == "Gentle"


def test_the_policy_network_snippet_works(clean) -> None:
    from uavsim.envs import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer

    run(snippets("A policy network")[0], "readme_policy")
    sets = ["training.ppo.policy=narrow", "training.ppo.policy_options.width=16"]
    cfg = load_config(overrides=[*SMALL, *sets])
    venv = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=1, seed=0), cfg)
    assert build_model("ppo", cfg, venv).policy.mlp_extractor.policy_net[0].out_features == 16


def test_the_figure_snippet_works(clean, tmp_path) -> None:
    import json

    from uavsim.plotting.registry import get_figure
    from uavsim.plotting.style import save_figure

    run(snippets("A figure")[0], "readme_figure")
    for name, scheme, sat in (("fixed-s0", "fixed", 0.4), ("random-s0", "random", 0.2)):
        (tmp_path / "runs" / name / "eval").mkdir(parents=True)
        (tmp_path / "runs" / name / "manifest.json").write_text(json.dumps({"scheme": scheme}))
        summary = json.dumps({"mean_satisfaction": sat})
        (tmp_path / "runs" / name / "eval" / "summary.json").write_text(summary)
    fig = get_figure("by-run").draw(tmp_path)
    assert [round(p.get_height(), 3) for p in fig.axes[0].patches] == [0.4, 0.2]
    assert save_figure(fig, tmp_path / "by-run.png")[0].stat().st_size > 0
