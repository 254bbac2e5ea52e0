"""Report assembly: run the sweep, call the figure functions, render the
Jinja2 templates into one self-contained HTML file.

    from reports import build_report
    path = build_report("build/report", quick=False, workers=None)

The cases (independent moving-wheel runs) are queued on a process pool (or
the executor given) grouped by kernel (reports.tasks), then every section's
independent work (STARTS); meanwhile this process computes the figures, in
COMPUTE_ORDER.  Results do not depend on the number of workers.
"""
from __future__ import annotations

import datetime
import os
import platform
import subprocess
import sys
import threading
import time
from pathlib import Path

import jinja2
import matplotlib
import numpy as np

import wheelrail as wr
from wheelrail.sweep import default_executor

from . import (comparison, conclusions, convergence, differences, multiwheel, registry, summary, tasks,
               yardstick)
from . import settings as settings_mod
from .context import Context, build_cases
from .figures import causal, common, explain, noise, readings, stretch
from .figures.common import Table, fmt_seconds

TEMPLATES = Path(__file__).resolve().parent / "templates"
SOURCE_ROOT = Path(__file__).resolve().parent.parent


def expected_figures():
    """Every figure the report contains, in page order (from the registry)."""
    return tuple(spec.number for spec in registry.specs())


#: Every figure the report must contain (the tests check them).
EXPECTED_FIGURES = expected_figures()


def git_commit(root=SOURCE_ROOT) -> str:
    """The source tree's commit (with "+ local changes" when dirty), or
    "not a git checkout"."""
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                              text=True, timeout=10)
        if head.returncode != 0:
            return "not a git checkout"
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10)
        return head.stdout.strip() + (" + local changes" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return "not a git checkout"


class Progress:
    """Progress lines on a stream (stderr), safe from two threads."""

    def __init__(self, stream=sys.stderr, enabled=True):
        self.stream, self.enabled, self.t0 = stream, enabled, time.perf_counter()
        self._lock = threading.Lock()

    def __call__(self, msg):
        if self.enabled:
            with self._lock:
                print(f"[{time.perf_counter() - self.t0:6.1f} s] {msg}", file=self.stream, flush=True)


def environment():
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)),
                             autoescape=jinja2.select_autoescape(["html", "j2"]),
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True)
    env.globals["verdict_class"] = yardstick.css_class  # colour classes of verdict cells
    return env


def run_cases(s, executor=None, workers=None, log=None):
    """Run the report's sweep: ({key: CaseResult}, wall seconds)."""
    pairs = build_cases(s)
    keys = [k for k, _ in pairs]
    t0 = time.perf_counter()

    def progress(done, total, r):
        if log:
            c = r.case
            log(f"case {done:2d}/{total}: {c.describe()}  (kernel {r.kernel_seconds:.2f} s, "
                f"run {r.run_seconds:.2f} s)")

    results = tasks.run([c for _, c in pairs], executor=executor, workers=workers, progress=progress)
    return dict(zip(keys, results)), time.perf_counter() - t0


class _Sweep:
    """The report's sweep started on the pool (tasks.start_cases):
    .result() is ({key: CaseResult}, seconds from its start to its end)."""

    def __init__(self, ctx, log):
        pairs = build_cases(ctx.settings)
        self.keys, self.log, self.t0 = [k for k, _ in pairs], log, time.perf_counter()
        self.handle = tasks.start_cases(ctx, "sweep", [c for _, c in pairs])
        ctx.cache["sweep"] = self  # for the sections that need one case early (case())
        self._done, self._lock = 0, threading.Lock()
        for fut in self.handle.futures:  # progress lines as the groups complete (pool futures)
            if hasattr(fut, "add_done_callback"):
                fut.add_done_callback(self._progress)

    def _progress(self, fut):
        if hasattr(fut, "exception") and (fut.cancelled() or fut.exception() is not None):
            return  # a failed group: its error comes with result()
        with self._lock:
            for r in fut.result():
                self._done += 1
                self.log(f"case {self._done:2d}/{len(self.keys)}: {r.case.describe()}  (kernel "
                         f"{r.kernel_seconds:.2f} s, run {r.run_seconds:.2f} s)")

    def case(self, key):
        """The result of one case of the sweep (waits for its kernel group only)."""
        return self.handle.one(self.keys.index(key))

    def result(self):
        results = self.handle.result()
        if self._done == 0:  # run in this process (no pool): the lines now
            for fut in self.handle.futures:
                self._progress(fut)
        return dict(zip(self.keys, results)), time.perf_counter() - self.t0


#: The order in which this process computes the sections (the page keeps the
#: registry's): first those that need nothing from the pool, then those that
#: need the sweep (queued first on the pool), then those whose start
#: functions queue their work behind it (in the order of STARTS).  A section
#: not listed comes after "multiwheel" if it needs no sweep, else after "speed".
COMPUTE_ORDER = ("roughness", "track", "decay", "defects", "multiwheel", "steady", "random", "speed",
                 "noise", "causal", "explain")


def _compute_rank(section):
    sid, needs_sweep = section[0], section[2]
    if sid in COMPUTE_ORDER:
        return COMPUTE_ORDER.index(sid)
    return COMPUTE_ORDER.index("speed" if needs_sweep else "multiwheel") + 0.5


def _figure_sections(ctx, sweep, log, timings):
    """Run every registered figure, section by section in COMPUTE_ORDER
    (those that need no sweep result while the sweep runs on the pool);
    returned in the registry's order, which is the page's."""
    done, sweep_seconds = {}, 0.0
    todo = sorted(registry.SECTIONS, key=_compute_rank)
    for sid, title, needs_sweep, intro in todo:
        if needs_sweep and not ctx.results:
            ctx.results, sweep_seconds = sweep.result()
            cpu = sum(getattr(r, "task_cpu_seconds", 0.0) for r in ctx.results.values())
            log(f"sweep done in {sweep_seconds:.1f} s (CPU of the workers {cpu:.1f} s)")
        figs = []
        cpu0 = time.process_time()
        for spec in registry.specs():
            if spec.section == sid:
                figs.append(spec.run(ctx))
        wall, cpu = sum(f.seconds for f in figs), time.process_time() - cpu0
        log(f"section '{title}': {len(figs)} figure(s) in {wall:.1f} s "
            f"(CPU of this process {cpu:.1f} s)")
        done[sid] = {"id": sid, "title": title, "intro": intro, "figures": figs,
                     "seconds": (wall, cpu)}
    out = [done[sec[0]] for sec in registry.SECTIONS]
    timings.extend((f"section: {sec['title']}", *sec["seconds"]) for sec in out)
    timings.extend((f"Figure {f.number}", f.seconds, None) for sec in out for f in sec["figures"])
    return out, sweep_seconds


#: The sections' start functions, start(ctx), called in this order when the
#: report starts, right after the sweep is queued: each queues on the pool
#: the work of its section that depends on the settings only (ctx.background,
#: tasks.start_cases, tasks.in_thread), so that the workers never wait for
#: this process.  The pool runs its tasks in that order: the work this
#: process needs first comes first.
STARTS = (noise.start, stretch.start, causal.start, explain.start, readings.start,
          multiwheel.start_convergence, convergence.start)


def build_report(out_dir="build/report", quick=False, workers=None, executor=None, log=None,
                 settings=None) -> Path:
    """Compute everything and write out_dir/index.html; returns its path.
    One process pool (or `executor`) serves the sweep and every section
    that runs cases of its own."""
    t_start = time.perf_counter()
    s = settings or (settings_mod.QUICK if quick else settings_mod.FULL)
    log = log or Progress()
    n_workers = workers or os.cpu_count() or 1
    pool = executor if executor is not None else (default_executor(n_workers) if n_workers > 1
                                                   else None)
    try:
        return _build_report(out_dir, s, pool, n_workers, executor is not None, log, t_start)
    finally:
        if executor is None and pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)


def _build_report(out_dir, s, pool, n_workers, given, log, t_start):
    log(f"wheelrail {wr.__version__}: {s.name} report, {len(build_cases(s))} cases on "
        f"{'the given executor' if given else f'{n_workers} worker process(es)'}")
    ctx = Context(s, pool=pool, workers=n_workers)
    timings = []
    # the sweep and every section's independent work run on the pool while
    # this process computes what needs no run; the PNGs are drawn on the
    # pool's processes (queued behind them), then collected
    try:
        with common.rendering_on(pool):
            sweep = _Sweep(ctx, log)
            for start in STARTS:
                start(ctx)
            sections, sweep_seconds = _figure_sections(ctx, sweep, log, timings)
    finally:
        tasks.stop_threads(ctx)
    t0 = time.perf_counter()
    for sec in sections:
        for f in sec["figures"]:
            f.uri.resolve()
    timings.append(("waiting for the figures drawn on the workers", time.perf_counter() - t0, None))
    t0 = time.perf_counter()
    data = comparison.load()
    judged = comparison.judged_rows(ctx, data)
    concl = conclusions.judged(ctx, data)
    compare = [comparison.results_table(ctx, data, judged), conclusions.table(ctx, data, concl),
               comparison.derived_table(ctx, data, judged), comparison.inputs_table(ctx, data)]
    timings.append(("published-vs-computed tables", time.perf_counter() - t0, None))
    t0 = time.perf_counter()
    conv_table, unconverged = convergence.table(ctx)
    length_table = convergence.record_length_table(ctx)
    multiwheel_conv = convergence.multiwheel_table(ctx)
    timings.append(("convergence tables (the grid variant on the pool)", time.perf_counter() - t0,
                    None))
    diffs = differences.sections(ctx)
    page_summary = summary.build(judged, concl, differences.findings(ctx, judged))
    log("verdicts: " + ", ".join(f"{k} {v}" for k, v in page_summary["counts"].items()))
    results = ctx.results
    kernel_total = sum(r.kernel_seconds for r in results.values())
    run_total = sum(r.run_seconds for r in results.values())
    cases_rows = []
    for (pad, bay, d, v, kind, seed, variant), r in results.items():
        cases_rows.append([pad, f"{bay}", "with" if d else "without", f"{v:g}", kind,
                           "–" if seed is None else f"{seed}", variant or "–",
                           f"{r.t.size}", f"{r.dt * 1e6:.3f}", f"{r.kernel_seconds:.2f}",
                           f"{r.run_seconds:.3f}", f"{r.lost_contact_steps}"])
    figures_present = [f.number for sec in sections for f in sec["figures"]]
    wall = time.perf_counter() - t_start
    commit = git_commit()
    quick_flag = " --quick" if s.name == "quick" else ""
    context = {
        "title": "libwr: wheel–rail vertical vibration with rail dampers",
        "subtitle": ("A reproduction of Mazilu, Fologea & Gheți, “Wheel–Rail Vertical Vibration Due to "
                     "Random Roughness in the Presence of the Rail Dampers with Mixed Damping System”, "
                     f"Appl. Sci. 2025, 15, 10027: its Figures {registry.paper_range()}, and this "
                     "report's own"),
        "doi": data["doi"],
        "quick": s.name == "quick",
        "sections": sections,
        "compare": compare,
        "summary": page_summary,
        "differences": diffs,
        "convergence": conv_table,
        "record_length": length_table,
        "multiwheel_convergence": multiwheel_conv,
        "converged": not unconverged,
        "settings": Table("Numerical settings", ["setting", "value"],
                          [[a, b] for a, b in s.table()]),
        "config_toml": s.toml(),
        "commit": commit,
        "command": f"wheelrail report --out DIR{quick_flag}   (or: make report)",
        "timing": Table("Run times", ["part", "wall time", "CPU time"], [
            ["sweep of the cases (in parallel)", fmt_seconds(sweep_seconds), "–"],
            [f"the cases' {len(tasks.groups([r.case for r in results.values()]))} kernel groups "
             "(CPU: the workers', summed)", "–",
             fmt_seconds(sum(getattr(r, "task_cpu_seconds", 0.0) for r in results.values()))],
            [f"kernel builds (sum over {sum(1 for r in results.values() if r.kernel_seconds > 0)} kernels)",
             fmt_seconds(kernel_total), "–"],
            [f"contact runs (sum over {len(results)} runs)", fmt_seconds(run_total), "–"],
        ] + [[t, fmt_seconds(v), "–" if c is None else fmt_seconds(c)] for t, v, c in timings] + [
            ["total (set-up, sweep, figures, tables; rendering excluded)", fmt_seconds(wall),
             fmt_seconds(time.process_time())],
        ], collapsed=True, note="CPU time: the main process's unless stated. "
                                "Sections run one after the other in the main process while the "
                                "cases, the causal twins' runs and the drawing of the figures run "
                                "on the worker processes; a section's wall time includes its "
                                "waits for them."),
        "cases": Table("Cases of the sweep", ["pad", "bay (m)", "dampers", "V (m/s)", "kind", "seed",
                                              "variant", "steps", "Δt (μs)", "kernel (s)", "run (s)",
                                              "lost contact"],
                       cases_rows, collapsed=True,
                       note="The kernel is built once per track, speed and kernel settings and shared "
                            "by its smooth and rough runs of every seed (kernel time 0 for the others)."),
        "total_seconds": f"{wall:.1f}",
        "workers": "the given executor" if given else f"{n_workers} process(es)",
        "meta": [
            ["libwr / wheelrail version", wr.version()],
            ["source commit", commit],
            ["date", datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")],
            ["report preset", s.name],
            ["machine", f"{platform.machine()}, {os.cpu_count()} cores, {platform.system()}"],
            ["Python / NumPy / Matplotlib / Jinja2", f"{platform.python_version()} / {np.__version__} / "
                                                     f"{matplotlib.__version__} / {jinja2.__version__}"],
            ["total wall time", f"{wall:.1f} s"],
        ],
        "figures_present": figures_present,
    }
    html = environment().get_template("paper.html.j2").render(**context)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "index.html"
    wr.atomicfile.write_text(path, html)  # complete or not at all, the previous page kept
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    # the page's size and time, with the machine's load (a busy machine is slower)
    log(f"wrote {path} ({len(html.encode('utf-8')) / 1e6:.2f} MB) in "
        f"{time.perf_counter() - t_start:.1f} s total (load average {load:.2f} at the end)")
    return path


def build_figure(number, out_dir="build/figures", quick=False, workers=None):
    """Regenerate one figure: out_dir/fig<number>.png and .csv (its plotted
    data); runs the report's sweep first if the figure needs it.  Returns
    (png path, csv path)."""
    import base64
    spec = registry.spec(number)
    s = settings_mod.QUICK if quick else settings_mod.FULL
    ctx = Context(s)
    if spec.needs_sweep:
        ctx.results, _ = run_cases(s, workers=workers)
    fig = spec.run(ctx)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    png, csv = out / f"fig{number}.png", out / f"fig{number}.csv"
    png.write_bytes(base64.b64decode(fig.uri.uri.split(",", 1)[1]))
    csv.write_text(fig.uri.csv, encoding="utf-8")
    return png, csv
