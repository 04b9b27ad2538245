# make_coffee (paper Sec. 4): push the mug under the machine, press the button, return, reach the
# mug, pull it to the target. `seed` fixes the hidden parameters (mug start, push goal -> machine
# and button, pull target) drawn from the ranges below, and with shuffle_order the order (kept
# physical: push before button before pull), so the family itself has none (ParamSpec dim 0).
# The hand starts above the mug when the first subtask is push or pull. The button sits at the
# push goal + (0, 0, 0.3); coffee_push, coffee_pull and coffee_button's ranges cover every
# placement these ranges produce (test CoffeeRanges.*).
# Observation: hand, grip, mug, mug_quat, button (3), subtask (one-hot over push, button,
# return, reach, pull), subtasks_done (1). Read by mlps_sim::MakeCoffeeFamily::create.
horizon: 2500                     # 5 subtasks x 500
seed: 0
order: [push, button, return, reach, pull]
shuffle_order: false
button_needs_mug: true            # the button counts only with the mug under the spout (within
                                  # scene.mug_success of the push goal); false: any press counts
max_mug_tilt_deg: 45.0            # a mug tilted more than this from upright ends the episode
                                  # (reason mug_tipped: spilled, no coffee); 0: unchecked
reward: sparse                    # sparse | dense (adds the current subtask's MetaWorld reward)
per_subtask_reward: 5.0
final_reward: 100.0
mug_x_range: [-0.1, 0.1]
mug_y_range: [0.55, 0.65]
push_goal_x_range: [-0.05, 0.05]
push_goal_y_range: [0.70, 0.75]
pull_goal_x_range: [-0.1, 0.1]
pull_goal_y_range: [0.55, 0.65]
min_separation: 0.15
# push_goal: [0.0, 0.72]         # explicit values override the seeded draws (inside the ranges)
# mug_start: [0.05, 0.57]
# pull_goal: [-0.05, 0.6]
scene:                       # shared by every coffee family (mlps_sim::CoffeeSceneConfig)
  mug_radius: 0.03
  mug_half_height: 0.035          # the mug centre (its observed position) rests at this height
  mug_mass: 0.25
  friction: 0.5                   # mug and table
  button_travel: 0.03             # slide range of the button (MetaWorld max_dist)
  button_stiffness: 50.0          # N/m: the spring returns the button
  button_damping: 2.0
  press_threshold: 0.02           # the button counts as pressed past this travel
  hand_home: [0.0, 0.4, 0.2]      # MetaWorld hand_init_pos; `return` goes here
  above_mug: 0.12                 # push / pull start the hand this high above the mug centre
  mug_success: 0.07               # push / pull success: mug within this of the goal
  hand_success: 0.05              # reach / return success: hand within this of the target
