"""θ (thigh) and ζ (knee) of a walk against the normative ±1 SD band, both legs, with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/theta_zeta_normative.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import gaitscope  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "theta_zeta_normative.png"
preset = sys.argv[2] if len(sys.argv) > 2 else None
cycle = gaitscope.normalised_cycle(preset, overrides={"cycles": 4})
percent = cycle["cycle_percent"]
figure, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
for axis, name, title in ((axes[0], "thigh", "θ, thigh from vertical"),
                          (axes[1], "knee", "ζ, knee flexion")):
    mean = cycle[f"reference_{name}_mean_deg"]
    sd = cycle[f"reference_{name}_sd_deg"]
    axis.fill_between(percent, mean - sd, mean + sd, color="0.85",
                      label=f"normative ±1 SD ({cycle['reference_class']})")
    axis.plot(percent, mean, color="0.5", lw=1)
    axis.plot(percent, cycle[f"{name}_r_deg"], color="tab:red", lw=4, label="right")
    axis.plot(percent, cycle[f"{name}_l_deg"], color="tab:blue", label="left")
    for side, colour in (("r", "tab:red"), ("l", "tab:blue")):
        axis.axvline(cycle[f"foot_off_{side}_percent"], color=colour, ls="--", lw=0.8)
    axis.set(title=title, xlabel="% of gait cycle", ylabel="degrees", xlim=(0, 100))
    axis.legend(loc="best", fontsize=8)
figure.suptitle(f"gaitscope walk vs normative data: sagittal GPS "
                f"{cycle['gps_sagittal_deg']:.2f}°")
figure.savefig(out, dpi=100)
print(out)
