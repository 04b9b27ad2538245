#!/usr/bin/env python3
"""rostest of sim_node (launched by test/sim_node.test): topics, lockstep round trips, sim time
across resets, bad commands, tasks set by hidden parameters, pause, realtime mode and bad configs.
Every wait is on an event with a (wall-clock) timeout; absence checks wait a short fixed time."""
import math
import subprocess
import threading
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock, Log
from roslib.packages import find_node
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from mlps_msgs.msg import Command, Observation, Transition
from mlps_msgs.srv import GetObservation, Pause, ResetEnv, SetTask

TIMEOUT = 10.0  # wall seconds for any single event
DT = 0.1        # control dt of the point robot (timestep 0.02 x frame skip 5)


class Inbox:
    """Collects the messages of one topic; wait() blocks until a predicate holds."""

    def __init__(self, topic, cls, **kw):
        self.msgs = []
        self.cond = threading.Condition()
        self.sub = rospy.Subscriber(topic, cls, self._cb, **kw)

    def _cb(self, msg):
        with self.cond:
            self.msgs.append(msg)
            self.cond.notify_all()

    def wait(self, pred=lambda m: True, timeout=TIMEOUT, start=0):
        """The first message from index `start` on for which pred holds, or None."""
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

    def count(self):
        with self.cond:
            return len(self.msgs)


def entry(obs, name):
    for e in obs.layout:
        if e.name == name:
            return obs.data[e.start]
    raise KeyError(name)


def sec(stamp):
    return stamp.to_nsec() * 1e-9


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_node")
        cls.obs = Inbox("/sim/observation", Observation, tcp_nodelay=True)
        cls.clock = Inbox("/clock", Clock)
        cls.rosout = Inbox("/rosout", Log)  # rostest runs no rosout aggregator
        cls.tf = Inbox("/tf", TFMessage)
        cls.markers = Inbox("/sim/markers", MarkerArray)
        cls.transitions = Inbox("/sim/transition", Transition, tcp_nodelay=True)
        cls.cmd = rospy.Publisher("/sim/command", Command, queue_size=10, tcp_nodelay=True)
        for s in ("/sim/reset", "/sim/set_task", "/sim/pause", "/sim/get_observation",
                  "/sim_rt/pause", "/sim_rt/reset"):
            rospy.wait_for_service(s, timeout=30)
        cls.reset_srv = rospy.ServiceProxy("/sim/reset", ResetEnv)
        cls.set_task_srv = rospy.ServiceProxy("/sim/set_task", SetTask)
        cls.pause_srv = rospy.ServiceProxy("/sim/pause", Pause)
        cls.last_stamp = rospy.Time(0)
        # Connection set-up (not a test wait): every topic must be connected before the tests.
        deadline = time.monotonic() + 30
        inboxes = (cls.obs, cls.clock, cls.rosout, cls.tf, cls.markers, cls.transitions)
        while time.monotonic() < deadline and (cls.cmd.get_num_connections() == 0 or any(
                i.sub.get_num_connections() == 0 for i in inboxes)):
            time.sleep(0.01)

    def reset(self, **kw):
        res = self.reset_srv(**kw)
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.observation.step, 0)
        self.seen(res.observation)
        return res.observation

    def seen(self, obs):
        """Marks obs as known: the next step() waits for a newer one (the topic also carries
        the reset's observation, possibly after the service response)."""
        if obs is not None and obs.header.stamp > SimNodeTest.last_stamp:
            SimNodeTest.last_stamp = obs.header.stamp

    def step(self, action, expect=True):
        """Sends one command; returns the observation it produced (None if none came)."""
        last = SimNodeTest.last_stamp
        self.cmd.publish(Command(data=list(action)))
        timeout = TIMEOUT if expect else 0.5
        obs = self.obs.wait(lambda m: m.header.stamp > last, timeout=timeout)
        self.seen(obs)
        return obs

    def drive(self, obs, target, max_steps=200, stop=None):
        """P-control toward target (x, y relative to the wall) until stop(obs) or done."""
        for _ in range(max_steps):
            x, y = entry(obs, "x"), entry(obs, "y")
            a = [max(-1.0, min(1.0, target[0] - x)), max(-1.0, min(1.0, target[1] - y))]
            obs = self.step(a)
            self.assertIsNotNone(obs, "no observation for a valid command")
            if obs.done or (stop and stop(obs)):
                break
        return obs

    def rosout_from_sim(self, text, start):
        log = self.rosout.wait(lambda m: m.name == "/sim" and text in m.msg, start=start)
        if log is None:
            print("rosout since the command:", [(m.name, m.msg) for m in self.rosout.msgs[start:]])
        return log

    # -- published topics --------------------------------------------------------------------
    def test_clock_is_latched_for_a_late_subscriber(self):
        # A lockstep sim waiting for a command publishes no /clock; a node started now must
        # still get the current sim time (actionlib clients block until the clock is valid).
        obs = self.reset()
        late = Inbox("/clock", Clock)
        try:
            c = late.wait(lambda c: c.clock == obs.header.stamp)
            self.assertIsNotNone(c, "no latched /clock for a subscriber that joined while idle")
        finally:
            late.sub.unregister()

    def test_observation_markers_clock_and_tf_are_published(self):
        first = self.obs.wait()
        self.assertIsNotNone(first, "no latched observation on /sim/observation")
        names = [e.name for e in first.layout]
        for n in ("x", "y", "proprio"):
            self.assertIn(n, names)
        self.assertEqual(sum(e.size for e in first.layout), len(first.data))
        self.assertGreater(first.header.stamp.to_nsec(), 0)
        m = self.markers.wait(lambda a: any(k.ns == "door" for k in a.markers))
        self.assertIsNotNone(m, "no door marker on /sim/markers")
        self.assertTrue(any(k.ns == "wall" for k in m.markers))
        self.assertTrue(any(k.ns == "goal" for k in m.markers))
        self.reset()
        n_clock, n_tf = self.clock.count(), self.tf.count()
        obs = self.step([0.0, 0.0])
        self.assertIsNotNone(obs)
        c = self.clock.wait(lambda c: c.clock == obs.header.stamp, start=n_clock)
        self.assertIsNotNone(c, "/clock did not publish the step's sim time")
        t = self.tf.wait(lambda msg: any(tr.child_frame_id == "point_base" and
                                         tr.header.stamp == obs.header.stamp
                                         for tr in msg.transforms), start=n_tf)
        self.assertIsNotNone(t, "no world -> point_base transform for the step")
        tr = [tr for tr in t.transforms if tr.child_frame_id == "point_base"][0]
        self.assertEqual(tr.header.frame_id, "world")
        self.assertAlmostEqual(tr.transform.translation.x, entry(obs, "x"), places=6)

    # -- lockstep ------------------------------------------------------------------------------
    def test_lockstep_one_step_per_command(self):
        start = self.reset()
        prev = start
        n0 = self.obs.count()
        for i in range(30):
            obs = self.step([1.0, 0.5])
            self.assertIsNotNone(obs, "no observation for command %d" % i)
            self.assertEqual(obs.episode, start.episode)
            self.assertEqual(obs.step, prev.step + 1)
            self.assertAlmostEqual(sec(obs.header.stamp) - sec(prev.header.stamp), DT, places=6)
            prev = obs
        # Exactly one observation per command (plus, possibly, the latched one on connect).
        self.assertIsNone(self.obs.wait(lambda m: m.step > prev.step or m.episode != prev.episode,
                                        timeout=0.3, start=n0))
        self.assertGreater(entry(prev, "x"), entry(start, "x") + 1.0, "the robot did not move in +x")

    def test_each_step_is_published_as_a_transition(self):
        res = self.set_task_srv(task_id=7, seed=0, hidden_params=[2.0])
        self.assertTrue(res.success, res.message)
        self.seen(res.observation)
        prev = res.observation
        for i in range(3):
            n = self.transitions.count()
            action = [0.25 * (i + 1), -0.5]
            obs = self.step(action)
            self.assertIsNotNone(obs)
            t = self.transitions.wait(lambda m: m.header.stamp == obs.header.stamp, start=n)
            self.assertIsNotNone(t, "no transition for step %d" % obs.step)
            self.assertEqual((t.robot, t.family, t.task_id), ("point", "goal", 7))
            self.assertEqual((t.episode, t.step), (obs.episode, obs.step))
            self.assertEqual(list(t.obs), list(prev.data))
            self.assertEqual(list(t.next_obs), list(obs.data))
            self.assertEqual(list(t.action), action)
            self.assertAlmostEqual(t.reward, obs.reward)
            self.assertEqual((t.done, t.success, t.reason), (False, False, ""))
            prev = obs

    def test_clock_never_runs_backward_across_resets(self):
        n_clock = self.clock.count()
        stamps = []
        for _ in range(3):
            obs = self.reset()
            stamps.append(sec(obs.header.stamp))
            for _ in range(5):
                obs = self.step([0.0, 1.0])
                stamps.append(sec(obs.header.stamp))
        self.assertEqual(stamps, sorted(stamps))
        self.assertEqual(len(set(stamps)), len(stamps), "two states share a stamp")
        last = stamps[-1]
        self.assertIsNotNone(self.clock.wait(lambda c: sec(c.clock) >= last - 1e-9, start=n_clock))
        clocks = [sec(c.clock) for c in self.clock.msgs[n_clock:]]
        self.assertEqual(clocks, sorted(clocks), "/clock jumped back")

    # -- bad input -----------------------------------------------------------------------------
    def test_bad_commands_are_rejected_and_the_node_keeps_running(self):
        obs = self.reset()
        n_log = self.rosout.count()
        self.assertIsNone(self.step([1.0, 2.0, 3.0], expect=False), "a 3-vector was stepped")
        log = self.rosout_from_sim("expected length 2", n_log)
        self.assertIsNotNone(log, "no error naming the expected length")
        self.assertEqual(log.level, Log.ERROR)
        self.assertIsNone(self.step([0.0, float("nan")], expect=False), "a NaN command was stepped")
        self.assertIsNotNone(self.rosout_from_sim("data[1]", n_log), "no error naming the NaN")
        self.assertIsNone(self.step([float("inf"), 0.0], expect=False), "an Inf command was stepped")
        good = self.step([0.5, 0.5])
        self.assertIsNotNone(good, "the node stopped answering after bad commands")
        self.assertEqual(good.step, obs.step + 1)
        self.assertTrue(all(math.isfinite(v) for v in good.data))

    # -- tasks ---------------------------------------------------------------------------------
    def through_door_at(self, obs, x_door):
        """Lines up below x_door and pushes up; True if the robot got past the wall."""
        obs = self.drive(obs, (x_door, -2.0), stop=lambda o: abs(entry(o, "x") - x_door) < 0.3)
        obs = self.drive(obs, (x_door, 3.0), max_steps=60, stop=lambda o: entry(o, "y") > 1.0)
        return entry(obs, "y") > 1.0, obs

    def test_set_task_and_reset_with_hidden_params_take_effect(self):
        n_markers = self.markers.count()
        res = self.set_task_srv(task_id=3, seed=0, hidden_params=[8.0])
        self.assertTrue(res.success, res.message)
        self.seen(res.observation)
        self.assertEqual(list(res.hidden_params), [8.0])
        m = self.markers.wait(lambda a: any(k.ns == "door" and abs(k.pose.position.x - 8.0) < 1e-9
                                            for k in a.markers), start=n_markers)
        self.assertIsNotNone(m, "the markers do not show the door at x = 8")
        passed, obs = self.through_door_at(res.observation, 8.0)
        self.assertTrue(passed, "the door is not at x = 8")
        # Reset with explicit parameters: the door moves to -8, so x = 8 is now wall.
        passed, _ = self.through_door_at(self.reset(hidden_params=[-8.0]), 8.0)
        self.assertFalse(passed, "went through x = 8 although the door is at -8")
        # A plain reset keeps the task of the last reset/set_task.
        passed, _ = self.through_door_at(self.reset(), -8.0)
        self.assertTrue(passed)
        # Out-of-range parameters are refused, naming the parameter; the task stays.
        bad = self.reset_srv(hidden_params=[42.0])
        self.assertFalse(bad.success)
        self.assertIn("door_x", bad.message)
        bad = self.set_task_srv(task_id=4, seed=0, hidden_params=[1.0, 2.0])
        self.assertFalse(bad.success)
        self.assertEqual(list(bad.hidden_params), [-8.0])

    def test_episode_end_waits_for_reset(self):
        res = self.set_task_srv(task_id=0, seed=0, hidden_params=[0.0])
        self.seen(res.observation)
        obs = self.drive(res.observation, (0.0, 16.0), max_steps=300)
        self.assertTrue(obs.done)
        self.assertTrue(obs.success)
        self.assertEqual(obs.reason, "success")
        n_log = self.rosout.count()
        self.assertIsNone(self.step([0.0, 1.0], expect=False), "stepped after the episode ended")
        self.assertIsNotNone(self.rosout_from_sim("call ~reset", n_log))
        after = self.reset()
        self.assertEqual(after.episode, obs.episode + 1)
        self.assertIsNotNone(self.step([0.0, 1.0]))

    def test_get_observation_is_the_state_the_next_command_acts_on(self):
        # What a skill server asks at a goal's start: the observation messages of the reset
        # may still be on their way, the service's answer is the sim's state now.
        get = rospy.ServiceProxy("/sim/get_observation", GetObservation)
        start = self.reset()
        now = get().observation
        self.assertEqual((now.episode, now.step), (start.episode, 0))
        self.assertEqual(list(now.data), list(start.data))
        self.assertFalse(now.done)
        nxt = self.step([1.0, 0.0])
        now = get().observation
        self.assertEqual((now.episode, now.step), (nxt.episode, nxt.step))
        self.assertEqual(list(now.data), list(nxt.data))
        self.assertEqual((now.reward, now.done, now.reason), (nxt.reward, nxt.done, nxt.reason))

    def test_pause_rejects_commands_in_lockstep(self):
        obs = self.reset()
        self.assertTrue(self.pause_srv(pause=True).paused)
        try:
            self.assertIsNone(self.step([1.0, 0.0], expect=False), "stepped while paused")
        finally:
            self.assertFalse(self.pause_srv(pause=False).paused)
        nxt = self.step([1.0, 0.0])
        self.assertIsNotNone(nxt)
        self.assertEqual(nxt.step, obs.step + 1)

    # -- realtime ------------------------------------------------------------------------------
    def test_realtime_steps_on_its_own_and_holds_the_last_command(self):
        rt = Inbox("/sim_rt/observation", Observation)
        cmd = rospy.Publisher("/sim_rt/command", Command, queue_size=1, latch=True)
        pause = rospy.ServiceProxy("/sim_rt/pause", Pause)
        reset = rospy.ServiceProxy("/sim_rt/reset", ResetEnv)
        first = rt.wait()
        self.assertIsNotNone(first)
        later = rt.wait(lambda m: m.episode != first.episode or m.step >= first.step + 5)
        self.assertIsNotNone(later, "realtime mode does not step without commands")
        deadline = time.monotonic() + 30
        while cmd.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.01)  # connection set-up
        cmd.publish(Command(data=[-1.0, 0.0]))  # held: the robot keeps moving in -x
        pause(pause=True)
        start = reset().observation
        n = rt.count()
        self.assertIsNone(rt.wait(lambda m: m.episode == start.episode and m.step > 0,
                                  timeout=0.5, start=n), "stepped while paused")
        pause(pause=False)
        moved = rt.wait(lambda m: m.episode == start.episode and m.step >= 20, start=n)
        self.assertIsNotNone(moved)
        self.assertLess(entry(moved, "x"), entry(start, "x") - 2.0, "the last command was not held")

    # -- the demo controller -------------------------------------------------------------------
    def test_doorway_controller_reaches_the_goal_through_the_door(self):
        res = self.set_task_srv(task_id=0, seed=0, hidden_params=[-5.0])
        self.assertTrue(res.success, res.message)
        exe = find_node("mlps_sim", "doorway_controller")[0]
        p = subprocess.run([exe, "__name:=doorway_controller", "_sim:=/sim", "_timeout:=30"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60,
                           universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stdout)
        self.assertIn("door at x -5.00", p.stdout)
        self.assertIn("RESULT SUCCESS", p.stdout)
        self.assertIn("reason success", p.stdout)

    # -- bad configuration ---------------------------------------------------------------------
    def run_bad_node(self, name, params):
        for k, v in params.items():
            rospy.set_param("/%s/%s" % (name, k), v)
        exe = find_node("mlps_sim", "sim_node")[0]
        p = subprocess.run([exe, "__name:=" + name], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=30, universal_newlines=True)
        return p.returncode, p.stdout

    def test_bad_config_fails_fast_naming_key_value_and_choices(self):
        cases = [
            ("bad_robot", {"robot/name": "tank"}, ["robot.name", "tank", "valid choices", "point"]),
            ("bad_family", {"family/name": "maze"}, ["family.name", "maze", "goal"]),
            ("bad_factor", {"realtime_factor": -1.0}, ["realtime_factor", "-1", "[0.01, 1000]"]),
            ("bad_mode", {"mode": "turbo"}, ["mode", "turbo", "lockstep, realtime"]),
            ("bad_key", {"speed": 3}, ["speed", "known keys"]),
            ("bad_door", {"task/hidden_params": [11.0]}, ["task.hidden_params", "door_x", "[-10, 10]"]),
            ("bad_section", {"robot/config/wheels": 4}, ["robot.config.wheels"]),
        ]
        for name, params, parts in cases:
            with self.subTest(name=name):
                t0 = time.monotonic()
                rc, out = self.run_bad_node(name, params)
                self.assertNotEqual(rc, 0, out)
                self.assertLess(time.monotonic() - t0, 15.0)
                for part in parts:
                    self.assertIn(part, out)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "sim_node", SimNodeTest)
