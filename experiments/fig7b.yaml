# Doya (2000), Fig. 7B: reward shape R(x) and exploration. Random initial states with
# sigma0 = 0.5, and the fixed initial state x(0) = (pi, 0) with no noise (sigma0 = 0).
version: 1
name: fig7b
description: Rewards cos, binary and negative-binary, with and without exploration (Fig. 7B).
seeds: 10
root_seed: 2008
defaults:
  task: {name: pendulum}
  policy: {method: value-gradient, gain: exact}
  stop: {successes: 10, max_trials: 500}
conditions:
  random-noise:
    policy: {sigma0: 0.5}
    sweep: {task.reward: [cos, binary, negative-binary]}
  fixed-nonoise:
    policy: {sigma0: 0.0}
    trial: {x0: [3.141592653589793, 0.0]}
    sweep: {task.reward: [cos, binary, negative-binary]}
plots: [fig7b, trials-to-criterion]
claims:
  - id: binary-harder
    figure: Fig. 7B
    text: "When binary reward function was used instead of cos(theta), the task was more difficult to learn."
    test: {kind: worse, conditions: ["random-noise_reward=binary"], reference: ["random-noise_reward=cos"]}
  - id: negative-binary-better
    figure: Fig. 7B
    text: "However, a better performance was observed with the use of negative binary reward function."
    test: {kind: worse, conditions: ["random-noise_reward=binary", "fixed-nonoise_reward=binary"], reference: ["random-noise_reward=negative-binary", "fixed-nonoise_reward=negative-binary"]}
  - id: binary-fixed-never
    figure: Fig. 7B
    text: "The difference was more drastic with a fixed initial state x(0) = (pi, 0) and no noise, for which no success was achieved with the positive binary reward."
    test: {kind: never, conditions: ["fixed-nonoise_reward=binary"]}
