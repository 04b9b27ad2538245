# point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500.yaml with pi_d fitted by the
# forward KL (agent.discrete_loss: forward_kl). With the reverse KL of discrete SAC, pi_d saturated
# on a wrong skill at one barrier (probability 1e-41 on the skill the critic rated 113 higher,
# hps_trace) and stayed there from 30k to 60k calls; the reverse KL's gradient on a logit is
# pi_d(k) times its advantage, the forward KL's pi_d - target. Everything else as that file.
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
  - {name: goal, kind: learned, artifact: ../../point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../point/gather_one_coin, duration: 250}
  - {name: box, kind: learned, artifact: ../../point/box_gentle, duration: 500}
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
