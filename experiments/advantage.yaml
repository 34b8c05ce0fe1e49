# Beyond the paper: advantage updating (Sec. 4.3, Eq. 26-27), which the paper formulates but
# does not simulate, beside the actor-critic and the value-gradient policy on the pendulum.
version: 1
name: advantage
description: Advantage updating vs actor-critic vs value gradient (exact gain), pendulum.
seeds: 10
root_seed: 2043
defaults:
  task: {name: pendulum}
  stop: {successes: 10, max_trials: 1000}
conditions:
  advantage:
    policy: {method: advantage}
  actor-critic:
    policy: {method: actor-critic}
  vg-exact:
    policy: {method: value-gradient, gain: exact}
plots: [trials-to-criterion, learning-curves]
