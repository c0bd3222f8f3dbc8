"""e against St for three roughness heights, from the reduced model (notebook-style).

    PYTHONPATH=build/python python3 python/examples/e_vs_St.py [OUT.png]

The paper's Fig. 19/20 form: eps/e_dc against the impact Stokes number
St = rho_p V_inf d / (9 mu) of a steel sphere in oil (rho_p/rho_f = 8.342,
e_dc = 0.97), one line per h_min/a. Prints the table; draws the figure with
matplotlib when it is installed (python3-matplotlib), and says so otherwise.
"""

import sys

import numpy as np

import bouncekit as bk

# %% One run: every field of `bouncekit reduced --json`.
one = bk.reduced(St=58, rho_ratio=8.342, h_min=1e-3, e_dc=0.97)
print(f"St_t 58, h_min 1e-3 a: eps = {one['eps']:.6f}, impact St = {one['St']:.4g}, St* = {one['St_star']:.4g}")

# %% A sweep: 40 Stokes numbers x 3 roughness heights on every core, NumPy arrays back.
h_values = [1e-4, 1e-3, 1e-2]
s = bk.sweep(St="5:2000:40log", h_min=h_values, rho_ratio=8.342, e_dc=0.97)
print(f"{len(s['eps'])} runs; columns: {', '.join(s)}")
for h in h_values:
    rows = s["h_min"] == h
    crit = s["St"][rows][np.argmax(s["eps"][rows] > 0)]
    print(f"h_min/a = {h:g}: eps/e_dc from {s['eps_over_edc'][rows].min():.3f} to {s['eps_over_edc'][rows].max():.3f}; "
          f"first rebound at St = {crit:.3g}")

# %% The figure.
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("no figure: matplotlib is not installed (apt-get install python3-matplotlib)")
    sys.exit(0)
fig, ax = plt.subplots(figsize=(7, 4.5))
for h in h_values:
    rows = s["h_min"] == h
    ax.semilogx(s["St"][rows], s["eps_over_edc"][rows], "o-", ms=3, label=f"h_min/a = {h:g}")
ax.set_xlabel("impact Stokes number St = rho_p V_inf d / (9 mu)")
ax.set_ylabel("eps / e_dc")
ax.set_title(f"bouncekit {bk.__version__}: reduced model (eq 5.5), steel in oil")
ax.legend()
out = sys.argv[1] if len(sys.argv) > 1 else "e_vs_St.png"
fig.savefig(out, dpi=120, bbox_inches="tight")
print(f"figure: {out}")
