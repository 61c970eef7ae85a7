"""switchsurf: running surfaces of railway switches and crossings.

Builds the surface of a switch by skinning measured cross-sections placed
along a track curve, as in I. Mokhtarian, "A computational model for switch
surfaces", M.S. thesis, Northern Illinois University, 2015; and goes beyond
it for measured switch-and-crossing data. Lengths in metres, angles in radians.

The package is layered, imports going one way only: the core (rotations,
track curves, splines, profile sections, segments, rail heads) →
:mod:`switchsurf.surfaces` → :mod:`switchsurf.io` and :mod:`switchsurf.export`
→ :mod:`switchsurf.course` → :mod:`switchsurf.cli`. This module gathers the
public names of all of them.
"""

from .errors import (ConsistencyWarning, DataFormatError, DomainError, ProfileError, SegmentationError,
                     SurfaceError, SwitchSurfError, SwitchSurfWarning, TrackError)
from .splines import SPLINE_KINDS, make_spline
from .rotation import Rx, Ry, Rz, rotation_matrix, rotation_matrix_partials, angles_from_matrix
from .track import Track, TrackCurve, TrackDiagnostics
from .profile import ProfileSection, ProfileSpline
from .rules import Breakpoints, CurvatureSign, Pattern
from .segments import check_segment_counts, segment_profile, sign_changes
from .railhead import rail_head
from .surfaces import RunningSurface, SurfaceGrid, SwitchSurface, PartsSurface, SliceSet
from .io.track import read_track, write_track
from .io.profiles import read_profiles, write_profiles
from .io.simpack import read_prr, write_prr
from .io.miniprof import read_ban
from .io.plain import read_txt
from .io.profile_files import read_profile as read_contact_profile
from .io.slcs import read_slcs, write_slcs, read_slices, write_slices, surface_from_slices
from .export import surface_mesh, write_mesh, write_obj, write_vtk, write_csv
from .contact import WheelProfile, read_wheel, first_touch, contact_scan, ContactError
from .contact import Wheelset, RailPair, wheelset_contact, contact_geometry, equivalent_conicity
from .course import demo  # ss.demo.load(): the bundled demo switch (no plotting is imported)

__all__ = [
    # errors
    "SwitchSurfError", "DataFormatError", "TrackError", "ProfileError", "SegmentationError", "SurfaceError",
    "DomainError", "SwitchSurfWarning", "ConsistencyWarning",
    # core
    "SPLINE_KINDS", "make_spline", "Rx", "Ry", "Rz", "rotation_matrix", "rotation_matrix_partials",
    "angles_from_matrix", "Track", "TrackCurve", "TrackDiagnostics", "ProfileSection", "ProfileSpline",
    "CurvatureSign", "Pattern", "Breakpoints", "check_segment_counts",
    "segment_profile", "sign_changes", "rail_head",
    # surfaces
    "RunningSurface", "SurfaceGrid", "SwitchSurface", "PartsSurface", "SliceSet",
    # io and export
    "read_track", "write_track", "read_profiles", "write_profiles", "read_prr", "write_prr", "read_ban",
    "read_txt", "read_contact_profile", "read_slcs", "write_slcs", "read_slices", "write_slices",
    "surface_from_slices", "surface_mesh", "write_mesh", "write_obj", "write_vtk", "write_csv",
    # wheel-rail contact
    "WheelProfile", "read_wheel", "first_touch", "contact_scan", "ContactError",
    "Wheelset", "RailPair", "wheelset_contact", "contact_geometry", "equivalent_conicity",
    # the course's demo data
    "demo",
]

__version__ = "0.1.0"
