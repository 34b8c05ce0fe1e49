# Smoke test: the four pendulum learners for a few short trials (CI, seconds to run).
# Not a reproduction: the numbers mean nothing, only that every method runs end to end.
version: 1
name: smoke-pendulum
description: Pendulum swing-up, four learners, a few short trials each (smoke test).
seeds: 2
root_seed: 20000
defaults:
  task: {name: pendulum}
  trial: {duration: 2.0}
  stop: {max_trials: 3}
conditions:
  actor-critic:
    policy: {method: actor-critic}
  vg-exact:
    policy: {method: value-gradient, gain: exact}
  vg-learned:
    policy: {method: value-gradient, gain: learned}
  discrete-ac:
    policy: {method: discrete-ac}
plots: [learning-curves, trials-to-criterion]
