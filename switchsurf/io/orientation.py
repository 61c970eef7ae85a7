"""Which way up a measured profile is, and what the readers do after reading (mirrors, smoothing).

Every reader returns CONTACT's frame: mm, y_c lateral, z_c *downwards* — a
rail's crown is its least z, a wheel's flange tip its largest. Files do not
all say which way they point, so the readers take CONTACT's rules
(``m_profile.f90``: ``check_z_pos_down``; its readers of MiniProf and plain
text files apply it, its SIMPACK reader does not):

- **rail** (:func:`z_points_up`, ``kind="rail"``): z must fall from the
  profile's ends towards its middle (the sides of a head lie below its
  crown). Near each end (within the first or last 10 % of the points, at
  least the neighbour of the end point) the first change of z larger than
  0.1 % of the profile's height range says which way it goes.
- **wheel** (``kind="wheel"``): the least z (the highest point: the field
  side or the back of the flange) lies at an end, within the first or last
  5 % of the points; when instead the largest z lies there, z points up.

Where CONTACT guesses — a rail whose two ends disagree or where neither end
says, a wheel with neither its highest nor its lowest point at an end
(CONTACT logs "hollow worn wheel?" and compares with a straight line) — the
readers refuse the file by name: ``mirror_z=True`` or ``mirror_z=False``
says it. An automatic mirror is said in the reader's one warning of the
file. SIMPACK files are taken as written (``mirror.z`` of the file applies,
nothing is guessed: a concave groove rail must not be turned over).

``mirror_y`` is never guessed (CONTACT does not either: a rail's shape does
not say which of its sides is the gauge side). CONTACT's canonical frame has
y_c towards the field side of the rail or wheel (a wheel's flange at its low
y_c); ``mirror_y=True`` reads a file whose y runs the other way — in
CONTACT's input ``MIRRORY = 1``, as for ``avg_HR.BAN`` and
``rail_left_iter288.ban`` of its test bank, rails measured with y towards the
gauge side. Which rail of the track the profile is (``side=`` of
:func:`~switchsurf.io.slcs.read_slices` and :func:`switchsurf.read_wheel`)
is a second, separate mirror, from CONTACT's frame into the track's: a left
rail whose file is already in CONTACT's frame takes ``side="left"`` and no
``mirror_y``.

``smooth=λ`` (CONTACT's ``SMOOTH`` for ``ISMOOTH = 0``) passes the profile,
after its repairs (:func:`switchsurf.cleaning.clean_profile`) and its
orientation, through :func:`switchsurf.smoothing.smooth_profile`, in mm.
"""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np

from ..cleaning import clean_profile
from ..errors import DataFormatError, SwitchSurfWarning
from ..smoothing import smooth_profile
from ..validate import choice, flag, positive

__all__ = ["KINDS", "z_points_up", "check_mirror", "check_smooth", "check_kind", "orient", "smooth_points",
           "smoothed", "warn_notes", "MIRROR_Z_FIX"]

#: What a profile can be.
KINDS = ("rail", "wheel")

#: The fix of a profile whose orientation cannot be decided.
MIRROR_Z_FIX = ("pass mirror_z=False if z already points down (a rail's crown, a wheel's flange tip lowest: "
                "the rail's least z, the wheel's largest), or mirror_z=True if it points up")


def _nint(x):
    """Fortran's NINT: the nearest whole number, halves away from zero."""
    return int(math.floor(x + 0.5)) if x >= 0 else -int(math.floor(-x + 0.5))


def _first_change(z, indices, edge, tol):
    """+1 (z rises from the end inwards), -1 (falls), 0 (no change above tol) at the first index that changes."""
    for i in indices:
        dz = z[i] - z[edge]
        if abs(dz) > tol:
            return 1 if dz > 0 else -1
    return 0


def _rail_verdict(z):
    """(+1 up, -1 down, or 0 and why not) of a rail's z by CONTACT's rule."""
    n = z.size
    tol = 1e-3 * max(1e-5, float(z.max() - z.min()))
    start = _first_change(z, range(1, max(_nint(0.1 * n), 2)), 0, tol)
    end = _first_change(z, range(n - 2, min(_nint(0.9 * n) - 2, n - 3), -1), n - 1, tol)
    if start and end and start != end:
        return 0, ("its two ends disagree: z falls from one end towards the middle and rises from the other "
                   "(half a head, or two heads?)")
    if not (start or end):
        return 0, "z changes by no more than 0.1 % of its range near either end"
    return start or end, None


def _wheel_verdict(z):
    """(+1 up, -1 down, or 0 and why not) of a wheel's z by CONTACT's rule."""
    n = z.size

    def at_an_end(i):
        return i < max(0.05 * n - 1.0, 1.0) or i > min(0.95 * n - 1.0, n - 2.0)

    if at_an_end(int(np.argmin(z))):
        return -1, None
    if at_an_end(int(np.argmax(z))):
        return 1, None
    return 0, "neither its highest nor its lowest point lies at an end of the profile (a hollow worn wheel?)"


def z_points_up(z, kind="rail"):
    """Whether a profile's z (CONTACT's frame wants it downwards) points up, by CONTACT's rule.

    Parameters
    ----------
    z : array_like, shape (n,)
        Vertical coordinates in file order (mm), n >= 2.
    kind : {"rail", "wheel"}
        The rule: a rail's z falls from its ends towards its middle; a
        wheel's least z lies at an end (module docstring).

    Returns
    -------
    bool or None
        True when z points up (the profile is upside down in CONTACT's
        frame), False when it points down, None when the rule cannot tell
        (where CONTACT would guess).
    """
    z = np.asarray(z, dtype=float)
    verdict, _ = _wheel_verdict(z) if kind == "wheel" else _rail_verdict(z)
    return None if verdict == 0 else verdict > 0


def check_mirror(value, name, *, file=None):
    """``mirror_y`` / ``mirror_z`` of a reader: None (the reader's default rule), True or False.

    Parameters
    ----------
    value : bool or None
        The argument.
    name : str
        Its name.
    file : str, optional
        The file being read, for messages.

    Returns
    -------
    bool or None

    Raises
    ------
    DataFormatError
        Anything else (``"no"``, 0, 1).
    """
    return None if value is None else flag(value, name, error=DataFormatError, file=file)


def check_smooth(value, *, file=None):
    """``smooth`` of a reader: None (no smoothing) or CONTACT's λ, a positive number.

    Parameters
    ----------
    value : float or None
        The argument.
    file : str, optional
        The file being read, for messages.

    Returns
    -------
    float or None

    Raises
    ------
    DataFormatError
        A value that is not a positive finite number (0 included: pass None
        for no smoothing).
    """
    if value is None:
        return None
    return positive(value, "smooth", error=DataFormatError, file=file,
                    fix="give smooth= CONTACT's λ (SMOOTH, > 0, e.g. 10), or smooth=None for no smoothing")


def check_kind(kind, *, file=None):
    """``kind`` of a reader: None (the file says), ``"rail"`` or ``"wheel"``.

    Parameters
    ----------
    kind : str or None
        The argument.
    file : str, optional
        The file being read, for messages.

    Returns
    -------
    str or None

    Raises
    ------
    DataFormatError
        Anything else.
    """
    return None if kind is None else choice(kind, "kind", KINDS, error=DataFormatError, file=file)


def _mirror_note(kind):
    """The sentence of an automatic z mirror."""
    what = ("its sides lay above its crown" if kind == "rail"
            else "its largest z lay at an end of the profile, not at the flange")
    return (f"z pointed up ({what}: CONTACT's rule for {kind}s); read with z mirrored, downwards as CONTACT's "
            "frame has it (pass mirror_z=False to read it as written)")


def orient(prof, kind, mirror_y=None, mirror_z=None):
    """The profile mirrored as asked, z by CONTACT's rule when ``mirror_z`` is None (module docstring).

    Parameters
    ----------
    prof : ProfileData
        Points as the file writes them (mm).
    kind : {"rail", "wheel"}
        Which rule decides z.
    mirror_y : bool or None
        True: y = −y; None or False: y as written.
    mirror_z : bool or None
        True: z = −z; False: as written; None: mirrored when the rule says z
        points up (noted in ``notes``).

    Returns
    -------
    ProfileData
        The profile in CONTACT's frame.

    Raises
    ------
    DataFormatError
        ``mirror_z`` None and the rule cannot tell which way z points,
        naming the file and the fix.
    """
    y, z, notes = prof.y, prof.z, list(prof.notes)
    if mirror_y:
        y = -y
    if mirror_z is None:
        verdict, why = _wheel_verdict(z) if kind == "wheel" else _rail_verdict(z)
        if verdict == 0:
            raise DataFormatError(f"cannot tell which way z points in this {kind} profile by CONTACT's rule: {why}",
                                  file=prof.path, fix=MIRROR_Z_FIX)
        if verdict > 0:
            z = -z
            notes.append(_mirror_note(kind))
    elif mirror_z:
        z = -z
    return dataclasses.replace(prof, y=y, z=z, notes=tuple(notes))


def smooth_points(y, z, lam, *, path=None):
    """The points smoothed with CONTACT's λ by :func:`switchsurf.smoothing.smooth_profile` (the readers' one way to it).

    Parameters
    ----------
    y, z : array_like, shape (n,)
        A repaired, oriented profile in CONTACT's frame (mm), in order along it.
    lam : float
        λ, CONTACT's ``SMOOTH``.
    path : str, optional
        The file, for messages.

    Returns
    -------
    y, z : ndarray, shape (n,)
        The smoothed points (mm).
    """
    ys, zs = smooth_profile(y, z, lam, path=path)
    return np.asarray(ys, dtype=float), np.asarray(zs, dtype=float)


def _per_point(values, old_lines, new_lines):
    """A per-point array (weights, flags) carried to the points left after cleaning, by their lines."""
    if values is None:
        return None
    where = {int(ln): i for i, ln in enumerate(old_lines)}
    return np.asarray(values)[[where[int(ln)] for ln in new_lines]]


#: What to do about a profile of absurd extent, for the readers (their ``scale=``).
_UNIT_FIX = "give scale= (mm per file unit: 1000 for metres, 1 for mm)"


def smoothed(prof, lam, kind, *, unit_fix=_UNIT_FIX):
    """The profile repaired (:func:`~switchsurf.cleaning.clean_profile`) and smoothed with CONTACT's λ.

    Parameters
    ----------
    prof : ProfileData
        Points in CONTACT's frame (mm), oriented.
    lam : float or None
        λ; None returns ``prof`` as it is.
    kind : {"rail", "wheel"}
        A wheel's point order is not a repair worth saying.
    unit_fix : str
        The fix of an absurd extent, naming the caller's unit argument.

    Returns
    -------
    ProfileData
        The smoothed points (mm) at the repaired points' arc-length places;
        the repairs added to ``notes``.

    Raises
    ------
    ProfileError
        What :func:`~switchsurf.cleaning.clean_profile` refuses.
    """
    if lam is None:
        return prof
    y, z, lines, repairs = clean_profile(prof.y, prof.z, prof.lines, path=prof.path, unit_fix=unit_fix)
    if kind == "wheel":
        repairs = [r for r in repairs if not r.startswith("reversed the point order")]
    ys, zs = smooth_points(y, z, lam, path=prof.path)
    return dataclasses.replace(prof, y=ys, z=zs, lines=lines,
                               weights=_per_point(prof.weights, prof.lines, lines),
                               flags=_per_point(prof.flags, prof.lines, lines), notes=prof.notes + tuple(repairs))


def warn_notes(prof, *, stacklevel=3):
    """Warn, once, what the reader did to the file (``prof.notes``); nothing when it did nothing.

    Parameters
    ----------
    prof : ProfileData
        The profile read.
    stacklevel : int
        For :func:`warnings.warn`: 3 points at the caller of the reader that calls this.
    """
    if prof.notes:
        warnings.warn(f"{prof.path}: " + "; ".join(prof.notes), SwitchSurfWarning, stacklevel=stacklevel)
