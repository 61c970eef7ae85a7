"""Wheel–rail contact: where a wheel of revolution first touches a running surface.

- :mod:`~switchsurf.contact.wheel` — wheel profiles (:class:`WheelProfile`,
  :func:`read_wheel`; the file reading itself is :mod:`switchsurf.io.wheels`)
  in the track frame's orientation;
- :mod:`~switchsurf.contact.placement` — a wheel placed over the rail, its
  gap G(s, φ) and the rail height with its gradient (:func:`rail_height`):
  the geometry every search shares;
- :mod:`~switchsurf.contact.locus` — the contact locus: per profile point
  the lowest point of its circle, and the refinement of the minima of the
  gap along it;
- :mod:`~switchsurf.contact.search` — the rigid first-touch search by the
  contact locus (:func:`first_touch`, :func:`contact_scan`), in named steps;
- :mod:`~switchsurf.contact.results` — what it answers (:class:`Contact`,
  :class:`FirstTouch`, :class:`ContactScan`);
- :mod:`~switchsurf.contact.wheelset` — a rigid wheelset on a pair of rails
  (:class:`Wheelset`, :class:`RailPair`, :func:`wheelset_contact`): the lift
  and roll at which both wheels touch;
- :mod:`~switchsurf.contact.tracking` — the minima of a wheel's gap followed
  from one roll step of the wheelset to the next;
- :mod:`~switchsurf.contact.geometry_table` — the contact geometry functions
  over S × y (:func:`contact_geometry`, :class:`ContactGeometry`);
- :mod:`~switchsurf.contact.conicity` — the equivalent conicity of a Δr(y)
  (:func:`equivalent_conicity`), pure numpy;
- :mod:`~switchsurf.contact.brute` — a slow, literal brute-force search over
  a 2-D mesh of the wheel surface, kept as the reference the fast path is
  tested and timed against.

It reads the surfaces only through their public methods, so it works with
both :class:`~switchsurf.SwitchSurface` (thesis mode) and
:class:`~switchsurf.PartsSurface` (parts mode).
"""

from .placement import ContactError, rail_height  # noqa: F401
from .results import Contact, ContactScan, FirstTouch  # noqa: F401
from .search import contact_scan, first_touch  # noqa: F401
from .wheel import WheelProfile, read_wheel  # noqa: F401
from .wheelset import RailPair, Wheelset, WheelsetContact, wheelset_contact  # noqa: F401
from .geometry_table import ContactGeometry, SideGeometry, contact_geometry  # noqa: F401
from .conicity import equivalent_conicity  # noqa: F401

__all__ = ["WheelProfile", "read_wheel", "first_touch", "contact_scan", "rail_height", "Contact", "FirstTouch",
           "ContactScan", "ContactError", "Wheelset", "RailPair", "WheelsetContact", "wheelset_contact",
           "contact_geometry", "ContactGeometry", "SideGeometry", "equivalent_conicity"]
