"""Exercises of chapter 9, a wheel on the switch.

On the complete demo switch with the S1002 wheel (the notebook's ``switch``
and ``wheel``) the student finds the first-touch lift by a brute-force grid
over the wheel's profile, the difference of the rolling radii where the
wheel touches the stock rail and the blade at once, and where along the
switch the contact jumps to the blade when the wheel is shifted (harder).
The data each task gives are the constants below; the notebook's task
cells quote them.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .base import Exercise, number

#: The wheel profile file of the course and its nominal radius (m).
WHEEL = ("MBench_S1002_v3.prw", 0.46)
#: 9.1: (S, y) in m of the placement whose first-touch lift is asked for.
LIFT_AT = (10.0, 0.0)
#: 9.2: (S, y) in m where the wheel touches stock rail and blade at once.
TWO_CONTACTS_AT = (16.09, 0.0)
#: 9.3: the lateral shift y (m) of the wheel rolled along the switch.
SHIFT = 0.003
#: 9.3: the stretch of S (m) to search, and the lateral line between the rails (m).
ALONG = (3.0, 29.9)
SPLIT = 0.0


@lru_cache(maxsize=1)
def switch_and_wheel():
    """The notebook's complete demo switch and its wheel.

    Returns
    -------
    switch : SwitchSurface
        The demo sections along the right rail with the incoming and outgoing rails.
    wheel : WheelProfile
        ``WHEEL``, read with :func:`switchsurf.read_wheel`.
    """
    from ...contact.wheel import read_wheel
    from ...surfaces.thesis import SwitchSurface
    from ..demo import contact_path, load, load_end_profiles

    track, sections = load()
    incoming, outgoing = load_end_profiles()
    switch = SwitchSurface(track.right, sections, incoming=incoming, outgoing=outgoing)
    return switch, read_wheel(contact_path(WHEEL[0]), nominal_radius=WHEEL[1])


def _touch(S, y):
    from ...contact import first_touch

    switch, wheel = switch_and_wheel()
    return first_touch(switch, wheel, S, y)


@lru_cache(maxsize=None)
def _lift():
    return float(_touch(*LIFT_AT).dz)


@lru_cache(maxsize=None)
def _radii():
    contacts = sorted(_touch(*TWO_CONTACTS_AT).contacts, key=lambda c: c.y)
    return tuple(float(c.radius) for c in contacts)            # stock rail (field side) first, then blade


@lru_cache(maxsize=None)
def _transfer():
    from ...contact import contact_scan
    from ..analysis import contact_transfers, transfer_position

    switch, wheel = switch_and_wheel()
    scan = contact_scan(switch, wheel, np.linspace(*ALONG, 90), SHIFT)         # 0.3 m apart
    onto_blade = [c for c in contact_transfers(scan, split=SPLIT) if c["from_y"] < SPLIT < c["to_y"]]
    return float(transfer_position(switch, wheel, onto_blade[0]["between"], y=SHIFT, split=SPLIT, tol=1e-7)[0])


def _judge_lift(answer):
    dz = _lift()
    return number("9.1", answer, dz, 1e-6, unit="m", what="one lift dz",
                  hint="on a fine grid of the wheel's profile (s every 0.1 mm or finer, and a few angles φ "
                       "near 0) take G = R0 − ρ cos φ − h(S + ρ sin φ, y + y_w); the lift is dz = −min G "
                       "(np.nanmin: no rail under some points)",
                  mistakes=((-dz, "the sign is the other way: the lift is dz = −min G"),
                            (1000 * dz, "the lift is wanted in metres, not millimetres")))


def _judge_radii(answer):
    stock, blade = _radii()
    return number("9.2", answer, blade - stock, 1e-6, unit="m", what="one difference of radii",
                  hint="ρ = R0 − z_w at each contact's place on the wheel (y_wheel, or s_wheel and "
                       "wheel.point); the blade's contact is the one towards the track centre (larger y)",
                  mistakes=((stock - blade, "that is stock rail minus blade; the task asks for blade minus "
                                            "stock rail"),
                            (1000 * (blade - stock), "the difference is wanted in metres, not millimetres")))


def _judge_transfer(answer):
    return number("9.3", answer, _transfer(), 1e-3, unit="m", what="one track position S",
                  hint="scan S along the switch at the shift given (ss.contact_scan) and find where the first "
                       "contact's y goes from the stock rail's side (y < 0) to the blade's (y > 0); then "
                       "bisect with ss.first_touch between the two neighbouring positions")


EXERCISES = (
    Exercise("9.1", "The first touch by brute force", "Find the lift dz at which the wheel first touches "
             "the complete switch at S = 10 m, y = 0, by a grid over the wheel's profile (no ss.first_touch).",
             _judge_lift, "1 µm"),
    Exercise("9.2", "Two contacts, two radii", "At S = 16.09 m the wheel touches the stock rail and the "
             "blade at once: compute the blade's rolling radius minus the stock rail's.", _judge_radii,
             "1 µm"),
    Exercise("9.3", "Where the blade takes over", "With the wheel shifted by y = 3 mm, find the S at which "
             "its first contact jumps from the stock rail onto the blade.", _judge_transfer, "1 mm",
             harder=True),
)
