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
# "wall cpu": the elapsed seconds and the CPU seconds (user + sys) of one command. On a
# loaded machine the CPU seconds are the steadier measure of what a command costs.
secs() {
  local TIMEFORMAT="%R %U %S" t
  t=$({ time "$@" >/dev/null 2>&1; } 2>&1)
  set -- $t
  echo "$1 $(calc "$2 + $3")"
}
ratio() { calc "2 * $1 / ($2 + $3)"; }
sweep() { "$B/bouncekit" sweep "${GRID[@]}" --csv "$T/s.csv"; }
campaign() { "$B/bouncekit" campaign run "$T/c.toml" --jobs 2 --quiet; }
python_sweep() {
  PYTHONPATH="$B/python" "$PY" -c 'import bouncekit as bk
bk.sweep(St="10:1000:100log", h_min="1e-5:1e-2:100log", rho_ratio=8.342, e_dc=0.97, jobs=2)'
}
echo "$("$B/bouncekit" --version 2>/dev/null | head -n 1), $(date -u +%FT%TZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$ROUNDS"); do
  rm -rf "$T/out"  # a fresh campaign each round (not timed)
  read -r s1w s1c < <(secs sweep); read -r cw cc < <(secs campaign); read -r s2w s2c < <(secs sweep)
  read -r pw pc < <(secs python_sweep); read -r s3w s3c < <(secs sweep)
  # Each ratio against the mean of the sweeps run just before and after it.
  printf "round %d: sweep %.2f %.2f %.2f s (cpu %.2f %.2f %.2f); campaign %.2f s, cpu %.2f (x%.3f wall, x%.3f cpu); python %.2f s, cpu %.2f (x%.3f wall, x%.3f cpu)\n" \
    "$r" "$s1w" "$s2w" "$s3w" "$s1c" "$s2c" "$s3c" "$cw" "$cc" "$(ratio "$cw" "$s1w" "$s2w")" "$(ratio "$cc" "$s1c" "$s2c")" \
    "$pw" "$pc" "$(ratio "$pw" "$s2w" "$s3w")" "$(ratio "$pc" "$s2c" "$s3c")"
done
