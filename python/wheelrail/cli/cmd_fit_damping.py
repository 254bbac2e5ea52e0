"""wheelrail fit-damping: a passive damping law fitted to a measured complex
dynamic stiffness (CSV f_hz,k_real,k_imag; N/m), as keys for a track file.

    wheelrail fit-damping pad.csv --law prony --branches 4 -o pad_law.toml

The output is the spring's lines of an [[attachment]] (k_pad, eta_pad = 0,
law_pad and the law's parameters; --suffix for another spring): paste them
in place of k_pad and eta_pad.  Its comments give the fit's relative RMS residual and
each parameter's standard deviation (wheelrail.damping_fit).
"""
import numpy as np

from .. import inputfile
from ..damping_fit import LAWS, fit_damping
from ..trackfile import _law_lines, _line
from .common import output

COLUMNS = ("f_hz", "k_real", "k_imag")


def register(sub):
    p = sub.add_parser("fit-damping", help="fit a passive damping law to K(f) (CSV "
                                           "f_hz,k_real,k_imag) as track-file keys")
    p.add_argument("csv", help="measured dynamic stiffness: columns f_hz,k_real,k_imag (N/m)")
    p.add_argument("--law", choices=LAWS, default="prony", help="law (default %(default)s)")
    p.add_argument("--branches", type=int, default=4,
                   help="prony branches, log-spaced over the data's band (default %(default)s)")
    p.add_argument("--suffix", default="_pad",
                   help="key suffix of the spring (default %(default)s; _ballast, 1, 2 or '' "
                        "for a spring attachment)")
    p.add_argument("-o", "--output", default=None, help="output TOML (default stdout)")
    p.set_defaults(func=run)


def read_csv(path):
    """(f_hz, K) from a CSV with the header f_hz,k_real,k_imag."""
    text = inputfile.read_text(path, "measured dynamic stiffness", inputfile.DATA_MAX,
                               inputfile.DATA_EXPANSION)
    lines = text.splitlines()
    header = [h.strip() for h in (lines[0] if lines else "").split(",")]
    if tuple(header) != COLUMNS:
        raise ValueError(f"{path}: header {','.join(header)!r}: expected "
                         f"{','.join(COLUMNS)}")
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != 3:
            raise ValueError(f"{path}:{n}: expected 3 values, got {len(cells)}")
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            raise ValueError(f"{path}:{n}: {line.strip()!r}: expected numbers") from None
    if not rows:
        raise ValueError(f"{path}: no data rows")
    a = np.array(rows)
    return a[:, 0], a[:, 1] + 1j * a[:, 2]


def snippet(fit, suffix, source) -> str:
    """The spring's track-file keys with the fit's quality as comments."""
    lines = [f"# wheelrail fit-damping {source}: {fit.law.name} law, {fit.f_hz.size} frequencies "
             f"{fit.f_hz.min():g}-{fit.f_hz.max():g} Hz, RMS relative residual {fit.rms:.3g}",
             "# one standard deviation: " + ", ".join(f"{n} {fit.sigma[n]:.3g}"
                                                      for n in fit.values),
             _line("k" + suffix, fit.k, "N/m (static stiffness K(0))"),
             _line("eta" + suffix, 0.0, "loss factor: only the hysteretic law reads it")]
    return "\n".join(lines + _law_lines(fit.law, suffix)) + "\n"


def run(args):
    f, K = read_csv(args.csv)
    fit = fit_damping(f, K, law=args.law, branches=args.branches)
    with output(args.output) as out:
        out.write(snippet(fit, args.suffix, args.csv))
    return 0
