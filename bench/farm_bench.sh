#!/usr/bin/env bash
# Wall time of an export run locally against the same export on a single-node Slurm farm of
# 4 chunks (the cluster of tests/farm/slurm_cluster.sh, started and stopped here), with the
# load average before each. Numbers in docs/farm.md.
#   bench/farm_bench.sh TFSTUDIO-CLI PROJECT OUTDIR [EXPORT FLAGS...]
set -euo pipefail
cli=$1 project=$2 out=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../tests/farm/slurm_cluster.sh"
rm -rf "$out" && mkdir -p "$out"
cluster=$(mktemp -d /tmp/tfs-slurm.XXXXXX)
trap 'cluster_stop; rm -rf "$cluster"' EXIT
cluster_start "$cluster" || { echo "the Slurm daemons cannot start: $CLUSTER_WHY"; exit 1; }
ms() { echo $((($(date +%s%N) - $1) / 1000000)); }

echo "local: load average $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s%N)
"$cli" export "$project" -o "$out/local.mp4" --cache "$out/local-cache" -q "$@"
echo "local export: $(ms "$start") ms"

echo "farm: load average $(cut -d' ' -f1-3 /proc/loadavg)"
start=$(date +%s%N)
"$cli" farm "$project" -o "$out/farm.mp4" --slurm --chunks 4 "$@" 2>/dev/null
until "$cli" farm status "$out/farm.mp4.farm" | grep -q '^all done'; do
    if "$cli" farm status "$out/farm.mp4.farm" | grep -q 'not done and not queued'; then
        "$cli" farm status "$out/farm.mp4.farm"
        exit 1
    fi
    sleep 0.5
done
echo "farm, 4 chunks: $(ms "$start") ms"
for f in "$out"/farm.mp4.farm/logs/*.out; do echo "  $(basename "$f"): $(tail -1 "$f")"; done
cmp -s <(ffmpeg -v error -i "$out/local.mp4" -f framemd5 - | grep -v '^#' | awk -F, '{print $NF}') \
    <(ffmpeg -v error -i "$out/farm.mp4" -f framemd5 - | grep -v '^#' | awk -F, '{print $NF}') &&
    echo "videos identical frame by frame" || echo "VIDEOS DIFFER"
