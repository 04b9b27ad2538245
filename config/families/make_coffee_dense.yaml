# make_coffee.yaml with the dense reward (each subtask's MetaWorld reward added to the staged
# one): the flat-SAC baseline's task (config/hps/gripper_make_coffee_learned/flat_sac.yaml).
base: make_coffee.yaml
reward: dense
