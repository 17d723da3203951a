"""Renders segmented meshes side by side, coloured by part, with their paths.

usage: /usr/bin/python3 Scripts/picture_cut.py OUT.png CUT_DIR
where CUT_DIR holds what `densecorr cut SOURCE TARGET ... --output CUT_DIR`
wrote. Renders offscreen (no display needed).
"""
import os
import sys

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkTubeFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def part_colours(parts):
    table = vtkLookupTable()
    table.SetNumberOfTableValues(max(parts, 1))
    palette = [(0.90, 0.62, 0.35), (0.45, 0.68, 0.85), (0.60, 0.80, 0.50), (0.85, 0.55, 0.70),
               (0.75, 0.75, 0.45), (0.55, 0.55, 0.80)]
    for i in range(max(parts, 1)):
        r, g, b = palette[i % len(palette)]
        table.SetTableValue(i, r, g, b, 1.0)
    table.SetTableRange(0, max(parts - 1, 1))
    table.Build()
    return table


def renderer_for(mesh, paths, viewport):
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(1, 1, 1)
    parts = int(mesh.GetCellData().GetArray("PartId").GetRange()[1]) + 1
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("PartId")
    mapper.SetLookupTable(part_colours(parts))
    mapper.SetScalarRange(0, max(parts - 1, 1))
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    tubes = vtkTubeFilter()
    tubes.SetInputData(paths)
    tubes.SetRadius(0.004 * mesh.GetLength())
    tubes.SetNumberOfSides(8)
    tube_mapper = vtkPolyDataMapper()
    tube_mapper.SetInputConnection(tubes.GetOutputPort())
    tube_mapper.ScalarVisibilityOff()
    tube_actor = vtkActor()
    tube_actor.SetMapper(tube_mapper)
    tube_actor.GetProperty().SetColor(0.15, 0.15, 0.15)
    renderer.AddActor(tube_actor)
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Azimuth(30)
    camera.Elevation(20)
    renderer.ResetCamera()
    camera.Zoom(1.3)
    return renderer


def main(out_png, cut_dir):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(1200, 500)
    for side, viewport in (("source", (0.0, 0.0, 0.5, 1.0)), ("target", (0.5, 0.0, 1.0, 1.0))):
        mesh = read(os.path.join(cut_dir, side + "_cut.vtp"))
        paths = read(os.path.join(cut_dir, side + "_paths.vtp"))
        window.AddRenderer(renderer_for(mesh, paths, viewport))
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(out_png)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
