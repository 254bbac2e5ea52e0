"""Input and output files under hostile conditions: devices, FIFOs,
symbolic links, endless files, byte-order marks, signals, a full disk."""
import errno
import json
import os
import signal
import stat
import subprocess
import sys
import time

import numpy as np
import pytest

import wheelrail as wr
import wheelrail.atomicfile as af
from wheelrail import inputfile
from wheelrail.cli import main as cli_main
from wheelrail.defectfile import load_defects
from wheelrail.fitfiles import read_receptance_csv

READERS = {
    "track": lambda p: wr.Track.from_toml(p),
    "vehicle": lambda p: wr.Vehicle.from_toml(p),
    "layout": lambda p: wr.FiniteTrack.from_toml(p),
    "defects": lambda p: load_defects(p),
    "measured profile": lambda p: wr.MeasuredProfile.from_csv(p),
    "receptance csv": lambda p: read_receptance_csv(p),
}


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "pipe"
    os.mkfifo(path)
    return path


@pytest.mark.parametrize("reader", sorted(READERS))
def test_every_reader_refuses_a_fifo_without_blocking(reader, fifo):
    t0 = time.monotonic()
    with pytest.raises(wr.WrIOError, match=r"pipe: is a FIFO"):
        READERS[reader](fifo)
    assert time.monotonic() - t0 < 5  # no open() waiting for a writer


@pytest.mark.parametrize("reader", sorted(READERS))
def test_every_reader_refuses_dev_zero_at_once(reader):
    t0 = time.monotonic()
    with pytest.raises(wr.WrIOError, match="/dev/zero: is a character device"):
        READERS[reader]("/dev/zero")
    assert time.monotonic() - t0 < 5


@pytest.mark.parametrize("reader", sorted(READERS))
def test_every_reader_refuses_a_file_descriptor_number(reader):
    # open(3) would read file descriptor 3
    with pytest.raises(wr.WrIOError, match="3 is not a file name"):
        READERS[reader](3)


def test_a_data_file_above_its_cap_is_refused_before_reading(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate(inputfile.DATA_MAX + 1)  # sparse: no disk used
    with pytest.raises(wr.WrValueError, match=f"big.csv: {inputfile.DATA_MAX + 1} bytes"):
        wr.MeasuredProfile.from_csv(big)


def test_a_data_file_is_checked_against_the_memory_limit(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate(40 << 20)  # below the cap, but parsed it takes ~16 bytes per byte
    previous = wr.set_memory_limit("512M")
    try:
        with pytest.raises(wr.WrMemoryError, match=r"reading measured profile .*big.csv "
                                                   r"\(41943040 bytes\) needs about 640 MiB"):
            wr.MeasuredProfile.from_csv(big)
    finally:
        wr.set_memory_limit(previous)


def test_a_utf8_bom_keeps_the_first_point_of_a_headerless_profile(tmp_path):
    p = tmp_path / "bom.csv"
    p.write_bytes(b"\xef\xbb\xbf0.0,0.0001\n0.1,0.0\n0.2,0.0001\n")
    prof = wr.MeasuredProfile.from_csv(p)
    assert prof.x.size == 3 and prof.x[0] == 0.0 and prof.z[0] == 0.0001


def test_a_decode_error_names_the_file(tmp_path):
    p = tmp_path / "latin1.csv"
    p.write_bytes(b"x,z\n0,0\n1,0.001\xe9\n")
    with pytest.raises(wr.WrValueError, match=r"latin1.csv: not UTF-8 text \(byte 15"):
        wr.MeasuredProfile.from_csv(p)


def test_measured_heights_in_mm_read_as_metres_are_refused(tmp_path):
    p = tmp_path / "mm.csv"
    p.write_text("x,z\n0,0\n0.1,1.0\n0.2,0\n")
    with pytest.raises(wr.WrValueError, match="line 3: height 1 m .* wrong unit"):
        wr.MeasuredProfile.from_csv(p)
    assert wr.MeasuredProfile.from_csv(p, unit="mm").z.max() == pytest.approx(1e-3)


# ---------------------------------------------------------------- outputs
def test_a_symlink_is_written_through_and_kept(tmp_path):
    target = tmp_path / "real.csv"
    target.write_text("old\n")
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    af.write_text(link, "new\n")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.csv", "real.csv"]


def test_a_dangling_symlink_is_refused(tmp_path):
    link = tmp_path / "link.csv"
    link.symlink_to(tmp_path / "nowhere" / "x.csv")
    with pytest.raises(wr.WrIOError, match="a symbolic link to .*does not exist"):
        af.check_target(link, "-o")
    with pytest.raises(wr.WrIOError, match="does not exist"):
        af.write_text(link, "x")
    assert link.is_symlink()


def test_a_fifo_is_not_replaced(tmp_path, fifo):
    for fn in (lambda: af.check_target(fifo, "-o"), lambda: af.write_text(fifo, "x")):
        with pytest.raises(wr.WrIOError, match="is a FIFO"):
            fn()
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert os.listdir(tmp_path) == ["pipe"]


def test_a_link_to_a_fifo_is_not_replaced(tmp_path, fifo):
    link = tmp_path / "out.csv"
    link.symlink_to(fifo)
    with pytest.raises(wr.WrIOError, match="is a FIFO"):
        af.write_text(link, "x")
    assert link.is_symlink() and stat.S_ISFIFO(os.stat(link).st_mode)


@pytest.mark.skipif(os.geteuid() != 0, reason="mknod of a character device needs root")
def test_a_character_device_is_not_replaced(tmp_path):
    dev = tmp_path / "full"
    os.mknod(dev, stat.S_IFCHR | 0o666, os.makedev(1, 7))  # /dev/full's numbers, in tmp
    r = cli_main(["roughness", "--length", "0.1", "-o", str(dev)])
    assert r == 2
    assert stat.S_ISCHR(os.lstat(dev).st_mode)


SIGNAL_SCRIPT = r"""
import os, signal, sys, wheelrail.atomicfile as af
with af.atomic_open(sys.argv[1]) as f:
    f.write("partial\n" * 1000)
    f.flush()
    os.kill(os.getpid(), getattr(signal, sys.argv[2]))
    f.write("never\n")
"""


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGHUP"])
def test_a_signal_while_writing_leaves_no_temporary_file(tmp_path, sig):
    out = tmp_path / "out.csv"
    out.write_text("previous\n")
    r = subprocess.run([sys.executable, "-c", SIGNAL_SCRIPT, str(out), sig],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 128 + getattr(signal, sig), r.stderr
    assert os.listdir(tmp_path) == ["out.csv"]
    assert out.read_text() == "previous\n"


def test_outputs_written_together_replace_nothing_on_a_full_disk(tmp_path, monkeypatch):
    a, b = tmp_path / "a.toml", tmp_path / "b.png"
    a.write_text("old a\n")
    b.write_bytes(b"old b")
    real_fsync, calls = os.fsync, []

    def fsync(fd):
        calls.append(fd)
        if len(calls) == 2:  # the second file's data do not fit
            raise OSError(errno.ENOSPC, "No space left on device")
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    with pytest.raises(OSError, match="No space"):
        with af.atomic_files() as open_output:
            open_output(a).write("new a\n")
            open_output(b, "wb").write(b"new b")
    assert a.read_text() == "old a\n" and b.read_bytes() == b"old b"
    assert sorted(os.listdir(tmp_path)) == ["a.toml", "b.png"]


def test_fit_on_a_full_disk_keeps_its_previous_output(tmp_path, root, monkeypatch):
    track = wr.Track.paper()
    f = np.geomspace(50, 1500, 12)
    meas = tmp_path / "m.csv"
    meas.write_text("f_hz,abs_m_per_n\n" + "".join(
        f"{x:.8g},{abs(g):.8e}\n" for x, g in zip(f, track.receptance(0.272, 0.272, f))))
    out = tmp_path / "fitted.toml"
    out.write_text("previous\n")
    real_fsync = os.fsync

    def fsync(fd):  # the PNG report, written after the TOML, hits a full disk
        if ".fitted.png." in os.readlink(f"/proc/self/fd/{fd}"):
            raise OSError(errno.ENOSPC, "No space left on device")
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", fsync)
    r = cli_main(["fit", "--track", root + "/examples/tracks/paper_stiff_544.toml",
                  "--receptance", str(meas), "--x", "0.272", "--params", "k_pad", "-o", str(out)])
    assert r == 2
    assert out.read_text() == "previous\n"
    assert sorted(os.listdir(tmp_path)) == ["fitted.toml", "m.csv"]


def test_fit_refuses_a_fit_estimated_above_its_time_limit():
    track = wr.Track.paper()
    f = np.geomspace(50, 1500, 400)
    data = wr.ReceptanceData(f, track.receptance(0.272, 0.272, f), x=0.272)
    with pytest.raises(wr.WrValueError, match=r"800 residuals for 2 parameter\(s\).*would take "
                                              r"about \d+ s, above time_limit = 1e-06 s"):
        wr.fit_track(track, data, "k_pad,k_ballast", time_limit=1e-6)


# ---------------------------------------------------------------- command line
def test_run_json_summary_is_strict_json(tmp_path, capsys):
    # a cell of 2 m has no critical speed (NaN): null, with the reason
    assert cli_main(["run", "--bay", "2.0", "--length", "2", "--memory", "0.01",
                     "--fmax", "2000"]) == 0
    text = capsys.readouterr().out
    summary = json.loads(text, parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    for key, reason in summary.get("not_finite", {}).items():
        assert summary[key] is None and "nan" in reason


def test_escape_codes_in_a_name_are_escaped_on_stderr(tmp_path, capsys):
    p = tmp_path / "t.toml"
    p.write_text('name = "evil \\u001b[2J\\u009b31m"\n[cell]\nbay = 0.6\n[[attachment]]\n'
                 'kind = "spring"\nx = 0.0\nk = 1e8\neta = 0.1\n')
    assert cli_main(["run", "--track", str(p), "--length", "0.6", "--memory", "0.01",
                     "--fmax", "2000"]) == 0
    err = capsys.readouterr().err
    assert "\x1b" not in err and "\x9b" not in err
    assert "evil \\x1b[2J\\x9b31m" in err
