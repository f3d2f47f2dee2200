"""Config loading and validation (ConfigError names the key path; YAML == defaults)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from uavsim.config import DEFAULT_CONFIG, Config, ConfigError, build_config, load_config

REPO = Path(__file__).resolve().parents[1]


def config_error(*overrides: str) -> str:
    with pytest.raises(ConfigError) as exc:
        load_config(overrides=list(overrides))
    msg = str(exc.value)
    assert "\n" not in msg, "ConfigError messages must be one line"
    return msg


@pytest.mark.parametrize(
    ("override", "key"),
    [
        ("scene.foo=1", "scene.foo"),  # unknown key
        ("foo=1", "foo"),  # unknown top-level section
        ("channel.antenna_x=4", "channel.antenna_x"),  # misspelling
        ("scene.n_uavs=abc", "scene.n_uavs"),  # wrong type
        ("scene.n_uavs=2.5", "scene.n_uavs"),  # non-integer
        ("users.classes=3", "users.classes"),  # wrong type
        ("channel.p_max_dbm=.nan", "channel.p_max_dbm"),  # NaN
        ("channel.p_max_dbm=.inf", "channel.p_max_dbm"),  # inf
        ("energy.p_blade=-59.03", "energy.p_blade"),  # negative power
        ("energy.p_induced=-1", "energy.p_induced"),  # negative power
        ("energy.battery_j=-5", "energy.battery_j"),  # negative energy
        ("channel.bandwidth_hz=0", "channel.bandwidth_hz"),
        ("obstacles.cylinder_radius=[50,20]", "obstacles.cylinder_radius"),
        ("channel.spectrum=both", "channel.spectrum"),
    ],
)
def test_field_errors_name_key_path(override, key):
    msg = config_error(override)
    assert key in msg


def test_a_free_beam_anchor_without_free_beams_is_refused_with_what_to_do():
    msg = config_error("beamforming.free_anchor=steering")
    assert "beamforming" in msg and "free_anchor" in msg and "set method: free" in msg
    cfg = load_config(overrides=["beamforming.method=free", "beamforming.free_anchor=steering"])
    assert cfg.beamforming.free_anchor == "steering"


@pytest.mark.parametrize("override", ['scene.x_max="500"', 'scene.n_uavs="3"'])
def test_strings_are_not_coerced_to_numbers(override):
    """models._Strict documents 'type coercion from strings [is] rejected': a quoted
    number is a string, i.e. the wrong type for a numeric key."""
    key = override.split("=")[0]
    assert key in config_error(override)


@pytest.mark.parametrize("h_obs", ["200", "100", "150", "90"])
def test_h_obs_outside_altitude_band(h_obs):
    assert "obstacles.h_obs" in config_error(f"obstacles.h_obs={h_obs}")


def test_h_obs_inside_band_is_fine():
    assert load_config(overrides=["obstacles.h_obs=149.5"]).obstacles.h_obs == 149.5


def test_capacity_above_antennas_with_zf():
    assert "beamforming.capacity" in config_error("beamforming.capacity=17")
    assert "beamforming.capacity" in config_error(
        "channel.antennas_x=2", "channel.antennas_y=2", "beamforming.capacity=5"
    )
    # Allowed without ZF, and at the limit.
    assert load_config(overrides=["beamforming.capacity=16"]).capacity == 16
    cfg = load_config(overrides=["beamforming.capacity=20", "beamforming.method=equal"])
    assert cfg.capacity == 20


def test_indoor_users_need_obstacles():
    msg = config_error("obstacles.n_cylinders=0", "obstacles.n_rectangles=0")
    assert "users.indoor_fraction" in msg
    cfg = load_config(
        overrides=["obstacles.n_cylinders=0", "obstacles.n_rectangles=0", "users.indoor_fraction=0"]
    )
    assert cfg.obstacles.n_obstacles == 0


CANNOT_FIT = [
    ["obstacles.cylinder_radius=[300,300]"],  # one cylinder wider than the area
    ["obstacles.rect_half_side=[20,260]"],  # one rectangle wider than the area
    ["obstacles.n_rectangles=50"],  # 50 squares of ≥ 40 m … 120 m cover > 60 % of the area
    ["scene.x_max=100", "scene.y_max=100"],  # default obstacles in a 100 m area
]


@pytest.mark.parametrize("overrides", CANNOT_FIT)
def test_obstacles_that_cannot_fit_raise_config_error(overrides):
    config_error(*overrides)


@pytest.mark.parametrize("overrides", CANNOT_FIT)
def test_obstacles_that_cannot_fit_message_names_key_path(overrides):
    """The loader promises 'every failure is a ConfigError whose message is one line
    naming the key path'; for obstacles that cannot fit that path is under obstacles.*
    (or scene.* for the area)."""
    msg = config_error(*overrides)
    assert re.search(r"\b(obstacles|scene)\.[a-z_]+", msg), msg


def test_provably_unplaceable_obstacles_raise_config_error():
    """Two 252 m squares in a 500 m area: centres lie in [126, 374]², at most 248 m apart
    per axis, but non-overlap needs ≥ 252 m on some axis, so no layout exists. The footprint
    share (51 %) passes the 60 % rule; sample_layout then spends ~16 s on 1 M random tries
    before raising LayoutError."""
    config_error(
        "obstacles.n_cylinders=0", "obstacles.n_rectangles=2", "obstacles.rect_half_side=[126,126]"
    )


def test_too_many_uavs_for_d_min():
    config_error("scene.n_uavs=64", "kinematics.d_min=20")


def test_one_uav_fits_any_area():
    load_config(
        overrides=[
            "scene.n_uavs=1",
            "kinematics.d_min=30",
            "scene.x_max=50",
            "scene.y_max=50",
            "obstacles.n_cylinders=0",
            "obstacles.n_rectangles=0",
            "users.indoor_fraction=0",
        ]
    )


def test_too_many_uavs_message_names_key_path():
    msg = config_error("scene.n_uavs=64", "kinematics.d_min=20")
    assert re.search(r"\b(scene\.n_uavs|kinematics\.d_min)\b", msg), msg


def test_derived_values():
    cfg = load_config(
        overrides=[
            "channel.antennas_x=3",
            "channel.antennas_y=5",
            "scene.duration=30",
            "scene.dt=0.5",
            "channel.noise_dbm=-70",
            "channel.p_max_dbm=20",
        ]
    )
    assert cfg.channel.n_antennas == 15
    assert cfg.capacity == 15  # K_n defaults to N_r
    assert cfg.scene.n_slots == 60
    assert cfg.channel.noise_w == pytest.approx(1e-10, rel=1e-12, abs=0)  # −70 dBm
    assert cfg.channel.p_max_w == pytest.approx(0.1, rel=1e-12)  # 20 dBm
    d = Config()
    assert d.channel.n_antennas == 16 and d.scene.n_slots == 200
    assert d.channel.noise_w == pytest.approx(3.1622776601683794e-10, rel=1e-12, abs=0)  # −65 dBm
    assert d.channel.p_max_w == pytest.approx(1.0, rel=1e-12)
    assert d.channel.rho_lin == pytest.approx(1e-3, rel=1e-12)
    assert d.users.n_indoor == 6  # round(0.2·30)


def _keys(d, prefix=""):
    out = set()
    for k, v in d.items():
        path = f"{prefix}{k}"
        out.add(path)
        if isinstance(v, dict):
            out |= _keys(v, path + ".")
    return out


def test_default_yaml_equals_model_defaults():
    path = REPO / "experiments" / "default.yaml"
    assert path.resolve() == DEFAULT_CONFIG
    raw = yaml.safe_load(path.read_text())
    # The YAML validates, on its own, to exactly the model defaults ...
    assert build_config(raw) == Config()
    assert load_config() == Config()
    assert load_config().model_dump() == Config().model_dump()
    # ... and mirrors every key (no default left implicit, none invented).
    assert _keys(raw) == _keys(Config().model_dump(mode="json"))


def test_no_derived_values_in_yaml():
    raw = yaml.safe_load((REPO / "experiments" / "default.yaml").read_text())
    keys = _keys(raw)
    for derived in ("channel.n_antennas", "scene.n_slots", "channel.noise_w", "channel.p_max_w"):
        assert derived not in keys


def test_files_then_overrides_precedence(tmp_path):
    f1 = tmp_path / "a.yaml"
    f1.write_text("channel:\n  p_max_dbm: 35\nscene:\n  n_uavs: 4\n")
    f2 = tmp_path / "b.yaml"
    f2.write_text("channel:\n  p_max_dbm: 25\n")
    cfg = load_config([f1, f2], ["scene.n_uavs=5"])
    assert cfg.channel.p_max_dbm == 25  # later file wins
    assert cfg.scene.n_uavs == 5  # override wins over files
    assert cfg.channel.noise_dbm == -65.0  # untouched keys keep the defaults


def test_file_errors(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        load_config([tmp_path / "missing.yaml"])
    bad = tmp_path / "bad.yaml"
    bad.write_text("scene: [unclosed\n")
    with pytest.raises(ConfigError, match="malformed YAML"):
        load_config([bad])
    lst = tmp_path / "list.yaml"
    lst.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_config([lst])


@pytest.mark.parametrize("item", ["noequals", "=5", "scene..x=1"])
def test_malformed_override(item):
    with pytest.raises(ConfigError, match=r"KEY\.PATH=VALUE"):
        load_config(overrides=[item])


def test_first_difference_names_the_key():
    from uavsim.config.loader import first_difference

    a = load_config()
    assert first_difference(a, load_config()) is None
    b = load_config(overrides=["training.ppo.n_epochs=3"])
    assert first_difference(a, b) == "training.ppo.n_epochs (run: 10, now: 3)"
    assert first_difference(a, b, ("a", "b")) == "training.ppo.n_epochs (a: 10, b: 3)"


def test_the_users_settings_win_over_a_schemes_defaults_but_not_its_patch(tmp_path) -> None:
    """residual-sat's tuned lr (a default) yields to --set and to a user file; its beamformer
    (what the scheme is) cannot be contradicted, but may be restated."""
    from uavsim.schemes import get_scheme

    residual = get_scheme("residual-sat")
    assert residual.load_config().training.ppo.learning_rate == pytest.approx(3e-5)
    assert DEFAULT_CONFIG.is_file() and load_config().training.ppo.learning_rate == 5e-4
    cfg = residual.load_config(overrides=["training.ppo.learning_rate=1e-4"])
    assert cfg.training.ppo.learning_rate == pytest.approx(1e-4)
    assert cfg.training.ppo.log_std_init == -1.5  # the other default stays
    user = tmp_path / "mine.yaml"
    user.write_text("training: {ppo: {learning_rate: 2.0e-4}}\n")
    assert residual.load_config([user]).training.ppo.learning_rate == pytest.approx(2e-4)
    assert residual.load_config(overrides=["beamforming.method=zf-sat"]).beamforming.method == (
        "zf-sat"
    )
    with pytest.raises(ConfigError, match=r"^beamforming\.method: scheme residual-sat fixes"):
        residual.load_config(overrides=["beamforming.method=zf"])
    # a run called proposed (or ddpg) is the paper's ZF water-filling, not another beamformer
    for name in ("proposed", "ddpg"):
        with pytest.raises(ConfigError, match=rf"^beamforming\.method: scheme {name} fixes"):
            get_scheme(name).load_config(overrides=["beamforming.method=zf-sat"])
    # a sweep point is a user setting too: the residual-tuning study varies the lr
    from uavsim.runner.sweep import load_sweep, sweep_specs

    name, sweep = load_sweep(str(DEFAULT_CONFIG.parent / "studies" / "residual-tuning.yaml"))
    lrs = {
        s.config["training"]["ppo"]["learning_rate"]
        for s in sweep_specs(name, sweep, "quick", tmp_path)
    }
    assert lrs == {3e-5, 1e-4, 5e-4}
