"""Calling mlps_ros skills from Python, as an outside node would.

    import rospy
    from mlps_skills.client import SkillClient, Outcome

    rospy.init_node("my_node")
    skills = SkillClient()                      # /skills/<name> servers, /skill_server/list_skills
    result = skills.call("door", z=[0.4], timeout=30.0,
                         feedback_cb=lambda f: print(f.step, f.return_so_far))
    if result.outcome is Outcome.SUCCEEDED: ...

Every wait is in wall-clock seconds: with /use_sim_time a lockstep simulator's clock only moves
while someone steps it, so a rospy.Duration could wait forever or expire in milliseconds.
A call always returns: the server's outcome, or one of the client-side outcomes NO_SERVER,
CLIENT_TIMEOUT (the goal was canceled) and LOST (the server went away without a result).
"""
import enum
import threading
import time

import actionlib
import rospy
from mlps_msgs.msg import ExecuteSkillAction, ExecuteSkillGoal, ExecuteSkillResult
from mlps_msgs.srv import ListSkills

# Seconds a goal's publisher may have no subscriber before the server counts as gone: a
# reconnect after a transient drop takes well under this.
LOST_GRACE = 2.0
POLL = 0.05  # s between checks while waiting


class SimpleActionClient(actionlib.SimpleActionClient):
    """actionlib's SimpleActionClient without its send race. Its send_goal publishes the goal and
    only then records the goal's handle; a transition that arrives in between (a goal the server
    rejects at once, on a loaded machine) is dropped ("Got a transition callback on a goal handle
    that we're not tracking") and done_cb never runs, so the caller waits out its timeout. Here a
    callback waits until send_goal has recorded the handle."""

    def __init__(self, ns, action_spec):
        self._sending = threading.RLock()  # held by send_goal; callbacks take it first
        actionlib.SimpleActionClient.__init__(self, ns, action_spec)

    def send_goal(self, goal, done_cb=None, active_cb=None, feedback_cb=None):
        with self._sending:
            actionlib.SimpleActionClient.send_goal(self, goal, done_cb, active_cb, feedback_cb)

    def _handle_transition(self, gh):
        with self._sending:
            pass
        actionlib.SimpleActionClient._handle_transition(self, gh)

    def _handle_feedback(self, gh, feedback):
        with self._sending:
            pass
        actionlib.SimpleActionClient._handle_feedback(self, gh, feedback)


def _connected(client):
    """actionlib's own readiness test (a status message from a server that subscribes to our
    goal and cancel topics), without its ROS-time wait."""
    ac = client.action_client
    status = ac.last_status_msg
    if status is None:
        return False
    server = status._connection_header["callerid"]
    return ac.pub_goal.impl.has_connection(server) and ac.pub_cancel.impl.has_connection(server)


class Outcome(enum.IntEnum):
    """ExecuteSkillResult's outcomes, then the client's own (never sent by a server).
    Only SUCCEEDED is a success (src/mlps_skills/README.md, "Outcomes")."""
    UNKNOWN = ExecuteSkillResult.UNKNOWN        # 0: no outcome set (never sent by skill_server)
    SUCCEEDED = ExecuteSkillResult.SUCCEEDED
    TIMED_OUT = ExecuteSkillResult.TIMED_OUT    # the skill ran its whole duration
    FAILED = ExecuteSkillResult.FAILED          # the episode ended without success (fell, ...)
    PREEMPTED = ExecuteSkillResult.PREEMPTED    # canceled, or replaced by a newer goal
    REJECTED = ExecuteSkillResult.REJECTED      # a bad goal; the message says why
    ABORTED = ExecuteSkillResult.ABORTED        # the server could not run it (no simulator, ...)
    NO_SERVER = 100       # no action server within the connect timeout
    CLIENT_TIMEOUT = 101  # no result within the call's timeout; the goal was canceled
    LOST = 102            # the server disappeared mid-call

    @classmethod
    def of(cls, value):
        """The Outcome of a result's outcome value; UNKNOWN for one this client does not know."""
        try:
            return cls(value)
        except ValueError:
            return cls.UNKNOWN


class SkillResult(object):
    """A call's typed outcome plus the server's result fields (zero when it sent none)."""

    def __init__(self, outcome, message="", steps=0, total_return=0.0, final_observation=None,
                 wall_s=0.0):
        self.outcome = outcome
        self.message = message
        self.steps = steps
        self.total_return = total_return
        self.final_observation = final_observation
        self.wall_s = wall_s

    @property
    def succeeded(self):
        return self.outcome is Outcome.SUCCEEDED

    def __repr__(self):
        return "SkillResult(%s, steps=%d, return=%.3f, %r)" % (
            self.outcome.name, self.steps, self.total_return, self.message)


def _from_result(result, wall_s, outcome=None, note=""):
    if result is None:
        return SkillResult(outcome, note, wall_s=wall_s)
    message = result.message + ("; " + note if note else "")
    return SkillResult(outcome if outcome is not None else Outcome.of(result.outcome), message,
                       result.steps, result.total_return, result.final_observation, wall_s)


class SkillCall(object):
    """One goal in flight: cancel() it, or wait() for its SkillResult."""

    def __init__(self, client, goal, timeout, feedback_cb):
        self._client = client
        self._timeout = timeout
        self._done = threading.Event()
        self._result = None
        self._cancel_requested = False
        self._start = time.monotonic()
        client.send_goal(goal, done_cb=self._on_done, feedback_cb=feedback_cb)

    def _on_done(self, _state, result):
        self._result = result
        self._done.set()

    def done(self):
        return self._done.is_set()

    def cancel(self):
        """Asks the server to stop; wait() then returns PREEMPTED (or the outcome that won)."""
        self._cancel_requested = True
        self._client.cancel_goal()

    def wait(self, grace=5.0):
        """Blocks until the result, the call's timeout (then cancels and waits up to `grace` s for
        the server to confirm) or the server's loss. Never longer than timeout + grace."""
        deadline = None if self._timeout is None else self._start + self._timeout
        unconnected_since = None
        while not self._done.wait(POLL):
            now = time.monotonic()
            if rospy.is_shutdown():
                return SkillResult(Outcome.LOST, "rospy shut down", wall_s=now - self._start)
            if self._client.action_client.pub_goal.get_num_connections() == 0:
                unconnected_since = unconnected_since or now
                if now - unconnected_since > LOST_GRACE:
                    self._client.stop_tracking_goal()
                    return SkillResult(Outcome.LOST, "the action server went away",
                                       wall_s=now - self._start)
            else:
                unconnected_since = None
            if deadline is not None and now > deadline:
                self._client.cancel_goal()
                self._done.wait(grace)
                note = "no result within %.3g s; canceled" % self._timeout
                return _from_result(self._result, time.monotonic() - self._start,
                                    Outcome.CLIENT_TIMEOUT, note)
        wall = time.monotonic() - self._start
        if self._result is None:  # actionlib ended the goal without a result (LOST/RECALLED)
            return SkillResult(Outcome.LOST, "the goal ended without a result", wall_s=wall)
        return _from_result(self._result, wall)


class SkillClient(object):
    """The skills of one skill_server: by name on <action_ns>/<name>, by index k on
    <action_ns>/execute; skills() lists them from <server_node>/list_skills."""

    def __init__(self, action_ns="/skills", server_node="/skill_server", connect_timeout=30.0):
        self.action_ns = action_ns.rstrip("/")
        self.server_node = server_node.rstrip("/")
        self.connect_timeout = connect_timeout
        self._clients = {}
        self._lock = threading.Lock()
        self._why = ""  # why the last _client() returned None early ("" = timeout)

    def _client(self, server):
        """A connected (race-free) SimpleActionClient for <action_ns>/<server>, or None after the timeout
        (or when it cannot be made: the ROS master is unreachable; self._why says so)."""
        with self._lock:
            c = self._clients.get(server)
            if c is None:
                try:  # talks to the master (parameters, registration)
                    c = SimpleActionClient(self.action_ns + "/" + server, ExecuteSkillAction)
                except (OSError, rospy.ROSException) as e:
                    self._why = "cannot reach the ROS master to make a client (%s)" % e
                    return None
                self._clients[server] = c
        self._why = ""
        # Not SimpleActionClient.wait_for_server: its timeout is ROS time, which under a lockstep
        # simulator stands still while nobody steps it, so a missing server would hang forever.
        deadline = time.monotonic() + self.connect_timeout
        while not _connected(c):
            if time.monotonic() > deadline or rospy.is_shutdown():
                return None
            time.sleep(POLL)
        return c

    def skills(self, timeout=10.0):
        """The served skills (mlps_msgs/SkillInfo: name, k, kind, z_dim, z bounds, duration)."""
        service = self.server_node + "/list_skills"
        rospy.wait_for_service(service, timeout)
        return list(rospy.ServiceProxy(service, ListSkills)().skills)

    def send(self, skill=None, z=(), k=None, max_steps=0, timeout=60.0, feedback_cb=None):
        """Starts a call (by name, or by index k through <action_ns>/execute) and returns its
        SkillCall; None when no server answered within connect_timeout."""
        if (skill is None) == (k is None):
            raise ValueError("give a skill name or an index k, not both or neither")
        server = skill if skill is not None else "execute"
        client = self._client(server)
        if client is None:
            return None
        goal = ExecuteSkillGoal(skill="", k=int(k or 0), z=[float(v) for v in z],
                                max_steps=int(max_steps))
        return SkillCall(client, goal, timeout, feedback_cb)

    def call(self, skill=None, z=(), k=None, max_steps=0, timeout=60.0, feedback_cb=None):
        """Runs one skill call to its end and returns its SkillResult (never raises on a failed
        call: the outcome says what happened). timeout: wall-clock seconds, None for no limit."""
        start = time.monotonic()
        handle = self.send(skill, z, k, max_steps, timeout, feedback_cb)
        if handle is None:
            name = skill if skill is not None else "execute"
            why = self._why or "within %.3g s" % self.connect_timeout
            return SkillResult(Outcome.NO_SERVER, "no action server %s/%s %s" % (
                self.action_ns, name, why), wall_s=time.monotonic() - start)
        return handle.wait()


__all__ = ["Outcome", "SkillCall", "SkillClient", "SkillResult"]
