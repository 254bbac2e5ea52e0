"""The report's moving-wheel cases as pool tasks: the cases that share a
kernel go to one worker as one task, which builds the kernel once and
samples each roughness realisation once per worker process.

A realisation is the same profile along the rail whatever the track and the
speed: the report's 232 rough runs use 8 seeds at one step and one length,
so sampling each seed once per worker instead of once per run saves about a
quarter of the sweep (creating and sampling the publication's roughness
costs as much as a run).  The arrays are exactly the ones wr.simulate would
sample from the wr.Roughness itself (Roughness.sample(0, n, step), the same
call), so every result is bit-identical to Case.run's: the tests compare
them.

    results = run(cases, executor)    # [wr.CaseResult] in the order of cases

A section whose work is independent of the others starts it when the report
starts, so that the pool's two workers are never idle while this process
draws (the pool runs its tasks in submission order):

    def start(ctx):                    # listed in reports.assemble.STARTS
        ctx.background(("mine",), my_task, ctx.settings)          # one pool task
        tasks.start_cases(ctx, "mine-runs", cases)                # wr.Cases, by kernel
        tasks.in_thread(ctx, ("mine-orchestration",), fn, ctx)    # fn submits and waits

and its figure function asks for the same keys again (.result()).  Without a
pool (one worker) each job runs in this process when its result is asked.
"""
from __future__ import annotations

import collections
import concurrent.futures as cf
import functools
import time

import numpy as np

import wheelrail as wr
from wheelrail import contact

from .context import _Deferred


@functools.lru_cache(maxsize=64)
def roughness_profile(excitation, n, step):
    """The profile a rough case meets (read-only; None when smooth): the
    excitation's wr.Roughness sampled from x = 0 at `step`, n samples."""
    rough = excitation.roughness()
    if rough is None:
        return None
    r = np.asarray(rough.sample(0.0, n, step), dtype=np.float64)
    r.setflags(write=False)  # shared by every run of this process
    return r


def run_case(case, kernel, track, threads=1):
    """Case.run(kernel=kernel, track=track) with the roughness sampled once
    per process: the same wr.simulate call on the same input numbers."""
    t1 = time.perf_counter()
    n = int(round(case.length / kernel.step))
    res = contact.run(track, speed=case.speed, roughness=roughness_profile(
        case.excitation, n, kernel.step), length=case.length, step=kernel.step,
        memory=case.memory, wheel=case.wheel, start=case.start, f_max=case.f_max,
        kernel=kernel, threads=threads)
    return wr.CaseResult.from_run(case, res, 0.0, time.perf_counter() - t1)


def waves_key(case):
    """Cases with one waves key can build their kernels, whatever their
    speeds, from one wr.KernelWaves (the Bloch data of the grid); None: a
    vehicle's case (a kernel set), which shares none."""
    if case.vehicle is not None:
        return None
    return (case.track, case.step, case.memory, case.f_max, case.adjust_step)


class KernelGroup:
    """A pool task: wr.Cases run one kernel after the other, the cases of
    each kernel key on their kernel (picklable: the cases are plain data).
    Several kernel keys (one track at several speeds: one waves key) share
    one wr.KernelWaves: the same tables, the speed-independent half of
    their builds done once."""

    def __init__(self, cases, threads=1):
        self.cases, self.threads = list(cases), threads

    def describe(self) -> str:
        return f"{len(self.cases)} case(s) of {self.cases[0].describe()}"

    def __repr__(self):
        return f"KernelGroup({self.describe()})"

    def run(self):
        cpu0 = time.process_time()
        by_kernel = {}
        for i, c in enumerate(self.cases):
            by_kernel.setdefault(c.kernel_key, []).append(i)
        shared = collections.Counter(waves_key(self.cases[idx[0]]) for idx in by_kernel.values())
        tracks, waves, out = {}, {}, [None] * len(self.cases)
        for idx in by_kernel.values():
            first = self.cases[idx[0]]
            if first.track not in tracks:
                tracks[first.track] = first.track.build()
            track, key = tracks[first.track], waves_key(first)
            t0 = time.perf_counter()  # the waves' time goes on their first kernel's
            if key is not None and shared[key] > 1 and key not in waves:
                waves[key] = wr.KernelWaves(track, step=first.step, memory=first.memory,
                                            f_max=first.f_max, adjust_step=first.adjust_step,
                                            threads=self.threads)
            kernel = first.build_kernel(track, threads=self.threads, waves=waves.get(key))
            kernel_seconds = time.perf_counter() - t0
            for i in idx:
                out[i] = run_case(self.cases[i], kernel, track, self.threads)
            out[idx[0]].kernel_seconds = kernel_seconds
        for w in waves.values():
            w.close()
        out[0].task_cpu_seconds = time.process_time() - cpu0  # the group's CPU, on its first case
        return out


def groups(cases):
    """[[index, ...]] of `cases` by kernel key, the kernel keys of one waves
    key (waves_key: one track at several speeds, e.g. the main speed and
    the speed study's) in one group, in order of first appearance."""
    by_key = {}
    for i, c in enumerate(cases):
        by_key.setdefault(c.kernel_key, []).append(i)
    out = {}
    for key, idx in by_key.items():
        wk = waves_key(cases[idx[0]])
        out.setdefault(key if wk is None else ("waves", wk), []).extend(idx)
    return list(out.values())


def run(cases, executor=None, progress=None, threads=1, workers=None):
    """Run wr.Cases (through wr.sweep on `executor`, default: a pool of
    `workers` processes, the cores; workers=1: in this process) grouped by
    kernel: [wr.CaseResult] in the order of `cases`.
    progress(done, total, result) after each case, in completion order."""
    cases = list(cases)
    idx = groups(cases)
    out = [None] * len(cases)
    done = 0

    def record(_d, _t, results):
        nonlocal done
        for r in results:
            done += 1
            if progress:
                progress(done, len(cases), r)

    tasks = [KernelGroup([cases[i] for i in g], threads) for g in idx]
    if not tasks:
        return out
    for g, results in zip(idx, wr.sweep(tasks, executor=executor, workers=workers,
                                              progress=record)):
        for i, r in zip(g, results):
            out[i] = r
    return out


def _run_group(group):
    """A pool task: one KernelGroup's results."""
    return group.run()


class Gathered:
    """The results of start_cases: .result() is [wr.CaseResult] in the
    order of the cases (waits for their kernel groups)."""

    def __init__(self, futures, index, n):
        self.futures, self.index, self.n = futures, index, n

    def done(self) -> bool:
        return all(getattr(f, "done", lambda: False)() for f in self.futures)

    def one(self, i):
        """The result of case i alone (waits for its kernel group only)."""
        for fut, g in zip(self.futures, self.index):
            if i in g:
                return fut.result()[g.index(i)]
        raise IndexError(f"case {i}: not among the {self.n} cases")

    def result(self):
        out = [None] * self.n
        for fut, g in zip(self.futures, self.index):
            for i, r in zip(g, fut.result()):
                out[i] = r
        return out


def start_cases(ctx, key, cases, threads=1) -> Gathered:
    """Start wr.Cases grouped by kernel as background jobs of ctx (on its
    pool, else run when asked), once per key: the same results as run()."""
    cases = list(cases)
    idx = groups(cases)
    futures = [ctx.background((key, i, len(idx)), _run_group,
                              KernelGroup([cases[j] for j in g], threads))
               for i, g in enumerate(idx)]
    return Gathered(futures, idx, len(cases))


#: threads of this process for in_thread: jobs that only submit pool work and wait
THREADS = 4


def in_thread(ctx, key, fn, *args):
    """fn(*args) started once per key on a thread of this process (with a
    pool; without one it runs when its result is asked): for a job that
    submits its own work to the pool (a wr.sweep, a fit that then runs its
    cases) without holding up this process's figures."""
    jobs = ctx.cache.setdefault("_thread_jobs", {})
    if key not in jobs:
        if ctx.pool is None:
            jobs[key] = _Deferred(fn, args)
        else:
            if "_threads" not in ctx.cache:
                ctx.cache["_threads"] = cf.ThreadPoolExecutor(THREADS, thread_name_prefix="report")
            jobs[key] = ctx.cache["_threads"].submit(fn, *args)
    return jobs[key]


def stop_threads(ctx):
    """Wait for and end the in_thread jobs' threads."""
    pool = ctx.cache.pop("_threads", None)
    if pool is not None:
        pool.shutdown(wait=True, cancel_futures=True)
