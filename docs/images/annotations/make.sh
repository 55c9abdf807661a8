#!/usr/bin/env bash
# The orientation marker and scale bar on the sample CT (docs/user-guide.md, "Orientation marker,
# scale bar and burned-in patient fields"):
#   docs/images/annotations/make.sh [build/studio/tfstudio-cli]
# The CT through samples/data/ct-head-oriented.nhdr (the sample's voxels with their patient
# frame, written by `./tfs.sh samples`), so the letters name patient directions.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cli=${1:-$root/build/studio/tfstudio-cli}
ct=$root/samples/data/ct-head-oriented.nhdr
[[ -f $ct ]] || { echo "make.sh: $ct is missing (run ./tfs.sh samples)" >&2; exit 2; }
"$cli" render "$ct" --tf "$root/samples/tf/ct-skin.json" \
    --view anterior --zoom 1.2 --size 320 --orientation-marker --scale-bar \
    -o "$here/ct-anterior-annotated.png"
# Turned 30 degrees from the front towards the patient's left (head up): two letters at the
# sides.
"$cli" render "$ct" --tf "$root/samples/tf/ct-bone.json" \
    --azimuth 90 --elevation 60 --roll -90 --zoom 1.2 --size 320 --orientation-marker --scale-bar \
    -o "$here/ct-oblique-annotated.png"
