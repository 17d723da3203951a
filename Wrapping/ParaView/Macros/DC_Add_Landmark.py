"""DC Add Landmark: a ParaView macro shipped with the densecorr plugin.

Adds the points selected on the active mesh to that mesh's landmarks, a
"DC Picked Landmarks" filter on it (created the first time), in the order
picked: select a point (Select Points On, or Interactive Select Points On,
then click), run the macro, select the next one, and so on. Each landmark is
called L1, L2, ... in the order added unless named in the filter's
LandmarkNames; type the closed paths into its ClosedPaths (e.g. "L1 L2 L3")
and any open paths (slits, from a landmark on a closed path to a tip) into
its OpenPaths (e.g. "L2 L4 L5").
Several points selected at once are added in the order of their ids. Connect
the landmarks to DC Dense Correspondence's SourceLandmarks and
TargetLandmarks, and save them with File > Save Data as 3D Slicer markups
(.mrk.json). Install it with Macros > Import new macro...
"""
from paraview import servermanager
from paraview.simple import (ClearSelection, Delete, ExtractSelection, GetActiveSource,
                             GetActiveViewOrCreate, GetSources, Render, SetActiveSource, Show)

PICKED = "DenseCorrPickedLandmarks"


def mesh_and_landmarks(active):
    """The mesh the points were picked on and its DC Picked Landmarks, if any."""
    if active.GetXMLName() == PICKED:
        return active.Input, active
    for proxy in GetSources().values():
        if proxy.GetXMLName() == PICKED and proxy.Input == active:
            return active, proxy
    return active, None


def selected_point_ids(mesh):
    """The ids of the points selected on ``mesh``, ascending."""
    selection = mesh.GetSelectionInput(mesh.Port)
    if selection is None:
        return []
    extracted = ExtractSelection(Input=mesh, Selection=selection)
    data = servermanager.Fetch(extracted)
    Delete(extracted)
    original = data.GetPointData().GetArray("vtkOriginalPointIds") if data else None
    if original is None:
        return []
    return sorted(int(original.GetValue(i)) for i in range(original.GetNumberOfTuples()))


def picked_landmarks_constructor():
    import paraview.simple as simple

    if not hasattr(simple, "DCPickedLandmarks"):
        # A plugin that the GUI's Plugin Manager loaded has its filters in
        # the proxy manager but not yet as paraview.simple functions.
        simple._add_functions(vars(simple))
    if not hasattr(simple, "DCPickedLandmarks"):
        raise RuntimeError("DC Add Landmark: load the DenseCorrespondence plugin first "
                           "(Tools > Manage Plugins)")
    return simple.DCPickedLandmarks


def add_landmark():
    active = GetActiveSource()
    if active is None:
        raise RuntimeError("DC Add Landmark: select a mesh in the Pipeline Browser first")
    mesh, landmarks = mesh_and_landmarks(active)
    ids = selected_point_ids(mesh)
    if not ids:
        raise RuntimeError("DC Add Landmark: no point is selected on %s: select one "
                           "(Select Points On) and run the macro again"
                           % servermanager.ProxyManager().GetProxyName("sources", mesh))
    if landmarks is None:
        landmarks = picked_landmarks_constructor()(Input=mesh)
        display = Show(landmarks, GetActiveViewOrCreate("RenderView"))
        display.PointSize = 8.0
        display.RenderPointsAsSpheres = 1
    known = list(landmarks.PointIds)
    added = [i for i in ids if i not in known]
    landmarks.PointIds = known + added
    ClearSelection(mesh)
    SetActiveSource(mesh)
    Render()
    for k, point in enumerate(added, start=len(known) + 1):
        print("DC Add Landmark: landmark %d (L%d unless named) at point %d" % (k, k, point))
    return landmarks


add_landmark()
