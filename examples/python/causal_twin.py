"""The causal twin of the publication's tracks: its static stiffnesses, the
loss factor it holds over the band, and what it changes in the time domain
(the energy of g(t < 0), the kernel's static sum, the Figure 7 re-transform).

    python examples/python/causal_twin.py            # both pads, ~1 min
    python examples/python/causal_twin.py --quick    # the stiff pad, memory 0.5 s only

Each number is printed for the publication's hysteretic law and for its
causal twin (wr.Track.paper(..., damping="causal")); the script checks the
twin's: energy before t = 0 <= 1e-8 of the total, static sum within 1e-3 of
G(0) at a 0.5 s memory, re-transform within 1 % (median, 1-2.5 kHz)."""
import argparse

import numpy as np

import wheelrail as wr

ELEMENTS = [("pad", 300e6, 0.30), ("ballast", 40e6, 0.60), ("damper k1", 50.62e6, 0.35),
            ("damper k2", 5.617e6, 0.25), ("rail E", 210e9, 0.01)]


def laws():
    f = np.geomspace(20.0, 5000.0, 400)
    for name, k, eta in ELEMENTS:
        k0, law = wr.Law.constant_loss(k, eta)
        K = law.stiffness(k0, f)
        ripple = np.abs(K.imag / K.real / eta - 1).max()
        decade = abs(law.stiffness(k0, 1000.0)[0]) / abs(law.stiffness(k0, 100.0)[0])
        print(f"{name:10s} eta {eta:4.2f}: k0/k = {k0 / k:.4f}, loss ripple {100 * ripple:.2f} %, "
              f"|K| x{decade:.2f} per decade (100 Hz -> 1 kHz), {len(law.branches)} branches")


def time_functions(pad, memories):
    ok = True
    for damping in ("hysteretic", "causal"):
        t = wr.Track.paper(pad, 0.544, damping=damping)
        x = t.bay / 2
        g = wr.Green(t, x, x, period=1.0, f_max=20000)
        ts, gs = g.samples()
        energy = np.sum(gs[ts < 0] ** 2) / np.sum(gs ** 2)
        f = np.geomspace(1.0, 5000.0, 200)
        G = t.receptance(x, x, f)
        err = np.abs(g.retransform(f) - G) / np.abs(G)
        band = np.median(err[(f > 1000) & (f < 2500)])
        xs = np.linspace(0, t.bay, 17)[:-1]
        G0 = np.mean(t.receptance(xs, xs, 0.0).real)
        sums = {m: np.mean(wr.Kernel(t, speed=1.0, step=0.002, memory=m, f_max=5000).static_sum)
                / G0 - 1 for m in memories}
        print(f"{pad} pad, {damping:10s}: G(0) = {G0:.4e} m/N; energy of g(t<0) {energy:.2e}; "
              f"re-transform |err| median 1-2.5 kHz {100 * band:.2f} %, below 2 kHz max "
              f"{100 * err[f < 2000].max():.2f} %; static sum / G(0) - 1 at 1 m/s: "
              + ", ".join(f"memory {m:g} s {v:+.2e}" for m, v in sums.items()))
        if damping == "causal":
            ok &= energy <= 1e-8 and abs(sums[max(memories)]) < 1e-3 and band < 0.01
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    laws()
    pads = ["stiff"] if args.quick else ["stiff", "soft"]
    memories = [0.5] if args.quick else [0.05, 0.2, 0.5]
    ok = all([time_functions(p, memories) for p in pads])
    print(f"check: causal twin within its bounds: {ok}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
