# MLPS skill Pull(z in R^4) for the gripper on the coffee_pull family: the paper's full-scale
# hyperparameters (Table 1, coffee rows, and App. A.1). Same format and keys as
# config/skills/point_goal.yaml, where every key of the `mlps` section is documented; keys not
# set here take the trainer's defaults. The context encoder and the DTW smoothness loss see only
# the gripper xyz (layout entry `hand`), as in the paper (App. A.1).
# Train:  mlps_train --config config/skills/coffee_pull.yaml --out runs/coffee_pull
robot: gripper            # mlps_sim robot registry name
family: coffee_pull         # mlps_sim task family registry name
name: pull                  # skill name in the artifact
robot_config: ../robots/gripper.yaml         # relative to this file
family_config: ../families/coffee_pull.yaml

mlps:
  # --- the paper's values (Table 1 and App. A.1, Coffee-pull) ---
  train_tasks: 60
  alpha: 0                # InfoNCE weight
  beta: 0.1               # DTW smoothness weight
  kappa: 0.5
  meta_batch: 16
  embedding_batch: 100
  encoder_hidden: [400, 400, 400]
  hidden: [300, 300]      # actor, twin Q and V
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 4
  encoder_dims: [hand]    # gripper xyz
  dtw_dims: [hand]
  # Not the paper's: the input normalisers floor each std at 2 cm instead of 1 m, the
  # table-top scale (coffee_skills.md, "Input scaling"); the coffee runs so far passed it
  # as --set obs_std_floor=0.02.
  obs_std_floor: 0.02

profiles:
  # A two-core budget (named as such, not the paper's): smaller networks, 20 training tasks,
  # about 620k env steps and 300k gradient steps (~1-2 h of one core). The pilot of the coffee
  # skills; docs/experiments/coffee_skills.md says what it reached.
  fast:
    train_tasks: 20
    meta_batch: 8
    embedding_batch: 64
    encoder_hidden: [128, 128, 128]
    hidden: [128, 128]
    batch_size: 128
    iterations: 300
    initial_steps: 1000
    tasks_per_iteration: 2
    steps_prior: 500
    steps_extra_posterior: 500
    train_steps: 1000
    replay_capacity: 50000
    meta_test: {tasks: 10, every: 10}
    bounds: {repeats: 2}
  # Not the paper's: 4 scripted solutions per training task in the RL replay (mlps.demonstrations
  # in config/skills/point_goal.yaml), over the fast profile: `--profile fast+demos`. Why:
  # docs/experiments/coffee_skills.md (the dense reward's loitering optimum).
  demos:
    demonstrations:
      episodes: 4
      action_noise: 0.05        # more makes the grasped mug slip out (test Demonstrations.*)
      task_params: [0, 1]
      controller: {name: coffee_pull_demo, kind: scripted, controller: coffee_pull, center: [0, 0], half_range: [1, 1], carry_lift: 0.03}
