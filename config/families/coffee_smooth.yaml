# coffee_smooth (paper App.: push and pull the mug to 12 targets moving smoothly from
# [0.9, 0.57, 0] to [-0.9, 0.64, 0]). Our choice, scaled to our table (|x| <= 0.5, push/pull x
# ranges +-0.1): subtask i (from 0) alternates push (even i) and pull (odd i); the pull targets
# lie on the line from start to end (x 0.1 -> -0.1, y 0.57 -> 0.64: the paper's y, its x
# divided by 9, so that they lie in coffee_pull's goal range), each push target is the same
# point + (0, push_offset_y) (y 0.72 -> 0.79), so consecutive targets are >= 0.15 apart (more
# than mug_success). The mug starts at start, the
# hand above it; no machine. No hidden parameter (ParamSpec dim 0). Observation: hand, grip,
# mug, mug_quat, subtask (one-hot push, pull), subtasks_done. Read by
# mlps_sim::CoffeeSmoothFamily::create.
horizon: 6000                     # 12 subtasks x 500
n_targets: 12
start: [0.1, 0.57]
end: [-0.1, 0.64]
push_offset_y: 0.15
reward: sparse                    # sparse | dense
per_subtask_reward: 5.0
final_reward: 100.0
max_mug_tilt_deg: 45.0            # a mug tilted more than this from upright ends the episode
                                  # (reason mug_tipped); 0: unchecked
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
