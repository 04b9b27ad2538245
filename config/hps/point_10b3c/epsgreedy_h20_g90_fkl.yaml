# epsgreedy_h20_g90.yaml with pi_d fitted by the forward KL (agent.discrete_loss: forward_kl).
# With the reverse KL 3 of 6 seeds' final policies solve it and the other three call bridge at
# the last barrier, a gather, as the saturated-pi_d runs of 15b-4c did (docs/experiments/hps_10b3c.md).
base: epsgreedy_h20_g90.yaml
agent:
  discrete_loss: forward_kl
