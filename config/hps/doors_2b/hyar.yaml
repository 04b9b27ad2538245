# Baseline: HyAR-TD3 (latent action VAE pre-trained 2000 steps) on the 2-door point course.
base: base.yaml
agent:
  algorithm: hyar
  vae_pretrain_steps: 2000
  central_range: 96.0
