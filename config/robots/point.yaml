# point robot (the fast tier): a sphere with x/y force actuation and a passive z slide.
# Read by mlps_sim::PointRobot::create (include/mlps_sim/robots/point.h).
reset_noise: 0.1         # start x, y + U(-n, n)
