# Doya (2000), Fig. 7A: action cost c of the sigmoid policy (Eq. 24); c = 0 is bang-bang (Eq. 25).
version: 1
name: fig7a
description: Action cost c in {0, 0.01, 0.1, 1.0}, value-gradient policy, pendulum (Fig. 7A).
seeds: 10
root_seed: 2007
defaults:
  task: {name: pendulum}
  policy: {method: value-gradient, gain: exact}
  stop: {successes: 10, max_trials: 500}
sweep:
  policy.c: [0.0, 0.01, 0.1, 1.0]
plots: [fig7a, trials-to-criterion]
claims:
  - id: c1-slower
    figure: Fig. 7A
    text: "The learning was slower with a large cost for the torque (c = 1) because of the weak output in the early stage."
    test: {kind: worse, conditions: ["c=1.0"], reference: ["c=0.1"]}
  - id: bang-bang-less-consistent
    figure: Fig. 7A
    text: "The results with bang-bang control (c = 0) tended to be less consistent than with sigmoid control with the small costs (c = 0.01, 0.1)."
    test: {kind: spread, conditions: ["c=0.0"], reference: ["c=0.01", "c=0.1"]}
