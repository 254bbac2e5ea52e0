"""Every example runs (with small settings) and checks its own answer."""
import os
import subprocess
import sys


def test_receptance_example_runs_and_checks_itself(root, tmp_path):
    out = tmp_path / "g.csv"
    r = subprocess.run([sys.executable, os.path.join(root, "examples", "python", "receptance_example.py"),
                        "--out", str(out), "--n", "60"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "max rel. difference" in r.stdout
    assert out.read_text().splitlines()[0].startswith("f_hz,abs_stiff_544_nd_m_per_n")


def _run_example(root, name, *args, timeout=300):
    return subprocess.run([sys.executable, os.path.join(root, "examples", "python", name)]
                          + [str(a) for a in args], capture_output=True, text=True, timeout=timeout)


def test_receptance_plot_example_writes_a_png_and_checks_itself(root, tmp_path):
    out = tmp_path / "g.png"
    r = _run_example(root, "receptance_plot.py", "--out", out, "--n", 120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "check: pinned-pinned peaks" in r.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_damper_study_example_runs_and_checks_itself(root):
    r = _run_example(root, "damper_study.py", "--quick", "--length", 15, "--workers", 2)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "same roughness in both runs: True" in r.stdout
    assert "pinned-pinned band 1250 Hz" in r.stdout


def test_custom_track_example_reads_its_toml_and_checks_itself(root, tmp_path):
    r = _run_example(root, "custom_track.py", "--out-dir", tmp_path, "--n", 60, "--run")
    assert r.returncode == 0, r.stdout + r.stderr
    assert (tmp_path / "custom_track.toml").exists()
    assert "TOML round trip identical: True" in r.stdout
    assert "smooth run at 50 m/s" in r.stdout


def test_c_example_builds_with_pkg_config_against_the_installed_library(root, tmp_path):
    """make install DESTDIR=... PREFIX=/usr, then cc $(pkg-config --cflags --libs libwr)."""
    import shutil
    if shutil.which("pkg-config") is None or shutil.which("make") is None:
        import pytest
        pytest.skip("pkg-config or make not available")
    stage = tmp_path / "stage"
    r = subprocess.run(["make", "-s", "--no-print-directory", "-C", root, "install",
                        f"DESTDIR={stage}", "PREFIX=/usr"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    env = dict(os.environ, PKG_CONFIG_LIBDIR=str(stage / "usr" / "lib" / "pkgconfig"),
               PKG_CONFIG_SYSROOT_DIR=str(stage), PKG_CONFIG_ALLOW_SYSTEM_CFLAGS="1",
               PKG_CONFIG_ALLOW_SYSTEM_LIBS="1")
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", "libwr"], capture_output=True,
                           text=True, env=env, check=True).stdout.split()
    assert f"-I{stage}/usr/include" in flags and "-lwr" in flags
    exe = tmp_path / "receptance_contact"
    cc = os.environ.get("CC", "cc")
    r = subprocess.run([cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow",
                        "-Wstrict-prototypes", "-Wmissing-prototypes", "-o", str(exe),
                        os.path.join(root, "examples", "c", "receptance_contact.c")] + flags + ["-lm"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, LD_LIBRARY_PATH=str(stage / "usr" / "lib")))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "0 failed" in r.stdout and "FAIL" not in r.stdout


def test_causal_twin_example_runs_and_checks_itself(root):
    r = _run_example(root, "causal_twin.py", "--quick")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "check: causal twin within its bounds: True" in r.stdout
