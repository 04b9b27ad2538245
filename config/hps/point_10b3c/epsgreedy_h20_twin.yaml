# epsgreedy_h20.yaml with a twin critic: agent.twin_critic, clipped double Q for the actors and V
# (config/hps/README.md). Results: docs/experiments/hps_10b3c.md.
base: epsgreedy_h20.yaml
agent:
  twin_critic: true
