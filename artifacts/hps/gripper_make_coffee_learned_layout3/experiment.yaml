seed: 0
env:
  robot: gripper
  family: make_coffee
  family_config:
    horizon: 2500
    seed: 3
    order: [push, button, return, reach, pull]
    shuffle_order: false
    button_needs_mug: true
    max_mug_tilt_deg: 45.0
    reward: sparse
    per_subtask_reward: 5.0
    final_reward: 100.0
    mug_x_range: [-0.1, 0.1]
    mug_y_range: [0.55, 0.65]
    push_goal_x_range: [-0.05, 0.05]
    push_goal_y_range: [0.70, 0.75]
    pull_goal_x_range: [-0.1, 0.1]
    pull_goal_y_range: [0.55, 0.65]
    min_separation: 0.15
    scene:
      mug_radius: 0.03
      mug_half_height: 0.035
      mug_mass: 0.25
      friction: 0.5
      button_travel: 0.03
      button_stiffness: 50.0
      button_damping: 2.0
      press_threshold: 0.02
      hand_home: [0.0, 0.4, 0.2]
      above_mug: 0.12
      mug_success: 0.07
      hand_success: 0.05
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: learned, artifact: ../../../artifacts/gripper/return, duration: 500}
  - {name: reach, kind: learned, artifact: ../../../artifacts/gripper/reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
tpamdp:
  state: [hand, mug, subtask, subtasks_done, decisions]
  max_decisions: 5
agent:
  algorithm: hps
  state_mean: [0.0, 0.6, 0.15, 0.0, 0.65, 0.035, 0.2, 0.2, 0.2, 0.2, 0.2, 2.5, 2.5]
  state_std: [0.1, 0.15, 0.1, 0.1, 0.1, 0.02, 0.4, 0.4, 0.4, 0.4, 0.4, 2.5, 2.5]
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 10000
  start_steps: 256
  eval_every: 500
  eval_episodes: 5
  checkpoint_every: 1000
