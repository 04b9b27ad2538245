# coffee_pull (MetaWorld coffee-pull-v2, hand starting above the mug): pull the mug from under
# the machine to a goal in front of it. Task parameters goal_x, goal_y, spout_x, spout_y ~
# U(ranges): the mug starts under the spout +- mug_noise (a push leaves it within 0.07 of its
# goal), at least min_separation from the goal; the machine stands at spout + (0, 0.22). The
# spout ranges over coffee_push's goal range, since make_coffee and coffee_smooth pull the mug
# from wherever a push left it; the goal ranges cover their pull targets (test
# CoffeeRanges.*).
# Read by mlps_sim::CoffeePullFamily::create. Observation and reward as coffee_push.
horizon: 500
end_on_success: false   # run to the horizon (MetaWorld); true ends at success and pays loitering more (CoffeeRewards.*)
goal_x_range: [-0.1, 0.1]
goal_y_range: [0.55, 0.65]
spout_x_range: [-0.1, 0.1]        # = coffee_push's goal range
spout_y_range: [0.70, 0.79]
mug_noise: 0.05
min_separation: 0.1
observe_goal: false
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
