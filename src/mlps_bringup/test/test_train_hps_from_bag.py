#!/usr/bin/env python3
"""rostest of the HPS training loop with bags (launched by test/train_hps_from_bag.test):
hps_node's recorded decisions (/hps_node/transition, exploring solves) -> rosbag record ->
hps_trainer_node (bags only, it ends by itself at the bag's end) -> a policy -> hps_node ~reload
-> hps_node decides with it (the reply names the new artifact, and the same first state gets
another critic value and decision than under the fixture policy). A bag cut short trains on the
transitions it holds and the trainer says how many; a bag from another course (other state dims)
is refused before any update, naming the dims. Every wait is on a condition with a wall-clock
timeout (ros_graph_test.py, test_hps_solve.py)."""
import os
import re
import unittest

import rosbag
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import HpsTransition, SolveGoal
from std_srvs.srv import Trigger

from ros_graph_test import STARTUP, GraphProcs, cut_file, exe, truncated_transitions
from test_hps_solve import decisions_and_solve, solve_once

COUNT = 48  # recorded transitions (decisions): a dozen exploring solves of <= 4 decisions
START_STEPS = 16  # hps_train's schedule, made small: updates from the 16th transition on


class TrainHpsFromBagTest(GraphProcs, unittest.TestCase):
    NODE = "/test_train_hps_from_bag"

    @classmethod
    def setUpClass(cls):
        super(TrainHpsFromBagTest, cls).setUpClass()
        cls.decisions, cls.solve = decisions_and_solve(cls.NODE.lstrip("/"))
        # The launch's experiment with a small start_steps and batch (relative paths resolved).
        src = rospy.get_param("~experiment")
        with open(src) as f:
            e = yaml.safe_load(f)
        e["env"]["family_config"] = os.path.join(os.path.dirname(src), e["env"]["family_config"])
        e["train"].update(start_steps=START_STEPS, batch_size=START_STEPS)
        cls.experiment = os.path.join(cls.tmp, "experiment.yaml")
        with open(cls.experiment, "w") as f:
            yaml.safe_dump(e, f)
        cls.bag = None

    def recorded_bag(self):
        """COUNT transitions of exploring solves, recorded once and shared by the tests."""
        if TrainHpsFromBagTest.bag:
            return TrainHpsFromBagTest.bag
        bag = os.path.join(self.tmp, "decisions.bag")
        rec = self.record(bag, "/hps_node/transition", COUNT, "/hps_node")
        for _ in range(4 * COUNT):  # each solve records one transition per decision (>= 1)
            if rec.poll() is not None:
                break
            state, r = solve_once(self.solve, SolveGoal(reset=True, explore=True))
            self.assertEqual(state, GoalStatus.SUCCEEDED, r)
        self.wait_recorded(rec, COUNT)
        TrainHpsFromBagTest.bag = bag
        return bag

    def train(self, name, bags, out_dir):
        """hps_trainer_node on `bags` alone: (exit code, its log)."""
        rospy.set_param("/" + name, {"experiment": self.experiment, "topics": [], "bags": bags,
                                     "out_dir": out_dir, "artifact_every": 1000})
        return self.run_node([exe("mlps_hps", "hps_trainer_node"), "__name:=" + name], name)

    def first_decision(self):
        """The deterministic policy's first decision from one start (a seeded reset)."""
        n = self.decisions.count()
        state, r = solve_once(self.solve, SolveGoal(reset=True, use_seed=True, seed=7,
                                                    max_decisions=1))
        self.assertEqual(state, GoalStatus.SUCCEEDED, r)
        d = self.decisions.wait(lambda d: True, 30, start=n)
        self.assertIsNotNone(d, "no decision on /hps_node/decision")
        return d

    def test_a_recorded_decisions_train_the_policy_hps_node_reloads(self):
        bag = self.recorded_bag()
        out = os.path.join(self.tmp, "trained")
        code, log = self.train("hps_trainer", [bag], out)
        self.assertEqual(code, 0, log)
        self.assertIn("read %d transitions" % COUNT, log)
        self.assertIn("done after %d transitions (%d updates, the end of the bags)"
                      % (COUNT, COUNT - START_STEPS + 1), log)
        artifact = os.path.join(out, "artifact")
        self.assertTrue(os.path.exists(os.path.join(artifact, "hps.yaml")))

        before = self.first_decision()  # the fixture policy
        launched = rospy.get_param("/hps_node/artifact")
        try:
            rospy.set_param("/hps_node/artifact", artifact)
            r = rospy.ServiceProxy("/hps_node/reload", Trigger)()
            self.assertTrue(r.success, r.message)
            self.assertEqual(r.message, "loaded %s, acting with it now (no solve active)" % artifact)
            after = self.first_decision()
        finally:
            rospy.set_param("/hps_node/artifact", launched)
            rospy.ServiceProxy("/hps_node/reload", Trigger)()
        self.assertEqual(list(after.state), list(before.state))  # the same start ...
        self.assertNotEqual(after.q, before.q)  # ... valued by the trained critic
        self.assertNotEqual((after.k, list(after.z_unit)), (before.k, list(before.z_unit)))

    def test_b_a_bag_cut_short_trains_on_what_it_holds_and_says_so(self):
        full = self.recorded_bag()
        cut = os.path.join(self.tmp, "cut.bag")
        size = cut_file(full, cut, 0.7)
        code, log = self.train("hps_trainer_cut", [cut], os.path.join(self.tmp, "from_cut"))
        self.assertEqual(code, 0, log)
        n = truncated_transitions(log, cut, size)
        self.assertIsNotNone(n, log)
        self.assertGreater(n, COUNT // 4)
        self.assertLess(n, COUNT)
        self.assertIn("done after %d transitions" % n, log)

    def test_c_a_bag_from_another_course_is_refused_before_any_update(self):
        other = os.path.join(self.tmp, "other_course.bag")
        with rosbag.Bag(other, "w") as b:
            for i in range(3):
                b.write("/hps_node/transition",
                        HpsTransition(algorithm="hps", step=i, state=[0.0] * 5, k=0,
                                      z_stored=[0.0] * 2, next_state=[0.0] * 5), rospy.Time(1 + i))
        out = os.path.join(self.tmp, "from_other")
        code, log = self.train("hps_trainer_other", [other], out)
        self.assertEqual(code, 1, log)
        print("".join(l for l in log.splitlines(True) if "refused before any update" in l))
        self.assertIn("bag %s refused before any update (%s): transition 1: state dims 5 / 5, the "
                      "experiment's high-level state has 3" % (other, self.experiment), log)
        self.assertNotIn("updates", log)
        self.assertFalse(os.path.exists(os.path.join(out, "artifact")))


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "train_hps_from_bag", TrainHpsFromBagTest)
