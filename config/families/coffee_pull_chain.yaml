# coffee_pull for chaining after a reach (not MetaWorld's start, ours): half of the episodes
# start with the hand where the learned reach leaves it in make-coffee, fingers open, 3.3-4.8 cm
# above the mug centre and within 2.6 cm of its axis (artifacts/gripper/reach on 10 tasks of its
# family: `mlps_eval --artifact artifacts/gripper/reach --tasks 10 --seed 2 --trace T.csv`, the
# first step within hand_success of the mug); the other half 12 cm above it as coffee_pull.yaml.
# Why: the pull trained from above_mug alone misses after the learned reach in make-coffee
# (docs/experiments/hps_make_coffee_learned.md), though a start there proved not to be the
# failure (docs/experiments/coffee_chain_probe.sh). Test CoffeeFamilies.NearMug*.
base: coffee_pull.yaml
near_mug_fraction: 0.5
near_mug_height: [0.033, 0.048]
near_mug_offset: 0.025
