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
# The collection phase that produced it, as the collector told sim_node (SetTask / ResetEnv
# `phase`): trainer_node keeps extra-posterior transitions out of its encoder buffer and starts
# a fresh context at each new visit, as mlps_train does. PHASE_UNKNOWN: not from a collector.
uint8 PHASE_UNKNOWN=0
uint8 PHASE_PRIOR=1
uint8 PHASE_POSTERIOR=2
uint8 PHASE_EXTRA_POSTERIOR=3
uint8 phase
# sim_node's count of set_task calls: the transitions of one task visit share it.
uint32 visit
