# The simulator's observation. header.stamp is sim time (monotonic across resets).
Header header
# Episode counter (increments at every reset) and step within the episode.
uint64 episode
uint32 step
float64[] data
# Named layout so consumers pick dims by name (x, y, proprio, coins, ...).
LayoutEntry[] layout
# Outcome of the step that led here (reward 0 and done false right after a reset), so that a
# lockstep peer needs only this topic. reason: "" while running; success, timeout, fell, ...
float64 reward
bool done
bool success
# The step ended the current subtask (a course barrier passed, a make-coffee stage done): what
# a skill call ends on (SUCCEEDED) before the episode does.
bool subtask_done
string reason
