# point_course_10b3c_learned_epsgreedy_h20_g90.yaml (our two-coin 10b-3c over the shipped skills)
# with pi_d fitted by the forward KL (agent.discrete_loss: forward_kl), everything else unchanged.
# With the reverse KL 3 of 6 seeds' final policies solve it and the other three call bridge at
# the last barrier, a gather, as the saturated-pi_d runs of 15b-4c did (docs/RESULTS.md section 3).
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_10b3c.yaml
    families: [goal, bridge, gather]
    n_barriers: 10
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather: {}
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
