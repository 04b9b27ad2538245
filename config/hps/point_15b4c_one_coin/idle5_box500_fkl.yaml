# idle5_box500.yaml with pi_d fitted by the forward KL (agent.discrete_loss: forward_kl). With the
# reverse KL of discrete SAC, pi_d saturated on a wrong skill at one barrier (probability 1e-41 on
# the skill the critic rated 113 higher, hps_trace) and stayed there from 30k to 60k calls; the
# reverse KL's gradient on a logit is pi_d(k) times its advantage, the forward KL's pi_d - target.
# Over the gather-one-coin and gentle box skills: point_15b4c_one_coin_gentle/base.yaml.
# Results: docs/experiments/hps_15b4c.md.
base: idle5_box500.yaml
agent:
  discrete_loss: forward_kl
