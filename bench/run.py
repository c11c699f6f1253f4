"""mechlti benchmarks: each case against its baseline, in the same run.

    python bench/run.py [--quick] [--json out.json] [--case NAME ...]

Each case prints one line: the mechlti time and the baseline time (medians of several
repeats), their ratio (baseline / mechlti: > 1 means mechlti is faster) and the largest
difference between the two results. The machine is shared and noisy: read the ratios,
not the absolute times. ``--quick`` keeps the whole run under a minute.

Add a case by writing a function ``case_<name>(mode)`` decorated with ``@case`` that
returns a :class:`Result`; ``mode`` is "full", "quick" or "smoke" (the test suite's
tiny run, which checks that the case still works).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import asdict, dataclass, field

import numpy as np

CASES = {}


@dataclass
class Result:
    name: str
    mechlti_seconds: float
    baseline_seconds: float
    baseline: str
    max_difference: float
    target_ratio: float
    notes: list[str] = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    @property
    def ratio(self) -> float:
        return self.baseline_seconds / self.mechlti_seconds

    @property
    def meets_target(self) -> bool:
        return self.ratio >= self.target_ratio

    def line(self) -> str:
        flag = "ok" if self.meets_target else "BELOW TARGET"
        return (f"{self.name:<28} mechlti {self.mechlti_seconds:10.4g} s   baseline "
                f"{self.baseline_seconds:10.4g} s   ratio {self.ratio:9.1f}x "
                f"(target {self.target_ratio:g}x, {flag})   max|diff| {self.max_difference:.2e}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ratio"] = self.ratio
        d["meets_target"] = self.meets_target
        return d


def case(func):
    CASES[func.__name__.removeprefix("case_")] = func
    return func


def median_time(func, repeats: int) -> float:
    """Median wall time of ``repeats`` calls (after one warm-up call)."""
    func()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


# ---------------------------------------------------------------------------------------


@case
def case_transition_matrix(mode: str) -> Result:
    """sdof.transition_matrix on 10^6 times against a loop of scipy.linalg.expm."""
    import mpmath as mp
    from scipy import linalg

    from mechlti import sdof

    wn, zeta = 10.0, 0.1
    n = {"full": 10**6, "quick": 10**6, "smoke": 10**4}[mode]
    n_loop = {"full": 10**5, "quick": 10**4, "smoke": 200}[mode]
    repeats = {"full": 7, "quick": 3, "smoke": 1}[mode]
    t = np.linspace(0.0, 20.0, n)  # omega_n t up to 200
    A = np.array([[0.0, 1.0], [-(wn**2), -2 * zeta * wn]])

    mech = median_time(lambda: sdof.transition_matrix(wn, zeta, t), repeats)
    sub = t[:: n // n_loop][:n_loop]

    def loop():
        return np.array([linalg.expm(A * tk) for tk in sub])

    base = median_time(loop, max(1, repeats // 2)) * (n / sub.size)
    ours_sub = sdof.transition_matrix(wn, zeta, sub)
    theirs = loop()
    diff = float(np.max(np.abs(ours_sub - theirs)))

    # accuracy of both against 50-digit mpmath on a subsample
    check = sub[:: max(1, sub.size // 100)]
    err_ours, err_expm = 0.0, 0.0
    with mp.workdps(50):
        Am = mp.matrix(A.tolist())
        for tk in check:
            ref = np.array(mp.expm(Am * mp.mpf(tk)).tolist(), dtype=float)
            scale = np.exp(-zeta * wn * tk) * np.array([[1, 1 / wn], [wn, 1]])
            err_ours = max(err_ours, float(np.max(np.abs(
                sdof.transition_matrix(wn, zeta, tk) - ref) / scale)))
            err_expm = max(err_expm, float(np.max(np.abs(linalg.expm(A * tk) - ref) / scale)))
    notes = [f"{n:,} time points; the expm loop ran on {sub.size:,} of them and its time was "
             f"scaled by {n / sub.size:g}",
             f"error against 50-digit mpmath on {check.size} times, on the decay envelope: "
             f"closed form {err_ours:.1e}, expm {err_expm:.1e} "
             f"({'closed form more accurate' if err_ours <= err_expm else 'EXPM MORE ACCURATE'})"]
    return Result("transition_matrix", mech, base, "scipy.linalg.expm loop", diff, 50.0,
                  notes, {"error_closed_form": err_ours, "error_expm": err_expm,
                          "n": n, "n_baseline": int(sub.size)})


@case
def case_magnification_sweep(mode: str) -> Result:
    """harmonic.magnification_factor on 1,000 zeta x 10,000 r against control.frequency_response."""
    import control as ct

    from mechlti import harmonic

    nz, nr = {"full": (1000, 10000), "quick": (1000, 10000), "smoke": (20, 500)}[mode]
    n_loop = {"full": 1000, "quick": 200, "smoke": 20}[mode]
    repeats = {"full": 7, "quick": 5, "smoke": 1}[mode]
    zetas = np.linspace(0.001, 2.0, nz)
    r = np.logspace(-2, 2, nr)
    mech = median_time(lambda: harmonic.magnification_factor(r[np.newaxis, :],
                                                             zetas[:, np.newaxis]), repeats)
    sub = zetas[:: nz // n_loop][:n_loop]

    def loop():
        # omega_n = 1, so the frequency ratio is the frequency
        return np.array([np.abs(ct.frequency_response(ct.tf([1.0], [1.0, 2.0 * z, 1.0]),
                                                      r).complex) for z in sub])

    base = median_time(loop, max(1, repeats // 2)) * (nz / sub.size)
    ours = harmonic.magnification_factor(r[np.newaxis, :], sub[:, np.newaxis])
    rel = float(np.max(np.abs(ours - loop()) / np.abs(ours)))
    notes = [f"{nz:,} damping ratios x {nr:,} frequency ratios; the control loop ran on "
             f"{sub.size} damping ratios and its time was scaled by {nz / sub.size:g}",
             f"largest relative difference {rel:.1e}"]
    return Result("magnification_sweep", mech, base, "control.frequency_response loop", rel,
                  200.0, notes, {"n_zeta": nz, "n_ratio": nr, "n_baseline": int(sub.size)})


def spring_chain(n: int, stiffness=1.0e4, damping=2.0, mass=1.0):
    """n equal masses in a line, springs and dashpots between them and to ground at one end;
    a force on the last mass."""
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
    E = np.zeros((n, 1))
    E[-1, 0] = 1.0
    return MultiDofSystem(mass * np.eye(n), C, K, E)


@case
def case_simulate_chain(mode: str) -> Result:
    """discrete.simulate of a 50-dof chain, 100,000 ZOH steps, against control.forced_response."""
    import control as ct

    from mechlti import discrete

    n, N = {"full": (50, 100_000), "quick": (50, 100_000), "smoke": (10, 2_000)}[mode]
    repeats = {"full": 15, "quick": 9, "smoke": 1}[mode]
    T = 1e-3
    chain = spring_chain(n)
    sys = chain.ss("displacement", dofs=[0, n - 1], name="chain")  # both ends
    rng = np.random.default_rng(0)
    u = np.repeat(rng.standard_normal(-(-N // 100)), 100)[:N]  # piecewise constant
    t = np.arange(N) * T
    mech = median_time(lambda: discrete.simulate(sys, T, u), repeats)
    ours = discrete.simulate(sys, T, u).outputs
    dsys = discrete.zoh_ss(sys, T)  # the same ZOH model, simulated by python-control
    base = median_time(lambda: ct.forced_response(dsys, t, U=u), max(1, repeats // 3))
    theirs = ct.forced_response(dsys, t, U=u).outputs

    phi, gamma = discrete.zoh(sys, T)
    C = np.asarray(sys.C)

    def dense():
        x = np.empty((2 * n, N))
        x[:, 0] = 0.0
        f = gamma[:, :1] * u[np.newaxis, :]
        for k in range(N - 1):
            x[:, k + 1] = phi @ x[:, k] + f[:, k]
        return C @ x

    dense_time = median_time(dense, max(1, repeats // 3))
    ref = dense()
    scale = float(np.max(np.abs(ref)))
    rel_dense = float(np.max(np.abs(ours - ref))) / scale
    rel_control = float(np.max(np.abs(ours - theirs))) / scale
    notes = [f"{n} dof ({2 * n} states), {N:,} steps, T = {T:g} s, outputs: both end "
             f"displacements; baseline control.forced_response on the ZOH model",
             f"largest difference relative to the peak output: dense NumPy recursion "
             f"{rel_dense:.1e}, control.forced_response {rel_control:.1e}",
             f"dense NumPy recursion took {dense_time:.4g} s: mechlti is "
             f"{dense_time / mech:.1f}x faster than it"]
    return Result("simulate_chain", mech, base, "control.forced_response", rel_dense, 20.0,
                  notes, {"relative_difference_dense": rel_dense,
                          "relative_difference_control": rel_control,
                          "dense_seconds": dense_time, "n_dof": n, "steps": N})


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


@case
def case_lagrange_chain(mode: str) -> Result:
    """Energies to numeric M, C, K of an n-link pendulum chain: mechlti vs LagrangesMethod."""
    from sympy.physics.mechanics import LagrangesMethod, ReferenceFrame, dynamicsymbols

    from mechlti.lagrange import LagrangeModel

    sizes = {"full": (2, 4, 6), "quick": (2, 4, 6), "smoke": (2,)}[mode]
    t = dynamicsymbols._t
    notes, extra, worst = [], {}, 0.0
    mech_total = base_total = 0.0
    for n in sizes:
        def ours(n=n):
            q, T, V, D, par, _ = pendulum_chain(n)
            return LagrangeModel(q, T, V, D).linearize({qi: 0.0 for qi in q}, par)

        def theirs(n=n):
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

        reps = 1 if mode != "full" or n == 6 else 3
        tm = median_time(ours, reps)
        tb = median_time(theirs, reps)
        lin = ours()
        Mi = np.linalg.inv(lin.mass)
        A_ours = np.block([[np.zeros((n, n)), np.eye(n)],
                           [-Mi @ lin.stiffness, -Mi @ lin.damping]])
        diff = float(np.max(np.abs(A_ours - theirs())))
        worst = max(worst, diff)
        notes.append(f"n = {n}: mechlti {tm:.3g} s, LagrangesMethod + linearize {tb:.3g} s, "
                     f"ratio {tb / tm:.1f}x, max |A - A_sympy| = {diff:.1e}")
        extra[f"ratio_n{n}"] = tb / tm
        mech_total, base_total = tm, tb  # the ratio reported is the largest chain's
    notes.append(f"the ratio above is for the largest chain, n = {sizes[-1]}; target >= 10x at "
                 "n = 6; both sides build the energies from scratch")
    return Result("lagrange_chain", mech_total, base_total, "sympy LagrangesMethod + linearize",
                  worst, 10.0, notes, extra)


# ---------------------------------------------------------------------------------------


@case
def case_lagrange_sweep(mode: str) -> Result:
    """Overhead crane over 10,000 cart accelerations: LagrangeModel.linearizer (lambdified)
    against a loop of LagrangeModel.linearize."""
    import sympy as sp

    from mechlti import models

    n = {"full": 10_000, "quick": 10_000, "smoke": 50}[mode]
    n_loop = {"full": 100, "quick": 40, "smoke": 5}[mode]
    repeats = {"full": 5, "quick": 3, "smoke": 1}[mode]
    a, g = sp.symbols("a g", positive=True)
    acc = np.linspace(0.0, 20.0, n)
    par = {"M": 500.0, "m": 50.0, "l": 1.0, "c": 5.0, "g": 9.81}

    def ours():  # from a fresh model: the equations, the symbolic work and lambdify timed too
        crane = models.overhead_crane()
        sweep = crane.linearizer({"theta": sp.atan(a / g)}, inputs={"u_ddot": a})
        return sweep(a=acc, g=9.81, l=1.0, m=50.0, c=5.0)

    sub = acc[:: n // n_loop][:n_loop]

    def loop():  # one fresh model, its equations reused by every linearize
        t0 = time.perf_counter()
        crane = models.overhead_crane()
        out = [crane.linearize({"theta": np.arctan(sub[0] / 9.81)}, par,
                               inputs={"u_ddot": sub[0]})]
        t1 = time.perf_counter()
        out += [crane.linearize({"theta": np.arctan(x / 9.81)}, par, inputs={"u_ddot": x})
                for x in sub[1:]]
        return t1 - t0, time.perf_counter() - t1, out

    mech = median_time(ours, repeats)
    runs = [loop() for _ in range(repeats)]
    first = float(np.median([r[0] for r in runs]))
    rest = float(np.median([r[1] for r in runs]))
    base = first + rest * (n - 1) / (sub.size - 1)  # the setup once, the points scaled
    res = ours()
    idx = np.searchsorted(acc, sub)
    theirs = runs[0][2]
    rel = max(float(np.max(np.abs(res.natural_frequency[idx] - [x.natural_frequency
                                                                for x in theirs])
                           / res.natural_frequency[idx])),
              float(np.max(np.abs(res.damping_ratio[idx] - [x.damping_ratio for x in theirs])
                           / res.damping_ratio[idx])))
    notes = [f"{n:,} cart accelerations; the linearize loop ran on {sub.size} of them and its "
             f"time (after the first point, which holds the model's setup) was scaled to {n:,}; both "
             "sides start from a fresh model",
             f"largest relative difference of wn and zeta {rel:.1e}; target set by the project (the "
             "baseline loop itself reuses compiled Jacobians)"]
    return Result("lagrange_sweep", mech, base, "LagrangeModel.linearize loop", rel, 20.0,
                  notes, {"n": n, "n_baseline": int(sub.size)})


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a run of under a minute")
    parser.add_argument("--json", metavar="PATH", help="also write the results as JSON")
    parser.add_argument("--case", action="append", choices=sorted(CASES), help="run only these")
    args = parser.parse_args(argv)
    mode = "quick" if args.quick else "full"
    results = []
    for name in args.case or list(CASES):
        result = CASES[name](mode)
        results.append(result)
        print(result.line())
        for note in result.notes:
            print(f"    {note}")
        sys.stdout.flush()
    if args.json:
        import os
        import tempfile

        folder = os.path.dirname(os.path.abspath(args.json))
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".json")
        with os.fdopen(fd, "w") as fh:
            json.dump({"mode": mode, "cases": [r.to_dict() for r in results]}, fh, indent=2)
        os.replace(tmp, args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
