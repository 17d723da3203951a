"""pvbatch: DC Attribute Transfer's Transfer Texture Coordinates carries a
textured .obj's texture (read by DC Mesh Reader as point TCoords) onto the
other mesh of a map, and fails naming the vertex of a texture seam; the
property panels of DC Attribute Transfer, DC Morph and DC Mesh Reader are
grouped, the rarely used properties advanced."""
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

from plugin_session import load_plugin  # noqa: E402

load_plugin(globals())

MESHES = os.environ["DENSECORR_CGAL_MESHES"]
OUTPUT = os.environ["DENSECORR_TEST_OUTPUT"]
LANDMARKS = os.path.join(os.environ["DENSECORR_TESTING_DATA"], "sphere_ellipsoid.landmarks.json")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def write_obj(mesh, path, seam=False):
    """`mesh` as an .obj with (u, v) = 0.5 + 0.5 (x, y) at each vertex, one
    vt per vertex; with `seam` the first face gives its first corner another."""
    n = mesh.GetNumberOfPoints()
    lines = ["v %r %r %r" % mesh.GetPoint(i) for i in range(n)]
    lines += ["vt %r %r" % (0.5 + 0.5 * mesh.GetPoint(i)[0], 0.5 + 0.5 * mesh.GetPoint(i)[1])
              for i in range(n)]
    lines.append("vt 0 0")
    for c in range(mesh.GetNumberOfCells()):
        ids = [mesh.GetCell(c).GetPointId(k) + 1 for k in range(3)]
        vt = [n + 1 if seam and c == 0 and k == 0 else ids[k] for k in range(3)]
        lines.append("f " + " ".join("%d/%d" % pair for pair in zip(ids, vt)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


sphere = servermanager.Fetch(DCMeshReader(FileName=os.path.join(MESHES, "sphere.off")))
textured_file = os.path.join(OUTPUT, "plugin_sphere_uv.obj")
seam_file = os.path.join(OUTPUT, "plugin_sphere_seam.obj")
write_obj(sphere, textured_file)
write_obj(sphere, seam_file, seam=True)

textured = DCMeshReader(FileName=textured_file)
target = DCMeshReader(FileName=os.path.join(MESHES, "ellipsoid.off"))
job = DCDenseCorrespondence(Source=textured, Target=target, LandmarkFileName=LANDMARKS)
carried = DCAttributeTransfer(Mesh=textured, Map=OutputPort(job, 1))
check(carried.TransferTextureCoordinates == 0, "TransferTextureCoordinates is not off by default")
carried.TransferTextureCoordinates = 1
carried.UpdatePipeline()
check(carried.GetClientSideObject().GetLastError() == "",
      "the transfer failed: %s" % carried.GetClientSideObject().GetLastError())
result = servermanager.Fetch(carried)
tcoords = result.GetPointData().GetTCoords()
if tcoords is None:
    failures.append("no texture coordinates carried onto the ellipsoid")
else:
    check(tcoords.GetName() == "TCoords", "carried TCoords named %r" % tcoords.GetName())
    check(result.GetPointData().GetNumberOfArrays() == 4,
          "%d point arrays, the map's 3 and TCoords expected"
          % result.GetPointData().GetNumberOfArrays())
    # (u, v) is linear on each triangle: that of each point's image.
    images = result.GetPointData().GetArray("SourcePoint")
    worst = max(abs(tcoords.GetComponent(i, c) - (0.5 + 0.5 * images.GetComponent(i, c)))
                for i in range(result.GetNumberOfPoints()) for c in range(2))
    check(worst < 1e-12, "carried (u, v) off the image's by %g" % worst)

seamed = DCMeshReader(FileName=seam_file)
failing = DCAttributeTransfer(Mesh=seamed, Map=OutputPort(job, 1), TransferTextureCoordinates=1)
failing.GetClientSideObject().GlobalWarningDisplayOff()
failing.UpdatePipeline()
error = failing.GetClientSideObject().GetLastError()
vertex = sphere.GetCell(0).GetPointId(0)
for part in ("no texture coordinates", seam_file, "vertex %d has two texture coordinates" % vertex):
    check(part in error, "the seam's error %r does not say %r" % (error, part))

# The panels: groups, and which properties are advanced.
expected_groups = {
    "DenseCorrAttributeTransfer": {"Carried Arrays": ["ArrayNames", "TransferTextureCoordinates"]},
    "DenseCorrMorph": {"Morph": ["Blend"]},
    "DenseCorrMeshReader": {"Checks": ["Validate"]}}
advanced = {"DenseCorrMeshReader": ["Validate"]}
for proxy in (carried, DCMorph(Input=OutputPort(job, 0)), target):
    sm = proxy.SMProxy
    name = sm.GetXMLName()
    groups = {}
    for g in range(sm.GetNumberOfPropertyGroups()):
        group = sm.GetPropertyGroup(g)
        groups[group.GetXMLLabel()] = [sm.GetPropertyName(group.GetProperty(p))
                                       for p in range(group.GetNumberOfProperties())]
    check(groups == expected_groups[name], "%s's groups: %s" % (name, groups))
    for group in groups.values():
        for prop in group:
            visibility = sm.GetProperty(prop).GetPanelVisibility()
            wanted = "advanced" if prop in advanced.get(name, []) else "default"
            check(visibility == wanted, "%s.%s is %s, not %s" % (name, prop, visibility, wanted))
doc = carried.SMProxy.GetProperty("TransferTextureCoordinates").GetDocumentation()
check(doc is not None and "texture" in doc.GetDescription(),
      "TransferTextureCoordinates has no documentation")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("texture coordinates in ParaView: %d points carried, worst %.2g; groups as expected"
      % (result.GetNumberOfPoints(), worst))
