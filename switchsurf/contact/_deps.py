"""The contact package's imports of switchsurf modules that are not its public face.

The package meets the surfaces only through their public methods (``height``,
``locate``, ``local_point``, ``segment_boundaries``, ``S_range``, ...), and
the rest of switchsurf only here, so that a module that moves is repointed
in this one file.
"""

from ..errors import DataFormatError, DomainError, ProfileError, SwitchSurfError, SwitchSurfWarning  # noqa: F401
from ..io.contact import read_profile  # noqa: F401
from ..rotation import Rx, Rz  # noqa: F401
from ..slices import clean_profile  # noqa: F401
