# Baseline: flat SAC from scratch on the gripper's primitive actions (hand velocity x, y, z and
# the grip: the `primitive` skill, z = the action, T = 1 step), on the layout and order of base.yaml's
# make-coffee with the dense reward (each subtask's MetaWorld reward added to the staged one:
# the sparse reward alone gives flat SAC nothing to follow). As ../point_flat_sac, it is HPS over
# that one skill: pi_d is trivial, pi_c a SAC actor on the full observation.
# Runs: docs/experiments/hps_make_coffee_learned.sh.
seed: 0
env:
  robot: gripper
  family: make_coffee
  family_config: ../../families/make_coffee_dense.yaml
skills:
  - {name: primitive, kind: scripted, controller: primitive, z_dim: 4}
tpamdp:
  state: [hand, grip, mug, mug_quat, button, subtask, subtasks_done]
  max_decisions: 0         # only the env horizon (2500 primitive steps)
agent:
  algorithm: hps
  reward_scale: 1.0
  gamma: 0.99
train:
  steps: 100000            # 40 episodes, 10x the gradient steps of HPS's 10k calls
  start_steps: 2500
  batch_size: 256
  eval_every: 10000
  eval_episodes: 3
  checkpoint_every: 20000
