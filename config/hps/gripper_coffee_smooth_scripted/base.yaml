# HPS on coffee_smooth (the paper's smoothness task: push and pull the mug, alternately, to 12
# targets moving across the table) over the scripted push and pull (mlps_skills/runtime/scripted/
# coffee.h): the high-level learner tested alone, the ceiling the learned skills are measured
# against. No hidden parameter: the targets are fixed by config/families/coffee_smooth.yaml; the
# state carries the subtask one-hot (push, pull) and the subtasks done. The skills map z in
# [-1, 1]^2 onto their family's range, so the oracle (test CoffeeOracle.*) knows the right z.
# Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: gripper
  family: coffee_smooth
  family_config: ../../families/coffee_smooth.yaml
skills:
  - {name: push, kind: scripted, controller: coffee_push, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
tpamdp:
  # `decisions` makes the state Markov under the 12-call horizon (as in make-coffee).
  state: [hand, mug, subtask, subtasks_done, decisions]
  max_decisions: 12
agent:
  algorithm: hps
  # hand, mug (table frame, metres), subtask one-hot (2), subtasks_done, decisions
  state_mean: [0.0, 0.6, 0.15, 0.0, 0.65, 0.035, 0.5, 0.5, 6.0, 6.0]
  state_std: [0.1, 0.15, 0.1, 0.1, 0.1, 0.02, 0.5, 0.5, 6.0, 6.0]
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 10000             # make-coffee's budget
  start_steps: 256
  eval_every: 500
  eval_episodes: 5
  checkpoint_every: 1000
