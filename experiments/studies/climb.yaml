# Climb power as an option. The default scenario with energy.climb none
# (the paper's horizontal model fed the 3-D speed) against linear (+ W·max(v_z, 0),
# W = 20 N): the heuristic, its zf-sat variant and the learned residual-sat, 1 seed, and
# the best learned scheme, plan-search, 3 seeds searched as in the paper sweeps (8 × 8).
# Run: uavsim sweep experiments/studies/climb.yaml --preset quick  → results/quick/sweeps/climb.csv
label: "energy.climb (0 = none, 1 = linear)"
points:
  - {x: 0, set: {energy.climb: none}}
  - {x: 1, set: {energy.climb: linear}}
schemes: [heuristic, heuristic-sat, residual-sat, plan-search]
seeds: [0]
presets:
  smoke: {schemes: [heuristic]}
  quick:
    set: {training.total_steps: 150000}
    scheme_seeds: {plan-search: [0, 1, 2]}
    scheme_set: {plan-search: {training.plan_search.popsize: 8, training.plan_search.episodes: 8}}
answer: |
  Climb power changes little, and the ranking not at all; `none` stays the default. Per
  scheme, `none` → `linear` (mean over seeds and episodes):

  | scheme | satisfaction | UAV failures per episode | energy used (J) |
  |---|---|---|---|
  | `heuristic` | {{ avg @csv x=0 scheme=heuristic col=mean_satisfaction }} → {{ avg @csv x=1 scheme=heuristic col=mean_satisfaction }} | {{ avg @csv x=0 scheme=heuristic col=uav_failures fmt=.2f }} → {{ avg @csv x=1 scheme=heuristic col=uav_failures fmt=.2f }} | {{ avg @csv x=0 scheme=heuristic col=energy_used_j fmt=,.0f }} → {{ avg @csv x=1 scheme=heuristic col=energy_used_j fmt=,.0f }} |
  | `heuristic-sat` | {{ avg @csv x=0 scheme=heuristic-sat col=mean_satisfaction }} → {{ avg @csv x=1 scheme=heuristic-sat col=mean_satisfaction }} | {{ avg @csv x=0 scheme=heuristic-sat col=uav_failures fmt=.2f }} → {{ avg @csv x=1 scheme=heuristic-sat col=uav_failures fmt=.2f }} | {{ avg @csv x=0 scheme=heuristic-sat col=energy_used_j fmt=,.0f }} → {{ avg @csv x=1 scheme=heuristic-sat col=energy_used_j fmt=,.0f }} |
  | `residual-sat` (150 K steps) | {{ avg @csv x=0 scheme=residual-sat col=mean_satisfaction }} → {{ avg @csv x=1 scheme=residual-sat col=mean_satisfaction }} | {{ avg @csv x=0 scheme=residual-sat col=uav_failures fmt=.2f }} → {{ avg @csv x=1 scheme=residual-sat col=uav_failures fmt=.2f }} | {{ avg @csv x=0 scheme=residual-sat col=energy_used_j fmt=,.0f }} → {{ avg @csv x=1 scheme=residual-sat col=energy_used_j fmt=,.0f }} |
  | `plan-search` (150 K steps, 8 × 8, {{ count @csv x=0 scheme=plan-search }} seeds) | {{ avg @csv x=0 scheme=plan-search col=mean_satisfaction }} → {{ avg @csv x=1 scheme=plan-search col=mean_satisfaction }} | {{ avg @csv x=0 scheme=plan-search col=uav_failures fmt=.2f }} → {{ avg @csv x=1 scheme=plan-search col=uav_failures fmt=.2f }} | {{ avg @csv x=0 scheme=plan-search col=energy_used_j fmt=,.0f }} → {{ avg @csv x=1 scheme=plan-search col=energy_used_j fmt=,.0f }} |

  The climbs are short (to the orbit altitude, then level flight), so climb power costs
  little of the fleet's 60 kJ (3 × 20 kJ; the last column). It matters only because the
  heuristic plans its speed to leave little energy at T without it: in some episodes a UAV
  now runs dry in the last slots. A search that sees the climb power does not learn it
  away: `plan-search` moves only the orbit centres, not the heuristic's speed plan, so
  its UAVs run dry at the end as often; against `heuristic-sat` it is
  {{ ci @paired x=1 scheme=plan-search reference=heuristic-sat }} with `linear` and
  {{ ci @paired x=0 scheme=plan-search reference=heuristic-sat }} with `none`.
