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
    assert scheme.learns
    env = UAVNetworkEnv(cfg)
    env.reset(seed=0)
    env.step(env.action_space.sample())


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
