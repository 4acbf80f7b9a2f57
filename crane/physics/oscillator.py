"""The damped oscillator with polynomial forcing, in closed form, array-first.

One linear oscillator m ẍ + b ẋ + c x = a0 + a1 τ + a2 τ² serves the whole
workbook: the girder equation m1 q̈1 + b1 q̇1 + c1 q1 = F(t) of the paper's model
(eqs. 5 and 6 give F as a polynomial), the rope oscillator that the sweeps'
closed form splits off, free decays (eq. 4) and the girder on the ground at
lift-off. SI throughout; numpy in, numpy out.
"""
import numpy as np


class Oscillator:
    r"""m ẍ + b ẋ + c x = a0 + a1 τ + a2 τ², x(0) = x0, ẋ(0) = v0: the closed-form solution.

    Parameters
    ----------
    m : float or array_like
        Mass [kg] (> 0).
    b : float or array_like
        Viscous damping [N s/m] (>= 0); any damping ratio, under-, critically or over-damped.
    c : float or array_like
        Stiffness [N/m] (> 0).
    a0, a1, a2 : float or array_like
        Coefficients of the polynomial force [N, N/s, N/s^2].
    x0, v0 : float or array_like
        Displacement [m] and velocity [m/s] at τ = 0.

    All arguments broadcast to one shape and are flattened: one oscillator per
    element (the sweeps' scenarios); floats give one oscillator.

    Notes
    -----
    x = p(τ) + u(τ) with the quadratic particular solution p2 = a2/c,
    p1 = (a1 − 2 b p2)/c, p0 = (a0 − b p1 − 2 m p2)/c (substitute p into the
    equation and match powers of τ), and the free response about it

    .. math:: u = e^{-\sigma	au}[(C + \sigma S) u_0 + S \dot u_0], \quad
              \dot u = e^{-\sigma	au}[-\omega_0^2 S u_0 + (C - \sigma S)\dot u_0],

    σ = b/(2m), ω0² = c/m, ω_d² = ω0² − σ², C = cos ω_d τ, S = sin(ω_d τ)/ω_d
    (cosh and sinh when ω_d² < 0, C = 1 and S = τ at critical damping),
    u0 = x0 − p0, u̇0 = v0 − p1. The standard result for a linear oscillator
    (e.g. D. J. Inman, *Engineering Vibration*, Sec. 1.3 and 3.1); used for the
    girder equation of the paper's model (:mod:`crane.physics.decay`), the
    rope oscillator of the sweeps' closed form (:mod:`crane.numerics.sweeps`)
    and the girder on the ground at lift-off (:mod:`crane.physics.liftoff`).

    Examples
    --------
    >>> osc = Oscillator(1.0, 0.0, 4.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    >>> x, v, a = osc.state(np.array([1.0]))
    >>> round(float(x[0]), 6), round(float(np.cos(2.0)), 6)
    (-0.416147, -0.416147)
    """

    def __init__(self, m, b, c, a0, a1, a2, x0, v0):
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (m, b, c, a0, a1, a2, x0, v0)))
        m, b, c, a0, a1, a2, x0, v0 = (a.ravel() for a in arrays)
        self.m, self.b, self.c = m, b, c
        self.a0, self.a1, self.a2 = a0, a1, a2
        self.p2 = a2 / c
        self.p1 = (a1 - 2.0 * b * self.p2) / c
        self.p0 = (a0 - b * self.p1 - 2.0 * m * self.p2) / c
        self.u0, self.ud0 = x0 - self.p0, v0 - self.p1
        self.sigma = b / (2.0 * m)
        self.w0sq = c / m
        wd2 = self.w0sq - self.sigma**2
        self.under = wd2 > 0
        self.over = wd2 < 0
        self.all_under = bool(self.under.all())
        self.wd = np.sqrt(np.abs(wd2))
        wd = np.where(self.wd > 0, self.wd, 1.0)
        self.Bu = (self.sigma * self.u0 + self.ud0) / wd
        self.Bv = -(self.w0sq * self.u0 + self.sigma * self.ud0) / wd
        # underdamped: u = Re(Cu e^{λτ}), λ = −σ + iω_d, Cu = u0 − i Bu
        self.lam = -self.sigma + 1j * self.wd
        self.Cu = self.u0 - 1j * self.Bu

    @property
    def period(self):
        """Undamped period 2π/ω0 [s] (not longer than the damped one)."""
        return 2.0 * np.pi / np.sqrt(self.w0sq)

    @property
    def damped_period(self):
        """2π/ω_d [s]; inf unless underdamped."""
        return np.where(self.under, 2.0 * np.pi / np.where(self.wd > 0, self.wd, 1.0), np.inf)

    def state(self, tau, sel=slice(None)):
        """x, ẋ, ẍ at local times τ [s]; τ has shape (k,) or (k, K) for the scenarios ``sel``."""
        tau = np.asarray(tau, dtype=float)
        col = (lambda a: a[sel]) if tau.ndim == 1 else (lambda a: a[sel][:, None])
        sigma, u0, ud0, wd = col(self.sigma), col(self.u0), col(self.ud0), col(self.wd)
        if self.all_under:
            decay = np.exp(-sigma * tau)
            cs, sn = np.cos(wd * tau), np.sin(wd * tau)
            u = decay * (u0 * cs + col(self.Bu) * sn)
            ud = decay * (ud0 * cs + col(self.Bv) * sn)
        else:
            under, over = col(self.under), col(self.over)
            w = np.where(wd > 0, wd, 1.0)
            decay = np.exp(-sigma * tau)
            ep = np.exp(np.where(over, (wd - sigma) * tau, 0.0))
            em = np.exp(np.where(over, -(wd + sigma) * tau, 0.0))
            EC = np.where(under, decay * np.cos(wd * tau), np.where(over, 0.5 * (ep + em), decay))
            ES = np.where(under, decay * np.sin(wd * tau) / w,
                          np.where(over, 0.5 * (ep - em) / w, tau * decay))
            w0sq = col(self.w0sq)
            u = (EC + sigma * ES) * u0 + ES * ud0
            ud = -w0sq * ES * u0 + (EC - sigma * ES) * ud0
        p0, p1, p2 = col(self.p0), col(self.p1), col(self.p2)
        x = p0 + tau * (p1 + tau * p2) + u
        xd = p1 + 2.0 * p2 * tau + ud
        force = col(self.a0) + tau * (col(self.a1) + tau * col(self.a2))
        xdd = (force - col(self.b) * xd - col(self.c) * x) / col(self.m)
        return x, xd, xdd
