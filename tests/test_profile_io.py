"""Native profile files: reading, exact round trip, and every kind of broken file."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from switchsurf import DataFormatError, ProfileError, ProfileSection, read_profiles, write_profiles

EXAMPLE = """# switchsurf-profiles v1
# curve: right
# units: S=m, y=mm, z=mm
section,S,y,z
1,4.5,-2.5,-0.25
1,4.5,-1,-0.04
1,4.5,0,0
1,4.5,1.25,-0.0625
2,6,-3,-0.5
2,6,-1.5,-0.1
2,6,0,0.125
2,6,1.5,0.0
"""


def write(tmp_path, text, name="p.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_reads_the_example(tmp_path):
    secs = read_profiles(write(tmp_path, EXAMPLE), spline="pchip")
    assert [s.label for s in secs] == [1, 2]
    assert [s.S for s in secs] == [4.5, 6.0]
    assert all(s.curve == "right" and s.spline == "pchip" for s in secs)
    # mm -> m exactly as the decimal text: the double nearest to 1.25e-3, etc.
    np.testing.assert_array_equal(secs[0].y, [float("-2.5e-3"), float("-1e-3"), 0.0, float("1.25e-3")])
    np.testing.assert_array_equal(np.asarray(secs[1].z), [float("-0.5e-3"), float("-0.1e-3"),
                                                          float("0.125e-3"), 0.0])
    assert secs[1].source.endswith("p.csv:9")


def test_options_reach_every_section(tmp_path):
    secs = read_profiles(write(tmp_path, EXAMPLE), spline="linear", breakpoints=[0.0])
    assert all(s.n_segments == 2 for s in secs)


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 4), st.sampled_from(["m", "mm"]), st.integers(0, 2 ** 32 - 1))
def test_round_trip_is_exact(n_sections, unit, seed):
    import tempfile, pathlib
    rng = np.random.default_rng(seed)
    secs = []
    S = 0.0
    for k in range(n_sections):
        S += rng.uniform(0.1, 5.0)
        y = np.sort(rng.uniform(-0.08, 0.04, 12))
        secs.append(ProfileSection(S, y, rng.normal(0, 0.01, 12), curve="left", label=10 + k))
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "rt.csv"
        write_profiles(path, secs, units={"y": unit, "z": unit})
        back = read_profiles(path)
    assert len(back) == n_sections
    for a, b in zip(secs, back):
        assert a.S == b.S and a.label == b.label and b.curve == "left"
        np.testing.assert_array_equal(a.y, b.y)          # bit for bit
        np.testing.assert_array_equal(np.asarray(a.z), np.asarray(b.z))


def test_writer_uses_labels_or_numbers_and_refuses_mixed_curves(tmp_path):
    y = np.linspace(0, 0.01, 5)
    a = ProfileSection(1.0, y, y ** 2, curve="right", label="first")
    b = ProfileSection(2.0, y, y ** 2, curve="right", label="second")
    write_profiles(tmp_path / "w.csv", [a, b])
    assert [s.label for s in read_profiles(tmp_path / "w.csv")] == [0, 1]
    c = ProfileSection(3.0, y, y ** 2, curve="left")
    with pytest.raises(DataFormatError, match="cannot tell the track curve.*curve='right'"):
        write_profiles(tmp_path / "x.csv", [a, c])
    with pytest.raises(DataFormatError, match="out of order"):
        write_profiles(tmp_path / "x.csv", [b, a])


# --- broken files: type, file, line and what to do ---

def broken(tmp_path, old, new):
    assert old in EXAMPLE
    return write(tmp_path, EXAMPLE.replace(old, new, 1), "broken.csv")


def check(info, path, line, *words):
    msg = str(info.value)
    assert info.value.file == str(path) and info.value.line == line
    assert f"{path}:{line}" in msg
    for w in words:
        assert w in msg, (w, msg)


def test_missing_units(tmp_path):
    path = broken(tmp_path, "# units: S=m, y=mm, z=mm\n", "")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 3, "no '# units:' declaration", "add a line '# units: S=m, y=m, z=m'")


def test_missing_unit_of_one_column(tmp_path):
    path = broken(tmp_path, "S=m, y=mm, z=mm", "S=m, y=mm")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 3, "no unit declared for column(s) 'z'")


def test_missing_curve(tmp_path):
    path = broken(tmp_path, "# curve: right\n", "")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 3, "no '# curve:' declaration", "add a line '# curve: ...'")


def test_curve_that_is_not_a_rail(tmp_path):
    path = broken(tmp_path, "# curve: right", "# curve: center")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 2, "names no rail curve", "'# curve: right' or '# curve: left'")


def test_unsorted_y_in_a_file(tmp_path):
    path = broken(tmp_path, "1,4.5,0,0\n", "1,4.5,-1.5,0\n")
    with pytest.raises(ProfileError) as info:
        read_profiles(path)
    check(info, path, 7, "section 1", "S = 4.5 m", "smaller y than", "sort the section's rows by y")


def test_duplicate_y_in_a_file(tmp_path):
    path = broken(tmp_path, "2,6,0,0.125\n", "2,6,-1.5,0.125\n")
    with pytest.raises(ProfileError) as info:
        read_profiles(path)
    check(info, path, 11, "section 2", "repeats the y", "remove duplicates")


def test_too_few_points_in_a_file(tmp_path):
    path = broken(tmp_path, "1,4.5,1.25,-0.0625\n", "")
    with pytest.raises(ProfileError) as info:
        read_profiles(path)             # the default cubic needs 4 nodes, section 1 has 3
    check(info, path, 5, "section 1", "S = 4.5 m", "3 nodes are too few", "needs at least 4")


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_nan_or_infinity_in_a_file(tmp_path, value):
    path = broken(tmp_path, "2,6,-1.5,-0.1\n", f"2,6,-1.5,{value}\n")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 10, "NaN and infinity are not allowed", "give a finite value")


def test_not_a_number_in_a_file(tmp_path):
    path = broken(tmp_path, "1,4.5,-1,-0.04\n", "1,4.5,-1,abc\n")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 6, "'abc', which is not a number")


def test_section_id_not_an_integer(tmp_path):
    path = broken(tmp_path, "2,6,-3,-0.5\n", "two,6,-3,-0.5\n")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 9, "section id 'two' is not an integer")


def test_section_rows_not_together(tmp_path):
    path = write(tmp_path, EXAMPLE + "1,7,0,0\n", "broken.csv")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 13, "rows of section 1 are not consecutive", "line 5")


def test_S_changes_within_a_section(tmp_path):
    path = broken(tmp_path, "1,4.5,0,0\n", "1,4.6,0,0\n")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 7, "section 1 has S = 4.6 m here", "same S")


def test_sections_out_of_order(tmp_path):
    text = EXAMPLE.replace("2,6,", "2,4,")
    path = write(tmp_path, text, "broken.csv")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 9, "does not come after section 1", "order the sections by increasing S")


def test_wrong_header(tmp_path):
    path = write(tmp_path, "section,S,y,z\n1,2,3,4\n")
    with pytest.raises(DataFormatError) as info:
        read_profiles(path)
    check(info, path, 1, "not a switchsurf-profiles header", "# switchsurf-profiles v1")


def test_breakpoint_files_round_trip_and_name_their_faults(tmp_path):
    from switchsurf.io.breakpoints import Breakpoints, read_breakpoints, write_breakpoints

    b = [Breakpoints(1, 3.0, np.array([-0.041, 0.0299, 0.0318, 0.0356]), np.array([-0.013, -0.011, -0.013, -0.021]),
                     ("first node", "a | b", "b | c", "last node")),
         Breakpoints(2, 4.0, np.array([-0.0415, 0.0356]), np.array([-0.0134, -0.0212]), ("first node", "last node"))]
    write_breakpoints(tmp_path / "b.csv", b, curve="right")
    back = read_breakpoints(tmp_path / "b.csv")
    assert list(back) == [1, 2]
    for a in b:
        np.testing.assert_array_equal(back[a.section].y, a.y)
        np.testing.assert_array_equal(back[a.section].z, a.z)
        assert back[a.section].junctions == a.junctions and back[a.section].S == a.S
    text = (tmp_path / "b.csv").read_text().splitlines()
    (tmp_path / "bad.csv").write_text("\n".join(text[:6] + [text[7], text[6]] + text[8:]) + "\n")
    with pytest.raises(DataFormatError, match=r"bad.csv:7.*out of place.*sort the rows"):
        read_breakpoints(tmp_path / "bad.csv")


def test_lazy_segmentation_error_names_the_file_and_line(tmp_path):
    from switchsurf import SegmentationError

    path = write(tmp_path, EXAMPLE)
    secs = read_profiles(path, spline="pchip", segmentation="pattern", pattern=(-1,), min_turn=10.0)
    with pytest.raises(SegmentationError) as info:
        secs[1].breakpoints
    assert (info.value.file, info.value.line, info.value.section) == (str(path), 9, 2)
    assert str(info.value).startswith(f"{path}:9, section 2, S = 6 m: ")


def test_breakpoint_rows_of_a_section_interrupted_by_another(tmp_path):
    from switchsurf.io.breakpoints import read_breakpoints

    path = write(tmp_path, "# switchsurf-breakpoints v1\n# curve: right\n# units: S=m, y=mm, z=mm\n"
                           "section,S,k,y,z,junction\n1,3,0,-40,-13,a\n1,3,1,30,-11,b\n2,4,0,-41,-13,a\n"
                           "1,3,2,35,-20,c\n", name="b.csv")
    with pytest.raises(DataFormatError, match="out of place") as info:
        read_breakpoints(path)
    assert info.value.line == 8
