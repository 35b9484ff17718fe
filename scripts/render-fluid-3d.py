# Renders the sample of a 3D fluid run (the cells' parts with level_set < 0)
# at one output time, coloured by the von Mises stress, with its cells:
#   xvfb-run -a pvbatch scripts/render-fluid-3d.py OUTPUT/solution.pvd TIME q.png
# (TIME in seconds; the nearest written time is drawn.)
import sys

from paraview.simple import *

reader = PVDReader(FileName=sys.argv[1])
time = float(sys.argv[2])
reader.UpdatePipeline(time)
sample = Clip(Input=reader)
sample.ClipType = 'Scalar'
sample.Scalars = ['POINTS', 'level_set']
sample.Value = 0.0
sample.Invert = 1

view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [900, 700]
view.ViewTime = time
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(sample, view)
display.SetRepresentationType('Surface With Edges')
ColorBy(display, ('POINTS', 'von_mises'))
display.RescaleTransferFunctionToDataRange(True)
display.SetScalarBarVisibility(view, True)
bar = GetScalarBar(GetColorTransferFunction('von_mises'), view)
bar.Title = 'von Mises q [Pa]'
bar.ComponentTitle = ''
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]
# From the front right, above the mid-plane (z = 0 at the bottom).
view.CameraPosition = [4e-4, -5e-4, 2.5e-4]
view.CameraFocalPoint = [1e-4, 0.5e-4, 0.3e-4]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
SaveScreenshot(sys.argv[3], view)
