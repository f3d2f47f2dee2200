"""The ChannelModel interface: ``channel.model`` picks a registered
model, and the simulator and the heuristic's link model both use it."""

from __future__ import annotations

from importlib.metadata import EntryPoint

import numpy as np
import pytest

from uavsim.config import Config, ConfigError, load_config
from uavsim.errors import UserError
from uavsim.physics.channel import (
    ChannelModel,
    ChannelParams,
    RicianUPA,
    make_channel_model,
    register_channel_model,
)
from uavsim.registry import CHANNEL_MODELS
from uavsim.schemes.heuristic import LinkModel
from uavsim.sim.simulator import Simulator, make_streams


@pytest.fixture
def registry(monkeypatch):
    """A private copy of the registry: models registered by a test vanish after it."""
    monkeypatch.setattr(CHANNEL_MODELS, "_entries", dict(CHANNEL_MODELS._entries))
    return CHANNEL_MODELS


class Toy:
    """A model no default could be mistaken for: gain −50 dB − 0.1 dB/m, two fading
    numbers per link (recorded) that fill the first two entries of rows of amplitude
    10⁻⁹ (so every rate is ~10⁻⁸ Mbit/s, where the default model gives Mbit/s)."""

    def __init__(self, p: ChannelParams):
        self.n_antennas = p.n_antennas
        self.fading_seen: list[tuple[int, ...]] = []

    def large_scale_gain_db(self, dist, blocked):
        return -50.0 - 0.1 * dist

    def fading_shape(self, links):
        return (*links, 2)

    def channel_rows(self, dist, direction, blocked, fading):
        self.fading_seen.append(fading.shape)
        rows = np.zeros((*np.broadcast_shapes(fading.shape[:-1], dist.shape), self.n_antennas))
        rows = rows.astype(complex)
        rows[..., :2] = 1e-9 * fading
        return rows

    def steering(self, direction):
        return np.ones((*direction.shape[:-1], self.n_antennas), dtype=complex)


def _cfg(**channel) -> Config:
    return Config(**{"users": {"n_users": 6}, "channel": channel})


def test_default_is_the_spec_model() -> None:
    sim = Simulator(_cfg(), make_streams(0, 1))
    assert Config().channel.model == "rician-upa"
    assert isinstance(sim.channel, RicianUPA) and isinstance(sim.channel, ChannelModel)
    assert sim.channel.fading_shape((3, 6)) == (3, 6, 16)


def test_a_toy_model_reaches_the_simulator_and_the_heuristic(registry) -> None:
    register_channel_model("toy", Toy)
    sim = Simulator(_cfg(model="toy"), make_streams(0, 2))
    assert isinstance(sim.channel, Toy)
    sim.reset()
    _, _, _, info = sim.step(np.zeros((2, sim.action_layout.size)))
    # the simulator: its gains, its fading shape (one link per UD, orthogonal), its rows
    q, ud3 = sim.state.q, np.concatenate([sim.state.ud, np.zeros((2, 6, 1))], -1)
    dist = np.linalg.norm(ud3[:, None] - q[:, :, None], axis=-1)  # (B, N, K) m
    np.testing.assert_allclose(sim._links(q).gain_db, -50.0 - 0.1 * dist)
    assert sim.channel.fading_seen == [(2, 6, 2)]
    assert info["rate_mbps"].max() < 1e-6  # the default model gives Mbit/s here
    # the heuristic's link model: the same gains, and its Monte Carlo on the toy's rows
    model = LinkModel(sim, 0)
    pos = np.array([[100.0, 200.0, 120.0], [300.0, 100.0, 110.0], [250.0, 250.0, 140.0]])
    links = model.links(pos)
    d0 = np.linalg.norm(np.c_[sim.state.ud[0], np.zeros(6)][None] - pos[:, None], axis=-1)
    np.testing.assert_allclose(links.gain_db, -50.0 - 0.1 * d0)
    score = model.mc_satisfaction(links, samples=3)
    assert sim.channel.fading_seen[-1][0] == 3 and sim.channel.fading_seen[-1][-1] == 2
    zero_rate = model._expected_sat(np.zeros(6)).mean()  # every UD served at rate ≈ 0
    np.testing.assert_allclose(score, zero_rate, rtol=1e-6)


def test_spectrum_shared_draws_one_fading_per_pair(registry) -> None:
    register_channel_model("toy", Toy)
    sim = Simulator(_cfg(model="toy", spectrum="shared"), make_streams(0, 2))
    sim.reset()
    sim.step(np.zeros((2, sim.action_layout.size)))
    assert sim.channel.fading_seen == [(2, 3, 6, 2)]


def test_unknown_model_names_the_key_and_suggests() -> None:
    with pytest.raises(
        ConfigError, match=r"channel\.model: 'rician-up'.*did you mean 'rician-upa'"
    ):
        load_config([], ["channel.model=rician-up"])
    with pytest.raises(UserError, match=r"channel\.model = 'rician-up'.*did you mean 'rician-upa'"):
        make_channel_model("rician-up", ChannelParams())


def test_models_from_installed_plugins_are_found(tmp_path, monkeypatch, registry) -> None:
    """``[project.entry-points."uavsim.channel_models"] toy2 = "my_channels:Toy"``: an
    unknown name loads the installed entry points before giving up."""
    (tmp_path / "my_channels_mod.py").write_text(
        "from uavsim.physics.channel import RicianUPA\n"
        "class Louder(RicianUPA):\n"
        "    def large_scale_gain_db(self, dist, blocked):\n"
        "        return super().large_scale_gain_db(dist, blocked) + 3.0\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    eps = [EntryPoint("louder", "my_channels_mod:Louder", CHANNEL_MODELS.group)]
    monkeypatch.setattr(CHANNEL_MODELS, "_plugins", eps)
    p = ChannelParams()
    model = make_channel_model("louder", p)
    assert "louder" in registry
    dist, blocked = np.array([10.0, 100.0]), np.array([False, True])
    np.testing.assert_allclose(
        model.large_scale_gain_db(dist, blocked),
        RicianUPA(p).large_scale_gain_db(dist, blocked) + 3.0,
    )
    with pytest.raises(UserError, match="not a registered channel model"):
        make_channel_model("quieter", p)
