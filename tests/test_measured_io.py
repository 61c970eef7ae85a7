"""Measured profiles as they come: the files of CONTACT's test bank that the readers read.

Truth: the files' own numbers, read here independently with plain Python
(the data lines after the header), and the repairs CONTACT applies to them
(a zig-zag of two turns back of more than 150° replaced by the mean of its
two points; an ``XYPoints`` one off kept as read).
"""

import math
import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.errors import DataFormatError, ProfileError, SwitchSurfWarning
from switchsurf.io import miniprof, simpack

MEASURED = "data/contact/measured"


def _miniprof_points(path):
    """(line, X, Y) of every data line of a MiniProf file: the lines of numbers after the first blank line."""
    out, seen_blank = [], False
    for ln, raw in enumerate(path.read_text().splitlines(), start=1):
        words = raw.split()
        if not words:
            seen_blank = True
            continue
        if seen_blank:
            words = raw.lstrip().lstrip('"').split()        # a '"' mark flags a point (MiniProf)
            out.append((ln, float(words[0]), float(words[1])))
    return out


def _simpack_points(path):
    """(line, y, z) of every point line of a SIMPACK file, '%' lines left out."""
    out, inside = [], False
    for ln, raw in enumerate(path.read_text().splitlines(), start=1):
        text = raw.strip()
        if text == "point.begin":
            inside = True
        elif text == "point.end":
            inside = False
        elif inside and text and not text.startswith("%"):
            y, z = text.split()[:2]
            out.append((ln, float(y), float(z)))
    return out


def _same_as_file(prof, expected, z_sign=1.0):
    assert prof.n_points == len(expected)
    np.testing.assert_array_equal(prof.lines, [e[0] for e in expected])
    for i in (0, -1):
        assert (prof.y[i], prof.z[i]) == (expected[i][1], z_sign * expected[i][2])


#: The MiniProf rails of the set whose z points up (CONTACT mirrors them): read with mirror_z=True.
Z_UP = ("avg_HR.BAN", "rail_left_iter288.ban", "guard_rail_test.ban")


def _z_down_copy(path, tmp_path):
    """A copy of a MiniProf file with the sign of its data lines' second number (Y, the height) changed."""
    out, seen_blank = [], False
    for raw in path.read_text().splitlines():
        words = raw.split()
        if not words:
            seen_blank = True
        elif seen_blank:
            mark = '"' if raw.lstrip().startswith('"') else ""
            words = raw.lstrip().lstrip('"').split()
            words[1] = repr(-float(words[1]))
            raw = mark + " ".join(words)
        out.append(raw)
    q = tmp_path / path.name
    q.write_text("\n".join(out) + "\n")
    return q


def _messages(record):
    return [str(w.message) for w in record if issubclass(w.category, SwitchSurfWarning)]


@pytest.mark.parametrize("name", ["avg_HR.BAN", "Car7216_0001r.whl", "Car7358_0001r.whl", "avg_wheel.whl"])
def test_miniprof_files_read_as_written(shared, name):
    path = shared / MEASURED / name
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        prof = miniprof.read_ban(path, mirror_z=name in Z_UP)
    _same_as_file(prof, _miniprof_points(path), z_sign=-1.0 if name in Z_UP else 1.0)
    msgs = _messages(rec)
    if name == "avg_wheel.whl":     # the older dialect, three columns and no ColumnDef
        assert msgs == [f"{path}: from line 9: 728 point line(s) hold more than two numbers and no ColumnDef "
                        "names them (the older MiniProf dialect); read X and Y from the first two, ignored "
                        "the rest"]
    else:
        assert msgs == []


def test_quoted_header_lines_are_comments(shared):
    prof = miniprof.read_ban(shared / MEASURED / "avg_HR.BAN", mirror_z=True)
    # '"ColumnDef=X,Y,A"' (line 32) is MiniProf's quoted copy; the key is the unquoted one of line 51
    assert prof.header["ColumnDef"] == "X,Y,A,C" and prof.header_lines["ColumnDef"] == 51
    assert prof.header["RefPoint1"] == "0.0000, 0.0000" and prof.header_lines["RefPoint1"] == 42
    assert not prof.flags.any()


def test_simpack_comment_lines_in_the_point_block(shared):
    path = shared / MEASURED / "circ_r300.prr"
    prof = simpack.read_prr(path)
    expected = _simpack_points(path)
    assert len(expected) == 1415
    _same_as_file(prof, expected)


def _slices_file(tmp_path, profile):
    p = tmp_path / "s.slcs"
    p.write_text(" 0.0 1.0  U_OFFSET U_SCALE\n 2 NSLC\n 1 0 0 NFEAT\n 1 U_INTPOL\n"
                 f" 0.0 '{profile}'\n 10.0 '{profile}'\n")
    return p


def test_rail_back_step_repaired_once_naming_file_and_line(shared, tmp_path):
    path = _z_down_copy(shared / MEASURED / "avg_HR.BAN", tmp_path)        # read_slices takes z downwards
    s = _slices_file(tmp_path, path)
    with pytest.warns(SwitchSurfWarning) as rec:
        ss_set = ss.read_slices(s)
    msgs = _messages(rec)
    assert len(msgs) == 1
    one = (f"replaced 1 zig-zag(s) (a short step back between two turns back of more than 150°) by the mean "
           "of their two points, at line 135 (166° and 166°)")
    assert msgs[0].startswith(f"{s}: ") and msgs[0].count(one) == 2 and str(path) in msgs[0]
    pts = _miniprof_points(path)
    assert len(ss_set.profiles[0]) == len(pts) - 1
    # the two points of lines 135 and 136 became their mean (track frame: y = -y_c, z = -z_c, in m)
    i = [p[0] for p in pts].index(135)
    y_mean = 0.5 * (pts[i][1] + pts[i + 1][1])             # (the copy changed z only)
    assert np.any(np.isclose(ss_set.profiles[0][:, 0], -y_mean / 1000.0, rtol=0, atol=1e-12))


def test_circular_simpack_rail_reads_as_slices(shared, tmp_path):
    ss_set = ss.read_slices(_slices_file(tmp_path, shared / MEASURED / "circ_r300.prr"))
    assert len(ss_set.profiles[0]) == 1415 and ss_set.repairs == ()


@pytest.mark.parametrize("name", ["Car7216_0001r.whl", "Car7358_0001r.whl", "avg_wheel.whl"])
def test_measured_wheels_load_and_keep_every_point(shared, name):
    path = shared / MEASURED / name
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)   # avg_wheel's third column, tested above
        w = ss.read_wheel(path)
    pts = _miniprof_points(path)
    assert len(w.y) == len(pts) and w.repairs == ()
    np.testing.assert_allclose(sorted(w.y), sorted(-p[1] / 1000.0 for p in pts), rtol=0, atol=1e-15)


def test_flange_tip_of_car7216_is_kept(shared):
    """Its flange tip turns by 162° then 138° (lines 222, 223): a double kink CONTACT keeps, so kept."""
    path = shared / MEASURED / "Car7216_0001r.whl"
    pts = {p[0]: p for p in _miniprof_points(path)}
    a, b, c, d = (pts[k] for k in (221, 222, 223, 224))

    def turn(p, q, r):
        u = (q[1] - p[1], q[2] - p[2])
        v = (r[1] - q[1], r[2] - q[2])
        return math.degrees(math.acos((u[0] * v[0] + u[1] * v[1]) / math.hypot(*u) / math.hypot(*v)))

    assert round(turn(a, b, c)) == 162 and round(turn(b, c, d)) == 138
    w = ss.read_wheel(path)
    assert np.any(np.isclose(w.y, -b[1] / 1000.0, rtol=0, atol=1e-15))
    assert np.any(np.isclose(w.y, -c[1] / 1000.0, rtol=0, atol=1e-15))


# ------------------------------------------------------------------ planted cases


def _polyline(directions, lengths):
    """Points (mm) of the polyline with the given segment directions (degrees) and lengths, from (0, 0)."""
    y, z = [0.0], [0.0]
    for a, s in zip(directions, lengths):
        y.append(y[-1] + s * math.cos(math.radians(a)))
        z.append(z[-1] + s * math.sin(math.radians(a)))
    return np.array(y), np.array(z)


def _whl(tmp_path, y, z, header="ColumnDef=X,Y\n"):
    p = tmp_path / "w.whl"
    p.write_text(header + "\n" + "".join(f"{float(a)!r} {float(b)!r}\n" for a, b in zip(y, z)))
    return p     # point i on line (header lines) + 2 + i


def test_planted_double_kink_beyond_150_is_removed(tmp_path):
    dirs = [0.0] * 10 + [170.0] + [0.0] * 10       # turns of 170° and 170° at points 10 and 11
    y, z = _polyline(dirs, [0.5] * 10 + [0.02] + [0.5] * 10)
    p = _whl(tmp_path, y, z)
    with pytest.warns(SwitchSurfWarning) as rec:
        w = ss.read_wheel(p)
    msgs = _messages(rec)
    assert msgs == [f"{p}: replaced 1 zig-zag(s) (a short step back between two turns back of more than 150°) "
                    "by the mean of their two points, at line 13 (170° and 170°)"]
    assert len(w.y) == len(y) - 1
    assert np.any(np.isclose(w.y, -0.5 * (y[10] + y[11]) / 1000.0, rtol=0, atol=1e-15))


def test_planted_double_kink_of_162_and_138_is_kept(tmp_path):
    dirs = [0.0] * 10 + [162.0, 24.0, 12.0] + [0.0] * 10     # turns of 162°, 138°, 12°, 12°
    y, z = _polyline(dirs, [0.5] * 10 + [0.3, 0.5, 0.5] + [0.5] * 10)
    p = _whl(tmp_path, y, z)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        w = ss.read_wheel(p)
    assert len(w.y) == len(y) and w.repairs == ()


def test_unrepairable_zigzag_still_refused(tmp_path):
    """Two turns back of 175° around a step back as long as its neighbours: a point out of order."""
    dirs = [0.0] * 10 + [175.0] + [0.0] * 10
    y, z = _polyline(dirs, [0.5] * 21)
    p = _whl(tmp_path, y, z)
    with pytest.raises(ProfileError, match="zig-zag: the profile turns back by 175° at the point of line 13") as exc:
        ss.read_wheel(p)
    assert exc.value.file == str(p) and exc.value.line == 13


# ------------------------------------------------------------------ XYPoints


@pytest.mark.parametrize("declared", [146, 148])
def test_xypoints_one_off_kept_with_a_warning(shared, tmp_path, declared):
    text = (shared / MEASURED / "avg_HR.BAN").read_text().replace("XYPoints=147", f"XYPoints={declared}")
    p = tmp_path / "hr.ban"
    p.write_text(text)
    with pytest.warns(SwitchSurfWarning) as rec:
        prof = miniprof.read_ban(p, mirror_z=True)
    assert _messages(rec) == [f"{p}: line 7: XYPoints = {declared} but 147 points were read; kept the 147 points"]
    assert prof.n_points == 147


def test_xypoints_two_off_still_refused(shared, tmp_path):
    text = (shared / MEASURED / "avg_HR.BAN").read_text().replace("XYPoints=147", "XYPoints=149")
    p = tmp_path / "hr.ban"
    p.write_text(text)
    with pytest.raises(DataFormatError, match="XYPoints = 149 but 147 points were read") as exc:
        miniprof.read_ban(p)
    assert exc.value.line == 7


def test_older_dialect_header_is_not_data(tmp_path):
    p = tmp_path / "old.whl"
    p.write_text("MINIPROF 101 148 1994 3 24\nold.prd\nStock.......:\n32.58 37.11 14.71  (Sd/Sh/qR)\n\n"
                 "1 2\n3 4\n")
    prof = miniprof.read_ban(p)
    np.testing.assert_array_equal(prof.lines, [6, 7])
    np.testing.assert_array_equal(prof.y, [1.0, 3.0])


# ------------------------------------------------------------------ orientation

#: Every file of the shared set: (name, what it is).
FILES = [("avg_HR.BAN", "rail"), ("rail_left_iter288.ban", "rail"), ("guard_rail_test.ban", "rail"),
         ("site_b_hr.prr", "rail"), ("circ_r300.prr", "rail"), ("Car7216_0001r.whl", "wheel"),
         ("Car7358_0001r.whl", "wheel"), ("avg_wheel.whl", "wheel"), ("whl_left_iter288.whl", "wheel"),
         ("worn_high_mileage.prw", "wheel")]


def test_the_list_is_the_shared_set(shared):
    on_disk = {p.name for p in (shared / MEASURED).iterdir() if p.suffix != ".md"}
    assert on_disk == {name for name, _ in FILES}


def _head_is_up(y, z):
    """A rail head in CONTACT's frame (z down): its top, the least z, inside the profile, both ends at least
    1 mm below it, and z(y) convex there (a minimum: the parabola through the top and its neighbours opens
    downwards in z, i.e. z'' > 0)."""
    i = int(np.argmin(z))
    assert 0.02 * z.size < i < 0.98 * z.size
    assert z[i] < min(z[0], z[-1]) - 1.0
    j = np.flatnonzero(np.abs(y - y[i]) < 3.0)
    assert np.polyfit(y[j] - y[i], z[j], 2)[0] > 0


@pytest.mark.parametrize("name, kind", FILES)
def test_every_measured_file_loads_right_side_up_with_its_reader_and_defaults(shared, name, kind):
    path = shared / MEASURED / name
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        if kind == "rail":
            prof = ss.read_contact_profile(path)
            _head_is_up(prof.y, prof.z)
        else:
            w = ss.read_wheel(path)
            # the flange is the lowest part of a wheel: in the track frame (z up) its tip, the least z_w,
            # lies inside the profile, below both ends (the back of the flange, the field side) and more
            # than 20 mm below the tread, where most of the points lie
            i = int(np.argmin(w.z))
            assert 0 < i < w.z.size - 1 and w.z[i] < min(w.z[0], w.z[-1]) - 0.005
            assert w.z[i] < np.median(w.z) - 0.020
    msgs = _messages(rec)
    assert len(msgs) <= 1 and all(m.startswith(f"{path}: ") for m in msgs)     # once, naming the file
    mirrored = name in Z_UP
    assert any("z pointed up" in m for m in msgs) == mirrored


@pytest.mark.parametrize("name", [n for n, kind in FILES if kind == "rail"])
def test_every_measured_rail_loads_as_slices_right_side_up(shared, tmp_path, name):
    """As slices (the track frame, z up, m): the crown is the top, its repairs and its mirror said once."""
    path = shared / MEASURED / name
    s = _slices_file(tmp_path, path)
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        sl = ss.read_slices(s)
    y, z = sl.profiles[0][:, 0], sl.profiles[0][:, 1]
    _head_is_up(-1000.0 * y, -1000.0 * z)                 # back in CONTACT's frame (mm): the head's test above
    msgs = _messages(rec)
    assert len(msgs) == (1 if sl.repairs else 0) and all(m.startswith(f"{s}: ") for m in msgs)
    assert (name in Z_UP) == any("z pointed up" in r for r in sl.repairs)


def test_the_guard_rail_follows_its_own_design_arcs_read_z_down(shared):
    """The file's header gives its design (MPD1, MPD2: arcs of radius 60 and 250 mm about (-47.6505, -60) and
    (-47.6505, -250), the crown at Y = 0: the file's Y points up). Read z down, the running rail's top lies on
    those arcs with their centres below it: z = R - sqrt(R² - (y + 47.6505)²)."""
    path = shared / MEASURED / "guard_rail_test.ban"
    with pytest.warns(SwitchSurfWarning, match="z pointed up"):
        prof = ss.read_ban(path)
    assert prof.header["MPD1"].split()[:4] == ["A", "-47.6505", "-60", "60"]
    assert prof.header["MPD2"].split()[:4] == ["A", "-47.6505", "-250", "250"]
    for lo, hi, r in ((-66.0, -47.7, 60.0), (-47.6, -13.0, 250.0)):
        m = (prof.y > lo) & (prof.y < hi)
        assert m.sum() > 50
        np.testing.assert_allclose(prof.z[m], r - np.sqrt(r * r - (prof.y[m] + 47.6505) ** 2), rtol=0, atol=1e-4)
    # and the flangeway between the two heads is the deepest place, 48 mm below them
    assert 40.0 < prof.z.max() and 0.3 < np.argmax(prof.z) / prof.z.size < 0.7


def test_the_worn_wheel_has_the_flange_height_miniprof_measured(shared):
    """whl_left_iter288.whl's header: Sh = 28.3512 mm, MiniProf's flange height (the flange tip below the
    tread's datum 70 mm from the back of the flange, y_c = 70): read flange down, the same height."""
    path = shared / MEASURED / "whl_left_iter288.whl"
    prof = ss.read_contact_profile(path)
    assert float(prof.header["Sh"]) == 28.3512
    tip = int(np.argmax(prof.z))
    tread = prof.y > prof.y[tip] + 10.0
    assert prof.z[tip] - np.interp(70.0, prof.y[tread], prof.z[tread]) == pytest.approx(28.3512, abs=0.01)


@pytest.mark.parametrize("name", Z_UP)
def test_an_automatic_mirror_is_warned_once_and_explicit_values_override(shared, name):
    path = shared / MEASURED / name
    raw = _miniprof_points(path)
    with pytest.warns(SwitchSurfWarning) as rec:
        auto = ss.read_ban(path)
    msgs = _messages(rec)
    assert len(msgs) == 1 and msgs[0].startswith(f"{path}: ") and "z pointed up" in msgs[0]
    assert "pass mirror_z=False to read it as written" in msgs[0]
    _same_as_file(auto, raw, z_sign=-1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)     # explicit: nothing decided, nothing said
        asked = ss.read_ban(path, mirror_z=True)
        as_written = ss.read_ban(path, mirror_z=False)
    np.testing.assert_array_equal(asked.z, auto.z)
    _same_as_file(as_written, raw)
    np.testing.assert_array_equal(-as_written.z, auto.z)     # mirrored twice is the original


@pytest.mark.parametrize("name", Z_UP)
def test_a_z_down_copy_reads_as_the_z_up_original(shared, tmp_path, name):
    """The same rail written z up (the file) and z down (its copy with Y negated) reads the same, silently
    for the copy."""
    path = shared / MEASURED / name
    with pytest.warns(SwitchSurfWarning, match="z pointed up"):
        up = ss.read_ban(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        down = ss.read_ban(_z_down_copy(path, tmp_path))
    np.testing.assert_array_equal(up.y, down.y)
    np.testing.assert_array_equal(up.z, down.z)


def _rail_points():
    """A rail head (mm, CONTACT's frame, z down): a 300 mm crown arc between two 80° gauge and field faces."""
    y = np.linspace(-35.0, 35.0, 141)
    z = 300.0 - np.sqrt(300.0 ** 2 - y ** 2)
    sides = np.linspace(0.5, 30.0, 30)
    return (np.concatenate([-35.0 - sides[::-1] * 0.18, y, 35.0 + sides * 0.18]),
            np.concatenate([z[0] + sides[::-1], z, z[-1] + sides]))


def _wheel_points():
    """A flanged wheel (mm, CONTACT's frame: y_c from the flange back to the field side, z down): the back of
    the flange rising to a round tip 28 mm below the tread, then a 1:40 cone."""
    t = np.linspace(0.0, np.pi, 61)
    flange_y, flange_z = 15.0 - 12.0 * np.cos(t), 16.0 + 12.0 * np.sin(t)    # back (z = 16) - tip (28) - root
    back = np.linspace(-20.0, 15.0, 20)[:-1]
    tread_y = np.linspace(28.0, 130.0, 103)
    tread_z = np.interp(tread_y, [28.0, 40.0, 130.0], [16.0, 1.0, -1.0])
    return (np.concatenate([np.full(back.size, 3.0), flange_y, tread_y[1:]]),
            np.concatenate([back, flange_z, tread_z[1:]]))


def _write(path, y, z):
    if path.suffix in (".ban", ".whl"):
        path.write_text("ColumnDef=X,Y\n\n" + "".join(f"{float(a)!r} {float(b)!r}\n" for a, b in zip(y, z)))
    else:
        path.write_text("".join(f"{float(a)!r} {float(b)!r}\n" for a, b in zip(y, z)))
    return path


@pytest.mark.parametrize("ext", [".ban", ".txt"])
def test_a_synthetic_rail_written_z_up_and_z_down_reads_the_same(tmp_path, ext):
    y, z = _rail_points()
    _head_is_up(y, z)                                         # the truth: written z down
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        down = ss.read_contact_profile(_write(tmp_path / f"down{ext}", y, z))
    with pytest.warns(SwitchSurfWarning, match="z pointed up") as rec:
        up = ss.read_contact_profile(_write(tmp_path / f"up{ext}", y, -z))
    assert len(_messages(rec)) == 1
    for prof in (down, up):
        np.testing.assert_array_equal(prof.y, y)
        np.testing.assert_array_equal(prof.z, z)
    # the slices reader takes each profile so too
    for name in ("down", "up"):
        (tmp_path / f"{name}.slcs").write_text(f" 0.0 1.0\n 2\n 1 0 0\n 1\n 0.0 '{name}{ext}'\n"
                                               f" 10.0 '{name}{ext}'\n")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        a, b = ss.read_slices(tmp_path / "down.slcs"), ss.read_slices(tmp_path / "up.slcs")
    np.testing.assert_array_equal(a.profiles[0], b.profiles[0])
    assert b.repairs and all("z pointed up" in r for r in b.repairs) and not a.repairs


@pytest.mark.parametrize("ext", [".whl", ".txt"])
def test_a_synthetic_wheel_written_z_up_and_z_down_reads_the_same(tmp_path, ext):
    y, z = _wheel_points()
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        down = ss.read_wheel(_write(tmp_path / f"down{ext}", y, z))
    with pytest.warns(SwitchSurfWarning) as rec:
        up = ss.read_wheel(_write(tmp_path / f"up{ext}", y, -z))
    msgs = _messages(rec)
    assert len(msgs) == 1 and "z pointed up" in msgs[0] and "CONTACT's rule for wheels" in msgs[0]
    np.testing.assert_array_equal(up.y, down.y)
    np.testing.assert_array_equal(up.z, down.z)
    # the truth: the flange tip (y_c = 15, z_c = 28) is the wheel's lowest point, 28 mm below the origin
    i = int(np.argmin(down.z))
    assert (down.y[i], down.z[i]) == pytest.approx((-0.015, -0.028), abs=1e-9)


def test_simpack_is_taken_as_written_never_guessed(tmp_path):
    """A concave profile (a groove, or a rail the rule would call upside down) is kept as the SIMPACK file
    writes it; the same points as plain text are turned over by CONTACT's rule, which SIMPACK files skip."""
    y, z = _rail_points()
    r = tmp_path / "groove.prr"
    ss.write_prr(r, y, -z)
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        prof = ss.read_prr(r)
        np.testing.assert_array_equal(prof.z, -z)
        np.testing.assert_array_equal(ss.read_contact_profile(r).z, -z)
        np.testing.assert_array_equal(ss.read_prr(r, mirror_z=True).z, z)       # asked: mirrored
    with pytest.warns(SwitchSurfWarning, match="z pointed up"):
        np.testing.assert_array_equal(ss.read_txt(_write(tmp_path / "groove.txt", y, -z)).z, z)


def test_mirror_y_negates_y_once_and_twice_is_the_original(shared, tmp_path):
    path = shared / MEASURED / "avg_HR.BAN"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        plain = ss.read_ban(path)
        flipped = ss.read_ban(path, mirror_y=True)
    np.testing.assert_array_equal(flipped.y, -plain.y)
    np.testing.assert_array_equal(flipped.z, plain.z)
    y, z = _rail_points()
    q = _write(tmp_path / "r.txt", -y, z)
    np.testing.assert_array_equal(ss.read_txt(q, mirror_y=True).y, y)


def test_mirror_y_then_side_left_is_one_mirror_not_two(shared, tmp_path):
    """CONTACT reads rail_left_iter288.ban with MIRRORY = 1 (eve70a/CONTACT, testbank/testbank.inp, the cases
    'rail with dents'): the file's y runs towards the gauge side. mirror_y=True brings it to CONTACT's frame
    (y_c to the field side); side= is the second, separate mirror, into the track frame (right: y = -y_c,
    left: y = +y_c). The left rail, read so, lies as y = -y_file / 1000; side="left" alone (no mirror_y) is
    the mirror image of that, not the same rail."""
    path = shared / MEASURED / "rail_left_iter288.ban"
    _slices_file(tmp_path, path)
    raw = np.array([p[1] for p in _miniprof_points(path)])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        np.testing.assert_array_equal(ss.read_ban(path, mirror_y=True).y, -raw)
        left = ss.read_slices(tmp_path / "s.slcs", side="left", mirror_y=True)
        left_unmirrored = ss.read_slices(tmp_path / "s.slcs", side="left")
        right = ss.read_slices(tmp_path / "s.slcs", mirror_y=True)
    assert left.profiles[0].shape[0] == raw.size
    assert sorted(left.profiles[0][:, 0]) == sorted(-raw / 1000.0)
    assert sorted(left_unmirrored.profiles[0][:, 0]) == sorted(raw / 1000.0)
    assert sorted(right.profiles[0][:, 0]) == sorted(raw / 1000.0)


def test_slices_of_a_z_up_rail_load_right_side_up_with_one_warning(shared, tmp_path):
    path = shared / MEASURED / "avg_HR.BAN"
    s = _slices_file(tmp_path, path)
    with pytest.warns(SwitchSurfWarning) as rec:
        up = ss.read_slices(s)
    msgs = _messages(rec)
    assert len(msgs) == 1 and msgs[0].startswith(f"{s}: ")
    assert msgs[0].count("z pointed up") == 2 and msgs[0].count("zig-zag") == 2
    (tmp_path / "down").mkdir()
    down_copy = _z_down_copy(path, tmp_path / "down")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        down = ss.read_slices(_slices_file(tmp_path / "down", down_copy))
    np.testing.assert_array_equal(up.profiles[0], down.profiles[0])
    # the track frame, z up: the crown is the highest point, the gauge face's foot below it
    z = up.profiles[0][:, 1]
    assert z.max() > max(z[0], z[-1]) + 0.001


def test_a_wheel_file_read_by_read_ban_as_a_rail_says_so(shared):
    """The rule is the profile's kind: a MiniProf wheel is a wheel by its extension; kind='rail' asks for the
    rail's rule (which would turn the wheel over, and says so)."""
    path = shared / MEASURED / "whl_left_iter288.whl"
    with warnings.catch_warnings():
        warnings.simplefilter("error", SwitchSurfWarning)
        as_wheel = ss.read_ban(path)
    with pytest.warns(SwitchSurfWarning, match="CONTACT's rule for rails"):
        as_rail = ss.read_ban(path, kind="rail")
    np.testing.assert_array_equal(as_rail.z, -as_wheel.z)


# ------------------------------------------------------------------ smoothing: the readers call the kernel


class _Recorder:
    """Stands in for switchsurf.smoothing.smooth_profile: records each call, returns z shifted by 0.5 mm."""

    def __init__(self):
        self.calls = []

    def __call__(self, y, z, lam, *, path=None):
        self.calls.append((np.array(y, dtype=float), np.array(z, dtype=float), lam, path))
        return np.array(y, dtype=float), np.array(z, dtype=float) + 0.5


@pytest.fixture
def kernel(monkeypatch):
    from switchsurf.io import orientation

    rec = _Recorder()
    monkeypatch.setattr(orientation, "smooth_profile", rec)
    return rec


def test_read_ban_smooths_after_the_repairs_and_the_orientation(shared, kernel):
    path = shared / MEASURED / "avg_HR.BAN"
    with pytest.warns(SwitchSurfWarning) as rec:
        prof = ss.read_ban(path, smooth=10)
    assert len(kernel.calls) == 1
    y, z, lam, where = kernel.calls[0]
    assert lam == 10.0 and where == str(path)
    raw = _miniprof_points(path)
    assert y.size == len(raw) - 1                      # after the repair: the zig-zag of lines 135-136 merged
    _head_is_up(y, z)                                  # after the orientation: z down, in mm
    assert z.max() == pytest.approx(25.42) and y.max() == pytest.approx(46.59)
    np.testing.assert_array_equal(prof.z, z + 0.5)     # what the kernel gave is what is returned
    msgs = _messages(rec)
    assert len(msgs) == 1 and "z pointed up" in msgs[0] and "zig-zag" in msgs[0]


def test_no_smoothing_unless_asked(shared, kernel):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)
        ss.read_ban(shared / MEASURED / "avg_HR.BAN")
        ss.read_prr(shared / MEASURED / "site_b_hr.prr", smooth=None)
        ss.read_wheel(shared / MEASURED / "Car7216_0001r.whl")
    assert kernel.calls == []


def test_read_prr_and_read_txt_smooth_in_mm(shared, tmp_path, kernel):
    path = shared / MEASURED / "site_b_hr.prr"
    ss.read_prr(path, smooth=2.5)
    y, z, lam, _ = kernel.calls[-1]
    expected = _simpack_points(path)
    assert lam == 2.5 and y.size == len(expected)
    assert sorted(y) == sorted(e[1] for e in expected)          # as written, in mm
    ry, rz = _rail_points()
    q = _write(tmp_path / "metres.txt", ry / 1000.0, rz / 1000.0)
    with pytest.warns(SwitchSurfWarning, match="read as metres"):
        ss.read_txt(q, smooth=1.0)
    np.testing.assert_allclose(kernel.calls[-1][0], ry, rtol=1e-15)   # the kernel works in mm
    ss.read_contact_profile(_write(tmp_path / "half.ban", ry / 2, rz / 2), scale=2.0, smooth=1.0)
    np.testing.assert_allclose(kernel.calls[-1][1], rz, rtol=1e-15)   # after scale=


def test_read_slices_smooths_every_slice_in_contacts_frame(shared, tmp_path, kernel):
    path = shared / MEASURED / "site_b_hr.prr"
    s = _slices_file(tmp_path, path)
    plain = ss.read_slices(s)
    smooth = ss.read_slices(s, smooth=4.0)
    assert [c[2] for c in kernel.calls] == [4.0, 4.0] and all(c[3] == str(path) for c in kernel.calls)
    _head_is_up(kernel.calls[0][0], kernel.calls[0][1])
    # the kernel's 0.5 mm (down, CONTACT's frame) is 0.5 mm lower in the track frame (z up, m)
    np.testing.assert_allclose(smooth.profiles[0][:, 1], plain.profiles[0][:, 1] - 0.0005, rtol=0, atol=1e-15)
    surface_kernel_calls = len(kernel.calls)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SwitchSurfWarning)     # two slices: PCHIP in S, said
        ss.surface_from_slices(s, smooth=4.0)
    assert len(kernel.calls) == surface_kernel_calls + 2


def test_read_wheel_smooths_in_contacts_frame(shared, kernel):
    path = shared / MEASURED / "Car7216_0001r.whl"
    plain = ss.read_wheel(path)
    smooth = ss.read_wheel(path, smooth=10)
    (y, z, lam, where), = kernel.calls
    assert lam == 10.0 and where == str(path)
    assert z.max() == pytest.approx(27.8119)           # CONTACT's frame, mm: the flange tip the largest z
    np.testing.assert_allclose(np.sort(smooth.z), np.sort(plain.z) - 0.0005, rtol=0, atol=1e-15)


def test_a_wheel_mirrored_and_repaired_is_said_in_one_warning(tmp_path):
    """The reader's mirror and the wheel's repair (a planted 10 µm back-step) of one file: one warning."""
    y, z = _wheel_points()
    i = 100                                          # on the tread: a step back of 0.02 mm between two points
    y = np.concatenate([y[:i + 1], [y[i] - 0.02], y[i + 1:]])
    z = np.concatenate([z[:i + 1], [z[i]], z[i + 1:]])
    p = _write(tmp_path / "up.whl", y, -z)
    with pytest.warns(SwitchSurfWarning) as rec:
        w = ss.read_wheel(p)
    msgs = _messages(rec)
    assert len(msgs) == 1 and msgs[0].startswith(f"{p}: z pointed up") and "zig-zag" in msgs[0]
    assert len(w.y) == len(y) - 1 and w.repairs
