# course 15b-4c: 15 consecutive barriers from goal, bridge, gather and box (see course_10b3c.yaml).
families: [goal, bridge, gather, box]
n_barriers: 15
seed: 0
reward: sparse
per_barrier_reward: 5.0
final_reward: 100.0
steps_per_barrier: 400     # horizon 6000
goal: {}
bridge: {}
gather: {}
box: {}
