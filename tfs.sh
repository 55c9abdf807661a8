#!/usr/bin/env bash
# tfstudio set-up: installs the Debian packages it needs (only those missing), builds, prepares
# the bundled sample data and runs the main job or the tests.
#   ./tfs.sh demo    a presentation video and a comparison video of the sample CT head (the main job)
#   ./tfs.sh test    build and run every test, then the library suites under ASan+UBSan and
#                    every fuzz harness for a fixed number of inputs (TFS_FUZZ_SCALE times more)
#   ./tfs.sh bench   the benchmarks behind docs/benchmarks.md
#   ./tfs.sh experiments  the edits and the metric check behind docs/editing-results.md, metric-check.md
#   ./tfs.sh sanitize | fuzz    those two stages alone
#   ./tfs.sh build | deps | samples
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD=${TFS_BUILD_DIR:-$ROOT/build}
JOBS=${TFS_JOBS:-$(nproc)}

PACKAGES=(
    g++ cmake make pkg-config ca-certificates
    libvtk9-dev libgdcm-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
    nlohmann-json3-dev libcli11-dev libspdlog-dev zlib1g-dev libpng-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    libavformat-dev libavcodec-dev libavutil-dev libswscale-dev libx264-dev ffmpeg
    libfreetype-dev fonts-dejavu-core
    qt6-base-dev qt6-charts-dev libgl-dev libqt6opengl6-dev
    xvfb xauth
    clang libclang-rt-14-dev llvm-14
    invesalius-examples mricron-data
    slurmctld slurmd slurm-client munge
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
    # Slurm and munge are for the farm test, which starts daemons of its own: installing them
    # must not start (or fail to start, without a slurm.conf) the system's. A policy-rc.d that
    # denies every start does that, for this install only, where the machine has none.
    local policy=/usr/sbin/policy-rc.d placed=0
    if [[ ! -e $policy ]]; then
        printf '#!/bin/sh\nexit 101\n' | "${sudo[@]}" tee "$policy" >/dev/null
        "${sudo[@]}" chmod 755 "$policy"
        placed=1
    fi
    local rc=0
    "${sudo[@]}" apt-get update -q && "${sudo[@]}" apt-get install -y -q --no-install-recommends \
        "${missing[@]}" || rc=$?
    ((placed == 0)) || "${sudo[@]}" rm -f "$policy"
    # Nor start them at the next boot, where this install is what brought them.
    local daemon
    for daemon in slurmctld slurmd munge; do
        [[ " ${missing[*]} " == *" $daemon "* ]] && command -v systemctl >/dev/null &&
            "${sudo[@]}" systemctl disable --quiet "$daemon" 2>/dev/null || true
    done
    return $rc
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
    log "  (a genetic search per in-between: ~15 s on 2 cores; cached for the next run)"
    "$cli" compare "$project" -o "$out/compare"
    # Even pacing re-times the solved in-betweens to equal image change (renders only).
    log "the focus+context presentation video (512 px, captions, fisheye on the bone, even pacing)"
    "$cli" export "$project" -o "$out/presentation.mp4" --size 512 --fps 30 --captions \
        --progress-bar --pace even --monotone-pacing --cache "$out/compare/.cache"
    # Version-2 tracks: the skin opens along a plane (clipping track, cap on) while the camera
    # turns once about the head's axis (turntable) and the TF tweens to bone (optimal transport).
    log "the cut-away video (a clip plane opening the skin, a turntable, skin -> bone; ~1 min)"
    "$cli" export "$ROOT/samples/projects/ct-cutaway.json" -o "$out/cutaway.mp4" --captions \
        --cache "$out/.tfs-cache"
    log "rendering the sample heads into $out"
    for tf in "$ROOT"/samples/tf/ct-*.json; do
        "$cli" render "$ct" --tf "$tf" --azimuth 180 --elevation 90 --zoom 1.3 --size 512 \
            -o "$out/$(basename "${tf%.json}").png"
    done
    "$cli" render "$mri" --tf "$ROOT/samples/tf/mri-skin.json" --azimuth 180 --elevation 90 \
        --size 512 -o "$out/mri-skin.png"
    "$cli" render "$ROOT/samples/data/mri-brain.nii.gz" --tf "$ROOT/samples/tf/mri-brain.json" \
        --azimuth 240 --elevation 60 --size 512 -o "$out/mri-brain.png"
    log "fusing skin and bone with votes 1/1 by editing images (paper Fig. 1): a genetic search, ~2 s"
    "$cli" edit "$ROOT/samples/edits/ct-fuse-skin-bone.json" -o "$out/fuse-skin-bone" \
        --compare-linear
    log "done: the presentation video $out/presentation.mp4, the cut-away $out/cutaway.mp4"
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

# The sanitizer build: clang with ASan, UBSan (undefined behaviour is fatal) and libFuzzer's
# coverage, without the GUI and the benchmarks. LeakSanitizer's suppressions cover only
# allocations inside third-party libraries (.ci/lsan.supp says which and why).
SAN_BUILD=${TFS_SANITIZE_BUILD_DIR:-$ROOT/build-sanitize}
LIBRARY_SUITES=(core text tf io render similarity optimize edit selection timeline export)
sanitizer_env() {
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    export LSAN_OPTIONS=suppressions=$ROOT/.ci/lsan.supp:print_suppressions=0
    export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
}

sanitize_build() {
    log "building the sanitizer and fuzzer build in $SAN_BUILD"
    CC=clang CXX=clang++ cmake -S "$ROOT" -B "$SAN_BUILD" -DCMAKE_BUILD_TYPE=Release \
        -DTFS_SANITIZE=ON -DTFS_FUZZ=ON -DTFS_BUILD_GUI=OFF -DTFS_BUILD_BENCH=OFF \
        >"$SAN_BUILD.configure.log" 2>&1 || { cat "$SAN_BUILD.configure.log"; exit 1; }
    local targets=()
    for s in "${LIBRARY_SUITES[@]}"; do targets+=("tfs_${s}_tests"); done
    cmake --build "$SAN_BUILD" -j "$JOBS" --target "${targets[@]}" \
        fuzz_volume_nrrd fuzz_volume_mhd fuzz_volume_nifti fuzz_tf_json fuzz_edit_spec fuzz_project
}

sanitize() {
    sanitize_build
    sanitizer_env
    log "the library suites under ASan + UBSan (${LIBRARY_SUITES[*]})"
    # Each suite's executable whole (the CLI, GUI and cluster tests need programs this tree
    # does not build), $JOBS at a time; a failing suite prints the end of its log.
    export TFS_SOURCE_DIR=$ROOT TFS_BINARY_DIR=$SAN_BUILD
    printf '%s\n' "${LIBRARY_SUITES[@]}" | xargs -P "$JOBS" -I{} sh -c '
        log=$0/tests/sanitize-{}.log
        if "$0/tests/tfs_{}_tests" --gtest_brief=1 >"$log" 2>&1; then
            echo "[tfs] {}: $(tail -n 1 "$log")" >&2
        else
            echo "[tfs] {} FAILED under the sanitizers:" >&2; tail -n 60 "$log" >&2; exit 255
        fi' "$SAN_BUILD"
}

# Each harness for a fixed number of inputs from its seed corpus (fuzz/corpus), seeded, from an
# empty working corpus: the same inputs on every machine, so what passed here passes in CI (a
# time budget would explore further on a faster machine). TFS_FUZZ_SCALE multiplies the counts
# for longer runs. A crash, a sanitizer report, a leak, a 10 s input or 2 GB of memory fails the
# run and leaves the input in $SAN_BUILD/fuzz/findings (add it to the regression tests).
fuzz() {
    sanitize_build
    sanitizer_env
    local scale=${TFS_FUZZ_SCALE:-1}
    local findings=$SAN_BUILD/fuzz/findings
    mkdir -p "$findings"
    local -A corpus=([fuzz_volume_nrrd]=nrrd [fuzz_volume_mhd]=mhd [fuzz_volume_nifti]=nifti
        [fuzz_tf_json]=tf [fuzz_edit_spec]=edit [fuzz_project]=project)
    # About 30 s each on 2 cores (the volume harnesses render what loads, hence fewer).
    local -A runs=([fuzz_volume_nrrd]=6000 [fuzz_volume_mhd]=25000 [fuzz_volume_nifti]=10000
        [fuzz_tf_json]=200000 [fuzz_edit_spec]=200000 [fuzz_project]=200000)
    for harness in fuzz_volume_nrrd fuzz_volume_mhd fuzz_volume_nifti fuzz_tf_json \
        fuzz_edit_spec fuzz_project; do
        local n=$((runs[$harness] * scale))
        log "fuzzing $harness: $n inputs"
        local work=$SAN_BUILD/fuzz/corpus-$harness
        rm -rf "$work" && mkdir -p "$work"
        "$SAN_BUILD/fuzz/$harness" -runs="$n" -timeout=10 -rss_limit_mb=2048 \
            -max_len=8192 -seed=1 -print_final_stats=1 -artifact_prefix="$findings/$harness-" \
            "$work" "$ROOT/fuzz/corpus/${corpus[$harness]}" 2>"$SAN_BUILD/fuzz/$harness.log" ||
            { tail -60 "$SAN_BUILD/fuzz/$harness.log"; log "$harness found a problem"; exit 1; }
        grep -E "^stat::(number_of_executed_units|average_exec_per_sec)" \
            "$SAN_BUILD/fuzz/$harness.log" >&2 || true
    done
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
    test) deps && build && samples && run_tests && sanitize && fuzz ;;
    sanitize) deps && samples && sanitize ;;
    fuzz) deps && fuzz ;;
    bench) deps && build && samples && bench ;;
    experiments) deps && build && samples && experiments ;;
    *)
        sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
        exit 2
        ;;
esac
