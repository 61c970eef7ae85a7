"""Any profile file of the field, read by its extension: :func:`read_profile`."""

from __future__ import annotations

import os

from ._text import ProfileData
from .miniprof import read_ban
from .plain import read_txt
from .simpack import read_prr

__all__ = ["read_profile"]


def read_profile(path, *, scale=None, mirror_y=False, warn=True):
    """Read one profile, choosing the reader by extension.

    ``.prr``/``.prw`` → :func:`read_prr`, ``.ban``/``.whl`` → :func:`read_ban`,
    anything else → :func:`read_txt`. ``scale`` (mm per file unit) applies to
    plain text, and multiplies the result of the other readers when given.
    """
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext in (".prr", ".prw"):
        prof = read_prr(path, mirror_y=mirror_y)
    elif ext in (".ban", ".whl"):
        prof = read_ban(path, mirror_y=mirror_y)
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
