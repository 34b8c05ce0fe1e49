# Smoke test: cart-pole swing-up with the value-gradient policy on reduced grids.
version: 1
name: smoke-cartpole
description: Cart-pole swing-up, value gradient with exact and learned gain, reduced grids.
seeds: 2
root_seed: 20001
defaults:
  task: {name: cartpole}
  networks:
    value: {n: [3, 3, 7, 7]}
    actor: {n: [3, 3, 7, 7]}
    model: {n: [2, 2, 3, 2, 2]}
  trial: {duration: 3.0, success_time: 1.0}
  stop: {successes: 2, max_trials: 3}
conditions:
  vg-exact:
    policy: {method: value-gradient, gain: exact}
  vg-learned:
    policy: {method: value-gradient, gain: learned}
plots: [learning-curves, trials-to-criterion]
