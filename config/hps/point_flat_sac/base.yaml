# Baseline: flat SAC from scratch on the primitive actions with the dense 10b-3c reward
# (config/families/course_10b3c_dense.yaml). It is HPS over the single `primitive` skill (z = the
# action, T = 1 step): pi_d is trivial and pi_c is a SAC actor on the full observation. The files
# beside it run it on another course. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config: ../../families/course_10b3c_dense.yaml
skills:
  - {name: primitive, kind: scripted, controller: primitive, z_dim: 2}
tpamdp:
  state: [x, y, proprio, coins, y_course, barriers]
  max_decisions: 0         # only the env horizon (4000 primitive steps)
agent:
  algorithm: hps
  reward_scale: 5.0
  gamma: 0.99
train:
  steps: 100000           # 25 episodes; HPS uses ~1.5M low-level steps in its 10k calls
  start_steps: 1000
  batch_size: 256
  eval_every: 10000
  eval_episodes: 3
  checkpoint_every: 20000
