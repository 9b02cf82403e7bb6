"""Reads coarse-grained field files (.vti) back with VTK's own XML reader and prints what the C++ test
checks.

Usage: python3 read_vtk_field.py FILE.vti... Exit 3 when VTK is not importable (the test then skips).
Output lines (floats as repr: the shortest text that reads back to the same double):
  vti FILE NX NY NZ
  origin FILE X Y Z
  spacing FILE DX DY DZ
  pdata FILE NAME COMPONENTS V...        point arrays, tuple after tuple
  field FILE NAME V...                   FieldData arrays
"""
import os
import sys

try:
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
except ImportError:
    sys.exit(3)


def values(array):
    n = array.GetNumberOfTuples() * array.GetNumberOfComponents()
    return [repr(array.GetValue(i)) for i in range(n)]


def main(files):
    for path in files:
        reader = vtkXMLImageDataReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        name = os.path.basename(path)
        dims = image.GetDimensions()
        if dims[0] <= 0:
            print("error", name)
            continue
        print("vti", name, *dims)
        print("origin", name, *[repr(v) for v in image.GetOrigin()])
        print("spacing", name, *[repr(v) for v in image.GetSpacing()])
        pd = image.GetPointData()
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetArray(i)
            print("pdata", name, a.GetName(), a.GetNumberOfComponents(), *values(a))
        fd = image.GetFieldData()
        for i in range(fd.GetNumberOfArrays()):
            a = fd.GetArray(i)
            print("field", name, a.GetName(), *values(a))


if __name__ == "__main__":
    main(sys.argv[1:])
