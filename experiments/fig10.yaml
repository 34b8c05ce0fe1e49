# Doya (2000), Figs. 8-10: cart-pole swing-up. Fig. 8 caption parameters (applied by the
# cart-pole's paper defaults: tau 1, kappa 0.5, c 0.01, tau_n 0.5, sigma0 0.5, V0 0, V1 1,
# eta 5, eta_A 10, eta_M 10), 7x7x15x15 value/policy bases, 2x2x4x2x2 model bases.
# Criterion: 100 successful trials (the paper's success rule for the cart-pole is not stated:
# we use the pendulum's, see docs/DEVIATIONS.md).
version: 1
name: fig10
description: Cart-pole swing-up, actor-critic vs value gradient with exact and learned gain (Fig. 10).
seeds: 10
root_seed: 2010
defaults:
  task: {name: cartpole}
  stop: {successes: 100, max_trials: 2000}
conditions:
  actor-critic:
    policy: {method: actor-critic}
    stop: {max_trials: 6000}  # room to measure "about three times" slower
  vg-exact:
    policy: {method: value-gradient, gain: exact}
  vg-learned:
    policy: {method: value-gradient, gain: learned}
plots: [fig8, fig9, fig10, learning-curves, trials-to-criterion, gif-cartpole]
claims:
  - id: cartpole-vg-3x
    figure: Fig. 10
    text: "The value gradient based greedy policies performed about three times faster than the actor-critic."
    test: {kind: ratio, numerator: actor-critic, denominator: vg-exact, low: 1.5, high: 6.0}
  - id: cartpole-gains-comparable
    figure: Fig. 10
    text: "The performances with the exact and learned input gains were comparable in this case."
    test: {kind: comparable, conditions: [vg-exact, vg-learned], low: 0.5, high: 2.0}
  - id: cartpole-several-hundred
    figure: Sec. 5.2
    text: "This task is accomplished in several hundred trials using the value-gradient based policy with a learned dynamic model."
    test: {kind: range, conditions: [vg-learned], low: 100, high: 1000}
