"""Slurm: the job-array example (Examples/Slurm/toporoot-array.sh) against a real
scheduler. The test starts its own slurmctld and slurmd on localhost (Debian's
slurm-wlm; authentication auth/none, as Slurm's own tests do on one machine), runs
the array over a handful of phantoms, merges the shards and compares with one
`toporoot batch` on the same samples; then kills an array mid-way, resubmits it and
checks that nothing is lost. Skipped, with the reason, where Slurm is not installed
or its daemons cannot start.
"""
import csv
import getpass
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

from toporoot_testing import cli, run_tests

HERE = os.path.dirname(os.path.abspath(__file__))
ARRAY_SCRIPT = os.path.join(HERE, "..", "..", "Examples", "Slurm", "toporoot-array.sh")
SMALL = ["--whorls", "1", "--nodal", "6", "--max-level", "2", "--nodal-length", "3,4"]
THRESHOLDS = ["--S", "0", "--N=-0.05", "--K", "0.05"]
DAEMONS = ("slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def memory_mb():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024
    return 1024


class LocalSlurm:
    """A one-node Slurm cluster in a temporary folder, for the length of a test."""

    def __init__(self, folder):
        self.folder = folder
        self.conf = os.path.join(folder, "slurm.conf")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.processes = []
        self.logs = []
        user, host = getpass.getuser(), socket.gethostname()
        for sub in ("state", "spool"):
            os.makedirs(os.path.join(folder, sub))
        lines = [
            "ClusterName=toporoot-test",
            "SlurmctldHost=%s(127.0.0.1)" % host,
            "SlurmUser=%s" % user,
            "SlurmdUser=%s" % user,
            "AuthType=auth/none",
            "CredType=cred/none",
            "SlurmctldPort=%d" % free_port(),
            "SlurmdPort=%d" % free_port(),
            "StateSaveLocation=%s/state" % folder,
            "SlurmdSpoolDir=%s/spool" % folder,
            "SlurmctldPidFile=%s/slurmctld.pid" % folder,
            "SlurmdPidFile=%s/slurmd.pid" % folder,
            "SlurmctldLogFile=%s/slurmctld.log" % folder,
            "SlurmdLogFile=%s/slurmd.log" % folder,
            "ProctrackType=proctrack/pgid",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "SchedulerType=sched/builtin",
            "ReturnToService=2",
            "MpiDefault=none",
            "JobCompType=jobcomp/none",
            "AccountingStorageType=accounting_storage/none",
            "NodeName=toporoot-node NodeHostname=%s NodeAddr=127.0.0.1 CPUs=%d RealMemory=%d State=UNKNOWN"
            % (host, os.cpu_count() or 1, memory_mb()),
            "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
        ]
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")

    def start(self):
        for command in (["slurmctld", "-D", "-f", self.conf], ["slurmd", "-D", "-N", "toporoot-node", "-f", self.conf]):
            log = open(os.path.join(self.folder, command[0] + ".out"), "w")
            self.logs.append(log)
            self.processes.append(subprocess.Popen(command, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                                   start_new_session=True))
        deadline = time.time() + 60
        while time.time() < deadline:
            p = self.run("sinfo", "--noheader", "--format=%T", check=False)
            if p.returncode == 0 and p.stdout.strip() in ("idle", "mixed", "allocated"):
                return
            if any(proc.poll() is not None for proc in self.processes):
                break
            time.sleep(0.5)
        reason = self.log_tail()
        self.stop()
        raise unittest.SkipTest("the local Slurm daemons did not come up: " + reason)

    def log_tail(self):
        text = []
        for name in ("slurmctld.out", "slurmd.out", "slurmctld.log", "slurmd.log"):
            path = os.path.join(self.folder, name)
            if os.path.exists(path):
                lines = [line for line in open(path, errors="replace").read().splitlines() if line.strip()]
                if lines:
                    text.append("%s: %s" % (name, lines[-1]))
        return "; ".join(text) or "no log"

    def run(self, *command, check=True, timeout=120, cwd=None):
        p = subprocess.run(command, env=self.env, capture_output=True, text=True, timeout=timeout, cwd=cwd)
        if check and p.returncode != 0:
            raise AssertionError("%s failed: %s %s" % (" ".join(command), p.stderr.strip(), self.log_tail()))
        return p

    def wait_idle(self, timeout=300):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if not self.run("squeue", "--noheader").stdout.strip():
                return
            time.sleep(0.5)
        raise AssertionError("jobs still queued after %d s: %s" % (timeout, self.run("squeue").stdout))

    def stop(self):
        for proc in self.processes:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in self.processes:
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        self.processes = []
        for log in self.logs:
            log.close()
        self.logs = []


def table(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


class SlurmTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = [d for d in DAEMONS if not shutil.which(d)]
        if missing:
            raise unittest.SkipTest("Slurm is not installed (no %s; Debian: slurm-wlm, scripts/setup.sh installs it)"
                                    % ", ".join(missing))
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-slurm-")
        cls.samples = os.path.join(cls.tmp, "samples")
        os.makedirs(cls.samples)
        for seed in (1, 2, 3, 4, 5):
            folder = os.path.join(cls.tmp, "phantom%d" % seed)
            p = subprocess.run([cli(), "phantom", "--out", folder, "--seed", str(seed), "--no-progress", *SMALL],
                               capture_output=True, text=True, timeout=300)
            assert p.returncode == 0, p.stderr
            shutil.copy(os.path.join(folder, "image.vti"), os.path.join(cls.samples, "plant%d.vti" % seed))
        # The single-machine run the cluster must reproduce.
        cls.reference = os.path.join(cls.tmp, "reference")
        p = subprocess.run([cli(), "batch", cls.samples, "--out", cls.reference, "--no-progress", *THRESHOLDS],
                           capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stderr
        cls.slurm = LocalSlurm(os.path.join(cls.tmp, "slurm"))
        cls.slurm.start()
        # The array's tasks find this build's toporoot on the PATH, as a user's would.
        cls.slurm.env["PATH"] = os.path.dirname(os.path.abspath(cli())) + os.pathsep + os.environ.get("PATH", "")

    @classmethod
    def tearDownClass(cls):
        cls.slurm.stop()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def submit(self, results, wait=True):
        # The script's own #SBATCH lines ask for 2 CPUs and 4 GB; a small
        # test node gets 1 CPU and 600 MB per task instead.
        words = ["sbatch", "--parsable", "--array=1-2", "--cpus-per-task=1", "--mem=600M",
                 "--output=" + os.path.join(self.tmp, "task-%A_%a.log")]
        if wait:
            words.append("--wait")
        p = self.slurm.run(*words, ARRAY_SCRIPT, self.samples, results, *THRESHOLDS, timeout=900, cwd=self.tmp)
        return p.stdout.strip().split(";")[0]

    def merge(self, results):
        merged = os.path.join(results, "all")
        p = subprocess.run([cli(), "batch", "--merge", os.path.join(results, "shard-1"), os.path.join(results, "shard-2"),
                            "--out", merged], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        return merged

    def assertSameAsOneMachine(self, merged):
        self.assertEqual(table(os.path.join(merged, "traits.csv")), table(os.path.join(self.reference, "traits.csv")))
        status = table(os.path.join(merged, "status.csv"))
        column = status[0].index("status")
        self.assertEqual(sorted(row[0] for row in status[1:]), ["plant%d" % s for s in (1, 2, 3, 4, 5)])
        self.assertEqual({row[column] for row in status[1:]} - {"done", "skipped"}, set(), status)

    def test_array_reproduces_one_machine(self):
        results = os.path.join(self.tmp, "array")
        self.submit(results)
        shards = [table(os.path.join(results, "shard-%d" % i, "traits.csv")) for i in (1, 2)]
        self.assertEqual(sorted(len(t) - 1 for t in shards), [2, 3])  # 5 samples in two shares
        self.assertSameAsOneMachine(self.merge(results))

    def test_killed_array_resubmitted_loses_nothing(self):
        results = os.path.join(self.tmp, "killed")
        job = self.submit(results, wait=False)
        # Kill it once a first sample has finished (its summary.json is written
        # last), while the others are still to come.
        deadline = time.time() + 300
        finished = []
        while time.time() < deadline and not finished:
            finished = [s for i in (1, 2) for s in
                        (os.listdir(os.path.join(results, "shard-%d" % i, "samples"))
                         if os.path.isdir(os.path.join(results, "shard-%d" % i, "samples")) else [])
                        if os.path.exists(os.path.join(results, "shard-%d" % i, "samples", s, "summary.json"))]
            time.sleep(0.2)
        self.assertTrue(finished, "no sample finished within 300 s")
        self.slurm.run("scancel", job)
        self.slurm.wait_idle()
        before = sum(len(table(os.path.join(results, "shard-%d" % i, "traits.csv"))) - 1
                     for i in (1, 2) if os.path.exists(os.path.join(results, "shard-%d" % i, "traits.csv")))
        self.assertLess(before, 5, "the array ended before it was killed: nothing to resume")
        # The same array again: what was finished is skipped, the rest analysed.
        self.submit(results)
        merged = self.merge(results)
        self.assertSameAsOneMachine(merged)
        skipped = [row for row in table(os.path.join(merged, "status.csv"))[1:] if "skipped" in row]
        self.assertGreaterEqual(len(skipped), len(finished))


if __name__ == "__main__":
    run_tests()
