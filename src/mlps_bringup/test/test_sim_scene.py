#!/usr/bin/env python3
"""rostest of sim_node's rviz topics (test/sim_scene.test): ~scene holds the model's geoms and
sites (one marker each: the task's primitives of ~markers plus the robot's sphere, where tf has
the robot), a new subscriber gets the whole scene at once, the moving geoms follow the robot, and
~path grows during a skill call and starts over at a reset. Every wait is on a condition with a
wall-clock timeout."""
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal
from mlps_msgs.srv import ResetEnv
from mlps_skills.client import SimpleActionClient

TIMEOUT = 30.0  # wall s for any one event (a loaded machine)
CALL = 120.0    # wall s bound on one skill call


class Inbox:
    """The messages of one topic; wait() blocks until a predicate holds (wall clock)."""

    def __init__(self, topic, cls):
        self.msgs, self.cond = [], threading.Condition()
        self.sub = rospy.Subscriber(topic, cls, self._cb, queue_size=None)

    def _cb(self, msg):
        with self.cond:
            self.msgs.append((time.monotonic(), msg))
            self.cond.notify_all()

    def wait(self, pred=lambda m: True, timeout=TIMEOUT, start=0):
        deadline = time.monotonic() + timeout
        with self.cond:
            while True:
                for _, m in self.msgs[start:]:
                    if pred(m):
                        return m
                if not self.cond.wait(max(0.0, deadline - time.monotonic())):
                    if time.monotonic() >= deadline:
                        return None

    def count(self):
        with self.cond:
            return len(self.msgs)

    def since(self, t0, t1=float("inf")):
        with self.cond:
            return [m for t, m in self.msgs if t0 <= t <= t1]


def full(arr):
    return bool(arr.markers) and arr.markers[0].action == Marker.DELETEALL


def robot_sphere(arr):
    for m in arr.markers:
        if m.ns == "point" and m.type == Marker.SPHERE:
            return m
    return None


class SimSceneTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_scene")
        cls.scene = Inbox("/sim/scene", MarkerArray)
        cls.path = Inbox("/sim/path", Marker)
        cls.tf = Inbox("/tf", TFMessage)
        rospy.wait_for_service("/sim/reset", timeout=TIMEOUT)
        cls.reset_srv = rospy.ServiceProxy("/sim/reset", ResetEnv)
        cls.door = SimpleActionClient("/skills/door", ExecuteSkillAction)
        deadline = time.monotonic() + TIMEOUT
        while not cls.door.wait_for_server(rospy.Duration(0.2)) and time.monotonic() < deadline:
            pass

    def base_xy(self, stamp=None):
        """The robot's base in the latest tf (or the tf of `stamp`)."""
        def find(m):
            return [t for t in m.transforms if t.child_frame_id == "point_base" and
                    (stamp is None or t.header.stamp == stamp)]
        self.assertIsNotNone(self.tf.wait(find), "no tf of point_base at %s" % stamp)
        return [t for _, m in self.tf.msgs for t in find(m)][-1].transform.translation

    def test_scene_has_the_models_geoms_and_the_robot_where_tf_has_it(self):
        n_scene = self.scene.count()
        self.assertTrue(self.reset_srv().success)
        arr = self.scene.wait(full, start=n_scene)
        self.assertIsNotNone(arr, "no full scene (DELETEALL first) on /sim/scene")
        prims = rospy.wait_for_message("/sim/markers", MarkerArray, timeout=TIMEOUT)
        shapes = [m for m in arr.markers if m.action == Marker.ADD]
        # ~markers: a DELETEALL, one marker per scene primitive and the robot; ~scene draws the
        # same MuJoCo model (the point robot is one sphere geom, no capsules).
        self.assertEqual(len(shapes), len(prims.markers) - 1)
        self.assertTrue(any(m.ns == "world/sites" for m in shapes), "no site (goal) drawn")
        sphere = robot_sphere(arr)
        self.assertIsNotNone(sphere, "no sphere of the point robot (namespace 'point')")
        self.assertAlmostEqual(sphere.scale.x, 1.0)  # point_geom: radius 0.5
        base = self.base_xy(sphere.header.stamp)  # the reset's pose
        self.assertAlmostEqual(sphere.pose.position.x, base.x, places=6)
        self.assertAlmostEqual(sphere.pose.position.y, base.y, places=6)
        # Every primitive of ~markers is drawn where ~markers has it, among them the door of
        # point_goal.yaml's task (door_x 4).
        door = [m for m in prims.markers if m.ns == "door"]
        self.assertTrue(door and abs(door[0].pose.position.x - 4.0) < 1e-9, "no door at x = 4")
        # The robot's marker is left out: ~markers draws it where the robot is when that message
        # goes out, later than the scene's (the sphere is checked against tf above).
        for p in [m for m in prims.markers[1:] if m.ns != "robot"]:
            self.assertTrue(any(abs(m.pose.position.x - p.pose.position.x) +
                                abs(m.pose.position.y - p.pose.position.y) +
                                abs(m.pose.position.z - p.pose.position.z) < 1e-6 for m in shapes),
                            "%s %d (%s) is not in the scene" % (p.ns, p.id, p.text))

    def test_a_late_subscriber_gets_the_whole_scene_at_once(self):
        # Another process (a second subscriber in this one would share its connection).
        probe = ("import rospy; from visualization_msgs.msg import MarkerArray as A; "
                 "rospy.init_node('late', anonymous=True); "
                 "a = rospy.wait_for_message('/sim/scene', A, timeout=%f); "
                 "print(a.markers[0].action, len(a.markers), sum(m.ns == 'point' for m in a.markers))"
                 % TIMEOUT)
        out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                             timeout=2 * TIMEOUT)
        self.assertEqual(out.returncode, 0, out.stderr)
        action, n, robot = map(int, out.stdout.split())
        self.assertEqual(action, Marker.DELETEALL, "a new subscriber's first message is not whole")
        self.assertGreater(n, 5)
        self.assertEqual(robot, 1)

    def test_path_grows_during_a_call_and_starts_over_at_a_reset(self):
        n_path = self.path.count()
        self.assertTrue(self.reset_srv().success)
        # (In realtime the robot may go on with the last command held: a few points already.)
        start = self.path.wait(lambda m: 0 < len(m.points) < 5, start=n_path)
        self.assertIsNotNone(start, "no new path after a reset")
        t0 = time.monotonic()
        n_scene = self.scene.count()
        # Through the door (z = 0.4: x = 4) and past the wall, about 2 wall s at 5x.
        self.door.send_goal(ExecuteSkillGoal(z=[0.4]))
        deadline = time.monotonic() + CALL  # wall clock: sim time only moves with the steps
        while self.door.get_result() is None and time.monotonic() < deadline:
            time.sleep(0.05)
        t1 = time.monotonic()
        self.assertIsNotNone(self.door.get_result(), "the skill call did not end")
        during = [len(m.points) for m in self.path.since(t0, t1) if m.action == Marker.ADD]
        self.assertGreaterEqual(len(during), 2, "fewer than two path updates during the call")
        self.assertEqual(during, sorted(during), "the path shrank during the call")
        self.assertGreater(during[-1], during[0], "the path did not grow during the call")
        # After the call the path ends where the robot is (within a few point spacings).
        base = self.base_xy()
        end = self.path.wait(lambda m: len(m.points) > 10 and abs(m.points[-1].x - base.x) +
                             abs(m.points[-1].y - base.y) < 0.2)
        self.assertIsNotNone(end, "no path ending at the robot's position %s" % base)
        # The moving geoms followed the robot (updates without DELETEALL, only namespace 'point').
        moving = self.scene.wait(lambda a: not full(a) and a.markers, start=n_scene)
        self.assertIsNotNone(moving, "no update of the moving geoms during the call")
        self.assertEqual({m.ns for m in moving.markers}, {"point"})

        self.assertGreater(len(self.path.msgs[-1][1].points), 10)
        n_path = self.path.count()
        self.assertTrue(self.reset_srv().success)
        again = self.path.wait(lambda m: 0 < len(m.points) < 5, start=n_path)
        self.assertIsNotNone(again, "the path did not start over at the reset")


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "sim_scene", SimSceneTest)
