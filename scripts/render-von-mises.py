# Renders the von Mises stress of the last field output of a run, on the
# deformed sample (ParaView's pvbatch, headless):
#
#   xvfb-run -a pvbatch scripts/render-von-mises.py OUTPUT/solution.pvd out.png
#
# (Debian: apt-get install paraview python3-paraview xvfb)
import sys
from paraview.simple import *
src = PVDReader(FileName=sys.argv[1])
src.UpdatePipeline(src.TimestepValues[-1])
warp = WarpByVector(Input=src)
warp.Vectors = ['POINTS', 'displacement']
view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [900, 700]
view.ViewTime = src.TimestepValues[-1]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except Exception:
    pass
d = Show(warp, view)
ColorBy(d, ('POINTS', 'von_mises'))
d.RescaleTransferFunctionToDataRange(True)
d.SetScalarBarVisibility(view, True)
bar = GetScalarBar(GetColorTransferFunction('von_mises'), view)
bar.Title = 'von Mises q [Pa]'
bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
d.EdgeColor = [0.2, 0.2, 0.2]
d.SetRepresentationType('Surface With Edges')
view.CameraPosition = [3e-4, -6e-4, 1.5e-4]
view.CameraFocalPoint = [5e-5, 0, 6e-5]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
SaveScreenshot(sys.argv[2], view, ImageResolution=[900, 700])
