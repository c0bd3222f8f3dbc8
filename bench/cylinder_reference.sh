#!/bin/sh
# The fixed cylinder's own domain- and grid-converged C_D (issue 28 item 3):
# runs the Re 20 and Re 40 cylinders of verify/cases/cylinder-reNN.toml on a
# family of domains and grids and prints one line per run (Re, W, h, cells,
# steps, outer iterations, seconds, C_D). docs/performance.md has the table and
# the Richardson extrapolation made from it.
#
#   bench/cylinder_reference.sh BOUNCEKIT OUTDIR [RUN...]
#
# A RUN is Re:W:G, W the half-width of the channel in diameters (x in
# [-W, 2W], y in [-W, W]; walls sliding at U north and south, inflow west,
# outflow east) and G the grid: 1 (h = d/20, growth 1.12^2), 2 (d/40, 1.12),
# 3 (d/80, 1.12^(1/2)); the band of fine cells (x in [-1, 4], y in [-1, 1])
# and the 1 d cap of the cell width are the same on every grid, so the band
# is refined by 2 and the body's position in it is the same on each.
# Marched in backward-Euler pseudo-time (CFL 50, 10 SIMPLEC outer iterations a
# step) until max |du|/dt < 1e-5 (the case files stop at 1e-3).
# Long: run it niced, in the background (minutes to an hour per run on one core).
set -eu
exe=$1
out=$2
shift 2
mkdir -p "$out"
[ $# -gt 0 ] || set -- 20:20:2 20:40:1 20:40:2 20:40:3 20:80:2 40:20:2 40:40:1 40:40:2 40:40:3 40:80:2
for run in "$@"; do
  re=${run%%:*}; rest=${run#*:}; w=${rest%%:*}; gr=${rest#*:}
  case $gr in
    1) fine=0.05; growth=1.2544 ;;
    2) fine=0.025; growth=1.12 ;;
    3) fine=0.0125; growth=1.0583005244258363 ;;
    *) echo "unknown grid $gr" >&2; exit 2 ;;
  esac
  name=re${re}_w${w}_g${gr}
  case_file=$out/$name.toml
  mu=$(awk "BEGIN { printf \"%.17g\", 1.0 / $re }")
  cat > "$case_file" <<TOML
# Fixed cylinder at Re $re, walls at +-$w d, grid $gr (bench/cylinder_reference.sh).
units = "nondimensional"
[grid]
geometry = "planar"
[grid.x]
refined = {lo = -$w.0, hi = $((2 * w)).0, focus = 1.5, band = 5.0, fine = $fine, coarse = 1.0, growth = $growth}
[grid.y]
refined = {lo = -$w.0, hi = $w.0, focus = 0.0, band = 2.0, fine = $fine, coarse = 1.0, growth = $growth}
[fluid]
density = 1.0
viscosity = $mu
[boundary.west]
kind = "inflow"
normal = 1.0
[boundary.east]
kind = "outflow"
[boundary.south]
kind = "wall"
tangential = 1.0
[boundary.north]
kind = "wall"
tangential = 1.0
[time]
cfl = 50.0
dt_max = 10.0
steady = true
tol = 1e-5
t_end = 2000.0
max_steps = 100000
[simple]
theta = 1.0
simplec = true
max_outer = 10
[[particle]]
radius = 0.5
density = 1.0
x = 0.0
y = 0.0
motion = "prescribed"
u = 0.0
v = 0.0
moves = false
[output]
timeseries = 1
vtk = 0
checkpoint = 0
TOML
  t0=$(date +%s)
  "$exe" cfd "$case_file" --out "$out/$name" --quiet > "$out/$name.log" 2>&1 || echo "$name: exit $?" >&2
  t1=$(date +%s)
  python3 - "$out/$name/summary.json" "$re" "$w" "$gr" $((t1 - t0)) <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
p = j["particles"][0]
print(f"Re {sys.argv[2]} W {sys.argv[3]} G {sys.argv[4]} cells {j['cells']} steps {j['steps']} "
      f"outer {j['outer_iterations_total']} wall_s {sys.argv[5]} converged {j['converged']} "
      f"rate {j['final_rate_max_du_dt']:.3g} C_D {2 * p['fx']:.6f} C_L {2 * p['fy']:.2e}", flush=True)
PY
done
