import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VENV_BIN = os.path.join(ROOT, ".venv", "bin")


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def reports(root):
    """The repository's `reports` package (not installed: it is imported
    from the checkout)."""
    sys.path.insert(0, root)
    try:
        import reports
        yield reports
    finally:
        sys.path.remove(root)


@pytest.fixture
def cli():
    """Run the installed `wheelrail` command; returns CompletedProcess."""
    import subprocess

    def run(*args, **kw):
        exe = os.path.join(VENV_BIN, "wheelrail")
        if not os.path.exists(exe):
            exe = None
        cmd = [exe] if exe else [sys.executable, "-m", "wheelrail.cli"]
        return subprocess.run(cmd + [str(a) for a in args], capture_output=True, text=True,
                              timeout=300, **kw)
    return run


@pytest.fixture
def cli_refuses(cli):
    """Run the command line with arguments it must refuse: exit status 2 and
    a single error line on stderr, never a traceback. Returns that line."""
    def run(*args, **kw):
        r = cli(*args, **kw)
        assert r.returncode == 2, (args, r.returncode, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in r.stderr, (args, r.stderr)
        assert lines[0].startswith(("wheelrail: error:", "error:")), (args, lines)
        return lines[0]
    return run


@pytest.fixture(scope="module")
def track():
    """The publication's stiff-pad track with dampers on a 0.6 m bay; a
    module that needs another track defines its own `track` fixture."""
    import wheelrail as wr
    return wr.Track.paper(pad="stiff", bay=0.6, dampers=True)


@pytest.fixture(scope="module")
def rough():
    """A small roughness (2 to 52 rad/m in 1000 steps, seed 7): quick to
    build, enough for the checks that do not look at the spectrum."""
    import wheelrail as wr
    return wr.Roughness(omega_min=2.0, omega_max=52.0, d_omega=0.05, seed=7)
