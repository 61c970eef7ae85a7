"""The wheelset on a pair of rails (switchsurf.contact.wheelset, geometry_table) against independent truth.

- Closed form: conical wheels (tread slope t = tan γ) on circular rail heads
  (radius ρ), prismatic, zero yaw. The problem is planar and exact: each
  wheel's lowest generator is a straight line, rolled with the axle, and it
  must be tangent to its rail's circle (derivation in ``cone_on_circles``).
  dz, roll and Δr to 1e-9, in both surface modes, on straight track and on
  the same rails carried by a curved, canted Track (``RailPair.from_track``).
- At the solved pose each wheel's own ``first_touch`` lifts it by the same dz.
- Symmetry: a symmetric wheelset on a symmetric track has Δr(0) = 0,
  Δr(−y) = −Δr(y), roll(−y) = −roll(y), dz(−y) = dz(y) — which also holds the
  left rail's frame (mirrored, side="left") to the right one's.
- The Manchester contact benchmark (S1002 on UIC60 1:40, gauge 1435 mm, FBDIST
  1360 mm, FBPOS −70 mm): the wheelset roll of each case of CONTACT's
  ``examples/mbench_a22_left.inp`` (eve70a/CONTACT, commit 424e4e6, the ROLL
  column of each case's "S, Y, FZ, ROLL, YAW, PITCH" line, lateral displacement
  Y = 0 : 0.5 : 10 mm with yaw 0 : 1.2 : 24 mrad), and the flange contact
  beginning between Y = 6.0 and 6.5 mm as there.
- contact_geometry: equal to wheelset_contact position by position, the same
  whatever the chunks and with a ProcessPoolExecutor (and a dask LocalCluster
  where dask is installed), its CSV read back equal.
- Bad input: sides, a y off the rail (naming the range), flange-back position.
"""

import math
import warnings
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from scipy import optimize

import switchsurf as ss
from switchsurf.contact import ContactError, WheelProfile
from switchsurf.contact.wheelset import gauge_point
from switchsurf.io.simpack import read_prr

from contact_data import SHARED, contact_dir

R0 = 0.46                    # nominal wheel radius (m), CONTACT's NOMRAD = 460 mm
S_SLICES = np.linspace(0.0, 3.0, 4)


# ===================================================================== rails and wheels


def circle_head(rho, half_width=0.035, h=0.25e-3):
    """A circular rail head z = sqrt(ρ² − y²) − ρ (top at the origin), nodes every h, y increasing."""
    y = np.arange(-half_width, half_width + h / 2, h)
    return y, np.sqrt(rho ** 2 - y ** 2) - rho


def parts_rail(y, z, side, S=S_SLICES, curve=None):
    """Parts mode: the profile at every S (points from the track-centre side), prismatic."""
    order = slice(None, None, -1) if side == "right" else slice(None)
    p = np.stack([y[order], z[order]], axis=1)
    return ss.PartsSurface(ss.SliceSet.from_arrays(S, [p] * len(S), side=side), curve=curve)


def thesis_rail(y, z, side, S=S_SLICES):
    """Thesis mode: ProfileSections on a straight TrackCurve named after the side."""
    Sc = np.linspace(S[0], S[-1], 11)
    zero = np.zeros_like(Sc)
    curve = ss.TrackCurve(Sc, Sc, zero, zero, zero, zero, zero, name=side)
    return ss.SwitchSurface(curve, [ss.ProfileSection(float(s), y, z, curve=side) for s in S])


BUILDERS = {"parts": parts_rail, "thesis": thesis_rail}


def cone_wheels(t, half_width=0.06):
    """(left, right) cones, radius growing towards the flange (gauge) side: r = R0 + t·(distance inwards)."""
    y = np.linspace(-half_width, half_width, 121)
    right = WheelProfile(y, -t * y, nominal_radius=R0, side="right")        # gauge side at +y_w
    left = WheelProfile(y, t * y, nominal_radius=R0, side="left")           # gauge side at −y_w
    return left, right


def cone_on_circles(t, rho, b, g, y):
    """The exact rest of a cone wheelset on two circular heads: (dz, roll, Δr, y_contact_left, y_contact_right).

    In the wheelset's body frame (u along the axle from the centre, w up) the
    right wheel's lowest generator is w = −(R0 + t·(u + b)) (r = R0 + t·y_w,
    y_w = u + b), the left's w = −(R0 − t·(u − b)). Written m·u + w + k' = 0
    with m = ±t, k' = R0 + t·b, its unit normal n = (m, 1)/q, q = sqrt(1 + t²).
    Rolled by θ and placed at T = (y, R0 + dz), the line is N·(p − T) = −k'/q
    with N = R(θ)·n. Tangent to the circle of centre O (ρ below the rail's
    profile origin, at y = ∓g) from above: N·(O − T) = −ρ − k'/q, which is
    linear in dz:

        dz_side(θ) = [N_y (O_y − y) − N_z (ρ + R0) + ρ + k'/q] / N_z.

    The wheelset rests at the θ where dz_left = dz_right (brentq to 1e-15).
    The contact is O + ρN; its body coordinate u gives y_w and r.
    """
    q = math.hypot(1.0, t)
    k = (R0 + t * b) / q

    def normal(m, th):
        n = np.array([m, 1.0]) / q
        return np.array([n[0] * math.cos(th) - n[1] * math.sin(th), n[0] * math.sin(th) + n[1] * math.cos(th)])

    def lift(m, Oy, th):
        N = normal(m, th)
        return (N[0] * (Oy - y) - N[1] * (rho + R0) + rho + k) / N[1]

    def f(th):
        return lift(-t, g, th) - lift(t, -g, th)

    th = optimize.brentq(f, -0.05, 0.05, xtol=1e-16, rtol=4 * np.finfo(float).eps)
    dz = lift(t, -g, th)
    T = np.array([y, R0 + dz])
    radii, ys = [], []
    for m, Oy, sign in ((-t, g, -1.0), (t, -g, 1.0)):          # left, right
        N = normal(m, th)
        P = np.array([Oy, -rho]) + rho * N
        d = P - T
        u = d[0] * math.cos(th) + d[1] * math.sin(th)           # R(θ)ᵀ·d, first component
        yw = u + sign * b                                       # right: y_w = u + b; left: y_w = u − b
        radii.append(R0 + t * yw if sign > 0 else R0 - t * yw)
        ys.append(P[0] - Oy)                                    # in the rail's own frame
    return dz, th, radii[0] - radii[1], ys[0], ys[1]


# ===================================================================== closed form


@pytest.mark.parametrize("mode", sorted(BUILDERS))
@pytest.mark.parametrize("y", [0.0, 0.002, -0.0035])
def test_cones_on_circular_heads_closed_form(mode, y):
    t, rho, b, g = 1 / 20, 0.3, 0.7525, 0.75
    heads = circle_head(rho)
    rails = ss.RailPair(BUILDERS[mode](*heads, "left"), BUILDERS[mode](*heads, "right"), 2 * g)
    ws = ss.Wheelset(*cone_wheels(t), spacing=2 * b)
    got = ss.wheelset_contact(rails, ws, 1.5, y=y)
    dz, roll, dr, yl, yr = cone_on_circles(t, rho, b, g, y)
    assert abs(got.dz - dz) < 1e-9 and abs(got.roll - roll) < 1e-9 and abs(got.delta_r - dr) < 1e-9, \
        (got.dz - dz, got.roll - roll, got.delta_r - dr)
    assert abs(got.left.contacts[0].y - yl) < 1e-6 and abs(got.right.contacts[0].y - yr) < 1e-6
    if y:
        assert abs(roll) > 1e-5                              # the case is not trivially level


def curved_track(radius, cant, g, length=40.0, n=81):
    """A left-hand circular curve of the given radius, banked by ``cant``, with its rails' curves offset by ±g
    in the canted plane (so that every rail frame is the centre line's frame, moved)."""
    def arc(Rc, S, dz):
        a = S / Rc
        return Rc * np.sin(a), radius - Rc * np.cos(a), np.full(S.shape, dz), a

    S = np.linspace(0.0, length, n)
    curves = {}
    for name, off in (("center", 0.0), ("left", g), ("right", -g)):
        Rc = radius - off * math.cos(cant)
        Sc = S * Rc / radius                     # arc length of the offset curve
        X, Y, Z, psi = arc(Rc, Sc, off * math.sin(cant))
        CH = np.full(S.shape, 1.0 / Rc)
        curves[name] = ss.TrackCurve(Sc, X, Y, Z, np.full(S.shape, cant), np.zeros_like(S), psi, CH, name=name)
    return ss.Track(**curves)


@pytest.mark.parametrize("cant", [0.0, 0.1])
def test_cones_on_circular_heads_on_a_curved_canted_track(cant):
    """The same rails on a 300 m curve's rail lines: the rest is the straight-track closed form (the frames move
    with the track; the search treats each rail frame as Cartesian over the contact's few mm)."""
    t, rho, b, g = 1 / 20, 0.3, 0.7525, 0.75
    track = curved_track(300.0, cant, g)
    heads = circle_head(rho)
    S_l = np.linspace(2.0, 35.0, 12)
    left = parts_rail(*heads, "left", S=S_l * (300 - g * math.cos(cant)) / 300, curve=track.left)
    right = parts_rail(*heads, "right", S=S_l * (300 + g * math.cos(cant)) / 300, curve=track.right)
    rails = ss.RailPair.from_track(track, left, right)
    assert abs(rails.spacing - 2 * g) < 1e-9 and abs(rails.offset) < 1e-9
    ws = ss.Wheelset(*cone_wheels(t), spacing=2 * b)
    for y in (0.0, -0.003):
        got = ss.wheelset_contact(rails, ws, 20.0, y=y)
        dz, roll, dr, _, _ = cone_on_circles(t, rho, b, g, y)
        assert abs(got.dz - dz) < 1e-8 and abs(got.roll - roll) < 1e-8 and abs(got.delta_r - dr) < 1e-8


def test_each_wheels_first_touch_lifts_it_by_the_same_dz():
    """first_touch of each wheel on its rail at the solved pose, placed by the conventions of DESIGN §3."""
    rails, ws = mbench()
    for y in (0.0, -0.004, 0.0065):
        g = ss.wheelset_contact(rails, ws, 1.5, y=y, yaw=0.002)
        b = ws.half
        gl, gr = rails.offset + rails.spacing / 2, -(rails.offset - rails.spacing / 2)
        tl = ss.first_touch(rails.left, ws.left, 1.5, y + b - gl, roll=g.roll, yaw=0.002, pivot_y=-b)
        tr = ss.first_touch(rails.right, ws.right, 1.5, y - b + gr, roll=g.roll, yaw=0.002, pivot_y=b)
        assert abs(tl.dz - g.dz) < 1e-10 and abs(tr.dz - g.dz) < 1e-10
        assert tl.contacts[0] == g.left.contacts[0] and tr.contacts[0] == g.right.contacts[0]


# ===================================================================== the Manchester benchmark


def mbench_rail(side):
    """UIC60 1:40 of the benchmark (MBench_UIC60_v3.prr, CONTACT's frame) as a prismatic parts surface."""
    p = read_prr(contact_dir() / "MBench_UIC60_v3.prr")
    sy = -1.0 if side == "right" else 1.0
    y, z = sy * p.y / 1000.0, -p.z / 1000.0
    order = np.argsort(-y if side == "right" else y)         # from the track-centre side
    prof = np.stack([y[order], z[order]], axis=1)
    return ss.PartsSurface(ss.SliceSet.from_arrays(S_SLICES, [prof] * len(S_SLICES), side=side))


def mbench():
    """The benchmark's wheelset and track: gauge 1435 mm at 14 mm (GAUGHT, GAUGWD), FBDIST 1360, FBPOS −70 mm."""
    prw = contact_dir() / "MBench_S1002_v3.prw"
    ws = ss.Wheelset.by_flange_back(ss.read_wheel(prw, side="left"), ss.read_wheel(prw, side="right"),
                                    distance=1.360, position=-0.070)
    return ss.RailPair.by_gauge(mbench_rail("left"), mbench_rail("right"), gauge=1.435, depth=0.014), ws


#: Wheelset roll (rad) of CONTACT's examples/mbench_a22_left.inp (eve70a/CONTACT, commit 424e4e6), cases 1..21,
#: the ROLL column of each case's "S, Y, FZ, ROLL, YAW, PITCH" line; Y = 0.5·(k − 1) mm, YAW = 1.2·(k − 1) mrad
#: in CONTACT's frame (y to the right, yaw about z down), so here y = −Y and yaw = −YAW; roll positive lifts
#: the left wheel in both.
MBENCH_ROLL = [0.0, -0.00002304, -0.00005049, -0.00008103, -0.00011280, -0.00014570, -0.00018030, -0.00021680,
               -0.00025570, -0.00029770, -0.00035540, -0.00047770, -0.00062720, -0.00437600, -0.00639300,
               -0.00764200, -0.00860600, -0.00940800, -0.01010113, -0.01071386, -0.01126431]


def test_manchester_benchmark_roll():
    """The solved roll against the benchmark's, case by case.

    On the tread (Y <= 6 mm) they agree to 7 µrad — 5 µm of height between
    wheels 1.5 m apart: the benchmark's rolls were computed by its own rigid
    geometry from the same point data, and the two interpolations of the
    profiles (here a C² spline through every point of each, resampled at
    0.5 mm on the rail) differ at the µm level. At Y = 6.5 mm the contact has
    just climbed into the flange root, where the roll changes by 7.5 mrad per
    mm: 0.18 mrad is a lateral difference of 24 µm in where the flange root
    begins. Beyond, in the flange, to 0.1 mrad (1 %).
    """
    rails, ws = mbench()
    assert abs(rails.spacing - 1.52106512) < 2e-6          # DESIGN §5's figure for these rails
    for k, ref in enumerate(MBENCH_ROLL):
        Y, yaw = 0.5e-3 * k, 1.2e-3 * k
        g = ss.wheelset_contact(rails, ws, 1.5, y=-Y, yaw=-yaw)
        tol = 7e-6 if Y <= 6.0e-3 else (0.2e-3 if Y < 7e-3 else 0.1e-3)
        assert abs(g.roll - ref) < tol, (Y, g.roll, ref)


def test_manchester_flange_contact_begins_between_6_and_6_5_mm():
    """As in the benchmark (its roll jumps from −0.63 to −4.4 mrad between cases 13 and 14): at Y = 6.0 mm the
    right wheel still runs on its flange root below 30°, at 6.5 mm on the flange above 60°."""
    rails, ws = mbench()
    a6 = ss.wheelset_contact(rails, ws, 1.5, y=-6.0e-3, yaw=-14.4e-3).right.contacts[0].angle
    a65 = ss.wheelset_contact(rails, ws, 1.5, y=-6.5e-3, yaw=-15.6e-3).right.contacts[0].angle
    # a right wheel's flange contact angle is negative here (Contact.angle: atan(dz/dy), CONTACT's DELTCP reversed)
    assert abs(a6) < math.radians(30) and abs(a65) > math.radians(60)


def test_by_flange_back_and_by_gauge():
    rails, ws = mbench()
    assert abs(ws.spacing - 1.5) < 1e-15                    # CONTACT: 1360/2 + 70 = 750 mm from the centre
    # the gauge points lie at ±gauge/2: the right rail's profile 14 mm below its top, found from the raw points
    p = read_prr(contact_dir() / "MBench_UIC60_v3.prr")
    y, z = -p.y / 1000.0, -p.z / 1000.0                       # right rail, track frame
    face = (y > 0.02) & (z < 0) & (z > -0.03)                 # the gauge face: z falls as y grows
    yf = np.interp(z.max() - 0.014, z[face][::-1] if z[face][0] > z[face][-1] else z[face],
                   y[face][::-1] if z[face][0] > z[face][-1] else y[face])
    right_origin = rails.offset - rails.spacing / 2
    assert abs(right_origin + yf + 0.7175) < 2e-6
    assert abs(gauge_point(rails.right, 1.5, 0.014, "right") - yf) < 2e-6
    assert abs(rails.offset) < 1e-12                          # mirrored rails: the centre line midway


# ===================================================================== symmetry


def test_symmetric_wheelset_on_symmetric_track():
    rails, ws = mbench()
    y = np.array([0.0005, 0.002, 0.005, 0.0068])
    t = ss.contact_geometry(rails, ws, [1.5], np.concatenate([-y[::-1], [0.0], y]))
    dr, roll, dz = t.delta_r[0], t.roll[0], t.dz[0]
    assert abs(dr[4]) < 1e-12 and abs(roll[4]) < 1e-12
    # Δr to 1e-8: each search stops where the gap is within 1e-12 m of its minimum, which places a flange
    # contact (where r changes by ~3 mm per mm across the profile) a few nm apart in the two mirrored searches
    assert np.allclose(dr[:4], -dr[5:][::-1], atol=1e-8, rtol=0)
    assert np.allclose(roll[:4], -roll[5:][::-1], atol=1e-9, rtol=0)
    assert np.allclose(dz[:4], dz[5:][::-1], atol=1e-9, rtol=0)
    # the left contact at y mirrors the right one at −y, each in its own rail's frame
    assert np.allclose(t.left.y[0, 5:], -t.right.y[0, :4][::-1], atol=1e-7, rtol=0)
    assert np.allclose(t.left.angle[0, 5:], -t.right.angle[0, :4][::-1], atol=1e-6, rtol=0)
    # with yaw: the mirror image of (y, yaw) is (−y, −yaw); Δr to 1e-8, the contact being located along the
    # profile to first_touch's TOL_S (1e-9 m of arc) by two searches that see mirrored numbers
    for yy, yaw in ((0.003, 0.004), (0.0066, -0.01)):
        a = ss.wheelset_contact(rails, ws, 1.5, y=yy, yaw=yaw)
        m = ss.wheelset_contact(rails, ws, 1.5, y=-yy, yaw=-yaw)
        assert abs(a.delta_r + m.delta_r) < 1e-8 and abs(a.roll + m.roll) < 1e-9 and abs(a.dz - m.dz) < 1e-9
        assert abs(a.left.contacts[0].x - m.right.contacts[0].x) < 1e-7


# ===================================================================== the table


def test_table_is_wheelset_contact_position_by_position_whatever_the_chunks():
    rails, ws = mbench()
    S, y = [0.5, 2.0], [-0.004, 0.0, 0.003]
    t = ss.contact_geometry(rails, ws, S, y, yaw=0.001)
    assert t == ss.contact_geometry(rails, ws, S, y, yaw=0.001, chunk=1)
    calls = []
    assert t == ss.contact_geometry(rails, ws, S, y, yaw=0.001, chunk=4, progress=lambda *a: calls.append(a))
    assert calls[0] == (0, 6, "contact geometry") and calls[-1][0] == 6 and len(calls) == 3
    for i, s in enumerate(S):
        for j, yy in enumerate(y):
            g = ss.wheelset_contact(rails, ws, s, yy, yaw=0.001)
            assert (g.dz, g.roll, g.delta_r) == (t.dz[i, j], t.roll[i, j], t.delta_r[i, j])
            assert g.right.contacts[0].y == t.right.y[i, j] and g.left.n_contacts == t.left.n_contacts[i, j]


def test_table_with_a_process_pool_is_identical():
    rails, ws = mbench()
    S, y = [0.5, 2.0], np.linspace(-0.006, 0.006, 5)
    one = ss.contact_geometry(rails, ws, S, y)
    with ProcessPoolExecutor(2) as pool:
        assert ss.contact_geometry(rails, ws, S, y, executor=pool, chunk=3) == one


def test_table_with_a_dask_cluster_is_identical():
    distributed = pytest.importorskip("dask.distributed")
    rails, ws = mbench()
    S, y = [0.5], np.linspace(-0.004, 0.004, 3)
    one = ss.contact_geometry(rails, ws, S, y)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True) as cluster, \
            distributed.Client(cluster) as client:
        assert ss.contact_geometry(rails, ws, S, y, executor=client.get_executor(), chunk=2) == one


def test_csv_reads_back(tmp_path):
    rails, ws = mbench()
    t = ss.contact_geometry(rails, ws, [0.5, 1.0], [-0.002, 0.0, 0.007])
    path = t.to_csv(tmp_path / "table.csv")
    lines = open(path).read().splitlines()
    assert lines[0] == "# switchsurf-contact-geometry v1"
    data = np.genfromtxt(path, delimiter=",", names=True, skip_header=2)
    assert np.array_equal(data["S"], np.repeat([0.5, 1.0], 3)) and np.array_equal(data["delta_r"], t.delta_r.ravel())
    assert np.array_equal(data["right_angle"], t.right.angle.ravel())
    assert np.array_equal(data["left_second_gap"], t.left.second_gap.ravel(), equal_nan=True)
    with pytest.raises(ContactError, match="csv"):
        t.to_csv(tmp_path / "table.txt")


def test_conicity_of_the_table_is_that_of_its_rows():
    rails, ws = mbench()
    y = np.linspace(-0.008, 0.008, 17)
    t = ss.contact_geometry(rails, ws, [1.5], y)
    lam = t.equivalent_conicity([0.002, 0.004], method="uic519")
    assert lam.shape == (1, 2)
    assert np.array_equal(lam[0], ss.equivalent_conicity(y, t.delta_r[0], [0.002, 0.004], "uic519", e=0.75, r0=0.46))


# ===================================================================== bad input


def test_wheel_and_rail_sides_are_checked():
    left, right = cone_wheels(0.05)
    with pytest.raises(ContactError, match="left wheel is a right wheel"):
        ss.Wheelset(right, right)
    heads = circle_head(0.3)
    with pytest.raises(ContactError, match="right rail is a left rail"):
        ss.RailPair(parts_rail(*heads, "left"), parts_rail(*heads, "left"), 1.5)
    with pytest.raises(ContactError, match="spacing"):
        ss.Wheelset(left, right, spacing=1500)


def test_y_off_the_rail_is_refused_naming_the_range():
    rails, ws = mbench()
    with pytest.raises(ContactError) as info:
        ss.wheelset_contact(rails, ws, 1.5, y=0.2)
    msg = str(info.value)
    assert "y = 0.2 m" in msg and "both wheels stand on their rails for y =" in msg
    with pytest.raises(ContactError, match="y = -0.3 m"):
        ss.contact_geometry(rails, ws, [1.5], [0.0, -0.3])


def test_flange_back_position_that_cannot_be_is_refused():
    prw = contact_dir() / "MBench_S1002_v3.prw"
    with pytest.raises(ContactError, match="beyond its flange back"):
        ss.Wheelset.by_flange_back(ss.read_wheel(prw, side="left"), ss.read_wheel(prw, side="right"))


def test_measured_miniprof_wheels_stand_on_measured_rails():
    """MiniProf wheels (origin at the flange back, FBPOS = 0) by their flange backs on the measured high rail."""
    d = SHARED / "measured"
    if not (d / "Car7216_0001r.whl").is_file():
        pytest.skip("measured profiles absent")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        wl = ss.read_wheel(d / "Car7216_0001r.whl", side="left")
        wr = ss.read_wheel(d / "Car7216_0001r.whl", side="right")
    ws = ss.Wheelset.by_flange_back(wl, wr, distance=1.360)
    assert abs(ws.spacing - 1.360) < 1e-15
    rails, _ = mbench()
    g = ss.wheelset_contact(rails, ws, 1.5, y=0.0)
    assert abs(g.roll) < 1e-9 and abs(g.delta_r) < 1e-9
