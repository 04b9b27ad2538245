# point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl.yaml over the
# gather-one-coin skill (artifacts/point/gather_one_coin) and the 3/4-force box skill
# (artifacts/point/box_gentle) in place of gather and box: the file scripts/run_hps_comparisons.sh
# writes into its run directory for GATHER_SUFFIX=_one_coin BOX_SUFFIX=_gentle, kept here because
# the shipped artifacts/hps/point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle
# was trained on it (seed 1, 30k calls). Running it directly:
#   SKILLS=learned COURSE=15b4c_one_coin scripts/run_hps_comparisons.sh runs/X 1 epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/RESULTS.md section 3.
seed: 1
env:
  robot: point
  family: course
  family_config:           # 15b-4c with gather-one-coin barriers (the paper's Ant-mix)
    families: [goal, bridge, gather_one_coin, box]
    n_barriers: 15
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather_one_coin: {}
    box: {}
skills:
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather_one_coin, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box_gentle, duration: 500}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 15
agent:
  algorithm: hps
  state_mean: [0.0, 150.0, 7.5]
  state_std: [5.0, 150.0, 7.5]
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
  discrete_update: expected
  discrete_entropy: 1.0
  discrete_loss: forward_kl
  gamma: 0.9
train:
  steps: 30000
  max_decisions: 30
  idle_call_penalty: 5.0
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
