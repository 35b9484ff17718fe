# Renders the last field output of a 2D fluid run: von Mises stress and
# the zero level set (the sample surface).
#   xvfb-run -a pvbatch scripts/render-fluid-2d.py OUTPUT/solution.pvd q.png
from paraview.simple import *
import sys
r = PVDReader(FileName=sys.argv[1])
r.UpdatePipelineInformation()
times = r.TimestepValues
v = GetActiveViewOrCreate('RenderView'); v.ViewSize=[900,600]
v.ViewTime = times[-1]
d = Show(r, v); ColorBy(d, ('POINTS','von_mises'))
lut = GetColorTransferFunction('von_mises'); d.RescaleTransferFunctionToDataRange(False, True)
d.SetScalarBarVisibility(v, True)
c = Contour(Input=r, ContourBy=['POINTS','level_set'], Isosurfaces=[0.0])
cd = Show(c, v); cd.DiffuseColor=[0,0,0]; cd.LineWidth=3; ColorBy(cd, None)
v.InteractionMode='2D'; ResetCamera(v)
SaveScreenshot(sys.argv[2], v)
