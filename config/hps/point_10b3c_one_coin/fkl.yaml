# base.yaml with pi_d fitted by the forward KL (agent.discrete_loss: forward_kl): the MLPS+HPS vs
# OPML+HPS comparison without the reverse KL's saturated pi_d (OPML+HPS seeds 4 and 5 of opml.yaml
# call bridge at the last barrier, a gather, with pi_d(gather) 0 where the critic rates gather 418
# and bridge 4: hps_trace). Results: docs/experiments/hps_10b3c.md.
base: base.yaml
agent:
  discrete_loss: forward_kl
