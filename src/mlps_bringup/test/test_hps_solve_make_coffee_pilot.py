#!/usr/bin/env python3
"""rostest of make-coffee through ROS over learned coffee skills (launched by
test/hps_solve_make_coffee_pilot.test): hps_node with the shipped pilot policy calls the learned
push and button (MLPS policies served by skill_server from their artifacts) and the scripted
return, reach and pull, and makes the coffee within its 8 calls, as hps_eval measured in-process
(100 of 100 episodes on layout 3 in 6 calls: push, a second push that takes the hand off the
mug and leaves it under the spout, button, return, then pull twice: the scripted pull's approach
to the mug also ends the reach subtask; docs/experiments/coffee_skills.md). make_coffee counts
the button only with the mug under the spout, so a success is coffee in the mug. Waits are on events with
wall-clock timeouts (test_hps_solve.py says why)."""
import unittest

import rostest
from actionlib_msgs.msg import GoalStatus

from mlps_msgs.msg import SolveGoal
from test_hps_solve import decisions_and_solve, solve_once

SKILLS = ("push", "button", "return", "reach", "pull")  # gripper_make_coffee_pilot_skills.yaml
LEARNED = ("push", "button")


class HpsSolveMakeCoffeePilotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.decisions, cls.solve = decisions_and_solve("test_hps_solve_make_coffee_pilot")

    def test_makes_coffee_with_the_learned_skills(self):
        n_dec = self.decisions.count()
        state, r = solve_once(self.solve, SolveGoal(reset=True))
        self.assertEqual(state, GoalStatus.SUCCEEDED, r)
        self.assertTrue(r.success, r)
        self.assertEqual(r.reason, "success")
        self.assertAlmostEqual(r.total_return, 125.0, places=6)  # +5 per subtask, +100 at the end
        self.assertLessEqual(r.steps, 8)
        last = self.decisions.wait(lambda d: d.done, 30, start=n_dec)
        self.assertIsNotNone(last, "no final decision on /hps_node/decision")
        ds = self.decisions.since(n_dec)
        self.assertEqual(len(ds), r.steps, [d.skill for d in ds])
        for d in ds:
            self.assertEqual(SKILLS[d.k], d.skill)
        # Five calls each finish one subtask; the learned push and button do the first two.
        done = [d.skill for d in ds if d.subtask_done]
        self.assertEqual(len(done), 5, [d.skill for d in ds])
        self.assertEqual(done[:2], ["push", "button"], [d.skill for d in ds])
        for d in ds:
            if d.skill in LEARNED:
                self.assertEqual(len(d.z), 4, d)  # the learned skills' z in R^4
        self.assertTrue(ds[-1].success, ds[-1])


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "hps_solve_make_coffee_pilot", HpsSolveMakeCoffeePilotTest)
