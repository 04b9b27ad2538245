# The HHQN ablation on the paper's Ant-mix 10b-3c (gather-one-coin barriers): point_course_10b3c_
# one_coin_learned_epsgreedy_h20_g90.yaml with two critics (one per level, as HHQN) in place of
# HPS's joint critic; pi_d then takes the gumbel-softmax update, since the expected update needs
# the joint critic. Run it as the OPML file says (METHODS=hhqn_epsgreedy_h20_g90).
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/RESULTS.md section 3.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_10b3c_one_coin.yaml
    families: [goal, bridge, gather_one_coin]
    n_barriers: 10
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather_one_coin: {}
skills:
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box, duration: 300}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 10
agent:
  algorithm: hps
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
  critic: two
  discrete_entropy: 1.0
  gamma: 0.9
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
train:
  steps: 30000
  max_decisions: 20
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
