"""The contact geometry functions of a wheelset over S × y: :func:`contact_geometry`, :class:`ContactGeometry`.

What vehicle-dynamics programs tabulate for a turnout: at every track
position S and lateral place y of the wheelset, the lift and roll at which it
rests on both rails without load (:func:`~switchsurf.wheelset_contact`), the
rolling radius difference Δr = r_left − r_right, and per wheel the contact's
place on the rail and on the wheel, its rolling radius and contact angle, the
number of contacts and the gap of the second one (a transfer from stock rail
to blade shows as a jump of ``left.y`` or ``right.y`` along S, with
``n_contacts == 2`` around it).

Positions are independent and each is solved on its own (bit for bit the
same whatever the others, see :mod:`~switchsurf.contact.wheelset`), so the
table is split into chunks of :data:`CHUNK` positions that may run in other
processes: ``executor=`` takes any :class:`concurrent.futures.Executor` — a
:class:`~concurrent.futures.ProcessPoolExecutor`, or on a cluster a
dask.distributed ``Client(...).get_executor()`` (the optional extra
``switchsurf[cluster]``) — and the table is identical to the one-process one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..files import atomic_write, output_path
from ..progress import as_progress
from ..validate import count
from .conicity import equivalent_conicity
from .placement import ContactError
from .wheelset import check_positions, solve_wheelsets

__all__ = ["ContactGeometry", "SideGeometry", "contact_geometry", "solve_chunk", "CHUNK", "CSV_FORMAT"]

#: Positions per chunk (one task of an executor; the progress moves once per chunk).
CHUNK = 256
#: First line of a written table.
CSV_FORMAT = "# switchsurf-contact-geometry v1"

SIDE_FIELDS = ("y", "y_wheel", "radius", "angle", "n_contacts", "second_gap", "x", "z")


@dataclass(frozen=True)
class SideGeometry:
    """One wheel's contact geometry over S × y, arrays of shape (n_S, n_y), of its first contact.

    Each parameter is kept as the attribute of that name.

    Parameters
    ----------
    y : ndarray
        The contact's lateral place on the rail (m), in the rail's own frame
        (from its profile origin, to the left).
    y_wheel : ndarray
        The contact's place on the wheel profile, y_w (m).
    radius : ndarray
        Rolling radius at the contact (m).
    angle : ndarray
        Contact angle (rad), as :class:`~switchsurf.contact.Contact`'s.
    n_contacts : ndarray of int
        Contacts reported (gap within ``near``).
    second_gap : ndarray
        Gap of the second contact (m); NaN where there is one.
    x, z : ndarray
        The contact's track position (m, the rail's S) and height (m, rail frame).
    """

    y: np.ndarray
    y_wheel: np.ndarray
    radius: np.ndarray
    angle: np.ndarray
    n_contacts: np.ndarray
    second_gap: np.ndarray
    x: np.ndarray
    z: np.ndarray


@dataclass(frozen=True)
class ContactGeometry:
    """The contact geometry functions of a wheelset over S × y (:func:`contact_geometry`).

    Each parameter is kept as the attribute of that name; tables compare
    equal (``==``) when all their numbers are equal (NaN equal to NaN).

    Parameters
    ----------
    S : ndarray, shape (n_S,)
        Centre-line positions (m).
    y : ndarray, shape (n_y,)
        Lateral places of the wheelset centre (m, to the left).
    yaw : float
        The wheelset's yaw (rad).
    dz, roll, delta_r : ndarray, shape (n_S, n_y)
        Lift (m), roll (rad, positive lifting the left wheel) and
        Δr = r_left − r_right (m).
    left, right : SideGeometry
        Each wheel's first contact, arrays of shape (n_S, n_y).
    e, r0 : float
        Half the wheelset's spacing and its mean nominal radius (m): the
        defaults of :meth:`equivalent_conicity`.
    """

    S: np.ndarray = field(compare=False)
    y: np.ndarray = field(compare=False)
    yaw: float
    dz: np.ndarray = field(compare=False)
    roll: np.ndarray = field(compare=False)
    delta_r: np.ndarray = field(compare=False)
    left: SideGeometry = field(compare=False)
    right: SideGeometry = field(compare=False)
    e: float
    r0: float

    def _arrays(self):
        yield from (self.S, self.y, self.dz, self.roll, self.delta_r)
        for side in (self.left, self.right):
            yield from (getattr(side, f) for f in SIDE_FIELDS)

    def __eq__(self, other):
        if not isinstance(other, ContactGeometry):
            return NotImplemented
        return ((self.yaw, self.e, self.r0) == (other.yaw, other.e, other.r0)
                and all(a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
                        for a, b in zip(self._arrays(), other._arrays())))

    __hash__ = None

    def equivalent_conicity(self, amplitude, method="harmonic", e=None, r0=None):
        """The equivalent conicity at each S from the table's Δr(y) (:func:`~switchsurf.equivalent_conicity`).

        Parameters
        ----------
        amplitude : float or array_like, shape (n_A,)
            Amplitudes (m), within the table's y.
        method : {"harmonic", "uic519"}
            As for :func:`~switchsurf.equivalent_conicity`.
        e, r0 : float, optional
            Default: :attr:`e` (half the wheelset spacing) and :attr:`r0`.

        Returns
        -------
        ndarray, shape (n_S,) or (n_S, n_A)
            λ at each S (and amplitude).

        Raises
        ------
        ContactError
            As for :func:`~switchsurf.equivalent_conicity`.
        """
        e = self.e if e is None else e
        r0 = self.r0 if r0 is None else r0
        return np.array([equivalent_conicity(self.y, d, amplitude, method, e=e, r0=r0) for d in self.delta_r])

    def to_csv(self, path):
        """Write the table as CSV, one row per (S, y), atomically (the previous file survives a failure).

        Columns ``S, y, dz, roll, delta_r`` then ``left_<f>`` and
        ``right_<f>`` for f in y, y_wheel, radius, angle, n_contacts,
        second_gap, x, z; metres and radians; numbers written to round trip.

        Parameters
        ----------
        path : str or os.PathLike
            The ``.csv`` file; its folder must exist.

        Returns
        -------
        str
            The path written.

        Raises
        ------
        ContactError
            A path that cannot be written or does not end in ``.csv``.
        """
        path = output_path(path, error=ContactError, suffixes=(".csv",), what="the contact geometry table",
                           format="CSV")
        names = ["S", "y", "dz", "roll", "delta_r"] + [f"{s}_{f}" for s in ("left", "right") for f in SIDE_FIELDS]
        nS, ny = self.dz.shape
        cols = [np.repeat(self.S, ny), np.tile(self.y, nS)] + [a.ravel() for a in list(self._arrays())[2:]]
        with atomic_write(path) as fh:
            fh.write(f"{CSV_FORMAT}\n# units: lengths m, angles rad; yaw = {self.yaw!r} rad, e = {self.e!r} m, "
                     f"r0 = {self.r0!r} m\n")
            fh.write(",".join(names) + "\n")
            for row in zip(*(c.tolist() for c in cols)):
                fh.write(",".join(repr(v) for v in row) + "\n")
        return path


def solve_chunk(rails, wheelset, S, y, yaw, near):
    """One chunk of the table: the flat arrays of its positions (the task an executor runs).

    Parameters
    ----------
    rails : RailPair
        The rails.
    wheelset : Wheelset
        The wheelset.
    S, y, yaw : ndarray, shape (k,)
        The chunk's positions, checked.
    near : float
        As for :func:`~switchsurf.first_touch` (m).

    Returns
    -------
    dict of str -> ndarray, shape (k,)
        ``dz``, ``roll``, ``delta_r`` and ``left_<f>``, ``right_<f>``.
    """
    sol = solve_wheelsets(rails, wheelset, S, y, yaw, near)
    out = {"dz": sol.dz, "roll": sol.roll}
    for side, touches in (("left", sol.left), ("right", sol.right)):
        first = [t.contacts[0] for t in touches]
        for f in ("y", "y_wheel", "radius", "angle", "x", "z"):
            out[f"{side}_{f}"] = np.array([getattr(c, f) for c in first], dtype=float)
        out[f"{side}_n_contacts"] = np.array([t.n_contacts for t in touches], dtype=int)
        out[f"{side}_second_gap"] = np.array([t.contacts[1].gap if t.n_contacts > 1 else np.nan for t in touches])
    out["delta_r"] = out["left_radius"] - out["right_radius"]
    return out


def contact_geometry(rails, wheelset, S, y, yaw=0.0, executor=None, *, near=0.0005, chunk=CHUNK, progress=None):
    """The contact geometry functions of a wheelset over every (S, y): a :class:`ContactGeometry`.

    Parameters
    ----------
    rails : RailPair
        The two rails.
    wheelset : Wheelset
        The two wheels.
    S : array_like, shape (n_S,)
        Centre-line positions (m), within ``rails.S_range``.
    y : array_like, shape (n_y,)
        Lateral places of the wheelset centre (m, positive to the left).
    yaw : float
        The wheelset's yaw (rad), the same at every position.
    executor : concurrent.futures.Executor, optional
        Runs the chunks (``submit``): a ``ProcessPoolExecutor``, or a
        dask.distributed ``Client(...).get_executor()``; the rails and the
        wheelset are sent with each chunk. Default: this process.
    near : float
        Second contacts within ``near`` (m) are counted, as for
        :func:`~switchsurf.first_touch`.
    chunk : int
        Positions per chunk (default :data:`CHUNK`).
    progress : callable or bool, optional
        Called as ``progress(done, total, "contact geometry")`` before the
        first chunk and as each finishes (:mod:`switchsurf.progress`, e.g.
        ``switchsurf.progress.stderr_bar()``, or True for one). Default:
        silent (also False).

    Returns
    -------
    ContactGeometry
        Arrays of shape (n_S, n_y); the same numbers whatever the executor
        and the chunks.

    Raises
    ------
    ContactError
        As for :func:`~switchsurf.wheelset_contact`, at the first position
        where it happens (a y that takes a wheel off its rail is refused
        before any work); S or y not 1-d; ``chunk`` not a whole number >= 1.
    DomainError
        An S outside the rails' shared range.

    Examples
    --------
    Spread over four processes (a dask cluster's ``client.get_executor()``
    is used the same way)::

        from concurrent.futures import ProcessPoolExecutor
        with ProcessPoolExecutor(4) as pool:
            table = ss.contact_geometry(rails, ws, S, y, executor=pool)
    """
    S1 = np.asarray(S, dtype=float)
    y1 = np.asarray(y, dtype=float)
    if S1.ndim > 1 or y1.ndim > 1:
        raise ContactError(f"S and y must be 1-d (the table's axes), got shapes {S1.shape} and {y1.shape}",
                           fix="give the positions along the track and the lateral places as two 1-d arrays")
    S1, y1 = np.atleast_1d(S1), np.atleast_1d(y1)
    step = count(chunk, "chunk", minimum=1, error=ContactError)
    if np.ndim(yaw):
        raise ContactError("yaw must be one number for the whole table", fix="make one table per yaw")
    Sf, yf, yawf = check_positions(rails, wheelset, S1[:, None], y1[None, :], yaw)
    report = as_progress(progress)
    n = Sf.size
    starts = list(range(0, n, step))
    report(0, n, "contact geometry")
    parts = {}
    if executor is None:
        for c0 in starts:
            parts[c0] = solve_chunk(rails, wheelset, Sf[c0:c0 + step], yf[c0:c0 + step], yawf[c0:c0 + step], near)
            report(c0 + len(parts[c0]["dz"]), n, "contact geometry")
    else:
        parts = _run(executor, rails, wheelset, Sf, yf, yawf, near, starts, step, report)
    flat = {k: np.concatenate([parts[c0][k] for c0 in starts]) for k in parts[starts[0]]}
    shape = (S1.size, y1.size)

    def side(name):
        return SideGeometry(**{f: flat[f"{name}_{f}"].reshape(shape) for f in SIDE_FIELDS})

    return ContactGeometry(S=S1.copy(), y=y1.copy(), yaw=float(yawf[0]), dz=flat["dz"].reshape(shape),
                           roll=flat["roll"].reshape(shape), delta_r=flat["delta_r"].reshape(shape),
                           left=side("left"), right=side("right"), e=wheelset.half, r0=wheelset.nominal_radius)


def _run(executor, rails, wheelset, Sf, yf, yawf, near, starts, step, report):
    """The chunks submitted to an executor, gathered by their first position as they finish."""
    from concurrent.futures import as_completed

    futures = {executor.submit(solve_chunk, rails, wheelset, Sf[c0:c0 + step], yf[c0:c0 + step],
                               yawf[c0:c0 + step], near): c0 for c0 in starts}
    parts, done = {}, 0
    for fut in as_completed(futures):
        parts[futures[fut]] = fut.result()
        done += len(parts[futures[fut]]["dz"])
        report(done, Sf.size, "contact geometry")
    return parts
