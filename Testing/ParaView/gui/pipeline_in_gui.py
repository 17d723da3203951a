"""Run inside the ParaView GUI (paraview --script=... --exit) by
run_gui_test.py: loads the plugin, builds the pipeline a ParaView user
builds (two meshes, landmarks picked on each with the plugin's macro "DC Add
Landmark", the map, a label carried through it, the source morphed halfway),
renders it in the GUI's own render view and compares the picture with the
baseline; checks that the picked landmarks map as the landmark file does and
save as 3D Slicer markups. Writes what it found to $DENSECORR_GUI_RESULT as
JSON: the GUI has no exit status of its own to give."""
import json
import os
import traceback

RESULT = os.environ["DENSECORR_GUI_RESULT"]
OUTPUT = os.path.dirname(RESULT)
SCREENSHOT = os.path.join(OUTPUT, "gui_pipeline.png")
MACRO = os.environ["DENSECORR_GUI_MACRO"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")


def pick_landmarks(mesh, side):
    """Picks the landmark file's vertices of ``side`` on ``mesh`` one at a
    time, as a user would, running the macro after each; names them as the
    file does, and types the file's closed paths on the source only."""
    from paraview.simple import SelectIDs, SetActiveSource

    with open(LANDMARKS) as f:
        file = json.load(f)
    for landmark in file["landmarks"]:
        SelectIDs(IDs=[0, landmark[side]["vertex"]], FieldType="POINT", Source=mesh)
        SetActiveSource(mesh)
        with open(MACRO) as f:
            namespace = {"__name__": "__main__"}
            exec(compile(f.read(), MACRO, "exec"), namespace)
    picked = namespace["mesh_and_landmarks"](mesh)[1]
    picked.LandmarkNames = [landmark["name"] for landmark in file["landmarks"]]
    if side == "source":
        picked.ClosedPaths = [" ".join(path) for path in file["closed_paths"]]
        if file.get("open_paths"):
            picked.OpenPaths = [" ".join(path) for path in file["open_paths"]]
    return picked


def build_and_render(result):
    from paraview.simple import (LoadPlugin, Calculator, OutputPort, GetActiveViewOrCreate,
                                 Show, Hide, ColorBy, GetColorTransferFunction, Render,
                                 SaveScreenshot, SaveData, CreateView, SetActiveView, Delete)
    LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=globals())
    meshes = os.environ["DENSECORR_CGAL_MESHES"]
    view = GetActiveViewOrCreate("RenderView")
    source = DCMeshReader(FileName=os.path.join(meshes, "sphere.off"))  # noqa: F821
    target = DCMeshReader(FileName=os.path.join(meshes, "ellipsoid.off"))  # noqa: F821
    # Picked in a view of their own, so that the picture's view starts as
    # the baseline's did.
    picking = CreateView("RenderView")
    SetActiveView(picking)
    picked = []
    for mesh in (source, target):
        Show(mesh, picking)
        Render(picking)
        picked.append(pick_landmarks(mesh, "source" if mesh == source else "target"))
        Hide(mesh, picking)
    Delete(picking)
    SetActiveView(view)
    job = DCDenseCorrespondence(Source=source, Target=target,  # noqa: F821
                                SourceLandmarks=picked[0], TargetLandmarks=picked[1])
    by_file = DCDenseCorrespondence(Source=source, Target=target,  # noqa: F821
                                    LandmarkFileName=LANDMARKS)
    result["picked_vs_file"] = largest_difference(job, by_file)
    markups = os.path.join(OUTPUT, "source_picked.mrk.json")
    SaveData(markups, proxy=picked[0])
    with open(markups) as f:
        result["markups_curves"] = sum(m["type"] == "ClosedCurve" for m in json.load(f)["markups"])
    labelled = Calculator(Input=source, ResultArrayName="Side", ResultArrayType="Int",
                          Function="coordsX > 0")
    carried = DCAttributeTransfer(Mesh=labelled, Map=OutputPort(job, 1))  # noqa: F821
    morphed = DCMorph(Input=OutputPort(job, 0), Blend=0.5)  # noqa: F821
    view.OrientationAxesVisibility = 0
    display = Show(carried, view)
    ColorBy(display, ("POINTS", "Side"))
    GetColorTransferFunction("Side").RescaleTransferFunction(0.0, 1.0)
    Show(morphed, view).Position = [1.5, 0.0, 0.0]
    # The GUI resets the camera of a view at its first render: the camera is
    # set after it, so that the picture is taken from where it says.
    Render(view)
    view.CameraViewAngle = 30.0
    view.CameraPosition = [0.75, -6.0, 1.0]
    view.CameraFocalPoint = [0.75, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    SaveScreenshot(SCREENSHOT, view, ImageResolution=[600, 400])
    return job


def largest_difference(job, reference):
    """The largest difference between the two jobs' maps (TargetPoint, SourcePoint)."""
    from paraview import servermanager

    largest = 0.0
    for port, name in ((0, "TargetPoint"), (1, "SourcePoint")):
        a, b = (servermanager.Fetch(j, idx=port) for j in (job, reference))
        x, y = (d.GetPointData().GetArray(name) for d in (a, b))
        for i in range(x.GetNumberOfTuples()):
            largest = max(largest, max(abs(p - q) for p, q in zip(x.GetTuple3(i), y.GetTuple3(i))))
    return largest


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
    job = build_and_render(result)
    composite = job.GetClientSideObject()
    result["map_error"] = composite.GetLastError() if hasattr(composite, "GetLastError") else ""
    result["error"] = difference(os.environ["DENSECORR_GUI_BASELINE"])
    result["ok"] = (not result["map_error"] and result["picked_vs_file"] <= 1e-9 and
                    result["markups_curves"] == 1 and
                    result["error"] <= float(os.environ["DENSECORR_GUI_THRESHOLD"]))
except Exception:
    result["exception"] = traceback.format_exc()
with open(RESULT, "w") as f:
    json.dump(result, f)
