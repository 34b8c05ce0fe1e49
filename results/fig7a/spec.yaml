version: 1
name: fig7a
description: Action cost c in {0, 0.01, 0.1, 1.0}, value-gradient policy, pendulum (Fig. 7A).
seeds: 10
root_seed: 2007
conditions:
  c=0.0:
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
      c: 0.0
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
      max_trials: 500
  c=0.01:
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
      c: 0.01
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
      max_trials: 500
  c=0.1:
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
      max_trials: 500
  c=1.0:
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
      c: 1.0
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
      max_trials: 500
plots: [fig7a, trials-to-criterion]
claims:
- id: c1-slower
  figure: Fig. 7A
  text: The learning was slower with a large cost for the torque (c = 1) because of the weak output in
    the early stage.
  test:
    kind: worse
    conditions: [c=1.0]
    reference: [c=0.1]
- id: bang-bang-less-consistent
  figure: Fig. 7A
  text: The results with bang-bang control (c = 0) tended to be less consistent than with sigmoid control
    with the small costs (c = 0.01, 0.1).
  test:
    kind: spread
    conditions: [c=0.0]
    reference: [c=0.01, c=0.1]
