#!/usr/bin/env python3
"""rostest: skill_server's actions and services against a running lockstep sim_node.

Robust under load (2 shared cores): every wait is on a condition (an action result, feedback,
an observation) with a generous wall-clock timeout, never a fixed sleep; the timeouts bound a
hang, they are not the behaviour under test (the cancel latency bound is)."""
import threading
import time
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import (ExecuteSkillAction, ExecuteSkillActionFeedback, ExecuteSkillGoal,
                           ExecuteSkillResult, Observation)
from mlps_msgs.srv import ListSkills, ResetEnv
from mlps_skills.client import SimpleActionClient

R = ExecuteSkillResult
STARTUP = 120.0  # s: nodes start slowly on a loaded machine
RESULT = 120.0   # s: bound on any one skill call (they take well under a second idle)


class SkillServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skill_server")
        cls.latest = None
        cls.obs_cond = threading.Condition()
        rospy.Subscriber("/sim/observation", Observation, cls.on_obs, tcp_nodelay=True)
        # Feedback straight from the topic, per goal id: the action client drops feedback that it
        # processes after the result (another connection, another thread), which a fast call
        # makes likely under load; on the topic every message arrives, in order.
        cls.door_feedback = {}
        rospy.Subscriber("/skills/door/feedback", ExecuteSkillActionFeedback, cls.on_door_feedback,
                         queue_size=None, tcp_nodelay=True)
        cls.clients = {}
        # Wall-clock deadlines: with /use_sim_time a rospy.Duration would wait on a sim clock
        # that stands still until someone steps the sim.
        deadline = time.monotonic() + STARTUP
        for name in ("door", "go", "execute"):
            c = SimpleActionClient("/skills/" + name, ExecuteSkillAction)
            while not c.wait_for_server(rospy.Duration(0.5)):
                assert time.monotonic() < deadline and not rospy.is_shutdown(), "no /skills/" + name
            cls.clients[name] = c
        rospy.wait_for_service("/sim/reset", STARTUP)
        rospy.wait_for_service("/skill_server/list_skills", STARTUP)
        cls.reset_srv = rospy.ServiceProxy("/sim/reset", ResetEnv)
        assert cls.wait_obs(lambda o: True, STARTUP), "no /sim/observation"

    @classmethod
    def on_obs(cls, msg):
        with cls.obs_cond:
            cls.latest = msg
            cls.obs_cond.notify_all()

    @classmethod
    def on_door_feedback(cls, msg):
        with cls.obs_cond:
            cls.door_feedback.setdefault(msg.status.goal_id.id, []).append(msg.feedback)
            cls.obs_cond.notify_all()

    @classmethod
    def wait_door_feedback(cls, goal_id, count, timeout):
        with cls.obs_cond:
            cls.obs_cond.wait_for(lambda: len(cls.door_feedback.get(goal_id, [])) >= count, timeout)
            return list(cls.door_feedback.get(goal_id, []))

    @classmethod
    def wait_obs(cls, pred, timeout):
        """Waits until the latest observation satisfies pred."""
        with cls.obs_cond:
            return cls.obs_cond.wait_for(lambda: cls.latest is not None and pred(cls.latest), timeout)

    def reset(self):
        res = self.reset_srv()
        self.assertTrue(res.success, res.message)
        return res.observation

    @staticmethod
    def send(client, goal, feedback_cb=None):
        """Sends a goal; returns an event set when its result arrives. Timeouts are wall-clock:
        rospy.Duration would be sim time, which runs ~100x faster than the wall in lockstep
        (and stands still when nobody steps)."""
        done = threading.Event()
        client.send_goal(goal, done_cb=lambda state, result: done.set(), feedback_cb=feedback_cb)
        return done

    def call(self, name, z, skill="", k=0, max_steps=0, timeout=RESULT):
        feedback = []
        c = self.clients[name]
        done = self.send(c, ExecuteSkillGoal(skill=skill, k=k, z=z, max_steps=max_steps), feedback.append)
        self.assertTrue(done.wait(timeout), "no result from /skills/" + name)
        return c.get_state(), c.get_result(), feedback

    def test_list_skills(self):
        skills = rospy.ServiceProxy("/skill_server/list_skills", ListSkills)().skills
        self.assertEqual([s.name for s in skills], ["door", "go"])
        self.assertEqual([s.k for s in skills], [0, 1])
        self.assertEqual(skills[0].z_dim, 1)
        self.assertEqual(list(skills[1].z_lower), [-1.0, -1.0])
        self.assertEqual(skills[0].duration, 300)

    def test_call_succeeds_with_feedback(self):
        start = self.reset()
        state, result, _ = self.call("door", [0.4])
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, R.SUCCEEDED)
        self.assertGreater(result.steps, 10)
        self.assertGreater(result.total_return, 0.0)
        self.assertTrue(result.final_observation.success)
        self.assertEqual(result.final_observation.episode, start.episode)
        self.assertEqual(result.final_observation.step, result.steps)
        # feedback_every 5: after steps 5, 10, ... before the last one (which has the result).
        goal_id = self.clients["door"].gh.comm_state_machine.action_goal.goal_id.id
        expected = (result.steps - 1) // 5
        feedback = self.wait_door_feedback(goal_id, expected, RESULT)
        self.assertEqual([f.step for f in feedback], [5 * (i + 1) for i in range(expected)])
        self.assertEqual([f.observation.step for f in feedback[:3]], [5, 10, 15])

    def test_cancel_is_preempted_quickly_and_leaves_the_sim_still(self):
        self.reset()
        c = self.clients["door"]
        got_feedback = threading.Event()
        done = self.send(c, ExecuteSkillGoal(z=[-0.9], max_steps=10000),  # a wrong door: runs long
                         lambda f: got_feedback.set())
        self.assertTrue(got_feedback.wait(RESULT))
        t0 = time.monotonic()
        c.cancel_goal()
        self.assertTrue(done.wait(RESULT))
        latency = time.monotonic() - t0
        self.assertLess(latency, 1.0, "PREEMPTED must arrive within 1 s of the cancel")
        self.assertEqual(c.get_state(), GoalStatus.PREEMPTED)
        result = c.get_result()
        self.assertEqual(result.outcome, R.PREEMPTED)
        self.assertIn("canceled", result.message)
        # The final observation is the sim's state: it reaches our subscriber too ...
        final = result.final_observation
        self.assertTrue(self.wait_obs(lambda o: (o.episode, o.step) >= (final.episode, final.step), RESULT))
        # ... and no command follows it. (A window is the only way to see that nothing comes;
        # it can miss a late command under load, never fail a correct server.)
        self.assertFalse(self.wait_obs(lambda o: (o.episode, o.step) > (final.episode, final.step), 0.3),
                         "the sim stepped after the PREEMPTED result")
        self.assertEqual(self.latest.step, final.step)
        self.assertFalse(self.latest.done)

    def test_bad_goals_are_rejected_and_the_server_keeps_serving(self):
        bad = [
            ("door", dict(z=[0.1, 0.2]), "expects z of length 1"),
            ("door", dict(z=[float("nan")]), "not finite"),
            ("door", dict(z=[float("inf")]), "not finite"),
            ("door", dict(z=[0.1], skill="fly"), "/skills/fly"),
            ("execute", dict(z=[0.1], skill="fly"), "door, go"),
            ("execute", dict(z=[], k=7), "k = 7"),
            ("go", dict(z=[0.1, 0.1], max_steps=10 ** 6), "max_steps"),
        ]
        for server, kw, expected in bad:
            state, result, _ = self.call(server, **kw)
            self.assertEqual(state, GoalStatus.REJECTED, (server, kw))
            self.assertEqual(result.outcome, R.REJECTED)
            self.assertIn(expected, result.message)
        self.reset()
        state, result, _ = self.call("execute", [0.4], k=0)  # door by k
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)

    def test_out_of_bounds_z_is_clipped_and_said_so(self):
        self.reset()
        # go is relative to the start: x clipped to +1 (10 m right), well inside the corridor.
        state, result, _ = self.call("go", [1.5, 0.2])
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertIn("clipped", result.message)

    def test_step_limit_and_episode_end(self):
        self.reset()
        state, result, _ = self.call("door", [0.4], max_steps=7)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(result.outcome, R.TIMED_OUT)
        self.assertEqual(result.steps, 7)
        # Walking into the wall until the episode's horizon (3000) ends it: FAILED with the reason.
        state, result, _ = self.call("door", [-0.9], max_steps=10000)
        self.assertEqual(result.outcome, R.FAILED, result.message)
        self.assertIn("timeout", result.message)
        # A goal on the ended episode fails at once and says to reset; after a reset it works.
        state, result, _ = self.call("door", [0.4])
        self.assertEqual(result.outcome, R.FAILED)
        self.assertIn("reset", result.message)

    def test_outcome_contract_as_a_client_sees_it(self):
        """src/mlps_skills/README.md, "Outcomes": each outcome with its actionlib terminal state.
        ABORTED (sim_node gone, server shutdown) is covered by skills_launch_sim_crash.test and
        skill_server_signals.test. Bound: each call within RESULT s of wall time."""
        # A result nobody filled in (outcome 0) reads as UNKNOWN, never as success.
        self.assertEqual(R().outcome, R.UNKNOWN)
        outcomes = [R.UNKNOWN, R.SUCCEEDED, R.TIMED_OUT, R.FAILED, R.PREEMPTED, R.REJECTED, R.ABORTED]
        self.assertEqual(len(set(outcomes)), len(outcomes))
        self.assertEqual(R.UNKNOWN, 0)
        rows = []
        self.reset()
        state, result, _ = self.call("door", [0.4])  # through the door: the episode's success
        rows.append(("subtask done", result.outcome, state))
        self.reset()
        state, result, _ = self.call("go", [0.5, 0.5], max_steps=3)  # go needs more than 3 steps
        rows.append(("step limit", result.outcome, state))
        state, result, _ = self.call("door", [0.1, 0.2])
        rows.append(("bad goal", result.outcome, state))
        c = self.clients["door"]
        started = threading.Event()
        done = self.send(c, ExecuteSkillGoal(z=[-0.9], max_steps=10000), lambda f: started.set())
        self.assertTrue(started.wait(RESULT))
        c.cancel_goal()
        self.assertTrue(done.wait(RESULT))
        rows.append(("canceled", c.get_result().outcome, c.get_state()))
        state, result, _ = self.call("door", [-0.9], max_steps=10000)  # into the wall to the horizon
        rows.append(("episode ended", result.outcome, state))
        self.assertEqual(rows, [
            ("subtask done", R.SUCCEEDED, GoalStatus.SUCCEEDED),
            # The skill ran out of steps before its subtask was done: not a success, for SMACH's
            # SimpleActionState ('aborted') as for BehaviorTree.ROS (FAILURE).
            ("step limit", R.TIMED_OUT, GoalStatus.ABORTED),
            ("bad goal", R.REJECTED, GoalStatus.REJECTED),
            ("canceled", R.PREEMPTED, GoalStatus.PREEMPTED),
            ("episode ended", R.FAILED, GoalStatus.ABORTED),
        ])

    def test_reset_between_goals(self):
        self.reset()
        state, result, _ = self.call("go", [0.1, 0.2])
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        obs = self.reset()
        state, result, _ = self.call("door", [0.4])
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.final_observation.episode, obs.episode)

    def test_new_goal_preempts_the_active_one(self):
        self.reset()
        first = self.clients["door"]
        started = threading.Event()
        first_done = self.send(first, ExecuteSkillGoal(z=[-0.9], max_steps=10000), lambda f: started.set())
        self.assertTrue(started.wait(RESULT))
        state, result, _ = self.call("go", [0.1, -0.1])
        self.assertTrue(first_done.wait(RESULT))
        self.assertEqual(first.get_state(), GoalStatus.PREEMPTED)
        self.assertIn("preempted by a new goal on /skills/go", first.get_result().message)
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)


if __name__ == "__main__":
    rostest.rosrun("mlps_hps", "test_skill_server", SkillServerTest)
