# course_2b.yaml with the dense reward (each barrier family's own dense reward plus the sparse
# terms): the course of the flat SAC baselines (config/hps/point_flat_sac/).
base: course_2b.yaml
reward: dense
