# Draws the surface (zero level set) of a planar fusion run (Shape =
# doublet, Symmetry = octant) at its field output times against Hopper's
# exact shapes of two coalescing cylinders at the same times.
#   xvfb-run -a pvbatch scripts/plot-fusion-shapes.py OUTPUT/solution.pvd \
#       RADIUS VISCOSITY SURFACE_TENSION INITIAL_NECK figure.png
# (SI units; VISCOSITY is the sample's, eta = (1 - Alpha) G0 lambda1 in the
# Newtonian limit.)
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from paraview import servermanager
from paraview.simple import Contour, PVDReader, UpdatePipeline
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import ellipk
from vtk.util.numpy_support import vtk_to_numpy

pvd, a0, eta, gamma, neck0, figure = (sys.argv[1], *map(float, sys.argv[2:6]),
                                      sys.argv[6])
R_f = np.sqrt(2) * a0


def neck(nu):
    return R_f * (1 - nu**2) / np.sqrt(1 + nu**4)


def hopper_time(nu):
    integral = quad(lambda k: 1 / (k * np.sqrt(1 + k * k) * ellipk(k * k)),
                    nu**2, 1, limit=200)[0]
    return np.pi * eta * R_f / (2 * gamma) * integral


def profile(nu):
    """Hopper's boundary w = A zeta / (1 - nu^2 zeta^2), z along Re w."""
    A = R_f * (1 - nu**4) / np.sqrt(1 + nu**4)
    zeta = np.exp(1j * np.linspace(0, np.pi / 2, 400))
    w = A * zeta / (1 - nu**2 * zeta**2)
    return w.imag, w.real  # (x, z) of the quadrant


start = hopper_time(brentq(lambda n: neck(n) - neck0, 1e-12, 1 - 1e-15))
reader = PVDReader(FileName=pvd)
reader.UpdatePipelineInformation()
contour = Contour(Input=reader, ContourBy=["POINTS", "level_set"],
                  Isosurfaces=[0.0])

fig, ax = plt.subplots(figsize=(6, 6))
colours = plt.cm.viridis(np.linspace(0, 0.9, len(reader.TimestepValues)))
for t, colour in zip(reader.TimestepValues, colours):
    UpdatePipeline(time=t, proxy=contour)
    points = vtk_to_numpy(
        servermanager.Fetch(contour).GetPoints().GetData()) / a0
    ax.plot(points[:, 0], points[:, 1], ".", ms=1.5, color=colour)
    nu = brentq(lambda n: hopper_time(n) - (start + t), 1e-9, 1 - 1e-13)
    x, z = profile(nu)
    ax.plot(x / a0, z / a0, "-", lw=0.8, color=colour,
            label=f"t = {t:g} s")
ax.set_aspect("equal")
ax.set_xlabel("x / a0 (the mid-plane is z = 0)")
ax.set_ylabel("z / a0")
ax.set_title("computed surface (dots) and Hopper's exact shape (lines)")
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
fig.savefig(figure, dpi=120)
