# Doya (2000), Figs. 3-5: method comparison on the pendulum swing-up.
# Paper parameters (Fig. 2 caption; discrete actor-critic: Fig. 4A caption), 10 seeds
# (the paper used 5). Criterion: 10 successful trials (t_up > 10 s).
version: 1
name: fig5
description: >
  Pendulum swing-up: discrete actor-critic (30x30 boxes), continuous actor-critic, and the
  value-gradient policy with the exact and a learned input gain (Figs. 3, 4, 5).
seeds: 10
root_seed: 2000
defaults:
  task: {name: pendulum}
  stop: {successes: 10, max_trials: 1000}
conditions:
  discrete-ac:
    policy: {method: discrete-ac}
    discrete: {boxes: [30, 30]}
    stop: {max_trials: 3000}
  actor-critic:
    policy: {method: actor-critic}
  vg-exact:
    policy: {method: value-gradient, gain: exact}
  vg-learned:
    policy: {method: value-gradient, gain: learned}
plots: [fig3, fig4, fig5, learning-curves, trials-to-criterion, gif-pendulum]
claims:
  - id: discrete-5x-slower
    figure: Fig. 5
    text: "The discrete actor-critic algorithm took about five times more trials than the continuous actor-critic."
    test: {kind: ratio, numerator: discrete-ac, denominator: actor-critic, low: 2.5, high: 10.0}
  - id: vg-fastest
    figure: Fig. 5
    text: "Among the continuous algorithms, the learning was fastest with the value-gradient based policy using an exact input gain. Concurrent learning of the input gain model resulted in slower learning. The actor-critic was the slowest."
    test: {kind: order, conditions: [vg-exact, vg-learned, actor-critic]}
