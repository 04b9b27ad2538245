"""A mixin of the rostests that start their own nodes (test_skills_learned.py and the training
loop tests test_train_*_from_bag.py): processes with logs in a temporary folder (ended at
tearDownClass), waits for a real topic connection, skill servers and their clients, synthetic
skill artifacts, and bags recorded by `rosbag record --limit`. Every wait is on a condition with
a generous wall-clock timeout."""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time

import rosgraph
import roslib.packages
import rospy
from mlps_msgs.msg import ExecuteSkillAction
from mlps_skills.client import SimpleActionClient

try:
    from xmlrpc.client import ServerProxy
except ImportError:  # python 2
    from xmlrpclib import ServerProxy

STARTUP = 120.0  # s: nodes start slowly on a loaded machine


def exe(pkg, name):
    found = roslib.packages.find_node(pkg, name)
    assert found, "%s/%s not built" % (pkg, name)
    return found[0]


def truncated_transitions(log, cut, size):
    """The number of transitions a trainer node's log says it trains on from the cut bag `cut`
    of `size` bytes (its truncation warning), or None without that warning."""
    m = re.search(r"bag %s is truncated: rosbag cannot open it \(.*\), read \d+ messages "
                  r"from \d+ of %d bytes \(end of file inside .*\); training on its (\d+) "
                  r"transitions" % (re.escape(cut), size), log)
    if m:
        print(m.group(0))  # in the test's output (the numbers of docs/ros_training_loop.md)
    return int(m.group(1)) if m else None


def cut_file(src, dest, fraction):
    """The first `fraction` of the bytes of src, as dest (a bag cut short); its size."""
    with open(src, "rb") as f:
        data = f.read()
    n = int(len(data) * fraction)
    with open(dest, "wb") as f:
        f.write(data[:n])
    return n


class GraphProcs(object):
    NODE = "/ros_graph_test"  # the test node's name (rospy.init_node)

    @classmethod
    def setUpClass(cls):
        rospy.init_node(cls.NODE.lstrip("/"))
        cls.tmp = tempfile.mkdtemp(prefix=cls.NODE.lstrip("/") + "_")
        cls.procs = []

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            if p.poll() is None:
                p.terminate()
                p.wait(10)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def spawn(self, args, name):
        log = open(os.path.join(self.tmp, name + ".log"), "w")
        p = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
        self.procs.append(p)
        return p

    def log(self, name):
        with open(os.path.join(self.tmp, name + ".log")) as f:
            return f.read()

    def run_node(self, args, name, timeout=2 * STARTUP):
        """Runs a node to its end: (exit code, its log)."""
        p = self.spawn(args, name)
        return p.wait(timeout), self.log(name)

    def wait_connected(self, node, topic, timeout=STARTUP):
        """Waits until `node` has an outgoing connection on `topic` (a subscriber that is really
        connected, not only registered with the master: messages before that are lost)."""
        master = rosgraph.Master(self.NODE)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                _, _, bus = ServerProxy(master.lookupNode(node)).getBusInfo(self.NODE)
                if any(len(c) > 4 and c[2] == "o" and c[4] == topic for c in bus):
                    return
            except Exception:  # node not registered yet
                pass
            time.sleep(0.05)  # polls the graph state; bounded by the deadline above
        self.fail("no connection from %s on %s within %g s" % (node, topic, timeout))

    def record(self, bag, topic, count, publisher):
        """Starts `rosbag record` of `count` messages on topic into bag (it stops by itself after
        them), once it is connected to `publisher`; returns the process (see wait_recorded)."""
        rec = self.spawn(["rosbag", "record", "--tcpnodelay", "-l", str(count), "-O", bag, topic],
                         "record")
        self.wait_connected(publisher, topic)
        return rec

    def wait_recorded(self, rec, count, timeout=STARTUP):
        try:
            rec.wait(timeout)
        except subprocess.TimeoutExpired:
            rec.send_signal(signal.SIGINT)
            rec.wait(timeout)
            self.fail("rosbag did not receive %d messages: %s" % (count, self.log("record")))

    def start_server(self, name, sim, action_ns, skill_dir, reload_period=0.0):
        self.spawn([exe("mlps_skills", "skill_server"), "__name:=" + name, "_sim:=" + sim,
                    "_action_ns:=" + action_ns, "_skill_dir:=" + skill_dir,
                    "_reload_period:=%g" % reload_period], name)
        rospy.wait_for_service("/%s/list_skills" % name, STARTUP)

    def client(self, server):
        c = SimpleActionClient(server, ExecuteSkillAction)
        self.assertTrue(c.wait_for_server(rospy.Duration(STARTUP)), server)
        return c

    def make_artifact(self, d, name, bias_x):
        subprocess.check_call([exe("mlps_skills", "mlps_make_artifact"), "--sim-config",
                               rospy.get_param("~sim_config"), "--out", d, "--name", name,
                               "--bias", "%g,0" % bias_x], stdout=subprocess.DEVNULL)
