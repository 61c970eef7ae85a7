"""Wheel–rail contact: where a wheel of revolution first touches a running surface.

- :mod:`~switchsurf.contact.wheel` — wheel profiles (:class:`WheelProfile`,
  :func:`read_wheel`) in the track frame's orientation.
"""

from .wheel import WheelProfile, read_wheel  # noqa: F401

__all__ = ["WheelProfile", "read_wheel"]
