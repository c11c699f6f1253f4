"""mechlti benchmarks: each case against the strongest baselines, interleaved in one process.

    python bench/run.py [--quick] [--json out.json] [--case NAME ...]

Method. A case times mechlti and each of its baselines in alternating rounds (the order
rotates from round to round), after one warm-up call of each, with the BLAS libraries
pinned to one thread on both sides (threadpoolctl; the setting is printed). It reports
the median and the interquartile range of the rounds, the ratio baseline / mechlti (> 1:
mechlti is faster) and the largest difference between the results. A baseline that is
timed on part of the work and scaled says so in its notes, and covers at least 10 % of
the work. Each (case, baseline) pair is its own line, named ``<case>_<baseline>``.

The machine is shared and noisy: read the ratios, not the absolute times. ``--quick``
runs smaller problems with fewer rounds; ``smoke`` (the test suite's) checks only that
each case still runs and agrees.

Add a case by writing a function ``case_<name>(mode)`` decorated with ``@case`` that
returns a list of :class:`Comparison`; ``mode`` is "full", "quick" or "smoke".
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from dataclasses import asdict, dataclass, field

import numpy as np

CASES = {}
THREADS = 1  # BLAS threads for both sides of every comparison


@dataclass
class Timing:
    median: float
    q1: float
    q3: float
    rounds: int

    @property
    def iqr(self) -> float:
        return self.q3 - self.q1


@dataclass
class Comparison:
    name: str  # <case>_<baseline>
    mechlti: Timing
    baseline: Timing
    baseline_label: str
    max_difference: float
    target_ratio: float | None = None
    notes: list[str] = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    @property
    def ratio(self) -> float:
        return self.baseline.median / self.mechlti.median

    @property
    def meets_target(self) -> bool | None:
        return None if self.target_ratio is None else self.ratio >= self.target_ratio

    def line(self) -> str:
        flag = {None: "no target", True: "ok", False: "BELOW TARGET"}[self.meets_target]
        target = "" if self.target_ratio is None else f"target {self.target_ratio:g}x, "
        return (f"{self.name:<34} mechlti {self.mechlti.median:9.4g} s "
                f"(IQR {self.mechlti.iqr:.2g})  baseline {self.baseline.median:9.4g} s "
                f"(IQR {self.baseline.iqr:.2g})  ratio {self.ratio:8.2f}x ({target}{flag})  "
                f"max|diff| {self.max_difference:.1e}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ratio"] = self.ratio
        d["meets_target"] = self.meets_target
        d["mechlti"]["iqr"] = self.mechlti.iqr
        d["baseline"]["iqr"] = self.baseline.iqr
        return d


def case(func):
    CASES[func.__name__.removeprefix("case_")] = func
    return func


def interleaved(funcs: dict, rounds: int) -> dict:
    """Median and quartiles of each callable, timed in alternating rounds."""
    names = list(funcs)
    for name in names:  # warm-up
        funcs[name]()
    samples = {name: [] for name in names}
    for r in range(rounds):
        order = names[r % len(names):] + names[:r % len(names)]
        for name in order:
            t0 = time.perf_counter()
            funcs[name]()
            samples[name].append(time.perf_counter() - t0)
    out = {}
    for name, xs in samples.items():
        q1, med, q3 = np.percentile(xs, [25, 50, 75])
        out[name] = Timing(float(med), float(q1), float(q3), rounds)
    return out


def _rounds(mode: str, full: int = 7, quick: int = 5) -> int:
    return {"full": full, "quick": quick, "smoke": 1}[mode]


def environment() -> dict:
    import control
    import scipy
    import sympy
    from threadpoolctl import threadpool_info

    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {
        "python": platform.python_version(), "numpy": np.__version__,
        "scipy": scipy.__version__, "control": control.__version__,
        "sympy": sympy.__version__, "cpu": cpu, "cores": os.cpu_count(),
        "blas_threads": THREADS,
        "blas": sorted({f"{i['internal_api']} {i['version']} ({i['architecture']})"
                        for i in threadpool_info() if i["user_api"] == "blas"}),
    }


# ---------------------------------------------------------------------------------------
# closed forms
# ---------------------------------------------------------------------------------------


@case
def case_transition_matrix(mode: str) -> list[Comparison]:
    """sdof.transition_matrix at many times against a loop of scipy.linalg.expm."""
    import mpmath as mp
    from scipy import linalg

    from mechlti import sdof

    wn, zeta = 10.0, 0.1
    n = {"full": 10**6, "quick": 10**5, "smoke": 10**3}[mode]
    n_loop = n // 10  # 10 % of the work: 10^5 expm calls already take seconds per round
    t = np.linspace(0.0, 20.0, n)  # omega_n t up to 200
    sub = t[::10]
    A = np.array([[0.0, 1.0], [-(wn**2), -2 * zeta * wn]])

    def loop():
        return np.array([linalg.expm(A * tk) for tk in sub])

    tm = interleaved({"mechlti": lambda: sdof.transition_matrix(wn, zeta, t),
                      "expm": loop}, _rounds(mode, 5, 3))
    base = tm["expm"]
    scaled = Timing(base.median * n / n_loop, base.q1 * n / n_loop, base.q3 * n / n_loop,
                    base.rounds)
    ours_sub = sdof.transition_matrix(wn, zeta, sub)
    diff = float(np.max(np.abs(ours_sub - loop())))
    check = sub[:: max(1, sub.size // 100)]
    err_ours = err_expm = 0.0
    with mp.workdps(50):
        Am = mp.matrix(A.tolist())
        for tk in check:
            ref = np.array(mp.expm(Am * mp.mpf(tk)).tolist(), dtype=float)
            scale = np.exp(-zeta * wn * tk) * np.array([[1, 1 / wn], [wn, 1]])
            err_ours = max(err_ours, float(np.max(np.abs(
                sdof.transition_matrix(wn, zeta, tk) - ref) / scale)))
            err_expm = max(err_expm, float(np.max(np.abs(linalg.expm(A * tk) - ref) / scale)))
    notes = [f"{n:,} times; the expm loop ran on every tenth ({n_loop:,}, 10 % of the work) "
             "and its time was scaled by 10",
             f"error against 50-digit mpmath on {check.size} times, on the decay envelope: "
             f"closed form {err_ours:.1e}, expm {err_expm:.1e}"]
    return [Comparison("transition_matrix_expm", tm["mechlti"], scaled,
                       "scipy.linalg.expm loop", diff, 50.0, notes,
                       {"error_closed_form": err_ours, "error_expm": err_expm, "n": n})]


@case
def case_magnification_sweep(mode: str) -> list[Comparison]:
    """harmonic.magnification_factor on zeta x r grids: the numpy one-liner, the memory
    floor and a loop of control.frequency_response."""
    import control as ct

    from mechlti import harmonic

    nz, nr = {"full": (1000, 10000), "quick": (1000, 10000), "smoke": (20, 500)}[mode]
    zetas = np.linspace(0.001, 2.0, nz)
    r = np.logspace(-2, 2, nr)

    def ours():
        return harmonic.magnification_factor(r[np.newaxis, :], zetas[:, np.newaxis])

    def one_liner():
        rr, zz = r[np.newaxis, :], zetas[:, np.newaxis]
        return 1.0 / np.sqrt((1 - rr**2) ** 2 + (2 * zz * rr) ** 2)

    def floor():  # allocate the output and write every entry once
        out = np.empty((nz, nr))
        out.fill(1.0)
        return out

    def loop():  # omega_n = 1, so the frequency ratio is the frequency
        return np.array([np.abs(ct.frequency_response(ct.tf([1.0], [1.0, 2.0 * z, 1.0]),
                                                      r).complex) for z in zetas])

    tm = interleaved({"mechlti": ours, "numpy": one_liner, "floor": floor, "control": loop},
                     _rounds(mode, 7, 5))
    a = ours()
    rel_np = float(np.max(np.abs(a - one_liner()) / a))
    rel_ct = float(np.max(np.abs(a - loop()) / a))
    size = f"{nz:,} damping ratios x {nr:,} frequency ratios ({nz * nr * 8 / 1e6:.0f} MB out)"
    return [
        Comparison("magnification_sweep_numpy", tm["mechlti"], tm["numpy"],
                   "numpy one-liner 1/sqrt((1-r²)² + (2ζr)²)", rel_np, None,
                   [size, "the one-liner cancels near r = 1 for small ζ and loses "
                    "accuracy there; mechlti factors 1 - r² as (1 - r)(1 + r)"]),
        Comparison("magnification_sweep_floor", tm["mechlti"], tm["floor"],
                   "allocating and writing the output (memory floor)", 0.0, 0.4,
                   [size, "ratio >= 0.4 means mechlti stays within 2.5x of the floor"]),
        Comparison("magnification_sweep_control", tm["mechlti"], tm["control"],
                   "control.frequency_response loop over the damping ratios", rel_ct, None,
                   [size, "the whole loop, no scaling"]),
    ]


# ---------------------------------------------------------------------------------------
# simulation
# ---------------------------------------------------------------------------------------


def spring_chain(n: int, stiffness=1.0e4, damping=2.0, mass=1.0, local: float = 0.0):
    """n equal masses in a line, springs and dashpots between them and to ground at one end;
    a force on the last mass. ``local`` adds a dashpot to ground at the first mass, which
    makes the damping non-classical."""
    from mechlti import MultiDofSystem

    K = np.zeros((n, n))
    C = np.zeros((n, n))
    for i in range(n):
        K[i, i] += stiffness
        C[i, i] += damping
        if i + 1 < n:
            for A, v in ((K, stiffness), (C, damping)):
                A[i, i] += v
                A[i, i + 1] -= v
                A[i + 1, i] -= v
    C[0, 0] += local
    E = np.zeros((n, 1))
    E[-1, 0] = 1.0
    return MultiDofSystem(mass * np.eye(n), C, K, E)


def _simulate_cases(label: str, n: int, N: int, mode: str, method: str, local: float,
                    targets: dict) -> list[Comparison]:
    import control as ct
    from scipy import signal

    from mechlti import discrete

    T = 1e-3
    chain = spring_chain(n, local=local)
    sys = chain.ss("displacement", dofs=[0, n - 1], name="chain")  # both ends
    rng = np.random.default_rng(0)
    u = np.repeat(rng.standard_normal(-(-N // 100)), 100)[:N]  # piecewise constant
    t = np.arange(N) * T
    dsys = discrete.zoh_ss(sys, T)
    lti = (np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D))
    dlti = (np.asarray(dsys.A), np.asarray(dsys.B), np.asarray(dsys.C), np.asarray(dsys.D), T)
    funcs = {
        "mechlti": lambda: discrete.simulate(sys, T, u, method=method).outputs,
        "lsim": lambda: signal.lsim(lti, u, t, interp=False)[1],
        "dlsim": lambda: signal.dlsim(dlti, u, t)[1],
        "forced_response": lambda: ct.forced_response(dsys, t, U=u).outputs,
    }
    tm = interleaved(funcs, _rounds(mode, 9, 5))
    ours = funcs["mechlti"]()
    scale = float(np.max(np.abs(ours)))
    out = []
    labels = {"lsim": "scipy.signal.lsim(interp=False) (ZOH, from the continuous model)",
              "dlsim": "scipy.signal.dlsim on the ZOH model",
              "forced_response": "control.forced_response on the ZOH model"}
    for key, text in labels.items():
        theirs = np.asarray(funcs[key]())
        theirs = theirs.T if theirs.shape != ours.shape else theirs
        rel = float(np.max(np.abs(ours - theirs))) / scale
        out.append(Comparison(
            f"{label}_{key}", tm["mechlti"], tm[key], text, rel, targets.get(key),
            [f"{n} dof ({2 * n} states), {N:,} steps, T = {T:g} s, outputs: both end "
             f"displacements, method={method!r}" + (", a local damper (non-classical)"
                                                     if local else ""),
             "max|diff| is relative to the peak output; every side starts from the "
             "continuous or ZOH model built once outside the timing"]))
    return out


@case
def case_simulate_chain(mode: str) -> list[Comparison]:
    """discrete.simulate of a 50-dof chain (100 states), 100,000 ZOH steps."""
    n, N = {"full": (50, 100_000), "quick": (50, 100_000), "smoke": (10, 2_000)}[mode]
    return _simulate_cases("simulate_chain", n, N, mode, "auto", 0.0, {"lsim": 20.0})


@case
def case_simulate_400(mode: str) -> list[Comparison]:
    """discrete.simulate of a 200-dof chain (400 states), 10,000 ZOH steps."""
    n, N = {"full": (200, 10_000), "quick": (200, 10_000), "smoke": (10, 500)}[mode]
    return _simulate_cases("simulate_400", n, N, mode, "auto", 0.0, {"lsim": 10.0})


@case
def case_simulate_dense_400(mode: str) -> list[Comparison]:
    """The dense (lifted) route on a non-classically damped 200-dof chain, 10,000 steps."""
    n, N = {"full": (200, 10_000), "quick": (200, 10_000), "smoke": (10, 500)}[mode]
    return _simulate_cases("simulate_dense_400", n, N, mode, "dense", 5.0, {})


@case
def case_simulate_batch(mode: str) -> list[Comparison]:
    """discrete.simulate of many input records at once against a loop over them."""
    from mechlti import discrete

    n, R, N = {"full": (50, 64, 10_000), "quick": (50, 64, 10_000), "smoke": (10, 4, 500)}[mode]
    out = []
    for local, label in ((0.0, "modal"), (5.0, "dense")):
        sys = spring_chain(n, local=local).ss("displacement", dofs=[0, n - 1])
        u = np.random.default_rng(2).standard_normal((R, 1, N))
        funcs = {"mechlti": lambda sys=sys, u=u: discrete.simulate(sys, 1e-3, u).outputs,
                 "loop": lambda sys=sys, u=u: [discrete.simulate(sys, 1e-3, u[r]).outputs
                                              for r in range(R)]}
        tm = interleaved(funcs, _rounds(mode, 7, 5))
        batch = funcs["mechlti"]()
        loop = np.stack(funcs["loop"](), axis=1)
        rel = float(np.max(np.abs(batch - loop)) / np.max(np.abs(loop)))
        out.append(Comparison(f"simulate_batch_{label}_loop", tm["mechlti"], tm["loop"],
                              "a loop of simulate over the records", rel, None,
                              [f"{R} records of {N:,} steps, {n} dof, the {label} route"]))
    return out


# ---------------------------------------------------------------------------------------
# modal analysis
# ---------------------------------------------------------------------------------------


@case
def case_modal_frf(mode: str) -> list[Comparison]:
    """Receptance matrix of a chain, every input and output: the modal sum against a
    numpy.linalg.solve loop and control.frequency_response."""
    import control as ct

    from mechlti import modal

    n, F = {"full": (200, 2000), "quick": (100, 500), "smoke": (10, 50)}[mode]
    s0 = spring_chain(n)
    from mechlti import MultiDofSystem

    s = MultiDofSystem(s0.mass, modal.modal_damping(s0.mass, s0.stiffness, 0.02), s0.stiffness)
    w = np.linspace(0.0, 1.2 * s.modes().natural_frequencies[-1], F)
    M, C, K, E = s.mass, s.damping, s.stiffness, np.eye(n)

    def loop():
        out = np.empty((F, n, n), dtype=complex)
        for i, wk in enumerate(w):
            out[i] = np.linalg.solve(K - wk * wk * M + 1j * wk * C, E)
        return out

    ss = s.ss()
    sub = w[::10]  # python-control on 10 % of the frequencies: its full run takes minutes

    def control():
        return ct.frequency_response(ss, sub).complex

    def floor():  # allocate the output and write every entry once
        out = np.empty((F, n, n), dtype=complex)
        out.fill(1.0)
        return out

    tm = interleaved({"mechlti": lambda: s.frf(w), "solve": loop, "control": control,
                      "floor": floor}, _rounds(mode, 5, 3))
    ours = s.frf(w)
    rel = float(np.max(np.abs(ours - loop())) / np.max(np.abs(ours)))
    theirs = np.moveaxis(control(), -1, 0)
    rel_ct = float(np.max(np.abs(ours[::10] - theirs)) / np.max(np.abs(ours)))
    c = tm["control"]
    f = w.size / sub.size
    scaled = Timing(c.median * f, c.q1 * f, c.q3 * f, c.rounds)
    size = (f"{n} dof, {F:,} frequencies, all {n} x {n} entries "
            f"({F * n * n * 16 / 1e9:.2f} GB of output)")
    return [Comparison("modal_frf_solve", tm["mechlti"], tm["solve"],
                       "numpy.linalg.solve per frequency", rel, 20.0,
                       [size, "max|diff| relative to the largest entry"]),
            Comparison("modal_frf_floor", tm["mechlti"], tm["floor"],
                       "allocating and writing the output (memory floor)", 0.0, None,
                       [size, "the modal sum's arithmetic is 4 F n² m flops (one real matrix "
                        "product); its ratio to this floor bounds what any faster kernel "
                        "could gain"]),
            Comparison("modal_frf_control", tm["mechlti"], scaled,
                       "control.frequency_response of ss()", rel_ct, None,
                       [size, f"python-control ran on every tenth frequency ({sub.size}, "
                        f"10 %) and its time was scaled by {f:g}"])]


@case
def case_modal_simulate(mode: str) -> list[Comparison]:
    """A classically damped chain, ZOH steps: simulate's modal route against its dense
    route, scipy.signal.lsim and control.forced_response."""
    import control as ct
    from scipy import signal

    from mechlti import discrete

    n, N = {"full": (500, 100_000), "quick": (200, 20_000), "smoke": (10, 1_000)}[mode]
    T = 1e-3
    chain = spring_chain(n)
    sys = chain.ss("displacement", dofs=[0, n // 2, n - 1], name="chain")
    rng = np.random.default_rng(1)
    u = np.repeat(rng.standard_normal(-(-N // 100)), 100)[:N]
    t = np.arange(N) * T
    part = N // 10  # the python-control loop on 10 % of the steps: minutes otherwise
    dsys = discrete.zoh_ss(sys, T)
    lti = (np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D))
    funcs = {
        "mechlti": lambda: discrete.simulate(sys, T, u).outputs,
        "dense": lambda: discrete.simulate(sys, T, u, method="dense").outputs,
        "lsim": lambda: signal.lsim(lti, u, t, interp=False)[1],
        "forced_response": lambda: ct.forced_response(dsys, t[:part], U=u[:part]).outputs,
    }
    tm = interleaved(funcs, _rounds(mode, 5, 3))
    ours = funcs["mechlti"]()
    scale = float(np.max(np.abs(ours)))
    notes = [f"{n} dof ({2 * n} states), {N:,} steps, T = {T:g} s, three displacement "
             "outputs; max|diff| relative to the peak output"]
    out = []
    for key, text in (("dense", "mechlti's dense (lifted) recursion"),
                      ("lsim", "scipy.signal.lsim(interp=False)")):
        theirs = np.asarray(funcs[key]())
        theirs = theirs.T if theirs.shape != ours.shape else theirs
        rel = float(np.max(np.abs(ours - theirs))) / scale
        out.append(Comparison(f"modal_simulate_{key}", tm["mechlti"], tm[key], text, rel,
                              10.0 if key == "dense" else None, list(notes)))
    fr = tm["forced_response"]
    f = N / part
    rel = float(np.max(np.abs(ours[:, :part] - funcs["forced_response"]()))) / scale
    out.append(Comparison("modal_simulate_forced_response", tm["mechlti"],
                          Timing(fr.median * f, fr.q1 * f, fr.q3 * f, fr.rounds),
                          "control.forced_response on the ZOH model", rel, None,
                          notes + [f"python-control ran {part:,} steps (10 %), scaled by "
                                   f"{f:g}"]))
    return out


# ---------------------------------------------------------------------------------------
# shock and random vibration
# ---------------------------------------------------------------------------------------


@case
def case_srs(mode: str) -> list[Comparison]:
    """Shock response spectrum: 200 natural frequencies over a long record, against
    pyyeti.srs.srs on the same record and method (ramp-invariant filter, no resampling)."""
    from pyyeti import srs

    from mechlti import shock

    n, nf = {"full": (10**6, 200), "quick": (10**5, 200), "smoke": (2_000, 5)}[mode]
    sr = 20_000.0
    rng = np.random.default_rng(4)
    t = np.arange(n) / sr
    a = rng.standard_normal(n) * 9.81
    freq = np.logspace(0.5, np.log10(2000.0), nf)
    zeta = 0.05

    def theirs():
        return srs.srs(a, sr, freq, 1 / (2 * zeta), ic="zero", stype="absacce", peak="abs",
                       rolloff="none", time="primary", parallel="no")

    tm = interleaved({"mechlti": lambda: shock.shock_response_spectrum(t, a, freq, zeta),
                      "pyyeti": theirs}, _rounds(mode, 5, 3))
    ours = shock.shock_response_spectrum(t, a, freq, zeta).primary
    rel = float(np.max(np.abs(ours - theirs()) / theirs()))
    return [Comparison("srs_pyyeti", tm["mechlti"], tm["pyyeti"],
                       "pyyeti.srs.srs (absolute acceleration, primary, no roll-off)", rel,
                       1.0, [f"{nf} frequencies, {n:,} samples; mechlti also computes the "
                             "exact residual spectrum in the same call"])]


@case
def case_frf_estimate(mode: str) -> list[Comparison]:
    """H1 and coherence of a 16-channel record (one force, fifteen responses), against a
    loop of scipy.signal.csd and welch over the responses."""
    from scipy import signal

    from mechlti import frf

    n = {"full": 10**6, "quick": 2 * 10**5, "smoke": 20_000}[mode]
    L, fs = 4096, 2048.0
    rng = np.random.default_rng(5)
    force = rng.standard_normal(n)
    # fifteen responses: the force through first-order filters of different corners, plus noise
    responses = np.empty((15, n))
    for j in range(15):
        b, a = signal.butter(2, 20.0 + 40.0 * j, fs=fs)
        responses[j] = signal.lfilter(b, a, force) + 0.01 * rng.standard_normal(n)
    t = np.arange(n) / fs

    def loop():
        _, pxx = signal.welch(force, fs=fs, nperseg=L)
        h, coh = [], []
        for y in responses:
            _, pxy = signal.csd(force, y, fs=fs, nperseg=L)
            _, pyy = signal.welch(y, fs=fs, nperseg=L)
            h.append(pxy / pxx)
            coh.append(np.abs(pxy) ** 2 / (pxx * pyy))
        return np.array(h).T, np.array(coh).T

    tm = interleaved({"mechlti": lambda: frf.estimate_frf(t, force, responses, segment=L),
                      "csd": loop}, _rounds(mode, 5, 3))
    ours = frf.estimate_frf(t, force, responses, segment=L)
    h, coh = loop()
    diff = max(float(np.max(np.abs(ours.frf[:, :, 0] - h)) / np.max(np.abs(h))),
               float(np.max(np.abs(ours.coherence - coh))))
    return [Comparison("frf_estimate_csd", tm["mechlti"], tm["csd"],
                       "scipy.signal.csd and welch per response channel", diff, 3.0,
                       [f"1 force + 15 responses, {n:,} samples, {L}-sample Hann segments at "
                        "50 % overlap; max|diff| relative to the largest |H1| (and absolute "
                        "in the coherence)"])]


@case
def case_random_rms(mode: str) -> list[Comparison]:
    """rms response of an n-dof chain to a PSD specification: quadrature against the FRF
    against a trapezoid of |H|^2 S on a fine grid."""
    from mechlti import MultiDofSystem, modal, shock

    n = {"full": 20, "quick": 20, "smoke": 4}[mode]
    s0 = spring_chain(n)
    s = MultiDofSystem(s0.mass, modal.modal_damping(s0.mass, s0.stiffness, 0.02), s0.stiffness,
                       s0.input_matrix)
    spec = shock.PSDSpec.from_slopes([2.0, 8.0, 30.0, 80.0], [3.0, 0.0, -3.0], (8.0, 1.0))

    def ours():
        return shock.random_response(s, spec, output="displacement", excitation="force",
                                     dof=0).rms

    def trapezoid(points=200_001):
        f = np.linspace(2.0, 80.0, points)
        H = s.frf(2 * np.pi * f, dofs=[0], inputs=[0])[:, 0, 0]
        return float(np.sqrt(np.trapezoid(np.abs(H) ** 2 * spec(f), f)))

    tm = interleaved({"mechlti": ours, "trapezoid": trapezoid}, _rounds(mode, 5, 3))
    exact = ours()
    fine = trapezoid(2_000_001) if mode != "smoke" else trapezoid()
    rel = abs(trapezoid() - exact) / exact
    return [Comparison("random_rms_trapezoid", tm["mechlti"], tm["trapezoid"],
                       "numpy.trapezoid of |H|² S on 200,001 points", rel, None,
                       [f"{n}-dof chain, force at the tip, tip displacement; the trapezoid "
                        f"errs by {rel:.1e} (relative) on 200,001 points and by "
                        f"{abs(fine - exact) / exact:.1e} on 2,000,001; the quadrature's own "
                        "estimate is below 1e-12"])]


# ---------------------------------------------------------------------------------------
# identification
# ---------------------------------------------------------------------------------------


@case
def case_identify_fits(mode: str) -> list[Comparison]:
    """fit_free_decay and fit_frf against scipy.optimize.curve_fit of the same models from
    the same starts."""
    from scipy import optimize

    from mechlti import identify, sdof

    N = {"full": 100_000, "quick": 100_000, "smoke": 2_000}[mode]
    rng = np.random.default_rng(3)
    wn, zeta = 2 * np.pi * 2.0, 0.02
    t = np.linspace(0.0, 30.0, N)  # 2,500 samples per period at full size
    x = 0.1 + sdof.free_response(wn, zeta, t, 1.0, 0.0)
    x = x + 0.01 * rng.standard_normal(N)
    start = identify._prony(t, x)[0]
    w0 = float(np.sqrt(abs(start[0] * start[1])))
    z0 = float(-np.real(start[0] + start[1]) / (2 * w0))

    def decay_model(tt, w, z, a, b, c):
        wd = w * np.sqrt(1 - z * z)
        return c + np.exp(-z * w * tt) * (a * np.cos(wd * tt) + b * np.sin(wd * tt))

    def decay_curve_fit():
        return optimize.curve_fit(decay_model, t, x, p0=[w0, z0, 1.0, 0.0, 0.0])[0]

    w = np.linspace(0.5 * wn, 1.5 * wn, N)
    H = 3.0 / (wn**2 - w**2 + 2j * zeta * wn * w)
    H = H * (1 + 0.01 * rng.standard_normal(N))
    hp = identify.half_power(w, H)

    def frf_model(ww, wr, z, ar, ai):
        h = (ar + 1j * ai) / (wr**2 - ww**2 + 2j * z * wr * ww)
        return np.concatenate([h.real, h.imag])

    def frf_curve_fit():
        return optimize.curve_fit(frf_model, w, np.concatenate([H.real, H.imag]),
                                  p0=[hp.natural_frequency, hp.damping_ratio, 1.0, 0.0])[0]

    tm = interleaved({"decay": lambda: identify.fit_free_decay(t, x),
                      "decay_curve_fit": decay_curve_fit,
                      "frf": lambda: identify.fit_frf(w, H),
                      "frf_curve_fit": frf_curve_fit}, _rounds(mode, 5, 3))
    ours_d = identify.fit_free_decay(t, x)
    cf_d = decay_curve_fit()
    ours_f = identify.fit_frf(w, H)
    cf_f = frf_curve_fit()
    dd = max(abs(ours_d.natural_frequency - cf_d[0]) / cf_d[0],
             abs(ours_d.damping_ratio - cf_d[1]) / cf_d[1])
    df = max(abs(ours_f.natural_frequency - cf_f[0]) / cf_f[0],
             abs(ours_f.damping_ratio - cf_f[1]) / cf_f[1])
    return [
        Comparison("identify_fits_decay_curve_fit", tm["decay"], tm["decay_curve_fit"],
                   "scipy.optimize.curve_fit of the underdamped decay from the Prony start",
                   dd, None, [f"{N:,}-sample decay, 1 % noise; max|diff| the relative "
                              "difference of wn and zeta between the two optima",
                              "curve_fit is handed the Prony start (computed outside its "
                              "timing) and the regime; fit_free_decay finds its start itself "
                              "and fits any regime"]),
        Comparison("identify_fits_frf_curve_fit", tm["frf"], tm["frf_curve_fit"],
                   "scipy.optimize.curve_fit of the single-mode receptance from the "
                   "half-power start", df, None,
                   [f"{N:,}-point FRF, 1 % multiplicative noise; curve_fit is handed the "
                    "half-power start, fit_frf finds it itself"]),
    ]


# ---------------------------------------------------------------------------------------
# modeling
# ---------------------------------------------------------------------------------------


def pendulum_chain(n: int):
    """Energies of an n-link planar pendulum with torsional springs and dampers at the joints."""
    import sympy as sp
    from sympy.physics.mechanics import dynamicsymbols

    t = dynamicsymbols._t
    q = dynamicsymbols(f"q1:{n + 1}")
    m, ell, g, k, c = sp.symbols("m l g k c", positive=True)
    x = y = T = V = 0
    for i in range(n):
        x, y = x + ell * sp.sin(q[i]), y - ell * sp.cos(q[i])
        T += m / 2 * (sp.diff(x, t) ** 2 + sp.diff(y, t) ** 2)
        V += m * g * y
    rel = [q[0]] + [q[i] - q[i - 1] for i in range(1, n)]
    V += sum(k / 2 * r**2 for r in rel)
    D = sum(c / 2 * sp.diff(r, t) ** 2 for r in rel)
    par = {m: 1.0, ell: 0.5, g: 9.81, k: 3.0, c: 0.2}
    return q, T, V, D, par, (k, c)


def _hessian_route(n):
    """The ten-line sympy route: plain symbols, numbers first, Hessians of T, V and D."""
    import sympy as sp
    from sympy.physics.mechanics import dynamicsymbols

    t = dynamicsymbols._t
    q, T, V, D, par, _ = pendulum_chain(n)
    s = sp.symbols(f"s1:{n + 1}")
    v = sp.symbols(f"v1:{n + 1}")
    sub = {**{qi.diff(t): vi for qi, vi in zip(q, v, strict=True)},
           **dict(zip(q, s, strict=True))}
    T_, V_, D_ = (e.xreplace(sub).xreplace(par) for e in (T, V, D))
    at = {**{si: 0 for si in s}, **{vi: 0 for vi in v}}
    M = np.array(sp.hessian(T_, v).xreplace(at), dtype=float)
    C = np.array(sp.hessian(D_, v).xreplace(at), dtype=float)
    K = np.array(sp.hessian(V_, s).xreplace(at), dtype=float)
    return M, C, K


def _lagranges_method(n):
    """sympy.physics.mechanics: LagrangesMethod, then its linearize."""
    from sympy.physics.mechanics import LagrangesMethod, ReferenceFrame, dynamicsymbols

    t = dynamicsymbols._t
    q, T, V, D, par, (k, c) = pendulum_chain(n)
    qd = [qi.diff(t) for qi in q]
    N = ReferenceFrame("N")
    frames = [N.orientnew(f"A{i}", "Axis", [q[i], N.z]) for i in range(n)]
    rel = [qd[0]] + [qd[i] - qd[i - 1] for i in range(1, n)]
    forces = []
    for i in range(n):  # joint dampers as equal and opposite torques
        forces.append((frames[i], -c * rel[i] * N.z))
        if i > 0:
            forces.append((frames[i - 1], c * rel[i] * N.z))
    lm = LagrangesMethod(T - V, q, forcelist=forces, frame=N)
    lm.form_lagranges_equations()
    op = {**{qi: 0 for qi in q}, **{d: 0 for d in qd}}
    A, _, _ = lm.linearize(q_ind=q, qd_ind=qd, A_and_B=True, op_point=op)
    return np.array(A.subs(par), dtype=float)


@case
def case_lagrange_chain(mode: str) -> list[Comparison]:
    """Energies to numeric M, C, K of an n-link pendulum chain."""
    from mechlti.lagrange import LagrangeModel

    sizes = {"full": (6, 10), "quick": (6, 10), "smoke": (2,)}[mode]
    out = []
    from sympy.core.cache import clear_cache

    for n in sizes:
        def ours(n=n):
            clear_cache()
            q, T, V, D, par, _ = pendulum_chain(n)
            return LagrangeModel(q, T, V, D).linearize({qi: 0.0 for qi in q}, par)

        def hessian(n=n):
            clear_cache()
            return _hessian_route(n)

        def lagranges_method(n=n):
            clear_cache()
            return _lagranges_method(n)

        funcs = {"mechlti": ours, "hessian": hessian}
        if n <= 6:  # LagrangesMethod + linearize takes minutes per call at n = 10
            funcs["lagranges_method"] = lagranges_method
        tm = interleaved(funcs, _rounds(mode, 5, 3))
        lin = ours()
        M, C, K = _hessian_route(n)
        diff = max(float(np.max(np.abs(a - b))) for a, b in
                   ((lin.mass, M), (lin.damping, C), (lin.stiffness, K)))
        out.append(Comparison(f"lagrange_chain_{n}_hessian", tm["mechlti"], tm["hessian"],
                              "plain-symbol Hessians of T, V and D (numbers first)", diff, 1.5,
                              [f"n = {n} links; both sides build the energies from scratch "
                               "with sympy's cache cleared (as in a fresh script); max|diff| "
                               "over M, C and K"]))
        if "lagranges_method" in funcs:
            Mi = np.linalg.inv(lin.mass)
            A_ours = np.block([[np.zeros((n, n)), np.eye(n)],
                               [-Mi @ lin.stiffness, -Mi @ lin.damping]])
            d2 = float(np.max(np.abs(A_ours - _lagranges_method(n))))
            out.append(Comparison(f"lagrange_chain_{n}_lagranges_method", tm["mechlti"],
                                  tm["lagranges_method"], "sympy LagrangesMethod + linearize",
                                  d2, 10.0, [f"n = {n} links; max|diff| of the state matrix A"]))
    return out


def _crane_lambdify_sweep():
    """The crane's linear models over cart accelerations by LagrangesMethod + lambdify."""
    import sympy as sp
    from sympy.physics.mechanics import LagrangesMethod, ReferenceFrame, dynamicsymbols

    from mechlti import models

    crane = models.overhead_crane()
    th = crane.q[0]
    u = crane.inputs[0]
    t = dynamicsymbols._t
    c = next(p for p in crane.parameters if str(p) == "c")
    g = next(p for p in crane.parameters if str(p) == "g")
    N = ReferenceFrame("N")
    rod = N.orientnew("R", "Axis", [th, N.z])
    lm = LagrangesMethod(crane.T - crane.V, [th], forcelist=[(rod, -c * th.diff(t) * N.z)],
                         frame=N)
    eom = lm.form_lagranges_equations()[0]
    a = sp.Symbol("a")
    s, v, acc = sp.symbols("s v acc")
    e = eom.subs({th.diff(t, 2): acc, th.diff(t): v, u.diff(t, 2): a, u.diff(t): 0}).subs(th, s)
    M_E, C_E, K_E = (sp.diff(e, x) for x in (acc, v, s))
    at = {s: sp.atan(a / g), v: 0, acc: 0}
    args = sorted((p for p in crane.parameters if str(p) != "M"), key=str) + [a]
    funs = sp.lambdify(args, [M_E.subs(at), C_E.subs(at), K_E.subs(at)], "numpy")
    return args, funs


@case
def case_lagrange_sweep(mode: str) -> list[Comparison]:
    """Overhead crane over cart accelerations: LagrangeModel.linearizer against a loop of
    linearize and against LagrangesMethod + lambdify."""
    import sympy as sp

    from mechlti import models

    n = {"full": 10_000, "quick": 10_000, "smoke": 50}[mode]
    a_sym, g_sym = sp.symbols("a g", positive=True)
    acc = np.linspace(0.0, 20.0, n)
    par = {"M": 500.0, "m": 50.0, "l": 1.0, "c": 5.0, "g": 9.81}

    from sympy.core.cache import clear_cache

    def ours():  # from a fresh model: equations, symbolic work and lambdify timed too
        clear_cache()
        crane = models.overhead_crane()
        sweep = crane.linearizer({"theta": sp.atan(a_sym / g_sym)}, inputs={"u_ddot": a_sym})
        return sweep(a=acc, g=9.81, l=1.0, m=50.0, c=5.0)

    loop_n = n // 10  # 10 % of the points: the loop costs about 0.3 ms a point

    def loop():
        clear_cache()
        crane = models.overhead_crane()
        return [crane.linearize({"theta": np.arctan(x / 9.81)}, par, inputs={"u_ddot": x})
                for x in acc[:loop_n]]

    def lambdified():
        clear_cache()
        args, funs = _crane_lambdify_sweep()
        vals = {"c": 5.0, "g": 9.81, "l": 1.0, "m": 50.0, "a": acc}
        M, C, K = (np.broadcast_to(np.asarray(x, float), acc.shape)
                   for x in funs(*[vals[str(p)] for p in args]))
        return np.sqrt(K / M), C / (2 * np.sqrt(K * M))

    tm = interleaved({"mechlti": ours, "loop": loop, "lambdify": lambdified},
                     _rounds(mode, 5, 3))
    res = ours()
    theirs = loop()
    rel_loop = max(
        float(np.max(np.abs(res.natural_frequency[:loop_n] - [x.natural_frequency
                                                              for x in theirs])
                     / res.natural_frequency[:loop_n])),
        float(np.max(np.abs(res.damping_ratio[:loop_n] - [x.damping_ratio for x in theirs])
                     / res.damping_ratio[:loop_n])))
    wn, zeta = lambdified()
    rel_l = max(float(np.max(np.abs(res.natural_frequency - wn) / wn)),
                float(np.max(np.abs(res.damping_ratio - zeta) / zeta)))
    lp = tm["loop"]
    f = n / loop_n
    return [
        Comparison("lagrange_sweep_lambdify", tm["mechlti"], tm["lambdify"],
                   "sympy LagrangesMethod + lambdify, by hand", rel_l, 2.0,
                   [f"{n:,} cart accelerations; both sides start from the model's energies, "
                    "with sympy's cache cleared"]),
        Comparison("lagrange_sweep_loop", tm["mechlti"],
                   Timing(lp.median * f, lp.q1 * f, lp.q3 * f, lp.rounds),
                   "LagrangeModel.linearize loop", rel_loop, None,
                   [f"the loop ran on {loop_n:,} points (10 %) and its time was scaled by "
                    f"{f:g}"]),
    ]


# ---------------------------------------------------------------------------------------


def main(argv=None) -> int:
    from threadpoolctl import threadpool_limits

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller problems, fewer rounds")
    parser.add_argument("--json", metavar="PATH", help="also write the results as JSON")
    parser.add_argument("--case", action="append", choices=sorted(CASES), help="run only these")
    parser.add_argument("--mode", choices=["full", "quick", "smoke"], help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    mode = args.mode or ("quick" if args.quick else "full")
    env = environment()
    print(f"mechlti benchmarks, {mode} mode; BLAS pinned to {THREADS} thread(s) on both sides; "
          f"{env['cpu']}, {env['cores']} cores; numpy {env['numpy']}, scipy {env['scipy']}, "
          f"control {env['control']}, sympy {env['sympy']}; {', '.join(env['blas'])}")
    results = []
    with threadpool_limits(THREADS):
        for name in args.case or list(CASES):
            for result in CASES[name](mode):
                results.append(result)
                print(result.line())
                for note in result.notes:
                    print(f"    {note}")
                sys.stdout.flush()
    if args.json:
        import tempfile

        folder = os.path.dirname(os.path.abspath(args.json))
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".json")
        with os.fdopen(fd, "w") as fh:
            json.dump({"mode": mode, "environment": env,
                       "cases": [r.to_dict() for r in results]}, fh, indent=2)
        os.replace(tmp, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
