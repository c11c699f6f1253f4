"""50-digit reference values by mpmath, sharing no code with mechlti.

The second-order responses are evaluated from the eigenvalues
lambda_{1,2} = wn (-zeta +- sqrt(zeta^2 - 1)) (complex when underdamped) by Sylvester's
formula and divided differences, in 50-digit arithmetic; the confluent case zeta = 1 uses
the derivative. This is a different route from mechlti.sdof's (trigonometric and modal
forms, Taylor series), and 50 digits leave ample margin for the cancellations of the
divided differences near zeta = 1.
"""

import mpmath as mp

DPS = 50


def _lams(wn, zeta):
    wn, zeta = mp.mpf(wn), mp.mpf(zeta)
    d = mp.sqrt(mp.mpc(zeta * zeta - 1))
    return wn * (-zeta + d), wn * (-zeta - d)


def _dd(g, gp, wn, zeta):
    """Divided difference g[l1, l2] (g'(l) when l1 == l2), real part."""
    l1, l2 = _lams(wn, zeta)
    if l1 == l2:
        return mp.re(gp(l1))
    return mp.re((g(l1) - g(l2)) / (l1 - l2))


def expm(wn, zeta, t):
    """e^{At} as a 2x2 list of mpf."""
    with mp.workdps(DPS):
        wn, zeta, t = mp.mpf(wn), mp.mpf(zeta), mp.mpf(t)
        a11, a12, a21, a22 = 0, 1, -wn * wn, -2 * zeta * wn
        l1, l2 = _lams(wn, zeta)
        if l1 == l2:
            e = mp.exp(l1 * t)
            # e^{At} = e^{lt} (I + t (A - l I))
            return [[mp.re(e * (1 + t * (a11 - l1))), mp.re(e * t * a12)],
                    [mp.re(e * t * a21), mp.re(e * (1 + t * (a22 - l1)))]]
        e1, e2 = mp.exp(l1 * t), mp.exp(l2 * t)
        # e^{At} = [e1 (A - l2 I) - e2 (A - l1 I)] / (l1 - l2)
        def entry(aij, diag):
            return mp.re((e1 * (aij - l2 * diag) - e2 * (aij - l1 * diag)) / (l1 - l2))
        return [[entry(a11, 1), entry(a12, 0)], [entry(a21, 0), entry(a22, 1)]]


def unit_response(kind, wn, zeta, t):
    """Response of 1/((s - l1)(s - l2)) to an impulse, step, ramp or doublet."""
    with mp.workdps(DPS):
        t = mp.mpf(t)
        if t < 0:
            return mp.mpf(0)
        if kind == "impulse":
            g = lambda lam: mp.exp(lam * t)  # noqa: E731
            gp = lambda lam: t * mp.exp(lam * t)  # noqa: E731
        elif kind == "doublet":
            g = lambda lam: lam * mp.exp(lam * t)  # noqa: E731
            gp = lambda lam: (1 + lam * t) * mp.exp(lam * t)  # noqa: E731
        elif kind == "step":  # L^-1 1/(s (s - l)) = (e^{lt} - 1)/l
            g = lambda lam: mp.expm1(lam * t) / lam  # noqa: E731
            gp = lambda lam: (t * mp.exp(lam * t) * lam - mp.expm1(lam * t)) / (lam * lam)  # noqa: E731
        elif kind == "ramp":  # L^-1 1/(s^2 (s - l)) = (e^{lt} - 1 - lt)/l^2
            g = lambda lam: (mp.expm1(lam * t) - lam * t) / (lam * lam)  # noqa: E731
            gp = lambda lam: mp.diff(g, lam)  # noqa: E731
        else:
            raise ValueError(kind)
        return _dd(g, gp, wn, zeta)
