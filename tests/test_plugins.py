"""Every kind of component is added in at most 2 files: its module, and an
entry point in its package's ``pyproject.toml`` (or, inside uavsim, one import). Each is
defined here, in a test module, and registered from it as a plugin would: a channel model
with a parameter of its own, a beamformer, a motion action, a policy network, a figure
and a scheme; each loads a config with its own section (a bad option is one line naming
its key), and runs: env steps, a model, a figure drawn, an evaluation."""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib.metadata import EntryPoint
from pathlib import Path

import numpy as np
import pytest
from _helpers import SMALL_OVERRIDES, set_args
from pydantic import BaseModel, ConfigDict, Field
from typer.testing import CliRunner

from uavsim.cli.main import app
from uavsim.config import ConfigError, load_config
from uavsim.physics.beamformers import BeamInputs, BeamSetup, FunctionBeamformer
from uavsim.physics.beamforming import zf_water_filling
from uavsim.physics.channel import ChannelParams, RicianUPA, register_channel_model
from uavsim.physics.motion import MotionSetup
from uavsim.registry import BEAMFORMERS, CHANNEL_MODELS, MOTION_ACTIONS, POLICY_NETWORKS
from uavsim.sim.simulator import Simulator, make_streams

runner = CliRunner()


class Options(BaseModel):
    """A component's own config section: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", frozen=True)


# ------------------------------------------------------------------ a channel model
class ExtraLoss:
    """The default Rician UPA channel with an extra loss of its own on every link."""

    class Options(Options):
        loss_db: float = Field(10.0, ge=0)  # dB on every link

    def __init__(self, p: ChannelParams, o: ExtraLoss.Options):
        self.base, self.loss_db = RicianUPA(p), o.loss_db
        self.n_antennas = p.n_antennas

    def large_scale_gain_db(self, dist, blocked):
        return self.base.large_scale_gain_db(dist, blocked) - self.loss_db

    def fading_shape(self, links):
        return self.base.fading_shape(links)

    def channel_rows(self, dist, direction, blocked, fading):
        rows = self.base.channel_rows(dist, direction, blocked, fading)
        return rows * 10 ** (-self.loss_db / 20)

    def steering(self, direction):
        return self.base.steering(direction)


# ------------------------------------------------------------------ a beamformer
def zf_share(s: BeamSetup, o: ZfShareOptions) -> FunctionBeamformer:
    """ZF water-filling on a share of each UAV's power budget."""
    return FunctionBeamformer(
        lambda x: zf_water_filling(
            x.H_slots, o.share * x.p_max, x.noise_w, x.valid, s.solver, s.tolerance,
            s.regularization,
        )
    )  # fmt: skip


class ZfShareOptions(Options):
    share: float = Field(0.5, gt=0, le=1)  # of P_max


zf_share.Options = ZfShareOptions  # type: ignore[attr-defined]  # for an entry point


# ------------------------------------------------------------------ a motion action
@dataclass(frozen=True)
class Gentle:
    """The action is a/a_max scaled by a gain of its own: gentler accelerations."""

    s: MotionSetup
    o: Gentle.Options

    class Options(Options):
        gain: float = Field(0.5, gt=0, le=1)

    def acceleration(self, q, v, u):
        return self.o.gain * self.s.a_max * u

    def command(self, q, v, v_des, failed):
        a = np.where(failed[..., None], 0.0, (v_des - v) / self.s.dt)
        limit = self.o.gain * self.s.a_max
        norm = np.linalg.norm(a, axis=-1, keepdims=True)
        return a * np.minimum(1.0, limit / np.maximum(norm, 1e-12)) / limit


# ------------------------------------------------------------------ a policy network
def narrow_mlp(layouts, cfg, o: NarrowOptions):
    """π and V MLPs of one hidden layer of ``width`` units."""
    return "MlpPolicy", {"net_arch": {"pi": [o.width], "vf": [o.width]}}


class NarrowOptions(Options):
    width: int = Field(16, ge=1)


narrow_mlp.Options = NarrowOptions  # type: ignore[attr-defined]

COMPONENTS = {  # registry → (name, factory): what a plugin module registers
    "channel": (CHANNEL_MODELS, "extra-loss", ExtraLoss),
    "beamformer": (BEAMFORMERS, "zf-share", zf_share),
    "motion": (MOTION_ACTIONS, "gentle", Gentle),
    "network": (POLICY_NETWORKS, "narrow-mlp", narrow_mlp),
}


@pytest.fixture
def registered():
    """Each component registered as its plugin module would; forgotten after the test."""
    register_channel_model("extra-loss", ExtraLoss, ExtraLoss.Options)
    BEAMFORMERS.register("zf-share", zf_share, ZfShareOptions, summary="ZF on a power share")
    MOTION_ACTIONS.register("gentle", Gentle, Gentle.Options)
    POLICY_NETWORKS.register("narrow-mlp", narrow_mlp, NarrowOptions)
    yield
    for reg, name, _ in COMPONENTS.values():
        reg.unregister(name)


def _config_error(overrides: list[str]) -> str:
    with pytest.raises(ConfigError) as exc:
        load_config(overrides=[*SMALL_OVERRIDES, *overrides])
    msg = str(exc.value)
    assert "\n" not in msg, msg
    return msg


def _step(cfg, n: int = 3, action: float = 0.0) -> tuple[Simulator, list[dict]]:
    sim = Simulator(cfg, make_streams(0, 2))
    sim.reset()
    infos = [sim.step(np.full((2, sim.action_layout.size), action))[3] for _ in range(n)]
    return sim, infos


def test_a_channel_model_with_a_parameter_of_its_own(registered) -> None:
    cfg = load_config(
        overrides=[*SMALL_OVERRIDES, "channel.model=extra-loss", "channel.options.loss_db=20"]
    )
    sim, infos = _step(cfg)
    assert isinstance(sim.channel, ExtraLoss) and sim.channel.loss_db == 20
    dist, blocked = np.array([10.0, 100.0]), np.array([False, True])
    base = RicianUPA(sim.chan).large_scale_gain_db(dist, blocked)
    np.testing.assert_allclose(sim.channel.large_scale_gain_db(dist, blocked), base - 20)
    _, plain = _step(load_config(overrides=SMALL_OVERRIDES))
    assert 0 < infos[-1]["rate_mbps"].sum() < plain[-1]["rate_mbps"].sum()
    assert _config_error(["channel.model=extra-loss", "channel.options.loss_db=-1"]) == (
        "config error at channel.options.loss_db: Input should be greater than or equal to 0"
    )
    assert "channel.options.los: extra-loss takes no such option (its options: loss_db)" in (
        _config_error(["channel.model=extra-loss", "channel.options.los=3"])
    )


def test_a_beamformer_with_options(registered) -> None:
    cfg = load_config(
        overrides=[*SMALL_OVERRIDES, "beamforming.method=zf-share", "beamforming.options.share=0.1"]
    )
    sim, infos = _step(cfg)
    x = BeamInputs(*_beam_inputs(sim))
    power = (np.abs(sim.beamformer(x)) ** 2).sum(axis=(-2, -1))  # (B, N) W
    np.testing.assert_allclose(power, 0.1 * x.p_max)  # water-filling spends its share
    assert all(np.isfinite(i["rate_mbps"]).all() for i in infos)
    msg = _config_error(["beamforming.method=zf-share", "beamforming.options.share=2"])
    assert msg.endswith("beamforming.options.share: Input should be less than or equal to 1")
    # a built-in beamformer takes no options
    assert _config_error(["beamforming.options.share=0.5"]) == (
        "config error at beamforming.options.share: zf-wf takes no such option (its options: none)"
    )


def _beam_inputs(sim: Simulator) -> tuple:
    """One slot's inputs of a beamformer: every UAV's first UDs in its beam slots."""
    rng = np.random.default_rng(0)
    B, N, cap, Nr = sim.B, sim.N, sim.cap, sim.Nr
    H = rng.standard_normal((B, N, cap, Nr)) + 1j * rng.standard_normal((B, N, cap, Nr))
    valid = np.ones((B, N, cap), bool)
    p_max = np.full((B, N), 1.0)
    return H * 1e-5, valid, p_max, 1e-12, None, None, None


def test_a_motion_action_with_options(registered) -> None:
    cfg = load_config(
        overrides=[*SMALL_OVERRIDES, "action.motion_mode=gentle", "action.motion_options.gain=0.25"]
    )
    sim, _ = _step(cfg, n=1, action=1.0)
    ref, _ = _step(load_config(overrides=SMALL_OVERRIDES), n=1, action=1.0)
    assert isinstance(sim.motion, Gentle) and sim.motion.o.gain == 0.25
    start = Simulator(cfg, make_streams(0, 2))
    start.reset()
    moved, moved_ref = sim.state.q - start.state.q, ref.state.q - start.state.q
    assert 0 < np.abs(moved).max() < np.abs(moved_ref).max()
    # its inverse flies a commanded velocity (what the heuristic asks of it)
    q, v = np.zeros((1, 3)), np.zeros((1, 3))
    u = sim.motion.command(q, v, np.array([[0.1, 0.0, 0.0]]), np.array([False]))
    np.testing.assert_allclose(sim.motion.acceleration(q, v, u)[0, 0] * cfg.scene.dt, 0.1)
    msg = _config_error(["action.motion_mode=gentle", "action.motion_options.gain=0"])
    assert msg.endswith("action.motion_options.gain: Input should be greater than 0")


def test_a_policy_network_with_options(registered) -> None:
    from uavsim.envs import UAVNetworkVecEnv
    from uavsim.runner.learners import build_model, reward_normalizer

    sets = ["training.ppo.policy=narrow-mlp", "training.ppo.policy_options.width=8"]
    cfg = load_config(overrides=[*SMALL_OVERRIDES, *sets, "training.ppo.n_steps=8",
                                 "training.ppo.batch_size=8"])  # fmt: skip
    venv = reward_normalizer(UAVNetworkVecEnv(cfg, n_envs=2, seed=0), cfg)
    model = build_model("ppo", cfg, venv)  # no scheme network: the config's
    assert model.policy.mlp_extractor.policy_net[0].out_features == 8
    model.learn(16)  # it trains
    msg = _config_error(["training.ppo.policy=narrow-mlp", "training.ppo.policy_options.width=0"])
    assert msg.endswith(
        "training.ppo.policy_options.width: Input should be greater than or equal to 1"
    )


@pytest.mark.parametrize("kind", list(COMPONENTS))
def test_each_component_loads_from_an_entry_point(kind, monkeypatch) -> None:
    """The second file: ``[project.entry-points."uavsim.channel_models"] extra-loss =
    "my_pkg.channels:ExtraLoss"`` (and likewise for the other groups). The factory's
    ``Options`` attribute is its config section, validated at load."""
    reg, name, factory = COMPONENTS[kind]
    reg.unregister(name)
    monkeypatch.setattr(reg, "_plugins", [EntryPoint(name, f"{__name__}:{factory.__name__}",
                                                     reg.group)])  # fmt: skip
    try:
        assert name in reg and reg.get(name).options is factory.Options
        bad = f"{reg.options_key}.nope=1"
        assert f"{reg.options_key}.nope: {name} takes no such option" in _config_error(
            [f"{reg.key}={name}", bad]
        )
    finally:
        reg.unregister(name)


# ------------------------------------------------------------------ a figure
def satisfaction_by_run(root: Path, spec):
    """Mean satisfaction of every evaluated run below ``root/runs``, one bar each in its
    scheme's colour (as its manifest records it)."""
    import matplotlib.pyplot as plt

    from uavsim.plotting.style import COLUMN_WIDTH_IN, apply_style, scheme_style
    from uavsim.result_files import find_runs, read_result_json

    runs = [r for r in find_runs(root / "runs") if (r.path / "eval" / "summary.json").is_file()]
    apply_style()
    fig, ax = plt.subplots(figsize=(COLUMN_WIDTH_IN, 2.0))
    for i, run in enumerate(runs):
        sat = read_result_json(run.path / "eval" / "summary.json")["mean_satisfaction"]
        ax.bar(i, sat, color=scheme_style(run.scheme, run.path)[0], label=run.path.name)
    ax.set_title(spec.title)
    ax.set_ylabel("mean user satisfaction")
    return fig


@pytest.fixture
def figure():
    from uavsim.plotting.registry import FigureSpec, register_figure, unregister_figure

    spec = register_figure(FigureSpec("by-run", "Satisfaction by run", satisfaction_by_run))
    yield spec
    unregister_figure(spec.name)


def _evaluated_run(path: Path, scheme: str, sat: float, meta: dict | None = None) -> None:
    (path / "eval").mkdir(parents=True)
    manifest = {"scheme": scheme, "seed": 0, **({"scheme_meta": meta} if meta else {})}
    (path / "manifest.json").write_text(json.dumps(manifest))
    (path / "eval" / "summary.json").write_text(json.dumps({"mean_satisfaction": sat}))


def test_a_figure(figure, tmp_path) -> None:
    from uavsim.plotting.registry import figure_names, get_figure

    results = tmp_path / "results"
    _evaluated_run(results / "runs" / "fixed-s0", "fixed", 0.4)
    _evaluated_run(results / "runs" / "mine-s0", "mine", 0.6, {"colour": "#123456"})
    assert "by-run" in figure_names() and get_figure("by-run") is figure
    res = runner.invoke(app, ["plot", "by-run", "--results", str(results), "--out",
                              str(tmp_path / "fig")])  # fmt: skip
    assert res.exit_code == 0, res.output
    assert (tmp_path / "fig" / "by-run.png").stat().st_size > 0
    ax = figure.draw(results).axes[0]
    colours = [p.get_facecolor() for p in ax.patches]
    from matplotlib.colors import to_hex

    assert [to_hex(c) for c in colours] == ["#7f7f7f", "#123456"]  # fixed's, the record's
    res = runner.invoke(app, ["plot", "by-rum", "--results", str(results)])
    assert res.exit_code == 2 and "did you mean 'by-run'" in res.output


def test_a_figure_loads_from_an_entry_point(monkeypatch) -> None:
    """``[project.entry-points."uavsim.figures"] by-run = "my_pkg.figures:SPEC"``."""
    from uavsim.plotting import registry

    spec = registry.FigureSpec("by-run-ep", "Satisfaction by run", satisfaction_by_run)
    monkeypatch.setattr(registry, "_plugins_loaded", False)
    monkeypatch.setitem(globals(), "SPEC", spec)
    found = [EntryPoint("by-run-ep", f"{__name__}:SPEC", registry.PLUGIN_GROUP)]
    monkeypatch.setattr(registry, "entry_points", lambda group: found)
    try:
        assert "by-run-ep" in registry.figure_names()
    finally:
        registry.unregister_figure("by-run-ep")


# ------------------------------------------------------------------ a scheme
class Climb:
    """Every UAV climbs at its largest acceleration; association as the config says."""

    def __init__(self, cfg):
        self.cfg = cfg

    def reset(self, view) -> None:
        pass

    def act(self, obs, view):
        act = np.zeros((view.B, view.action_layout.size))
        act[:, view.action_layout.motion] = np.tile([0.0, 0.0, 1.0], view.N)
        return act


@pytest.fixture
def scheme():
    from uavsim.schemes import CostRate, Scheme, SchemeMeta, register, unregister

    s = register(
        Scheme(
            "climb",
            "Every UAV climbs; ZF water-filling on a third of the power.",
            # its config section: what makes it this scheme, and its tuned defaults
            patch={"beamforming": {"method": "zf-share"}},
            defaults={
                "beamforming": {"options": {"share": 0.33}},
                "action": {"association": "gain"},
            },
            controller=Climb,
            meta=SchemeMeta(colour="#123456", marker="X"),  # role: beyond the paper
            cost=CostRate(plans=False),
        )
    )
    yield s
    unregister(s.name)


def test_a_scheme(registered, scheme, tmp_path) -> None:
    from uavsim.schemes import get_scheme, scheme_names

    assert "climb" in scheme_names() and get_scheme("climb") is scheme
    cfg = scheme.load_config(overrides=SMALL_OVERRIDES)
    assert cfg.beamforming.options == {"share": 0.33} and cfg.action.association == "gain"
    assert scheme.load_config(overrides=["action.association=raw"]).action.association == (
        "raw"
    )  # a default: the user's setting wins
    run = tmp_path / "run"
    sets = set_args(dict(s.split("=") for s in SMALL_OVERRIDES))
    res = runner.invoke(app, ["evaluate", "climb", "--preset", "smoke", "--episodes", "1",
                              *sets, "--out", str(run)])  # fmt: skip
    assert res.exit_code == 0, res.output
    manifest = json.loads((run / "manifest.json").read_text())
    assert manifest["scheme"] == "climb" and manifest["algo"] is None
    assert manifest["scheme_meta"] == {"colour": "#123456", "marker": "X", "role": "beyond",
                                       "order": None}  # fmt: skip
    summary = json.loads((run / "eval" / "summary.json").read_text())
    assert 0 <= summary["mean_satisfaction"] <= 1
    # a setting that contradicts its patch, and a bad option of its beamformer: one line
    for bad, key in (("beamforming.method=zf-wf", "beamforming.method"),
                     ("beamforming.options.share=7", "beamforming.options.share")):  # fmt: skip
        res = runner.invoke(app, ["evaluate", "climb", "--preset", "smoke", "--set", bad,
                                  "--out", str(tmp_path / "bad")])  # fmt: skip
        assert res.exit_code == 2 and key in res.output, res.output
        assert len(res.output.strip().splitlines()) == 1, res.output


def test_a_config_of_built_in_components_never_scans_the_entry_points(monkeypatch) -> None:
    """Scanning the installed distributions costs ~13 ms, and a sweep's dry run validates
    hundreds of configs: built-in and registered names are found without it; an unknown
    name still looks there."""
    from uavsim import registry
    from uavsim.config.loader import load_config

    def scan(group: str):
        raise AssertionError(f"entry points of {group} scanned")

    monkeypatch.setattr(registry, "entry_points", scan)
    assert load_config().channel.model
    with pytest.raises(AssertionError, match="scanned"):
        "no-such-model" in registry.CHANNEL_MODELS  # noqa: B015
