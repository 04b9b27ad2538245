#!/usr/bin/env python3
"""Drives the HPS training loop through ROS (scripts/train_hps_ros.sh): sends exploring Solve goals
to hps_node one after the other, and whenever hps_trainer_node has written a new <out_dir>/artifact
points hps_node's `artifact` parameter at it and calls ~reload, so the next solves act with the
latest policy (as hps_train's collection does, but a few transitions late). Ends when
hps_trainer_node has left the graph (it exits after its max_transitions) and prints one line:
`driver: N solves (S solved), R reloads, W s`."""
import argparse
import os
import sys
import time

import actionlib
import rosgraph
import rospy
from mlps_msgs.msg import SolveAction, SolveGoal
from std_srvs.srv import Trigger


def node_alive(master, name):
    try:
        master.lookupNode(name)
        return True
    except (rosgraph.MasterError, rosgraph.MasterFailure):
        return False


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out-dir", required=True, help="hps_trainer_node's out_dir")
    p.add_argument("--hps", default="/hps_node", help="hps_node's name (default %(default)s)")
    p.add_argument("--trainer", default="/hps_trainer_node", help="the trainer's node name")
    p.add_argument("--wait", type=float, default=300.0, help="wall s to wait for the graph")
    p.add_argument("--max-solves", type=int, default=1000000, help="stop after this many")
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("hps_ros_driver", disable_signals=True)
    master = rosgraph.Master(rospy.get_name())
    client = actionlib.SimpleActionClient(args.hps + "/solve", SolveAction)
    # Wall clock throughout: with /use_sim_time, sim time stands still between solves.
    deadline = time.monotonic() + args.wait
    while not client.wait_for_server(rospy.Duration(0.5)) or not node_alive(master, args.trainer):
        if time.monotonic() > deadline:
            print("driver: no %s/solve or %s after %.0f s" % (args.hps, args.trainer, args.wait),
                  file=sys.stderr)
            return 2
    reload_srv = rospy.ServiceProxy(args.hps + "/reload", Trigger)
    artifact = os.path.join(args.out_dir, "artifact")
    stamp_file = os.path.join(artifact, "hps.yaml")
    seen, solves, solved, reloads, start = None, 0, 0, 0, time.monotonic()
    while node_alive(master, args.trainer) and solves < args.max_solves:
        client.send_goal(SolveGoal(reset=True, explore=True))
        client.wait_for_result()
        r = client.get_result()
        solves += 1
        solved += 1 if r is not None and r.success else 0
        try:
            stamp = os.stat(stamp_file).st_mtime_ns
        except FileNotFoundError:
            continue
        if stamp != seen:
            seen = stamp
            rospy.set_param(args.hps + "/artifact", artifact)
            res = reload_srv()
            reloads += 1 if res.success else 0
            if not res.success:
                print("driver: reload refused: %s" % res.message, file=sys.stderr)
    print("driver: %d solves (%d solved), %d reloads, %.0f s"
          % (solves, solved, reloads, time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
