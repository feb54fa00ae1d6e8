"""The continuum theory (SPEC section 5; the paper's Eqs. (8)-(15)) as numpy arrays, in the library's units:
lengths in chi = Theta1^(-1/2)/2 (a), times in t* = a/nu, velocities in u0 = Theta1^(-1/2) (u0/chi = 2/t*).
The same C functions as ``colony theory`` and every comparison colony draws (sim/theory.c)."""
from collections import namedtuple

import numpy as np

from . import _colony

Front = namedtuple("Front", "t R R_a speed chi")
Front.__doc__ = "t (t*), R (chi), R_a = R chi (a), speed = dR/dt / u0 = I1(R)/I0(R), chi (a)"
Channel = namedtuple("Channel", "t L L_a chi")
Channel.__doc__ = "t (t*), L (chi), L_a = L chi (a), chi (a)"


def chi(theta1):
    """The growth layer's thickness Theta1^(-1/2)/2, in a."""
    if not np.all(np.asarray(theta1) > 0):
        raise ValueError(f"theta1 = {theta1}: expected > 0")
    return 0.5 / np.sqrt(theta1)


def _times(t_end, n, t):
    if (t_end is None) == (t is None):
        raise ValueError("give t_end (with n) or the times t, one of the two")
    if t is not None:
        return np.asarray(t, dtype=float)
    if not (float(t_end) >= 0 and int(n) >= 1):
        raise ValueError(f"t_end = {t_end}, n = {n}: expected t_end >= 0 and n >= 1")
    return np.linspace(0.0, float(t_end), int(n))


def front(theta1, R0, t_end=None, n=201, t=None):
    """The free colony's front, Eq. (10): dR/dt = u0 I1(R/chi)/I0(R/chi), from R0 (chi) at t = 0, at n times
    from 0 to t_end (t*) or at the increasing times t; GSL's rk8pd to a relative 1e-12."""
    c = chi(theta1)
    tt = _times(t_end, n, t)
    R = _colony.front(float(R0), tt)
    return Front(tt, R, R * c, _colony.front_speed(R), c)


def channel(theta1, L0, t_end=None, n=201, t=None, beta=None, Lambda=None):
    """The channel's front, Eq. (11): L = chi asinh(exp(u0 t/chi) sinh(L0/chi)); with beta and Lambda, pushing
    a passive slab of viscosity ratio beta and thickness Lambda chi (Supplement S4)."""
    c = chi(theta1)
    tt = _times(t_end, n, t)
    if (beta is None) != (Lambda is None):
        raise ValueError("beta and Lambda go together (a passive slab)")
    L = _colony.channel(float(L0), tt) if beta is None else _colony.channel(float(L0), tt, float(beta), float(Lambda))
    return Channel(tt, L, L * c, c)


def profile(r, R, channel=False):
    """Pressure p/p_c and velocity u/u0 at positions r (chi) of a colony of size R (chi): 1 - I0(r)/I0(R) and
    I1(r)/I0(R) (free), 1 - cosh(y)/cosh(L) and sinh(y)/cosh(L) (channel)."""
    return _colony.profile(np.atleast_1d(np.asarray(r, dtype=float)), float(R), bool(channel))
