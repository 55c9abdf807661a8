#!/usr/bin/env bash
# The standard views of the sample heads (docs/formats.md, "Standard views"):
#   docs/images/views/make.sh [build/studio/tfstudio-cli]
# The CT through samples/data/ct-head-oriented.nhdr (the sample's voxels with their patient
# frame, written by `./tfs.sh samples`); the MRI (NIfTI) has its sform.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
cli=${1:-$root/build/studio/tfstudio-cli}
ct=$root/samples/data/ct-head-oriented.nhdr
[[ -f $ct ]] || { echo "make.sh: $ct is missing (run ./tfs.sh samples)" >&2; exit 2; }
for view in anterior posterior left right superior inferior; do
    "$cli" render "$ct" --tf "$root/samples/tf/ct-skin.json" \
        --view "$view" --zoom 1.2 --size 256 -o "$here/ct-$view.png"
    "$cli" render "$root/samples/data/mri-head.nii.gz" --tf "$root/samples/tf/mri-skin.json" \
        --view "$view" --zoom 1.2 --size 256 -o "$here/mri-$view.png"
done
