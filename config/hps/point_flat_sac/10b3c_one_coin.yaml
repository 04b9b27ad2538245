# base.yaml on the paper's Ant-mix 10b-3c (gather-one-coin barriers), its dense reward.
base: base.yaml
env:
  family_config: ../../families/course_10b3c_one_coin_dense.yaml
