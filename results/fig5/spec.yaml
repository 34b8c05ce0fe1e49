version: 1
name: fig5
description: 'Pendulum swing-up: discrete actor-critic (30x30 boxes), continuous actor-critic, and the
  value-gradient policy with the exact and a learned input gain (Figs. 3, 4, 5).

  '
seeds: 10
root_seed: 2000
conditions:
  discrete-ac:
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
      max_trials: 3000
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
  vg-learned:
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
      gain: learned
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
plots: [fig3, fig4, fig5, learning-curves, trials-to-criterion, gif-pendulum]
claims:
- id: discrete-5x-slower
  figure: Fig. 5
  text: The discrete actor-critic algorithm took about five times more trials than the continuous actor-critic.
  test:
    kind: ratio
    numerator: discrete-ac
    denominator: actor-critic
    low: 2.5
    high: 10.0
- id: vg-fastest
  figure: Fig. 5
  text: Among the continuous algorithms, the learning was fastest with the value-gradient based policy
    using an exact input gain. Concurrent learning of the input gain model resulted in slower learning.
    The actor-critic was the slowest.
  test:
    kind: order
    conditions: [vg-exact, vg-learned, actor-critic]
