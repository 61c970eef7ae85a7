"""Running surfaces of a switch: one base, two modes.

- :mod:`~switchsurf.surfaces.base` — :class:`RunningSurface`, what both modes
  share: query checking, the ends, ``S_range``, grids, ``locate``, ``height``
  and the global geometry (points, tangents, normals, curvatures) from a
  mode's local evaluation;
- :mod:`~switchsurf.surfaces.thesis` — :class:`SwitchSurface`, the thesis's
  skinning of profile sections z(y) (with its exact kernels in
  :mod:`~switchsurf.surfaces.skinning` and the slow literal reference in
  :mod:`~switchsurf.surfaces.literal`);
- :mod:`~switchsurf.surfaces.parts` — :class:`PartsSurface`, parametric
  slices split into parts, as the CONTACT program builds them.
"""

from .base import RunningSurface, SurfaceGrid
from .parts import PartsSurface, SliceSet
from .thesis import SwitchSurface

__all__ = ["RunningSurface", "SurfaceGrid", "SwitchSurface", "PartsSurface", "SliceSet"]
