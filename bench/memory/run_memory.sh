#!/usr/bin/env bash
# The memory table of README.md ("Memory"): peak resident sets of the reader
# process and of the auditing process for one file, 16 to 5000 nodes (the
# flyby extremal, from ocpaudit_generate) and 1 to 100 phases (40-node phases of a
# circular Kepler orbit), each in a fresh bench_memory process.
# Usage: run_memory.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
bench=$build/bench/memory/bench_memory
generate=$build/producers/generator/ocpaudit_generate
[ -x "$bench" ] || { echo "no $bench: build the benchmarks (OCPAUDIT_BUILD_BENCHMARKS)"; exit 2; }
d=$(mktemp -d /tmp/ocpaudit-memory.XXXXXX)
trap 'rm -rf "$d"' EXIT
row() { # label file
    read -r nodes phases reader base peak seconds verdict < <("$bench" measure "$2")
    printf '| %s | %d | %d | %.1f | %.1f | %.1f | %.2f | %s |\n' "$1" "$nodes" "$phases" "$(echo "$reader / 1024" | bc -l)" \
        "$(echo "$base / 1024" | bc -l)" "$(echo "($peak - $base) / 1024" | bc -l)" "$seconds" "$verdict"
}
echo "| file | nodes | phases | reader peak (MiB) | audit process before (MiB) | audit's own peak (MiB) | seconds | verdict |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
if [ -x "$generate" ]; then
    for n in 16 40 100 500 1000 2000 5000; do
        "$generate" earth-mars-flyby --nodes "$n" --output "$d/flyby_$n.h5" > /dev/null
        row "flyby, $n LGL nodes" "$d/flyby_$n.h5"
    done
else
    echo "(no $generate: the node rows need the producers, OCPAUDIT_BUILD_PRODUCERS)"
fi
for p in 1 10 100; do
    "$bench" make-kepler "$d/kepler_$p.h5" --phases "$p" --nodes 40
    row "Kepler circle, $p x 40 nodes" "$d/kepler_$p.h5"
done
