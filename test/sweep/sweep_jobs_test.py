"""The job layer of the sweeps (scripts/sweep_jobs.py), local back end:
dependencies, one retry, failure reports that keep the other results,
--resume, missing outputs and progress lines. Jobs are small shell commands
that count their own runs in a file, so every claim is checked on disk."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import sweep_jobs  # noqa: E402


def shell(key, script, outputs=(), after=(), inputs=()):
    # Every run appends the key to runs.txt (in the work directory).
    return sweep_jobs.Job(key, ["/bin/sh", "-c", "echo %s >> runs.txt; %s" % (key, script)], inputs=inputs,
                          outputs=outputs, after=after)


class SweepJobsTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.work = self.tmp.name
        self.lines = []

    def tearDown(self):
        self.tmp.cleanup()

    def run_jobs(self, jobs, resume=False, parallel=2):
        return sweep_jobs.run_jobs(jobs, self.work, local_jobs=parallel, resume=resume, log=self.lines.append,
                                   name="test")

    def runs(self):
        with open(os.path.join(self.work, "runs.txt")) as f:
            return [line.strip() for line in f]

    def read(self, rel):
        with open(os.path.join(self.work, rel)) as f:
            return f.read()

    def test_dependencies_run_first_and_results_keep_the_jobs_order(self):
        jobs = [shell("b", "cat a/x.txt > b.txt; echo B >> b.txt", outputs=["b.txt"], after=["a"], inputs=["a/x.txt"]),
                shell("a", "sleep 0.2; echo A > a/x.txt", outputs=["a/x.txt"]),
                shell("c", "echo C > c.txt", outputs=["c.txt"])]
        results = self.run_jobs(jobs)
        self.assertEqual(list(results), ["b", "a", "c"])
        self.assertTrue(all(r.ok for r in results.values()))
        self.assertEqual(self.read("b.txt"), "A\nB\n")
        runs = self.runs()
        self.assertLess(runs.index("a"), runs.index("b"))
        self.assertEqual(sorted(runs), ["a", "b", "c"])

    def test_a_failing_job_is_retried_once(self):
        # Fails on its first run only (the flag file appears then).
        flaky = shell("flaky", "if [ -e flag ]; then echo ok > out.txt; else touch flag; exit 3; fi",
                      outputs=["out.txt"])
        results = self.run_jobs([flaky])
        self.assertTrue(results["flaky"].ok)
        self.assertEqual(results["flaky"].attempts, 2)
        self.assertEqual(self.runs(), ["flaky", "flaky"])
        self.assertTrue(any("retrying once" in line for line in self.lines))

    def test_a_job_that_fails_twice_is_reported_and_the_others_are_kept(self):
        jobs = [shell("bad", "echo broken model file >&2; exit 1", outputs=["bad.txt"]),
                shell("needs_bad", "echo x > y.txt", outputs=["y.txt"], after=["bad"]),
                shell("good", "echo fine > good.txt", outputs=["good.txt"])]
        results = self.run_jobs(jobs)
        self.assertFalse(results["bad"].ok)
        self.assertEqual(results["bad"].attempts, 2)
        self.assertEqual(results["bad"].returncode, 1)
        self.assertFalse(results["needs_bad"].ok)
        self.assertTrue(results["good"].ok)
        self.assertEqual(self.read("good.txt"), "fine\n")
        self.assertEqual(self.runs().count("bad"), 2)
        self.assertNotIn("needs_bad", self.runs())
        report = "\n".join(self.lines)
        self.assertIn("FAILED bad", report)
        self.assertIn("broken model file", report)  # its output
        self.assertIn("echo broken model file", report)  # its command line
        self.assertIn("skipped needs_bad", report)
        self.assertEqual(sweep_jobs.report_failures(results, "test"), 2)

    def test_resume_runs_only_what_did_not_finish(self):
        jobs = [shell("one", "echo 1 > one.txt", outputs=["one.txt"]),
                shell("two", "[ -e fixed ] || exit 1; echo 2 > two.txt", outputs=["two.txt"]),
                shell("three", "cat two.txt > three.txt", outputs=["three.txt"], after=["two"])]
        first = self.run_jobs(jobs)
        self.assertEqual([r.ok for r in first.values()], [True, False, False])
        open(os.path.join(self.work, "fixed"), "w").close()
        second = self.run_jobs(jobs, resume=True)
        self.assertTrue(all(r.ok for r in second.values()))
        self.assertTrue(second["one"].resumed)
        # The first sweep runs one and two side by side (either may start first),
        # two twice (the retry); the resumed sweep runs only two, then three.
        self.assertEqual(sorted(self.runs()[:3]), ["one", "two", "two"])
        self.assertEqual(self.runs()[3:], ["two", "three"])
        self.assertEqual(self.read("three.txt"), "2\n")
        # A finished job whose output has gone is run again.
        os.remove(os.path.join(self.work, "one.txt"))
        self.run_jobs(jobs, resume=True)
        self.assertEqual(self.runs()[-1], "one")
        self.assertEqual(len(self.runs()), 6)

    def test_a_changed_command_is_not_taken_as_finished(self):
        self.run_jobs([shell("j", "echo a > j.txt", outputs=["j.txt"])])
        self.run_jobs([shell("j", "echo b > j.txt", outputs=["j.txt"])], resume=True)
        self.assertEqual(self.read("j.txt"), "b\n")

    def test_a_missing_output_is_a_failure(self):
        results = self.run_jobs([shell("lazy", "true", outputs=["never.txt"])])
        self.assertFalse(results["lazy"].ok)
        self.assertIn("never.txt", results["lazy"].output)

    def test_an_earlier_output_is_removed_before_a_run(self):
        # evaluate --summary appends: a retried or resumed job must not see its old file.
        with open(os.path.join(self.work, "summary.csv"), "w") as f:
            f.write("old row\n")
        self.run_jobs([shell("append", "echo new row >> summary.csv", outputs=["summary.csv"])])
        self.assertEqual(self.read("summary.csv"), "new row\n")

    def test_progress_shows_done_total_elapsed_and_time_left(self):
        self.run_jobs([shell("p%d" % i, "echo > p%d.txt" % i, outputs=["p%d.txt" % i]) for i in range(3)])
        progress = [line for line in self.lines if " done, " in line]
        self.assertEqual(len(progress), 3)
        self.assertIn("3/3 done", progress[-1])
        self.assertIn("elapsed", progress[-1])
        self.assertIn("left", progress[-1])

    def test_a_missing_tool_fails_cleanly(self):
        results = self.run_jobs([sweep_jobs.Job("t", ["/nonexistent/teach", "--help"], outputs=["x"])])
        self.assertFalse(results["t"].ok)
        self.assertEqual(results["t"].returncode, 127)

    def test_bad_graphs_are_refused(self):
        with self.assertRaises(ValueError):
            self.run_jobs([shell("a", "true"), shell("a", "true")])
        with self.assertRaises(ValueError):
            self.run_jobs([shell("a", "true", after=["ghost"])])


if __name__ == "__main__":
    unittest.main()
