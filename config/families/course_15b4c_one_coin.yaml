# course 15b-4c with gather-one-coin barriers: the paper's Ant-mix draws its gather barriers from
# gather-one-coin (see course_10b3c_one_coin.yaml); course_15b4c.yaml uses the two-coin gather.
# The family_config of config/hps/point_15b4c_one_coin*/base.yaml, as a file for sim_node.
families: [goal, bridge, gather_one_coin, box]
n_barriers: 15
seed: 0
reward: sparse
per_barrier_reward: 5.0
final_reward: 100.0
steps_per_barrier: 400     # horizon 6000
goal: {}
bridge: {}
gather_one_coin: {}
box: {}
