# Draws one piece of a 2D fluid field output: the mesh (refined along the
# surface with Fluid solver/Interface refinement), the von Mises stress per
# cell and the sample's surface (zero level set, red).  Needs python3-vtk9
# and python3-matplotlib.
#   python3 scripts/plot-fluid-mesh.py OUTPUT/solution_0016.0.vtu q.png "title"
import sys

import matplotlib
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
points = vtk_to_numpy(grid.GetPoints().GetData())[:, :2] * 1e6  # [um]
von_mises = vtk_to_numpy(grid.GetPointData().GetArray("von_mises"))
level_set = vtk_to_numpy(grid.GetPointData().GetArray("level_set"))

cells, values = [], []
for c in range(grid.GetNumberOfCells()):
    ids = grid.GetCell(c).GetPointIds()
    corners = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
    cells.append(points[corners])
    values.append(von_mises[corners].mean())

figure, axes = plt.subplots(figsize=(7, 6))
patches = PolyCollection(cells, array=np.array(values), cmap="viridis",
                         edgecolors="k", linewidths=0.1)
axes.add_collection(patches)
figure.colorbar(patches, label="von Mises q [Pa]")
axes.tricontour(points[:, 0], points[:, 1], level_set, levels=[0],
                colors="r", linewidths=1)
axes.autoscale_view()
axes.set_aspect("equal")
axes.set_xlabel("r or x [um]")
axes.set_ylabel("z [um]")
if len(sys.argv) > 3:
    axes.set_title(sys.argv[3])
figure.savefig(sys.argv[2], dpi=110, bbox_inches="tight")
