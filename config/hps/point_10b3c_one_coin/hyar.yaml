# MLPS+HyAR: the task, skills, budget (30k calls), 20-call training episodes and gamma 0.9 of
# base.yaml, with HyAR (TD3 in a learned latent action space) as the high-level learner.
# Results: docs/experiments/hps_10b3c.md.
base: base.yaml
agent:
  algorithm: hyar
  exploration: ~
  epsilon_start: ~
  epsilon_end: ~
  epsilon_decay_steps: ~
  epsilon_random_z: ~
  discrete_update: ~
  discrete_entropy: ~
  vae_pretrain_steps: 2000
  central_range: 96.0
