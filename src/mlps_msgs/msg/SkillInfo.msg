string name
# Index of the skill in the library (the discrete action k).
uint32 k
# "parameterized" or "discrete"
string kind
uint32 z_dim
float64[] z_lower
float64[] z_upper
# Default duration T in low-level steps.
uint32 duration
# A call runs on past its subtask's end to its duration (the skill server's run_to_duration):
# a caller that ends calls at their subtask's end must not end this skill's.
bool run_to_duration
