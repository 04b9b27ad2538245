#!/usr/bin/env python3
"""rostest of make-coffee through ROS (launched by test/hps_solve_make_coffee.test): hps_node with
the shipped make-coffee policy calls the scripted coffee skills on skill_server and makes the
coffee in its 5 calls, each call finishing one subtask (push, button, return, reach, pull) in
order; a skill called out of order, or with a z of the wrong size, ends with a clear outcome
and leaves the subtask where it was. Waits are on events with wall-clock timeouts
(test_hps_solve.py says why)."""
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from mlps_msgs.msg import SolveGoal
from mlps_msgs.srv import ResetEnv
from mlps_skills.client import Outcome, SkillClient
from test_hps_solve import SOLVE_TIMEOUT, decisions_and_solve, solve_once

SKILLS = ("push", "button", "return", "reach", "pull")  # gripper_make_coffee_scripted_skills.yaml


def solve_makes_coffee(test, decisions, solve):
    """One Solve from a reset; asserts the coffee was made (+5 per subtask, +100 at the end) and
    returns the result and the decisions it published (shared with the pilot's test)."""
    n_dec = decisions.count()
    state, r = solve_once(solve, SolveGoal(reset=True))
    test.assertEqual(state, GoalStatus.SUCCEEDED, r)
    test.assertTrue(r.success, r)
    test.assertEqual(r.reason, "success")
    test.assertAlmostEqual(r.total_return, 125.0, places=6)
    last = decisions.wait(lambda d: d.done, 30, start=n_dec)
    test.assertIsNotNone(last, "no final decision on /hps_node/decision")
    ds = decisions.since(n_dec)
    test.assertEqual(len(ds), r.steps, [d.skill for d in ds])
    test.assertTrue(ds[-1].success, ds[-1])
    return r, ds


class HpsSolveMakeCoffeeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.decisions, cls.solve = decisions_and_solve("test_hps_solve_make_coffee")

    def test_a_makes_coffee_one_subtask_per_call(self):
        r, ds = solve_makes_coffee(self, self.decisions, self.solve)
        self.assertEqual(r.steps, 5)
        for i, d in enumerate(ds):
            self.assertEqual(SKILLS[d.k], d.skill)
            self.assertEqual(d.outcome_name, "SUCCEEDED", d)
            self.assertTrue(d.subtask_done, d)  # each call ends one subtask of the five
            self.assertAlmostEqual(d.reward, 105.0 if i == 4 else 5.0)
            self.assertEqual(d.done, i == 4)
        # The policy's state counts the calls made (`decisions`, its last entry), as in training.
        self.assertEqual([d.state[-1] for d in ds], [0.0, 1.0, 2.0, 3.0, 4.0])

    def test_b_a_skill_out_of_order_or_with_a_bad_z_ends_clearly(self):
        rospy.wait_for_service("/sim/reset", 60)
        self.assertTrue(rospy.ServiceProxy("/sim/reset", ResetEnv)().success)
        skills = SkillClient(connect_timeout=60.0)
        r = skills.call("push", z=[0.1], timeout=SOLVE_TIMEOUT)
        self.assertEqual(r.outcome, Outcome.REJECTED, r)
        self.assertIn("expects z of length 2; got 1", r.message)
        r = skills.call("reach", z=[0.2], timeout=SOLVE_TIMEOUT)
        self.assertEqual(r.outcome, Outcome.REJECTED, r)
        self.assertIn("expects z of length 0", r.message)
        # Pull while the subtask is push: the skill runs its whole duration, the subtask stays.
        r = skills.call("pull", z=[0.0, 0.0], timeout=SOLVE_TIMEOUT)
        self.assertEqual(r.outcome, Outcome.TIMED_OUT, r)
        self.assertEqual(r.steps, 500)
        obs = r.final_observation
        self.assertFalse(obs.done or obs.subtask_done, obs)
        entry = next(e for e in obs.layout if e.name == "subtask")
        self.assertEqual(list(obs.data[entry.start:entry.start + entry.size]), [1.0, 0, 0, 0, 0])
        # ... and the right skill after it still does the subtask.
        r = skills.call("push", z=[-0.753, 0.512], timeout=SOLVE_TIMEOUT)
        self.assertEqual(r.outcome, Outcome.SUCCEEDED, r)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "hps_solve_make_coffee", HpsSolveMakeCoffeeTest)
