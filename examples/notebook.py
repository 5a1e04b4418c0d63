# %% [markdown]
# # pipedyn from Python: Figure 5 and the r1 × r2 map
#
# A script in Jupyter's percent format: open it in JupyterLab (with
# jupytext) or VS Code and run it cell by cell, or run it as a script:
#
#     MPLBACKEND=Agg python examples/notebook.py [OUTPUT_DIR]
#
# It writes `fig05.png` and `map-r1-r2.png` to OUTPUT_DIR (default
# `notebook-output/`). Conventions (docs/model.md): Γ_l is the dimensionless
# liquid velocity; ω = Re ω + i·Im ω of w̄ ∝ e^(iωτ), Im ω < 0 is growth.

# %%
import os
import sys

import matplotlib

if os.environ.get("MPLBACKEND") is None and "ipykernel" not in sys.modules:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import pipedyn

out_dir = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else "notebook-output"
os.makedirs(out_dir, exist_ok=True)

# %% [markdown]
# ## Figure 5: the first four orders, single-phase liquid (ε_g = 0), r1 = r2 = 0.5

# %%
case = pipedyn.Case.paper().with_(**{"fluid.eps_g": 0.0})
gamma = np.linspace(0.0, 15.0, 751)
omega = case.sweep(gamma, orders=4).omega  # complex, shape (751, 4)
events = case.events(15.0)
print(f"Γ_l,cr = {case.critical().gamma_l:.6f}")

fig, (ax_re, ax_im) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
for k in range(4):
    ax_re.plot(gamma, omega[:, k].real, label=f"order {k + 1}")
    ax_im.plot(gamma, omega[:, k].imag, label=f"order {k + 1}")
for e in events:
    for ax in (ax_re, ax_im):
        ax.axvline(e.gamma_l, color="0.6", lw=0.8, ls="--")
ax_re.set_ylabel("Re ω (–)")
ax_im.set_ylabel("Im ω (–), < 0 growth")
ax_im.set_xlabel("Γ_l (–)")
ax_re.legend(loc="upper left")
ax_re.set_title("Figure 5: first four orders, ε_g = 0, r1 = r2 = 0.5")
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "fig05.png"), dpi=120)

# %% [markdown]
# ## Γ_l,cr over the rotational stiffness factors r1 × r2 (ε_g = 0.5)

# %%
r = np.linspace(0.0, 1.0, 11)
gcr = pipedyn.Case.paper().map(x=("boundary.top.r", r), y=("boundary.bottom.r", r)).gamma_l
fig, ax = plt.subplots(figsize=(6, 5))
im = ax.pcolormesh(r, r, gcr, shading="nearest", cmap="viridis")
fig.colorbar(im, ax=ax, label="Γ_l,cr (–)")
ax.set_xlabel("r1 (top)")
ax.set_ylabel("r2 (bottom)")
ax.set_title("First loss of stability over r1 × r2, ε_g = 0.5")
fig.tight_layout()
fig.savefig(os.path.join(out_dir, "map-r1-r2.png"), dpi=120)
print("wrote", os.path.join(out_dir, "fig05.png"), "and", os.path.join(out_dir, "map-r1-r2.png"))
