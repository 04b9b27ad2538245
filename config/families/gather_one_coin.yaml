# gather_one_coin: as gather, but only the first coin's x is hidden; the second stays at coin2_x.
# Read by mlps_sim::GatherFamily::createOneCoin.
horizon: 400
coin_range: [-4.5, 4.5]    # hidden coin1_x ~ U(range)
coin2_x: 0.0
midlane: 8.0
length: 16.0
coin1_y: 5.0
coin2_y: 11.0
coin_radius: 1.0
coin_bonus: 10.0
goal_bonus: 20.0
