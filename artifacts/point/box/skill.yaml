format_version: 2
name: box
robot: point
family: box
kind: discrete
z_dim: 0
action_dim: 2
duration: 500
bounds:
  lower:
    []
  upper:
    []
observation:
  - name: x
    size: 1
  - name: y
    size: 1
  - name: proprio
    size: 4
  - name: coins
    size: 1
  - name: y_course
    size: 1
  - name: barriers
    size: 1
policy_inputs:
  - x
  - y
  - proprio
  - coins
encoder_inputs:
  []
hyperparameters:
  latent_dim: 0
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  hidden: [64, 64]
  lr: 3.0e-4
  reward_scale: 20
  encoder_dims: []
  policy_dims: [x, y, proprio, coins]
  batch_size: 256
  meta_test: {tasks: 5, every: 10}
  iterations: 80
  initial_steps: 1000
  steps_prior: 500
  train_steps: 300
  replay_capacity: 50000
  env:
    robot_config:
      reset_noise: 0.1
    family_config:
      horizon: 500
      midlane: 10.0
      length: 18.0
      gap_length: 2.1
      gap_depth: 1.3
      passage_width: 2.4
      chute_start: 4.0
      box_width: 2.2
      box_length: 1.3
      box_height: 1.3
      box_x: 0.0
      box_y: 6.0
      box_mass: 0.5
      box_friction: 1.0
      box_bonus: 10.0
      goal_bonus: 20.0
provenance:
  git_commit: 4ab2134cc5a846feb4be99c8edbe452ce8e4e771
  seed: 0
  steps: 99716
  metrics:
    bounds_success: 1
    meta_test_return: 38.012193686121748
    meta_test_success: 0.80000000000000004
    train_steps: 24000
weights:
  file: weights.bin
  sha256: 931152c8d778db845459a536a47bd0bdcc451b437c335e02cae48cee80088f8d
  tensors:
    actor.log_std.bias: [2]
    actor.log_std.weight: [2, 64]
    actor.mean.bias: [2]
    actor.mean.weight: [2, 64]
    actor.obs_mean: [7]
    actor.obs_std: [7]
    actor.trunk.0.bias: [64]
    actor.trunk.0.weight: [64, 7]
    actor.trunk.1.bias: [64]
    actor.trunk.1.weight: [64, 64]
