# opml.yaml with pi_d fitted by the forward KL, as fkl.yaml. Results: docs/RESULTS.md section 3.
base: opml.yaml
agent:
  discrete_loss: forward_kl
