"""Any profile file of the field, read by its extension: :func:`read_profile`."""

from __future__ import annotations

import os

from ._text import ProfileData
from .miniprof import read_ban
from .plain import read_txt
from .simpack import read_prr

__all__ = ["read_profile"]

#: Reader of each extension that has a format of its own (SIMPACK, MiniProf), in mm;
#: a file of any other extension is plain text (:func:`read_txt`), its unit guessed.
FORMAT_READERS = {".prr": read_prr, ".prw": read_prr, ".ban": read_ban, ".whl": read_ban}


def read_profile(path, *, scale=None, mirror_y=False, warn=True):
    """Read one profile, choosing the reader by extension.

    ``.prr``/``.prw`` → :func:`read_prr`, ``.ban``/``.whl`` → :func:`read_ban`,
    anything else → :func:`read_txt`. ``scale`` (mm per file unit) applies to
    plain text, and multiplies the result of the other readers when given.
    """
    reader = FORMAT_READERS.get(os.path.splitext(os.fspath(path))[1].lower())
    if reader is not None:
        prof = reader(path, mirror_y=mirror_y)
    else:
        prof = read_txt(path, scale=scale, warn=warn)
        if mirror_y:
            prof = ProfileData(y=-prof.y, z=prof.z, lines=prof.lines, path=prof.path, scale=prof.scale)
        return prof
    if scale is not None:
        prof = ProfileData(y=prof.y * scale, z=prof.z * scale, lines=prof.lines, path=prof.path,
                           header=prof.header, weights=prof.weights, scale=prof.scale * scale,
                           flags=prof.flags)
    return prof
