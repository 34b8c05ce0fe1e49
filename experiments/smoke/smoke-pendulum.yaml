# Smoke test: the four pendulum learners for a few short trials (CI, seconds to run).
# Not a reproduction: the numbers mean nothing, only that every method runs end to end.
version: 1
name: smoke-pendulum
description: Pendulum swing-up, four learners, a few short trials each (smoke test).
seeds: 2
root_seed: 20000
defaults:
  task: {name: pendulum}
  # Short trials and a low bar, so some runs reach the criterion and some are censored.
  trial: {duration: 5.0, success_time: 1.0}
  stop: {successes: 2, max_trials: 6}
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
