"""Run inside the ParaView GUI (paraview --script=... --exit) by
run_gui_test.py: loads the plugin, builds the pipeline a ParaView user
builds (two meshes, the map, a label carried through it, the source morphed
halfway), renders it in the GUI's own render view and compares the picture
with the baseline. Writes what it found to $DENSECORR_GUI_RESULT as JSON:
the GUI has no exit status of its own to give."""
import json
import os
import traceback

RESULT = os.environ["DENSECORR_GUI_RESULT"]
SCREENSHOT = os.path.join(os.path.dirname(RESULT), "gui_pipeline.png")


def build_and_render():
    from paraview.simple import (LoadPlugin, Calculator, OutputPort, GetActiveViewOrCreate,
                                 Show, ColorBy, GetColorTransferFunction, Render,
                                 SaveScreenshot)
    LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=globals())
    meshes = os.environ["DENSECORR_CGAL_MESHES"]
    landmarks = os.path.join(os.environ["DENSECORR_TESTING_DATA"],
                             "sphere_ellipsoid.landmarks.json")
    source = DCMeshReader(FileName=os.path.join(meshes, "sphere.off"))  # noqa: F821
    target = DCMeshReader(FileName=os.path.join(meshes, "ellipsoid.off"))  # noqa: F821
    job = DCDenseCorrespondence(Source=source, Target=target,  # noqa: F821
                                LandmarkFileName=landmarks)
    labelled = Calculator(Input=source, ResultArrayName="Side", ResultArrayType="Int",
                          Function="coordsX > 0")
    carried = DCAttributeTransfer(Mesh=labelled, Map=OutputPort(job, 1))  # noqa: F821
    morphed = DCMorph(Input=OutputPort(job, 0), Blend=0.5)  # noqa: F821
    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = Show(carried, view)
    ColorBy(display, ("POINTS", "Side"))
    GetColorTransferFunction("Side").RescaleTransferFunction(0.0, 1.0)
    Show(morphed, view).Position = [1.5, 0.0, 0.0]
    view.CameraPosition = [0.75, -6.0, 1.0]
    view.CameraFocalPoint = [0.75, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    SaveScreenshot(SCREENSHOT, view, ImageResolution=[600, 400])
    return job


def difference(baseline):
    from vtkmodules.vtkImagingCore import vtkImageDifference  # noqa: F401
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageDifference as Difference

    readers = []
    for path in (SCREENSHOT, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        readers.append(reader)
    compare = Difference()
    compare.SetInputConnection(readers[0].GetOutputPort())
    compare.SetImageConnection(readers[1].GetOutputPort())
    compare.Update()
    return compare.GetThresholdedError()


result = {"ok": False}
try:
    job = build_and_render()
    composite = job.GetClientSideObject()
    result["map_error"] = composite.GetLastError() if hasattr(composite, "GetLastError") else ""
    result["error"] = difference(os.environ["DENSECORR_GUI_BASELINE"])
    result["ok"] = not result["map_error"] and result["error"] <= float(
        os.environ["DENSECORR_GUI_THRESHOLD"])
except Exception:
    result["exception"] = traceback.format_exc()
with open(RESULT, "w") as f:
    json.dump(result, f)
