# coffee_button (MetaWorld coffee-button-v2): press the machine's button by >= press_threshold
# along +y. Hidden parameters button_x, button_y ~ U(ranges) (MetaWorld's machine range
# x [-0.1, 0.1], y [0.8, 0.9] moved by (0, -0.22)); button height 0.3, the mug under the spout,
# the hand starts at hand_home. Read by mlps_sim::CoffeeButtonFamily::create. Observation:
# hand, grip, mug, mug_quat, button (3, the tip: its y grows as it is pressed). Reward:
# 2 hamacher(1 - opening, near) + 8 pressed within 0.05 of the tip.
horizon: 500
end_on_success: false   # run to the horizon (MetaWorld); true ends at success and pays loitering more (CoffeeRewards.*)
# MetaWorld's button range (y [0.58, 0.68]) widened to cover make_coffee's buttons, which stand
# at its push goal (y [0.70, 0.75]). Test CoffeeRanges.*.
button_x_range: [-0.1, 0.1]
button_y_range: [0.58, 0.76]
# Fraction of episodes that start with the hand holding the mug under the spout (fingers closed
# on it), where a push leaves it in make-coffee; 0 = always from hand_home (MetaWorld's start).
hold_mug_fraction: 0.0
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
