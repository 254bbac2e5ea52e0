"""The report's case runner (reports.tasks): cases grouped by kernel, the
roughness sampled once per process, results bit-identical to Case.run and
to a serial run whatever the pool."""
import wheelrail as wr


def _cases():
    # reduced settings: two tracks, a smooth and two rough runs of each, and
    # a second speed that meets the same realisation (one sample per process)
    kw = dict(step=0.008, memory=0.02, f_max=2500.0, adjust_step=True)
    out = []
    for d in (False, True):
        t = wr.TrackSpec.paper("stiff", 0.544, d)
        out.append(wr.Case(t, speed=60.0, kind="smooth", length=3.0, **kw))
        for seed in (1, 2):
            out.append(wr.Case(t, speed=60.0, kind="rough", seed=seed, length=4.0, **kw))
    out.append(wr.Case(wr.TrackSpec.paper("stiff", 0.544, False), speed=40.0, kind="rough", seed=1,
                       length=4.0, **kw))
    return out


def test_grouped_runs_are_bit_identical_to_case_run_serial_and_pooled(reports):
    from reports import tasks
    cases = _cases()
    direct = [c.run(threads=1) for c in cases]
    serial = tasks.run(cases, workers=1)
    pooled = tasks.run(cases, workers=2)
    assert [r.case for r in serial] == cases and [r.case for r in pooled] == cases
    for d, s, p in zip(direct, serial, pooled):
        assert d.same_numbers(s) and d.same_numbers(p)
    # the second speed joins its track's group (one wr.KernelWaves); three kernels
    assert sorted(len(g) for g in tasks.groups(cases)) == [3, 4]
    assert sum(r.kernel_seconds > 0 for r in serial) == 3


def test_groups_share_waves_by_track_step_and_grid_only():
    from reports import tasks
    cases = _cases()
    other_memory = cases[-1].replace(memory=0.03)
    vehicle = cases[-1].replace(vehicle=wr.Vehicle.bogie())
    idx = tasks.groups(cases + [other_memory, vehicle])
    assert idx == [[0, 1, 2, 6], [3, 4, 5], [7], [8]]
    assert tasks.waves_key(vehicle) is None


def test_the_roughness_is_sampled_once_per_process_and_kept_read_only(reports):
    from reports import tasks
    tasks.roughness_profile.cache_clear()
    cases = _cases()
    tasks.run(cases, workers=1)
    info = tasks.roughness_profile.cache_info()
    # misses: the smooth rail (no profile), seeds 1 and 2; hits: the same three
    # on the track with dampers, seed 1 again at 40 m/s
    assert info.misses == 3 and info.hits == 4
    r = tasks.roughness_profile(cases[1].excitation, 10, 0.008)
    assert not r.flags.writeable


def test_a_figure_drawn_on_a_worker_has_the_bytes_drawn_here(reports):
    from wheelrail.sweep import default_executor
    from reports.context import Context
    from reports.figures import common, roughness
    from reports.settings import QUICK
    here = roughness.fig3(Context(QUICK)).uri
    with default_executor(1) as pool, common.rendering_on(pool):
        img = roughness.fig3(Context(QUICK)).uri
        assert img.pending is not None and img.uri == ""
        img.resolve()
    assert img.pending is None and img.uri == here.uri and img.csv == here.csv
    assert img.uri.startswith("data:image/png;base64,")


def test_background_tasks_run_once_per_key_with_or_without_a_pool(reports):
    from reports.context import Context
    from reports.settings import QUICK
    calls = []
    ctx = Context(QUICK)
    job = ctx.background("k", lambda x: calls.append(x) or 2 * x, 21)
    assert calls == [] and ctx.background("k", None) is job  # lazy, once per key
    assert job.result() == 42 and job.result() == 42 and calls == [21]


def test_started_cases_and_thread_jobs_give_the_same_results_with_and_without_a_pool(reports):
    """tasks.start_cases queues the kernel groups once per key (the same
    numbers as tasks.run, in the cases' order); tasks.in_thread runs a job
    on a thread with a pool, when asked without one."""
    from wheelrail.sweep import default_executor
    from reports import tasks
    from reports.context import Context
    from reports.settings import QUICK
    cases = _cases()
    ref = tasks.run(cases, workers=1)
    here = Context(QUICK)
    started = tasks.start_cases(here, "t", cases)
    assert tasks.start_cases(here, "t", cases).futures == started.futures  # once per key
    job = tasks.in_thread(here, ("j",), lambda c: tasks.start_cases(c, "t", cases).result(), here)
    with default_executor(2) as pool:
        pooled = Context(QUICK, pool=pool, workers=2)
        queued = tasks.start_cases(pooled, "t", cases)
        on_thread = tasks.in_thread(pooled, ("j",), lambda: queued.result())
        got = queued.result()
        assert on_thread.result() is not None
        tasks.stop_threads(pooled)
    for a, b, c, d in zip(ref, started.result(), job.result(), got):
        assert a.same_numbers(b) and a.same_numbers(c) and a.same_numbers(d)
    assert [r.case for r in got] == cases


def test_a_group_of_mixed_keys_shares_waves_only_where_they_fit(reports):
    """KernelGroup on cases of two memories and two tracks: the waves only
    between the kernels of one track, step and grid; the numbers Case.run's."""
    from reports import tasks
    cases = _cases()
    mixed = cases + [cases[-1].replace(memory=0.03, speed=50.0)]
    got = tasks.KernelGroup(mixed).run()
    for c, r in zip(mixed, got):
        assert r.case == c and c.run(threads=1).same_numbers(r)


def test_the_pool_initializer_only_sets_allocator_options():
    from wheelrail.sweep import keep_freed_memory
    assert keep_freed_memory() is None and keep_freed_memory() is None  # idempotent, never raises
