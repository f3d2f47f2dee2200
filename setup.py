"""The wheel carries ``experiments/`` (default.yaml, presets, sweeps, studies,
reproduce.yaml) as ``uavsim/experiments``, so an installed uavsim has its presets and
sweeps outside a checkout; everything else is in pyproject.toml."""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithExperiments(build_py):
    def run(self) -> None:
        super().run()
        if self.editable_mode:  # an editable install reads the checkout's experiments/
            return
        src = Path(__file__).resolve().parent / "experiments"
        for path in sorted(src.rglob("*.yaml")):
            target = Path(self.build_lib, "uavsim", "experiments", path.relative_to(src))
            self.mkpath(str(target.parent))
            self.copy_file(str(path), str(target))


setup(cmdclass={"build_py": BuildPyWithExperiments})
