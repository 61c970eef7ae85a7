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
  S = 28 m, beyond the demo sections;
- ``demo_left_rail.csv``: the plain left rail of the turnout, the mirror
  image (y → −y) of the incoming stock rail, one section on the left rail
  curve (``switchsurf.demo.rails`` sweeps it along that curve), so that on
  the approach a centred wheelset stands symmetrically on the two rails;
- ``demo_switch_breakpoints.csv`` (``switchsurf-breakpoints v1``): the
  noise-free breakpoints of every section of ``demo_switch.csv``, one row
  per breakpoint (``section,S,k,y,z,junction``, k = 0 … 3 in increasing y,
  y and z in mm). Written whatever ``--noise`` says: it is the truth a
  segmentation of the noisy variants is measured against.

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
  the thesis's model needs it. The rail curves themselves are placed by
  ``scripts/make_demo_track.py`` by the gauge rule on the incoming stock
  rail: its gauge face, 14 mm below its top, lies at y = +30.534 mm of
  the right rail's frame, and the rail curves 2 × 748.034 mm apart put the
  gauge faces of the two rails 1435 mm apart.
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

Noise-free breakpoints
----------------------
The curvature of the exact profile changes sign where the probe's arc
(z'' > 0) meets a rail (z'' < 0). :func:`true_breakpoints` finds those
points from the same geometry in closed form — the arcs of both heads, the
1:20 flanks, the planed face (a line), the R3 edge rounding (the circle
tangent to face and head) and the probe circle tangent to both rails —
not from the grid and not from a fit of the nodes. Where the probe rests on
a straight piece (the planed face of the blade, S = 11.5 to 21.5 m), z'' is
zero along it and the sign changes across the whole piece; the breakpoint
is then its middle, as :mod:`switchsurf.segments` splits a flat run. The
first and last breakpoint are the section's end nodes. The values agree with
the grid morphology to the grid's 5 µm (a test checks it).
"""

from __future__ import annotations

import argparse
import functools
import math
import pathlib
import sys

import numpy as np

from switchsurf.io.breakpoints import Breakpoints, write_breakpoints
from switchsurf.io.profiles import write_profiles
from switchsurf.profile import ProfileSection
from switchsurf.railhead import head_arcs, rail_head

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
BREAKPOINTS = "demo_switch_breakpoints.csv"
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


@functools.lru_cache(maxsize=None)
def switch_profile(S):
    """Nodes (y, z) in m of the running surface at right-rail S (see the module docstring).

    Computed once per S (the noise-free sections and the breakpoints file
    share them); the arrays are read-only.
    """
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
    y, z = _sample(grid, surface, y_lo, y_hi)
    y.flags.writeable = False
    z.flags.writeable = False
    return y, z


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


# -- Noise-free breakpoints ----------------------------------------------------
#
# The same geometry in closed form: circular arcs and straight lines, no grid.
# The profile's curvature changes sign where the probe's arc (z'' > 0) meets a
# rail (z'' < 0); where it meets a straight piece instead (a flank, the planed
# face of the blade), z'' = 0 along that piece and the breakpoint is its middle.


def _piece_arc(centre, radius, lo, hi, name):
    """A convex arc (material inside) at polar angles lo <= a <= hi (rad, from +y towards +z)."""
    return {"kind": "arc", "c": np.asarray(centre, dtype=float), "r": float(radius),
            "lo": float(lo), "hi": float(hi), "name": name}


def _piece_line(p0, p1, name):
    """A straight piece from p0 to p1, material on the side away from its upward normal."""
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    d = (p1 - p0) / np.hypot(*(p1 - p0))
    n = np.array([-d[1], d[0]])
    return {"kind": "line", "p0": p0, "p1": p1, "d": d, "n": n if n[1] > 0 else -n, "name": name}


def _head_pieces(dy, dz):
    """Pieces of the inclined 60E1 outline with FLANK flanks, shifted by (dy, dz), field side first."""
    phi = -math.atan(INCLINATION)
    c, s = math.cos(phi), math.sin(phi)

    def place(p):
        return np.array([c * p[0] - s * p[1] + dy, s * p[0] + c * p[1] + dz])

    names = ("R300", "R80", "R13")
    right, left = [], []
    for (centre, radius, a0, a1), name in zip(head_arcs("60E1"), names):
        right.append(_piece_arc(place(centre), radius, a1 + phi, a0 + phi, "gauge-side " + name))
        mirrored = np.array([-centre[0], centre[1]])
        left.append(_piece_arc(place(mirrored), radius, math.pi - a0 + phi, math.pi - a1 + phi,
                               "field-side " + name))
    centre, radius, _, a1 = head_arcs("60E1")[-1]
    end = centre + radius * np.array([math.cos(a1), math.sin(a1)])
    down = np.array([1 / 20, -1.0]) / math.hypot(1 / 20, 1.0)
    gauge_flank = _piece_line(place(end), place(end + FLANK * down), "gauge-side flank")
    mirror = np.array([-1.0, 1.0])
    field_flank = _piece_line(place(mirror * (end + FLANK * down)), place(mirror * end), "field-side flank")
    return [field_flank] + left[::-1] + right + [gauge_flank]


def _arc_point(piece, a):
    return piece["c"] + piece["r"] * np.array([math.cos(a), math.sin(a)])


def _foot(piece, p):
    """Nearest point of a piece to p, and whether p lies outside the material there."""
    if piece["kind"] == "arc":
        v = p - piece["c"]
        a = math.atan2(v[1], v[0])
        a += 2 * math.pi * round((0.5 * (piece["lo"] + piece["hi"]) - a) / (2 * math.pi))
        if piece["lo"] <= a <= piece["hi"]:
            return piece["c"] + piece["r"] * v / np.hypot(*v), bool(np.hypot(*v) > piece["r"]), True
        ends = [_arc_point(piece, piece["lo"]), _arc_point(piece, piece["hi"])]
        q = min(ends, key=lambda e: np.hypot(*(p - e)))
        return q, True, False
    t = float(np.dot(p - piece["p0"], piece["d"]))
    length = float(np.hypot(*(piece["p1"] - piece["p0"])))
    inside = 0.0 <= t <= length
    q = piece["p0"] + min(max(t, 0.0), length) * piece["d"]
    return q, bool(np.dot(p - q, piece["n"]) > 0) if inside else True, inside


def _offset_meets(a, b, radius):
    """Points at distance ``radius`` outside both pieces' carrier curves (circle or line)."""
    def as_circle(piece):
        return piece["c"], piece["r"] + radius

    def as_line(piece):
        return piece["p0"] + radius * piece["n"], piece["d"]

    if a["kind"] == "line" and b["kind"] == "arc":
        a, b = b, a
    if a["kind"] == "arc" and b["kind"] == "arc":
        (c1, r1), (c2, r2) = as_circle(a), as_circle(b)
        d = float(np.hypot(*(c2 - c1)))
        if d == 0 or d > r1 + r2 or d < abs(r1 - r2):
            return []
        x = (d * d + r1 * r1 - r2 * r2) / (2 * d)
        h = math.sqrt(max(r1 * r1 - x * x, 0.0))
        e = (c2 - c1) / d
        base = c1 + x * e
        return [base + h * np.array([-e[1], e[0]]), base - h * np.array([-e[1], e[0]])]
    if a["kind"] == "arc":
        (c, r), (p, d) = as_circle(a), as_line(b)
        w = p - c
        bq, cq = float(np.dot(w, d)), float(np.dot(w, w)) - r * r
        disc = bq * bq - cq
        if disc < 0:
            return []
        return [p + t * d for t in (-bq + math.sqrt(disc), -bq - math.sqrt(disc))]
    (p1, d1), (p2, d2) = as_line(a), as_line(b)
    det = d1[0] * (-d2[1]) - d1[1] * (-d2[0])
    if abs(det) < 1e-15:
        return []
    t = ((p2 - p1)[0] * (-d2[1]) - (p2 - p1)[1] * (-d2[0])) / det
    return [p1 + t * d1]


def _z_on(pieces, y):
    """Height of the upper outline at lateral y, and the piece there."""
    for piece in pieces:
        if piece["kind"] == "arc":
            c, r = piece["c"], piece["r"]
            if abs(y - c[0]) <= r:
                a = math.acos((y - c[0]) / r)
                if piece["lo"] <= a <= piece["hi"]:
                    return c[1] + r * math.sin(a), piece
    raise ValueError(f"no arc of the outline above y = {y}")


def _blade_pieces(S):
    """Pieces of the blade after planing and edge rounding, field side first (the cut-away part left out)."""
    head = _head_pieces(0.0, -blade_lowering(S))
    face = -blade_width(S) + 36.0 * MM
    top, piece = _z_on(head, face)
    # The bevel cuts only if it runs below the head just to the field side of the face.
    a = math.acos((face - piece["c"][0]) / piece["r"])
    slope = -1.0 / math.tan(a)                       # dz/dy of the arc at the face
    if slope >= BEVEL:
        return head
    d = np.array([1.0, BEVEL]) / math.hypot(1.0, BEVEL)
    inward = np.array([d[1], -d[0]])                 # from the bevel into the material
    start = next(k for k, q in enumerate(head) if q is piece)
    for k in range(start, len(head)):
        arc = head[k]
        if arc["kind"] != "arc":
            break
        # Edge rounding: radius R_EDGE, tangent to the bevel and inside the arc.
        p = np.array([face, top]) + R_EDGE * inward
        w = p - arc["c"]
        rr = arc["r"] - R_EDGE
        bq, cq = float(np.dot(w, d)), float(np.dot(w, w)) - rr * rr
        for t in (-bq + math.sqrt(max(bq * bq - cq, 0.0)), -bq - math.sqrt(max(bq * bq - cq, 0.0))):
            q = p + t * d
            u = (q - arc["c"]) / rr
            at = math.atan2(u[1], u[0])
            on_bevel = q - R_EDGE * inward
            if arc["lo"] <= at <= arc["hi"] and on_bevel[0] <= face:
                edge_a = math.atan2(inward[1], inward[0]) + math.pi       # towards the bevel from q
                rounding = _piece_arc(q, R_EDGE, at, edge_a, "edge rounding R3")
                bevel = _piece_line(on_bevel - 0.02 * d, on_bevel, "planed face")
                rest = [dict(arc, lo=arc["lo"], hi=at)] + head[k + 1:]
                return [bevel, rounding] + rest
    raise ValueError(f"no edge rounding found at S = {S}")


def _probe(S):
    """Centre of the probe resting on both rails, and its two contacts (piece, point)."""
    stock = _head_pieces(-blade_width(S), 0.0)
    blade = _blade_pieces(S)
    found = []
    for a in stock:
        for b in blade:
            for p in _offset_meets(a, b, R_PROBE):
                fa, out_a, in_a = _foot(a, p)
                fb, out_b, in_b = _foot(b, p)
                if not (in_a and in_b and out_a and out_b):
                    continue
                clear = all(np.hypot(*(p - _foot(q, p)[0])) >= R_PROBE * (1 - 1e-9) for q in stock + blade)
                if clear and not any(np.hypot(*(p - f[0])) < 1e-9 for f in found):
                    found.append((p, a, fa, b, fb))
    if len(found) != 1:
        raise ValueError(f"{len(found)} resting places of the probe at S = {S}")
    return found[0]


def true_breakpoints(S):
    """Interior breakpoints of the exact profile at S: ((y, z) in m, what meets there), increasing y."""
    _, stock_piece, t1, blade_piece, t2 = _probe(S)
    out = []
    if stock_piece["kind"] == "arc":
        out.append((t1, f"stock rail {stock_piece['name']} | probe arc"))
    else:  # the probe rests on the stock rail's flank: z'' = 0 from the R13 corner down to it
        flat = float(np.hypot(*(t1 - stock_piece["p0"])))
        out.append((0.5 * (stock_piece["p0"] + t1),
                    f"middle of the stock rail's {stock_piece['name']} ({flat / MM:.2f} mm straight)"))
    if blade_piece["kind"] == "arc":
        out.append((t2, f"probe arc | blade {blade_piece['name']}"))
    else:  # on the planed face: z'' = 0 from the contact up to the edge rounding
        flat = float(np.hypot(*(blade_piece["p1"] - t2)))
        out.append((0.5 * (t2 + blade_piece["p1"]),
                    f"middle of the blade's {blade_piece['name']} ({flat / MM:.2f} mm straight)"))
    return out


def _noisy(z, sigma, rng):
    return z + sigma * rng.standard_normal(z.shape) if sigma > 0 else z


def _rounded(v):
    """Round to 0.1 µm, as the double the file's mm text reads back as.

    The files then do not depend on the last bits of the arithmetic, and
    hold short decimals.
    """
    return np.array([float(f"{x / MM:.4f}e-3") + 0.0 for x in np.asarray(v, dtype=float)])


def mirrored(section, label):
    """The section's mirror image y → −y on the left rail curve (nodes in increasing y again)."""
    return ProfileSection(section.S, -section.y[::-1] + 0.0, section.z[::-1], curve="left", label=label)


def build(noise=0.0, seed=0):
    """The three lists of sections (switch, incoming, outgoing), all on the right rail."""
    rng = np.random.default_rng(seed)
    sigma = noise * MM

    def section(label, S, yz):
        y, z = yz
        return ProfileSection(S, _rounded(y), _rounded(_noisy(z, sigma, rng)), curve="right", label=label)

    switch = [section(k + 1, S, switch_profile(S)) for k, S in enumerate(S_SECTIONS)]
    incoming = [section(0, S_INCOMING, single_rail(-blade_width(S_INCOMING)))]
    outgoing = [section(len(S_SECTIONS) + 1, S_OUTGOING, single_rail(0.0))]
    return switch, incoming, outgoing


def true_breakpoint_sets(switch):
    """The :class:`~switchsurf.io.breakpoints.Breakpoints` of every section, y and z in m.

    ``switch`` are the noise-free demo sections (their end nodes are the
    breakpoints k = 0 and 3); the interior ones come from
    :func:`true_breakpoints`, rounded to 0.1 µm like the nodes.
    """
    out = []
    for sec in switch:
        ends = [((sec.y[0], sec.z[0]), "first node"), ((sec.y[-1], sec.z[-1]), "last node")]
        inner = [(tuple(_rounded(p)), what) for p, what in true_breakpoints(sec.S)]
        pts = [ends[0]] + inner + [ends[1]]
        out.append(Breakpoints(sec.label, sec.S, np.array([float(p[0]) for p, _ in pts]),
                               np.array([float(p[1]) for p, _ in pts]), tuple(w for _, w in pts)))
    return out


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
                             ("demo_outgoing.csv", outgoing, "outgoing profile: the blade at full height, 1:40"),
                             ("demo_left_rail.csv", [mirrored(incoming[0], 0)],
                              "the plain left rail: the mirror image of the incoming stock rail, 60E1 1:40")):
        write_profiles(args.out / name, secs, units=units, comments=[what] + note)
    clean = switch if args.noise == 0 else build()[0]
    write_breakpoints(args.out / BREAKPOINTS, true_breakpoint_sets(clean), curve="right", units=units,
                      comments=["noise-free breakpoints of demo_switch.csv: where the curvature of the exact "
                          "profile changes sign (pattern -1 +1 -1)",
                          "k = 0 ... 3 in increasing y; 0 and 3 are the first and last node; a straight "
                          "piece between opposite curvatures is split at its middle",
                          "generated by scripts/make_demo_switch.py from the closed-form geometry "
                          "(arcs and lines; no fit of the data)"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
