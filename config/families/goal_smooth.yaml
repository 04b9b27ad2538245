# goal_smooth: 5 doorway barriers whose door x moves linearly from 7.5 to 3.5 (paper). Sparse
# reward like the course. Read by mlps_sim::createGoalSmoothFamily.
n_doors: 5
door_from: 7.5
door_to: 3.5
reward: sparse
per_barrier_reward: 5.0
final_reward: 100.0
steps_per_barrier: 400     # horizon 2000
goal: {}                   # the doorway family's own keys (door_width, ...)
