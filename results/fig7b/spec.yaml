version: 1
name: fig7b
description: Rewards cos, binary and negative-binary, with and without exploration (Fig. 7B).
seeds: 10
root_seed: 2008
conditions:
  random-noise_reward=cos:
    task:
      name: pendulum
      reward: cos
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
  random-noise_reward=binary:
    task:
      name: pendulum
      reward: binary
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
  random-noise_reward=negative-binary:
    task:
      name: pendulum
      reward: negative-binary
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
  fixed-nonoise_reward=cos:
    task:
      name: pendulum
      reward: cos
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
      sigma0: 0.0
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
      x0: [3.141592653589793, 0.0]
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 10
      max_trials: 500
  fixed-nonoise_reward=binary:
    task:
      name: pendulum
      reward: binary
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
      sigma0: 0.0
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
      x0: [3.141592653589793, 0.0]
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 10
      max_trials: 500
  fixed-nonoise_reward=negative-binary:
    task:
      name: pendulum
      reward: negative-binary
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
      sigma0: 0.0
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
      x0: [3.141592653589793, 0.0]
      success_time: 10.0
      terminal: frozen
    stop:
      successes: 10
      max_trials: 500
plots: [fig7b, trials-to-criterion]
claims:
- id: binary-harder
  figure: Fig. 7B
  text: When binary reward function was used instead of cos(theta), the task was more difficult to learn.
  test:
    kind: worse
    conditions: [random-noise_reward=binary]
    reference: [random-noise_reward=cos]
- id: negative-binary-better
  figure: Fig. 7B
  text: However, a better performance was observed with the use of negative binary reward function.
  test:
    kind: worse
    conditions: [random-noise_reward=binary, fixed-nonoise_reward=binary]
    reference: [random-noise_reward=negative-binary, fixed-nonoise_reward=negative-binary]
- id: binary-fixed-never
  figure: Fig. 7B
  text: The difference was more drastic with a fixed initial state x(0) = (pi, 0) and no noise, for which
    no success was achieved with the positive binary reward.
  test:
    kind: never
    conditions: [fixed-nonoise_reward=binary]
