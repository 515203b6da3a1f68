# Renders a run's XDMF file (ParaView's "XDMF Reader"; the file says Xdmf 2.0) the way README's ParaView paragraph describes
# (pebbles as spheres coloured by v_x over the grey bedrock spheres) and saves
# a PNG; also a check that ParaView's own XDMF 3 reader takes our files.
#   xvfb-run -a pvpython doc/paraview_picture.py RUN.xmf OUT.png
import sys
from paraview.simple import *

xmf, png = sys.argv[1], sys.argv[2]
reader = XDMFReader(registrationName="run", FileNames=[xmf])
reader.UpdatePipeline()
blocks = reader.GetDataInformation().GetNumberOfPoints()
print("points read:", blocks, "times:", list(reader.TimestepValues) if reader.TimestepValues else "static")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1400, 800]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
times = list(reader.TimestepValues) if reader.TimestepValues else [0]
view.ViewTime = times[-1]
glyph = Glyph(registrationName="spheres", Input=reader, GlyphType="Sphere")
glyph.ScaleArray = ["POINTS", "radius"]
glyph.ScaleFactor = 2.0
glyph.GlyphMode = "All Points"
glyph.GlyphType.ThetaResolution = 16
glyph.GlyphType.PhiResolution = 16
d = Show(glyph, view)
ColorBy(d, ("POINTS", "velocity", "X"))
d.RescaleTransferFunctionToDataRange(True, False)
d.SetScalarBarVisibility(view, True)
lut = GetColorTransferFunction("velocity")
lut.ApplyPreset("Cool to Warm", True)
view.CameraPosition = [1.0, -2.2, 1.2]
view.CameraFocalPoint = [1.0, 0.5, 0.05]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera(False)
GetActiveCamera().Dolly(1.7)
bar = GetScalarBar(lut, view)
bar.Title = "v_x (m/s)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
Render(view)
SaveScreenshot(png, view, ImageResolution=[1400, 800])
print("wrote", png)
