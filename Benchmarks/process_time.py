"""Whole-process wall time and peak memory of a command, as /usr/bin/time -v
reports them (reading and writing included), and the median over runs."""
import re
import subprocess


def timed(cmd):
    """(seconds, peak MiB, stdout) of one run; raises on failure."""
    p = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + p.stderr)
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)", p.stderr)
    seconds = int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))
    peak = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1)) / 1024
    return seconds, peak, p.stdout


def median_run(cmd, runs, before=None):
    """The run of median wall time among `runs` (each after `before()`)."""
    results = []
    for _ in range(runs):
        if before:
            before()
        results.append(timed(cmd))
    results.sort(key=lambda r: r[0])
    return results[len(results) // 2], [round(r[0], 2) for r in results]
