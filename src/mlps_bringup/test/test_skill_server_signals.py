#!/usr/bin/env python3
"""rostest (skill_server_signals.test): SIGINT (what roslaunch sends), SIGTERM and the master's
shutdown request (rosnode kill) to skill_server while a goal runs.

Bounds: the client sees the goal end ABORTED with "skill_server shutting down (<why>)" in its
message within 5 s of wall time after the signal; roslaunch respawns the server and the next
way is tested on the new process. Every wait is wall-clock on a condition; the
startup bounds are generous (2 shared cores), the 5 s bound is the behaviour under test."""
import os
import signal
import time
import unittest

import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ResetEnv

from ros_node_util import Goal, node_pid, wait_connected, wait_for
from mlps_skills.client import SimpleActionClient

STARTUP = 60.0   # s: nodes start slowly on a loaded machine
END_BOUND = 5.0  # s of wall time from the signal to the goal's terminal state


class SignalsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skill_server_signals")
        rospy.wait_for_service("/sim/reset", STARTUP)
        cls.reset = rospy.ServiceProxy("/sim/reset", ResetEnv)

    def signal_mid_goal(self, sig, old_pid=None, why=None):
        # A fresh server process (respawned after the previous signal) and a client connected to it.
        pid = wait_for(lambda: node_pid("/skill_server") not in (None, old_pid) and
                       node_pid("/skill_server"), STARTUP)
        self.assertTrue(pid, "no skill_server (other than pid %s) within %g s" % (old_pid, STARTUP))
        client = SimpleActionClient("/skills/door", ExecuteSkillAction)
        self.assertTrue(wait_connected(client, STARTUP), "no /skills/door")
        self.assertTrue(self.reset().success)
        goal = Goal(client, ExecuteSkillGoal(z=[-0.9], max_steps=100000))  # runs long
        self.assertTrue(goal.started.wait(STARTUP), "no feedback")
        self.assertFalse(goal.done.is_set(), "the goal ended before the signal")
        why = why or sig.name
        if sig is None:
            rosnode.kill_nodes(["/skill_server"])
        else:
            os.kill(pid, sig)
        sent = time.monotonic()
        self.assertTrue(goal.done.wait(END_BOUND + 1.0),
                        "goal still active %g s after %s" % (END_BOUND + 1.0, why))
        print("%s: the goal ended %.3f s after it" % (why, goal.done_at - sent))
        self.assertLess(goal.done_at - sent, END_BOUND)
        self.assertEqual(goal.state, GoalStatus.ABORTED, goal.result)
        self.assertEqual(goal.result.outcome, ExecuteSkillResult.ABORTED)
        self.assertIn("skill_server shutting down (%s)" % why, goal.result.message)
        return pid

    def test_sigint_sigterm_and_rosnode_kill_end_the_active_goal(self):
        pid = self.signal_mid_goal(signal.SIGINT)
        pid = self.signal_mid_goal(signal.SIGTERM, old_pid=pid)
        self.signal_mid_goal(None, old_pid=pid, why="shutdown request")


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skill_server_signals", SignalsTest)
