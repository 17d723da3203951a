"""pvbatch: DC Landmark Reader on each mesh feeding DC Dense Correspondence's
landmark inputs maps as the landmark file does, and so do points picked on
the bundled heads (selected, extracted, named); the example state file
(Data/heads/heads_pipeline.pvsm) opens and runs its pipeline."""
import json
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_session import load_plugin  # noqa: E402

load_plugin(globals())
MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
HEADS = os.path.join(os.environ["DENSECORR_DATA"], "heads")
failures = []


def largest_difference(job, reference):
    largest = 0.0
    for port, name in ((0, "TargetPoint"), (1, "SourcePoint")):
        arrays = [servermanager.Fetch(j, idx=port).GetPointData().GetArray(name)
                  for j in (job, reference)]
        if None in arrays:
            return float("inf")
        for i in range(arrays[0].GetNumberOfTuples()):
            largest = max([largest] + [abs(p - q) for p, q in
                                       zip(arrays[0].GetTuple3(i), arrays[1].GetTuple3(i))])
    return largest


source = DCMeshReader(FileName=os.path.join(MESHES, "sphere.off"))  # noqa: F405
target = DCMeshReader(FileName=os.path.join(MESHES, "ellipsoid.off"))  # noqa: F405
landmarks = [DCLandmarkReader(Input=mesh, FileName=LANDMARKS, Side=side)  # noqa: F405
             for mesh, side in ((source, "Source"), (target, "Target"))]
by_data = DCDenseCorrespondence(Source=source, Target=target,  # noqa: F405
                                SourceLandmarks=landmarks[0], TargetLandmarks=landmarks[1])
by_file = DCDenseCorrespondence(Source=source, Target=target,  # noqa: F405
                                LandmarkFileName=LANDMARKS)
difference = largest_difference(by_data, by_file)
if not difference <= 1e-9:
    failures.append("landmarks read onto the meshes map %g away from the file's" % difference)
names = servermanager.Fetch(landmarks[0]).GetPointData().GetAbstractArray("LandmarkName")
if names is None or names.GetValue(5) != "north":
    failures.append("DC Landmark Reader gives no LandmarkName 'north' at landmark 5")

# Points picked in ParaView: the heads' landmark vertices selected in a view,
# extracted (Extract Selection orders them by id) and named, map the bundled
# example as its landmark file does.
with open(os.path.join(HEADS, "heads.landmarks.json")) as f:
    entries = json.load(f)["landmarks"]
heads = [DCMeshReader(FileName=os.path.join(HEADS, name))  # noqa: F405
         for name in ("lion-head.off", "mannequin-devil.off")]
picked = []
for mesh, side in zip(heads, ("source", "target")):
    # The selection a pick in the view makes (pvbatch has no display to pick in).
    by_id = sorted(entries, key=lambda entry: entry[side]["vertex"])
    selection = IDSelectionSource(  # noqa: F405
        IDs=[value for entry in by_id for value in (0, entry[side]["vertex"])], FieldType="POINT")
    extracted = ExtractSelection(Input=mesh, Selection=selection)  # noqa: F405
    picked.append(DCPickedLandmarks(Input=extracted,  # noqa: F405
                                    LandmarkNames=[entry["name"] for entry in by_id]))
by_picks = DCDenseCorrespondence(Source=heads[0], Target=heads[1],  # noqa: F405
                                 SourceLandmarks=picked[0], TargetLandmarks=picked[1])
by_heads_file = DCDenseCorrespondence(Source=heads[0], Target=heads[1],  # noqa: F405
                                      LandmarkFileName=os.path.join(HEADS, "heads.landmarks.json"))
difference = largest_difference(by_picks, by_heads_file)
if not difference <= 1e-9:
    failures.append("points picked on the heads map %g away from heads.landmarks.json" % difference)

ResetSession()  # noqa: F405
LoadPlugin(os.environ["DENSECORR_PLUGIN"], remote=False, ns=globals())
LoadState(os.path.join(HEADS, "heads_pipeline.pvsm"), data_directory=HEADS,  # noqa: F405
          restrict_to_data_directory=True)
carried = FindSource("height on the mannequin")  # noqa: F405
job = FindSource("map")  # noqa: F405
if carried is None or job is None:
    failures.append("the state has no 'map' or 'height on the mannequin'")
else:
    for proxy in (FindSource("lion-head.off"), FindSource("source landmarks")):  # noqa: F405
        if not os.path.exists(proxy.FileName):
            failures.append("the state's %s was not found under Data/heads" % proxy.FileName)
    result = servermanager.Fetch(carried)
    height = result.GetPointData().GetArray("Height")
    if height is None or result.GetNumberOfPoints() != 12977:
        failures.append("the state's transfer gives no Height on the mannequin's 12977 points")
    elif job.GetClientSideObject().GetLastError():
        failures.append(job.GetClientSideObject().GetLastError())

for failure in failures:
    print("FAILED:", failure)
sys.exit(1 if failures else 0)
