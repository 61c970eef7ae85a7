"""Meshes of a switch surface and the files ParaView and Blender open.

:func:`surface_mesh` samples every segment of a
:class:`~switchsurf.surfaces.SwitchSurface` (or every part of a
:class:`~switchsurf.surfaces.PartsSurface`) on a (S, t) grid and joins the
samples into quadrilaterals; the writers put a mesh into

- Wavefront OBJ (``.obj``) with vertex normals and one group per segment
  (``g segment_I`` ...), which Blender, MeshLab and ParaView read;
- legacy VTK polydata (``.vtk``, ASCII) with point normals and a cell field
  ``segment``, which ParaView reads;
- CSV points (``.csv``): one row per sample, ``segment,t,S,x,y,z,nx,ny,nz``
  (plus the track-frame ``y_local,z_local``).

Neighbouring segments do not share vertices: each keeps its own normals, so
a crease at a join (see :meth:`SwitchSurface.join_creases`) is shown as it is.
Coordinates are global, in metres.
"""

from __future__ import annotations

import os
import pathlib
from dataclasses import dataclass

import numpy as np

from .validate import count, real, whole_numbers
from .errors import SwitchSurfError
from .files import as_path, atomic_write
from .progress import as_progress
from .segments import segment_name
from .surfaces.base import SurfaceGrid

__all__ = ["Mesh", "surface_mesh", "write_obj", "write_vtk", "write_csv", "write_mesh", "MESH_FORMATS"]


@dataclass(frozen=True)
class Mesh:
    """A quadrilateral surface mesh, as :func:`surface_mesh` makes it.

    Each parameter is kept as the attribute of that name.

    Parameters
    ----------
    vertices : ndarray, shape (V, 3)
        Global points (m).
    normals : ndarray, shape (V, 3)
        Unit normals at the vertices, away from the material.
    faces : ndarray of int, shape (F, 4)
        0-based vertex indices of each quadrilateral, counter-clockwise seen
        from the side the normals point to.
    face_segment : ndarray of int, shape (F,)
        Segment number of each face.
    vertex_segment, vertex_t, vertex_S : ndarray, shape (V,)
        Segment, t and S (m) of each vertex.
    local : ndarray, shape (V, 2)
        (y, z) of each vertex in the track frame (m).
    """

    vertices: np.ndarray
    normals: np.ndarray
    faces: np.ndarray
    face_segment: np.ndarray
    vertex_segment: np.ndarray
    vertex_t: np.ndarray
    vertex_S: np.ndarray
    local: np.ndarray

    @property
    def n_vertices(self):
        """Number of vertices V."""
        return self.vertices.shape[0]

    @property
    def n_faces(self):
        """Number of quadrilaterals F."""
        return self.faces.shape[0]


#: Blocks of track positions per segment that :func:`surface_mesh` evaluates one at a time (and reports).
MESH_BLOCKS = 10


def surface_mesh(surface, n_t=21, n_S=201, S=None, segments=None, *, progress=None):
    """Sample a surface on a grid per segment and mesh it.

    Parameters
    ----------
    surface : SwitchSurface or PartsSurface
    n_t : int
        Samples across each segment (>= 2).
    n_S : int
        Samples along the track over ``surface.S_range`` (>= 2), unless S is given.
    S : array_like, shape (n_S,), optional
        Explicit, increasing track positions (m).
    segments : sequence of int, optional
        Segments to include (default all).
    progress : callable or bool, optional
        Called as ``progress(done, total, "meshing")`` as the samples are
        evaluated, segment by segment in ``MESH_BLOCKS`` (10) blocks of S
        (:mod:`switchsurf.progress`; True draws a bar on standard error).
        Default: silent.

    Returns
    -------
    Mesh
        Vertices ordered by segment, then S, then t. Where the surface is
        undefined (a part absent, :class:`~switchsurf.surfaces.PartsSurface`)
        the samples are left out, with every quad that uses them.
    """
    why = "a mesh needs at least 2 samples each way"
    n_t = count(n_t, "n_t", minimum=2, why=why)
    if S is None:
        n_S = count(n_S, "n_S", minimum=2, why=why)
    else:
        S = real(S, "S").ravel()
        if S.size < 2:
            raise SwitchSurfError(f"S holds {S.size} track position(s): {why}", fix="give at least 2 values of S")
        if not np.all(np.diff(S) > 0):
            raise SwitchSurfError("S must increase", fix="sort the track positions and drop repeated ones")
    n = surface.n_segments
    segs = (np.arange(n) if segments is None else
            whole_numbers(segments, "segments", lo=0, hi=n - 1).ravel())
    g = _grid(surface, n_t, n_S, S, segs, as_progress(progress))
    m, ns, nt = g.points.shape[:3]
    idx = np.arange(m * ns * nt).reshape(m, ns, nt)
    # quad (S_i, t_j) -> (S_i, t_j+1) -> (S_i+1, t_j+1) -> (S_i+1, t_j); flip where the
    # orientation of the segment makes that clockwise seen from the normal side
    a, b = idx[:, :-1, :-1], idx[:, :-1, 1:]
    c, d = idx[:, 1:, 1:], idx[:, 1:, :-1]
    quads = np.stack([a, b, c, d], axis=-1)                      # (m, ns-1, nt-1, 4)
    P = g.points.reshape(-1, 3)
    N = g.normals.reshape(-1, 3)
    for i in range(m):
        q = quads[i].reshape(-1, 4)
        e1 = P[q[:, 1]] - P[q[:, 0]]
        e2 = P[q[:, 3]] - P[q[:, 0]]
        with np.errstate(invalid="ignore"):
            facing = np.einsum("qi,qi->q", np.cross(e1, e2), N[q[:, 0]])
        facing = facing[np.isfinite(facing)]
        if facing.size and np.median(facing) < 0:
            quads[i] = quads[i][..., ::-1]
    faces = quads.reshape(-1, 4)
    shape = (m, ns, nt)
    face_segment = np.repeat(segs, (ns - 1) * (nt - 1))
    vertex = dict(vertices=P, normals=N,
                  vertex_segment=np.broadcast_to(segs[:, None, None], shape).ravel().copy(),
                  vertex_t=np.broadcast_to(g.t[None, None, :], shape).ravel().copy(),
                  vertex_S=np.broadcast_to(g.S[None, :, None], shape).ravel().copy(),
                  local=g.local.reshape(-1, 2))
    ok = np.all(np.isfinite(P), axis=1) & np.all(np.isfinite(N), axis=1)
    if not np.all(ok):
        # undefined samples (absent parts): drop them and the quads that use them
        keep = np.all(ok[faces], axis=1)
        faces, face_segment = (np.cumsum(ok) - 1)[faces[keep]], face_segment[keep]
        vertex = {k: v[ok] for k, v in vertex.items()}
    return Mesh(faces=faces, face_segment=face_segment, **vertex)


def _grid(surface, n_t, n_S, S, segs, report):
    """``surface.grid`` evaluated a segment and a block of S at a time (each sample is independent of the
    others, so the result is the same), reporting each block."""
    S = np.linspace(*surface.S_range, int(n_S)) if S is None else np.asarray(S, dtype=float).ravel()
    blocks = np.array_split(np.arange(S.size), min(MESH_BLOCKS, S.size))
    total = segs.size * len(blocks)
    t = np.linspace(0.0, 1.0, int(n_t))
    points = np.empty((segs.size, S.size, t.size, 3))
    normals = np.empty_like(points)
    local = np.empty((segs.size, S.size, t.size, 2))
    report(0, total, "meshing")
    for i, j in enumerate(segs):
        for b, rows in enumerate(blocks):
            part = surface.grid(n_t=n_t, S=S[rows], segments=[j])
            points[i, rows], normals[i, rows], local[i, rows] = part.points[0], part.normals[0], part.local[0]
            report(i * len(blocks) + b + 1, total, "meshing")
    return SurfaceGrid(t=t, S=S, points=points, normals=normals, local=local)


def _fmt(a):
    return " ".join(repr(float(v)) for v in a)


def _check_mesh(mesh):
    """Refuse what is no :class:`Mesh` before a file is opened."""
    if not isinstance(mesh, Mesh):
        raise SwitchSurfError(f"mesh must be a Mesh, got {type(mesh).__name__}",
                              fix="make one with ss.surface_mesh(surface)")


def _write_lines(path, lines):
    """Write ``lines`` (an iterable of str), each ended by a newline, to ``path`` atomically."""
    path = pathlib.Path(as_path(path, error=SwitchSurfError))
    with atomic_write(path) as fh:
        for line in lines:
            fh.write(line + "\n")
    return path


def write_obj(path, mesh, *, name="switch_surface"):
    """Write a mesh as Wavefront OBJ with vertex normals, one group per segment.

    Numbers are written with full precision (``repr``), so reading back gives
    the same values. The file is written whole or not at all
    (:func:`switchsurf.files.atomic_write`).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write (replaced if it exists).
    mesh : Mesh
        The mesh (m), as :func:`surface_mesh` makes it.
    name : str
        The object's name, written as ``o name``.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    _check_mesh(mesh)

    def lines():
        yield f"# switchsurf surface mesh: {mesh.n_vertices} vertices, {mesh.n_faces} quads, metres"
        yield f"o {name}"
        for v in mesh.vertices:
            yield f"v {_fmt(v)}"
        for n in mesh.normals:
            yield f"vn {_fmt(n)}"
        for s in np.unique(mesh.face_segment):
            yield f"g segment_{segment_name(int(s))}"
            for f in mesh.faces[mesh.face_segment == s] + 1:
                yield "f " + " ".join(f"{i}//{i}" for i in f)

    return _write_lines(path, lines())


def write_vtk(path, mesh, *, title="switchsurf surface mesh"):
    """Write a mesh as legacy ASCII VTK polydata with normals and a segment field.

    The file is written whole or not at all (:func:`switchsurf.files.atomic_write`).
    Besides the normals, each vertex carries its track position ``S`` (m).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write (replaced if it exists).
    mesh : Mesh
        The mesh (m), as :func:`surface_mesh` makes it.
    title : str
        The file's title line (cut to VTK's 255 characters).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    _check_mesh(mesh)
    V, F = mesh.n_vertices, mesh.n_faces

    def lines():
        yield from ["# vtk DataFile Version 3.0", title[:255], "ASCII", "DATASET POLYDATA", f"POINTS {V} double"]
        for v in mesh.vertices:
            yield _fmt(v)
        yield f"POLYGONS {F} {5 * F}"
        for f in mesh.faces:
            yield "4 " + " ".join(str(int(i)) for i in f)
        yield f"CELL_DATA {F}"
        yield from ["SCALARS segment int 1", "LOOKUP_TABLE default"]
        for s in mesh.face_segment:
            yield str(int(s))
        yield f"POINT_DATA {V}"
        yield "NORMALS normals double"
        for n in mesh.normals:
            yield _fmt(n)
        yield from ["SCALARS S double 1", "LOOKUP_TABLE default"]
        for s in mesh.vertex_S:
            yield repr(float(s))

    return _write_lines(path, lines())


CSV_COLUMNS = ("segment", "t", "S", "x", "y", "z", "nx", "ny", "nz", "y_local", "z_local")


def _csv_row(row):
    """One CSV row of a vertex (without its newline)."""
    return str(int(row[0])) + "," + ",".join(repr(float(v)) for v in row[1:])


def write_csv(path, mesh):
    """Write the mesh vertices as CSV points (m) with one header row (see module doc).

    No comment lines, so spreadsheet programs and ParaView's CSV reader take
    the first row as column names. Segment 0 is the thesis's segment I. The
    file is written whole or not at all (:func:`switchsurf.files.atomic_write`):
    a run killed while writing leaves the previous file as it was.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write (replaced if it exists).
    mesh : Mesh
        The mesh (m), as :func:`surface_mesh` makes it.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    _check_mesh(mesh)
    cols = np.column_stack([mesh.vertex_segment, mesh.vertex_t, mesh.vertex_S, mesh.vertices,
                            mesh.normals, mesh.local])

    def lines():
        yield ",".join(CSV_COLUMNS)
        for row in cols:
            yield _csv_row(row)

    return _write_lines(path, lines())


_WRITERS = {".obj": write_obj, ".vtk": write_vtk, ".csv": write_csv}

#: File extensions :func:`write_mesh` understands.
MESH_FORMATS = tuple(_WRITERS)


def write_mesh(path, mesh):
    """Write a mesh in the format named by the file's extension (.obj, .vtk, .csv).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write; its extension (any case) is one of
        :data:`MESH_FORMATS`.
    mesh : Mesh
        The mesh (m), as :func:`surface_mesh` makes it.

    Returns
    -------
    pathlib.Path
        ``path``, as the writer of that format returns it.

    Raises
    ------
    SwitchSurfError
        An extension other than ``.obj``, ``.vtk`` or ``.csv``.
    """
    path = as_path(path, error=SwitchSurfError)
    ext = pathlib.Path(path).suffix.lower()
    if ext not in _WRITERS:
        raise SwitchSurfError(f"cannot tell the mesh format from {path!r}",
                              file=path, fix="name the file .obj, .vtk or .csv")
    return _WRITERS[ext](path, mesh)
