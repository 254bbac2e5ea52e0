"""The report's time and size: runs `wheelrail report` (full, or --quick)
and prints its wall time, the CPU time of its whole process tree (the main
process and the pool's workers, which are the forkserver's children), the
load average before and after (a shared machine is slower), the page's
size and the report's own per-section lines (wall and main-process CPU).

    .venv/bin/python bench/bench_report.py [--quick] [--out DIR] [--workers N] [--tasks [--timeline]]

--tasks also prints the CPU time of the pool's tasks by kind (the report
run in a process of this script, its executor wrapped to time each task):
on a shared machine the wall time follows the load, the CPU time much less,
and with two workers the wall time of an idle machine is about the larger
of half the total CPU time and the main process's CPU time.

Budget of the full report on a fresh 2-core machine: 75 s and 5 MB.
Prints figures, never fails on time.
"""
import argparse
import collections
import concurrent.futures as cf
import json
import os
import re
import shlex
import subprocess
import sys
import threading
import time

TICK = os.sysconf("SC_CLK_TCK")


def _tree(root):
    """{pid: CPU seconds} of root and its descendants (from /proc)."""
    kids, cpu = {}, {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as fh:
                f = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        kids.setdefault(int(f[1]), []).append(int(d))
        cpu[int(d)] = (int(f[11]) + int(f[12])) / TICK
    out, todo = {}, [root]
    while todo:
        p = todo.pop()
        if p in cpu:
            out[p] = cpu[p]
        todo.extend(kids.get(p, []))
    return out


def _kind(fn, args) -> str:
    """A task's kind: its function, and for a sweep task the task's type."""
    name = f"{getattr(fn, '__module__', '')}.{getattr(fn, '__qualname__', repr(fn))}"
    if name.endswith("._run_task") and args:
        return f"{name}[{type(args[0][0][1]).__name__}]"
    return name


def timed_task(log, fn, args, kwargs):
    """Run fn(*args, **kwargs) on a worker and append its CPU time to log."""
    c0, t0 = time.process_time(), time.time()
    try:
        return fn(*args, **kwargs)
    finally:
        with open(log, "a") as fh:
            fh.write(json.dumps({"kind": _kind(fn, args), "cpu": time.process_time() - c0,
                                 "start": t0, "end": time.time(), "pid": os.getpid()}) + "\n")


class TimingExecutor(cf.Executor):
    """An executor that times every task it runs (the report is given it)."""

    def __init__(self, inner, log):
        self.inner, self.log = inner, log

    def submit(self, fn, *args, **kwargs):
        return self.inner.submit(timed_task, self.log, fn, args, kwargs)

    def shutdown(self, wait=True, **kw):
        self.inner.shutdown(wait=wait, **kw)


def _inner(out, quick, workers, log):
    """The report in this process, on a timed pool."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from wheelrail.report import build_report
    from wheelrail.sweep import default_executor
    pool = TimingExecutor(default_executor(workers), log)
    try:
        build_report(out, quick=quick, workers=workers, executor=pool)
    finally:
        pool.shutdown()
    print(f"main process CPU {time.process_time():.1f} s", file=sys.stderr)


def _task_summary(log, main_cpu, timeline=False):
    rows = [json.loads(line) for line in open(log)]
    by = collections.defaultdict(lambda: [0, 0.0])
    for r in rows:
        by[r["kind"]][0] += 1
        by[r["kind"]][1] += r["cpu"]
    print("CPU of the pool's tasks by kind:")
    for k, (n, c) in sorted(by.items(), key=lambda kv: -kv[1][1]):
        print(f"  {c:7.1f} s  {n:4d} task(s)  {k}")
    total = sum(r["cpu"] for r in rows)
    print(f"tasks {total:.1f} s + main process {main_cpu:.1f} s = {total + main_cpu:.1f} s CPU; "
          f"on 2 idle cores at least {max((total + main_cpu) / 2, main_cpu):.1f} s wall")
    if timeline:
        _timeline(rows)


def _timeline(rows):
    """Each worker's tasks in the order it ran them: start and end (s from
    the first task's start, wall), CPU, kind; then its busy and idle wall
    time (idle: gaps between its tasks, where it waited for work)."""
    if not rows:
        return
    t0 = min(r["start"] for r in rows)
    for pid in sorted({r["pid"] for r in rows}):
        mine = sorted((r for r in rows if r["pid"] == pid), key=lambda r: r["start"])
        print(f"worker {pid}:")
        for r in mine:
            print(f"  {r['start'] - t0:7.1f} {r['end'] - t0:7.1f}  CPU {r['cpu']:6.2f} s  "
                  f"{r['kind'].rsplit('.', 1)[-1]}")
        busy = sum(r["end"] - r["start"] for r in mine)
        span = mine[-1]["end"] - t0
        print(f"  busy {busy:.1f} s wall, CPU {sum(r['cpu'] for r in mine):.1f} s, "
              f"idle {span - busy:.1f} s before its last task ended at {span:.1f} s")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="build/bench-report")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--tasks", action="store_true", help="also time the pool's tasks by kind")
    ap.add_argument("--timeline", action="store_true",
                    help="with --tasks: also each worker's tasks in order, and its idle time")
    ap.add_argument("--inner", nargs=2, metavar=("OUT", "LOG"), help=argparse.SUPPRESS)
    ap.add_argument("--cmd", default=None,
                    help="time this command instead (e.g. another tree's report; it must write "
                         "OUT/index.html)")
    a = ap.parse_args()
    if a.inner:
        return _inner(a.inner[0], a.quick, a.workers or os.cpu_count() or 1, a.inner[1])
    exe = os.path.join(os.path.dirname(sys.executable), "wheelrail")
    cmd = [exe, "report", "--out", a.out] + (["--quick"] if a.quick else []) + \
          (["--workers", str(a.workers)] if a.workers else [])
    log = os.path.join(a.out, "tasks.jsonl")
    if a.tasks:
        os.makedirs(a.out, exist_ok=True)
        open(log, "w").close()
        cmd = [sys.executable, os.path.abspath(__file__), "--inner", a.out, log] + \
              (["--quick"] if a.quick else []) + (["--workers", str(a.workers)] if a.workers else [])
    if a.cmd:
        cmd = shlex.split(a.cmd)
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen, done = {}, threading.Event()

    def sample():  # the largest CPU time seen per process of the tree
        while not done.is_set():
            for p, c in _tree(proc.pid).items():
                seen[p] = max(seen.get(p, 0.0), c)
            done.wait(1.0)  # the pool's workers live as long as the report
    th = threading.Thread(target=sample, daemon=True)
    th.start()
    out, err = proc.communicate()
    wall = time.perf_counter() - t0
    done.set()
    th.join()
    load1 = os.getloadavg()
    for line in err.splitlines():
        if re.search(r"section '|sweep done|wrote |verdicts", line):
            print(line)
    page = os.path.join(a.out, "index.html")
    size = os.path.getsize(page) / 1e6 if os.path.exists(page) else float("nan")
    print(f"report ({'quick' if a.quick else 'full'}): wall {wall:.1f} s, CPU of the process tree "
          f"{sum(seen.values()):.1f} s over {len(seen)} processes (main {seen.get(proc.pid, 0):.1f} s), "
          f"page {size:.2f} MB; load average {load0[0]:.2f} before, {load1[0]:.2f} after; "
          f"exit {proc.returncode}")
    if a.tasks and not proc.returncode:
        m = re.search(r"main process CPU ([\d.]+) s", err)
        _task_summary(log, float(m.group(1)) if m else seen.get(proc.pid, 0.0), a.timeline)
    if proc.returncode:
        print(err[-4000:], file=sys.stderr)
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
