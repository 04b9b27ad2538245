#!/usr/bin/env python3
"""rostest: every name of the solve.launch graph follows ROS naming (REP 144,
ROS/Patterns/Conventions): each segment of a node, topic, service or parameter name is lowercase
letters, digits and underscores and starts with a letter; every parameter of a node is private
(under the node's name), apart from ROS's own globals. The graph is up once hps_node offers
~reload (it waits for the other two); the wait is bounded."""
import re
import unittest

import rosgraph
import rospy
import rostest

STARTUP = 150.0
SEGMENT = re.compile(r"^[a-z][a-z0-9_]*$")
NODES = ("/skills_manager", "/sim", "/skill_server", "/hps_node")  # the manager: solve.launch colocate
# ROS's own: roslaunch's bookkeeping, the master's and the shared sim-time switch.
GLOBAL_PARAMS = ("/use_sim_time", "/run_id", "/rosdistro", "/rosversion")
ROS_OWN = ("/rosout", "/rosout_agg", "/clock", "/tf", "/diagnostics")


def bad_segments(name):
    return [s for s in name.strip("/").split("/") if not SEGMENT.match(s)]


class RosNamesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_ros_names")
        rospy.wait_for_service("/hps_node/reload", STARTUP)
        cls.master = rosgraph.Master("/test_ros_names")
        pubs, subs, srvs = cls.master.getSystemState()
        cls.topics = sorted({t for t, _ in pubs + subs})
        cls.services = sorted(s for s, _ in srvs)
        cls.nodes = sorted({n for _, ns in pubs + subs + srvs for n in ns})
        cls.params = sorted(cls.master.getParamNames())

    def check(self, kind, names):
        bad = {n: bad_segments(n) for n in names if bad_segments(n)}
        self.assertEqual(bad, {}, "%s names off ROS naming: %s" % (kind, bad))

    def test_nodes(self):
        for n in NODES:
            self.assertIn(n, self.nodes)
        self.check("node", [n for n in self.nodes if n != "/test_ros_names"])

    def test_topics_and_services(self):
        ours = [t for t in self.topics if t not in ROS_OWN]
        self.assertIn("/skills/execute/goal", ours)
        self.check("topic", ours)
        # roscpp/rospy add ~get_loggers and ~set_logger_level to every node.
        self.check("service", [s for s in self.services
                               if not s.endswith(("/get_loggers", "/set_logger_level"))])

    def test_parameters_are_private_and_well_named(self):
        ours = [p for p in self.params
                if p not in GLOBAL_PARAMS and not p.startswith("/roslaunch/")]
        outside = [p for p in ours if not p.startswith(tuple(n + "/" for n in NODES))]
        self.assertEqual(outside, [], "node parameters outside a node's private namespace")
        self.assertIn("/skill_server/sim", ours)
        self.check("parameter", ours)


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "ros_names", RosNamesTest)
