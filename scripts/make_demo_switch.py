"""Generate switchsurf's demo switch profiles in ``switchsurf/data/``.

Run ``python scripts/make_demo_switch.py`` (``--out DIR`` to write
elsewhere, ``--noise MM --seed N`` for a noisy variant). Rerunning
reproduces the files byte for byte: everything is computed from closed forms
on fixed grids, and node values are rounded to 0.1 µm before writing.

Files (native ``switchsurf-profiles`` format, right rail, y and z in mm):

- ``demo_switch.csv``: nine sections of the switch at right-rail
  S = 3.0 … 26.0 m: the first at the blade's toe (S = 3 m, where the tip is
  thin and low), the others over the zone where the blade rises;
- ``demo_incoming.csv``: the stock rail alone at S = 2 m, before the toe,
  at the lateral place y = −5 mm where the sections continue it;
- ``demo_outgoing.csv``: the blade alone at full height and width at
  S = 28 m, beyond the demo sections.

What the numbers are based on
-----------------------------
General, published practice for switches built from 60E1 rails, not one
manufacturer's drawing; the values are illustrative and chosen to be typical.

- Both rails are 60E1 heads (built by :func:`switchsurf.rail_head` from the
  EN 13674-1 arcs) inclined 1:40 towards the track centre, as rails usually
  are laid in European track and in inclined switch designs.
- The switch blade is machined from a full rail: near the toe its field side
  is planed away so that it fits against the stock rail, leaving a thin blade
  whose top is lowered below the stock rail's crown, so that wheels stay on
  the stock rail there; further along, the planed width shrinks and the
  blade rises until it has its full 72 mm head at full height and carries
  the wheels alone.
- Lateral layout: y is measured in the frame of the right rail curve, which
  here follows the blade's gauge face (the running edge the wheels follow
  after the switch). The blade's crown is at y = 0 when unplaned; the stock
  rail's crown is at y = −w(S), so the visible blade head width is w(S).
  w(S) = 5 mm + x²/(2 R_b), x = S − 3 m (toe at S = 3 m, where the blade tip
  has been cut at 5 mm width), R_b = 4000 m: the offset between a straight
  stock rail and a blade of radius R_b, the geometry of a long, gently
  curved switch blade. It grows from 5.1 mm at S = 4 m to 71 mm at 26 m.
  The plan geometry of a turnout is not modelled (stock rail and blade both
  follow the rail curve here; only the cross-section changes), exactly as
  the thesis's model needs it.
- Height: the blade crown is lowered by D(S) = 6 mm·(1 − x/19 m)² below the
  stock rail crown for x < 19 m and is at full height beyond, where its head
  is about 50 mm wide; blades typically reach full height, and take over the
  wheel, at head widths of that order. The top of the visible blade rises
  by about 12 mm over the demo (from −12.2 mm at S = 4 m, where only its
  narrow gauge-side corner shows, to the stock rail's height).
- The blade's planed field-side edge is rounded with radius 3 mm (machined
  edges are radiused, not sharp).
- Measurement: the running surface is what a contact probe of radius 3 mm
  traced from above would record — the upper envelope of both rails, with
  the narrow gap between them bridged by an arc of the probe's radius. It is
  sampled every 0.5 mm of arc length (as profile-measuring devices sample),
  over both heads from the stock rail's field-side R13 corner to the
  blade's gauge-side one; optional Gaussian noise of ``--noise`` mm in z,
  seeded (off in the shipped files).

Morphology on a grid: the envelope is evaluated on a 5 µm grid in y, the
probe's closing (and the rounding of the blade edge, an opening) computed by
the max/min over disc offsets; the resulting sample points lie on the true
curves to well below 0.01 µm.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

from switchsurf.io.profiles import write_profiles
from switchsurf.profile import ProfileSection
from switchsurf.railhead import rail_head

DATA = pathlib.Path(__file__).resolve().parents[1] / "switchsurf" / "data"

MM = 1e-3
INCLINATION = 1 / 40
S_TOE = 3.0                # m
W_TOE = 5.0 * MM           # visible blade width where the tip is cut
R_BLADE = 4000.0           # m, radius giving the lateral growth
LOWER_TOE = 6.0 * MM       # blade lowering at the toe
X_FULL_HEIGHT = 19.0       # m after the toe
R_EDGE = 3.0 * MM          # rounding of the planed field-side edge
BEVEL = 1.0                # slope of the planed field side (45°)
R_PROBE = 3.0 * MM         # measuring probe radius
GRID = 5e-6                # m
SPACING = 0.5 * MM         # sampling along the arc
FLANK = 12.0 * MM          # flank kept below each R13 corner (hidden parts)
BIG_DROP = 1.0             # m: "no material here"

S_SECTIONS = (S_TOE, 4.0, 6.5, 9.0, 11.5, 14.5, 17.5, 21.5, 26.0)   # the toe first
S_INCOMING, S_OUTGOING = 2.0, 28.0


def blade_width(S):
    """Visible blade head width w(S) (m), capped at the full 72 mm head."""
    x = max(S - S_TOE, 0.0)
    return min(W_TOE + x * x / (2 * R_BLADE), 72.0 * MM)


def blade_lowering(S):
    """Depth of the blade crown below the stock-rail crown (m), >= 0."""
    x = max(S - S_TOE, 0.0)
    return LOWER_TOE * (1 - x / X_FULL_HEIGHT) ** 2 if x < X_FULL_HEIGHT else 0.0


def _head_on_grid(grid, dy, dz):
    """Inclined 60E1 outline (with flanks) shifted by (dy, dz), as z on the grid; −BIG outside."""
    y, z = rail_head("60E1", INCLINATION, "right", spacing=GRID / 4, flank=FLANK)
    y, z = y + dy, z + dz
    out = np.interp(grid, y, z, left=-BIG_DROP, right=-BIG_DROP)
    return out, (y, z)


def _disc_offsets(radius):
    n = int(round(radius / GRID))
    u = np.arange(-n, n + 1)
    return u, np.sqrt(np.maximum(radius * radius - (u * GRID) ** 2, 0.0))


def _dilate(f, radius, sign):
    """max (sign=+1) or min (sign=−1) over the disc of f(y+u) + sign·sqrt(r² − u²)."""
    u, h = _disc_offsets(radius)
    out = np.full(f.shape, -np.inf if sign > 0 else np.inf)
    pad = u[-1]
    fill = -BIG_DROP * 10 if sign > 0 else BIG_DROP * 10
    fp = np.concatenate([np.full(pad, fill), f, np.full(pad, fill)])
    for k, hk in zip(u, h):
        shifted = fp[pad + k: pad + k + f.size] + sign * hk
        out = np.maximum(out, shifted) if sign > 0 else np.minimum(out, shifted)
    return out


def closing(f, radius):
    """Surface traced by the lowest point of a disc rolled over f from above."""
    return _dilate(_dilate(f, radius, +1), radius, -1)


def opening(f, radius):
    """f with every convex corner sharper than the disc rounded to its radius."""
    return _dilate(_dilate(f, radius, -1), radius, +1)


def _sample(grid, f, y_lo, y_hi):
    """Nodes every SPACING of arc length of the curve (grid, f) between y_lo and y_hi."""
    m = (grid >= y_lo) & (grid <= y_hi)
    gy, gz = grid[m], f[m]
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(gy), np.diff(gz)))])
    n = max(4, int(round(s[-1] / SPACING)))
    t = np.linspace(0.0, s[-1], n + 1)
    return np.interp(t, s, gy), np.interp(t, s, gz)


def switch_profile(S):
    """Nodes (y, z) in m of the running surface at right-rail S (see the module docstring)."""
    w = blade_width(S)
    lower = blade_lowering(S)
    y_stock = -w
    grid = np.arange(round((y_stock - 0.05) / GRID), round(0.05 / GRID) + 1) * GRID
    stock, (sy, sz) = _head_on_grid(grid, y_stock, 0.0)
    blade, (by, bz) = _head_on_grid(grid, 0.0, -lower)
    # Planed field side: a 45° bevel through the blade's top at the stock
    # rail's half-width line, so the blade tucks under the stock rail's head.
    face = y_stock + 36.0 * MM
    top = float(np.interp(face, grid, blade))
    blade = np.where(grid < face, np.minimum(blade, top + BEVEL * (grid - face)), blade)
    blade = opening(blade, R_EDGE)
    surface = closing(np.maximum(stock, blade), R_PROBE)
    # From the stock rail's field-side R13 end to the blade's gauge-side one.
    y_lo = _r13_end(sy, sz, field=True)
    y_hi = _r13_end(by, bz, field=False)
    return _sample(grid, surface, y_lo, y_hi)


def _r13_end(y, z, field):
    """y of the end of the R13 corner on one side of an outline built with FLANK."""
    # The outline is symmetric in arc length; the flank is the first/last FLANK of it.
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    target = FLANK if field else s[-1] - FLANK
    return float(np.interp(target, s, y))


def single_rail(y_crown):
    """Nodes of one inclined 60E1 head with its crown at lateral ``y_crown`` (m).

    The incoming stock rail sits where the sections put it, y = −w(S) (w is
    W_TOE before the toe), so the switch sections continue the plain rail;
    the outgoing blade at full width sits at y = 0.
    """
    y, z = rail_head("60E1", INCLINATION, "right", spacing=SPACING)
    return y + y_crown, z


def _noisy(z, sigma, rng):
    return z + sigma * rng.standard_normal(z.shape) if sigma > 0 else z


def _rounded(v):
    """Round to 0.1 µm, as the double the file's mm text reads back as.

    The files then do not depend on the last bits of the arithmetic, and
    hold short decimals.
    """
    return np.array([float(f"{x / MM:.4f}e-3") + 0.0 for x in np.asarray(v, dtype=float)])


def build(noise=0.0, seed=0):
    """The three lists of sections (switch, incoming, outgoing)."""
    rng = np.random.default_rng(seed)
    sigma = noise * MM

    def section(label, S, yz):
        y, z = yz
        return ProfileSection(S, _rounded(y), _rounded(_noisy(z, sigma, rng)), curve="right", label=label)

    switch = [section(k + 1, S, switch_profile(S)) for k, S in enumerate(S_SECTIONS)]
    incoming = [section(0, S_INCOMING, single_rail(-blade_width(S_INCOMING)))]
    outgoing = [section(len(S_SECTIONS) + 1, S_OUTGOING, single_rail(0.0))]
    return switch, incoming, outgoing


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=DATA, help="output directory")
    parser.add_argument("--noise", type=float, default=0.0, help="standard deviation of z noise (mm)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    switch, incoming, outgoing = build(args.noise, args.seed)
    note = [f"generated by scripts/make_demo_switch.py (noise {args.noise:g} mm, seed {args.seed}); "
            "see its docstring for what the numbers are based on"]
    units = {"S": "m", "y": "mm", "z": "mm"}
    for name, secs, what in (("demo_switch.csv", switch, "60E1 switch blade beside a 60E1 stock rail, 1:40"),
                             ("demo_incoming.csv", incoming, "incoming profile: the 60E1 stock rail alone, 1:40"),
                             ("demo_outgoing.csv", outgoing, "outgoing profile: the blade at full height, 1:40")):
        write_profiles(args.out / name, secs, units=units, comments=[what] + note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
