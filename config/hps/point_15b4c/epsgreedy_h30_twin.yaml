# epsgreedy_h30.yaml with a twin critic: agent.twin_critic, clipped double Q for the actors and V
# (config/hps/README.md). Results: docs/experiments/hps_15b4c.md.
base: epsgreedy_h30.yaml
agent:
  twin_critic: true
