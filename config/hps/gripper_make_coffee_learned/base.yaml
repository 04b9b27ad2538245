# HPS on make-coffee over learned coffee skills: the push-to-duration pilot
# (../gripper_make_coffee/pilot_push_to_duration_button_chain.yaml: the pilot push run to its
# duration, the chain button) with the learned discrete return and reach (artifacts/gripper/return,
# artifacts/gripper/reach) in place of the scripted ones; only the pull stays scripted (no learned
# pull meets its target yet). The HPS settings are the scripted experiment's, unchanged. The files
# beside it are the baselines on the same skills, budget and episodes
# (docs/experiments/hps_make_coffee_learned.sh runs them; layout = make_coffee's seed, --set
# env.family_config.seed=L).
base: ../gripper_make_coffee/pilot_push_to_duration_button_chain.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: learned, artifact: ../../../artifacts/gripper/return, duration: 500}
  - {name: reach, kind: learned, artifact: ../../../artifacts/gripper/reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
