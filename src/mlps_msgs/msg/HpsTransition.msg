# One high-level transition (s, k, z, r, s', terminal) as the HPS replay stores it; published by
# hps_node when recording, for a trainer that consumes them.
Header header
string algorithm          # the agent that acted (hps, pdqn, hyar)
uint64 episode
uint32 step               # decision index within the episode
float64[] state
uint32 k
float64[] z_stored        # the agent's replay vector (HPS: unit z padded to max z_dim)
float64 reward            # sum of the env's rewards over the call
float64[] next_state
bool terminal             # a true end (no bootstrap); false for horizon cuts
bool done                 # the episode ended here (terminal or cut)
bool success
