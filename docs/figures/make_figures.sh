#!/usr/bin/env bash
# Regenerates the figures of docs/algorithm.md (docs/images/algorithm_*.png).
#
#   docs/figures/make_figures.sh                      # configure + build softmotion_cli in build/figures
#   SOFTMOTION_CLI=/path/to/softmotion docs/figures/make_figures.sh
#
# Every number plotted comes from the `softmotion` CLI: this script writes the
# problems (JSON lines) into $FIGURES_DATA_DIR (default build/figures/data), runs
# `softmotion solve` on them, and hands the answers to plot_figures.py, which only
# reads, evaluates and plots them. Environment:
#   SOFTMOTION_CLI     the CLI binary (default: build the target softmotion_cli)
#   FIGURES_BUILD_DIR  build directory when building (default build/figures)
#   FIGURES_DATA_DIR   where problems and answers go (default build/figures/data)
#   FIGURES_PYTHON     a python with matplotlib (default /usr/bin/python3)
#   JOBS               parallel build jobs (default 2)
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
PY=${FIGURES_PYTHON:-/usr/bin/python3}
DATA=${FIGURES_DATA_DIR:-$ROOT/build/figures/data}
OUT=$ROOT/docs/images

if [[ -n "${SOFTMOTION_CLI:-}" ]]; then
  CLI=$SOFTMOTION_CLI
else
  BUILD=${FIGURES_BUILD_DIR:-$ROOT/build/figures}
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$BUILD" --target softmotion_cli -j "${JOBS:-2}"
  CLI=$(find "$BUILD" -type f -name softmotion -perm -u+x | head -n 1)
fi
[[ -x "$CLI" ]] || { echo "make_figures.sh: no softmotion CLI at '$CLI'" >&2; exit 1; }
"$PY" -c 'import matplotlib' 2> /dev/null || { echo "make_figures.sh: $PY has no matplotlib" >&2; exit 1; }
mkdir -p "$DATA" "$OUT"
echo "softmotion CLI: $CLI ($("$CLI" --version))"

# solve NAME OPTIONS…: $DATA/NAME.jsonl -> $DATA/NAME.answers.jsonl
solve() {
  local name=$1
  shift
  "$CLI" solve "$@" < "$DATA/$name.jsonl" > "$DATA/$name.answers.jsonl"
}

# The paper's linear limits (§IV-A table) for one axis and for three.
PAPER1='"max_velocity":[0.15],"max_acceleration":[0.3],"max_jerk":[0.9]'
PAPER2='"max_velocity":[0.15,0.15],"max_acceleration":[0.3,0.3],"max_jerk":[0.9,0.9]'
PAPER3='"max_velocity":[0.15,0.15,0.15],"max_acceleration":[0.3,0.3,0.3],"max_jerk":[0.9,0.9,0.9]'
# Limits of examples/problems/single_axis.jsonl ("general-state"): asymmetric velocity.
GEN1='"max_velocity":[1.0],"min_velocity":[-0.8],"max_acceleration":[1.5],"max_jerk":[3.0]'

# 1. Point to point (paper §III-A.2): 0.15 m; and long moves both ways for the (v, a) frame.
cat > "$DATA/p2p.jsonl" << JSON
{"id":"paper-p2p","current_position":[0],"target_position":[0.15],$PAPER1}
{"id":"type1-long","current_position":[0],"target_position":[0.6],$PAPER1}
{"id":"type2-long","current_position":[0],"target_position":[-0.6],$PAPER1}
JSON
solve p2p --profiles --sample 0.005

# 2. Types and the critical length (§III-A.3/4): start at 0.08 m/s, stop somewhere.
#    The velocity interface (position free) is the critical motion; D on either side.
cat > "$DATA/types.jsonl" << JSON
{"id":"critical","control_interface":"velocity","current_position":[0],"current_velocity":[0.08],"target_velocity":[0],$PAPER1}
{"id":"type1","current_position":[0],"current_velocity":[0.08],"target_position":[0.1],$PAPER1}
{"id":"type2","current_position":[0],"current_velocity":[0.08],"target_position":[0.0],$PAPER1}
JSON
solve types --profiles --sample 0.005
: > "$DATA/types_sweep.jsonl"
for k in $(seq 0 160); do
  d=$(awk -v k="$k" 'BEGIN { printf "%.5f", -0.06 + 0.00125 * k }')
  echo "{\"id\":$d,\"current_position\":[0],\"current_velocity\":[0.08],\"target_position\":[$d],$PAPER1}" >> "$DATA/types_sweep.jsonl"
done
solve types_sweep --profiles

# 3. General case (§III-A.5): any start/target state, a brake pre-profile, a no-hold UDU.
cat > "$DATA/general.jsonl" << JSON
{"id":"general-state","current_position":[0.1],"current_velocity":[0.3],"current_acceleration":[-0.2],"target_position":[-1.5],"target_velocity":[0.2],"target_acceleration":[0.4],$GEN1}
{"id":"brake","current_position":[0],"current_velocity":[1.3],"current_acceleration":[0.8],"target_position":[3],$GEN1}
{"id":"udu-none","current_position":[0],"current_velocity":[0.2],"current_acceleration":[0.5],"target_position":[0.4],"target_velocity":[0.1],"target_acceleration":[-0.3],$GEN1}
JSON
solve general --profiles --sample 0.005

# 4. Duration sets and time synchronisation (§III-B.2): three axes whose largest optimum
#    (Z, 1.287 s) falls in the blocked intervals of X and Y.
SYNC_P0='"current_position":[0,0,0],"current_velocity":[0.15,0.12,0],"target_position":[0.125,0.1,0.06],"target_velocity":[0.15,0.14,0]'
echo "{\"id\":\"sync3\",$SYNC_P0,$PAPER3}" > "$DATA/sync3.jsonl"
echo "{\"id\":\"sync3-none\",$SYNC_P0,$PAPER3,\"synchronization\":\"none\"}" >> "$DATA/sync3.jsonl"
solve sync3 --profiles --sample 0.005
# Each axis alone with "minimum_duration" m on a grid: the answer is the first feasible
# duration >= m, so answer == m exactly where m is feasible (the duration set, probed).
AXES=('"current_position":[0],"current_velocity":[0.15],"target_position":[0.125],"target_velocity":[0.15]'
      '"current_position":[0],"current_velocity":[0.12],"target_position":[0.1],"target_velocity":[0.14]'
      '"current_position":[0],"target_position":[0.06]')
: > "$DATA/dset.jsonl"
for i in 0 1 2; do
  awk -v ax="$i" -v p="${AXES[$i]}" -v lim="$PAPER1" 'BEGIN {
    for (k = 0; k <= 1800; ++k) printf "{\"id\":[%d,%d],%s,%s,\"minimum_duration\":%.4f}\n", ax, k, p, lim, 0.4 + 0.001 * k }' >> "$DATA/dset.jsonl"
done
solve dset

# 5. Phase synchronisation and norm limits (§III-B.1): a diagonal rest-to-rest move.
MOVE2='"current_position":[0,0],"target_position":[0.3,0.2]'
cat > "$DATA/phase.jsonl" << JSON
{"id":"none","synchronization":"none",$MOVE2,$PAPER2}
{"id":"time","synchronization":"time",$MOVE2,$PAPER2}
{"id":"phase","synchronization":"phase",$MOVE2,$PAPER2}
{"id":"phase-norm","synchronization":"phase","norm_limits":true,$MOVE2,$PAPER2}
JSON
solve phase --profiles --sample 0.005

# 6. Path following (§III-B.2, §IV-C): a 2-D path through three via points, and the
#    paper's three-point 3-D path; each also stopping at every via point.
PATH2='"current_position":[0,0],"intermediate_positions":[[0.3,0.0],[0.38,0.25],[0.1,0.32]],"target_position":[0.0,0.12]'
PAPERPATH='"current_position":[0,0,0],"intermediate_positions":[[0.15,0.15,0]],"target_position":[0.3,0.3,0.15]'
cat > "$DATA/path.jsonl" << JSON
{"id":"path2d",$PATH2,$PAPER2}
{"id":"path2d-stop",$PATH2,$PAPER2,"stop_at_via":[0,1,2]}
{"id":"path2d-tol",$PATH2,$PAPER2,"corner_tolerance":0.005}
{"id":"paper-path",$PAPERPATH,$PAPER3}
{"id":"paper-path-stop",$PAPERPATH,$PAPER3,"stop_at_via":[0]}
JSON
solve path --profiles --sample 0.005

# 7. Poses (§IV-A): a rest-to-rest move (fixed axis), then a re-plan from the state it
#    has at t = 8 s towards another pose (rotation vector chart re-anchored there).
LIMP='"linear_limits":{"max_velocity":[0.15,0.15,0.15],"max_acceleration":[0.3,0.3,0.3],"max_jerk":[0.9,0.9,0.9]},"angular_limits":{"max_velocity":0.1,"max_acceleration":0.2,"max_jerk":0.6}'
# 120 degrees about (1, 1, 0)/sqrt(2): (cos 60°, sin 60°/sqrt(2), sin 60°/sqrt(2), 0)
echo "{\"id\":\"pose1\",\"current_pose\":{\"position\":[0,0,0],\"orientation\":[1,0,0,0]},\"target_pose\":{\"position\":[0.2,0.1,0.0],\"orientation\":[0.5,0.6123724356957945,0.6123724356957945,0.0]},$LIMP}" > "$DATA/pose1.jsonl"
solve pose1 --profiles --sample 0.02
# 90 degrees about z from the start orientation: (cos 45°, 0, 0, sin 45°)
"$PY" "$HERE/plot_figures.py" replan "$DATA/pose1.answers.jsonl" 8.0 \
  '{"position":[0.1,0.25,0.05],"orientation":[0.7071067811865476,0.0,0.0,0.7071067811865476]}' \
  "{$LIMP}" > "$DATA/pose2.jsonl"
solve pose2 --profiles --sample 0.02

"$PY" "$HERE/plot_figures.py" plot "$DATA" "$OUT"
ls -l "$OUT"/algorithm_*.png
