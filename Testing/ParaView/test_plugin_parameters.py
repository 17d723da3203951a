"""pvbatch: every property of every densecorr filter is in the plugin's XML,
documented, with the filter's default (issue 12); the composite groups its
stage parameters (Cut, Flatten, Align, Correspondence), shows enums as
enumerations and booleans as check boxes, and forwards each to its stages."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_session import load_plugin  # noqa: E402

load_plugin(globals())

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
failures = []
checked = {}


def check(condition, message):
    if not condition:
        failures.append(message)


def vtk_properties(obj):
    """The properties the filter's own class declares: a Set/Get pair, less
    the SetXToY convenience setters."""
    own = set(vars(type(obj)))
    names = {m[3:] for m in own if m.startswith("Set") and "Get" + m[3:] in own}
    return {n for n in names if not any(n != p and n.startswith(p + "To") for p in names)}


source = DCMeshReader(FileName=os.path.join(MESHES, "sphere.off"))
target = DCMeshReader(FileName=os.path.join(MESHES, "ellipsoid.off"))
cutter = DCPathCutter(Input=source)
flattener = DCABFFlattener(Input=cutter)
transfer = DCBoundaryTransfer(Source=flattener, Target=flattener)
cage = DCCageDeformer(Source=transfer, Target=transfer)
refiner = DCMapRefiner(Source=cage, Target=cage)
extractor = DCCorrespondenceExtractor(Source=refiner, Target=refiner)
evaluator = DCIsopointEvaluator(SourceToTarget=extractor, TargetToSource=extractor)
job = DCDenseCorrespondence(Source=source, Target=target)

for proxy in (source, cutter, flattener, transfer, cage, refiner, extractor, evaluator, job):
    sm = proxy.SMProxy
    obj = proxy.GetClientSideObject()
    fresh = obj.NewInstance()  # the class's own defaults, not the XML's
    label = sm.GetXMLName()
    iterator = sm.NewPropertyIterator()
    xml = {}
    iterator.Begin()
    while not iterator.IsAtEnd():
        xml[iterator.GetKey()] = iterator.GetProperty()
        iterator.Next()
    properties = vtk_properties(obj)
    checked[label] = len(properties)
    check(properties, "%s: no properties found on %s" % (label, obj.GetClassName()))
    for name in sorted(properties):
        check(name in xml, "%s: %s has no XML property %s" % (label, obj.GetClassName(), name))
    for name, prop in xml.items():
        if prop.IsA("vtkSMInputProperty") or prop.GetInformationOnly():
            continue
        doc = prop.GetDocumentation()
        check(doc is not None and doc.GetDescription() and doc.GetDescription().strip(),
              "%s.%s has no documentation" % (label, name))
        if prop.IsA("vtkSMIntVectorProperty") or prop.IsA("vtkSMDoubleVectorProperty"):
            expected = getattr(fresh, "Get" + name)()
            check(prop.GetElement(0) == expected,
                  "%s.%s: XML default %r, the class's %r" % (label, name, prop.GetElement(0),
                                                             expected))
            if isinstance(expected, bool):
                check(prop.FindDomain("vtkSMBooleanDomain") is not None,
                      "%s.%s is a bool without a BooleanDomain" % (label, name))
            if hasattr(fresh, "Get%sMinValue" % name) and prop.IsA("vtkSMIntVectorProperty"):
                has_enum = prop.FindDomain("vtkSMEnumerationDomain") is not None
                has_range = prop.FindDomain("vtkSMIntRangeDomain") is not None
                check(has_enum or has_range, "%s.%s has neither an enumeration nor a range"
                      % (label, name))

# The composite: its groups, enumerations and advanced properties.
sm = job.SMProxy
groups = {}
for g in range(sm.GetNumberOfPropertyGroups()):
    group = sm.GetPropertyGroup(g)
    groups[group.GetXMLLabel()] = [sm.GetPropertyName(group.GetProperty(p))
                                   for p in range(group.GetNumberOfProperties())]
check(groups == {
    "Cut": ["GeodesicMethod", "FillHoles", "AutomaticSlits", "AllowNonDiskParts", "Snap"],
    "Flatten": ["MaximumIterations", "MinimumAngle", "MaximumAngle"],
    "Align": ["Reference", "MaximumSteps"],
    "Refine": ["Refine", "RefinementMaximumIterations", "RefinementRelativeDecrease"],
    "Correspondence": ["OutsideTolerance"]}, "composite's property groups: %s" % groups)
for name in ("GeodesicMethod", "Reference"):
    check(sm.GetProperty(name).FindDomain("vtkSMEnumerationDomain") is not None,
          "composite %s is not an enumeration" % name)
for name in ("AllowNonDiskParts", "Snap", "MaximumIterations", "MinimumAngle", "MaximumAngle",
             "MaximumSteps", "RefinementMaximumIterations", "RefinementRelativeDecrease",
             "OutsideTolerance"):
    check(sm.GetProperty(name).GetPanelVisibility() == "advanced",
          "composite %s is not advanced" % name)
for name in ("GeodesicMethod", "FillHoles", "AutomaticSlits", "Reference", "Refine"):
    check(sm.GetProperty(name).GetPanelVisibility() != "advanced",
          "composite %s is advanced" % name)
from vtkmodules.vtkCommonCore import VTK_DOUBLE_MAX  # noqa: E402

check(job.GetClientSideObject().NewInstance().GetOutsideTolerance() == VTK_DOUBLE_MAX,
      "the composite's OutsideTolerance is not off by default")

# Each property reaches its stage.
job.LandmarkFileName = LANDMARKS
job.GeodesicMethod = "Edge Dijkstra"
job.AllowNonDiskParts = 1
job.FillHoles = 0
job.AutomaticSlits = 0
job.Snap = 0.05
job.MaximumIterations = 0
job.MinimumAngle = 5
job.MaximumAngle = 170
job.Reference = "Source"
job.MaximumSteps = 777
job.Refine = 1
job.RefinementMaximumIterations = 7
job.RefinementRelativeDecrease = 0.25
job.OutsideTolerance = 0.5
job.UpdatePipeline()
composite = job.GetClientSideObject()
check(composite.GetLastError() == "", "the map failed: %s" % composite.GetLastError())
check(not composite.GetAutomaticSlits(), "AutomaticSlits did not reach the composite")
stages = {
    "GetGeodesicMethod": (0, (0, 1)), "GetAllowNonDiskParts": (True, (0, 1)),
    "GetFillHoles": (False, (0, 1)), "GetSnap": (0.05, (0, 1)),
    "GetMaximumIterations": (0, (2, 3)), "GetMinimumAngle": (5.0, (2, 3)),
    "GetMaximumAngle": (170.0, (2, 3)), "GetReference": (1, (4,)),
    "GetMaximumSteps": (777, (5,)), "GetOutsideTolerance": (0.5, (7,))}
refinement = {"GetMaximumIterations": 7, "GetRelativeDecrease": 0.25}
for getter, (expected, indices) in stages.items():
    for s in indices:
        value = getattr(composite.GetStage(s), getter)()
        check(value == expected, "%s of %s: %r, expected %r"
              % (getter, composite.GetStageName(s), value, expected))
for getter, expected in refinement.items():
    value = getattr(composite.GetStage(composite.MAP_REFINEMENT), getter)()
    check(value == expected, "%s of the map refinement: %r, expected %r" % (getter, value, expected))
check(composite.GetAlignedSource().GetFieldData().GetArray("PartRefined") is not None,
      "Refine on did not run the map refiner")
iterations = composite.GetFlatSource().GetFieldData().GetArray("PartIterations")
check(iterations is not None and iterations.GetRange() == (0.0, 0.0),
      "MaximumIterations 0 did not stop ABF++")
gave = composite.GetAlignedSource().GetFieldData().GetArray("PartGaveBoundary")
check(gave is not None and gave.GetRange() == (1.0, 1.0), "Reference Source was not followed")
forward = servermanager.Fetch(job, idx=0)
check(forward.GetNumberOfPoints() == 162, "%d mapped points" % forward.GetNumberOfPoints())

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("plugin parameters: properties per proxy %s; the composite's groups %s"
      % (checked, sorted(groups)))
