#!/usr/bin/env bash
# `tfstudio-cli farm` against a real Slurm: starts a single-node cluster of its own
# (slurm_cluster.sh), exports a small project of the sample CT head locally and on the farm with
# 4 chunks, cancels one chunk's job, resubmits it with `farm resubmit`, and compares the two
# videos frame by frame (ffmpeg's framemd5). Exit 77 (skipped) with one line only when the
# daemons cannot start.
#   slurm_farm_test.sh TFSTUDIO-CLI SOURCE-DIR SCRATCH-DIR
set -euo pipefail
cli=$1 src=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/slurm_cluster.sh"

rm -rf "$scratch" && mkdir -p "$scratch"
# Unix socket paths are short (108 bytes): the cluster lives in /tmp, the outputs in scratch.
cluster=$(mktemp -d /tmp/tfs-slurm.XXXXXX)
finish() {
    local rc=$?
    cluster_stop
    if ((rc != 0 && rc != 77)); then
        echo "--- logs (cluster in $cluster, outputs in $scratch)"
        tail -n 20 "$cluster"/log/*.log "$scratch"/farm.mp4.farm/logs/* 2>/dev/null || true
    else
        rm -rf "$cluster"
    fi
}
trap finish EXIT
fail() { echo "FAIL: $*"; exit 1; }

if ! cluster_start "$cluster"; then
    echo "SKIP: the Slurm daemons cannot start here: $CLUSTER_WHY"
    exit 77
fi

data=$src/samples/data
[[ -f $data/ct-head.nhdr ]] || fail "$data/ct-head.nhdr is missing (./tfs.sh samples makes it)"
# 9 frames: a linear segment and a similarity one (the tween job's work), 48 px.
cat >"$scratch/project.json" <<JSON
{"version": 1, "volume": "$data/ct-head.nhdr",
 "camera": {"azimuth": 180, "elevation": 90, "zoom": 1.3}, "size": [48, 48], "fps": 10,
 "keyframes": [{"tf": "$src/samples/tf/ct-skin.json", "label": "skin", "hold": 0.3},
               {"tf": "$src/samples/tf/ct-bone.json", "label": "bone"},
               {"tf": "$src/samples/tf/ct-skin.json", "label": "skin again"}],
 "segments": [{"method": "linear", "frames": 4}, {"method": "similarity", "frames": 4}]}
JSON
flags=(--generations 3 --population 8 --seed 5 --preset ultrafast --captions --progress-bar)

start=$(date +%s%N)
"$cli" export "$scratch/project.json" -o "$scratch/local.mp4" --cache "$scratch/local-cache" -q \
    "${flags[@]}" >/dev/null
local_ms=$((($(date +%s%N) - start) / 1000000))

start=$(date +%s%N)
"$cli" farm "$scratch/project.json" -o "$scratch/farm.mp4" --slurm --chunks 4 "${flags[@]}" \
    >"$scratch/submit.txt" 2>"$scratch/submit.err" || fail "farm: $(cat "$scratch/submit.err")"
frames_job=$(sed -n 's/^frame chunks: job \([0-9]*\).*/\1/p' "$scratch/submit.txt")
[[ -n $frames_job ]] || fail "no frame chunk job id in: $(cat "$scratch/submit.txt")"
grep -q '^tween segments: job [0-9]* (array of 1)' "$scratch/submit.txt" ||
    fail "no tween array in: $(cat "$scratch/submit.txt")"
grep -q '^assembly: job [0-9]* (after '"$frames_job"')' "$scratch/submit.txt" ||
    fail "no assembly after the chunks in: $(cat "$scratch/submit.txt")"
# Chunk 2 is killed while it waits for the tween (it has not run: the tween takes seconds).
scancel "${frames_job}_2"

farm=$scratch/farm.mp4.farm
# Waits until `farm status` shows the pattern (at most $2 seconds).
wait_status() {
    local i
    for ((i = 0; i < $2 * 2; i++)); do
        "$cli" farm status "$farm" >"$scratch/status.txt" 2>&1 || true
        grep -qE "$1" "$scratch/status.txt" && return 0
        sleep 0.5
    done
    fail "status never matched '$1': $(cat "$scratch/status.txt")"
}
# The other chunks finish; the assembly can never start (afterok on a cancelled task).
wait_status '^chunk 3 .* done' 120
wait_status '^assembly +PENDING \(DependencyNeverSatisfied\)' 30
grep -qE '^chunk 2 \(frames 4-5\) +not done and not queued' "$scratch/status.txt" ||
    fail "chunk 2 not reported as failed: $(cat "$scratch/status.txt")"
[[ ! -e $scratch/farm.mp4 ]] || fail "a video without chunk 2"
for k in 0 1 3; do [[ -e $farm/done/frames-$k ]] || fail "chunk $k has no marker"; done

"$cli" farm resubmit "$farm" >"$scratch/resubmit.txt" 2>&1 ||
    fail "resubmit: $(cat "$scratch/resubmit.txt")"
grep -q '^chunks 2 resubmitted: job' "$scratch/resubmit.txt" ||
    fail "chunk 2 not resubmitted alone: $(cat "$scratch/resubmit.txt")"
wait_status '^all done' 120
farm_ms=$((($(date +%s%N) - start) / 1000000))
[[ -s $scratch/farm.mp4 ]] || fail "no farm video"
# The resubmitted chunk rendered only its own frames; the rest came from the cache.
grep -q 'frames 4-5 of 0-8 (2 rendered, 0 from the frame cache)' "$farm"/logs/frames-2-*.out ||
    fail "chunk 2's log: $(cat "$farm"/logs/frames-2-*.out)"

md5() { ffmpeg -v error -i "$1" -f framemd5 - | grep -v '^#' | awk -F, '{print $NF}'; }
md5 "$scratch/local.mp4" >"$scratch/local.md5"
md5 "$scratch/farm.mp4" >"$scratch/farm.md5"
n=$(wc -l <"$scratch/local.md5")
((n >= 9)) || fail "the local video has $n frames"
cmp -s "$scratch/local.md5" "$scratch/farm.md5" ||
    fail "farm and local videos differ: $(diff "$scratch/local.md5" "$scratch/farm.md5" | head -3)"
echo "PASS: $n video frames identical; local export $local_ms ms, farm (4 chunks, one" \
    "cancelled and resubmitted) $farm_ms ms"
