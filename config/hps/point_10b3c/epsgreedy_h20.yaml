# The exploration that solved 10b-3c over the MLPS skills (2 of 4 seeds; the shipped
# artifacts/hps/point_course_10b3c_learned_epsgreedy_h20, `make demo`): h20.yaml (20-call training
# episodes, 30k calls) with epsilon-greedy k, a random k's z drawn uniformly (epsilon_random_z),
# epsilon 1 -> 0.1 over 5k calls. Results: docs/experiments/hps_10b3c.md.
base: h20.yaml
agent:
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
