#!/usr/bin/env python3
"""Calls one skill through mlps_skills.client, prints feedback, optionally cancels:
    rosrun mlps_skills skill_client.py door 0.4
    rosrun mlps_skills skill_client.py door -0.9 --cancel-after 3
    rosrun mlps_skills skill_client.py --k 1 0.2 0.3          (by index, via /skills/execute)
Exits 0 when the skill succeeded; prints the typed outcome otherwise.
"""
import argparse
import sys

import rospy
from mlps_skills.client import Outcome, SkillClient


def main():
    p = argparse.ArgumentParser()
    p.add_argument("skill", nargs="?", help="skill name (omit with --k)")
    p.add_argument("z", nargs="*", type=float)
    p.add_argument("--k", type=int, default=None, help="skill index instead of a name")
    p.add_argument("--action-ns", default="/skills")
    p.add_argument("--max-steps", type=int, default=0)
    p.add_argument("--timeout", type=float, default=60.0, help="wall-clock seconds for the call")
    p.add_argument("--cancel-after", type=int, default=-1, help="cancel after N feedbacks")
    args = p.parse_args(rospy.myargv()[1:])
    if args.k is not None and args.skill is not None:
        args.z.insert(0, float(args.skill))  # with --k the first number is part of z
        args.skill = None
    rospy.init_node("skill_client_example", anonymous=True)
    skills = SkillClient(action_ns=args.action_ns, connect_timeout=10.0)
    handle = [None]
    count = [0]

    def on_feedback(f):
        print("feedback: step %d, return %.3f" % (f.step, f.return_so_far))
        count[0] += 1
        if count[0] == args.cancel_after and handle[0] is not None:
            print("canceling")
            handle[0].cancel()

    handle[0] = skills.send(args.skill, args.z, args.k, args.max_steps, args.timeout, on_feedback)
    if handle[0] is None:
        sys.exit("no action server under %s within 10 s" % args.action_ns)
    r = handle[0].wait()
    print("outcome %s: %s (steps %d, return %.3f, %.2f s)" % (
        r.outcome.name, r.message, r.steps, r.total_return, r.wall_s))
    sys.exit(0 if r.outcome is Outcome.SUCCEEDED else 1)


if __name__ == "__main__":
    main()
