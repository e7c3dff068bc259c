"""Reads DIR/particles.vtu with VTK's own XML reader and checks it against
DIR/particles.csv (the same run): the point and cell counts, one VTK_VERTEX
cell per particle, u the active scalars, the coordinates and the arrays u, w,
u_exact equal to the CSV's doubles (both have 17 significant digits), and
error = u - u_exact.  Usage: check_vtu.py DIR.  Exit 0 when all hold."""
import csv
import sys

import vtk

d = sys.argv[1]
with open(d + "/particles.csv") as f:
    rows = list(csv.DictReader(f))
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(d + "/particles.vtu")
reader.Update()
grid = reader.GetOutput()
failures = []


def check(what, ok):
    if not ok:
        failures.append(what)


n = len(rows)
check("at least one particle", n > 0)
check(f"points: {grid.GetNumberOfPoints()} in the .vtu, {n} in the .csv", grid.GetNumberOfPoints() == n)
check(f"cells: {grid.GetNumberOfCells()}, expected {n}", grid.GetNumberOfCells() == n)
point_data = grid.GetPointData()
active = point_data.GetScalars()
check("active scalars u", active is not None and active.GetName() == "u")
axes = [a for a in ("x", "y", "z") if a in rows[0]]
arrays = {name: point_data.GetArray(name) for name in ("u", "w", "u_exact", "error")}
for name, a in arrays.items():
    check(f"array {name} present with {n} values", a is not None and a.GetNumberOfTuples() == n)
if not failures:
    for k, row in enumerate(rows):
        cell = grid.GetCell(k)
        check(f"cell {k}: a VTK_VERTEX of point {k}",
              cell.GetCellType() == vtk.VTK_VERTEX and cell.GetNumberOfPoints() == 1 and cell.GetPointId(0) == k)
        p = grid.GetPoint(k)
        for i in range(3):
            expected = float(row[axes[i]]) if i < len(axes) else 0.0
            check(f"point {k} coordinate {i}: {p[i]!r} != {expected!r}", p[i] == expected)
        for name in ("u", "w", "u_exact"):
            v = arrays[name].GetValue(k)
            check(f"point {k} {name}: {v!r} != {row[name]}", v == float(row[name]))
        e = arrays["error"].GetValue(k)
        check(f"point {k} error: {e!r} != u - u_exact", e == float(row["u"]) - float(row["u_exact"]))
for f in failures[:20]:
    print("check_vtu:", f)
if not failures:
    print(f"check_vtu: {n} particles of {d}/particles.vtu equal to particles.csv")
sys.exit(1 if failures else 0)
