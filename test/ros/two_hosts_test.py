"""Two machines, one ROS, on two loopback addresses: the robot's side
(run.launch: the simulator standing in for the drivers, imitation_node and
the ROS master) on 127.0.0.2, the operator's station.launch (teleop_keyboard,
in a pseudo-terminal instead of its own xterm; no rviz) on 127.0.0.3, and
this test as a second node of the station. Keys typed at the station's
teleop drive the simulated robot, and the station receives the robot's scans
and the explanation topic. Every node advertises its own side's address, so
each connection crossed from one address to the other.

Each side's address is given as ROS_HOSTNAME, not ROS_IP: roscpp (sim_node,
imitation_node, robot_state_publisher) binds its TCPROS server to 127.0.0.1
only when ROS_IP starts with "127." while it advertises ROS_IP, so with
ROS_IP=127.0.0.2 no peer can connect to its topics (measured: rostopic hz
gets nothing, ss shows 127.0.0.1:PORT). With ROS_HOSTNAME roscpp listens on
every address and rospy on the given one. Between two real machines ROS_IP
and ROS_HOSTNAME both work (docs/two_hosts.md)."""
import os
import pty
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xmlrpc.client

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
ROBOT_IP, STATION_IP = "127.0.0.2", "127.0.0.3"


def free_port():
    with socket.socket() as s:
        s.bind((ROBOT_IP, 0))
        return s.getsockname()[1]


def tool(name):
    bin_dir = os.environ.get("BAYES_IMITATION_BIN") or os.path.join(
        SOURCE, "build", "bayes_imitation", "devel", "lib", "bayes_imitation")
    return os.path.join(bin_dir, name)


class TwoHostsTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="two_hosts_test_")
        self.master_uri = "http://%s:%d" % (ROBOT_IP, free_port())
        self.processes = []
        # A small paper model from a synthetic log: the robot runs it until the operator takes over.
        log = os.path.join(self.tmp, "demo.log")
        model = os.path.join(self.tmp, "demo.model")
        subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "scripts", "make_demo_log"), "-o", log,
                        "--seed", "1"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([tool("learn"), log, "-o", model, "--feature-model", "paper"], check=True,
                       stdout=subprocess.DEVNULL)
        self.model = model

    def tearDown(self):
        for p in reversed(self.processes):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)  # roslaunch's own Ctrl-C: stops its nodes (and the master)
        for p in reversed(self.processes):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def env(self, ip):
        env = dict(os.environ, ROS_MASTER_URI=self.master_uri, ROS_HOSTNAME=ip,
                   ROS_HOME=os.path.join(self.tmp, "ros_home_" + ip))
        env.pop("ROS_IP", None)  # it would win over ROS_HOSTNAME
        return env

    def start(self, cmd, ip, **kw):
        p = subprocess.Popen(cmd, env=self.env(ip), start_new_session=True, **kw)
        self.processes.append(p)
        return p

    def master(self):
        return xmlrpc.client.ServerProxy(self.master_uri)

    def wait_for(self, what, predicate, timeout=60.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            try:
                if predicate():
                    return
            except (OSError, xmlrpc.client.Error):
                pass
            time.sleep(0.2)
        self.fail("timed out waiting for %s\n%s" % (what, self.logs()))

    def logs(self):
        text = ""
        for name in ("robot.log", "station.log"):
            path = os.path.join(self.tmp, name)
            if os.path.exists(path):
                with open(path, errors="replace") as f:
                    text += "--- %s (end)\n%s\n" % (name, f.read()[-3000:])
        return text

    def node_uri(self, name):
        code, _, uri = self.master().lookupNode("/two_hosts_test", name)
        return uri if code == 1 else ""

    def test_station_drives_the_robot_and_sees_its_scans_and_explanations(self):
        robot_log = open(os.path.join(self.tmp, "robot.log"), "w")
        # The robot's computer: roslaunch starts the master at ROS_MASTER_URI itself.
        # Autonomy paused: the robot waits at q0 for the operator's keys.
        self.start(["roslaunch", "--screen", os.path.join(SOURCE, "launch", "run.launch"), "model:=" + self.model, "rviz:=false",
                    "use_sim_time:=false", "start_paused:=true"],
                   ROBOT_IP, stdout=robot_log, stderr=subprocess.STDOUT)
        self.wait_for("imitation_node on the robot", lambda: self.node_uri("/imitation_node"), 90)
        self.wait_for("sim_node on the robot", lambda: self.node_uri("/sim_node"), 30)

        # The station's own listener: this process, a rospy node on the station's address.
        os.environ.update(self.env(STATION_IP))
        import rospy
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan
        from std_msgs.msg import String
        rospy.init_node("two_hosts_test", disable_signals=True)
        got = {"scans": 0, "explanations": [], "odom": []}
        lock = threading.Lock()

        def on_scan(msg):
            with lock:
                got["scans"] += 1

        def on_explanation(msg):
            with lock:
                got["explanations"].append(msg.data)

        def on_odom(msg):
            with lock:
                got["odom"].append((msg.pose.pose.position.x, msg.pose.pose.position.y))

        subs = [rospy.Subscriber("scan", LaserScan, on_scan), rospy.Subscriber("imitation/explanation", String,
                                                                             on_explanation),
                rospy.Subscriber("odom", Odometry, on_odom)]
        self.wait_for("scans at the station", lambda: got["scans"] >= 10, 30)
        self.wait_for("an explanation at the station", lambda: got["explanations"], 30)

        # The operator's station.launch, teleop in a terminal of its own (a pty here).
        master_fd, slave_fd = pty.openpty()
        station_log = open(os.path.join(self.tmp, "station.log"), "w")
        self.start(["roslaunch", os.path.join(SOURCE, "launch", "station.launch"), "rviz:=false", "own_terminal:=false",
                    "key_timeout:=0"], STATION_IP, stdin=slave_fd, stdout=station_log, stderr=subprocess.STDOUT)
        os.close(slave_fd)
        self.wait_for("teleop_keyboard at the station", lambda: self.node_uri("/teleop_keyboard"), 60)
        # Each side advertises its own address: the connections below cross between them.
        self.assertIn("//%s:" % ROBOT_IP, self.node_uri("/imitation_node"))
        self.assertIn("//%s:" % ROBOT_IP, self.node_uri("/sim_node"))
        self.assertIn("//%s:" % STATION_IP, self.node_uri("/teleop_keyboard"))
        self.assertIn("//%s:" % STATION_IP, self.node_uri("/two_hosts_test"))

        # imitation_node subscribes teleop/cmd_vel; wait until it is connected to the station's teleop.
        def teleop_connected():
            _, _, state = self.master().getSystemState("/two_hosts_test")
            publishers = dict(state[0])
            subscribers = dict(state[1])
            return "/teleop_keyboard" in publishers.get("/teleop/cmd_vel", []) and \
                "/imitation_node" in subscribers.get("/teleop/cmd_vel", [])
        self.wait_for("imitation_node subscribed to the station's teleop/cmd_vel", teleop_connected, 30)
        time.sleep(1.0)  # the TCPROS connection after the registration

        # 'k' stops; then 'i' held down for 2 s (a keyboard repeats it, here 10 times a second:
        # the base's 0.6 s cmd_vel watchdog stops a robot that hears nothing) drives forward at 0.5 m/s.
        os.write(master_fd, b"k")
        time.sleep(1.0)
        with lock:
            start = got["odom"][-1]
        for _ in range(20):
            os.write(master_fd, b"i")
            time.sleep(0.1)
        os.write(master_fd, b"k")
        time.sleep(0.5)
        with lock:
            end = got["odom"][-1]
            explanations = list(got["explanations"])
        moved = ((end[0] - start[0]) ** 2 + (end[1] - start[1]) ** 2) ** 0.5
        # 2 s towards 0.5 m/s at 0.3 m/s^2 (robots/p3dx.yaml): about 0.6 m, well over 0.2 m.
        self.assertGreater(moved, 0.2, "the robot did not follow the station's keys: %s -> %s\n%s" % (
            start, end, self.logs()))
        self.assertTrue(all(e for e in explanations), explanations)
        for s in subs:
            s.unregister()
        rospy.signal_shutdown("done")
        os.close(master_fd)


if __name__ == "__main__":
    unittest.main()
