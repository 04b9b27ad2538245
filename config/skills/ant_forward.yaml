# Plain SAC of this codebase on Ant forward locomotion (the `forward` family: gym Ant-v4's
# reward), the sanity anchor of the Ant tier: its return at 100k / 300k / 1M env steps is held
# against the published SAC curve (about 4600 at 1M steps), so that a later Ant-skill failure is
# not a broken SAC. latent_dim 0 = a discrete skill: no encoder, no InfoNCE, no smoothness.
# Network sizes are the paper's (2 x 300, Table 1); one env step per gradient step, batch 256,
# lr 3e-4, discount 0.99 and reward scale 5 (the SAC paper's Ant value) as the SAC benchmarks.
# Every key of the `mlps` section is documented in config/skills/point_goal.yaml.
# Train:  mlps_train --config config/skills/ant_forward.yaml --out runs/ant_forward [--resume]
robot: ant
family: forward
name: forward
robot_config: ../robots/ant.yaml
family_config: ../families/forward.yaml

mlps:
  latent_dim: 0
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  encoder_dims: []
  hidden: [300, 300]
  lr: 3.0e-4
  discount: 0.99
  reward_scale: 5
  batch_size: 256
  iterations: 1000        # x 1000 env steps = 1M env steps
  initial_steps: 10000
  steps_prior: 1000       # one episode (or more, if it falls) per iteration
  train_steps: 1000       # one gradient step per env step
  replay_capacity: 1000000
  checkpoint_every: 10    # about every 10k env steps
  meta_test: {tasks: 5, context_episodes: 1, every: 10, deterministic: true}  # 5 evaluation episodes
