# Doya (2000), Fig. 6: value-function update rules with the value-gradient policy (exact gain).
# (A) residual gradient, Eq. 14, and (B) single-step TD(0), Eq. 15, over the Euler step
# Delta-t; (C) exponential eligibility, Eq. 17, over kappa; plus the symmetric rule, Eq. 12.
# The paper "roughly optimized" eta for each setting: the eta of each condition below is the
# best of the companion sweep `fig6-eta` (hjbrl run fig6-eta; results/fig6-eta/summary.csv):
# the lowest median trials to criterion over eta in {0.3, 1, 3, 10, 30, 100} (symmetric:
# {0.1, 0.3, 1}), ties to the lower mean, on 3 seeds. The paper's eta = 1 is rarely the best.
version: 1
name: fig6
description: Value update rules (Eq. 12, 14, 15, 17) over Delta-t and kappa, pendulum (Fig. 6).
seeds: 10
root_seed: 2006
defaults:
  task: {name: pendulum}
  policy: {method: value-gradient, gain: exact}
  stop: {successes: 10, max_trials: 500}
conditions:
  residual-gradient_euler_dt=0.02:  # fig6-eta median 18
    value: {rule: residual-gradient, euler_dt: 0.02, eta: 30.0}
  residual-gradient_euler_dt=0.1:  # fig6-eta median 16
    value: {rule: residual-gradient, euler_dt: 0.1, eta: 30.0}
  residual-gradient_euler_dt=0.5:  # fig6-eta median 12
    value: {rule: residual-gradient, euler_dt: 0.5, eta: 30.0}
  residual-gradient_euler_dt=1.0:  # fig6-eta median 51
    value: {rule: residual-gradient, euler_dt: 1.0, eta: 30.0}
  td0_euler_dt=0.02:  # fig6-eta median 14
    value: {rule: td0, euler_dt: 0.02, eta: 10.0}
  td0_euler_dt=0.1:  # fig6-eta median 15
    value: {rule: td0, euler_dt: 0.1, eta: 3.0}
  td0_euler_dt=0.5:  # fig6-eta median 13
    value: {rule: td0, euler_dt: 0.5, eta: 1.0}
  td0_euler_dt=1.0:  # fig6-eta median 24
    value: {rule: td0, euler_dt: 1.0, eta: 30.0}
  eligibility_kappa=0.02:  # fig6-eta median 21
    value: {rule: eligibility, kappa: 0.02, eta: 100.0}
  eligibility_kappa=0.1:  # fig6-eta median 14
    value: {rule: eligibility, kappa: 0.1, eta: 30.0}
  eligibility_kappa=0.5:  # fig6-eta median 14
    value: {rule: eligibility, kappa: 0.5, eta: 30.0}
  eligibility_kappa=1.0:  # fig6-eta median 15
    value: {rule: eligibility, kappa: 1.0, eta: 30.0}
  symmetric:  # fig6-eta median 26
    value: {rule: symmetric, eta: 0.3}
plots: [fig6, trials-to-criterion]
claims:
  - id: eligibility-robust
    figure: Fig. 6
    text: "The method with the exponential eligibility trace performed well in the widest range of the time constant and the learning rate."
    test: {kind: robust, source: fig6-eta, prefix: [eligibility, residual-gradient, td0]}
  - id: euler-unstable-at-1s
    figure: Fig. 6
    text: "The performance was very unstable with Delta-t = 1.0 in the discretization-based methods."
    test: {kind: worse, conditions: ["residual-gradient_euler_dt=1.0", "td0_euler_dt=1.0"], reference: ["residual-gradient_euler_dt=0.1", "td0_euler_dt=0.1"]}
  - id: symmetric-unstable
    figure: Fig. 6
    text: "We also tested the purely symmetric update method (12), but its performance was very unstable."
    test: {kind: worse, conditions: [symmetric], reference: ["eligibility_kappa=0.1"]}
