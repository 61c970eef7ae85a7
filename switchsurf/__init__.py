"""switchsurf: running surfaces of railway switches and crossings.

Builds the surface of a switch by skinning measured cross-sections placed
along a track curve, as in I. Mokhtarian, "A computational model for switch
surfaces", M.S. thesis, Northern Illinois University, 2015; and goes beyond
it for measured switch-and-crossing data. Lengths in metres, angles in radians.
"""

from .errors import *  # noqa: F401,F403
from .splines import SPLINE_KINDS, make_spline  # noqa: F401
from .rotation import Rx, Ry, Rz, rotation_matrix, rotation_matrix_partials, angles_from_matrix  # noqa: F401
from .track import Track, TrackCurve, TrackDiagnostics  # noqa: F401
from .io.track import read_track, write_track  # noqa: F401
from .profile import ProfileSection  # noqa: F401
from .segments import check_segment_counts, segment_profile, sign_changes  # noqa: F401
from .railhead import rail_head  # noqa: F401
from .io.profiles import read_profiles, write_profiles  # noqa: F401
from .surface import SwitchSurface  # noqa: F401
from .export import surface_mesh, write_mesh, write_obj, write_vtk, write_csv  # noqa: F401
from .io.contact import read_slcs, read_prr, read_ban, read_txt, read_profile as read_contact_profile  # noqa: F401
from .io.contact import write_slcs, write_prr  # noqa: F401
from .slices import SliceSet, read_slices  # noqa: F401
from .parts import PartsSurface  # noqa: F401
from .contact import WheelProfile, read_wheel, first_touch, contact_scan, ContactError  # noqa: F401
from . import demo  # noqa: F401  (ss.demo.load(): the bundled demo switch)

__version__ = "0.1.0"
