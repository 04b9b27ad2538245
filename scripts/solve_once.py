#!/usr/bin/env python3
"""Sends one Solve goal to a running hps_node (roslaunch mlps_bringup solve.launch) and prints its
result: `solve: success True, return 150.0 in 10 decisions (530 low-level steps)`; exit 0 on
success. Waits (wall clock) up to --wait s for the server.
  python3 scripts/solve_once.py                 # after solve.launch headless:=false: watch in rviz
  python3 scripts/solve_once.py --no-reset --max-decisions 3"""
import argparse
import sys
import time

import actionlib
import rospy
from mlps_msgs.msg import SolveAction, SolveGoal


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--server", default="/hps_node/solve", help="Solve action (default %(default)s)")
    p.add_argument("--no-reset", action="store_true", help="go on from the current state")
    p.add_argument("--max-decisions", type=int, default=0, help="0: hps_node's max_decisions")
    p.add_argument("--wait", type=float, default=120.0, help="wall s to wait for the server")
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("solve_once", anonymous=True, disable_signals=True)
    client = actionlib.SimpleActionClient(args.server, SolveAction)
    # Wall clock: with /use_sim_time, sim time stands still until someone steps the simulator.
    deadline = time.monotonic() + args.wait
    while not client.wait_for_server(rospy.Duration(0.5)):
        if time.monotonic() > deadline:
            print("solve_once: no action server %s after %.0f s" % (args.server, args.wait),
                  file=sys.stderr)
            return 2
    client.send_goal(SolveGoal(reset=not args.no_reset, max_decisions=args.max_decisions))
    client.wait_for_result()
    r = client.get_result()
    if r is None:
        print("solve: no result (state %d)" % client.get_state())
        return 1
    print("solve: success %s, return %.1f in %d decisions (%d low-level steps)"
          % (r.success, r.total_return, r.steps, r.low_level_steps))
    return 0 if r.success else 1


if __name__ == "__main__":
    sys.exit(main())
