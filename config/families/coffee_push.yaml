# coffee_push (MetaWorld coffee-push-v2, hand starting above the mug, paper App. A.4): push the
# mug to a goal under the machine. Hidden parameters goal_x, goal_y ~ U(ranges); machine = goal +
# (0, 0.22). Read by mlps_sim::CoffeePushFamily::create. Observation: hand (3), grip (1),
# mug (3), mug_quat (4) [+ goal (3) with observe_goal]. Reward: hamacher(caging, in_place)
# + 1 + 5 in_place near the mug with the gripper open, 10 at the goal (ENVIRONMENTS.md).
horizon: 500
end_on_success: false   # run to the horizon (MetaWorld); true ends at success and pays loitering more (CoffeeRewards.*)
# The goal range covers make_coffee's push goals (MetaWorld's x [-0.05, 0.05], y [0.70, 0.75])
# and coffee_smooth's push targets (x [-0.1, 0.1], y [0.72, 0.79]); the mug start range covers
# their mug starts: make_coffee's (x [-0.1, 0.1], y [0.55, 0.65]) and wherever a pull left the
# mug in coffee_smooth (within 0.07 of a pull target). Test CoffeeRanges.*.
goal_x_range: [-0.1, 0.1]
goal_y_range: [0.70, 0.79]
mug_x_range: [-0.17, 0.17]        # per-episode mug start ~ U(ranges) ...
mug_y_range: [0.50, 0.71]
min_separation: 0.15              # ... at least this far from the goal
observe_goal: false               # the goal is the hidden parameter: MLPS infers it from reward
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
