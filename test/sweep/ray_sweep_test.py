"""The sweeps' Ray back end gives the local back end's results: a Ray head on
127.0.0.1 with two worker CPUs (`ray start --head --port P --num-cpus 2`,
started and always stopped by this test) runs `scripts/reproduce --quick`,
and every CSV it writes equals the one of the same sweep on local processes.

Needs Ray in the venv of `scripts/setup --with-ray` (scripts/test installs it)
and the teach and evaluate tools in $BAYES_IMITATION_BIN."""
import csv
import filecmp
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import sweep_jobs  # noqa: E402

# Ray swaps 127.0.0.1 for the address of the machine's primary interface
# (ray._private.services.resolve_ip_for_localhost) unless it runs as a
# single-machine cluster: this keeps every Ray socket on the loopback.
RAY_ENV = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0", "RAY_USAGE_STATS_ENABLED": "0"}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def summary_without_wall_time(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.pop("wall_s", None)
    return rows


class RaySweepTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.ray = os.path.join(sweep_jobs.ray_venv(), "bin", "ray")
        if not os.access(cls.ray, os.X_OK):
            raise AssertionError("no Ray at %s: run scripts/setup --with-ray" % cls.ray)
        cls.bin = os.environ.get("BAYES_IMITATION_BIN") or os.path.join(
            SOURCE, "build", "bayes_imitation", "devel", "lib", "bayes_imitation")
        cls.tmp = tempfile.mkdtemp(prefix="ray_sweep_test_")
        # Ray's unix sockets need a short path.
        cls.ray_tmp = tempfile.mkdtemp(prefix="rst", dir="/tmp")
        cls.env = dict(os.environ, **RAY_ENV)
        cls.port = free_port()
        cls.address = "127.0.0.1:%d" % cls.port
        cls.head_log = open(os.path.join(cls.tmp, "ray_head.log"), "w")
        # --block keeps `ray start` in the foreground; its own session lets
        # the test stop exactly the processes it started.
        cls.head = subprocess.Popen(
            [cls.ray, "start", "--head", "--port", str(cls.port), "--num-cpus", "2", "--node-ip-address",
             "127.0.0.1", "--temp-dir", cls.ray_tmp, "--include-dashboard=false", "--disable-usage-stats", "--block"],
            stdout=cls.head_log, stderr=subprocess.STDOUT, env=cls.env, start_new_session=True)
        try:
            cls.wait_for_head()
        except BaseException:
            cls.stop_head()
            raise

    @classmethod
    def wait_for_head(cls):
        deadline = time.time() + 180
        while time.time() < deadline:
            if cls.head.poll() is not None:
                raise AssertionError("ray start exited: " + open(cls.head_log.name).read())
            if "Ray runtime started" in open(cls.head_log.name).read():
                return
            time.sleep(0.5)
        raise AssertionError("Ray head not up in 180 s: " + open(cls.head_log.name).read())

    @classmethod
    def stop_head(cls):
        if cls.head.poll() is None:
            os.killpg(cls.head.pid, signal.SIGTERM)
            try:
                cls.head.wait(timeout=30)
            except subprocess.TimeoutExpired:
                pass
        try:  # whatever of the head's session is still there
            os.killpg(cls.head.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        cls.head.wait()
        cls.head_log.close()
        shutil.rmtree(cls.ray_tmp, ignore_errors=True)

    @classmethod
    def tearDownClass(cls):
        cls.stop_head()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def sweep(self, out, *backend):
        cmd = ["/usr/bin/python3", os.path.join(SOURCE, "scripts", "reproduce"), "--quick", "--no-report",
               "--out", out, "--bin", self.bin] + list(backend)
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                              env=self.env, timeout=1200)
        self.assertEqual(proc.returncode, 0, proc.stdout[-5000:])
        return proc.stdout

    def test_ray_back_end_writes_the_local_back_ends_csvs(self):
        local = os.path.join(self.tmp, "local")
        on_ray = os.path.join(self.tmp, "ray")
        with open(self.head_log.name) as f:
            self.assertIn("Local node IP: 127.0.0.1", f.read())  # the loopback, not the machine's address
        local_log = self.sweep(local, "--jobs", "2")
        ray_log = self.sweep(on_ray, "--ray-address", self.address)
        self.assertIn("on the local back end", local_log)
        self.assertIn("on the ray back end (2 at a time)", ray_log)  # the head's 2 CPUs
        for name in ("results.csv", "teaching.csv"):
            self.assertTrue(filecmp.cmp(os.path.join(local, name), os.path.join(on_ray, name), shallow=False), name)
        with open(os.path.join(local, "results.csv")) as f:
            self.assertGreater(len(f.readlines()), 100)
        # Every file the jobs wrote: models, logs, per-trial, trajectory, cell
        # and route CSVs; the summaries up to their wall-time column.
        compared = 0
        local_work, ray_work = os.path.join(local, "work"), os.path.join(on_ray, "work")
        for root, dirs, files in os.walk(local_work):
            dirs[:] = [d for d in dirs if d != sweep_jobs.MARKERS]
            for name in files:
                rel = os.path.relpath(os.path.join(root, name), local_work)
                other = os.path.join(ray_work, rel)
                self.assertTrue(os.path.exists(other), rel)
                if name.startswith("summary_"):
                    self.assertEqual(summary_without_wall_time(os.path.join(root, name)),
                                     summary_without_wall_time(other), rel)
                else:
                    self.assertTrue(filecmp.cmp(os.path.join(root, name), other, shallow=False), rel)
                compared += 1
        self.assertGreater(compared, 250)


if __name__ == "__main__":
    unittest.main()
