version: 1
name: fig6
description: Value update rules (Eq. 12, 14, 15, 17) over Delta-t and kappa, pendulum (Fig. 6).
seeds: 10
root_seed: 2006
conditions:
  residual-gradient_euler_dt=0.02:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: residual-gradient
      tau: 1.0
      kappa: 0.1
      eta: 30.0
      euler_dt: 0.02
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
  residual-gradient_euler_dt=0.1:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: residual-gradient
      tau: 1.0
      kappa: 0.1
      eta: 30.0
      euler_dt: 0.1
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
  residual-gradient_euler_dt=0.5:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: residual-gradient
      tau: 1.0
      kappa: 0.1
      eta: 30.0
      euler_dt: 0.5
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
  residual-gradient_euler_dt=1.0:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: residual-gradient
      tau: 1.0
      kappa: 0.1
      eta: 30.0
      euler_dt: 1.0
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
  td0_euler_dt=0.02:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: td0
      tau: 1.0
      kappa: 0.1
      eta: 10.0
      euler_dt: 0.02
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
  td0_euler_dt=0.1:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: td0
      tau: 1.0
      kappa: 0.1
      eta: 3.0
      euler_dt: 0.1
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
  td0_euler_dt=0.5:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: td0
      tau: 1.0
      kappa: 0.1
      eta: 1.0
      euler_dt: 0.5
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
  td0_euler_dt=1.0:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: td0
      tau: 1.0
      kappa: 0.1
      eta: 30.0
      euler_dt: 1.0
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
  eligibility_kappa=0.02:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.02
      eta: 100.0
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
  eligibility_kappa=0.1:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.1
      eta: 30.0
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
  eligibility_kappa=0.5:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 0.5
      eta: 30.0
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
  eligibility_kappa=1.0:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: eligibility
      tau: 1.0
      kappa: 1.0
      eta: 30.0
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
  symmetric:
    task:
      name: pendulum
      reward: null
      params: {}
    value:
      rule: symmetric
      tau: 1.0
      kappa: 0.1
      eta: 0.3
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
plots: [fig6, trials-to-criterion]
claims:
- id: eligibility-robust
  figure: Fig. 6
  text: The method with the exponential eligibility trace performed well in the widest range of the time
    constant and the learning rate.
  test:
    kind: robust
    source: fig6-eta
    prefix: [eligibility, residual-gradient, td0]
- id: euler-unstable-at-1s
  figure: Fig. 6
  text: The performance was very unstable with Delta-t = 1.0 in the discretization-based methods.
  test:
    kind: worse
    conditions: [residual-gradient_euler_dt=1.0, td0_euler_dt=1.0]
    reference: [residual-gradient_euler_dt=0.1, td0_euler_dt=0.1]
- id: symmetric-unstable
  figure: Fig. 6
  text: We also tested the purely symmetric update method (12), but its performance was very unstable.
  test:
    kind: worse
    conditions: [symmetric]
    reference: [eligibility_kappa=0.1]
