"""Renders the velocity magnitude of a cloglb run on the device's mid-depth plane, with the pillar
geometry and the particles of the last frame (spheres of their radius), to a PNG. A distributed
run's frames are parallel images (.pvti indices of the ranks' pieces), which the .pvd lists and
ParaView joins. Needs an X server: run as

    xvfb-run -a pvbatch validation/render/render_velocity.py OUT_DIR PNG
"""
import os
import sys

import paraview.simple as ps

out_dir, png = sys.argv[1], sys.argv[2]
reader = ps.PVDReader(FileName=os.path.join(out_dir, "fluid.pvd"))
t_end = list(reader.TimestepValues)[-1]
reader.UpdatePipeline(t_end)
cells = ps.CellDatatoPointData(Input=reader)
bounds = reader.GetDataInformation().GetBounds()
mid_z = 0.5 * (bounds[4] + bounds[5])
plane = ps.Slice(Input=cells)
plane.SliceType = "Plane"
plane.SliceType.Origin = [0, 0, mid_z]
plane.SliceType.Normal = [0, 0, 1]

view = ps.CreateView("RenderView")
view.ViewTime = t_end  # views show the first time step unless told otherwise
view.ViewSize = [900, 1400]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
display = ps.Show(plane, view)
ps.ColorBy(display, ("POINTS", "velocity_m_s", "Magnitude"))
lut = ps.GetColorTransferFunction("velocity_m_s")
lut.ApplyPreset("Viridis (matplotlib)", True)
bar = ps.GetScalarBar(lut, view)
bar.Title = "|u| (m/s)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.Visibility = 1
geometry_file = os.path.join(out_dir, "geometry.vtp")
if os.path.exists(geometry_file):
    pillars = ps.Show(ps.XMLPolyDataReader(FileName=geometry_file), view)
    pillars.DiffuseColor = [0.55, 0.55, 0.6]
    pillars.Opacity = 0.35
particles_file = os.path.join(out_dir, "particles.pvd")
if os.path.exists(particles_file):
    particles = ps.PVDReader(FileName=particles_file)
    particles.UpdatePipeline(t_end)
    if particles.GetDataInformation().GetNumberOfPoints() > 0:
        spheres = ps.Glyph(Input=particles, GlyphType="Sphere")
        spheres.ScaleArray = ["POINTS", "radius_m"]
        spheres.ScaleFactor = 2.0  # the glyph's unit sphere has diameter 1
        spheres.GlyphMode = "All Points"
        shown = ps.Show(spheres, view)
        shown.ColorArrayName = ["POINTS", ""]  # one colour, not an array's
        shown.DiffuseColor = [0.85, 0.2, 0.15]
view.CameraPosition = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), bounds[5] + 4 * (bounds[3] - bounds[2])]
view.CameraFocalPoint = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), mid_z]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera()
ps.SaveScreenshot(png, view, ImageResolution=[900, 1400])
print("wrote", png, "at t =", t_end, "s")
