# HPS on make-coffee over the scripted coffee skills (mlps_skills/runtime/scripted/coffee.h): the
# high-level learner tested alone, before the learned coffee skills exist. make_coffee's seed
# fixes the layout (mug start, push goal -> machine and button, pull target) and the order
# push, button, return, reach, pull; sparse staged reward (+5 per subtask, +100 when the coffee
# is made); the state carries the subtask one-hot (the paper's subtask label). The skills map
# z in [-1, 1]^2 onto their family's range, so the oracle (test CoffeeOracle.*) knows the right
# z. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: gripper
  family: make_coffee
  family_config: ../../families/make_coffee.yaml
skills:
  - {name: push, kind: scripted, controller: coffee_push, duration: 500}
  - {name: button, kind: scripted, controller: coffee_button, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
tpamdp:
  # `decisions` (calls made so far) makes the state Markov under the 5-call terminal horizon:
  # without it a wasted call led back to the same state, and the critic valued it like the
  # right call (Q 192-211 for every skill at the start, HPS seed 1 of layout 0).
  state: [hand, mug, subtask, subtasks_done, decisions]
  max_decisions: 5
agent:
  algorithm: hps
  # hand, mug (table frame, metres), subtask one-hot (5), subtasks_done, decisions
  state_mean: [0.0, 0.6, 0.15, 0.0, 0.65, 0.035, 0.2, 0.2, 0.2, 0.2, 0.2, 2.5, 2.5]
  state_std: [0.1, 0.15, 0.1, 0.1, 0.1, 0.02, 0.4, 0.4, 0.4, 0.4, 0.4, 2.5, 2.5]
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 10000             # the point course's budget; seed 2 of layout 0 first solved at 4.5k
  start_steps: 256
  eval_every: 500
  eval_episodes: 5
  checkpoint_every: 1000
