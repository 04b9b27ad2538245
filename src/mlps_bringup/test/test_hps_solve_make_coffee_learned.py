#!/usr/bin/env python3
"""rostest of make-coffee through ROS over learned coffee skills (launched by
test/hps_solve_make_coffee_learned.test): hps_node with the shipped final policy calls the learned
push, chain button and return (MLPS policies served by skill_server from their artifacts; the
learned reach is served too) and the scripted pull, and makes the coffee in its 5 calls, each
finishing a subtask, as hps_eval measured in-process (100 of 100 episodes on layout 3;
docs/experiments/coffee_skills.md). make_coffee counts the button only with the mug upright under
the spout and ends the episode at a tipped mug, so a success is coffee in the mug. Waits are on
events with wall-clock timeouts (test_hps_solve.py says why)."""
import unittest

import rostest

from test_hps_solve import decisions_and_solve
from test_hps_solve_make_coffee import solve_makes_coffee

SKILLS = ("push", "button", "return", "reach", "pull")  # gripper_make_coffee_learned_skills.yaml
PARAMETERIZED = ("push", "button")  # learned, z in R^4; return and reach are discrete


class HpsSolveMakeCoffeeLearnedTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.decisions, cls.solve = decisions_and_solve("test_hps_solve_make_coffee_learned")

    def test_makes_coffee_with_the_learned_skills(self):
        r, ds = solve_makes_coffee(self, self.decisions, self.solve)
        self.assertLessEqual(r.steps, 5)
        for d in ds:
            self.assertEqual(SKILLS[d.k], d.skill)
        # Each of the five calls finishes a subtask; the learned push, button and return do the
        # first three.
        done = [d.skill for d in ds if d.subtask_done]
        self.assertEqual(len(done), 5, [d.skill for d in ds])
        self.assertEqual(done[:3], ["push", "button", "return"], [d.skill for d in ds])
        for d in ds:
            if d.skill in PARAMETERIZED:
                self.assertEqual(len(d.z), 4, d)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "hps_solve_make_coffee_learned", HpsSolveMakeCoffeeLearnedTest)
