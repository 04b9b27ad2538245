# course 10b-3c with gather-one-coin barriers: the paper's Ant-mix draws its gather barriers from
# gather-one-coin (only the first coin's x hidden, the second at coin2_x = 0); course_10b3c.yaml
# uses the two-coin gather. Otherwise as course_10b3c.yaml (same seed, so the same barrier order;
# the hidden parameters after the first gather barrier differ, one draw fewer per gather).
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
