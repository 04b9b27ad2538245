# course_10b3c_one_coin.yaml with the dense reward (each barrier family's own dense reward plus the sparse
# terms): the course of the flat SAC baselines (config/hps/point_flat_sac/).
base: course_10b3c_one_coin.yaml
reward: dense
