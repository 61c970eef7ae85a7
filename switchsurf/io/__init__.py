"""Readers and writers, one module per format; reading and cleaning live here.

switchsurf's native text formats:

- :mod:`~switchsurf.io.track` — track files (``switchsurf-track v1``);
- :mod:`~switchsurf.io.profiles` — profile sections (``switchsurf-profiles v1``);
- :mod:`~switchsurf.io.scan` — contact scans as CSV, one row per wheel position.

The field's formats (data in CONTACT's frame: mm, y to the right, z down):

- :mod:`~switchsurf.io.slcs` — CONTACT slices files, and slice sets;
- :mod:`~switchsurf.io.simpack` — SIMPACK ``.prr``/``.prw``;
- :mod:`~switchsurf.io.miniprof` — MiniProf ``.ban``/``.whl``;
- :mod:`~switchsurf.io.plain` — two plain columns;
- :mod:`~switchsurf.io.profile_files` — any of the three profile formats by extension;
- :mod:`~switchsurf.io.wheels` — wheel profiles in any of them, turned into the track frame;
- :mod:`~switchsurf.io.clean` — the checks and repairs of a measured profile;
- :mod:`~switchsurf.io.orientation` — which way up a measured profile is (CONTACT's rule), its mirrors
  and its smoothing, for every reader above.
"""

from . import slcs  # noqa: F401  registers the slices reader of SwitchSurface.from_slices
