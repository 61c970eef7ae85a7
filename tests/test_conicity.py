"""The equivalent conicity (switchsurf.contact.conicity) against closed forms.

- Δr = 2γy (coned wheels): λ = γ by both methods, at every amplitude
  (Klingel: L = 2π·sqrt(e·r0/γ), so (2π/L)²·e·r0 = γ).
- Δr = 2γy + c·y³, harmonic: λ = γ + (3/8)·c·A², because
  (1/π)∫₀^{2π} (2γA sin τ + cA³ sin³ τ) sin τ dτ = 2γA + (3/4)·cA³.
- The same Δr by "uic519": the oscillator y″ + α y + β y³ = 0 (α = γ/(e r0),
  β = c/(2 e r0)) is Duffing's, whose period from rest at amplitude A is
  4·K(m)/sqrt(α + βA²), m = βA²/(2(α + βA²)) (K the complete elliptic
  integral of the first kind, scipy.special.ellipk with parameter m).
- A Δr that is not odd: shifted, 2γ(y − y0), gives γ by both; two slopes,
  2γ₁y for y > 0 and 2γ₂y below, swings half a period on each side, so
  L = π·sqrt(e r0)·(1/sqrt γ₁ + 1/sqrt γ₂) and λ = 4/(1/sqrt γ₁ + 1/sqrt γ₂)²
  at every amplitude.
- A flat stretch, Δr = 0 for |y| <= a and 2γ(|y| − a)·sign y beyond: λ = 0
  for A <= a, and above, a half sine swing on each side plus two crossings
  of the flat at the speed ω(A − a): L = 2π/ω + 4a/(ω(A − a)), ω² = γ/(e r0).
- Bad input.
"""

import math

import numpy as np
import pytest
from scipy import special

import switchsurf as ss
from switchsurf.contact import ContactError

E, R0 = 0.75, 0.46
Y = np.linspace(-0.012, 0.012, 2401)        # 10 µm spacing
#: 1 µm spacing for the cubic Δr: its linear interpolation is off by at most h²/8·|Δr″| = 1.25e-13·6c·|y|
#: (2.7e-10 m for c = 300 at 12 mm), which moves λ by at most (4/π)·that/(2A): below 2e-7·λ at A >= 1 mm.
Y_FINE = np.linspace(-0.012, 0.012, 24001)


@pytest.mark.parametrize("method", ["harmonic", "uic519"])
def test_cone_gives_its_slope(method):
    gamma = 1 / 40
    A = np.array([0.0005, 0.003, 0.01])
    lam = ss.equivalent_conicity(Y, 2 * gamma * Y, A, method, e=E, r0=R0)
    assert lam.shape == (3,) and np.allclose(lam, gamma, rtol=1e-10, atol=0)


def test_cubic_harmonic():
    gamma, c = 0.05, 300.0
    A = np.array([0.001, 0.004, 0.008])
    lam = ss.equivalent_conicity(Y_FINE, 2 * gamma * Y_FINE + c * Y_FINE ** 3, A)
    assert np.allclose(lam, gamma + 3 / 8 * c * A ** 2, rtol=2e-7, atol=0)


def test_cubic_uic519_is_duffings_period():
    gamma, c = 0.05, 300.0
    alpha, beta = gamma / (E * R0), c / (2 * E * R0)
    for A in (0.001, 0.004, 0.008):
        m = beta * A ** 2 / (2 * (alpha + beta * A ** 2))
        L = 4 * special.ellipk(m) / math.sqrt(alpha + beta * A ** 2)
        lam = ss.equivalent_conicity(Y_FINE, 2 * gamma * Y_FINE + c * Y_FINE ** 3, A, "uic519", e=E, r0=R0)
        assert abs(lam - (2 * math.pi / L) ** 2 * E * R0) < 2e-7 * lam


@pytest.mark.parametrize("method", ["harmonic", "uic519"])
def test_shifted_cone(method):
    gamma = 0.03
    lam = ss.equivalent_conicity(Y, 2 * gamma * (Y - 0.0015), 0.004, method, e=E, r0=R0)
    assert abs(lam - gamma) < 1e-10


def test_two_slopes_uic519():
    g1, g2 = 0.05, 0.02
    d = np.where(Y > 0, 2 * g1 * Y, 2 * g2 * Y)
    want = 4 / (1 / math.sqrt(g1) + 1 / math.sqrt(g2)) ** 2
    lam = ss.equivalent_conicity(Y, d, [0.002, 0.005], "uic519", e=E, r0=R0)
    assert np.allclose(lam, want, rtol=1e-7, atol=0)


def test_flat_stretch_gives_zero_then_the_slow_crossing():
    gamma, a = 0.05, 0.002
    d = np.where(np.abs(Y) <= a, 0.0, 2 * gamma * (Y - np.sign(Y) * a))
    lam = ss.equivalent_conicity(Y, d, [0.001, 0.002], "uic519", e=E, r0=R0)
    assert np.array_equal(lam, [0.0, 0.0])
    w = math.sqrt(gamma / (E * R0))
    for A in (0.003, 0.007):
        L = 2 * math.pi / w + 4 * a / (w * (A - a))
        got = ss.equivalent_conicity(Y, d, A, "uic519", e=E, r0=R0)
        assert abs(got - (2 * math.pi / L) ** 2 * E * R0) < 1e-7 * got


def test_bad_input():
    with pytest.raises(ContactError, match="needs e"):
        ss.equivalent_conicity(Y, Y, 0.003, "uic519")
    with pytest.raises(ContactError, match="beyond the samples"):
        ss.equivalent_conicity(Y, Y, 0.02)
    with pytest.raises(ContactError, match="increase"):
        ss.equivalent_conicity(Y[::-1], Y, 0.003)
    with pytest.raises(ContactError, match="positive"):
        ss.equivalent_conicity(Y, Y, [0.003, -0.001])
    with pytest.raises(ContactError, match="method"):
        ss.equivalent_conicity(Y, Y, 0.003, "klingel")
