# Beyond the paper: orthogonal bands (each UAV its own B0, the paper's per-UAV
# beamforming assumption) vs shared spectrum (co-channel UAVs interfere), default point.
figure: spectrum
label: spectrum (0 = orthogonal, 1 = shared)
points:
  - {x: 0, set: {channel.spectrum: orthogonal}}
  - {x: 1, set: {channel.spectrum: shared}}
schemes: [proposed, proposed-sat, fixed, heuristic, random]
seeds: [0, 1, 2]
presets:
  smoke: {seeds: [0], schemes: [proposed, fixed, random]}
  # quick: every point, 3 training seeds of every scheme. PLACEHOLDER budget: 150000 steps per
  # learning run until the learning study fixes the plateau (issue 11, item 3).
  quick: {seeds: [0, 1, 2], set: {training.total_steps: 150000}}
