"""The ParaView recipe of TRAJECTORIES.md as a script: the last frame of a trajectory (beads.pvd +
container.pvd), beads as Point Gaussian spheres of their radius coloured by species, inside the cell,
seen through the front plate, saved as a PNG.

  pvpython docs/make_paraview_picture.py outputs/NAME/trajectory docs/images/paraview_cell.png

Needs Debian paraview. Its pvpython draws through X: on a machine without a display, start a virtual
one first (Debian xvfb): `Xvfb :77 & DISPLAY=:77 pvpython ...`.
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveCamera, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, PVDReader, Render, ResetCamera, SaveScreenshot, Show)

SPECIES_COLOURS = [0.1, 0.7, 0.2, 0.85, 0.85, 0.8, 0.2, 0.4, 0.9, 0.9, 0.5, 0.1]  # r g b per species


def main(folder, png):
    beads = PVDReader(FileName=os.path.join(folder, "beads.pvd"))
    cell = PVDReader(FileName=os.path.join(folder, "container.pvd"))
    view = GetActiveViewOrCreate("RenderView")

    # Beads: spheres whose radius is the radius array (metres), one colour per species.
    b = Show(beads, view)
    b.SetRepresentationType("Point Gaussian")
    b.ShaderPreset = "Sphere"
    b.ScaleByArray = 1
    b.SetScaleArray = ["POINTS", "radius"]
    b.UseScaleFunction = 0
    b.GaussianRadius = 1.0
    ColorBy(b, ("POINTS", "species"))
    lut = GetColorTransferFunction("species")
    lut.InterpretValuesAsCategories = 1
    names = beads.FieldData["species_names"]
    count = names.GetNumberOfTuples() if names is not None else 2
    lut.Annotations = [str(v) for s in range(count) for v in (s, s)]
    lut.IndexedColors = SPECIES_COLOURS[: 3 * count]

    # The cell: base, end walls and lid edge-on, plate outlines, all dark grey.
    c = Show(cell, view)
    c.ColorArrayName = ["POINTS", ""]
    c.DiffuseColor = c.AmbientColor = [0.3, 0.3, 0.35]
    c.LineWidth = 2

    # Through the front plate, parallel projection, at the last frame.
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    view.CameraPosition = [0, 0, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = beads.TimestepValues[-1] if beads.TimestepValues else 0
    ResetCamera()
    GetActiveCamera().Zoom(1.7)
    Render()
    tmp = png + ".tmp.png"
    SaveScreenshot(tmp, view, ImageResolution=[800, 400])
    os.replace(tmp, png)
    print("wrote", png, "t =", scene.AnimationTime, "s")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
