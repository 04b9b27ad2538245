# coffee_push with the goal in the observation (`goal`, 3): the task a goal-conditioned SAC can
# solve without inferring anything, the learnability check of the push (config/skills/
# coffee_push_goal_sac.yaml). Everything else is coffee_push.yaml's.
base: coffee_push.yaml
observe_goal: true
