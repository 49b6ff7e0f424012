#!/usr/bin/env bash
# docs/images/coverage_vs_altitude.png: covered share of the area against the UAV's altitude for
# the default deployment under free space and under 3GPP UMa-AV, and for data/uma-av.json, from
# `uavplan validate` (its covered-area column) at 12 altitudes. Needs gnuplot (not a build
# dependency: `apt-get install gnuplot-nox`) and a built uavplan.
#   bash docs/figures/coverage_vs_altitude.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
uav=${1:-build}/app/uavplan
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
alts='[25, 40, 60, 80, 100, 120, 150, 180, 210, 240, 270, 300]'
variant() {  # variant NAME SOURCE MODEL
  /usr/bin/python3 - "$2" "$3" "$alts" > "$work/$1.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
m["radio"]["model"] = sys.argv[2]
m["grid"]["fine"]["altitudes_m"] = json.loads(sys.argv[3])
print(json.dumps(m))
PY
  "$uav" validate "$work/$1.json" | awk '/^ +[0-9.]+ m +/ && / %$/ {print $1, $(NF-1)}' \
    > "$work/$1.dat"
}
variant fs data/default.json free_space
variant uma data/default.json 3gpp-uma-av
variant sectors data/uma-av.json 3gpp-uma-av
gnuplot <<GP
set terminal pngcairo size 900,640 font "DejaVu Sans,12"
set output "docs/images/coverage_vs_altitude.png"
set title "Covered share of the 16 x 16 km area against altitude (uavplan validate)"
set xlabel "UAV altitude (m)"
set ylabel "covered area (%)"
set yrange [0:105]
set xrange [0:310]
set grid
set key outside bottom center vertical
plot "$work/fs.dat" using 1:2 with linespoints lw 2 pt 7 title "default stations (20 dBm, isotropic), free space", \
     "$work/uma.dat" using 1:2 with linespoints lw 2 pt 5 title "the same stations, 3GPP UMa-AV", \
     "$work/sectors.dat" using 1:2 with linespoints lw 2 pt 9 title "data/uma-av.json (46 dBm, 3 sectors a site), UMa-AV"
GP
for f in fs uma sectors; do echo "$f: $(tr '\n' ' ' < "$work/$f.dat")"; done
