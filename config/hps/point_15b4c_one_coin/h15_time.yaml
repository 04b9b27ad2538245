# h15.yaml with the number of calls made so far (`decisions`) in the high-level state. With
# 15-call training episodes that end as a terminal state, the value of a state depends on how many
# calls are left; without `decisions` the state cannot say so, and the critic averages over them
# (the h15 runs still spent a second call on some barriers). Time in the state is the standard
# remedy for a fixed horizon (Pardo et al., 'Time Limits in Reinforcement Learning', ICML 2018);
# the paper's state has none. Results: docs/experiments/hps_15b4c.md.
base: h15.yaml
tpamdp:
  state: [x, y_course, barriers, decisions]
agent:
  state_mean: [0.0, 150.0, 7.5, 7.5]
  state_std: [5.0, 150.0, 7.5, 7.5]
