# goal (doorway): a wall across the corridor at the midlane with one doorway at a hidden x.
# Read by mlps_sim::GoalFamily::create. File names: <family>[_<variant>].yaml.
horizon: 400
door_range: [-10.0, 10.0]  # hidden door_x ~ U(range)
midlane: 10.0
length: 25.0               # goal at (0, 25)
door_width: 3.0
door_bonus: 10.0
goal_bonus: 20.0
