version: 1
name: advantage
description: Advantage updating vs actor-critic vs value gradient (exact gain), pendulum.
seeds: 10
root_seed: 2043
conditions:
  advantage:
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
      method: advantage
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
      max_trials: 1000
  actor-critic:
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
      method: actor-critic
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
      max_trials: 1000
  vg-exact:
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
      method: value-gradient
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
      max_trials: 1000
plots: [trials-to-criterion, learning-curves]
claims: []
