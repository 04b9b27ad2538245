#!/usr/bin/env python3
"""Calls a skill action server with rospy actionlib, prints feedback, optionally cancels:
    python3 src/mlps_skills/examples/skill_client.py /skills/door 0.4
    python3 src/mlps_skills/examples/skill_client.py /skills/door -0.9 --cancel-after 3
"""
import argparse
import sys

import actionlib
import rospy
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult

OUTCOMES = {v: k for k, v in vars(ExecuteSkillResult).items()
            if k.isupper() and isinstance(v, int) and not k.startswith("_")}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("server")
    p.add_argument("z", nargs="*", type=float)
    p.add_argument("--skill", default="", help="skill name (for <ns>/execute)")
    p.add_argument("--k", type=int, default=0, help="skill index (for <ns>/execute)")
    p.add_argument("--max-steps", type=int, default=0)
    p.add_argument("--cancel-after", type=int, default=-1, help="cancel after N feedbacks")
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("skill_client_example", anonymous=True)
    client = actionlib.SimpleActionClient(args.server, ExecuteSkillAction)
    if not client.wait_for_server(rospy.Duration(10)):
        sys.exit("no action server " + args.server)
    count = [0]

    def on_feedback(f):
        print("feedback: step %d, return %.3f" % (f.step, f.return_so_far))
        count[0] += 1
        if count[0] == args.cancel_after:
            print("canceling")
            client.cancel_goal()

    client.send_goal(ExecuteSkillGoal(skill=args.skill, k=args.k, z=args.z, max_steps=args.max_steps),
                     feedback_cb=on_feedback)
    client.wait_for_result(rospy.Duration(120))
    r = client.get_result()
    print("state %s, outcome %s: %s (steps %d, return %.3f)" % (
        actionlib.GoalStatus.to_string(client.get_state()) if hasattr(actionlib.GoalStatus, "to_string")
        else client.get_state(), OUTCOMES.get(r.outcome, "?"), r.message, r.steps, r.total_return))
    sys.exit(0 if r.outcome == ExecuteSkillResult.SUCCEEDED else 1)


if __name__ == "__main__":
    main()
