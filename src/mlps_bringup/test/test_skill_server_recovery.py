#!/usr/bin/env python3
"""rostest: sim_node absent -> ABORTED after sim_wait; sim_node started -> the next goal
succeeds; sim_node killed and started again -> the next goal succeeds; sim_node stopped ->
ABORTED again; skill_server is never restarted.

(The restart used to flake: when sim_node's latched observation reached skill_server before
sim_node's subscription to the command topic did, the server dropped that observation as
stale and then waited for one that never came. It now forgets an observation only when its
sim_node's command subscription closes.) Waits are on conditions with generous timeouts."""
import os
import subprocess
import threading
import time
import unittest

import rosparam
import roslib.packages
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult, Observation
from mlps_skills.client import SimpleActionClient

STARTUP = 120.0  # s: nodes start slowly on a loaded machine


class RecoveryTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_skill_server_recovery", anonymous=True)
        self.client = SimpleActionClient("/skills/door", ExecuteSkillAction)
        self.assertTrue(self.client.wait_for_server(rospy.Duration(STARTUP)))
        self.sim = None
        self.seen = threading.Event()
        rospy.Subscriber("/sim/observation", Observation, lambda m: self.seen.set())

    def tearDown(self):
        self.stop_sim()

    def start_sim(self):
        config = rospy.get_param("~sim_config")
        for params, ns in rosparam.load_file(config, "/sim"):
            rosparam.upload_params(ns, params)
        rospy.set_param("/sim/config_dir", os.path.dirname(config))
        rospy.set_param("/sim/marker_rate", 0.0)
        exe = roslib.packages.find_node("mlps_sim", "sim_node")[0]
        self.seen.clear()
        self.sim = subprocess.Popen([exe, "__name:=sim"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # Up when its (latched) observation reaches us; skill_server connects at about the same time.
        self.assertTrue(self.seen.wait(STARTUP), "sim_node did not start within %g s" % STARTUP)

    def stop_sim(self, kill=False):
        if self.sim:
            self.sim.kill() if kill else self.sim.terminate()
            self.sim.wait(STARTUP)
            self.sim = None

    def call(self, z, timeout=STARTUP):
        self.client.send_goal(ExecuteSkillGoal(z=z))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)))
        return self.client.get_state(), self.client.get_result()

    def test_absent_then_started_then_restarted(self):
        t0 = time.monotonic()
        state, result = self.call([0.4])
        waited = time.monotonic() - t0
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(result.outcome, ExecuteSkillResult.ABORTED)
        self.assertIn("no sim_node at /sim", result.message)
        self.assertGreater(waited, 0.9)   # sim_wait is 1 s
        self.assertLess(waited, 10.0)
        # Started, then killed (SIGKILL: no clean unregistration) and started again.
        for attempt in range(2):
            self.start_sim()
            state, result = self.call([0.4])
            # skill_server may still be connecting to the sim_node we see (each try waits
            # sim_wait = 1 s): retry while it says so, within a generous bound.
            deadline = time.monotonic() + STARTUP
            while (result.outcome == ExecuteSkillResult.ABORTED and "no sim_node" in result.message
                   and time.monotonic() < deadline):
                state, result = self.call([0.4])
            self.assertEqual(state, GoalStatus.SUCCEEDED, "attempt %d: %s" % (attempt, result.message))
            self.assertEqual(result.final_observation.episode, 0)  # a fresh sim_node
            self.stop_sim(kill=attempt == 0)
        state, result = self.call([0.4])
        self.assertEqual(result.outcome, ExecuteSkillResult.ABORTED, result.message)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skill_server_recovery", RecoveryTest)
