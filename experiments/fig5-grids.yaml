# Doya (2000), Sec. 5.1: "the discrete algorithm did not achieve the task using 15x15,
# 20x20, or 25x25 grids. The result shown here was obtained by 30x30 grid discretization."
version: 1
name: fig5-grids
description: Discrete actor-critic on the pendulum with 15x15 to 30x30 boxes (Sec. 5.1).
seeds: 10
root_seed: 2001
defaults:
  task: {name: pendulum}
  policy: {method: discrete-ac}
  stop: {successes: 10, max_trials: 2000}
sweep:
  discrete.boxes: [[15, 15], [20, 20], [25, 25], [30, 30]]
plots: [trials-to-criterion, learning-curves]
claims:
  - id: discrete-needs-30x30
    figure: Sec. 5.1
    text: "The discrete algorithm did not achieve the task using 15x15, 20x20, or 25x25 grids."
    test: {kind: never, conditions: ["boxes=15x15", "boxes=20x20", "boxes=25x25"], reference: "boxes=30x30"}
