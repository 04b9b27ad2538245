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

from test_hps_solve import decisions_and_solve
from test_hps_solve_make_coffee import solve_makes_coffee

SKILLS = ("push", "button", "return", "reach", "pull")  # gripper_make_coffee_pilot_skills.yaml
LEARNED = ("push", "button")


class HpsSolveMakeCoffeePilotTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.decisions, cls.solve = decisions_and_solve("test_hps_solve_make_coffee_pilot")

    def test_makes_coffee_with_the_learned_skills(self):
        r, ds = solve_makes_coffee(self, self.decisions, self.solve)
        self.assertLessEqual(r.steps, 8)
        for d in ds:
            self.assertEqual(SKILLS[d.k], d.skill)
        # Five calls each finish one subtask; the learned push and button do the first two.
        done = [d.skill for d in ds if d.subtask_done]
        self.assertEqual(len(done), 5, [d.skill for d in ds])
        self.assertEqual(done[:2], ["push", "button"], [d.skill for d in ds])
        for d in ds:
            if d.skill in LEARNED:
                self.assertEqual(len(d.z), 4, d)  # the learned skills' z in R^4


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "hps_solve_make_coffee_pilot", HpsSolveMakeCoffeePilotTest)
