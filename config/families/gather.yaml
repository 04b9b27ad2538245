# gather (two coins): coins at hidden x positions, gathered in order, then the goal.
# Read by mlps_sim::GatherFamily::createTwoCoins.
horizon: 400
coin_range: [-4.5, 4.5]    # hidden coin1_x, coin2_x ~ U(range)
midlane: 8.0
length: 16.0               # goal at (0, 16)
coin1_y: 5.0
coin2_y: 11.0
coin_radius: 1.0           # gathered within this planar distance
coin_bonus: 10.0
goal_bonus: 20.0
