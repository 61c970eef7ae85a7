"""Wheel–rail contact: where a wheel of revolution first touches a running surface.

- :mod:`~switchsurf.contact.wheel` — wheel profiles (:class:`WheelProfile`,
  :func:`read_wheel`) in the track frame's orientation;
- :mod:`~switchsurf.contact.search` — the rigid first-touch search by the
  contact locus (:func:`first_touch`, :func:`contact_scan`) and the rail
  height with its gradient (:func:`rail_height`);
- :mod:`~switchsurf.contact.brute` — a slow, literal brute-force search over
  a 2-D mesh of the wheel surface, kept as the reference the fast path is
  tested and timed against.

It reads the surfaces only through their public methods, so it works with
both :class:`~switchsurf.SwitchSurface` (thesis mode) and
:class:`~switchsurf.PartsSurface` (parts mode).
"""

from .search import (Contact, ContactError, ContactScan, FirstTouch, contact_scan, first_touch,  # noqa: F401
                     height_statistics, rail_height)
from .wheel import WheelProfile, read_wheel  # noqa: F401

__all__ = ["WheelProfile", "read_wheel", "first_touch", "contact_scan", "rail_height", "Contact", "FirstTouch",
           "ContactScan", "ContactError", "height_statistics"]
