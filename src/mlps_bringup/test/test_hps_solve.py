#!/usr/bin/env python3
"""rostest of hps_node (launched by test/hps_solve.test): it drives sim_node and skill_server
through the 2-barrier point course to success on the Solve action, publishes its decisions,
transitions and markers, survives skill calls that end ABORTED (sim paused) or PREEMPTED (solve
canceled) without hanging, refuses an artifact whose skills differ from the server's, and
reloads its artifact on ~reload (keeping the running policy when the new one is refused).
Every wait is on an event (action result, topic message, process exit) with a generous
wall-clock timeout, so a loaded 2-core machine only makes it slower. (actionlib's own timeouts
count ROS time, which stands still while the lockstep sim_node is not stepped: not used.)"""
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from diagnostic_msgs.msg import DiagnosticArray
from roslib.packages import find_node
from visualization_msgs.msg import MarkerArray

from mlps_msgs.msg import HpsDecision, HpsTransition, SolveAction, SolveGoal
from mlps_msgs.srv import Pause
from std_srvs.srv import Trigger
from mlps_skills.client import SimpleActionClient

SOLVE_TIMEOUT = 180.0  # wall seconds for one solve (a few seconds on an idle machine)
HERE = os.path.dirname(os.path.realpath(__file__))
SKILLS = ("doorway", "bridge", "gather", "box")  # config/hps/solve/point_course_2b_skills.yaml, k order
FIXTURE = os.path.join(HERE, "..", "..", "mlps_hps", "test", "fixtures", "point_course_2b_small")


class Inbox:
    """Collects the messages of one topic; wait() blocks until a predicate holds."""

    def __init__(self, topic, cls):
        self.msgs = []
        self.cond = threading.Condition()
        self.sub = rospy.Subscriber(topic, cls, self._cb, queue_size=100)

    def _cb(self, msg):
        with self.cond:
            self.msgs.append(msg)
            self.cond.notify_all()

    def count(self):
        with self.cond:
            return len(self.msgs)

    def since(self, start):
        with self.cond:
            return list(self.msgs[start:])

    def wait(self, pred, timeout, start=0):
        deadline = time.monotonic() + timeout
        with self.cond:
            while True:
                for m in self.msgs[start:]:
                    if pred(m):
                        return m
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self.cond.wait(left)


def copy_fixture(dest, skill_rename=None):
    """The fixture artifact copied to dest, optionally with its bridge skill renamed (so that it
    no longer matches skill_server's skill list)."""
    shutil.copytree(FIXTURE, dest)
    if skill_rename:
        meta = os.path.join(dest, "hps.yaml")
        text = open(meta).read().replace("name: bridge", "name: " + skill_rename)
        open(meta, "w").write(text)
    return dest


def connect_solve():
    """The /hps_node/solve client, once its server is up. hps_node offers ~solve only after
    sim_node and skill_server are up and the artifact checked out against their skill list and
    observation layout; its status is latched."""
    client = SimpleActionClient("/hps_node/solve", SolveAction)
    rospy.wait_for_message("/hps_node/solve/status", GoalStatusArray, timeout=240)  # wall clock
    deadline = time.monotonic() + 60
    while not client.action_client.last_status_msg or not client.action_client.pub_goal.get_num_connections():
        assert time.monotonic() < deadline, "no /hps_node/solve action server"
        time.sleep(0.05)
    return client


def decisions_and_solve(node_name):
    """A test node's /hps_node/decision inbox and connected /hps_node/solve client."""
    rospy.init_node(node_name)
    decisions = Inbox("/hps_node/decision", HpsDecision)
    solve = connect_solve()
    deadline = time.monotonic() + 30  # connection set-up of the decision topic
    while time.monotonic() < deadline and decisions.sub.get_num_connections() == 0:
        time.sleep(0.01)
    return decisions, solve


def solve_once(solve, goal):
    """Sends one Solve goal and waits for its end: (actionlib state, result)."""
    done = threading.Event()
    solve.send_goal(goal, done_cb=lambda state, result: done.set())
    assert done.wait(SOLVE_TIMEOUT), "no Solve result within %.0f s" % SOLVE_TIMEOUT
    return solve.get_state(), solve.get_result()


class HpsSolveTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_hps_solve")
        cls.decisions = Inbox("/hps_node/decision", HpsDecision)
        cls.transitions = Inbox("/hps_node/transition", HpsTransition)
        cls.markers = Inbox("/hps_node/markers", MarkerArray)
        cls.diagnostics = Inbox("/diagnostics", DiagnosticArray)
        cls.solve = connect_solve()
        rospy.wait_for_service("/sim/pause", timeout=60)
        cls.pause = rospy.ServiceProxy("/sim/pause", Pause)
        deadline = time.monotonic() + 30  # connection set-up of the recorded topics
        while time.monotonic() < deadline and any(
                i.sub.get_num_connections() == 0 for i in (cls.decisions, cls.transitions, cls.markers)):
            time.sleep(0.01)

    def send(self, goal):
        done = threading.Event()
        self.solve.send_goal(goal, done_cb=lambda state, result: done.set())
        return done

    def wait(self, done, what="Solve result"):
        self.assertTrue(done.wait(SOLVE_TIMEOUT), "no %s within %.0f s" % (what, SOLVE_TIMEOUT))
        return self.solve.get_state(), self.solve.get_result()

    def run_solve(self, goal):
        return self.wait(self.send(goal))

    def test_a_solves_the_two_barrier_course(self):
        n_dec, n_tr, n_mk = self.decisions.count(), self.transitions.count(), self.markers.count()
        state, r = self.run_solve(SolveGoal(reset=True))
        self.assertEqual(state, GoalStatus.SUCCEEDED, r)
        self.assertTrue(r.success, r)
        self.assertEqual(r.reason, "success")
        self.assertAlmostEqual(r.total_return, 110.0, places=6)  # +5 +5 per barrier, +100 at the end
        self.assertEqual(r.steps, 2)  # the optimum: one call per barrier
        self.assertGreater(r.low_level_steps, 20)
        # One decision message per step, in order, the last one the success.
        last = self.decisions.wait(lambda d: d.done, 30, start=n_dec)
        self.assertIsNotNone(last, "no final decision on /hps_node/decision")
        ds = self.decisions.since(n_dec)
        self.assertEqual([d.step for d in ds], [0, 1])
        for d in ds:
            self.assertEqual(SKILLS[d.k], d.skill)
        self.assertTrue(ds[0].subtask_done, ds[0])  # ended at the first barrier, as in the TPAMDP
        self.assertAlmostEqual(ds[0].reward, 5.0)
        self.assertTrue(ds[1].success)
        self.assertEqual(ds[1].outcome_name, "SUCCEEDED")
        for d in ds:
            self.assertEqual(len(d.z), len(d.z_unit))
            for z in d.z:
                self.assertTrue(-1.0 <= z <= 1.0, d.z)  # mapped into the skill's bounds [-1, 1]
            self.assertEqual(len(d.state), 3)
        self.assertEqual(ds[0].state[2], 0.0)  # barriers passed
        self.assertEqual(ds[1].state[2], 1.0)
        # Recorded transitions chain s -> s' and end terminal.
        tr = self.transitions.wait(lambda t: t.done, 30, start=n_tr)
        self.assertIsNotNone(tr, "no final transition on /hps_node/transition")
        ts = self.transitions.since(n_tr)
        self.assertEqual(len(ts), 2)
        self.assertEqual(list(ts[0].next_state), list(ts[1].state))
        self.assertTrue(ts[1].terminal)
        self.assertEqual(ts[1].algorithm, "hps")
        self.assertAlmostEqual(sum(t.reward for t in ts), 110.0)
        mk = self.markers.wait(lambda a: any(m.ns == "hps_label" and m.id == 1 and ds[1].skill in m.text
                                             for m in a.markers), 30, start=n_mk)
        self.assertIsNotNone(mk, "no decision marker for the second step")
        # /diagnostics: hps_node's status counts the solve, skill_server's the skills it called.
        def status(array, name):
            return next(({kv.key: kv.value for kv in st.values}
                         for st in array.status if st.name == name), None)
        solved = self.diagnostics.wait(
            lambda a: (status(a, "hps_node: solve") or {}).get("last reason") == "success", 30)
        self.assertIsNotNone(solved, "no hps_node status with the solve on /diagnostics")
        v = status(solved, "hps_node: solve")
        self.assertEqual(v["last outcome"], "solved", v)
        self.assertEqual(v["last decisions"], "2", v)
        self.assertGreaterEqual(int(v["solved"]), 1, v)
        called = self.diagnostics.wait(
            lambda a: int((status(a, "skill_server: " + ds[1].skill) or {}).get("calls", 0)) > 0, 30)
        self.assertIsNotNone(called, "skill_server's status does not count the solve's calls")

    def test_b_aborted_calls_count_as_their_step_and_do_not_hang(self):
        # Paused (lockstep) sim_node steps no command: every call ends ABORTED on the skill
        # server's step timeout; the solve goes on to its horizon and ends.
        self.pause(pause=True)
        try:
            n_dec = self.decisions.count()
            state, r = self.run_solve(SolveGoal(reset=True, max_decisions=2))
        finally:
            self.pause(pause=False)
        self.assertEqual(state, GoalStatus.SUCCEEDED, r)  # the solve ran to its end ...
        self.assertFalse(r.success)                        # ... without solving the task
        self.assertEqual(r.reason, "decisions")
        self.assertEqual(r.steps, 2)
        ds = self.decisions.since(n_dec)
        self.assertEqual(len(ds), 2)
        self.assertEqual([d.outcome_name for d in ds], ["ABORTED", "ABORTED"])
        # And the next solve works again.
        state, r = self.run_solve(SolveGoal(reset=True))
        self.assertTrue(r.success, r)

    def test_c_cancel_preempts_the_running_skill(self):
        status = [Inbox("/skills/%s/status" % n, GoalStatusArray) for n in SKILLS]
        self.pause(pause=True)  # the first call then waits in the skill server
        try:
            n_dec = self.decisions.count()
            n_status = [s.count() for s in status]
            done = self.send(SolveGoal(reset=True))
            # Cancel while hps_node waits for its first skill call to end.
            deadline = time.monotonic() + SOLVE_TIMEOUT
            active = None
            while active is None and time.monotonic() < deadline:
                for inbox, n in zip(status, n_status):
                    active = active or inbox.wait(
                        lambda a: any(s.status == GoalStatus.ACTIVE for s in a.status_list), 0.05, start=n)
            self.assertIsNotNone(active, "hps_node sent no goal to any /skills/<name>")
            self.solve.cancel_goal()
            state, r = self.wait(done, "result of the canceled solve")
        finally:
            self.pause(pause=False)
            for s in status:
                s.sub.unregister()
        self.assertEqual(state, GoalStatus.PREEMPTED)
        self.assertFalse(r.success)
        self.assertEqual(r.reason, "preempted")
        self.assertLessEqual(len(self.decisions.since(n_dec)), 1)
        state, r = self.run_solve(SolveGoal(reset=True))
        self.assertTrue(r.success, r)

    def test_d_refuses_an_artifact_whose_skills_differ_from_the_servers(self):
        tmp = tempfile.mkdtemp(prefix="hps_bad_artifact_")
        try:
            bad = copy_fixture(os.path.join(tmp, "artifact"), skill_rename="wind")
            exe = find_node("mlps_hps", "hps_node")[0]
            p = subprocess.run([exe, "__name:=hps_node_bad", "_artifact:=" + bad, "_startup_timeout:=120.0"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=240,
                               universal_newlines=True)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        self.assertEqual(p.returncode, 1, p.stdout)
        self.assertIn("does not match", p.stdout)
        self.assertIn("name 'wind' in the artifact, 'bridge' configured", p.stdout)

    def test_e_reload_checks_the_artifact_and_keeps_the_running_policy_when_refused(self):
        rospy.wait_for_service("/hps_node/reload", timeout=60)
        reload = rospy.ServiceProxy("/hps_node/reload", Trigger)
        launched = rospy.get_param("/hps_node/artifact")
        tmp = tempfile.mkdtemp(prefix="hps_reload_")
        try:
            rospy.set_param("/hps_node/artifact", copy_fixture(os.path.join(tmp, "bad"), skill_rename="wind"))
            r = reload()
            self.assertFalse(r.success, r.message)
            self.assertIn("keeps the running policy", r.message)
            self.assertIn("name 'wind' in the artifact, 'bridge' configured", r.message)
            state, res = self.run_solve(SolveGoal(reset=True))
            self.assertTrue(res.success, res)  # the running policy still acts
            good = copy_fixture(os.path.join(tmp, "good"))
            rospy.set_param("/hps_node/artifact", good)
            r = reload()
            self.assertTrue(r.success, r.message)
            self.assertIn(good, r.message)
            self.assertIn("acting with it now", r.message)  # no solve was active
            shutil.rmtree(good)  # the reloaded policy is in memory: its files are not read again
            state, res = self.run_solve(SolveGoal(reset=True))
            self.assertTrue(res.success, res)
        finally:
            rospy.set_param("/hps_node/artifact", launched)
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "hps_solve", HpsSolveTest)
