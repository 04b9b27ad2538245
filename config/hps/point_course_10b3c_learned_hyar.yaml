# Baseline MLPS+HyAR's algorithm (TD3 in a learned latent action space) on 10b-3c.
# The rest is point_course_10b3c_learned.yaml (same task, the shipped MLPS skills, budget);
# only agent differs (the scripted-skill twin: point_course_10b3c_scripted_hyar.yaml).
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Runs: SKILLS=learned scripts/run_hps_comparisons.sh.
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
  algorithm: hyar
  vae_pretrain_steps: 2000
  central_range: 96.0
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
train:
  steps: 10000             # the HPS budget of point_course_10b3c_scripted.yaml
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
