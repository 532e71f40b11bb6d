#!/usr/bin/env bash
# Issue 15: load time and peak memory of Voxscope's DICOM series reader against ITK's plain
# ImageSeriesReader (GDCMImageIO + GDCMSeriesFileNames) on the same files: the 81-image MR series
# of ../shared/data/formats/dicom/mr-b0dwi and a 300-image 512x512 CT series written to a
# temporary folder. Builds nothing; takes the build folder holding bench/voxscope_dicom_load_compare
#   make -C build voxscope_dicom_load_compare && bash scripts/dicom_load_compare.sh build
# Each reader runs in its own process, first once untimed (warm page cache), then RUNS times
# under /usr/bin/time -v, the two readers alternating so that noise from other work on the
# machine falls on both; then, where hyperfine is installed, RUNS times under hyperfine.
# Columns: the median of the program's own ms (folder scan to volume in memory), hyperfine's
# median ms for the whole process (start-up and ITK's libraries included), the largest
# "Maximum resident set size" of the runs, and Voxscope's median over ITK's.
set -euo pipefail
build="${1:-build}"
runs="${RUNS:-5}"
root="$(cd "$(dirname "$0")/.." && pwd)"
data="${VOXSCOPE_DATA_DIR:-$root/../shared/data}"
bin="$build/bench/voxscope_dicom_load_compare"
[ -x "$bin" ] || { echo "dicom_load_compare: no $bin (build voxscope_dicom_load_compare)" >&2; exit 1; }
mr="$data/formats/dicom/mr-b0dwi"
[ -d "$mr" ] || { echo "dicom_load_compare: no $mr" >&2; exit 1; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bin" --write-ct300 "$tmp/ct300" >/dev/null

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

rows="$tmp/rows"
: >"$rows"
for entry in "mr-b0dwi:$mr" "ct300:$tmp/ct300"; do
    series="${entry%%:*}"
    folder="${entry#*:}"
    for reader in itk voxscope; do
        "$bin" "--$reader" "$folder" >/dev/null  # untimed: warms the page cache
        : >"$tmp/$reader.ms"
        : >"$tmp/$reader.rss"
    done
    for ((i = 0; i < runs; ++i)); do
        for reader in itk voxscope; do
            json="$(/usr/bin/time -v -o "$tmp/time" "$bin" "--$reader" "$folder")"
            echo "$json" | jq -r .ms >>"$tmp/$reader.ms"
            echo "$json" | jq -c .dims >"$tmp/$reader.dims"
            awk -F': ' '/Maximum resident set size/ { print $2 }' "$tmp/time" >>"$tmp/$reader.rss"
        done
    done
    if ! cmp -s "$tmp/itk.dims" "$tmp/voxscope.dims"; then
        echo "dicom_load_compare: $series: ITK reads $(cat "$tmp/itk.dims"), Voxscope $(cat "$tmp/voxscope.dims")" >&2
    fi
    for reader in itk voxscope; do
        process="-"
        if command -v hyperfine >/dev/null; then
            hyperfine --style none --warmup 1 --runs "$runs" --export-json "$tmp/hf.json" \
                "$bin --$reader $folder" >/dev/null
            process="$(jq '.results[0].median * 1000 | round' "$tmp/hf.json")"
        fi
        ms="$(median <"$tmp/$reader.ms")"
        rss="$(sort -n "$tmp/$reader.rss" | tail -n 1)"
        echo "$series $reader $ms $process $((rss / 1024)) $(cat "$tmp/$reader.dims")" >>"$rows"
    done
done

printf '%-9s %-9s %10s %12s %13s %9s  %s\n' series reader "median ms" "process ms" "peak RSS MB" "vs ITK" dims
awk '{
    if ($2 == "itk") { base = $3 }
    ratio = ($2 == "itk") ? "-" : sprintf("%.2fx", $3 / base)
    printf "%-9s %-9s %10.1f %12s %13s %9s  %s\n", $1, $2, $3, $4, $5, ratio, $6
}' "$rows"
