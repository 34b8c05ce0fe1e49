version: 1
name: fig5-grids
description: Discrete actor-critic on the pendulum with 15x15 to 30x30 boxes (Sec. 5.1).
seeds: 10
root_seed: 2001
conditions:
  boxes=15x15:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.1
      eta: 1.0
      euler_dt: null
    policy:
      method: discrete-ac
      gain: exact
      c: 0.1
      tau_n: 1.0
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 5.0
      eta_model: 10.0
    discrete:
      boxes: [15, 15]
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
      successes: 10
      max_trials: 2000
  boxes=20x20:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.1
      eta: 1.0
      euler_dt: null
    policy:
      method: discrete-ac
      gain: exact
      c: 0.1
      tau_n: 1.0
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 5.0
      eta_model: 10.0
    discrete:
      boxes: [20, 20]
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
      successes: 10
      max_trials: 2000
  boxes=25x25:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.1
      eta: 1.0
      euler_dt: null
    policy:
      method: discrete-ac
      gain: exact
      c: 0.1
      tau_n: 1.0
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 5.0
      eta_model: 10.0
    discrete:
      boxes: [25, 25]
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
      successes: 10
      max_trials: 2000
  boxes=30x30:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.1
      eta: 1.0
      euler_dt: null
    policy:
      method: discrete-ac
      gain: exact
      c: 0.1
      tau_n: 1.0
      sigma0: 0.5
      V0: 0.0
      V1: 1.0
      eta_actor: 5.0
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
      successes: 10
      max_trials: 2000
plots: [trials-to-criterion, learning-curves]
claims:
- id: discrete-needs-30x30
  figure: Sec. 5.1
  text: The discrete algorithm did not achieve the task using 15x15, 20x20, or 25x25 grids.
  test:
    kind: never
    conditions: [boxes=15x15, boxes=20x20, boxes=25x25]
    reference: boxes=30x30
