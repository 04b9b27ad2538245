# Ablation: HPS with epsilon-greedy discrete exploration instead of gumbel-softmax.
base: base.yaml
agent:
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.05
  epsilon_decay_steps: 1000
