# MLPS+HyAR on the paper's Ant-mix 10b-3c (gather-one-coin barriers): the task, skills, budget
# (30k calls), 20-call training episodes and gamma 0.9 of point_course_10b3c_one_coin_learned_
# epsgreedy_h20_g90.yaml, with HyAR (TD3 in a learned latent action space) as the high-level
# learner. Run it as the OPML file says (METHODS=hyar_h20_g90).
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
  algorithm: hyar
  vae_pretrain_steps: 2000
  central_range: 96.0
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
