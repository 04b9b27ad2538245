# base.yaml on the 2-barrier course (goal then bridge), its dense reward (an episode: only the env
# horizon, 800 primitive steps), 200k steps.
base: base.yaml
env:
  family_config: ../../families/course_2b_dense.yaml
train:
  steps: 200000
