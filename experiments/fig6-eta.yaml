# Companion of fig6: the learning-rate sweep from which fig6 takes its eta per setting
# ("The learning rate eta was roughly optimized for each method and each setting", Fig. 6).
# Fewer seeds and a lower trial cap: this is a tuning sweep, reported separately.
version: 1
name: fig6-eta
description: Learning-rate sweep for every Fig. 6 setting (tuning for fig6).
seeds: 3
root_seed: 2060
defaults:
  task: {name: pendulum}
  policy: {method: value-gradient, gain: exact}
  stop: {successes: 10, max_trials: 300}
conditions:
  residual-gradient:
    value: {rule: residual-gradient}
    sweep: {value.euler_dt: [0.02, 0.1, 0.5, 1.0], value.eta: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0]}
  td0:
    value: {rule: td0}
    sweep: {value.euler_dt: [0.02, 0.1, 0.5, 1.0], value.eta: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0]}
  eligibility:
    value: {rule: eligibility}
    sweep: {value.kappa: [0.02, 0.1, 0.5, 1.0], value.eta: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0]}
  symmetric:
    value: {rule: symmetric}
    sweep: {value.eta: [0.1, 0.3, 1.0]}
plots: [trials-to-criterion]
