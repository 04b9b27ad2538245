# MLPS+HPS on goal_smooth, the paper's smoothly changing subtasks (App., "Experimental results for
# smoothly changing subtasks"): 5 doorways whose door x moves linearly from 7.5 to 3.5
# (config/families/goal_smooth.yaml), over the shipped MLPS goal skill alone, so HPS chooses only
# each call's z. The agent and its settings are point_10b3c/base.yaml's, one call per barrier as
# the paper's course. Both goal skills solve it within 1000 calls (a 5000-call pilot, seed 0), so
# the budget is 2000 calls with an evaluation of 10 episodes every 100: the comparison is how
# fast, as the paper's learning curves.
# docs/experiments/hps_goal_smooth.sh runs it over each goal skill (skills.goal.artifact).
# Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: goal_smooth
  family_config: ../../families/goal_smooth.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 5
agent:
  algorithm: hps
  state_mean: [0.0, 50.0, 2.5]
  state_std: [5.0, 50.0, 2.5]
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 2000
  start_steps: 256
  eval_every: 100
  eval_episodes: 10
  checkpoint_every: 500
