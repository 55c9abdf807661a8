#!/usr/bin/env bash
# tfstudio set-up: installs the Debian packages it needs (only those missing), builds, prepares
# the bundled sample data and runs the main job or the tests.
#   ./tfs.sh demo    a presentation video and a comparison video of the sample CT head (the main job)
#   ./tfs.sh test    build and run every test
#   ./tfs.sh bench   the benchmarks behind docs/benchmarks.md
#   ./tfs.sh experiments  the edits and the metric check behind docs/editing-results.md, metric-check.md
#   ./tfs.sh build | deps | samples
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD=${TFS_BUILD_DIR:-$ROOT/build}
JOBS=${TFS_JOBS:-$(nproc)}

PACKAGES=(
    g++ cmake make pkg-config ca-certificates
    libvtk9-dev libgdcm-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
    nlohmann-json3-dev libcli11-dev libspdlog-dev zlib1g-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libx264-dev ffmpeg
    libfreetype-dev fonts-dejavu-core
    qt6-base-dev qt6-charts-dev libgl-dev libqt6opengl6-dev
    xvfb xauth
    invesalius-examples mricron-data
)

log() { printf '\033[1m[tfs]\033[0m %s\n' "$*" >&2; }

deps() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
            missing+=("$p")
    done
    if ((${#missing[@]} == 0)); then
        log "all ${#PACKAGES[@]} Debian packages present"
        return
    fi
    log "installing: ${missing[*]}"
    local sudo=()
    [[ $(id -u) == 0 ]] || sudo=(sudo)
    export DEBIAN_FRONTEND=noninteractive
    "${sudo[@]}" apt-get update -q
    "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
    log "building (Release) in $BUILD"
    cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release "$@" >"$BUILD.configure.log" 2>&1 ||
        { cat "$BUILD.configure.log"; exit 1; }
    cmake --build "$BUILD" -j "$JOBS"
}

# The CT head from InVesalius's example project (a gzip tar: raw int16 LE 256x256x108 and a
# plist with the spacing) gets a detached NRRD header; the MRI head is a NIfTI file as shipped.
samples() {
    local data=$ROOT/samples/data
    mkdir -p "$data"
    if [[ ! -s $data/ct-head.raw ]]; then
        local inv=/usr/share/doc/invesalius-examples/examples/Cranium.inv3
        [[ -f $inv ]] || { log "missing $inv (package invesalius-examples)"; exit 2; }
        local tmp
        tmp=$(mktemp -d)
        tar -xzf "$inv" -C "$tmp"
        local matrix
        matrix=$(find "$tmp" -name matrix.dat | head -1)
        [[ $(stat -c %s "$matrix") == 14155776 ]] || { log "unexpected $matrix size"; exit 2; }
        mv "$matrix" "$data/ct-head.raw.tmp" && mv "$data/ct-head.raw.tmp" "$data/ct-head.raw"
        rm -rf "$tmp"
    fi
    cat >"$data/ct-head.nhdr" <<'NHDR'
NRRD0004
# CT head "ProMED CT 0051" from Debian's invesalius-examples (Cranium.inv3), values in HU
type: int16
dimension: 3
sizes: 256 256 108
spacings: 0.95703125 0.95703125 1.5
endian: little
encoding: raw
data file: ct-head.raw
NHDR
    # The same voxels with their patient frame: InVesalius stores DICOM's rows flipped, so the
    # axes point left, anterior, superior (the standard views need it; the file above has none).
    cat >"$data/ct-head-oriented.nhdr" <<'NHDR'
NRRD0004
# CT head "ProMED CT 0051" (Cranium.inv3) with its patient frame: voxel axes left, anterior, superior
type: int16
dimension: 3
sizes: 256 256 108
space: left-anterior-superior
space directions: (0.95703125,0,0) (0,0.95703125,0) (0,0,1.5)
endian: little
encoding: raw
data file: ct-head.raw
NHDR
    ln -sf /usr/share/mricron/templates/ch2.nii.gz "$data/mri-head.nii.gz"
    ln -sf /usr/share/mricron/templates/ch2bet.nii.gz "$data/mri-brain.nii.gz"  # skull-stripped
    log "sample data in $data (ct-head.nhdr, ct-head-oriented.nhdr, mri-head.nii.gz, mri-brain.nii.gz)"
}

demo() {
    local out=$ROOT/out/demo
    mkdir -p "$out"
    local cli=$BUILD/studio/tfstudio-cli
    local ct=$ROOT/samples/data/ct-head.nhdr mri=$ROOT/samples/data/mri-head.nii.gz
    local project=$ROOT/samples/projects/ct-presentation.json
    # The similarity tweens are solved once, by compare; export takes them from its cache.
    log "tweening skin -> bone -> skull under translucent skin: linearly, by optimal transport and by similarity"
    log "  (a genetic search per in-between: ~2 min on 2 cores; cached for the next run)"
    "$cli" compare "$project" -o "$out/compare"
    # Even pacing re-times the solved in-betweens to equal image change (renders only).
    log "the focus+context presentation video (512 px, captions, fisheye on the bone, even pacing)"
    "$cli" export "$project" -o "$out/presentation.mp4" --size 512 --fps 30 --captions \
        --progress-bar --pace even --monotone-pacing --cache "$out/compare/.cache"
    log "rendering the sample heads into $out"
    for tf in "$ROOT"/samples/tf/ct-*.json; do
        "$cli" render "$ct" --tf "$tf" --azimuth 180 --elevation 90 --zoom 1.3 --size 512 \
            -o "$out/$(basename "${tf%.json}").png"
    done
    "$cli" render "$mri" --tf "$ROOT/samples/tf/mri-skin.json" --azimuth 180 --elevation 90 \
        --size 512 -o "$out/mri-skin.png"
    "$cli" render "$ROOT/samples/data/mri-brain.nii.gz" --tf "$ROOT/samples/tf/mri-brain.json" \
        --azimuth 240 --elevation 60 --size 512 -o "$out/mri-brain.png"
    log "fusing skin and bone with votes 1/1 by editing images (paper Fig. 1): a genetic search, ~6 s"
    "$cli" edit "$ROOT/samples/edits/ct-fuse-skin-bone.json" -o "$out/fuse-skin-bone" \
        --compare-linear
    log "done: the presentation video $out/presentation.mp4"
    log "  the comparison video $out/compare/comparison.mp4 (linear, optimal transport, similarity),"
    log "  its plots $out/compare/change.png and $out/compare/{linear,ot,similarity}/similarity.png"
    log "  images in $out; the fused TF and its report in $out/fuse-skin-bone"
    log "  (comparison.png: sources, best linear TF combination, edit result: translucent skin"
    log "  over the skull; report.json's visibility_shares: each source's share of the screen)"
}

# The experiments behind docs/editing-results.md and docs/metric-check.md: the sample edits
# under the default energy and the paper's contour metrics, and the metric validity suite under
# every energy (its labelled candidate images in out/experiments/metric-check).
experiments() {
    local out=$ROOT/out/experiments cli=$BUILD/studio/tfstudio-cli
    mkdir -p "$out"
    for spec in ct-fuse-skin-bone ct-fuse-skin-bone-73 ct-delete-skin-lazy ct-fuse-scissors \
        ct-blend-skin-bone; do
        for metric in edge+visibility contour contour-paper; do
            "$cli" edit "$ROOT/samples/edits/$spec.json" --metric "$metric" --compare-linear -q \
                -o "$out/$spec-$metric"
        done
    done
    "$cli" metric-check "$ROOT/samples/validity/suite.json" --json "$out/metric-check.json" \
        --images "$out/metric-check" | tee "$out/metric-check.txt"
}

run_tests() {
    log "running the tests"
    (cd "$BUILD" && ctest --output-on-failure -j "$JOBS" --timeout 600)
}

bench() {
    local out=$ROOT/out/bench
    mkdir -p "$out"
    xvfb-run -a -s "-screen 0 1024x768x24" "$BUILD/bench/tfs-bench-render" \
        "$ROOT/samples/data/ct-head.nhdr" "$ROOT/samples/tf" | tee "$out/render.txt"
}

case "${1:-}" in
    deps) deps ;;
    build) deps && build ;;
    samples) deps && samples ;;
    demo) deps && build && samples && demo ;;
    test) deps && build && samples && run_tests ;;
    bench) deps && build && samples && bench ;;
    experiments) deps && build && samples && experiments ;;
    *)
        sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
        exit 2
        ;;
esac
