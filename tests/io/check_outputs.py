"""Opens a cloglb run's output in a real ParaView (pvpython) and in h5py and checks it.

Usage: pvpython --force-offscreen-rendering check_outputs.py OUT_DIR MEAN_INLET_VELOCITY_M_S

References: the inlet boundary prescribes the mean velocity U, so at steady state the flux through
the plane next to the outlet, summed from the VTK velocity array times the cell area from the VTK
spacing, must be U * W * D (tolerance 1%): this checks values and units independently of cloglb's
own diagnostics. The VTK mean velocity must equal the HDF5 diagnostics' mean (1e-9 relative).
"""
import math
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
import paraview.simple as ps
from vtk.util.numpy_support import vtk_to_numpy

out_dir, inlet_velocity = sys.argv[1], float(sys.argv[2])
results = []


def check(name, ok, detail=""):
    results.append(ok)
    print(("PASS " if ok else "FAIL ") + name + (": " + detail if detail else ""))


# --- HDF5 data file, read with h5py -------------------------------------------------------------
with h5py.File(os.path.join(out_dir, "run.h5"), "r") as f:
    diag = f["diagnostics"]
    units = {k: diag[k].attrs["units"].decode() if isinstance(diag[k].attrs["units"], bytes) else diag[k].attrs["units"]
             for k in diag}
    check("h5 units attributes", units.get("pressure_drop_Pa") == "Pa" and units.get("time_s") == "s"
          and units.get("mean_uy_m_s") == "m/s", str({k: units[k] for k in ("time_s", "pressure_drop_Pa")}))
    t_end = float(diag["time_s"][-1])
    mean_uy_h5 = float(diag["mean_uy_m_s"][-1])
    dp_h5 = float(diag["pressure_drop_Pa"][-1])
    dx = float(f.attrs["dx_m"])

# --- fluid series through ParaView's PVD reader ---------------------------------------------------
reader = ps.PVDReader(FileName=os.path.join(out_dir, "fluid.pvd"))
times = list(reader.TimestepValues)
check("pvd time steps", len(times) >= 2 and abs(times[-1] - t_end) < 1e-9 * t_end, str(times))
reader.UpdatePipeline(times[-1])
image = servermanager.Fetch(reader)
cd = image.GetCellData()
names = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
check("cell arrays", set(names) == {"velocity_m_s", "pressure_Pa", "flags"}, str(names))
check("velocity has 3 components", cd.GetArray("velocity_m_s").GetNumberOfComponents() == 3)
spacing = image.GetSpacing()
check("spacing is dx in metres", all(abs(s - dx) < 1e-15 for s in spacing), str(spacing))
dims = [d - 1 for d in image.GetDimensions()]  # cells
u = vtk_to_numpy(cd.GetArray("velocity_m_s")).reshape(dims[2], dims[1], dims[0], 3)
p = vtk_to_numpy(cd.GetArray("pressure_Pa")).reshape(dims[2], dims[1], dims[0])
flags = vtk_to_numpy(cd.GetArray("flags")).reshape(dims[2], dims[1], dims[0])
fluid = flags == 0
mean_uy = float(u[..., 1][fluid].mean())
check("mean velocity equals the HDF5 diagnostics", abs(mean_uy / mean_uy_h5 - 1) < 1e-9, f"{mean_uy} vs {mean_uy_h5}")
flux = -float(u[:, 0, :, 1].sum()) * spacing[0] * spacing[2]  # plane next to the outlet, flow along -y
prescribed = inlet_velocity * dims[0] * spacing[0] * dims[2] * spacing[2]
check("outlet-plane flux from VTK equals U W D", abs(flux / prescribed - 1) < 0.01, f"{flux:.5e} vs {prescribed:.5e} m^3/s")
def plane(j):
    return float(p[:, j, :][fluid[:, j, :]].mean())


# the diagnostics extrapolate the pressure from the two planes next to a face onto the face
p_in, p_out = 1.5 * plane(-1) - 0.5 * plane(-2), 1.5 * plane(0) - 0.5 * plane(1)
check("pressure drop from VTK equals the HDF5 diagnostics", abs((p_in - p_out) / dp_h5 - 1) < 1e-6,
      f"{p_in - p_out:.6g} vs {dp_h5:.6g} Pa")
check("pressure falls along the flow", p_in > p_out and not math.isnan(p_in))

# --- geometry and particles -----------------------------------------------------------------------
geometry = servermanager.Fetch(ps.XMLPolyDataReader(FileName=os.path.join(out_dir, "geometry.vtp")))
check("geometry polydata: 6 faces per pillar", geometry.GetNumberOfCells() > 0 and geometry.GetNumberOfCells() % 6 == 0,
      f"{geometry.GetNumberOfCells()} faces")
b = geometry.GetBounds()
check("geometry inside the domain", b[0] >= -1e-12 and b[1] <= dims[0] * dx + 1e-12, str(b))
particles_reader = ps.PVDReader(FileName=os.path.join(out_dir, "particles.pvd"))
particles_reader.UpdatePipeline(list(particles_reader.TimestepValues)[-1])
particles = servermanager.Fetch(particles_reader)
check("particles polydata (empty until particles exist)", particles.GetNumberOfPoints() == 0
      and particles.GetPointData().GetArray("radius_m") is not None)

passed = sum(results)
print(f"{passed} passed, {len(results) - passed} failed")
sys.exit(0 if passed == len(results) else 1)
