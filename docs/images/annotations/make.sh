#!/usr/bin/env bash
# The orientation marker and scale bar on the sample CT (docs/user-guide.md, "Orientation marker,
# scale bar and burned-in patient fields"):
#   docs/images/annotations/make.sh [build/studio/tfstudio-cli]
# The sample CT's header has no patient frame; a copy with its real one (as in
# docs/images/views/make.sh) gives the letters patient directions.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cli=${1:-$root/build/studio/tfstudio-cli}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/ct-head-oriented.nhdr" <<NHDR
NRRD0004
type: int16
dimension: 3
sizes: 256 256 108
space: left-anterior-superior
space directions: (0.95703125,0,0) (0,0.95703125,0) (0,0,1.5)
endian: little
encoding: raw
data file: $root/samples/data/ct-head.raw
NHDR
"$cli" render "$tmp/ct-head-oriented.nhdr" --tf "$root/samples/tf/ct-skin.json" \
    --view anterior --zoom 1.2 --size 320 --orientation-marker --scale-bar \
    -o "$here/ct-anterior-annotated.png"
# Turned 30 degrees from the front towards the patient's left (head up): two letters at the
# sides.
"$cli" render "$tmp/ct-head-oriented.nhdr" --tf "$root/samples/tf/ct-bone.json" \
    --azimuth 90 --elevation 60 --roll -90 --zoom 1.2 --size 320 --orientation-marker --scale-bar \
    -o "$here/ct-oblique-annotated.png"
