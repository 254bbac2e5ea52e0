"""Parts of the report that need no sweep: the plotted-data CSV of a figure,
the published-vs-computed differences and verdicts, the settings as TOML,
the published numbers file."""
import csv
import io
import tomllib

import numpy as np
import pytest


def test_plotted_data_holds_lines_error_bars_bars_and_vertical_lines(reports):
    from reports.figures import common
    fig, ax = common.new_figure(1, 2)
    x = np.array([1.0, 2.0, 3.0])
    ax[0][0].plot(x, x ** 2, label="square")
    ax[0][0].errorbar(x, -x, yerr=[0.1, 0.2, 0.3], label="with bars")
    ax[0][0].axhline(0.0)                       # a reference line: not data
    ax[0][0].set_xlabel("f (Hz)")
    common.panel_label(ax[0][0], "(a) lines")
    ax[0][1].bar([10.0, 20.0], [5.0, 7.0], width=2.0, label="bars")
    ax[0][1].vlines([30.0], 0, [9.0], label="harmonic")
    img = common.png_uri(fig)
    rows = list(csv.DictReader(io.StringIO(img.csv)))
    square = [r for r in rows if r["series"] == "square"]
    assert [float(r["y"]) for r in square] == [1.0, 4.0, 9.0]
    assert square[0]["panel"] == "(a) lines" and square[0]["x_label"] == "f (Hz)"
    bars = [r for r in rows if r["series"] == "with bars"]
    assert [float(r["y_err"]) for r in bars] == pytest.approx([0.1, 0.2, 0.3])
    assert [(float(r["x"]), float(r["y"])) for r in rows if r["series"] == "bars"] == [(10, 5), (20, 7)]
    assert [(float(r["x"]), float(r["y"])) for r in rows if r["series"] == "harmonic"] == [(30, 9)]
    assert len(rows) == 3 + 3 + 2 + 1  # the axhline is left out
    assert img.csv_uri.startswith("data:text/csv;charset=utf-8;base64,")


def test_curve_rows_are_the_bytes_of_a_row_by_row_csv_writer(reports):
    """The curves' rows are written in one piece: the same bytes as
    csv.writer row by row, for labels that need quoting and numbers that
    are not finite, with error bars shorter than the curve."""
    from reports.figures import common
    fields = ['(a) say "hi", then', "w\nline", "x, m", ""]
    x = np.array([1.0, -0.0, np.nan, 1e-300, 123456789.0])
    y = np.array([np.inf, -np.inf, 2.5, 1 / 3, -7.0])
    for e in ([], [0.1, 0.2], [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]):
        ref = io.StringIO()
        w = csv.writer(ref, lineterminator="\n")
        for i in range(x.size):
            w.writerow(fields + [common._num(x[i]), common._num(y[i]),
                                 common._num(e[i]) if i < len(e) else ""])
        out = io.StringIO()
        common._write_points(out, fields, x, y, e)
        assert out.getvalue() == ref.getvalue()


def test_large_figure_data_is_offered_gzip_compressed(reports):
    import base64
    import gzip
    from reports.figures import common
    big = common.Image("data:image/png;base64,", "x" * (common.Image.GZIP_ABOVE + 1))
    assert big.csv_uri.startswith("data:application/gzip;base64,") and big.csv_name == ".csv.gz"
    data = base64.b64decode(big.csv_uri.split(",", 1)[1])
    assert gzip.decompress(data).decode() == big.csv
    assert big.csv_uri == common.Image(big.uri, big.csv).csv_uri  # reproducible bytes


def test_one_yardstick_judges_rows_and_effects(reports):
    from reports import comparison as c, yardstick as ys
    rel = {"id": "rand.stiff.q_rms", "value": 10.0, "unit": "kN"}
    assert c._difference(rel, c.Value(10.4, "")) == ("+4.0 %", True)
    assert c._difference(rel, c.Value(9.0, "")) == ("−10.0 %", False)
    # one realisation: within two standard deviations of our seed mean agrees
    assert c._difference(rel, c.Value(9.0, "", sd=0.6))[1]
    assert not c._difference(rel, c.Value(9.0, "", sd=0.4))[1]
    db = {"id": "att.stiff.544.q", "value": 4.956, "unit": "dB"}
    assert c._difference(db, c.Value(4.5, "")) == ("−0.46 dB", True)
    assert not c._difference(db, c.Value(2.5, "", sd=0.2))[1]
    assert "unexplained" in c._reason(db, False) and c._reason(db, True) == ""
    approx = {"id": "rec.anti", "value": 220.0, "unit": "Hz", "approx": True}
    assert c._difference(approx, c.Value(233.0, ""))[1]  # a plot reading: 10 %
    assert not c._difference(approx, c.Value(250.0, ""))[1]
    cross = {"id": "steady.stiff.cross", "value": 300.0, "unit": "Hz"}
    assert c._difference(cross, c.Value((221.0, 331.0), ""))[1]
    assert not c._difference(cross, c.Value((331.0, 441.0), ""))[1]
    close = {"id": "find.iso", "value": 0.0, "unit": "dB", "kind": "statement", "claim": "close"}
    assert not c._difference(close, c.Value((2.2, 4.7), ""))[1]
    assert c._difference(close, c.Value((-0.3, 0.4), ""))[1]
    rng = {"id": "steady.red.stiff.544", "value": [700.0, 1300.0], "unit": "Hz", "approx": True}
    ok = c.Value((720.0, 1250.0), "")
    assert c._difference(rng, ok)[1]
    amp = c.Value((720.0, 1250.0), "")
    amp.amplified = [(1100.0, 3.0)]  # a harmonic amplified inside the range: it differs
    assert not c._difference(rng, amp)[1]
    # effects: twice the paired spread and 0.5 dB
    assert ys.effect([1.0, 1.1, 0.9])[2] and not ys.effect([0.4, 0.45, 0.35])[2]
    assert not ys.effect([1.0, -1.0, 2.0])[2]
    assert ys.larger([3.0, 3.1, 2.9], [1.0, 1.2, 0.9]) == "a"
    assert ys.larger([1.0, 1.1], [1.05, 1.0]) == "equal"
    assert ys.css_class("agrees") == "v-ok" and ys.css_class("not reproduced") == "v-bad"
    assert ys.css_class("partly reproduced") == "v-part" and ys.css_class("1.2") == ""


def test_csv_names_never_use_matplotlib_placeholders(reports):
    from reports.figures import common
    fig, ax = common.new_figure(1, 2)
    ax[0][0].plot([1, 2], [3, 4])                 # no label: matplotlib's _child0
    ax[0][0].plot([1, 2], [5, 6], label="_nolegend_")
    ax[0][0].set_ylabel("force (N)")
    ax[0][1].plot([1, 2], [1, 1])                 # no title either
    ax[0][1].set_xlabel("f (Hz)")
    ax[0][1].set_ylabel("level (dB)")
    common.panel_label(ax[0][0], "(a) forces")
    img = common.png_uri(fig)
    rows = list(csv.DictReader(io.StringIO(img.csv)))
    assert {r["series"] for r in rows} == {"force (N)", "force (N) (2)", "level (dB)"}
    assert {r["panel"] for r in rows} == {"(a) forces", "level (dB) against f (Hz)"}
    assert img.panels == ("a",)


def test_published_numbers_file_is_complete_and_quoted_as_numbers(root, reports):
    from reports import comparison
    with open(comparison.PUBLISHED, "rb") as fh:
        data = tomllib.load(fh)
    assert data["doi"] == "10.3390/app151810027"
    ids = [r["id"] for r in data["result"]]
    assert len(ids) == len(set(ids)) == 61
    assert sum(1 for r in data["result"] if r.get("identity")) == 10
    for r in data["result"]:
        v = r["value"]
        assert isinstance(v, (int, float)) or (isinstance(v, list) and len(v) == 2), r["id"]
        assert r["source"].startswith(("Fig", "Section")) and r["unit"] is not None
    assert [c["n"] for c in data["conclusion"]] == [1, 2, 3, 4, 5, 6]
    assert [c["id"] for c in data["claim"]] == ["speed.q_above_w", "wheel.little", "bay.shorter"]
    assert len(data["input"]) == 26


def test_settings_toml_round_trips(reports):
    from reports.settings import FULL, QUICK
    for s in (FULL, QUICK):
        d = tomllib.loads(s.toml())
        assert d["name"] == s.name and d["seeds"] == list(s.seeds)
        assert d["window"] == "hann" and d["step"] == s.step
        assert "segment" not in d  # None: a comment line
    assert len(FULL.seeds) >= 8


def test_multiwheel_roughness_is_sampled_once_with_the_same_numbers(reports):
    """The section's roughness gives Roughness.sample's arrays (bit for bit),
    each call its own copy, and the rest of the roughness (its PSD)."""
    import wheelrail as wr
    from reports.multiwheel import SampledOnce
    rough = wr.Roughness.paper(seed=3)
    once = SampledOnce(rough)
    a = once.sample(0.0, 500, 0.004)
    assert a.tobytes() == rough.sample(0.0, 500, 0.004).tobytes()
    a[:] = 0.0  # the caller's copy: the next call is untouched
    assert once.sample(0.0, 500, 0.004).tobytes() == rough.sample(0.0, 500, 0.004).tobytes()
    assert once.sample(0.0, 501, 0.004).size == 501
    om = np.array([1.0, 10.0])
    assert np.array_equal(once.psd(om), rough.psd(om))
    assert not hasattr(once, "for_wheel")  # a rail profile, not a wheel's defect
