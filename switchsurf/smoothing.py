"""Profile smoothing as CONTACT smooths measured profiles (``ismooth = 0``).

Interface fixed here so that the readers can pass ``smooth=`` through; the
kernel follows (``m_spline_make.f90``: ``ppspline_make_simple_kink``).
"""

from __future__ import annotations

__all__ = ["smooth_profile"]


def smooth_profile(y, z, lam, *, path=None):
    """Smooth one profile as CONTACT does for ``ismooth = 0``.

    Parameters
    ----------
    y, z : array_like, shape (n,)
        The profile's points in order along it, in the file's units (mm in
        CONTACT's frame).
    lam : float
        CONTACT's λ, the weight on the second derivative (its units, mm).
    path : path-like, optional
        The file the points came from, for messages.

    Returns
    -------
    y, z : ndarray, shape (n,)
        The smoothed points at the same arc-length places.
    """
    raise NotImplementedError("smooth_profile: the kernel is not built yet")
