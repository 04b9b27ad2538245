# Baseline HyAR (TD3 in a learned latent action space) on make-coffee over the learned coffee
# skills. Runs: docs/experiments/hps_make_coffee_learned.sh.
base: base.yaml
agent:
  algorithm: hyar
  discrete_update: ~
  discrete_entropy: ~
  vae_pretrain_steps: 2000
  central_range: 96.0
