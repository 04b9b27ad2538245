# bridge (wind): a chasm around the midlane with a bridge across; over the chasm a cross wind
# drifts the robot sideways at wind * drift_scale m/s. Falling in ends the episode.
# Read by mlps_sim::BridgeFamily::create. Tuned so that a counter-steering point robot crosses at
# every wind in the range and a straight-ahead one is blown off at |wind| = 3 (test_bridge.cpp).
horizon: 300
wind_range: [-3.0, 3.0]    # hidden wind ~ U(range)
midlane: 10.0
length: 26.0               # goal at (0, 26)
chasm_length: 8.0          # chasm spans y in midlane +- 4
bridge_width: 3.0
bridge_x: 0.0
drift_scale: 0.5           # m/s of drift per unit of wind
goal_bonus: 20.0
