# Ablation: HPS with HHQN-style two critics (Q(s, k) for pi_d, Q(s, k, z) for pi_c).
base: base.yaml
agent:
  critic: two
