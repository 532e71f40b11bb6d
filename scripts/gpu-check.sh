#!/usr/bin/env bash
# Issue 16's figures on a GPU machine, in one run (that machine has no packages: the bundle of
# ../shared/tools/gpu-bundle.sh brings voxscope and its libraries). Prints one JSON line per
# benchmark and a table: ms per frame, G samples/s (samples a frame takes without leaps or early
# termination, over the median), and that rate as a share of the GPU's trilinear-fetch limit.
#   Here:   make build && ../shared/tools/gpu-bundle.sh build/voxscope .gpu/gpu-bundle.tar.xz
#           cp ../shared/data/foot.raw .gpu/      (.gpu/ ignored through .git/info/exclude)
#   There:  bash scripts/gpu-check.sh .gpu        (carry .gpu; write $OUT/gpu-check.txt)
# FETCH_LIMIT_GS: the GPU's trilinear samples per second in G (H100: about 520).
# SIZE and VOLUME make a quick trial run on any machine, e.g. SIZE=256x256 VOLUME=64.
set -euo pipefail
dir="${1:-.gpu}"
size="${SIZE:-1920x1080}"
volume="phantom:shepp-logan:${VOLUME:-512}"
limit="${FETCH_LIMIT_GS:-520}"
frames="${FRAMES:-10}"
[ -d "$dir/gpu-bundle" ] || tar -C "$dir" -xf "$dir/gpu-bundle.tar.xz"
voxscope="$dir/gpu-bundle/run.sh"
results="$(mktemp)"

bench() {  # a label, then voxscope bench's arguments
    local label="$1"
    shift
    if line="$("$voxscope" bench "$@" --frames "$frames" 2>&1 | tail -n 1)"; then
        echo "$line"
        echo "$label|$line" >>"$results"
    else
        echo "gpu-check: $label failed: $line" >&2
    fi
}

"$voxscope" bench phantom:shepp-logan:32 --size 32x32 --frames 1 | tail -n 1  # the driver found?
for pipeline in fragment compute; do
    for mode in "--mode mip" "--shading off" "--shading on"; do
        bench "$volume $size $pipeline ${mode#--}" "$volume" --size "$size" \
            --pipeline "$pipeline" $mode
    done
done
if [ -f "$dir/foot.raw" ]; then
    for mode in "--mode mip" "--shading off" "--shading on"; do
        bench "foot 512x512 fragment ${mode#--}" "$dir/foot.raw" --size 512x512 $mode
    done
fi

echo
echo "| run | ms per frame (median) | G samples/s | share of the fetch limit ($limit G/s) |"
echo "|---|---|---|---|"
while IFS='|' read -r label json; do
    # No Python there: the two numbers are read out of the JSON line with grep and awk.
    median=$(grep -o '"median":[0-9.e+-]*' <<<"$json" | cut -d: -f2)
    rate=$(grep -o '"gsamples_per_s":[0-9.e+-]*' <<<"$json" | cut -d: -f2)
    awk -v label="$label" -v median="$median" -v rate="$rate" -v limit="$limit" \
        'BEGIN { printf "| %s | %.2f | %.1f | %.1f %% |\n", label, median, rate, 100 * rate / limit }'
done <"$results"
rm -f "$results"
