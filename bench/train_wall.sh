#!/usr/bin/env bash
# How long the shipped results took on this machine, read from the runs' own logs, and the demo:
#   train.<skill>.wall_s  sum of the `seconds` column of docs/results/skills/<skill>/metrics.csv
#                         (mlps_train's per-iteration wall time; the shipped fast-profile runs);
#                         train.gather_<run>.wall_s the gather variants of docs/results/gather_tasks/
#   train.hps.wall_s      mean wall time of the HPS 10b-3c runs (docs/results/
#                         hps_10b3c_comparisons/hps_s*_wall.txt, written by
#                         scripts/run_hps_comparisons.sh); train.<method>.wall_s for the others;
#                         train.learned.<method>.wall_s the same over the MLPS skills
#                         (docs/results/hps_10b3c_learned_comparisons/; learned.epsgreedy_h20
#                         trained the policy `make demo` runs); train.stepscale.<method>.wall_s
#                         over the skills with the step-scaled goal encoder
#                         (docs/results/hps_10b3c_learned_stepscale/ and, for the 10k-call
#                         comparisons, docs/results/hps_10b3c_learned_stepscale_cmp/);
#                         train.goal600.<method>.wall_s over the 600-iteration goal skill
#                         (docs/results/hps_10b3c_goal600/ and hps_10b3c_goal600_cmp/);
#                         train.onecoin[_gather1c[_goal600]|15[_boxgentle[_60k|_time[_60k]|_idle5[_60k]]]].<method>.wall_s on
#                         the one-coin courses (60k: the wall time of the extension from 30k;
#                         onecoin_fkl[_goal_b5], onecoin_gather1c_goal_b5, onecoin_pdqn_90k: the
#                         forward KL, the beta-5 goal skill, P-DQN's extension from 30k to 90k)
#   train.gripper.<run>.wall_s, train.ant.<run>.wall_s  the same sum for the coffee skill runs
#                         (docs/results/coffee_*/) and the Ant runs (docs/results/ant_*/), shipped
#                         or not, stopped ones for what they ran: the next runs are planned from them;
#                         train.coffee<L>.<method>.wall_s the make-coffee HPS runs over the scripted
#                         coffee skills on layout L (docs/results/hps_make_coffee_scripted/layout<L>/);
#                         train.coffee<L>_learned.<method>.wall_s over the learned push and chain
#                         button (docs/results/hps_make_coffee_pilot_chain/layout<L>/);
#                         train.coffee<L>_learned_rr.<method>.wall_s HPS and the baselines over the
#                         learned push, button, return and reach (docs/results/hps_make_coffee_learned/)
#   demo.wall_s           one `scripts/demo.sh` (roscore, sim_node, skill_server, hps_node
#                         solving 10b-3c through ROS over the MLPS skills), timed here
# The training figures come from runs on a shared, loaded machine: compare them with each other,
# not across machines. Needs a sourced devel/setup.bash for the demo.
set -uo pipefail
cd "$(dirname "$0")/.."
for m in docs/results/skills/*/metrics.csv docs/results/gather_tasks/*/metrics.csv \
         docs/results/coffee_*/metrics.csv docs/results/ant_*/metrics.csv; do
  [ -f "$m" ] || continue
  s=$(basename "$(dirname "$m")")
  case "$m" in
    */gather_tasks/*) s=gather_$s ;;  # the gather variants (not shipped)
    */coffee_*) s=gripper.$s ;;
    */ant_*) s=ant.$s ;;
  esac
  awk -F, -v s="$s" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "seconds") c = i; next }
       c { t += $c } END { if (c) printf "BENCH train.%s.wall_s %.0f s\n", s, t }' "$m"
done
# hps_wall DIR PREFIX: one line per method of DIR/<method>_s<seed>_wall.txt (mean over seeds).
hps_wall() {
  for method in $(ls "$1"/*_wall.txt 2>/dev/null | sed -E 's|.*/(.+)_s[0-9]+_wall.txt|\1|' | sort -u); do
    cat "$1/$method"_s*_wall.txt |
      awk -v m="$2$method" '{ t += $2; n++ } END { printf "BENCH train.%s.wall_s %.0f s\n", m, t / n }'
  done
}
hps_wall docs/results/hps_10b3c_comparisons ""
hps_wall docs/results/hps_10b3c_learned_comparisons "learned."  # over the MLPS skills
hps_wall docs/results/hps_10b3c_learned_stepscale "stepscale."  # over the retrained goal skill
hps_wall docs/results/hps_10b3c_learned_stepscale_cmp "stepscale."
hps_wall docs/results/hps_10b3c_goal600 "goal600."  # over the 600-iteration goal skill
hps_wall docs/results/hps_10b3c_goal600_cmp "goal600."
hps_wall docs/results/hps_10b3c_one_coin_learned_comparisons "onecoin."  # the paper's one-coin course
hps_wall docs/results/hps_10b3c_one_coin_gather1c "onecoin_gather1c."    # over the gather-one-coin skill
hps_wall docs/results/hps_10b3c_one_coin_gather1c_goal600 "onecoin_gather1c_goal600."  # and goal_600 / goal_opml_600
hps_wall docs/results/hps_10b3c_one_coin_forward_kl "onecoin_fkl."  # pi_d fitted by the forward KL
hps_wall docs/results/hps_10b3c_one_coin_forward_kl_goal_b5 "onecoin_fkl_goal_b5."  # over goal_b5 (section 5)
hps_wall docs/results/hps_10b3c_one_coin_gather1c_goal_b5 "onecoin_gather1c_goal_b5."  # the same, reverse KL
hps_wall docs/results/hps_10b3c_one_coin_pdqn_90k "onecoin_pdqn_90k."  # P-DQN, the extension 30k -> 90k
hps_wall docs/results/hps_15b4c_one_coin_learned_comparisons "onecoin15."
hps_wall docs/results/hps_15b4c_one_coin_box_gentle "onecoin15_boxgentle."          # box at 3/4 force
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_60k "onecoin15_boxgentle_60k."  # the same to 60k calls
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_time "onecoin15_boxgentle_time."  # calls made in the state
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_time_60k "onecoin15_boxgentle_time_60k."  # the same, 30k -> 60k
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle5 "onecoin15_boxgentle_idle5."  # idle-call penalty 5
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle5_60k "onecoin15_boxgentle_idle5_60k."  # the same, 30k -> 60k
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle5_90k "onecoin15_boxgentle_idle5_90k."  # the same, 60k -> 90k
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle5_box500 "onecoin15_boxgentle_idle5_box500."  # the same with 500-step box calls (beside CI)
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle5_box500_60k "onecoin15_boxgentle_idle5_box500_60k."  # the same, 30k -> 60k
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle15 "onecoin15_boxgentle_idle15."  # idle-call penalty 15
hps_wall docs/results/hps_15b4c_one_coin_box_gentle_idle15_60k "onecoin15_boxgentle_idle15_60k."  # the same, 30k -> 60k
for l in docs/results/hps_make_coffee_scripted/layout*; do
  [ -d "$l" ] && hps_wall "$l" "coffee${l##*layout}."  # make-coffee over the scripted skills
done
for l in docs/results/hps_make_coffee_pilot_chain/layout*; do
  [ -d "$l" ] && hps_wall "$l" "coffee${l##*layout}_learned."  # over the learned push and chain button
done
for l in docs/results/hps_make_coffee_pilot_push_to_duration/layout*; do
  [ -d "$l" ] && hps_wall "$l" "coffee${l##*layout}_push_to_duration."  # the push run to its duration
done
for l in docs/results/hps_make_coffee_learned/layout*; do
  [ -d "$l" ] && hps_wall "$l" "coffee${l##*layout}_learned_rr."  # with the learned return, reach
done
start=$(date +%s.%N)
if bash scripts/demo.sh > /dev/null 2>&1; then
  awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "BENCH demo.wall_s %.1f s\n", b - a }'
else
  echo "bench: scripts/demo.sh failed" >&2
  exit 1
fi
