"""Exercises of chapter 10, the wheelset: the equivalent conicity of a rolling radius difference.

The student is given a wheelset's rolling radius difference Δr(y), sampled:
a coned tread of slope γ and, beyond a flange clearance, a steep rise. From
the samples alone (linear interpolation between them) the student computes
the equivalent conicity λ(A) by harmonic linearisation, the wavelength of
the equivalent cone's kinematic oscillation, and the amplitude at which the
conicity has doubled (harder). ``ss.equivalent_conicity`` does the first by
the same definition; the expected values here are the closed form of the
continuous Δr (a one-dimensional integral), so they do not rest on it.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from .base import Exercise, number

#: The tread's conicity γ (Δr = 2γy near the centre).
TREAD = 0.05
#: The flange clearance a (m): beyond |y| = a, Δr rises by k·(|y| − a)² more.
CLEARANCE = 0.005
#: k (1/m) of the flange's rise.
FLANGE = 400.0
#: The samples' lateral places (m): −10 .. 10 mm every 0.05 mm.
SAMPLES = (-0.010, 0.010, 401)
#: 10.1, 10.2: the amplitude A (m) of the oscillation.
AMPLITUDE = 0.006
#: 10.2: e, half the distance between the contact points (m).
HALF_SPACING = 0.75
#: 10.2: r0, the nominal rolling radius (m).
NOMINAL_RADIUS = 0.46
#: 10.3: the conicity whose amplitude is asked for (twice the tread's).
TARGET = 0.1


def rolling_radius_difference(y):
    """Δr(y) of the exercises' wheelset (m): 2γy + k·sign(y)·max(|y| − a, 0)².

    Parameters
    ----------
    y : float or array_like
        Lateral displacement of the wheelset (m).

    Returns
    -------
    ndarray
        Δr (m), of y's shape.
    """
    y = np.asarray(y, dtype=float)
    return 2.0 * TREAD * y + FLANGE * np.sign(y) * np.clip(np.abs(y) - CLEARANCE, 0.0, None) ** 2


def samples():
    """The sampled Δr the tasks give: (y, Δr), each of shape (401,), in m.

    Returns
    -------
    y : ndarray, shape (401,)
        Lateral places, −10 .. 10 mm every 0.05 mm (m).
    delta_r : ndarray, shape (401,)
        ``rolling_radius_difference`` there (m).
    """
    y = np.linspace(*SAMPLES)
    return y, rolling_radius_difference(y)


def conicity(A):
    """λ(A) of the continuous Δr by harmonic linearisation, from its closed form.

    λ(A) = 1/(2A) · (1/π) ∫₀^{2π} Δr(A sin τ) sin τ dτ; the tread gives γ, the
    flange (for A > a) 4k/(2πA) ∫_{τ₀}^{π/2} (A sin τ − a)² sin τ dτ with
    sin τ₀ = a/A, which is elementary.

    Parameters
    ----------
    A : float
        Amplitude (m), > 0.

    Returns
    -------
    float
        λ (dimensionless).
    """
    A = float(A)
    if A <= CLEARANCE:
        return TREAD
    t0 = math.asin(CLEARANCE / A)
    c0 = math.cos(t0)
    # ∫_{t0}^{π/2} (A sin τ − a)² sin τ dτ, term by term: A²∫sin³ − 2aA∫sin² + a²∫sin
    sin3 = c0 - c0 ** 3 / 3.0
    sin2 = 0.5 * (math.pi / 2 - t0) + 0.25 * math.sin(2.0 * t0)
    sin1 = c0
    integral = A * A * sin3 - 2.0 * CLEARANCE * A * sin2 + CLEARANCE ** 2 * sin1
    return TREAD + 4.0 * FLANGE * integral / (2.0 * math.pi * A)


def wavelength(lam):
    """Klingel's wavelength L = 2π·sqrt(e·r0/λ) (m) of a cone of conicity λ.

    Parameters
    ----------
    lam : float
        Conicity (dimensionless), > 0.

    Returns
    -------
    float
        L (m), with e = ``HALF_SPACING`` and r0 = ``NOMINAL_RADIUS``.
    """
    return 2.0 * math.pi * math.sqrt(HALF_SPACING * NOMINAL_RADIUS / lam)


@lru_cache(maxsize=None)
def _amplitude():
    from scipy.optimize import brentq

    return float(brentq(lambda A: conicity(A) - TARGET, CLEARANCE, SAMPLES[1], xtol=1e-12))


def _judge_conicity(answer):
    lam = conicity(AMPLITUDE)
    return number("10.1", answer, lam, 1e-4, what="one conicity (no unit)",
                  hint="λ = 1/(2A)·(1/π)∫₀^{2π} Δr(A sin τ) sin τ dτ: take τ on a fine grid over one period, "
                       "Δr(A sin τ) by np.interp from the samples, and the mean of Δr·sin τ times 2 for (1/π)∫",
                  mistakes=((TREAD, "that is the tread's conicity alone; at this amplitude the wheelset reaches "
                                    "the flange's rise, which adds to it"),
                            (2 * lam, "that is twice λ: the first harmonic's amplitude is divided by 2A, since "
                                      "Δr = 2λy for a cone")))


def _judge_wavelength(answer):
    L = wavelength(conicity(AMPLITUDE))
    return number("10.2", answer, L, 0.01, unit="m", what="one wavelength",
                  hint="Klingel's formula L = 2π·sqrt(e·r0/λ), with the λ of 10.1, e = 0.75 m and r0 = 0.46 m",
                  mistakes=((wavelength(TREAD), "that is the wavelength of the tread's cone; the task asks for "
                                                "the equivalent cone at A = 6 mm"),))


def _judge_amplitude(answer):
    A = _amplitude()
    return number("10.3", answer, A, 1e-5, unit="m", what="one amplitude",
                  hint="λ(A) of 10.1 rises with A once the flange is reached; find its root λ(A) − 0.1 = 0 "
                       "between 5 and 10 mm, e.g. with scipy.optimize.brentq",
                  mistakes=((1000 * A, "the amplitude is wanted in metres, not millimetres"),))


EXERCISES = (
    Exercise("10.1", "An equivalent conicity", "From a sampled rolling radius difference Δr(y) (a coned "
             "tread and a flange's rise), compute the equivalent conicity at A = 6 mm by harmonic "
             "linearisation.", _judge_conicity, "1e-4"),
    Exercise("10.2", "The wavelength of the equivalent cone", "Klingel's wavelength L = 2π·sqrt(e·r0/λ) "
             "of the cone equivalent at A = 6 mm (e = 0.75 m, r0 = 0.46 m).", _judge_wavelength, "1 cm"),
    Exercise("10.3", "Where the conicity has doubled", "Find the amplitude at which the equivalent conicity "
             "of the same Δr reaches 0.1, twice the tread's.", _judge_amplitude, "0.01 mm", harder=True),
)
