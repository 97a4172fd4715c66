"""A ParaView picture of a result: floes coloured by fracture generation, the vessel's hull, the tank
(translucent), at the last snapshot. Run with ParaView's Python (Debian packages paraview, python3-paraview;
without a display through xvfb-run, Debian package xvfb):

    xvfb-run -a -s "-screen 0 1600x900x24" pvpython tools/paraview_screenshot.py RESULT.xmf OUT.png

The camera looks at the default scenario's bow from behind its port quarter (docs/img/paraview_default.png:
`icetank run default --steps 1200`).
"""
import sys
from paraview.simple import *
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipelineInformation()
t = r.TimestepValues[-1]
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 650]
view.ViewTime = t
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except Exception:
    pass
floes = ExtractBlock(Input=r, Selectors=["/Root/floes"])
vessel = ExtractBlock(Input=r, Selectors=["/Root/vessel"])
tank = ExtractBlock(Input=r, Selectors=["/Root/tank"])
fd = Show(floes, view)
ColorBy(fd, ("CELLS", "generation"))
fd.RescaleTransferFunctionToDataRange(True)
vd = Show(vessel, view)
vd.DiffuseColor = [0.8, 0.2, 0.1]
vd.AmbientColor = [0.8, 0.2, 0.1]
vd.ColorArrayName = [None, ""]
td = Show(tank, view)
td.Opacity = 0.15
td.ColorArrayName = [None, ""]
td.DiffuseColor = [0.2, 0.4, 0.8]
Render(view)
cam = GetActiveCamera()
cam.SetPosition(4.0, -10.0, 6.0)
cam.SetFocalPoint(10.0, 0.0, -0.3)
cam.SetViewUp(0, 0, 1)
cam.SetViewAngle(30)
Render(view)
SaveScreenshot(sys.argv[2], view, ImageResolution=[1200, 650])
print("saved", sys.argv[2], "t =", t)
