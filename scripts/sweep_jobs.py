"""The job layer of the sweeps (scripts/reproduce, scripts/compare_models).

A sweep is a list of jobs; a job is one run of a tool (teach, evaluate) with
its arguments and seeds, the files it reads and the files it writes, and the
jobs it waits for. run_jobs() runs them on one of two back ends:

  local  a pool of worker processes on this machine (the default; needs
         nothing but Python)
  ray    tasks on a Ray cluster (`--ray-address auto|HOST:PORT`); Ray comes
         from PyPI through `scripts/setup --with-ray`

Either way a job runs in a directory that holds the files it reads at their
paths relative to the sweep's work directory and writes its files there: the
local back end runs it in the work directory itself; a Ray task gets the
input files' bytes, runs in a temporary directory of its node and returns the
output files' bytes, which the driver writes into the work directory. So the
nodes of a cluster share no file system; they need the tools at the path the
driver passes (the same install on every node) or on their PATH.

A job's results are its output files, so they are the same whichever back
end ran it and in whatever order jobs finished. A job that fails (non-zero
exit, or a declared output missing) is retried once, then reported with its
command line and output; jobs that need its outputs are skipped, all others
go on. A finished job leaves a marker under WORK/.jobs/, so `--resume` runs
only the jobs that have none (and whose outputs are missing).
"""
import collections
import concurrent.futures
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

MARKERS = ".jobs"
SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def ray_venv():
    """Where `scripts/setup --with-ray` puts Ray."""
    return os.environ.get("BAYES_IMITATION_RAY_VENV") or os.path.join(SOURCE, "build", "ray_venv")


def use_ray_venv_if_needed(args):
    """With --ray-address and no Ray in this Python: run the script again
    with the venv's Python (Debian's python3 with Ray added), once."""
    if not args.ray_address:
        return
    try:
        import ray  # noqa: F401
        return
    except ImportError:
        pass
    python = os.path.join(ray_venv(), "bin", "python")
    if os.path.exists(python) and not os.environ.get("BAYES_IMITATION_SWEEP_REEXEC"):
        os.environ["BAYES_IMITATION_SWEEP_REEXEC"] = "1"
        os.execv(python, [python] + sys.argv)
    sys.exit("sweep: --ray-address needs Ray, which is not in %s: run `scripts/setup --with-ray` "
             "(or set BAYES_IMITATION_RAY_VENV to a venv with ray)" % ray_venv())


class Job:
    """One tool run. cmd[0] is the tool (absolute path or name on PATH); file
    arguments are paths relative to the work directory. inputs/outputs are
    such relative paths; after lists keys of jobs whose outputs this job reads.
    weight is the job's expected cost relative to the others (for the ETA)."""

    def __init__(self, key, cmd, inputs=(), outputs=(), after=(), weight=1.0, label=None):
        self.key = key
        self.cmd = [str(c) for c in cmd]
        self.inputs = list(inputs)
        self.outputs = list(outputs)
        self.after = list(after)
        self.weight = float(weight)
        self.label = label or key

    def digest(self):
        text = json.dumps([os.path.basename(self.cmd[0])] + self.cmd[1:] + ["|"] + self.inputs + ["|"] + self.outputs)
        return hashlib.sha1(text.encode()).hexdigest()

    def command_line(self):
        return " ".join(self.cmd)


class JobResult:
    def __init__(self, key, ok, returncode, output, attempts, seconds, resumed=False):
        self.key = key
        self.ok = ok
        self.returncode = returncode
        self.output = output  # stdout + stderr of the last attempt
        self.attempts = attempts
        self.seconds = seconds
        self.resumed = resumed


def add_arguments(parser):
    """The job layer's command-line options, shared by every sweep."""
    parser.add_argument("--ray-address", default=None, metavar="auto|HOST:PORT",
                        help="run the jobs on a Ray cluster (ray.init(address=...); 'auto': the cluster this "
                             "machine belongs to) instead of local processes; needs `scripts/setup --with-ray`")
    parser.add_argument("--resume", action="store_true",
                        help="keep the work directory and run only the jobs that did not finish")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2,
                        help="local back end: jobs at a time (default: number of cores); with Ray, the "
                             "cluster's CPUs decide")


def _run_in(cwd, cmd):
    """Runs cmd in cwd; (return code, stdout + stderr)."""
    try:
        proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, stdin=subprocess.DEVNULL)
        return proc.returncode, proc.stdout
    except OSError as error:  # tool missing or not executable
        return 127, "%s: %s\n" % (cmd[0], error)


def _missing(root, paths):
    return [p for p in paths if not os.path.exists(os.path.join(root, p))]


def _run_local(work, job):
    # As a Ray task's fresh directory: no output of an earlier attempt (an
    # appending tool such as evaluate --summary would add a second row).
    for p in job.outputs:
        path = os.path.join(work, p)
        if os.path.isfile(path):
            os.remove(path)
        os.makedirs(os.path.dirname(path), exist_ok=True)
    code, output = _run_in(work, job.cmd)
    missing = _missing(work, job.outputs) if code == 0 else []
    return code, output, missing


def _remote_body(cmd, inputs, outputs):
    """Runs on a Ray worker: lays out the inputs in a temporary directory,
    runs the tool there and returns (code, output, {path: bytes}, missing)."""
    import os as _os
    import subprocess as _subprocess
    import tempfile as _tempfile
    import shutil as _shutil
    root = _tempfile.mkdtemp(prefix="sweep_job_")
    try:
        for rel, data in inputs.items():
            path = _os.path.join(root, rel)
            _os.makedirs(_os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        for rel in outputs:
            _os.makedirs(_os.path.dirname(_os.path.join(root, rel)), exist_ok=True)
        try:
            proc = _subprocess.run(cmd, cwd=root, stdout=_subprocess.PIPE, stderr=_subprocess.STDOUT,
                                   universal_newlines=True, stdin=_subprocess.DEVNULL)
            code, output = proc.returncode, proc.stdout
        except OSError as error:
            code, output = 127, "%s: %s\n" % (cmd[0], error)
        files, missing = {}, []
        if code == 0:
            for rel in outputs:
                path = _os.path.join(root, rel)
                if _os.path.exists(path):
                    with open(path, "rb") as f:
                        files[rel] = f.read()
                else:
                    missing.append(rel)
        return code, output, files, missing
    finally:
        _shutil.rmtree(root, ignore_errors=True)


class LocalBackend:
    name = "local"

    def __init__(self, work, jobs):
        self.work = work
        self.pool = concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs))
        self.slots = max(1, jobs)

    def submit(self, job):
        return self.pool.submit(_run_local, self.work, job)

    def wait(self, handles):
        done, _ = concurrent.futures.wait(handles, return_when=concurrent.futures.FIRST_COMPLETED)
        return [(h, h.result()) for h in done]

    def shutdown(self):
        self.pool.shutdown(wait=True)


class RayBackend:
    name = "ray"

    def __init__(self, work, address):
        import ray  # use_ray_venv_if_needed() made sure it is there
        self.ray = ray
        self.work = work
        ray.init(address=address, log_to_driver=False)
        # The workers cannot import this file: ship the task's code by value.
        ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
        # One CPU per job: every tool run is single-threaded (evaluate --threads 1).
        self.remote = ray.remote(num_cpus=1, max_retries=0)(_remote_body)
        self.slots = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self.futures = {}

    def submit(self, job):
        inputs = {}
        for rel in job.inputs:
            with open(os.path.join(self.work, rel), "rb") as f:
                inputs[rel] = f.read()
        ref = self.remote.remote(job.cmd, inputs, job.outputs)
        return ref

    def wait(self, handles):
        ready, _ = self.ray.wait(list(handles), num_returns=1)
        results = []
        for ref in ready:
            try:
                code, output, files, missing = self.ray.get(ref)
            except Exception as error:  # the task's worker or node died: a failure like any other
                results.append((ref, (None, "Ray: %s\n" % error, [])))
                continue
            for rel, data in files.items():
                path = os.path.join(self.work, rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                tmp = path + ".part"
                with open(tmp, "wb") as f:
                    f.write(data)
                os.replace(tmp, path)
            results.append((ref, (code, output, missing)))
        return results

    def shutdown(self):
        self.ray.shutdown()


def _marker_path(work, job):
    return os.path.join(work, MARKERS, job.key.replace("/", "__") + ".json")


def _finished_before(work, job):
    path = _marker_path(work, job)
    try:
        with open(path) as f:
            marker = json.load(f)
    except (OSError, ValueError):
        return None
    if marker.get("digest") != job.digest() or _missing(work, job.outputs):
        return None
    return marker


def _write_marker(work, job, result):
    path = _marker_path(work, job)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".part"
    with open(tmp, "w") as f:
        json.dump({"key": job.key, "digest": job.digest(), "cmd": job.cmd, "output": result.output,
                   "seconds": result.seconds, "attempts": result.attempts}, f)
    os.replace(tmp, path)


def _clock(seconds):
    seconds = int(round(seconds))
    return "%d:%02d:%02d" % (seconds // 3600, seconds % 3600 // 60, seconds % 60) if seconds >= 3600 else \
        "%d:%02d" % (seconds // 60, seconds % 60)


def run_jobs(jobs, work, ray_address=None, local_jobs=None, resume=False, log=None, name="sweep"):
    """Runs jobs (dependencies first); returns {key: JobResult} in the jobs'
    order. Prints progress lines to stdout. Never raises for a failed job."""
    log = log or (lambda line: print(line, flush=True))
    keys = [j.key for j in jobs]
    if len(set(keys)) != len(keys):
        raise ValueError("duplicate job keys")
    by_key = {j.key: j for j in jobs}
    for j in jobs:
        for dep in j.after:
            if dep not in by_key:
                raise ValueError("job %s waits for unknown job %s" % (j.key, dep))
    results = collections.OrderedDict()
    start = time.time()
    total_weight = sum(j.weight for j in jobs) or 1.0
    done_weight = 0.0
    resumed = 0
    if resume:
        for j in jobs:
            marker = _finished_before(work, j)
            if marker is not None:
                results[j.key] = JobResult(j.key, True, 0, marker.get("output", ""), 0, 0.0, resumed=True)
                resumed += 1
    todo_weight = sum(j.weight for j in jobs if j.key not in results) or 1.0
    backend = RayBackend(work, ray_address) if ray_address else LocalBackend(work, local_jobs or os.cpu_count() or 2)
    log("[%s] %d jobs on the %s back end (%d at a time)%s" % (
        name, len(jobs), backend.name, backend.slots, ", %d finished before (--resume)" % resumed if resumed else ""))
    pending = [j for j in jobs if j.key not in results]
    running = {}  # handle -> (job, attempt, started)
    failed_keys = set()

    def ready(job):
        return all(dep in results and results[dep].ok for dep in job.after)

    def blocked(job):
        return any(dep in failed_keys for dep in job.after)

    def progress(job, what):
        finished = len(results)
        elapsed = time.time() - start
        rate_done = done_weight
        eta = "?"
        if rate_done > 0:
            eta = _clock(elapsed / rate_done * max(0.0, todo_weight - rate_done))
        log("[%s] %d/%d done, %s elapsed, ~%s left: %s %s" % (name, finished, len(jobs), _clock(elapsed), eta,
                                                               job.label, what))

    try:
        while pending or running:
            # Jobs whose dependencies failed will never run.
            for job in [j for j in pending if blocked(j)]:
                pending.remove(job)
                failed_keys.add(job.key)
                results[job.key] = JobResult(job.key, False, None, "not run: a job it needs failed", 0, 0.0)
                log("[%s] skipped %s: a job it needs failed" % (name, job.label))
            # Keep the back end full, in the jobs' order (dependencies permitting).
            while len(running) < backend.slots * (2 if backend.name == "ray" else 1):
                job = next((j for j in pending if ready(j)), None)
                if job is None:
                    break
                pending.remove(job)
                running[backend.submit(job)] = (job, 1, time.time())
            if not running:
                if pending:  # cannot happen with a valid graph; do not spin
                    raise ValueError("jobs wait for each other: %s" % ", ".join(j.key for j in pending))
                break
            for handle, (code, output, missing) in backend.wait(list(running)):
                job, attempt, started = running.pop(handle)
                ok = code == 0 and not missing
                if not ok and attempt == 1:
                    why = "exit %s" % code if code != 0 else "missing %s" % ", ".join(missing)
                    log("[%s] %s failed (%s); retrying once" % (name, job.label, why))
                    running[backend.submit(job)] = (job, 2, time.time())
                    continue
                if missing and code == 0:
                    output += "\nmissing output file(s): %s\n" % ", ".join(missing)
                result = JobResult(job.key, ok, code, output, attempt, time.time() - started)
                results[job.key] = result
                if ok:
                    _write_marker(work, job, result)
                    done_weight += job.weight
                    progress(job, "ok")
                else:
                    failed_keys.add(job.key)
                    done_weight += job.weight
                    progress(job, "FAILED twice")
                    log("[%s] FAILED %s (exit %s)\n  command: (cd %s && %s)\n  output:\n%s" % (
                        name, job.label, code, work, job.command_line(),
                        "\n".join("    " + line for line in output.strip().splitlines()[-40:])))
    finally:
        backend.shutdown()
    log("[%s] %d/%d jobs ok in %s%s" % (name, sum(1 for r in results.values() if r.ok), len(jobs),
                                        _clock(time.time() - start),
                                        "; %d failed or skipped" % len(failed_keys) if failed_keys else ""))
    return collections.OrderedDict((k, results[k]) for k in keys)


def report_failures(results, name="sweep"):
    """Prints the failed jobs once more at the end; returns how many failed."""
    failed = [r for r in results.values() if not r.ok]
    if failed:
        print("[%s] %d job(s) failed: %s; the other results are kept; run again with --resume to redo only these"
              % (name, len(failed), ", ".join(r.key for r in failed)), flush=True)
    return len(failed)


def prepare_work(work, resume):
    """The work directory: emptied unless resuming."""
    if os.path.isdir(work) and not resume:
        shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)


def rel(work, path):
    return os.path.relpath(path, work)


__all__ = ["Job", "JobResult", "add_arguments", "run_jobs", "report_failures", "prepare_work", "rel"]
