# course 10b-3c: 10 consecutive barriers from goal, bridge and gather. The seed fixes the order
# (every family at least once) and each barrier's hidden parameter. Read by
# mlps_sim::CourseFamily::create; each family's own keys go in a section named after it (the
# corridor is set once, here).
families: [goal, bridge, gather]
n_barriers: 10
seed: 0
reward: sparse             # sparse: +per_barrier_reward per barrier, +final_reward at the end;
                           # dense: each barrier's own dense reward plus the sparse terms
per_barrier_reward: 5.0
final_reward: 100.0
steps_per_barrier: 400     # horizon = 4000 unless `horizon` is given
goal: {}
bridge: {}
gather: {}
