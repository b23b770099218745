#!/usr/bin/python3
"""Renders the last snapshot of a run's ParaView files as ParaView's Glyph
filter would (a disk per point, scaled by its radius, in one colour), with
VTK offscreen (under xvfb-run), to a PNG, and checks the picture: one disk
per point (ghosts included), and disks covering most of the layer (the
packing fraction of a dense 2D layer is about 0.8), not a blank frame.

    xvfb-run -a /usr/bin/python3 tests/vtk_render.py VTK_DIR OUT.png
"""
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

d, png = sys.argv[1], sys.argv[2]
last = ET.parse(f"{d}/particles.pvd").getroot().find("Collection").findall("DataSet")[-1].get("file")
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(f"{d}/{last}")
reader.Update()
pd = reader.GetOutput()
pd.GetPointData().SetActiveScalars("radius")
disk = vtk.vtkRegularPolygonSource()
disk.SetNumberOfSides(24)
disk.SetRadius(1.0)
disk.GeneratePolylineOff()
glyph = vtk.vtkGlyph3D()
glyph.SetInputData(pd)
glyph.SetSourceConnection(disk.GetOutputPort())
glyph.SetScaleModeToScaleByScalar()
glyph.SetScaleFactor(1.0)
glyph.Update()
out = glyph.GetOutput()
n_points = pd.GetNumberOfPoints()
assert out.GetNumberOfCells() == n_points, (out.GetNumberOfCells(), n_points)
mapper = vtk.vtkPolyDataMapper()
mapper.SetInputData(out)
mapper.ScalarVisibilityOff()
actor = vtk.vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(0.9, 0.4, 0.2)
ren = vtk.vtkRenderer()
ren.AddActor(actor)
ren.SetBackground(1, 1, 1)
win = vtk.vtkRenderWindow()
win.SetOffScreenRendering(1)
win.AddRenderer(ren)
win.SetSize(400, 400)
ren.ResetCamera()
win.Render()
grab = vtk.vtkWindowToImageFilter()
grab.SetInput(win)
grab.Update()
img = grab.GetOutput()
w, h, _ = img.GetDimensions()
pix = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[..., :3].astype(float)
writer = vtk.vtkPNGWriter()
writer.SetFileName(png)
writer.SetInputData(img)
writer.Write()
painted = np.any(np.abs(pix - 255) > 30, axis=2)
# The layer's bounding box in the frame, and the share of it the disks cover.
rows, cols = np.nonzero(painted)
assert len(rows) > 0, "a blank frame"
box = painted[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
cover = box.mean()
print(f"vtk_render: {n_points} disks, {100 * cover:.0f} % of the layer's box painted, {png}")
assert 0.6 < cover < 0.99, cover
