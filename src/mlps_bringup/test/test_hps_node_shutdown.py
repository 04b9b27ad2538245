#!/usr/bin/env python3
"""rostest (hps_node_shutdown.test): hps_node stops while one of its skill calls runs on
skill_server, first by SIGINT, then by SIGKILL.

Bounds (wall clock, from the signal): SIGINT: the Solve client's goal ends ABORTED with
"hps_node shutting down (SIGINT)" and the skill goal ends PREEMPTED within 5 s; SIGKILL: the skill
goal ends PREEMPTED with "its client /hps_node went away" within 5 s (nobody is left to answer
the Solve client). After each, skill_server serves the next client. Every wait is on an event
(an action result, a topic message, a process exit) with a generous timeout; the 5 s bounds are
the behaviour under test."""
import os
import signal
import subprocess
import threading
import time
import unittest

import roslib.packages
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from mlps_msgs.msg import (ExecuteSkillAction, ExecuteSkillActionResult, ExecuteSkillGoal,
                           ExecuteSkillResult, SolveGoal)

from ros_node_util import node_pid, wait_connected, wait_for, Goal
from test_hps_solve import SKILLS, Inbox, connect_solve
from mlps_skills.client import SimpleActionClient

STARTUP = 240.0   # s: hps_node waits for sim_node and skill_server, slowly on a loaded machine
END_BOUND = 5.0   # s of wall time from the signal to the goals' terminal states


class HpsNodeShutdownTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_hps_node_shutdown")
        cls.status = {n: Inbox("/skills/%s/status" % n, GoalStatusArray) for n in SKILLS}
        cls.results = {n: Inbox("/skills/%s/result" % n, ExecuteSkillActionResult) for n in SKILLS}
        cls.next_client = SimpleActionClient("/skills/doorway", ExecuteSkillAction)

    def start_solve(self):
        """Sends a Solve goal to the hps_node that is up; returns (its Goal, the skill and goal id
        of the skill call it is running)."""
        solve = connect_solve()
        marks = {n: s.count() for n, s in self.status.items()}
        goal = Goal(solve, SolveGoal(reset=True))
        deadline = time.monotonic() + STARTUP
        while time.monotonic() < deadline:
            for n, inbox in self.status.items():
                st = inbox.wait(lambda a: any(s.status == GoalStatus.ACTIVE and
                                              s.goal_id.id.startswith("/hps_node-")
                                              for s in a.status_list), 0.05, start=marks[n])
                if st:
                    gid = [s.goal_id.id for s in st.status_list if s.status == GoalStatus.ACTIVE][0]
                    return goal, n, gid
        self.fail("hps_node sent no skill goal within %g s" % STARTUP)

    def skill_result(self, skill, gid, timeout):
        return self.results[skill].wait(lambda r: r.status.goal_id.id == gid, timeout)

    def assert_serves_the_next_client(self):
        self.assertTrue(wait_connected(self.next_client, STARTUP), "no /skills/doorway")
        g = Goal(self.next_client, ExecuteSkillGoal(z=[0.0], max_steps=2))
        self.assertTrue(g.done.wait(60.0), "skill_server did not answer the next client")
        self.assertIn(g.result.outcome, (ExecuteSkillResult.TIMED_OUT, ExecuteSkillResult.SUCCEEDED,
                                         ExecuteSkillResult.FAILED), g.result)

    def test_a_sigint_ends_the_solve_and_its_skill_call(self):
        pid = wait_for(lambda: node_pid("/hps_node"), STARTUP)
        self.assertTrue(pid, "no hps_node")
        solve, skill, gid = self.start_solve()
        os.kill(pid, signal.SIGINT)
        sent = time.monotonic()
        r = self.skill_result(skill, gid, END_BOUND + 5.0)
        skill_took = time.monotonic() - sent
        self.assertTrue(solve.done.wait(END_BOUND + 5.0), "the Solve goal is still active")
        solve_took = solve.done_at - sent
        print("SIGINT of hps_node: its Solve goal ended %.3f s and its %s goal %s %.3f s after it"
              % (solve_took, skill, r and r.result.message, skill_took))
        self.assertEqual(solve.state, GoalStatus.ABORTED, solve.result)
        self.assertIn("hps_node shutting down (SIGINT)", solve.result.message)
        self.assertLess(solve_took, END_BOUND)
        self.assertIsNotNone(r, "no result of the skill goal %s" % gid)
        self.assertLess(skill_took, END_BOUND)
        self.assertEqual(r.status.status, GoalStatus.PREEMPTED, r)
        self.assertEqual(r.result.outcome, ExecuteSkillResult.PREEMPTED)
        self.assertTrue(wait_for(lambda: node_pid("/hps_node") is None, 60.0), "hps_node lives")
        self.assert_serves_the_next_client()

    def test_b_sigkill_ends_its_skill_call(self):
        exe = roslib.packages.find_node("mlps_hps", "hps_node")[0]
        proc = subprocess.Popen([exe, "__name:=hps_node"], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)  # the launch's parameters stay set
        try:
            solve, skill, gid = self.start_solve()
            proc.kill()
            sent = time.monotonic()
            r = self.skill_result(skill, gid, END_BOUND + 5.0)
            took = time.monotonic() - sent
        finally:
            proc.kill()
            proc.wait()
        print("SIGKILL of hps_node: its %s goal ended %.3f s after it: %s" % (
            skill, took, r and r.result.message))
        self.assertIsNotNone(r, "no result of the skill goal %s" % gid)
        self.assertLess(took, END_BOUND)
        self.assertEqual(r.status.status, GoalStatus.PREEMPTED, r)
        self.assertEqual(r.result.outcome, ExecuteSkillResult.PREEMPTED)
        self.assertIn("its client /hps_node went away", r.result.message)
        self.assert_serves_the_next_client()


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "test_hps_node_shutdown", HpsNodeShutdownTest)
