"""MiniProf profiles (switchsurf.io.miniprof: read_ban).

Truth: the SIMPACK file of the same rail, whose y-mirror the ``.ban`` is, and
files written here.
"""

import numpy as np
import pytest

from switchsurf.errors import DataFormatError
from switchsurf.io import miniprof, simpack

from contact_data import contact_dir


def test_ban_is_the_mirror_of_the_prr():
    d = contact_dir()
    b = miniprof.read_ban(d / "MBench_UIC60_v3.ban")
    p = simpack.read_prr(d / "MBench_UIC60_v3.prr")
    assert b.n_points == 495 and b.header["XYPoints"] == "495"
    assert b.flags.sum() == 19                       # the lines starting with "
    np.testing.assert_array_equal(-b.y, p.y)
    np.testing.assert_array_equal(b.z, p.z)
    np.testing.assert_array_equal(miniprof.read_ban(d / "MBench_UIC60_v3.ban", mirror_y=True).y, p.y)


def test_ban_offsets_columns_and_counts(tmp_path):
    p = tmp_path / "a.ban"
    p.write_text("XYPoints=3\nXOffset=1.5\nYOffset=-2\nColumnDef=Y,X\n\n1 10\n\"2 20\n3 30\n")
    b = miniprof.read_ban(p, mirror_z=False)       # z rises end to end: no rail head for CONTACT's rule to orient
    np.testing.assert_array_equal(b.y, [11.5, 21.5, 31.5])
    np.testing.assert_array_equal(b.z, [-1.0, 0.0, 1.0])
    np.testing.assert_array_equal(b.flags, [False, True, False])
    p.write_text("XYPoints=4\n\n1 10\n2 20\n")
    with pytest.raises(DataFormatError, match="XYPoints = 4 but 2 points"):
        miniprof.read_ban(p)
    p.write_text("XYPoints=2\n\n1 10\nGauge=1435\n")
    with pytest.raises(DataFormatError, match="after the data began") as exc:
        miniprof.read_ban(p)
    assert exc.value.line == 4


def test_ban_line_too_short_for_its_columns_names_file_and_line(tmp_path):
    p = tmp_path / "a.ban"
    p.write_text("ColumnDef=I,J,X,Y\n\n1 2 3 4\n1 2\n")
    with pytest.raises(DataFormatError, match="2 numbers, ColumnDef I,J,X,Y needs 4") as exc:
        miniprof.read_ban(p)
    assert (exc.value.file, exc.value.line) == (str(p), 4) and exc.value.fix
    p.write_text("ColumnDef=X,Y,Flag\n\n1 10\n2 20\n")       # columns after X and Y may be missing
    np.testing.assert_array_equal(miniprof.read_ban(p, mirror_z=False).y, [1.0, 2.0])
    p.write_text("ColumnDef=A,B\n\n1 10\n")
    with pytest.raises(DataFormatError, match="no X and Y column") as exc:
        miniprof.read_ban(p)
    assert exc.value.line == 1
