#!/usr/bin/env python3
"""rostest: node parameters from a rosparam YAML file are validated like a CLI config. Each case
edits a shipped config, loads it with rosparam's own loader (what <rosparam command="load">
runs) into a fresh node namespace, sets ~rosparam_file as the launch files do, and starts the
node: a bad file must end it with exit code 1 and name the key; the unedited file must start
it. Waits are bounded (a node that hangs instead of exiting fails the test)."""
import os
import subprocess
import tempfile
import unittest

import rosparam
import roslib.packages
import rospy
import rostest

EXIT = 60.0  # s: bound on a refused node's exit (it fails at once; start-up is slow under load)


class NodeParamsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_params")
        cls.tmp = tempfile.mkdtemp(prefix="node_params_")
        cls.count = 0

    def run_node(self, pkg, exe, config, edit, extra=None):
        """Starts `exe` on the edited config under a fresh name; returns (process, name)."""
        with open(config) as f:
            text = edit(f.read())
        NodeParamsTest.count += 1
        name = "/params_%d" % NodeParamsTest.count
        path = os.path.join(self.tmp, "%s_%d.yaml" % (exe, NodeParamsTest.count))
        with open(path, "w") as f:
            f.write(text)
        for params, ns in rosparam.load_file(path, name):
            rosparam.upload_params(ns, params)
        rospy.set_param(name + "/rosparam_file", path)
        for k, v in (extra or {}).items():
            rospy.set_param(name + "/" + k, v)
        binary = roslib.packages.find_node(pkg, exe)[0]
        p = subprocess.Popen([binary, "__name:=" + name[1:]], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        return p, name

    def assert_refused(self, pkg, exe, config, edit, *expected, extra=None):
        p, name = self.run_node(pkg, exe, config, edit, extra)
        try:
            out, _ = p.communicate(timeout=EXIT)
        except subprocess.TimeoutExpired:
            p.kill()
            out, _ = p.communicate()
            self.fail("%s did not stop on a bad config within %g s: %s" % (exe, EXIT, out))
        self.assertEqual(p.returncode, 1, out)
        for e in expected:
            self.assertIn(e, out)
        self.assertIn("parameters under " + name, out)

    def skill(self, edit, *expected):
        self.assert_refused("mlps_skills", "skill_server", rospy.get_param("~skill_config"), edit,
                            *expected)

    def test_an_unknown_key_is_refused(self):
        self.skill(lambda t: t + "feedback_evry: 5\n", "unknown config key(s) feedback_evry")

    def test_a_value_of_the_wrong_type_is_refused(self):
        self.skill(lambda t: t.replace("sim_wait: 5.0", "sim_wait: soon"),
                   "config key 'sim_wait': value 'soon' is invalid")

    def test_a_key_given_twice_is_refused_naming_both_lines(self):
        def twice(t):
            lines = t.splitlines()
            first = next(i for i, l in enumerate(lines) if l.startswith("step_timeout:"))
            return "\n".join(lines + ["step_timeout: 0.5"]) + "\n", first + 1, len(lines) + 1
        with open(rospy.get_param("~skill_config")) as f:
            _, line_a, line_b = twice(f.read())
        self.skill(lambda t: twice(t)[0],
                   "key 'step_timeout' appears twice (lines %d and %d)" % (line_a, line_b))

    def test_a_nested_key_given_twice_is_refused_by_sim_node(self):
        config = rospy.get_param("~sim_config")
        self.assert_refused("mlps_sim", "sim_node", config,
                            lambda t: t.replace("  seed: 0\n", "  seed: 0\n  seed: 3\n", 1),
                            "key 'task.seed' appears twice",
                            extra={"config_dir": os.path.dirname(config)})

    def test_the_valid_file_starts_the_node(self):
        p, name = self.run_node("mlps_skills", "skill_server", rospy.get_param("~skill_config"),
                                lambda t: t)
        try:
            rospy.wait_for_service(name + "/list_skills", EXIT)
            self.assertIsNone(p.poll(), "skill_server exited on the valid file")
        finally:
            p.terminate()
            p.communicate(timeout=EXIT)


if __name__ == "__main__":
    rostest.rosrun("mlps_bringup", "node_params", NodeParamsTest)
