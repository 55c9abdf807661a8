#!/usr/bin/env bash
# Re-makes the selection masks behind ct-delete-skin-lazy.json and ct-fuse-scissors.json, and
# the images of docs/selection.md: renders the face view, lazy-snaps the skull on the skin-over-
# bone image from a few strokes, traces the skull on the bone image with intelligent scissors,
# runs both edits, and ranks viewpoints. Needs the samples (./tfs.sh samples) and a build.
#   samples/edits/make-selection-masks.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
CLI=${1:-build}/studio/tfstudio-cli
VIEW=(--azimuth 180 --elevation 90 --zoom 1.3 --size 256)
WORK=out/selection  # the edits' full outputs (report.json etc.) stay here
IMG=docs/images/selection
mkdir -p "$IMG" samples/edits/masks "$WORK"

$CLI render samples/data/ct-head.nhdr --tf samples/edits/ct-skin-over-bone.tf.json "${VIEW[@]}" \
    -o "$IMG/delete-source.png"
$CLI render samples/data/ct-head.nhdr --tf samples/tf/ct-bone.json "${VIEW[@]}" -o "$WORK/bone.png"
$CLI render samples/data/ct-head.nhdr --tf samples/tf/ct-skin.json "${VIEW[@]}" -o "$WORK/skin.png"

# Yellow strokes on the skull (keep), blue ones on the ears, the head rest and the background.
$CLI select lazy "$IMG/delete-source.png" --brush 2 \
    --fg-stroke "90,95;165,95" --fg-stroke "128,118;128,140" \
    --fg-stroke "85,165;100,180" --fg-stroke "170,165;158,180" \
    --bg-stroke "45,160;48,190" --bg-stroke "210,160;207,190" --bg-stroke "10,235;245,235" \
    --bg-stroke "10,10;70,10" --bg-stroke "30,120;30,200" --bg-stroke "228,120;228,200" \
    -o samples/edits/masks/ct-skull-lazy.png --overlay "$IMG/delete-lazy-overlay.png" --json \
    > "$WORK/lazy.json"

# Twelve clicks around the skull, a few pixels off its outline.
$CLI select scissors "$WORK/bone.png" \
    --points "128,60;165,68;186,95;192,135;186,170;175,195;128,197;80,195;70,170;64,135;70,95;92,68" \
    -o samples/edits/masks/ct-skull-scissors.png --overlay "$IMG/fuse-scissors-overlay.png" --json \
    > "$WORK/scissors.json"
$CLI select rect "$WORK/skin.png" --rect 30,50,196,150 -o "$WORK/skin-rect.png" \
    --overlay "$IMG/fuse-skin-rect-overlay.png"

$CLI edit samples/edits/ct-delete-skin-lazy.json -o "$WORK/delete" --final-size 256 -q
$CLI edit samples/edits/ct-fuse-scissors.json -o "$WORK/fuse" --final-size 256 -q
cp "$WORK/delete/target.png" "$IMG/delete-result.png"
cp "$WORK/fuse/target.png" "$IMG/fuse-result.png"

$CLI viewpoint samples/data/ct-head.nhdr --tf samples/tf/ct-skin.json --zoom 1.3 \
    --sheet "$IMG/viewpoint-skin.png" --sheet-count 8 --tile 96 --columns 8
$CLI viewpoint samples/data/ct-head.nhdr --tf samples/tf/ct-skin.json --zoom 1.3 \
    --feature samples/edits/masks/ct-skull-lazy.png@180,90 \
    --sheet "$IMG/viewpoint-face.png" --sheet-count 8 --tile 96 --columns 8
