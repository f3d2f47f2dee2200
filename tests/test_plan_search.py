"""plan-search: CMA-ES over heuristic-sat's orbit centres (schemes/plan_search.py,
runner/plan_search.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from uavsim.errors import UserError
from uavsim.runner.controllers import check_policy_fits, scheme_controller
from uavsim.runner.evaluation import evaluate_controller
from uavsim.runner.plan_search import n_generations, score_candidates
from uavsim.runner.run_folder import trained_steps
from uavsim.runner.training import train
from uavsim.schemes import get_scheme
from uavsim.schemes.heuristic import HeuristicController
from uavsim.schemes.plan_search import PlannedController

SMOKE = [
    "scene.duration=10",
    "users.n_users=8",
    "training.eval_episodes=2",
    "training.plan_search.popsize=4",
    "training.plan_search.episodes=2",
]


def smoke_cfg(*extra: str):
    return get_scheme("plan-search").load_config(overrides=[*SMOKE, *extra])


def test_zero_offsets_are_heuristic_sat_exactly():
    cfg = smoke_cfg()
    base = evaluate_controller(cfg, HeuristicController(cfg), 2).metrics
    planned = evaluate_controller(cfg, PlannedController(cfg, np.zeros((3, 3))), 2).metrics
    assert base.equals(planned)


def test_offsets_move_the_hover_points_by_exactly_that_much():
    from uavsim.sim.simulator import Simulator, make_streams

    cfg = smoke_cfg()
    shift = np.array([[5.0, -3.0, 2.0], [0.0, 7.0, -1.0], [-4.0, 0.0, 0.0]])
    ref, moved = HeuristicController(cfg), PlannedController(cfg, shift)
    for c in (ref, moved):
        sim = Simulator(cfg, make_streams(0, 1))
        obs = sim.reset()
        c.reset(sim)
        c.act(obs, sim)
    cluster_order = next(iter(ref._cache.values()))
    got = {tuple(np.round(h, 6)) for h in moved.hover[0]}
    assert got == {tuple(np.round(h, 6)) for h in cluster_order + shift}


def test_candidates_share_their_fitting_episodes():
    """Common random numbers: equal candidates score equally, and a candidate's score
    does not depend on the others of its generation."""
    cfg = smoke_cfg()
    c = PlannedController(cfg)
    far = np.array([[40.0, 40.0, -20.0]] * 3)
    a = score_candidates(cfg, c, np.stack([np.zeros((3, 3)), np.zeros((3, 3))]))
    b = score_candidates(cfg, c, np.stack([np.zeros((3, 3)), far]))
    assert a.score[0] == a.score[1] == b.score[0]
    assert b.score[1] != b.score[0]
    assert np.all((a.satisfaction >= 0) & (a.satisfaction <= 1))


def test_training_is_deterministic_and_resumes_to_the_same_plan(tmp_path):
    cfg2 = smoke_cfg("training.total_steps=160")  # 2 generations of 4 × 2 × 10 slots
    assert n_generations(cfg2) == 2
    scheme = get_scheme("plan-search")
    for name in ("a", "b"):
        train(scheme, cfg2, tmp_path / name)
    plan = (tmp_path / "a" / "plan.json").read_text()
    assert plan == (tmp_path / "b" / "plan.json").read_text()
    assert trained_steps(tmp_path / "a") == 160
    # one generation, then continued to two with a larger budget: the same plan
    train(scheme, smoke_cfg("training.total_steps=80"), tmp_path / "c")
    assert json.loads((tmp_path / "c" / "plan.json").read_text())["generations"] == 1
    train(scheme, cfg2, tmp_path / "c", resume=True)
    assert (tmp_path / "c" / "plan.json").read_text() == plan
    resumes = json.loads((tmp_path / "c" / "manifest.json").read_text())["resumes"]
    assert [r["from_step"] for r in resumes] == [80]
    assert "resumes" not in json.loads((tmp_path / "a" / "manifest.json").read_text())
    with pytest.raises(UserError, match="already holds a trained model"):
        train(scheme, cfg2, tmp_path / "a")
    # the checks every learner shares: a finished run resumes to itself; another config
    # is refused, naming the key
    before = {f: (tmp_path / "a" / f).read_bytes() for f in ("plan.json", "search.csv")}
    train(scheme, cfg2, tmp_path / "a", resume=True)
    assert before == {f: (tmp_path / "a" / f).read_bytes() for f in before}
    other = smoke_cfg("training.total_steps=160", "channel.p_max_dbm=35")
    with pytest.raises(UserError, match=r"another config \(differs at channel.p_max_dbm"):
        train(scheme, other, tmp_path / "a", resume=True)
    # evaluation loads the plan; another N is refused with a message
    controller = scheme_controller(scheme, cfg2, tmp_path / "a")
    assert isinstance(controller, PlannedController) and controller.offsets.shape == (3, 3)
    with pytest.raises(UserError, match="same N"):
        check_policy_fits(controller, smoke_cfg("scene.n_uavs=2"))


def test_cli_trains_and_evaluates_plan_search(tmp_path):
    from typer.testing import CliRunner

    from uavsim.cli.main import app

    out = tmp_path / "run"
    res = CliRunner().invoke(app, ["train", "--scheme", "plan-search", "--preset", "smoke",
                                   "--out", str(out)])  # fmt: skip
    assert res.exit_code == 0, res.output
    assert (out / "plan.json").is_file() and (out / "search.csv").is_file()
    assert (out / "eval" / "summary.json").is_file()
    res = CliRunner().invoke(app, ["plot", "diagnostics", str(out)])  # CMA-ES's search.csv
    assert res.exit_code == 0, res.output
    assert (out / "diagnostics.png").is_file()
