"""Mesh export: OBJ, legacy VTK and CSV files read back with independent parsers."""

import numpy as np
import pytest

from switchsurf.errors import SwitchSurfError
from switchsurf.export import surface_mesh, write_csv, write_mesh, write_obj, write_vtk
from switchsurf.surfaces import SwitchSurface
from test_surface_cases import arc_curve, varying_sections


@pytest.fixture(scope="module")
def mesh():
    s = SwitchSurface(arc_curve()[0], varying_sections((3.0, 5.5, 7.0, 10.0, 14.5, 16.0, 20.0, 26.0)))
    return s, surface_mesh(s, n_t=6, n_S=9)


def test_mesh_layout_and_orientation(mesh):
    s, m = mesh
    assert m.n_vertices == 3 * 9 * 6 and m.n_faces == 3 * 8 * 5
    assert np.abs(m.vertices - s.point(m.vertex_segment, m.vertex_t, m.vertex_S)).max() == 0
    # every quad winds counter-clockwise seen from its normals' side
    f = m.faces
    e1 = m.vertices[f[:, 1]] - m.vertices[f[:, 0]]
    e2 = m.vertices[f[:, 3]] - m.vertices[f[:, 0]]
    assert np.all(np.einsum("qi,qi->q", np.cross(e1, e2), m.normals[f[:, 0]]) > 0)
    assert np.array_equal(np.unique(m.face_segment), [0, 1, 2])


def test_obj_round_trip(mesh, tmp_path):
    _, m = mesh
    path = write_obj(tmp_path / "s.obj", m)
    v, vn, faces, groups = [], [], [], []
    for line in path.read_text().splitlines():
        parts = line.split()
        if not parts or parts[0] == "#":
            continue
        if parts[0] == "v":
            v.append([float(x) for x in parts[1:]])
        elif parts[0] == "vn":
            vn.append([float(x) for x in parts[1:]])
        elif parts[0] == "f":
            idx = [p.split("//") for p in parts[1:]]
            assert all(a == b for a, b in idx)
            faces.append([int(a) - 1 for a, _ in idx])
        elif parts[0] == "g":
            groups.append(parts[1])
    assert np.array_equal(np.array(v), m.vertices)
    assert np.array_equal(np.array(vn), m.normals)
    assert np.array_equal(np.array(faces), m.faces)
    assert groups == ["segment_I", "segment_II", "segment_III"]


def test_vtk_round_trip(mesh, tmp_path):
    _, m = mesh
    lines = write_vtk(tmp_path / "s.vtk", m).read_text().splitlines()
    assert lines[0] == "# vtk DataFile Version 3.0" and lines[2] == "ASCII" and lines[3] == "DATASET POLYDATA"
    i = lines.index(f"POINTS {m.n_vertices} double")
    pts = np.array([[float(x) for x in l.split()] for l in lines[i + 1 : i + 1 + m.n_vertices]])
    assert np.array_equal(pts, m.vertices)
    i = lines.index(f"POLYGONS {m.n_faces} {5 * m.n_faces}")
    polys = np.array([[int(x) for x in l.split()] for l in lines[i + 1 : i + 1 + m.n_faces]])
    assert np.all(polys[:, 0] == 4) and np.array_equal(polys[:, 1:], m.faces)
    i = lines.index("NORMALS normals double")
    nrm = np.array([[float(x) for x in l.split()] for l in lines[i + 1 : i + 1 + m.n_vertices]])
    assert np.array_equal(nrm, m.normals)
    i = lines.index("SCALARS segment int 1")
    seg = np.array([int(x) for x in lines[i + 2 : i + 2 + m.n_faces]])
    assert np.array_equal(seg, m.face_segment)


def test_csv_round_trip(mesh, tmp_path):
    _, m = mesh
    path = write_csv(tmp_path / "s.csv", m)
    data = np.genfromtxt(path, delimiter=",", names=True)
    assert data.dtype.names == ("segment", "t", "S", "x", "y", "z", "nx", "ny", "nz", "y_local", "z_local")
    assert np.array_equal(data["segment"], m.vertex_segment)
    assert np.array_equal(np.column_stack([data["x"], data["y"], data["z"]]), m.vertices)
    assert np.array_equal(np.column_stack([data["nx"], data["ny"], data["nz"]]), m.normals)
    assert np.array_equal(data["S"], m.vertex_S)


def test_write_mesh_by_extension_and_bad_input(mesh, tmp_path):
    s, m = mesh
    for ext in ("obj", "vtk", "csv"):
        assert write_mesh(tmp_path / f"a.{ext}", m).stat().st_size > 0
    with pytest.raises(SwitchSurfError, match=r"cannot tell the mesh format.*\.obj, \.vtk or \.csv"):
        write_mesh(tmp_path / "a.stl", m)
    with pytest.raises(SwitchSurfError, match="at least 2 samples"):
        surface_mesh(s, n_t=1)
