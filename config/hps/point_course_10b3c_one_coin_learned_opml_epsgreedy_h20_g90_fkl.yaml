# point_course_10b3c_one_coin_learned_opml_epsgreedy_h20_g90.yaml with pi_d fitted by the forward KL
# (agent.discrete_loss: forward_kl), everything else unchanged: the MLPS+HPS vs OPML+HPS
# comparison without the reverse KL's saturated pi_d (OPML+HPS seeds 4 and 5 of that file call
# bridge at the last barrier, a gather, with pi_d(gather) 0 where the critic rates gather 418
# and bridge 4: hps_trace). Skill artifacts: paths relative to this file. Every key is
# documented in config/hps/README.md. Results: docs/RESULTS.md section 3.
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
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal_opml, duration: 200}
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
  discrete_update: expected
  discrete_entropy: 1.0
  discrete_loss: forward_kl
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
