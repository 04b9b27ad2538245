# opml.yaml with pi_d fitted by the forward KL, as fkl.yaml. Results: docs/experiments/hps_10b3c.md.
base: opml.yaml
agent:
  discrete_loss: forward_kl
