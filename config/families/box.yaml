# box: walls narrow the corridor to a chute that ends in a gap; the box in the chute must be pushed
# into the gap (it then fills it flush with the floor) before the robot can cross. No hidden
# parameter.
# Read by mlps_sim::BoxFamily::create. Tuned so that the point robot pushing at <= 0.6 of full
# force drops the box in and rolls across, and cannot jump the empty gap (test_box.cpp).
horizon: 500
midlane: 10.0              # centre of the gap
length: 18.0               # goal at (0, 18)
gap_length: 2.1            # > the box's y-z diagonal (1.84): it cannot wedge
gap_depth: 1.3             # = box_height
passage_width: 2.4
chute_start: 4.0           # the walls start here and guide the box (a pushed free box yaws away)
box_width: 2.2
box_length: 1.3
box_height: 1.3
box_x: 0.0
box_y: 6.0
box_mass: 0.5
box_friction: 1.0          # MuJoCo uses the larger of box and floor (1.0) friction
box_bonus: 10.0            # dense reward when the box drops into the gap
goal_bonus: 20.0
