"""The frequency-domain solution of several wheels on one rail in the
linear limit: a small harmonic roughness r0 e^{i(w t + k a_i)} under wheel
i (k = w / V: wheel i at x + a_i meets the profile a_i / V earlier than the
wheel at x), the contact linearised about each static load, and

    (A_H + A_vehicle(w) + A_rail(w)) Q = -r,

Q the contact-force amplitudes (N), A_H = diag(1 / k_H,i) the Hertz
compliances (k_H = 1.5 C_H^(2/3) Q0^(1/3)), A_vehicle the vehicle's
receptance at its wheel dofs (wheel displacement per unit downward force)
and A_rail[i, j] the rail's displacement under wheel i per unit force of
wheel j.  Then the rail under wheel i is w = A_rail Q and the wheel
z = -A_vehicle Q.

Two versions of the rail and the vehicle:

* ``continuous``: A_rail from the track's receptance between the wheel
  positions, averaged over the bay (the wheels' positions in the bay sweep
  it uniformly): G(x + a_i, x + a_j, w) for stationary loads.  It neglects
  the motion of the loads, an error of first order in V / c, c the phase
  speed of the rail's waves at w (``bending_wave_speed``: about 420 m/s at
  100 Hz and 1300 m/s at 1 kHz on the Table 1 rail, V / c = 5-15 % at
  60 m/s; measured on the paper track below 800 Hz: up to 12 % at 60 m/s,
  2 % at 20 m/s, and much more near the pinned-pinned frequency, where the
  moving load crosses the bays' standing waves), and the parametric
  (sleeper-passing) coupling between w and w + n 2 pi V / l, of second
  order in the variation of G along the bay.  The hysteretic receptance
  is not causal: with causal=True the Green's function truncated to t >= 0
  is used, as in the time-domain model (without, another 7-25 % near the
  track resonance).  A_vehicle is the exact S^T (K + i w C - w^2 M)^{-1} S.
* ``discrete``: the same discrete system as the time stepper: A_rail the
  z-transform of the phase-averaged kernel tables, sum_k mean_p K_ij[p][k]
  zeta^{-k}, zeta = e^{i w dt} (the loads' motion included, through the
  kernel), and A_vehicle the vehicle's exact first-order-hold
  discretisation (force piecewise linear over a step, as the stepper
  integrates it).  It differs from a time-domain run only by the
  parametric coupling and the Hertz nonlinearity, both second order.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import checks, stability
from .track import Track
from .vehicle import Vehicle

TWO_PI = 2.0 * math.pi


def hertz_compliance(vehicle: Vehicle, loads=None) -> np.ndarray:
    """1 / k_H per wheel (m/N) at the static loads (default
    vehicle.static_loads()): the linearised Hertz spring k_H =
    dQ/d delta = 1.5 C_H^(2/3) Q0^(1/3)."""
    q = vehicle.static_loads() if loads is None else np.asarray(loads, dtype=float)
    if np.any(q <= 0):
        raise checks.invalid(f"static loads {q}: every wheel needs a positive load for a "
                             "linearised contact")
    ch = np.asarray(vehicle.hertz)
    return 1.0 / (1.5 * ch ** (2.0 / 3.0) * q ** (1.0 / 3.0))


def bending_wave_speed(rail, f_hz):
    """Phase speed (m/s) of free Euler-Bernoulli bending waves on the rail,
    (EI / m)^(1/4) sqrt(w): the scale of the stationary-load (Doppler)
    error V / c of the continuous solution."""
    w = TWO_PI * np.asarray(f_hz, dtype=float)
    return (rail.E * rail.second_moment / rail.mass_per_length) ** 0.25 * np.sqrt(w)


# ------------------------------------------------------------------ vehicle
def expm(A) -> np.ndarray:
    """Matrix exponential by scaling and squaring with the [8/8] Pade
    approximant (relative error ~1e-15 for ||A|| / 2^s <= 1/2; Higham,
    SIAM J. Matrix Anal. Appl. 26, 2005, for the method)."""
    A = np.asarray(A, dtype=float)
    norm = np.linalg.norm(A, 1)
    s = max(0, int(math.ceil(math.log2(norm / 0.5)))) if norm > 0.5 else 0
    X = A / 2.0 ** s
    c = [1.0]
    for k in range(1, 9):  # Pade [8/8] coefficients c_k = c_{k-1} (q - k + 1) / (k (2q - k + 1))
        c.append(c[-1] * (8 - k + 1) / (k * (16 - k + 1)))
    I = np.eye(A.shape[0])
    Xk, N, D = I.copy(), I * c[0], I * c[0]
    for k in range(1, 9):
        Xk = Xk @ X
        N = N + c[k] * Xk
        D = D + (-1) ** k * c[k] * Xk
    E = np.linalg.solve(D, N)
    for _ in range(s):
        E = E @ E
    return E


def vehicle_foh(vehicle: Vehicle, dt: float):
    """The vehicle's exact discretisation for forces piecewise linear over
    a step of dt s: (Phi, G0, G1) with y_{n+1} = Phi y_n + G0 u_n + G1 u_{n+1},
    y = [x, x'] (2n) and u the N wheel forces (downward)."""
    n, N = vehicle.n_dofs, vehicle.n_wheels
    Minv = np.linalg.inv(vehicle.mass)
    Z = np.zeros((2 * n + 2 * N, 2 * n + 2 * N))
    Z[:n, n:2 * n] = np.eye(n)
    Z[n:2 * n, :n] = -Minv @ vehicle.stiffness
    Z[n:2 * n, n:2 * n] = -Minv @ vehicle.damping
    Z[n:2 * n, 2 * n:2 * n + N] = Minv @ vehicle.selection
    Z[2 * n:2 * n + N, 2 * n + N:] = np.eye(N)  # u' = slope, constant over the step
    E = expm(Z * dt)
    Phi, E1, E2 = E[:2 * n, :2 * n], E[:2 * n, 2 * n:2 * n + N], E[:2 * n, 2 * n + N:]
    return Phi, E1 - E2 / dt, E2 / dt


def vehicle_receptance(vehicle: Vehicle, f_hz, dt: float | None = None) -> np.ndarray:
    """A_vehicle (len(f), N, N), m/N: continuous (dt None) or the discrete
    system's (first-order hold at step dt s; its steady response to u_n =
    U zeta^n, zeta = e^{i w dt})."""
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    if dt is None:
        return vehicle.receptance(f)
    Phi, G0, G1 = vehicle_foh(vehicle, dt)
    S = vehicle.selection
    n = vehicle.n_dofs
    out = np.empty((f.size, vehicle.n_wheels, vehicle.n_wheels), dtype=np.complex128)
    I = np.eye(2 * n)
    for k, fk in enumerate(f):
        z = np.exp(1j * TWO_PI * fk * dt)
        Y = np.linalg.solve(z * I - Phi, G0 + z * G1)
        out[k] = S.T @ Y[:n]
    return out


# ------------------------------------------------------------------ rail
def rail_receptance(track: Track, offsets, f_hz, phases: int = 32,
                    causal: bool = False) -> np.ndarray:
    """A_rail (len(f), N, N), m/N, stationary loads: G(x + a_i, x + a_j, w)
    averaged over `phases` positions x of the vehicle in the bay (midpoint
    rule; the integrand is periodic with kinks at the supports, so the
    error falls as phases^-2: ~1e-4 with 32).  causal=True: G of the
    Green's function truncated to t >= 0 (wr.Green.retransform), as the
    time-domain model uses it (the hysteretic damping's G is not causal;
    Figure 7); about 0.07 s per pair and phase."""
    checks.instance(track, Track, "track")
    phases = checks.integer(phases, "phases", minimum=1)
    a = np.asarray(offsets, dtype=float)
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    x = (np.arange(phases) + 0.5) * track.bay / phases
    if not checks.flag(causal, "causal"):
        X = x[:, None, None] + a[None, :, None]      # receiver
        XI = x[:, None, None] + a[None, None, :]     # source
        G = track.receptance(X[None], XI[None], f[:, None, None, None])
        return G.mean(axis=1)
    from .green import Green
    N = a.size
    out = np.zeros((f.size, N, N), dtype=np.complex128)
    for i in range(N):
        for j in range(i, N):  # reciprocity: G(x, xi) = G(xi, x)
            out[:, i, j] = np.mean([Green(track, xp + a[i], xp + a[j]).retransform(f)
                                    for xp in x], axis=0)
            out[:, j, i] = out[:, i, j]
    return out


def _check_tables(tables, n_wheels):
    """Refuse tables that are not those of n_wheels wheels: a dict keyed by
    (receiver, source) in 0..n_wheels-1 holding every wheel's own table
    (tables of fewer wheels would leave the others on a rigid rail)."""
    if not isinstance(tables, dict) or not tables:
        raise checks.invalid(f"tables: {checks.shown(tables)}: expected the kernel tables "
                             "{(i, j): (lag_first, K)} (KernelSet.tables()) or a wr.Track")
    bad = [k for k in tables if not (isinstance(k, tuple) and len(k) == 2 and
                                     all(isinstance(i, (int, np.integer)) and 0 <= i < n_wheels
                                         for i in k))]
    if bad:
        raise checks.invalid(f"tables: key {bad[0]!r}: expected a pair (i, j) of wheel indices "
                             f"0..{n_wheels - 1} (the vehicle has {n_wheels} wheels)")
    missing = [i for i in range(n_wheels) if (i, i) not in tables]
    if missing:
        wheels = 1 + max(max(k) for k in tables)
        raise checks.invalid(f"tables: no own table (i, i) for wheel(s) {missing}: the tables are "
                             f"of {wheels} wheel(s), the vehicle has {n_wheels}")


def rail_from_tables(tables, n_wheels: int, dt: float, f_hz) -> np.ndarray:
    """A_rail (len(f), N, N), m/N, of the discrete system: tables[(i, j)] =
    (lag_first, K) with K[p, k] the kernel table of receiver i and source
    j at lag lag_first + k; sum_k mean_p K[p, k] zeta^{-(lag_first + k)}."""
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    _check_tables(tables, n_wheels)
    out = np.zeros((f.size, n_wheels, n_wheels), dtype=np.complex128)
    w = TWO_PI * f * dt
    powers = {}  # zeta^{-k} for each lag range, shared by the pairs that have it
    for (i, j), (first, K) in tables.items():
        kbar = np.asarray(K, dtype=float).mean(axis=0)
        key = (int(first), kbar.size)
        if key not in powers:
            powers[key] = np.exp(-1j * w[:, None] * (first + np.arange(kbar.size))[None, :])
        out[:, i, j] = powers[key] @ kbar
    return out


def passivity_margin(A) -> np.ndarray:
    """The passivity margin (m/N) of receptance matrices A (len(f), N, N)
    per frequency, as libwr defines it (wr_passivity_margin, wr_train.h
    "Passivity"; wheelrail.stability.margin): the largest eigenvalue of the
    anti-Hermitian part (A - A^H)/2i.  A passive
    coupling has it <= 0; where it is positive the rail between the wheels
    can feed energy into their loop, and the N-wheel system may be
    unstable.  The hysteretic receptance is passive; its causal truncation
    (the time-domain model's) need not be, between wheels a few metres
    apart where the rail's own loss factor is the only damping (tests)."""
    return stability.margin(A)


# ------------------------------------------------------------------ solution
@dataclasses.dataclass
class LinearSolution:
    """The linear multi-wheel response per unit roughness amplitude at each
    frequency: complex arrays (len(f), N) of the contact force (N/m), rail
    and wheel displacement (m/m) under each wheel; ``f_hz``, ``speed``."""

    f_hz: np.ndarray
    speed: float
    contact_force: np.ndarray
    rail_displacement: np.ndarray
    wheel_displacement: np.ndarray

    def mean_square(self, quantity, roughness, fmin, fmax, points=200):
        """Mean square of `quantity` under each wheel (array N) for a
        random roughness of one-sided PSD roughness.psd(Omega) (m^3/rad,
        Omega = w / V rad/m) between fmin and fmax Hz: the integral of
        |T|^2 S(Omega) dOmega by the trapezoidal rule in log frequency over
        `points` frequencies (the transfer function is re-evaluated there
        only if this solution holds them: call solve on a fine grid)."""
        T = getattr(self, quantity)
        sel = (self.f_hz >= fmin) & (self.f_hz <= fmax)
        f = self.f_hz[sel]
        om = TWO_PI * f / self.speed
        S = roughness.psd(om)
        g = np.abs(T[sel]) ** 2 * S[:, None]
        return np.trapezoid(g, om, axis=0)


def solve(track_or_tables, vehicle: Vehicle, speed: float, f_hz, *, dt=None, phases=32,
          causal=False, loads=None) -> LinearSolution:
    """The linear response (see the module docstring) at frequencies f_hz
    (Hz, > 0).  track_or_tables: a wr.Track (continuous version; dt must
    be None) or the kernel tables {(i, j): (lag_first, K)} of the wheels
    (discrete version; dt the kernel's step time)."""
    speed = checks.number(speed, "speed", positive=True, unit="m/s")
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    if np.any(f <= 0):
        raise checks.invalid("f_hz: frequencies must be positive")
    N = vehicle.n_wheels
    if isinstance(track_or_tables, Track):
        if dt is not None:
            raise checks.invalid("dt: the continuous solution (a Track) takes no step")
        Ar = rail_receptance(track_or_tables, vehicle.offsets, f, phases, causal)
    else:
        dt = checks.number(dt, "dt", positive=True, unit="s")
        Ar = rail_from_tables(track_or_tables, N, dt, f)
    Av = vehicle_receptance(vehicle, f, dt)
    AH = np.diag(hertz_compliance(vehicle, loads))
    a = np.asarray(vehicle.offsets)
    r = np.exp(1j * TWO_PI * f[:, None] * a[None, :] / speed)  # (nf, N), unit amplitude
    Q = -np.linalg.solve(AH[None] + Av + Ar, r[..., None])[..., 0]
    w = np.einsum("fij,fj->fi", Ar, Q)
    z = -np.einsum("fij,fj->fi", Av, Q)
    return LinearSolution(f, speed, Q, w, z)
