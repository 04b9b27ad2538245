# coffee_button for chaining after a push (not MetaWorld's start, ours): half of the episodes
# start with the hand holding the mug under the spout, fingers closed on it, where a push leaves
# it in make-coffee; the other half from hand_home as coffee_button.yaml. Why: the button trained
# from hand_home alone presses on 3 of 81 z from there and mostly knocks the mug off the table
# (docs/experiments/coffee_skills.md, "Why the extra call"). Test CoffeeFamilies.HoldMug*.
base: coffee_button.yaml
hold_mug_fraction: 0.5
# Those starts lift the held mug by 0-3 cm first: the learned push ends with the mug carried
# 1.6 cm off the table (hps_probe after a push), and a button trained only from a mug standing
# on the table tips 61 of 81 grid z over when it lets go of it there.
hold_mug_lift: [0.0, 0.03]
# A mug tipped over (more than 45 degrees from upright) ends the episode, as in make_coffee,
# where it spills the coffee: letting go of the mug must leave it standing.
max_mug_tilt_deg: 45.0
