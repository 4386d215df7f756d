"""An atlas heat map: a metric over two swept keys, infeasible cells blank, with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/atlas_heat_map.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gaitscope  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "atlas_heat_map.png"
nx, ny = 40, 30
atlas = gaitscope.atlas(overrides={"cycles": 2},
                        sweeps=[("step_length", 0.3, 0.9, nx), ("lean.c2", -900, -100, ny)])
metric = "realism.gps_sagittal_deg"
values = np.where(atlas["passed"], atlas[metric], np.nan).reshape(ny, nx)  # first key fastest
x, y = atlas["step_length"][:nx], atlas["lean.c2"][::nx]
figure, axis = plt.subplots(figsize=(7, 5), constrained_layout=True)
mesh = axis.pcolormesh(x, y, values, shading="nearest", cmap="viridis")
figure.colorbar(mesh, label="sagittal GPS, degrees (cells passing check)")
axis.set(xlabel="step_length (m)", ylabel="lean.c2",
         title=f"atlas: {int(atlas['passed'].sum())} of {nx * ny} cells pass check")
figure.savefig(out, dpi=100)
print(out)
