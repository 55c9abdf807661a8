#!/usr/bin/env bash
# The standard views of the sample heads (docs/formats.md, "Standard views"):
#   docs/images/views/make.sh [build/studio/tfstudio-cli]
# The sample CT's header has no patient frame; a copy with `space: left-anterior-superior` (its
# real frame: InVesalius stores DICOM's rows flipped) gives it one. The MRI (NIfTI) has its sform.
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
for view in anterior posterior left right superior inferior; do
    "$cli" render "$tmp/ct-head-oriented.nhdr" --tf "$root/samples/tf/ct-skin.json" \
        --view "$view" --zoom 1.2 --size 256 -o "$here/ct-$view.png"
    "$cli" render "$root/samples/data/mri-head.nii.gz" --tf "$root/samples/tf/mri-skin.json" \
        --view "$view" --zoom 1.2 --size 256 -o "$here/mri-$view.png"
done
