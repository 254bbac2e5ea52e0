"""Track model, exact receptance and track files, through the Python API."""
import glob
import os

import numpy as np
import pytest

import wheelrail as wr

CASES = [(pad, bay, d) for pad in ("stiff", "soft") for bay in (0.544, 0.594) for d in (False, True)]


@pytest.mark.parametrize("pad,bay,dampers", CASES)
def test_paper_cases_give_finite_receptance_with_correct_static_sign(pad, bay, dampers):
    t = wr.Track.paper(pad=pad, bay=bay, dampers=dampers)
    f = np.geomspace(1, 5000, 50)
    g = t.receptance(bay / 2, bay / 2, f)
    assert g.dtype == np.complex128 and g.shape == f.shape
    assert np.all(np.isfinite(g))
    g0 = t.receptance(bay / 2, bay / 2, 0.0)
    assert g0.real > 0 and abs(g0.imag) < 1e-12 * g0.real  # static: real, positive
    # hysteretic damping makes the point receptance dissipative: Im G <= 0 for f > 0
    assert np.all(g.imag < 0)


def test_receptance_broadcasts_x_xi_and_frequency():
    t = wr.Track.paper(dampers=True)
    x = np.linspace(-1, 1, 7)[:, None]
    f = np.array([50.0, 500.0, 1500.0])[None, :]
    g = t.receptance(x, 0.272, f)
    assert g.shape == (7, 3)
    for i in range(7):
        for j in range(3):
            assert g[i, j] == t.receptance(x[i, 0], 0.272, f[0, j])


@pytest.mark.parametrize("rotation", [False, True])
def test_frequency_grid_in_one_call_equals_one_call_per_frequency(rotation, monkeypatch):
    """A grid (the same points at every frequency) goes to the library in
    one call: the same numbers, bit for bit, as one call per frequency,
    also for signed zeros and for frequencies whose points differ."""
    from wheelrail import track as track_mod
    t = wr.Track.paper(dampers=True)
    grids = [(0.0, 0.0, np.linspace(0.0, 3000.0, 301)),
             (np.linspace(-1, 1, 9)[:, None], 0.1, np.geomspace(10, 5000, 40)[None, :]),
             (np.array([-0.0, 0.0, 0.3]), np.array([0.0, -0.0, 0.27]), np.linspace(-500, 2000, 7)[:, None]),
             (np.array([0.1, 0.2, 0.3]), 0.0, np.array([10.0, 10.0, 20.0]))]  # unequal groups
    pairs, used = track_mod.receptance_pairs, []

    def spy(x, xi, f, rot, call, call_grid):  # which runs take the one-call path
        def grid_call(*a):
            used.append(len(grid))
            return call_grid(*a)
        return pairs(x, xi, f, rot, call, grid_call)

    monkeypatch.setattr(track_mod, "receptance_pairs", spy)
    grid = []
    for x, xi, f in grids:
        grid.append(t.receptance(x, xi, f, rotation=rotation))
    assert used == [0, 1, 2]  # the grids, not the unequal groups
    monkeypatch.setattr(track_mod, "receptance_pairs", lambda *a: pairs(*a[:5]))  # no call_grid
    for (x, xi, f), a in zip(grids, grid):
        b = t.receptance(x, xi, f, rotation=rotation)
        for u, v in zip(a if rotation else [a], b if rotation else [b]):
            assert u.shape == v.shape and u.tobytes() == v.tobytes()


def test_reciprocity_and_hermitian_symmetry():
    t = wr.Track.paper(pad="soft", bay=0.594, dampers=True)
    x, xi, f = 0.1, -0.9, np.array([37.0, 900.0, 3100.0])
    a = t.receptance(x, xi, f)
    np.testing.assert_allclose(t.receptance(xi, x, f), a, rtol=1e-10)
    np.testing.assert_allclose(t.receptance(x, xi, -f), np.conj(a), rtol=1e-13)


def test_agrees_with_free_rail_closed_form_without_supports():
    t = wr.Track(wr.Rail.paper(), 0.6, [])
    d = np.array([0.0, 0.3, 2.2])
    np.testing.assert_allclose(t.receptance(d + 0.1, 0.1, 700.0), wr.free_receptance(wr.Rail.paper(), d, 700.0),
                               rtol=1e-10)


def test_dampers_reduce_the_pinned_pinned_peak():
    f = np.linspace(900, 1300, 401)
    g0 = abs(wr.Track.paper(dampers=False).receptance(0.272, 0.272, f))
    g1 = abs(wr.Track.paper(dampers=True).receptance(0.272, 0.272, f))
    assert g1.max() < 0.8 * g0.max()


def test_bloch_eigenvalues_pair_and_decay():
    lam = wr.Track.paper(dampers=True).bloch([100.0, 1070.0])
    assert lam.shape == (2, 4)
    assert np.all(abs(lam[:, :2]) < 1)
    np.testing.assert_allclose(lam[:, :2] * lam[:, 2:], 1.0, rtol=1e-12)


def test_rotation_response_is_returned_and_odd_about_the_force():
    t = wr.Track(wr.Rail.paper(), 0.6, [])
    g, th = t.receptance(np.array([0.4, -0.2]), 0.1, 300.0, rotation=True)
    np.testing.assert_allclose(th[0], -th[1], rtol=1e-10)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_nonfinite_inputs_raise_value_errors(bad):
    t = wr.Track.paper()
    with pytest.raises(ValueError, match="finite"):
        t.receptance(bad, 0.0, 100.0)
    with pytest.raises(wr.WrValueError):
        t.receptance(0.0, 0.0, bad)


def test_wrong_dtypes_are_rejected():
    t = wr.Track.paper()
    with pytest.raises(ValueError, match="real numbers"):
        t.receptance(np.array(["a"]), 0.0, 100.0)
    with pytest.raises(ValueError):
        t.receptance(np.array([1 + 1j]), 0.0, 100.0)


def test_empty_arrays_give_empty_results():
    assert wr.Track.paper().receptance(np.array([]), 0.0, 100.0).shape == (0,)


def test_noncontiguous_arrays_are_handled():
    t = wr.Track.paper()
    x = np.linspace(0, 1, 20)[::3]
    np.testing.assert_array_equal(t.receptance(x, 0.1, 200.0), t.receptance(x.copy(), 0.1, 200.0))


def test_c_errors_become_exceptions_carrying_the_c_message():
    with pytest.raises(wr.WrValueError, match=r"rail\.E = -1"):
        wr.Track(wr.Rail(E=-1.0), 0.5, [])
    with pytest.raises(ValueError, match="coincide"):
        wr.Track(wr.Rail(), 0.5, [wr.Attachment.spring(0.1, 1e8, 0.1), wr.Attachment.spring(0.1, 2e8, 0.1)])
    with pytest.raises(ValueError, match=r"attachments\[0\]\.x"):
        wr.Track(wr.Rail(), 0.5, [wr.Attachment.spring(0.7, 1e8, 0.1)])
    with pytest.raises(wr.WrSingularError, match="omega = 0"):
        wr.Track(wr.Rail(), 0.5, []).receptance(0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="pad"):
        wr.Track.paper(pad="medium")


def test_paper_track_files_equal_the_presets(root):
    files = sorted(glob.glob(os.path.join(root, "examples", "tracks", "paper_*.toml")))
    assert len(files) == 8
    for path in files:
        t = wr.Track.from_toml(path)
        name = os.path.basename(path)[:-5].split("_")
        ref = wr.Track.paper(pad=name[1], bay=int(name[2]) / 1000, dampers=len(name) == 4)
        assert t.rail == ref.rail and t.bay == ref.bay and t.attachments == ref.attachments
        assert t.receptance(0.2, 0.2, 1000.0) == ref.receptance(0.2, 0.2, 1000.0)


def test_track_file_round_trip(tmp_path):
    t = wr.Track(wr.Rail(eta=0.02), 0.61, [wr.Attachment.oscillator(0.2, 3e7, 0.1, 4.0),
                                            wr.Attachment.sleeper(0.0, 1e8, 0.2, 150, 5e7, 0.5)],
                 name='my "test" track')
    p = tmp_path / "t.toml"
    p.write_text(t.to_toml())
    t2 = wr.Track.from_toml(p)
    assert t2.attachments == t.attachments and t2.rail == t.rail and t2.name == t.name


@pytest.mark.parametrize("text,match", [
    ("[cell]\nbay = 0.5\nfoo = 1\n", "unknown key"),
    ("[cell]\nbay = 0.5\n[rail]\nEE = 1\n", "unknown key"),
    ("bogus = 1\n[cell]\nbay = 0.5\n", "unknown top-level"),
    ("[rail]\nE = 2e11\n", "missing \\[cell\\]"),
    ("[cell]\n", "missing cell.bay"),
    ('[cell]\nbay = "long"\n', "expected a number"),
    ('[cell]\nbay = 0.5\n[[attachment]]\nkind = "spring"\nx = 0.1\nk = 1e8\n', "missing key"),
    ('[cell]\nbay = 0.5\n[[attachment]]\nkind = "spring"\nx = 0.1\nk = 1e8\neta = 0.1\nm = 3\n', "unknown key"),
    ('[cell]\nbay = 0.5\n[[attachment]]\nkind = "magnet"\nx = 0.1\n', "kind"),
    ('[cell]\nbay = 0.5\n[[attachment]]\nkind = "spring"\nx = 0.1\nk = true\neta = 0.1\n', "expected a number"),
    ("[cell]\nbay = -0.5\n", "bay = -0.5"),
    ("[cell\nbay = 0.5\n", "line 1: expected ']' to close the header"),
])
def test_bad_track_files_name_the_problem(tmp_path, text, match):
    p = tmp_path / "bad.toml"
    p.write_text(text)
    with pytest.raises(ValueError, match=match):
        wr.Track.from_toml(p)


def test_missing_track_file_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        wr.Track.from_toml(tmp_path / "nope.toml")
