# One environment step, published by sim_node for recording and training.
Header header
string robot
string family
uint64 episode
uint32 task_id
uint32 step
float64[] obs
float64[] action
float64 reward
float64[] next_obs
bool done
bool success
# Why the episode ended ("" while running): success, timeout, fell, unhealthy, unstable, ...
string reason
