"""Fits for the paper's time series and scaling laws.

- damped oscillation of the drop extents (Fig. 7):  x(t) = c + A exp(-t/t_d) cos(2 pi t/tau + phi)
- exponential decay of the angular momentum (Figs. 9, 10):  L(t) = L0 exp(-t/tau), also after
  subtracting an unspun control run
- inverse-square scaling of the decay time (Fig. 11):  tau = c / h^2

Uncertainties are one standard deviation from the fit covariance, scaled by the scatter of the
residuals (i.e. they measure how well the model describes the data, not the simulation's noise).
"""
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import curve_fit
from scipy.signal import lombscargle


# --- damped oscillation --------------------------------------------------------------------------

def damped_cosine(t, c, A, t_d, tau, phi):
    """c + A exp(-t/t_d) cos(2 pi t/tau + phi)."""
    return c + A * np.exp(-np.asarray(t) / t_d) * np.cos(2 * np.pi * np.asarray(t) / tau + phi)


def _damped_rate_model(t, c, A, rate, omega, phi):
    return c + A * np.exp(-rate * t) * np.cos(omega * t + phi)


def _linear_oscillation(t, x, rate, omega):
    """Least squares of x on [1, e^-rate t cos(omega t), e^-rate t sin(omega t)]:
    returns (sum of squared residuals, c, A, phi)."""
    env = np.exp(-rate * t)
    M = np.column_stack([np.ones_like(t), env * np.cos(omega * t), env * np.sin(omega * t)])
    coef, *_ = np.linalg.lstsq(M, x, rcond=None)
    ssr = float(np.sum((M @ coef - x) ** 2))
    c, p, q = coef  # p cos + q sin = A cos(omega t + phi) with A cos phi = p, A sin phi = -q
    return ssr, c, np.hypot(p, q), np.arctan2(-q, p)


def dominant_period(t, x):
    """Period of the strongest oscillation in x(t): the Lomb-Scargle periodogram peak on a
    frequency grid from half a cycle per record to the Nyquist frequency, refined by least
    squares of a single cosine plus a constant."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    span = t[-1] - t[0]
    dt = np.median(np.diff(t))
    omegas = np.linspace(np.pi / span, np.pi / dt, max(200, int(4 * span / dt)))
    j = int(np.argmax(lombscargle(t, x - x.mean(), omegas)))
    fine = np.linspace(omegas[max(j - 1, 0)], omegas[min(j + 1, len(omegas) - 1)], 41)
    w = fine[int(np.argmin([_linear_oscillation(t, x, 0.0, w)[0] for w in fine]))]
    return 2 * np.pi / w


@dataclass
class DampedCosineFit:
    c: float
    A: float
    t_d: float      # decay time (inf if undamped; negative if the amplitude grows)
    tau: float      # period
    phi: float      # phase in (-pi, pi]
    err: dict       # one-sigma uncertainties of c, A, t_d, tau, phi
    rms: float      # rms residual
    cycles: float   # number of periods covered by the data

    def __call__(self, t):
        rate = 0.0 if np.isinf(self.t_d) else 1.0 / self.t_d
        return _damped_rate_model(np.asarray(t, float), self.c, self.A, rate, 2 * np.pi / self.tau, self.phi)


def fit_damped_cosine(t, x, tau_guess=None):
    """Fit x(t) = c + A exp(-t/t_d) cos(2 pi t/tau + phi).

    Start: the period from `dominant_period` (or tau_guess), then the damping rate 1/t_d from a
    grid (linear least squares for c, A, phi at each); then a nonlinear fit of all five with the
    damping rate, not t_d, as parameter (so that no damping is t_d = inf).  A > 0 always."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    span = t[-1] - t[0]
    tau0 = dominant_period(t, x) if tau_guess is None else float(tau_guess)
    best = None
    for scale in np.linspace(0.8, 1.25, 10):
        for rate in np.concatenate(([0.0], np.geomspace(0.03, 30, 25) / span)):
            ssr, c, A, phi = _linear_oscillation(t, x, rate, 2 * np.pi / (tau0 * scale))
            if best is None or ssr < best[0]:
                best = (ssr, [c, A, rate, 2 * np.pi / (tau0 * scale), phi])
    p, cov = curve_fit(_damped_rate_model, t, x, p0=best[1], maxfev=20000)
    c, A, rate, omega, phi = p
    sig = np.sqrt(np.diag(cov))
    if A < 0:
        A, phi = -A, phi + np.pi
    if omega < 0:
        omega, phi = -omega, -phi
    phi = float(np.angle(np.exp(1j * phi)))
    tau = 2 * np.pi / omega
    t_d = np.inf if rate == 0 else 1.0 / rate
    err = {"c": sig[0], "A": sig[1], "t_d": sig[2] / rate ** 2 if rate else np.inf,
           "tau": sig[3] * tau / omega, "phi": sig[4]}
    rms = float(np.sqrt(np.mean((_damped_rate_model(t, *p) - x) ** 2)))
    return DampedCosineFit(float(c), float(A), float(t_d), float(tau), phi, err, rms, span / tau)


@dataclass
class TwoSignalPeriod:
    fit_x: DampedCosineFit
    fit_y: DampedCosineFit
    tau: float               # mean of the two periods
    tau_err: float           # the larger of the combined fit error and half their difference
    phase_difference: float  # phi_y - phi_x in [0, 2 pi); pi for antiphase

    @property
    def antiphase(self):
        return abs(self.phase_difference - np.pi) < np.pi / 4


def fit_period_xy(t, x, y):
    """Period of two signals that oscillate together (the drop's x and y extents, Fig. 7, in
    antiphase): each fitted with `fit_damped_cosine`, both periods and their mean reported."""
    fx = fit_damped_cosine(t, x)
    fy = fit_damped_cosine(t, y, tau_guess=fx.tau)
    tau = 0.5 * (fx.tau + fy.tau)
    err = max(0.5 * np.hypot(fx.err["tau"], fy.err["tau"]), 0.5 * abs(fx.tau - fy.tau))
    dphi = float(np.mod(fy.phi - fx.phi, 2 * np.pi))
    return TwoSignalPeriod(fx, fy, tau, float(err), dphi)


# --- exponential decay ---------------------------------------------------------------------------

@dataclass
class ExponentialFit:
    tau: float              # nonlinear fit of L0 exp(-t/tau)
    tau_err: float
    L0: float
    tau_loglin: float       # straight line through ln L(t), weighted by L (additive noise)
    tau_loglin_err: float
    max_rel_residual: float  # max |L - fit| / L0 of the nonlinear fit
    rate_drift: float       # (late - early decay rate) / mean rate, from the first and last third
    n_used: int             # points with L > 0 used by the log-linear fit

    def __call__(self, t):
        return self.L0 * np.exp(-np.asarray(t, float) / self.tau)

    def is_exponential(self, tol=0.05):
        return abs(self.rate_drift) < tol and self.max_rel_residual < tol


def _loglin(t, L):
    """Straight line through ln L over the points with L > 0, weighted by L."""
    keep = L > 0
    if keep.sum() < 4:
        raise ValueError("need at least 4 positive values of L for a log-linear fit")
    p, cov = np.polyfit(t[keep], np.log(L[keep]), 1, w=L[keep] / L[keep].max(), cov=True)
    return p, cov, int(keep.sum())


def fit_exponential(t, L):
    """Fit L(t) = L0 exp(-t/tau) two ways (log-linear and nonlinear) and measure how exponential
    the decay is: the largest residual relative to L0, and the drift of the local decay rate
    -d ln L/dt between the first and the last third of the record (0 for an exponential,
    positive if the decay speeds up)."""
    t = np.asarray(t, float)
    L = np.asarray(L, float)
    (slope, icpt), cov, n = _loglin(t, L)
    tau_ll = -1.0 / slope
    p, pcov = curve_fit(lambda t, L0, tau: L0 * np.exp(-t / tau), t, L, p0=[np.exp(icpt), tau_ll])
    L0, tau = p
    resid = np.max(np.abs(L - L0 * np.exp(-t / tau))) / abs(L0)
    thirds = np.array_split(np.arange(len(t)), 3)
    rates = [-_loglin(t[i], L[i])[0][0] for i in (thirds[0], thirds[2])]
    drift = (rates[1] - rates[0]) / (-slope)
    return ExponentialFit(float(tau), float(np.sqrt(pcov[1, 1])), float(L0), float(tau_ll),
                          float(np.sqrt(cov[0, 0]) * tau_ll ** 2), float(resid), float(drift), n)


def subtract_control(t, L, t_control, L_control):
    """L(t) minus the control run's L_control (the same preparation, not spun up), interpolated
    to the times t.  Until the spin-up both runs are the same history, and at small spin the
    dynamics is close to linear in it, so the difference is the spin's own response: what is
    left of the flows of the preparation, whose torque does not scale with the spin, cancels
    (doc/notes/reproduce.md, "tau(omega)")."""
    t = np.asarray(t, float)
    return np.asarray(L, float) - np.interp(t, np.asarray(t_control, float), np.asarray(L_control, float))


# --- power law -----------------------------------------------------------------------------------

@dataclass
class PowerLawFit:
    c: float            # tau = c / h^2
    c_err: float
    exponent: float     # free fit tau = c_free / h^exponent
    exponent_err: float
    c_free: float
    rel_residuals: np.ndarray = field(repr=False)  # (tau - c/h^2) / tau

    def __call__(self, h):
        return self.c / np.asarray(h, float) ** 2


def fit_inverse_square(h, tau, tau_err=None):
    """Fit tau = c/h^2 (least squares in tau, weighted by 1/tau_err^2 if given), and also
    tau = c' / h^n with n free, to report how close the exponent is to 2."""
    h = np.asarray(h, float)
    tau = np.asarray(tau, float)
    sigma = np.ones_like(tau) if tau_err is None else np.asarray(tau_err, float)
    x = 1.0 / h ** 2
    w = 1.0 / sigma ** 2
    c = np.sum(w * x * tau) / np.sum(w * x * x)
    resid = tau - c * x
    dof = max(len(h) - 1, 1)
    c_err = np.sqrt(np.sum(w * resid ** 2) / dof / np.sum(w * x * x))
    n0, lnc0 = np.polyfit(np.log(h), np.log(tau), 1)
    p, cov = curve_fit(lambda h, cf, n: cf * h ** (-n), h, tau, p0=[np.exp(lnc0), -n0],
                       sigma=sigma, maxfev=20000)
    return PowerLawFit(float(c), float(c_err), float(p[1]), float(np.sqrt(cov[1, 1])), float(p[0]),
                       resid / tau)
