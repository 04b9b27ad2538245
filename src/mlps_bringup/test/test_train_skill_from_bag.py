#!/usr/bin/env python3
"""rostest of the skill training loop with bags (launched by test/train_skill_from_bag.test):
collector -> sim_node's Transitions -> rosbag record -> trainer_node (bags only, it ends by
itself after max_rounds) -> the artifact in the folder a running skill_server serves -> ~reload
-> the server serves the new artifact (ListSkills reports its meta-test z bounds, not the old
artifact's, and a goal runs on it). A bag cut short trains on the transitions it holds and the
trainer says how many; a bag from another robot is refused before any update, naming the
mismatch and the dims. Live and paced, a collector and trainer_node keep one task visit per
round. The collector tells sim_node each episode's collection phase, which its Transitions
carry with the task visit. Every wait is on a condition (ros_graph_test.py)."""
import os
import re
import threading
import unittest

import rosbag
import rospy
import rostest
import yaml
from mlps_msgs.msg import ExecuteSkillGoal, Transition
from mlps_msgs.srv import ListSkills, ResetEnv
from std_srvs.srv import Trigger

from ros_graph_test import STARTUP, GraphProcs, cut_file, exe, truncated_transitions

TASKS, HORIZON, ROUNDS = 4, 60, 2  # the collector's pass: 4 tasks x one 60-step episode, twice
COUNT = TASKS * HORIZON * ROUNDS


class TrainSkillFromBagTest(GraphProcs, unittest.TestCase):
    NODE = "/test_train_skill_from_bag"

    @classmethod
    def setUpClass(cls):
        super(TrainSkillFromBagTest, cls).setUpClass()
        cls.bag = None

    def recorded_bag(self):
        """One bag of COUNT Transitions collected with random actions, shared by the tests."""
        if TrainSkillFromBagTest.bag:
            return TrainSkillFromBagTest.bag
        bag = os.path.join(self.tmp, "transitions.bag")
        rec = self.record(bag, "/sim/transition", COUNT, "/sim")
        code, log = self.run_node([exe("mlps_skills", "collector"), "__name:=collector",
                                   "_sim:=/sim", "_tasks:=%d" % TASKS,
                                   "_steps_prior:=%d" % HORIZON, "_steps_posterior:=0",
                                   "_steps_extra_posterior:=0", "_rounds:=%d" % ROUNDS],
                                  "collector", STARTUP)
        self.assertEqual(code, 0, log)
        self.wait_recorded(rec, COUNT)
        TrainSkillFromBagTest.bag = bag
        return bag

    def train(self, name, bags, out_dir, min_per_task=HORIZON):
        """trainer_node on `bags` alone, one round of 5 updates: (exit code, its log)."""
        # Lists cannot go through roscpp's _name:=value (they arrive as strings): set the
        # private parameters on the master instead.
        rospy.set_param("/" + name, {"skill_config": rospy.get_param("~skill_config"),
                                     "topics": [], "bags": bags, "out_dir": out_dir,
                                     "max_rounds": 1, "updates_per_round": 5,
                                     "min_transitions_per_task": min_per_task})
        return self.run_node([exe("mlps_skills", "trainer_node"), "__name:=" + name], name)

    def test_a_bag_trains_the_artifact_a_running_server_reloads(self):
        bag = self.recorded_bag()
        skills = os.path.join(self.tmp, "skills")  # the server's skill_dir = the trainer's out_dir
        os.makedirs(skills)
        self.make_artifact(os.path.join(skills, "point_goal"), "point_goal", 0.3)
        self.start_server("loop_server", "/sim", "/loop", skills)
        list_skills = rospy.ServiceProxy("/loop_server/list_skills", ListSkills)
        before = list_skills().skills[0]
        self.assertEqual(before.name, "point_goal")

        code, log = self.train("trainer", [bag], skills)
        self.assertEqual(code, 0, log)
        self.assertIn("read %d transitions" % COUNT, log)
        self.assertNotIn("truncated", log)
        self.assertIn("round 1", log)
        with open(os.path.join(skills, "point_goal", "skill.yaml")) as f:
            meta = yaml.safe_load(f)
        self.assertEqual(meta["provenance"]["metrics"]["bounds_meta_test"], 1)
        lower, upper = meta["bounds"]["lower"], meta["bounds"]["upper"]
        # Not yet served: the server still reports the synthetic artifact's bounds.
        self.assertEqual(list(list_skills().skills[0].z_lower), list(before.z_lower))

        r = rospy.ServiceProxy("/loop_server/reload", Trigger)()
        self.assertTrue(r.success, r.message)
        self.assertIn("skill 'point_goal': loaded", r.message)
        self.assertIn("applied now", r.message)
        after = list_skills().skills[0]
        self.assertEqual(after.z_dim, 2)
        for got, want in zip(list(after.z_lower) + list(after.z_upper), lower + upper):
            self.assertAlmostEqual(got, want, places=9)  # the trained artifact's meta-test bounds
        self.assertNotEqual(list(after.z_lower) + list(after.z_upper),
                            list(before.z_lower) + list(before.z_upper))
        # And it acts: one goal at the centre of the new bounds.
        rospy.ServiceProxy("/sim/reset", ResetEnv)()
        c = self.client("/loop/point_goal")
        c.send_goal(ExecuteSkillGoal(z=[(lo + hi) / 2 for lo, hi in zip(lower, upper)],
                                     max_steps=20))
        self.assertTrue(c.wait_for_result(rospy.Duration(STARTUP)))
        self.assertGreater(c.get_result().steps, 0, c.get_result().message)

    def test_b_a_bag_cut_short_trains_on_what_it_holds_and_says_so(self):
        full = self.recorded_bag()
        cut = os.path.join(self.tmp, "cut.bag")
        size = cut_file(full, cut, 0.8)  # every task's first episode, part of the second pass
        out = os.path.join(self.tmp, "from_cut")
        code, log = self.train("trainer_cut", [cut], out)
        self.assertEqual(code, 0, log)
        n = truncated_transitions(log, cut, size)
        self.assertIsNotNone(n, log)
        self.assertGreater(n, COUNT // 2)
        self.assertLess(n, COUNT)
        self.assertIn("read %d transitions" % n, log)
        self.assertIn("round 1", log)
        self.assertTrue(os.path.exists(os.path.join(out, "point_goal", "skill.yaml")))

    def test_c_a_bag_from_another_robot_is_refused_before_any_update(self):
        ant = os.path.join(self.tmp, "ant.bag")
        with rosbag.Bag(ant, "w") as b:
            for i in range(5):
                b.write("/sim/transition", Transition(robot="ant", family="goal", task_id=0,
                                                      step=i, obs=[0.0] * 29, next_obs=[0.0] * 29,
                                                      action=[0.0] * 8), rospy.Time(1 + i))
        out = os.path.join(self.tmp, "from_ant")
        code, log = self.train("trainer_ant", [ant], out)
        self.assertEqual(code, 1, log)
        print("".join(l for l in log.splitlines(True) if "refused before any update" in l))
        self.assertIn("bag %s refused before any update: transition 1 (ant x goal, task 0): "
                      "transition recorded on ant x goal, the skill 'point_goal' trains on "
                      "point x goal (obs 29, next_obs 29, action 8 entries; the skill's env "
                      "(point x goal) has obs " % ant, log)
        self.assertNotIn("round", log)
        self.assertFalse(os.path.exists(os.path.join(out, "point_goal")))

    def test_d_paced_collection_takes_one_visit_per_round(self):
        """Live and paced (collector visits_per_artifact 1, trainer_node new_transitions_per_round
        HORIZON): after the initial pass each round gets one task visit's transitions, as
        mlps_train's iterations do; unpaced, the collector would run on at the sim's pace."""
        out = os.path.join(self.tmp, "paced")
        rospy.set_param("/paced_trainer", {
            "skill_config": rospy.get_param("~skill_config"), "topics": ["/sim/transition"],
            "out_dir": out, "max_rounds": 4, "updates_per_round": 5, "artifact_every": 1,
            "min_transitions_per_task": HORIZON, "new_transitions_per_round": HORIZON})
        trainer = self.spawn([exe("mlps_skills", "trainer_node"), "__name:=paced_trainer"],
                             "paced_trainer")
        collector = self.spawn([exe("mlps_skills", "collector"), "__name:=paced_collector",
                                "_sim:=/sim", "_tasks:=%d" % TASKS, "_steps_prior:=%d" % HORIZON,
                                "_steps_posterior:=0", "_steps_extra_posterior:=0", "_rounds:=0",
                                "_visits_per_artifact:=1", "_artifact:=" + out + "/point_goal"],
                               "paced_collector")
        code = trainer.wait(2 * STARTUP)
        collector.terminate()
        collector.wait(10)
        log = self.log("paced_trainer")
        self.assertEqual(code, 0, log)
        counts = [int(n) for n in re.findall(r"round \d+: (\d+) transitions", log)]
        self.assertEqual(len(counts), 4, log)
        self.assertGreaterEqual(counts[0], TASKS * HORIZON, log)  # every task's initial data
        for before, after in zip(counts, counts[1:]):
            # One visit: whole episodes until HORIZON steps, so at least HORIZON, under two
            # episodes' worth.
            self.assertGreaterEqual(after - before, HORIZON, counts)
            self.assertLess(after - before, 2 * HORIZON, counts)

    def test_e_transitions_carry_the_collectors_phase_and_visit(self):
        """trainer_node keeps extra-posterior transitions out of the encoder's context and starts
        a fresh context per visit (StreamTrainer.ExtraPosterior...): that needs each Transition
        to say its phase (prior, then extra posterior within a visit) and its visit."""
        got, cv = [], threading.Condition()

        def on_transition(m):
            with cv:
                got.append((m.task_id, m.visit, m.phase))
                cv.notify_all()

        sub = rospy.Subscriber("/sim/transition", Transition, on_transition, tcp_nodelay=True)
        self.wait_connected("/sim", "/sim/transition")
        code, log = self.run_node([exe("mlps_skills", "collector"), "__name:=phase_collector",
                                   "_sim:=/sim", "_tasks:=2", "_steps_prior:=%d" % HORIZON,
                                   "_steps_posterior:=0", "_steps_extra_posterior:=%d" % HORIZON,
                                   "_rounds:=1"], "phase_collector")
        self.assertEqual(code, 0, log)
        steps = int(re.findall(r"round 1 done: \d+ episodes \(\d+ with posterior z\), (\d+) steps",
                               log)[-1])
        with cv:
            self.assertTrue(cv.wait_for(lambda: len(got) >= steps, STARTUP), (len(got), steps))
        sub.unregister()
        mine = got[-steps:]
        visits = sorted(set(v for _, v, _ in mine))
        self.assertEqual(len(visits), 2, mine[:3])  # one visit per task
        for task, visit in zip((0, 1), visits):
            phases = [p for t, v, p in mine if v == visit]
            self.assertTrue(all(t == task for t, v, _ in mine if v == visit))
            first_extra = phases.index(Transition.PHASE_EXTRA_POSTERIOR)
            self.assertGreaterEqual(first_extra, HORIZON, phases)  # the prior phase's steps first
            self.assertEqual(set(phases[:first_extra]), {Transition.PHASE_PRIOR})
            self.assertEqual(set(phases[first_extra:]), {Transition.PHASE_EXTRA_POSTERIOR})


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "train_skill_from_bag", TrainSkillFromBagTest)
