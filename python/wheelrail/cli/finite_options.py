"""Command-line options for the finite-track solver, shared by sub-commands:

    --finite-bays N     the periodic track as a finite stretch of N bays
                        (cells -(N//2) .. N - N//2 - 1, centred on x = 0)
                        closed by its exact semi-infinite continuation: an
                        independent cross-check of the periodic solver
    --layout FILE.toml  a finite layout file (docs/finite_layout.md); its
                        [track] defaults to the command line's track;
                        with --damping causal its laws are made causal

A sub-command calls add_finite_options(parser) when it registers, then
finite_track_or_none(args, periodic_track) and uses the result (when not
None) in place of the periodic track.
"""
from ..finite import FiniteTrack


def add_finite_options(p):
    g = p.add_argument_group("finite track (sparse solver, non-periodic layouts)")
    g.add_argument("--finite-bays", type=int, metavar="N", default=None,
                   help="use N bays of the track (centred on x = 0) with exact semi-infinite "
                        "periodic ends instead of the infinite periodic solver")
    g.add_argument("--layout", metavar="FILE.toml", default=None,
                   help="finite layout file (docs/finite_layout.md); without its own [track] "
                        "it uses the --pad/--bay/--dampers/--track track")


def finite_track_or_none(args, periodic_track):
    """The FiniteTrack asked for by --finite-bays / --layout, or None."""
    bays = getattr(args, "finite_bays", None)
    layout = getattr(args, "layout", None)
    if bays is not None and layout is not None:
        raise ValueError("--finite-bays and --layout are exclusive (a layout sets its own "
                         "stretch)")
    if layout is not None:
        finite = FiniteTrack.from_toml(layout, track=periodic_track)
        # --damping causal: the layout's own [track] and springs too, not only
        # the command line's track
        causal = getattr(args, "damping", "hysteretic") == "causal"
        return finite.causal_twin() if causal else finite
    if bays is not None:
        if bays < 1:
            raise ValueError(f"--finite-bays = {bays}: must be >= 1")
        return FiniteTrack.from_periodic(periodic_track, bays, first_bay=-(bays // 2))
    return None
