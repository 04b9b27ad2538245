# Baseline MLPS+HyAR's algorithm (TD3 in a learned latent action space).
# Runs: scripts/run_hps_comparisons.sh config/hps/point_10b3c_scripted.
base: base.yaml
agent:
  algorithm: hyar
  discrete_update: ~
  discrete_entropy: ~
  vae_pretrain_steps: 2000
  central_range: 96.0
