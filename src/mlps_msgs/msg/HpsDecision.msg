# One high-level decision of hps_node and how its skill call ended.
Header header
uint64 episode            # sim_node's episode counter when the decision was taken
uint32 step               # decision index within the solve (0-based)
float64[] state           # the high-level state it was taken in
uint32 k
string skill
float64[] z_unit          # the policy's output in [-1, 1]^z_dim
float64[] z               # mapped into skill k's bounds (what the skill server received)
float64 q                 # the critic's value of (s, k, z)
# How the call ended: an ExecuteSkillResult outcome, or NO_RESULT when the skill server did not
# answer within hps_node's skill_timeout (or could not be reached).
uint8 NO_RESULT=255
uint8 outcome
string outcome_name
string message
bool subtask_done         # the call ended at its subtask's end (hps_node canceled it, or the server ended it there)
float64 reward            # sum of the env's rewards over the call
uint32 low_level_steps
bool done                 # the episode ended during the call
bool success
string reason             # the env's reason ("" while running), or "decisions" (horizon)
