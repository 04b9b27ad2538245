# course 2b: a 2-barrier course, goal then bridge, for CI tests (see course_10b3c.yaml).
families: [goal, bridge]
order: [goal, bridge]      # explicit order; the hidden parameters still come from the seed
seed: 0
reward: sparse
per_barrier_reward: 5.0
final_reward: 100.0
steps_per_barrier: 400     # horizon 800
goal: {}
bridge: {}
