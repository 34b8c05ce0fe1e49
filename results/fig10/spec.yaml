version: 1
name: fig10
description: Cart-pole swing-up, actor-critic vs value gradient with exact and learned gain (Fig. 10).
seeds: 10
root_seed: 2010
conditions:
  actor-critic:
    task:
      name: cartpole
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.5
      eta: 5.0
      euler_dt: null
    policy:
      method: actor-critic
      gain: exact
      c: 0.01
      tau_n: 0.5
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 10.0
      eta_model: 10.0
    discrete:
      boxes: [30, 30]
      gamma: 0.98
      lam: 0.8
      eta: 1.0
      eta_actor: 0.1
      noise: 0.5
    advantage:
      eta: 1.0
      eta_norm: 1.0
      n_actions: 21
      u_centres: 5
    networks:
      value: null
      actor: null
      model: null
      tol: 1.0e-06
    trial:
      duration: 20.0
      dt: 0.02
      x0: null
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 100
      max_trials: 6000
  vg-exact:
    task:
      name: cartpole
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.5
      eta: 5.0
      euler_dt: null
    policy:
      method: value-gradient
      gain: exact
      c: 0.01
      tau_n: 0.5
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 10.0
      eta_model: 10.0
    discrete:
      boxes: [30, 30]
      gamma: 0.98
      lam: 0.8
      eta: 1.0
      eta_actor: 0.1
      noise: 0.5
    advantage:
      eta: 1.0
      eta_norm: 1.0
      n_actions: 21
      u_centres: 5
    networks:
      value: null
      actor: null
      model: null
      tol: 1.0e-06
    trial:
      duration: 20.0
      dt: 0.02
      x0: null
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 100
      max_trials: 2000
  vg-learned:
    task:
      name: cartpole
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.5
      eta: 5.0
      euler_dt: null
    policy:
      method: value-gradient
      gain: learned
      c: 0.01
      tau_n: 0.5
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 10.0
      eta_model: 10.0
    discrete:
      boxes: [30, 30]
      gamma: 0.98
      lam: 0.8
      eta: 1.0
      eta_actor: 0.1
      noise: 0.5
    advantage:
      eta: 1.0
      eta_norm: 1.0
      n_actions: 21
      u_centres: 5
    networks:
      value: null
      actor: null
      model: null
      tol: 1.0e-06
    trial:
      duration: 20.0
      dt: 0.02
      x0: null
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 100
      max_trials: 2000
plots: [fig8, fig9, fig10, learning-curves, trials-to-criterion, gif-cartpole]
claims:
- id: cartpole-vg-3x
  figure: Fig. 10
  text: The value gradient based greedy policies performed about three times faster than the actor-critic.
  test:
    kind: ratio
    numerator: actor-critic
    denominator: vg-exact
    low: 1.5
    high: 6.0
- id: cartpole-gains-comparable
  figure: Fig. 10
  text: The performances with the exact and learned input gains were comparable in this case.
  test:
    kind: comparable
    conditions: [vg-exact, vg-learned]
    low: 0.5
    high: 2.0
- id: cartpole-several-hundred
  figure: Sec. 5.2
  text: This task is accomplished in several hundred trials using the value-gradient based policy with
    a learned dynamic model.
  test:
    kind: range
    conditions: [vg-learned]
    low: 100
    high: 1000
