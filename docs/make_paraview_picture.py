"""Renders the last frame of a trajectory (beads.pvd + container.pvd) to a PNG with plain VTK, the way
the ParaView recipe in TRAJECTORIES.md shows it: beads as spheres of their radius, coloured by species,
inside the shaking cell, seen through the front plate.

  xvfb-run -a /usr/bin/python3 docs/make_paraview_picture.py outputs/NAME/trajectory docs/images/paraview_cell.png

Needs Debian python3-vtk9; VTK's Debian build draws through X, hence xvfb-run (Debian xvfb) on a
machine without a display.
"""
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkThreshold
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter, vtkDataSetMapper)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back end)

SPECIES_COLOURS = [(0.1, 0.7, 0.2), (0.9, 0.9, 0.85), (0.2, 0.4, 0.9), (0.9, 0.5, 0.1)]


def last_file(folder, series):
    sets = list(ET.parse(os.path.join(folder, series + ".pvd")).getroot().iter("DataSet"))
    if not sets:
        sys.exit(series + ".pvd lists no frames yet")
    return os.path.join(folder, sets[-1].get("file")), sets[-1].get("timestep")


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r


def main(folder, png):
    beads_path, t = last_file(folder, "beads")
    beads = read(beads_path)
    container = read(last_file(folder, "container")[0])
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)

    # One glyph actor per species: spheres of radius 1 scaled by the bead's radius.
    names = beads.GetOutput().GetFieldData().GetAbstractArray("species_names")
    sphere = vtkSphereSource()
    sphere.SetRadius(1)
    sphere.SetThetaResolution(16)
    sphere.SetPhiResolution(12)
    for s in range(names.GetNumberOfValues()):
        only = vtkThreshold()
        only.SetInputConnection(beads.GetOutputPort())
        only.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "species")
        only.SetLowerThreshold(s - 0.5)
        only.SetUpperThreshold(s + 0.5)
        glyph = vtkGlyph3D()
        glyph.SetInputConnection(only.GetOutputPort())
        glyph.SetSourceConnection(sphere.GetOutputPort())
        glyph.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "radius")
        glyph.SetScaleModeToScaleByScalar()
        glyph.SetScaleFactor(1)
        glyph.SetColorModeToColorByScale()
        glyph.OrientOff()
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(glyph.GetOutputPort())
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*SPECIES_COLOURS[s % len(SPECIES_COLOURS)])
        renderer.AddActor(actor)

    # The cell: walls and lid translucent grey, the plate outlines dark (part 3).
    for part, colour, opacity in ((None, (0.55, 0.55, 0.6), 0.35), (3, (0.15, 0.15, 0.2), 1.0)):
        mapper = vtkDataSetMapper()
        if part is None:
            mapper.SetInputConnection(container.GetOutputPort())
        else:
            outline = vtkThreshold()
            outline.SetInputConnection(container.GetOutputPort())
            outline.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "part")
            outline.SetLowerThreshold(part - 0.5)
            outline.SetUpperThreshold(part + 0.5)
            mapper.SetInputConnection(outline.GetOutputPort())
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*colour)
        actor.GetProperty().SetOpacity(opacity)
        actor.GetProperty().SetLineWidth(2)
        renderer.AddActor(actor)

    # Through the front plate (looking along -z), parallel projection, the cell filling the frame.
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    camera.SetParallelScale(camera.GetParallelScale() * 0.6)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(800, 400)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    tmp = png + ".tmp.png"
    writer.SetFileName(tmp)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    os.replace(tmp, png)
    print("wrote", png, "t =", t, "s")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
