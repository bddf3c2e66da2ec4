# %% [markdown]
# # sitfly from Python: tunnel to flight in a few cells
#
# Reduce the bundled wind-tunnel campaign, look at the identified Cx, Cz and Cm with
# their 1-sigma bands, fly the jumper in the 6-DOF simulator and sweep the exit mass.
# Run it with `scripts/python examples/sitfly_tour.py`, or open `sitfly_tour.ipynb`
# (the same cells) in Jupyter with Debian's kernel. Units are in the names.

# %%
import os
import pathlib
import sys
import tempfile

import matplotlib

IN_NOTEBOOK = "ipykernel" in sys.modules
if not IN_NOTEBOOK:
    matplotlib.use("Agg")  # a plain script: the figures go to PNG files
import matplotlib.pyplot as plt
import numpy as np

import sitfly

# The repository: SITFLY_SOURCE_DIR, else the parent of examples/ (where Jupyter starts).
HERE = pathlib.Path(__file__).parent if "__file__" in globals() else pathlib.Path.cwd()
ROOT = pathlib.Path(os.environ.get("SITFLY_SOURCE_DIR", HERE.parent)).resolve()
CAMPAIGN = ROOT / "tunnel_data" / "sitfly-2010"
FIGURES = pathlib.Path(os.environ.get("SITFLY_TOUR_FIGURES") or tempfile.mkdtemp(prefix="sitfly-tour-"))


def show(fig, name):
    """Inline in the notebook; a PNG in FIGURES from the plain script."""
    if IN_NOTEBOOK:
        plt.show()
    else:
        fig.savefig(FIGURES / f"{name}.png", dpi=80)
        print("figure:", FIGURES / f"{name}.png")


print(sitfly.__version__, CAMPAIGN)

# %% [markdown]
# ## Reduce the campaign and identify the models

# %%
reduction = sitfly.reduce(CAMPAIGN)
print(reduction)
points = reduction.arrays()  # or reduction.coefficients: a pandas DataFrame
models = sitfly.identify(reduction).models
for model in models.values():
    print(model)

# %% [markdown]
# ## Cx, Cz and Cm against alpha, with their bands

# %%
fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
for conf, model in models.items():
    lo, hi = model.alpha_range_deg
    alpha_deg = np.linspace(lo, hi, 200)
    mine = points["configuration"] == conf
    for ax, c in zip(axes, ["Cx", "Cz", "Cm"]):
        band = model.band(c, alpha_deg)
        line = ax.plot(alpha_deg, band["value"], label=f"{conf}")[0]
        ax.fill_between(alpha_deg, band["value"] - band["u"], band["value"] + band["u"],
                        color=line.get_color(), alpha=0.25)
        ax.errorbar(points["alpha_deg"][mine], points[c][mine], yerr=points["u_" + c][mine],
                    fmt=".", ms=3, color=line.get_color(), alpha=0.6)
        ax.set_xlabel("alpha (deg)")
        ax.set_title(c)
axes[0].legend(title="configuration")
fig.tight_layout()
show(fig, "coefficients")

# %% [markdown]
# ## Fly the jumper: 70 kg dropped from 2000 m at rest (the paper's case)

# %%
flight = sitfly.simulate(models["A"], mass_kg=70.0, altitude_m=2000.0)
print(flight)
traj = flight.trajectory
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(traj["airspeed_mps"], traj["altitude_m"])
ax.set_xlabel("speed (m/s)")
ax.set_ylabel("altitude (m)")
ax.set_title(f"fall time {flight.summary['fall_time_s']:.1f} s")
fig.tight_layout()
show(fig, "speed_altitude")

# %% [markdown]
# ## A small sweep: exit mass and stature

# %%
sweep = sitfly.sweep(models["A"], masses_kg=[60.0, 75.0, 90.0], statures_m=[1.6, 1.8],
                     altitude_m=1000.0, threads=2)
for k in range(len(sweep["mass_kg"])):
    print(f"{sweep['mass_kg'][k]:5.1f} kg  {sweep['stature_m'][k]:4.2f} m  "
          f"fall {sweep['fall_time_s'][k]:6.2f} s  drift {sweep['drift_m'][k]:7.2f} m")
