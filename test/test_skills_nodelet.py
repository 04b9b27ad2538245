#!/usr/bin/env python3
"""rostest: skill_server and sim_node as nodelets in one manager (launch/skills_inprocess.launch).

Robust under load (2 shared cores): every wait is on a condition (an action result, feedback on
the topic, a link in the manager's bus info) with a generous wall-clock timeout."""
import threading
import time
import unittest
from xmlrpc.client import ServerProxy

import actionlib
import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillActionFeedback, ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ResetEnv

STARTUP = 120.0  # s: the manager loads both libraries (libtorch) slowly on a loaded machine
RESULT = 120.0   # s: bound on one skill call (well under a second idle)
MANAGER = "/skills_manager"


class SkillsNodeletTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_skills_nodelet")
        cls.cond = threading.Condition()
        cls.feedback = {}
        rospy.Subscriber("/skills/door/feedback", ExecuteSkillActionFeedback, cls.on_feedback,
                         queue_size=None, tcp_nodelay=True)
        cls.client = actionlib.SimpleActionClient("/skills/door", ExecuteSkillAction)
        deadline = time.monotonic() + STARTUP
        while not cls.client.wait_for_server(rospy.Duration(0.5)):
            assert time.monotonic() < deadline and not rospy.is_shutdown(), "no /skills/door"
        rospy.wait_for_service("/sim/reset", STARTUP)
        cls.reset_srv = rospy.ServiceProxy("/sim/reset", ResetEnv)
        cls.feedback_every = rospy.get_param("/skill_server/feedback_every")

    @classmethod
    def on_feedback(cls, msg):
        with cls.cond:
            cls.feedback.setdefault(msg.status.goal_id.id, []).append(msg.feedback)
            cls.cond.notify_all()

    def manager_links(self, topic, direction):
        """The manager's connections on `topic` (direction 'i' or 'o') as (peer, transport)."""
        master = rosgraph.Master("/test_skills_nodelet")
        _, _, bus = ServerProxy(master.lookupNode(MANAGER)).getBusInfo("/test_skills_nodelet")
        return [(c[1], c[3]) for c in bus if len(c) > 4 and c[2] == direction and c[4] == topic]

    def wait_links(self, topic, direction, pred):
        deadline = time.monotonic() + STARTUP
        links = []
        while time.monotonic() < deadline:
            links = self.manager_links(topic, direction)
            if pred(links):
                return links
            time.sleep(0.05)  # polls the graph state; bounded by the deadline above
        self.fail("%s %s links of %s: %s" % (topic, direction, MANAGER, links))

    def test_lockstep_topics_are_intraprocess(self):
        # The deployment property the launch file exists for: commands and observations never
        # leave the manager's process.
        for topic in ("/sim/command", "/sim/observation"):
            links = self.wait_links(topic, "o", lambda ls: ("INTRAPROCESS" in [t for _, t in ls]))
            self.assertIn((MANAGER, "INTRAPROCESS"), links, topic)
        # Observations to skill_server: intra-process, not also over TCP to itself.
        self.assertNotIn((MANAGER, "TCPROS"), self.manager_links("/sim/observation", "o"))

    def test_call_succeeds_with_feedback(self):
        res = self.reset_srv()
        self.assertTrue(res.success, res.message)
        done = threading.Event()
        self.client.send_goal(ExecuteSkillGoal(z=[0.4]), done_cb=lambda s, r: done.set())
        self.assertTrue(done.wait(RESULT), "no result from /skills/door")
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, result.message)
        self.assertEqual(result.outcome, ExecuteSkillResult.SUCCEEDED)
        every = self.feedback_every
        self.assertGreater(result.steps, every)
        self.assertTrue(result.final_observation.success)
        self.assertEqual(result.final_observation.episode, res.observation.episode)
        self.assertEqual(result.final_observation.step, result.steps)
        # Feedback after steps every, 2 every, ... before the last one (which has the result).
        goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id
        expected = (result.steps - 1) // every
        with self.cond:
            self.cond.wait_for(lambda: len(self.feedback.get(goal_id, [])) >= expected, RESULT)
            feedback = list(self.feedback.get(goal_id, []))
        self.assertEqual([f.step for f in feedback], [every * (i + 1) for i in range(expected)])
        self.assertEqual([f.observation.step for f in feedback], [f.step for f in feedback])


if __name__ == "__main__":
    rostest.rosrun("mlps_sim", "test_skills_nodelet", SkillsNodeletTest)
