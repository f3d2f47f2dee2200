"""``imitation-sat`` (beyond the paper): a neural policy warm-started by imitation of
``heuristic-sat``, then fine-tuned by PPO; no planner at run time.

The env is ``heuristic-sat``'s (gain-anchored association, zf-sat beams), so the action
is the UAVs' accelerations only, and the policy is the paper's [256, 128] MLP. Before PPO,
the policy clones the heuristic's accelerations (behaviour cloning, then DAgger rounds
on the states it visits itself) and PPO starts with its actor frozen until the critic
has learnt the cloned policy's returns (``training.imitation``,
:mod:`uavsim.runner.imitation`). Evaluation runs the network alone.
"""

from __future__ import annotations

from uavsim.config.models import Config
from uavsim.schemes.base import Scheme, SchemeMeta, register
from uavsim.schemes.heuristic import HeuristicController


def heuristic_expert(cfg: Config) -> HeuristicController:
    """heuristic-sat's controller as the expert to clone; with
    ``training.imitation.expert_rematch`` it matches its hover points to the UAVs every
    slot (``heuristic.rematch``): a DAgger label on a state the clone reached must not
    depend on where the UAVs started, which a memoryless policy cannot know."""
    p = cfg.heuristic.model_copy(update={"rematch": cfg.training.imitation.expert_rematch})
    return HeuristicController(cfg, p)


register(
    Scheme(
        "imitation-sat",
        "A neural policy cloned from heuristic-sat (behaviour cloning + DAgger), then "
        "fine-tuned by PPO with its critic trained first; no planner at run time.",
        patch={"action": {"association": "gain"}, "beamforming": {"method": "zf-sat"}},
        # fine-tuning in small steps from the clone (a pilot's choice, to be read from
        # validation episodes: docs/model.md)
        defaults={"training": {"ppo": {"learning_rate": 1e-4}}},
        algo="ppo",
        expert=heuristic_expert,
        meta=SchemeMeta("#5254a3", "P", "beyond", 13),
    )
)
