"""The report's section "Track that is not periodic" (reports/figures/
stretch.py): its figures build from the quick settings, the published
numbers beside them are the literature file's, and its runs register as
pool tasks of the section."""
import tomllib


def test_the_section_is_registered_with_its_two_figures(reports):
    from reports import registry
    figs = [s.number for s in registry.specs() if s.section == "stretch"]
    assert figs == ["S1", "S2"] and not registry.spec("S1").needs_sweep


def test_hanging_sleeper_figure_sets_the_published_rise_beside_its_own(reports, root):
    from reports import registry, settings
    from reports.context import Context
    ctx = Context(settings.QUICK)
    fig = registry.spec("S2").run(ctx)
    with open(f"{root}/reports/stretch_literature.toml", "rb") as fh:
        lit = tomllib.load(fh)
    rows = fig.tables[0].rows
    published = rows[-1]
    assert published[4] == f"+{100 * lit['hanging_sleeper_ballast_force']['value']:.0f}"
    assert published[6] == f"+{100 * lit['hanging_sleeper_displacement']['value']:.0f}"
    # a void, complete or over a gap, loads both neighbours more at every speed run
    assert {r[1] for r in rows[:-1]} == {"ballast removed", "1 mm gap"}
    for r in rows[:-1]:
        assert all(float(c.replace("−", "-")) > 0 for c in r[4:8]), r
    assert fig.uri.panels == ("a", "b") and "ballast force" in fig.uri.csv
    # the runs were the section's pool tasks (one per case and speed)
    assert {k[2] for k in ctx._jobs if k[:2] == ("stretch", "hanging")} == \
        {"intact", "removed", "gap"}
