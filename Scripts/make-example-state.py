"""Writes Data/heads/heads_pipeline.pvsm, the ParaView state of the README's
example as a pipeline: run it with pvpython (the densecorr plugin built) as
    pvpython Scripts/make-example-state.py build/lib/paraview-plugins/DenseCorrespondence/DenseCorrespondence.so
whenever the plugin's proxies change. Open the state in ParaView with File >
Load State, from the repository's root as it is, or from anywhere with
"Search files under specified directory" (the state's own)."""
import os
import sys

from paraview.simple import (Calculator, ColorBy, GetActiveViewOrCreate, LoadPlugin, OutputPort,
                             RenameSource, ResetCamera, SaveState, Show)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
HEADS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "heads")
HEADS = os.path.normpath(HEADS)


def named(proxy, name):
    RenameSource(name, proxy)
    return proxy


landmark_file = os.path.join(HEADS, "heads.landmarks.json")
source = named(DCMeshReader(FileName=os.path.join(HEADS, "lion-head.off")), "lion-head.off")  # noqa: F821
target = named(DCMeshReader(FileName=os.path.join(HEADS, "mannequin-devil.off")),  # noqa: F821
               "mannequin-devil.off")
landmarks = [named(DCLandmarkReader(Input=mesh, FileName=landmark_file, Side=side),  # noqa: F821
                   "%s landmarks" % side.lower())
             for mesh, side in ((source, "Source"), (target, "Target"))]
job = named(DCDenseCorrespondence(Source=source, Target=target,  # noqa: F821
                                  SourceLandmarks=landmarks[0], TargetLandmarks=landmarks[1]),
            "map")
height = named(Calculator(Input=source, ResultArrayName="Height", Function="coordsZ"),
               "lion height")
carried = named(DCAttributeTransfer(Mesh=height, Map=OutputPort(job, 1)),  # noqa: F821
                "height on the mannequin")
carried.ArrayNames = ["Height"]
morphed = named(DCMorph(Input=OutputPort(job, 0), Blend=0.5), "lion halfway")  # noqa: F821

view = GetActiveViewOrCreate("RenderView")
ColorBy(Show(carried, view), ("POINTS", "Height"))
Show(morphed, view).Position = [60.0, 0.0, 0.0]
for proxy in landmarks:
    display = Show(proxy, view)
    display.PointSize = 10.0
    display.RenderPointsAsSpheres = 1
ResetCamera(view)
state = os.path.join(HEADS, "heads_pipeline.pvsm")
SaveState(state)
# Paths relative to the repository, not to this machine: the state opens as
# it is from the repository's root, and anywhere with ParaView's search
# under the state's directory.
with open(state) as f:
    text = f.read().replace('value="%s%s' % (HEADS, os.sep), 'value="Data/heads/')
with open(state, "w") as f:
    f.write(text)
print("wrote", state)
