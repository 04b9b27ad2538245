# MLPS skill Goal(z in R^2) for the point robot on the goal (doorway) family.
# Train:  mlps_train --config config/skills/point_goal.yaml --out runs/point_goal [--profile fast]
# Every key of the `mlps` section is documented here; the other skill configs use the same keys.
robot: point              # mlps_sim robot registry name
family: goal              # mlps_sim task family registry name
name: goal                # skill name in the artifact (default: the family)
# duration: 400           # default skill duration T in the artifact (default: the family horizon)
robot_config: ../robots/point.yaml   # robot section: inline map, or a YAML file path (relative to here)
family_config: ../families/goal.yaml # family section (inline map or file)
# profile: fast           # apply a profile by default (the CLI's --profile overrides; "none" = off)

mlps:
  # --- the paper's values (Table 1 and App. A.1, Ant-goal) ---
  train_tasks: 100        # number of meta-training tasks, sampled once from the family
  alpha: 10               # weight of the bilinear InfoNCE loss
  beta: 1                 # weight of the DTW smoothness loss; 0 = OPML (the paper's baseline)
  kappa: 0.5              # scale of the DTW distance in the smoothness loss
  meta_batch: 16          # tasks per gradient step
  embedding_batch: 100    # context transitions per task fed to the encoder
  encoder_hidden: [400, 400, 400]  # context encoder MLP
  hidden: [300, 300]      # actor, twin Q and V MLPs
  lr: 3.0e-4              # Adam learning rate of every network
  kl_weight: 0.1          # weight of KL(posterior || N(0, I)) in the encoder loss
  latent_dim: 2           # z dimension; 0 = discrete skill (plain SAC, no encoder)
  encoder_dims: [x, y]    # observation-layout entries the encoder sees (state part of context)
  policy_dims: [x, y, proprio, coins]  # entries the actor and critics see (default: all).
                          # Barrier-local only: y_course and barriers count along a course, so
                          # a skill that read them would see unseen values from barrier 2 on
                          # (the first MLPS+HPS runs stalled at barrier 2 for this reason)
  # --- ours / PEARL's defaults ---
  # task_sampling: uniform  # training tasks: uniform (independent draws, the paper's) or
                          # stratified (a Latin hypercube: each hidden parameter's range cut
                          # into train_tasks strata, one task in each). Meta-test tasks are
                          # always uniform. Fast profile, 300 iterations, seed 0, `mlps_eval
                          # --tasks 50`: stratified 0.14 vs uniform 0.64 (one seed each: not
                          # better here; docs/mlps_training.md)
  encoder: product        # product: product of Gaussians + Algorithm 1 (success trajectories);
                          # sequential: temporal conv + soft attention, Algorithm 2 (any pair);
                          # mean: deep-sets mean pooling + head, Algorithm 1 (ours; fast
                          # profile, 300 iterations: meta-test 0.10, no better than product)
  context_next_obs: false # add s'[encoder_dims] to each context transition (PEARL default: off)
  context_obs_delta: true # add s'[encoder_dims] - s[encoder_dims]: the encoder sees x, y only
                          # (the paper) and the reward is progress toward the door, so the
                          # displacement the reward measures must be in the context
  context_step_scale: own # per-step columns (reward, s' - s) scaled by their own std (0.13)
                          # instead of the floor of 1 (with the floor the reward reached the
                          # encoder at 0.13 and the step, as s' next to s, at 0.03-0.04 of the
                          # positions' unit scale). Fast profile, 300 iterations, seed 0,
                          # `mlps_eval --tasks 50`: meta-test 0.64 (own) vs 0.08 (floor, s' in
                          # place of s' - s: the previous shipped goal skill)
  context_clip: 5         # normalised context columns clamped to +-5 (the door and goal bonuses
                          # would be 100+ stds of the per-step reward)
  obs_std_floor: 1.0      # floor of the input normalisers' stds (observation units; default 1,
                          # for metre-scale courses; the table-top coffee skills use less)
  seq_channels: 64        # sequential encoder: channels
  seq_layers: 4           # sequential encoder: causal dilated conv layers (dilation 1, 2, 4, ..)
  seq_length: 64          # sequential encoder: trajectories resampled to this many steps
  dtw_dims: [x, y]        # layout entries compared by DTW (default: encoder_dims)
  dtw_length: 50          # trajectories resampled to this many steps before DTW (0 = raw)
  dtw_normalization: mean # mean: DTW / (n + m), an average per-step distance; sum: raw DTW
  encoder_tau: 0.005      # EMA rate of the target encoder
  discount: 0.99          # SAC discount
  tau: 0.005              # EMA rate of the target V
  reward_scale: 20        # fixed reward scale (entropy weight = 1 / reward_scale). PEARL: 5 for
                          # its MuJoCo tasks, 100 for its point robot; the paper gives none for
                          # MLPS. Fast profile, 80 iterations: 5 -> meta-test 0.0-0.3 and an
                          # actor that stays near-uniform (log pi ~ -1.1), 50 -> z collapses
                          # (posterior var 0.01), 20 -> 0.3 (docs/mlps_training.md)
  # action_scale: 1.0     # the env receives action_scale * the policy's tanh action (in (0, 1]);
                          # the box skill uses 0.75: at full force the robot lifts the box over
                          # the gap (docs/mlps_training.md). Stored in the artifact's weights.
  policy_mean_reg: 1.0e-3 # actor pre-tanh mean L2 (rlkit/PEARL)
  policy_std_reg: 1.0e-3  # actor log-std L2 (rlkit/PEARL)
  batch_size: 256         # RL transitions per task in each gradient step
  iterations: 500         # outer iterations (collection + training)
  initial_steps: 2000     # per training task, before training, z from the prior
  tasks_per_iteration: 5  # tasks collected in each iteration
  steps_prior: 400        # per collected task: z from the prior (encoder + RL buffers)
  steps_posterior: 0      # z from the posterior (encoder + RL buffers)
  steps_extra_posterior: 600  # z from the posterior (RL buffer only)
  train_steps: 2000       # gradient steps per iteration
  replay_capacity: 50000  # RL transitions kept per task (ring, ~90 B each); the encoder
                          # buffer holds one collection (it is cleared before each). Allocated
                          # up front: a replay larger than MemAvailable is refused at start
  checkpoint_every: 10    # iterations between checkpoints (0 = only at the end)
  threads: 1              # 1 or 2: each gradient step on two threads, each computing half the
                          # batch's gradients, summed, one optimizer step (the same math; float
                          # rounding differs, deterministic per seed). mlps_train --threads 2.
                          # May change on resume. docs/mlps_training.md "Training on two cores"
  seed: 0                 # everything (tasks, init, sampling) follows from it
  meta_test:
    tasks: 20             # test tasks from the training distribution (0 = the training tasks)
    context_episodes: 2   # episodes of context: the first from the prior, then posterior samples
    every: 10             # iterations between periodic meta-tests (0 = only at the end)
    deterministic: true   # mean actions in meta-test episodes
  bounds:
    percent: 95           # t of the t% central range of the collected z, in [90, 100)
    repeats: 3            # meta-tests over all training tasks to collect z
  # Not the paper's (off by default): scripted episodes seeded into each training task's RL
  # replay before training, for a reward whose local optimum exploration does not leave at the
  # budget (the coffee skills: docs/experiments/coffee_skills.md). The encoder, the smoothness
  # loss and the meta-tests never see them; mlps_train writes demonstrations.txt.
  demonstrations:
    episodes: 0           # per training task (0: none)
    action_noise: 0.2     # std of the Gaussian added to each scripted action ([-1, 1] units)
    task_params: []       # the controller's z: these entries of the task's hidden parameters
    # controller: {name: demo, kind: scripted, controller: coffee_push, center: [0, 0], half_range: [1, 1]}

profiles:
  # Sized for two shared cores: trains in minutes, same algorithm.
  fast:
    train_tasks: 16
    meta_batch: 8
    embedding_batch: 64
    encoder_hidden: [64, 64, 64]
    hidden: [64, 64]
    batch_size: 128
    iterations: 80
    initial_steps: 300
    tasks_per_iteration: 2
    steps_prior: 150
    steps_extra_posterior: 150
    train_steps: 300
    replay_capacity: 20000
    meta_test: {tasks: 10, every: 10}
    bounds: {repeats: 2}
