"""Run by pvpython (tests/apps/xdmf_paraview_test.sh): reads result.xmf with ParaView's XDMF reader and
checks the scene at the first and the last time: floes with cells, the vessel's surface with points, moved
along +x by the tow between the two times, and the tank's five quads (four walls and the water plane)."""
import sys

import h5py
from paraview import servermanager
from paraview.simple import XDMFReader
from vtkmodules.vtkCommonDataModel import vtkDataObjectTreeIterator, vtkCompositeDataSet

reader = XDMFReader(FileNames=[sys.argv[1]])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
print("times", times)
failures = 0


def check(cond, what):
    global failures
    print(("ok: " if cond else "FAIL: ") + what)
    failures += 0 if cond else 1


def blocks(t):
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    found = {}
    it = vtkDataObjectTreeIterator()
    it.SetDataSet(data)
    it.VisitOnlyLeavesOn()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = it.GetCurrentMetaData().Get(vtkCompositeDataSet.NAME()) or ""
        found[name] = it.GetCurrentDataObject()
        it.GoToNextItem()
    print(t, {k: (v.GetNumberOfPoints(), v.GetNumberOfCells()) for k, v in found.items()})
    return found


with h5py.File(sys.argv[1].replace(".xmf", ".h5"), "r") as f:
    hull_vertices = f["/vessel/fluid_vertices_m"].shape[0]
    hull_triangles = f["/vessel/fluid_triangles"].shape[0]
check(len(times) >= 2, f"{len(times)} time steps")
first, last = blocks(times[0]), blocks(times[-1])
for name, b in (("first", first), ("last", last)):
    floes = [v for k, v in b.items() if "floe" in k or k.isdigit()]
    vessel = [v for k, v in b.items() if "vessel" in k]
    tank = [v for k, v in b.items() if "tank" in k]
    check(floes and floes[0].GetNumberOfCells() > 100, f"{name}: floes with cells")
    check(vessel and vessel[0].GetNumberOfPoints() == hull_vertices and vessel[0].GetNumberOfCells() == hull_triangles,
          f"{name}: the vessel's surface, {hull_vertices} vertices and {hull_triangles} triangles")
    check(tank and tank[0].GetNumberOfCells() == 5, f"{name}: the tank's walls and water plane")
v0 = [v for k, v in first.items() if "vessel" in k][0].GetBounds()
v1 = [v for k, v in last.items() if "vessel" in k][0].GetBounds()
dx = v1[0] - v0[0]
# 0.3 m/s for the time between the first and the last snapshot.
check(abs(dx - 0.3 * (times[-1] - times[0])) < 1e-6, f"the vessel moved {dx:.6f} m along x")
print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
