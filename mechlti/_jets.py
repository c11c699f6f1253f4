"""Second-order forward differentiation of sympy expressions at a numeric point.

A :class:`Jet` carries a value, its gradient and its Hessian with respect to k variables;
arithmetic and the elementary functions propagate all three by the chain rule, so one
walk over an expression tree gives the exact (to rounding) first and second derivatives
at the point. :mod:`mechlti.lagrange` linearizes energies this way: sympy's symbolic
second derivatives of an n-link chain's energies, each then evaluated at the point, cost
O(n²) differentiations of large trees; the walk costs one pass with k x k arithmetic per
node.

Alternative considered: lambdify the expressions and evaluate them on jets — why not:
generating and compiling the code costs more than the walk it would replace.
"""

from __future__ import annotations

import math

import numpy as np

__all__: list[str] = []  # private module


class Unsupported(Exception):
    """An expression node the walk does not know (the caller falls back to sympy)."""


class Jet:
    """Value, gradient (k,) and Hessian (k, k) of a function at a point."""

    __slots__ = ("v", "g", "h")

    def __init__(self, v: float, g: np.ndarray, h: np.ndarray):
        self.v, self.g, self.h = v, g, h

    @staticmethod
    def constant(v: float, k: int) -> Jet:
        return Jet(float(v), np.zeros(k), np.zeros((k, k)))

    @staticmethod
    def variable(v: float, i: int, k: int) -> Jet:
        g = np.zeros(k)
        g[i] = 1.0
        return Jet(float(v), g, np.zeros((k, k)))

    def __add__(self, other: Jet) -> Jet:
        return Jet(self.v + other.v, self.g + other.g, self.h + other.h)

    def __mul__(self, other: Jet) -> Jet:
        og = np.outer(self.g, other.g)
        return Jet(self.v * other.v, self.v * other.g + other.v * self.g,
                   self.v * other.h + other.v * self.h + og + og.T)

    def scale(self, c: float) -> Jet:
        return Jet(c * self.v, c * self.g, c * self.h)

    def apply(self, f0: float, f1: float, f2: float) -> Jet:
        """phi(self) for phi with phi = f0, phi' = f1, phi'' = f2 at self.v."""
        return Jet(f0, f1 * self.g, f1 * self.h + f2 * np.outer(self.g, self.g))


def _power(base: Jet, p: float) -> Jet:
    x = base.v
    if p == 2.0:
        return base.apply(x * x, 2.0 * x, 2.0)
    if x == 0.0 and p < 2.0:
        raise Unsupported("a fractional or negative power at zero")
    return base.apply(x**p, p * x ** (p - 1.0), p * (p - 1.0) * x ** (p - 2.0))


def _function(name: str, a: Jet) -> Jet:
    x = a.v
    if name == "sin":
        s, c = math.sin(x), math.cos(x)
        return a.apply(s, c, -s)
    if name == "cos":
        s, c = math.sin(x), math.cos(x)
        return a.apply(c, -s, -c)
    if name == "tan":
        t = math.tan(x)
        d = 1.0 + t * t
        return a.apply(t, d, 2.0 * t * d)
    if name == "exp":
        e = math.exp(x)
        return a.apply(e, e, e)
    if name == "log":
        return a.apply(math.log(x), 1.0 / x, -1.0 / (x * x))
    if name == "atan":
        d = 1.0 / (1.0 + x * x)
        return a.apply(math.atan(x), d, -2.0 * x * d * d)
    if name == "asin":
        r = 1.0 / math.sqrt(1.0 - x * x)
        return a.apply(math.asin(x), r, x * r**3)
    if name == "acos":
        r = 1.0 / math.sqrt(1.0 - x * x)
        return a.apply(math.acos(x), -r, -x * r**3)
    if name == "sinh":
        s, c = math.sinh(x), math.cosh(x)
        return a.apply(s, c, s)
    if name == "cosh":
        s, c = math.sinh(x), math.cosh(x)
        return a.apply(c, s, c)
    if name == "tanh":
        t = math.tanh(x)
        d = 1.0 - t * t
        return a.apply(t, d, -2.0 * t * d)
    raise Unsupported(name)


def evaluate(expr, variables: dict, k: int, cache: dict | None = None) -> Jet:
    """The jet of a sympy expression: ``variables`` maps each symbol to (index, value);
    every other symbol must have been replaced by a number."""
    import sympy as sp

    memo = {} if cache is None else cache

    def walk(e) -> Jet:
        hit = memo.get(e)
        if hit is not None:
            return hit
        if e.is_Number:
            out = Jet.constant(float(e), k)
        elif e.is_Symbol:
            if e not in variables:
                raise Unsupported(f"the symbol {e} has no value")
            i, v = variables[e]
            out = Jet.variable(v, i, k)
        elif e.is_Add:
            args = [walk(a) for a in e.args]
            out = args[0]
            for a in args[1:]:
                out = out + a
        elif e.is_Mul:
            coeff, rest = e.as_coeff_mul()
            parts = [walk(a) for a in rest]
            out = parts[0]
            for p in parts[1:]:
                out = out * p
            if coeff != 1:
                out = out.scale(float(coeff))
        elif e.is_Pow:
            base, p = e.args
            if not p.is_Number:
                raise Unsupported("a power with a symbolic exponent")
            out = _power(walk(base), float(p))
        elif isinstance(e, sp.Function) and len(e.args) == 1:
            out = _function(type(e).__name__, walk(e.args[0]))
        elif e in (sp.pi, sp.E):
            out = Jet.constant(float(e), k)
        else:
            raise Unsupported(type(e).__name__)
        memo[e] = out
        return out

    return walk(expr)
