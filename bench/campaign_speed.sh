#!/usr/bin/env bash
# The Speed figures of issue 29 (docs/campaign.md), each a ratio of runs
# alternated with their baseline on this machine:
#   1. `campaign run` of a 10^4-run reduced grid in 1000 tasks against the bare
#      `sweep --csv` of the same grid (limit: +5%);
#   2. `bouncekit.sweep` of the same 10^4 runs from Python against the CLI's
#      `sweep --csv` (limit: within 10%).
# Usage: bench/campaign_speed.sh [BUILD_DIR=build] [ROUNDS=3]; 2 threads everywhere.
set -euo pipefail
B=$(realpath "${1:-build}")
ROUNDS=${2:-3}
PY=${PYTHON:-/usr/bin/python3}
T=$(mktemp -d /tmp/bouncekit-bench-XXXXXX)
trap 'rm -rf "$T"' EXIT
GRID=(--St 10:1000:100log --hmin 1e-5:1e-2:100log --rho-ratio 8.342 --edc 0.97 --jobs 2)
cat >"$T/c.toml" <<TOML
[campaign]
kind = "reduced"
out = "out"
runs_per_task = 10
[reduced]
rho_ratio = 8.342
edc = 0.97
[axes]
St = "10:1000:100log"
hmin = "1e-5:1e-2:100log"
TOML
calc() { awk "BEGIN { print $1 }"; }
secs() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); calc "$t1 - $t0"; }
sweep() { "$B/bouncekit" sweep "${GRID[@]}" --csv "$T/s.csv"; }
campaign() { rm -rf "$T/out"; "$B/bouncekit" campaign run "$T/c.toml" --jobs 2 --quiet; }
python_sweep() {
  PYTHONPATH="$B/python" "$PY" -c 'import bouncekit as bk
bk.sweep(St="10:1000:100log", h_min="1e-5:1e-2:100log", rho_ratio=8.342, e_dc=0.97, jobs=2)'
}
echo "bouncekit $("$B/bouncekit" --version 2>/dev/null | head -n 1), $(date -u +%FT%TZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$ROUNDS"); do
  s1=$(secs sweep); c=$(secs campaign); s2=$(secs sweep); p=$(secs python_sweep); s3=$(secs sweep)
  # Each ratio against the mean of the sweeps run just before and after it.
  printf "round %d: sweep %.2f %.2f %.2f s; campaign %.2f s (x%.3f); python %.2f s (x%.3f)\n" "$r" "$s1" "$s2" "$s3" \
    "$c" "$(calc "2 * $c / ($s1 + $s2)")" "$p" "$(calc "2 * $p / ($s2 + $s3)")"
done
