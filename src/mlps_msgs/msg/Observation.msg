# The simulator's observation. header.stamp is sim time (monotonic across resets).
Header header
# Episode counter (increments at every reset) and step within the episode.
uint64 episode
uint32 step
float64[] data
# Named layout so consumers pick dims by name (x, y, proprio, coins, ...).
LayoutEntry[] layout
