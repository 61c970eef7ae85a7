"""Native track files: exact round trip and one test per kind of broken input."""

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.course.demo import track_path

HEADER = "# switchsurf-track v1\n# units: S=m, CH=1/m, X=m, Y=m, Z=m, phi=rad, theta=rad, psi=rad\n"
COLS = "curve,S,CH,X,Y,Z,phi,theta,psi\n"


def rows(curve, n=5, start=0):
    return "".join(f"{curve},{start + k},0,{start + k},0,0,0,0,0\n" for k in range(n))


def good_text():
    return HEADER + COLS + rows("center") + rows("left") + rows("right")


def write(tmp_path, text, name="t.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_round_trip_is_exact(tmp_path):
    track = ss.read_track(track_path())
    out = tmp_path / "copy.csv"
    ss.write_track(out, track)
    again = ss.read_track(out)
    for name, cv in track.curves().items():
        cw = again[name]
        for attr in ("S", "CH", "X", "Y", "Z", "phi", "theta", "psi"):
            assert np.array_equal(getattr(cv, attr), getattr(cw, attr)), (name, attr)
        s = np.linspace(*cv.S_range, 50)
        assert np.array_equal(cv.position(s), cw.position(s))
    # and the text itself is a fixed point
    ss.write_track(tmp_path / "copy2.csv", again)
    assert (tmp_path / "copy2.csv").read_text() == out.read_text()


def test_units_mm_and_deg_are_converted(tmp_path):
    text = (HEADER.replace("S=m", "S=mm").replace("X=m", "X=mm").replace("psi=rad", "psi=deg")
            + COLS + "".join(f"center,{1000 * k},0,{1000 * k},0,0,0,0,{0}\n" for k in range(5))
            + rows("left") + rows("right"))
    t = ss.read_track(write(tmp_path, text))
    np.testing.assert_array_equal(t.center.S, np.arange(5.0))
    np.testing.assert_array_equal(t.center.X, np.arange(5.0))


def test_good_file_reads(tmp_path):
    t = ss.read_track(write(tmp_path, good_text()))
    assert t.center.name == "center" and t.right.S.size == 5


def test_missing_file(tmp_path):
    with pytest.raises(ss.DataFormatError, match="file not found") as e:
        ss.read_track(tmp_path / "nope.csv")
    assert "nope.csv" in str(e.value)


@pytest.mark.parametrize("first", ["", "curve,S\n", "# switchsurf-profiles v1\n"])
def test_missing_or_wrong_first_line(tmp_path, first):
    p = write(tmp_path, first + COLS + rows("center"))
    with pytest.raises(ss.DataFormatError, match=r"first line.*switchsurf-track v1") as e:
        ss.read_track(p)
    assert e.value.line == 1 and str(p) in str(e.value)


def test_unsupported_version(tmp_path):
    with pytest.raises(ss.DataFormatError, match="unsupported version"):
        ss.read_track(write(tmp_path, good_text().replace("v1", "v7", 1)))


def test_missing_column(tmp_path):
    text = good_text().replace(COLS, COLS.replace(",CH", ""))
    with pytest.raises(ss.DataFormatError, match="missing column.*'CH'") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 3


def test_missing_units(tmp_path):
    text = good_text().replace(HEADER.splitlines()[1] + "\n", "")
    with pytest.raises(ss.DataFormatError, match="units") as e:
        ss.read_track(write(tmp_path, text))
    assert "# units:" in e.value.fix


def test_non_numeric_cell(tmp_path):
    text = good_text().replace("left,2,0,2,", "left,2,0,two,")
    with pytest.raises(ss.DataFormatError, match="'X' holds 'two'") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 11


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf"])
def test_nan_or_infinity(tmp_path, bad):
    text = good_text().replace("right,3,0,3,0,0,", f"right,3,0,3,0,{bad},")
    with pytest.raises(ss.DataFormatError, match="NaN and infinity") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 17


def test_S_not_increasing(tmp_path):
    text = good_text().replace("left,3,0,3,", "left,1,0,3,")
    with pytest.raises(ss.DataFormatError, match="does not exceed") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 12 and "order the rows by S" in str(e.value)


def test_too_few_nodes(tmp_path):
    text = HEADER + COLS + rows("center") + rows("left", 3) + rows("right")
    with pytest.raises(ss.DataFormatError, match="3 nodes.*at least 4") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 11 and "linear" in e.value.fix
    ss.read_track(write(tmp_path, text, "b.csv"), spline="linear")


def test_unknown_curve_name(tmp_path):
    text = good_text().replace("left,0,", "middle,0,")
    with pytest.raises(ss.DataFormatError, match="unknown curve name 'middle'") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 9


def test_empty_curve_name(tmp_path):
    text = good_text().replace("left,0,", ",0,")
    with pytest.raises(ss.DataFormatError, match="no curve name") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 9


def test_missing_curve(tmp_path):
    text = HEADER + COLS + rows("center") + rows("right")
    with pytest.raises(ss.DataFormatError, match="no rows for the left curve"):
        ss.read_track(write(tmp_path, text))


def test_wrong_number_of_cells(tmp_path):
    text = good_text().replace("center,1,0,1,0,0,0,0,0", "center,1,0,1,0,0,0,0")
    with pytest.raises(ss.DataFormatError, match="8 values where the header has 9") as e:
        ss.read_track(write(tmp_path, text))
    assert e.value.line == 5


def test_errors_are_value_errors():
    assert issubclass(ss.DataFormatError, ValueError)
