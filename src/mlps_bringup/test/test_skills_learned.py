#!/usr/bin/env python3
"""rostest: record a bag of collected Transitions -> trainer_node -> artifact (with meta-test
bounds) -> skill_server; and hot reload of an artifact between goals (never during one).

Robust under load: every wait is on a condition (a connection, a process exit, a result,
feedback) with a generous timeout; rosbag stops by itself after the expected message count."""
import os
import threading
import unittest

import rosbag
import yaml
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ListSkills, ResetEnv
from std_srvs.srv import Trigger

from ros_graph_test import STARTUP, GraphProcs, exe


class LearnedSkillsTest(GraphProcs, unittest.TestCase):
    NODE = "/test_skills_learned"

    def test_bag_to_trainer_to_served_artifact(self):
        bag = os.path.join(self.tmp, "transitions.bag")
        # 4 tasks x 1 episode of the 60-step horizon = 240 transitions, random actions (no
        # artifact yet). rosbag stops by itself after 240 messages (--limit).
        rec = self.record(bag, "/sim/transition", 240, "/sim")
        collector = self.spawn([exe("mlps_skills", "collector"), "__name:=collector", "_sim:=/sim",
                                "_tasks:=4", "_steps_prior:=60", "_steps_posterior:=0",
                                "_steps_extra_posterior:=0", "_rounds:=1"], "collector")
        self.assertEqual(collector.wait(STARTUP), 0, self.log("collector"))
        self.wait_recorded(rec, 240)
        with rosbag.Bag(bag) as b:
            msgs = [m for _, m, _ in b.read_messages(topics=["/sim/transition"])]
        self.assertEqual(len(msgs), 240)
        self.assertEqual(sorted({m.task_id for m in msgs}), [0, 1, 2, 3])
        self.assertEqual(sum(m.done for m in msgs), 4)

        out = os.path.join(self.tmp, "trained")
        # Lists cannot go through roscpp's _name:=value (they arrive as strings): set the
        # private parameters on the master instead.
        rospy.set_param("/trainer", {"skill_config": rospy.get_param("~skill_config"), "topics": [],
                                     "bags": [bag], "out_dir": out, "max_rounds": 2,
                                     "updates_per_round": 5, "min_transitions_per_task": 60})
        trainer = self.spawn([exe("mlps_skills", "trainer_node"), "__name:=trainer"], "trainer")
        self.assertEqual(trainer.wait(2 * STARTUP), 0, self.log("trainer"))
        self.assertIn("round 2", self.log("trainer"))
        self.assertTrue(os.path.exists(os.path.join(out, "point_goal", "skill.yaml")))
        self.assertTrue(os.path.exists(os.path.join(out, "checkpoint", "state.yaml")))
        # The bounds come from meta-test z (Sec. 3.2), and the artifact says so.
        with open(os.path.join(out, "point_goal", "skill.yaml")) as f:
            meta = yaml.safe_load(f)
        self.assertEqual(meta["provenance"]["metrics"]["bounds_meta_test"], 1)
        self.assertEqual(meta["provenance"]["metrics"]["bounds_samples"], 3 * 4)  # repeats x tasks
        lower, upper = meta["bounds"]["lower"], meta["bounds"]["upper"]
        self.assertEqual(len(lower), 2)
        self.assertTrue(all(lo <= hi for lo, hi in zip(lower, upper)))
        self.assertNotEqual([lower, upper], [[-2.0, -2.0], [2.0, 2.0]])

        self.start_server("learned_server", "/sim", "/learned", out)
        skills = rospy.ServiceProxy("/learned_server/list_skills", ListSkills)().skills
        self.assertEqual([s.name for s in skills], ["point_goal"])
        self.assertEqual(skills[0].z_dim, 2)
        rospy.ServiceProxy("/sim/reset", ResetEnv)()
        c = self.client("/learned/point_goal")
        c.send_goal(ExecuteSkillGoal(z=[0.0, 0.0], max_steps=20))
        self.assertTrue(c.wait_for_result(rospy.Duration(STARTUP)))
        r = c.get_result()
        self.assertIn(r.outcome, (ExecuteSkillResult.TIMED_OUT, ExecuteSkillResult.SUCCEEDED,
                                  ExecuteSkillResult.FAILED), r.message)
        self.assertGreater(r.steps, 0)

        # The collector with the trained artifact: one prior episode, then one whose z is drawn
        # from the posterior that the artifact's encoder infers from it.
        collector = self.spawn([exe("mlps_skills", "collector"), "__name:=collector2", "_sim:=/sim",
                                "_tasks:=1", "_steps_prior:=60", "_steps_posterior:=60",
                                "_steps_extra_posterior:=0", "_rounds:=1",
                                "_artifact:=" + os.path.join(out, "point_goal")], "collector2")
        self.assertEqual(collector.wait(STARTUP), 0, self.log("collector2"))
        self.assertIn("posterior z from its encoder", self.log("collector2"))
        self.assertIn("2 episodes (1 with posterior z), 120 steps", self.log("collector2"))

    def test_hot_reload_swaps_weights_between_goals(self):
        skills = os.path.join(self.tmp, "reload")
        os.makedirs(skills)
        art = os.path.join(skills, "push")
        self.make_artifact(art, "push", 0.3)  # pushes +x
        self.start_server("reload_server", "/sim_long", "/reload", skills, reload_period=0.2)
        c = self.client("/reload/push")
        rospy.ServiceProxy("/sim_long/reset", ResetEnv)()

        def run(max_steps):
            c.send_goal(ExecuteSkillGoal(z=[0.0, 0.0], max_steps=max_steps))
            self.assertTrue(c.wait_for_result(rospy.Duration(STARTUP)))
            r = c.get_result()
            self.assertEqual(r.outcome, ExecuteSkillResult.TIMED_OUT, r.message)
            return r.final_observation.data[0]

        x0 = rospy.ServiceProxy("/sim_long/reset", ResetEnv)().observation.data[0]
        x1 = run(30)
        self.assertGreater(x1 - x0, 0.3)

        # A long goal is active while the artifact is replaced: it keeps the old weights.
        feedback = []
        fed = threading.Condition()

        def on_feedback(f):
            with fed:
                feedback.append(f.observation.data[0])
                fed.notify_all()

        def wait_feedback(count, timeout=STARTUP):
            with fed:
                return fed.wait_for(lambda: len(feedback) >= count, timeout)

        c.send_goal(ExecuteSkillGoal(z=[0.0, 0.0], max_steps=100000), feedback_cb=on_feedback)
        self.assertTrue(wait_feedback(1))
        self.make_artifact(art, "push", -0.3)  # pushes -x
        res = rospy.ServiceProxy("/reload_server/reload", Trigger)()
        self.assertTrue(res.success, res.message)
        self.assertIn("next goal", res.message)
        n = len(feedback)
        self.assertTrue(wait_feedback(n + 5), "the active goal stalled after the reload")
        self.assertEqual(c.get_state(), GoalStatus.ACTIVE)
        c.cancel_goal()
        self.assertTrue(c.wait_for_result(rospy.Duration(STARTUP)))
        self.assertGreater(len(feedback), n)
        after = feedback[n - 1:]
        self.assertTrue(all(b >= a - 0.05 for a, b in zip(after, after[1:])),  # wall contact jitter
                        "x decreased during the active goal: new weights applied mid-goal")
        x2 = c.get_result().final_observation.data[0]

        x3 = run(30)  # the next goal uses the new weights
        self.assertLess(x3 - x2, -0.3)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skills_learned", LearnedSkillsTest)
