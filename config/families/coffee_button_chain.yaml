# coffee_button for chaining after a push (not MetaWorld's start, ours): half of the episodes
# start with the hand holding the mug under the spout, fingers closed on it, where a push leaves
# it in make-coffee; the other half from hand_home as coffee_button.yaml. Why: the button trained
# from hand_home alone presses on 3 of 81 z from there and mostly knocks the mug off the table
# (docs/experiments/coffee_skills.md, "Why the extra call"). Test CoffeeFamilies.HoldMug*.
base: coffee_button.yaml
hold_mug_fraction: 0.5
# hold_mug_lift: [0.0, 0.03] lifts the held mug first, as the learned push leaves it (1.6 cm);
# tried, not kept: 0.71 on the family's held-out tasks and 6 of 81 grid z after a push, against
# 0.97 and 4 without (docs/experiments/coffee_skills.md).
# A mug tipped over (more than 45 degrees from upright) ends the episode, as in make_coffee,
# where it spills the coffee: letting go of the mug must leave it standing.
max_mug_tilt_deg: 45.0
