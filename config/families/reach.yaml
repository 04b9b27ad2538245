# reach (discrete skill, no hidden parameter): move the hand to the mug (<= hand_success).
# The mug starts anywhere in the ranges (per-episode noise), covering push's start range and
# the spout, so the skill works wherever make_coffee left the mug; the hand starts at
# hand_home. Reward: 10 tolerance(d, (0, hand_success), initial d). Read by
# mlps_sim::ReachFamily::create.
horizon: 500
end_on_success: false   # run to the horizon (MetaWorld); true ends at success and pays loitering more (CoffeeRewards.*)
machine: [0.0, 0.945]
mug_x_range: [-0.1, 0.1]
mug_y_range: [0.55, 0.75]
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
