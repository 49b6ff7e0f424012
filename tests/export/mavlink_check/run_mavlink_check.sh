#!/usr/bin/env bash
# ctest Export.MavlinkCheck: write the export fixture's QGroundControl legs, then encode every item
# as a MAVLink MISSION_ITEM_INT with node-mavlink (mavlink_check.mjs). Exit 77 (ctest: skipped)
# with a message when node/npm are missing or the pinned package cannot be installed.
# Usage: run_mavlink_check.sh WRITE_EXAMPLE_LEGS WORK_DIR
set -euo pipefail
writer=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "mavlink_check: skipped: node and npm are not installed"
  exit 77
fi
mkdir -p "$work/legs"
cp "$here/package.json" "$here/package-lock.json" "$here/mavlink_check.mjs" "$work/"
if [ ! -d "$work/node_modules/node-mavlink" ] ||
   ! cmp -s "$here/package-lock.json" "$work/node_modules/.package-lock.json.used"; then
  if ! (cd "$work" && npm ci --no-audit --no-fund --loglevel=error >npm.log 2>&1); then
    echo "mavlink_check: skipped: npm ci could not install node-mavlink (see $work/npm.log)"
    exit 77
  fi
  cp "$here/package-lock.json" "$work/node_modules/.package-lock.json.used"
fi
rm -f "$work"/legs/leg-*.plan
"$writer" "$work/legs"
node "$work/mavlink_check.mjs" "$work/legs"
