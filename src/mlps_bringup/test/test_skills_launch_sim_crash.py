#!/usr/bin/env python3
"""rostest (skills_launch_sim_crash.test, the shipped launch/skills.launch): sim_node crashes
(SIGKILL) during a goal.

Bounds: the goal ends ABORTED, saying that sim_node went away, within 5 s of wall time after the
kill; skill_server is still the same process; sim_node is back (respawned, another pid) within
60 s and the next goal SUCCEEDS. Every wait is wall-clock on a condition; the startup bounds
are generous (2 shared cores), the 5 s bound is the behaviour under test."""
import os
import signal
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ResetEnv

from ros_node_util import Goal, node_pid, wait_connected, wait_for
from mlps_skills.client import SimpleActionClient

STARTUP = 60.0   # s: nodes start slowly on a loaded machine
END_BOUND = 5.0  # s of wall time from the kill to the goal's terminal state


class SimCrashTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skills_launch_sim_crash")
        cls.client = SimpleActionClient("/skills/door", ExecuteSkillAction)
        assert wait_connected(cls.client, STARTUP), "no /skills/door within %g s" % STARTUP

    def reset(self):
        rospy.wait_for_service("/sim/reset", STARTUP)
        self.assertTrue(rospy.ServiceProxy("/sim/reset", ResetEnv)().success)

    def test_sim_crash_aborts_the_goal_and_the_sim_comes_back(self):
        server_pid = node_pid("/skill_server")
        sim_pid = node_pid("/sim")
        self.assertTrue(server_pid and sim_pid, (server_pid, sim_pid))
        self.reset()
        goal = Goal(self.client, ExecuteSkillGoal(z=[-0.9], max_steps=100000))  # runs long
        self.assertTrue(goal.started.wait(STARTUP), "no feedback")
        self.assertFalse(goal.done.is_set(), "the goal ended before the kill")
        os.kill(sim_pid, signal.SIGKILL)
        killed = time.monotonic()
        self.assertTrue(goal.done.wait(END_BOUND + 1.0),
                        "goal still active %g s after sim_node was killed" % (END_BOUND + 1.0))
        print("SIGKILL of sim_node: the goal ended %.3f s after it: %s" % (goal.done_at - killed,
                                                                        goal.result.message))
        self.assertLess(goal.done_at - killed, END_BOUND)
        self.assertEqual(goal.state, GoalStatus.ABORTED, goal.result)
        self.assertEqual(goal.result.outcome, ExecuteSkillResult.ABORTED)
        self.assertIn("sim_node", goal.result.message)

        # skill_server survived; sim_node was respawned (another process).
        new_sim = wait_for(lambda: (node_pid("/sim") or sim_pid) != sim_pid and node_pid("/sim"),
                           STARTUP)
        self.assertTrue(new_sim, "sim_node was not respawned within %g s" % STARTUP)
        self.assertEqual(node_pid("/skill_server"), server_pid, "skill_server was restarted")
        # The next goal finds the new sim_node (retry while the server is still connecting).
        deadline = time.monotonic() + STARTUP
        while True:
            g = Goal(self.client, ExecuteSkillGoal(z=[0.4]))
            self.assertTrue(g.done.wait(STARTUP), "no result from the respawned sim")
            if g.state == GoalStatus.SUCCEEDED or time.monotonic() > deadline:
                break
            self.assertIn("no sim_node", g.result.message)
        self.assertEqual(g.state, GoalStatus.SUCCEEDED, g.result.message)
        self.assertEqual(g.result.final_observation.episode, 0)  # a fresh sim_node


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skills_launch_sim_crash", SimCrashTest)
