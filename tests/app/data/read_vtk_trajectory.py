"""Reads a trajectory folder back with VTK's own XML reader and prints what the C++ test checks.

Usage: python3 read_vtk_trajectory.py DIR. Exit 3 when VTK is not importable (the test then skips).
Output lines (floats as repr: the shortest text that reads back to the same double):
  pvd SERIES TIME FILE                    one per DataSet of SERIES.pvd (beads, container, cell)
  vtp FILE POINTS VERTS LINES POLYS       each file once, however many DataSets list it
  scalars FILE NAME                       the active point scalars (when set)
  field FILE NAME V...                    FieldData arrays (strings for species_names)
  pdata FILE NAME COMPONENTS V...         point arrays, tuple after tuple
  points FILE V...                        x y z of each point
  cell FILE INDEX TYPE PART XMIN XMAX YMIN YMAX ZMIN ZMAX   container cells (part: cell array)
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkCommonCore import vtkStringArray
except ImportError:
    sys.exit(3)


def values(array):
    if isinstance(array, vtkStringArray):
        return [array.GetValue(i) for i in range(array.GetNumberOfValues())]
    n = array.GetNumberOfTuples() * array.GetNumberOfComponents()
    return [repr(array.GetValue(i)) for i in range(n)]


def main(folder):
    seen = set()
    for series in ("beads", "container", "cell"):
        path = os.path.join(folder, series + ".pvd")
        for ds in ET.parse(path).getroot().iter("DataSet"):
            print("pvd", series, ds.get("timestep"), ds.get("file"))
            if ds.get("file") not in seen:
                seen.add(ds.get("file"))
                read(folder, ds.get("file"))


def read(folder, name):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(folder, name))
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit("VTK could not read " + name)
    pd = reader.GetOutput()
    print("vtp", name, pd.GetNumberOfPoints(), pd.GetNumberOfVerts(), pd.GetNumberOfLines(), pd.GetNumberOfPolys())
    fd = pd.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        print("field", name, a.GetName(), *values(a))
    pdata = pd.GetPointData()
    if pdata.GetScalars() is not None:
        print("scalars", name, pdata.GetScalars().GetName())
    for i in range(pdata.GetNumberOfArrays()):
        a = pdata.GetArray(i)
        print("pdata", name, a.GetName(), a.GetNumberOfComponents(), *values(a))
    pts = pd.GetPoints()
    if pts is not None:
        print("points", name, *values(pts.GetData()))
    part = pd.GetCellData().GetArray("part")
    if part is not None:
        for c in range(pd.GetNumberOfCells()):
            b = pd.GetCell(c).GetBounds()
            print("cell", name, c, pd.GetCellType(c), int(part.GetValue(c)), *[repr(x) for x in b])


if __name__ == "__main__":
    main(sys.argv[1])
