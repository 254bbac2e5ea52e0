"""wheelrail noise: rolling-noise band spectra of one track (CSV with units
in the header; a PNG of the sound power beside it; optionally the CNOSSOS-EU
transfer functions as NoiseModelling-style JSON)."""
import os

from ..noise import NoiseSettings, rolling_noise
from ..roughness_spectra import RoughnessSpectrum
from .common import add_track_options, check_output, output, to_stdout, track_from_args


def register(sub):
    p = sub.add_parser("noise", help="rolling noise: sound power, pass-by level, CNOSSOS-EU L_H (CSV + PNG)")
    add_track_options(p)
    p.add_argument("--speed", type=float, default=60.0, help="train speed, m/s (default 60)")
    p.add_argument("--axles", type=int, default=4, help="axles passing the microphone (default 4)")
    p.add_argument("--roughness", metavar="FILE.csv", default=None,
                   help="rail roughness spectrum (wavelength_m|wavelength_mm, level_db); "
                        "default the ISO 3095 limit")
    p.add_argument("--wheel-roughness", metavar="FILE.csv", default=None,
                   help="wheel roughness spectrum (same columns); default none")
    p.add_argument("--filter", choices=["2d", "1d", "none"], default="2d",
                   help="contact filter (default 2d)")
    p.add_argument("--figure", default=None, metavar="FILE.png",
                   help="power spectra (default: beside -o with .png; none with the CSV on stdout)")
    p.add_argument("--cnossos-json", default=None, metavar="FILE.json",
                   help="also write L_H,TR and L_H,VEH in NoiseModelling's JSON layout")
    p.add_argument("-o", "--output", default=None, help="output CSV (default stdout)")
    p.set_defaults(func=run)


def run(args):
    check_output(args)
    track = track_from_args(args)
    rough = RoughnessSpectrum.from_csv(args.roughness) if args.roughness else None
    wrough = RoughnessSpectrum.from_csv(args.wheel_roughness) if args.wheel_roughness else None
    res = rolling_noise(track, None, rough, args.speed, wheel_roughness=wrough, axles=args.axles,
                        settings=NoiseSettings(contact_filter=args.filter))
    with output(args.output) as out:
        res.write_csv(out)
    fig_path = args.figure or (None if to_stdout(args.output)
                               else os.path.splitext(args.output)[0] + ".png")
    if fig_path:
        from ..noise_plot import power_figure
        power_figure({track.name or "track": res}).savefig(fig_path, dpi=110)
    if args.cnossos_json:
        from ..cnossos import write_json
        write_json(args.cnossos_json, {track.name or "track": res})
    return 0
