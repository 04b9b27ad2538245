# ant (gym-style, models/ant.xml): 8 hinges, gear 150, RK4, timestep 0.01.
# Read by mlps_sim::AntRobot::create (include/mlps_sim/robots/ant.h).
reset_noise_qpos: 0.1    # qpos + U(-n, n)
reset_noise_qvel: 0.1    # qvel + n * N(0, 1)
healthy_z_min: 0.2       # healthy while the torso z is in [min, max] (floors are at z = 0)
healthy_z_max: 1.0
frame_skip: 5            # control dt 0.05 s
floor_plane: true        # corridor floors collide as one plane wherever solid under the ant, boxes
                         # near gaps and edges (collision_culling.h): the course at near-plane
                         # speed; false: the floor boxes always (docs/experiments/ant_tier.md)
merge_static_boxes: true # abutting walls and floor boxes of a course as one box each (merged_boxes.h):
                         # fewer geoms in MuJoCo's pair loop, the same surfaces; false: as built
