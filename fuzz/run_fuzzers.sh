#!/usr/bin/env bash
# Runs every libFuzzer target of BUILD_DIR (configured with
# -DOCPAUDIT_BUILD_FUZZERS=ON, clang) for SECONDS_EACH seconds, one after the
# other, one process at a time, and prints per target the executions, the
# coverage (libFuzzer's cov: edges, ft: features) and the findings, each
# classified by its stack as ours or a library's (fuzz/README.md).
#
# Usage: fuzz/run_fuzzers.sh BUILD_DIR SECONDS_EACH [TARGET ...]
#   TARGET: hdf5_reader reply_decoder case_loader mat_reader csv_reader (default: all)
#   SECONDS_EACH 0: no fuzzing, the figures and findings of the last run again.
# Corpora, logs and findings go to BUILD_DIR/fuzz-runs/{corpus,logs,findings}/TARGET.
# Exit status: 0 when no finding is in our code, 1 otherwise.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS_EACH [TARGET ...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
seconds=$2
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(hdf5_reader reply_decoder case_loader mat_reader csv_reader)
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${OCPAUDIT_SHARED_DIR:-$root/../shared}
runs=$build/fuzz-runs

# NOTE: leaks stay on (a leak is a finding); a library's refusal path that
# leaks shows as such a finding, classified by its stack like a crash.
export ASAN_OPTIONS=${ASAN_OPTIONS:-symbolize=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

seed_dir() {
  local target=$1 dir=$runs/seeds/$1
  rm -rf "$dir" && mkdir -p "$dir"
  case $target in
    hdf5_reader)
      for f in "$root"/cases/*/*.h5; do cp "$f" "$dir/$(basename "$(dirname "$f")")-$(basename "$f")"; done
      if [ -d "$shared/hostile-hdf5" ]; then
        for f in "$shared"/hostile-hdf5/*; do [ -f "$f" ] && cp "$f" "$dir/hostile-$(basename "$f")"; done
      fi ;;
    reply_decoder) "$build/fuzz/fuzz_make_reply_seeds" "$dir" "$root"/cases/*/*.h5 >/dev/null ;;
    case_loader) for f in "$root"/cases/*/case.json; do cp "$f" "$dir/$(basename "$(dirname "$f")").json"; done ;;
    mat_reader) cp "$root"/tests/importers/fixtures/*.mat "$dir"/ ;;
    csv_reader) cp "$root"/tests/importers/fixtures/*.csv "$dir"/ ;;
  esac
  echo "$dir"
}

# The first frame of a finding's stack that is in this project's sources or in a
# shared library other than libc and the C++ runtime: "ours" for the former,
# else the library's name. Frames of the sanitizer runtime (linked into the
# target, no source line), of glibc's sources and of the runtimes are skipped.
# "not-reproduced" when the input, run again alone, ends cleanly (fork mode
# records an empty crash input when a job dies while merging its corpus).
classify() {
  local binary=$1 input=$2 frame
  if timeout 120 "$binary" -timeout=3 -rss_limit_mb=2560 "$input" >/dev/null 2>&1; then
    echo "not-reproduced"
    return
  fi
  frame=$(timeout 120 "$binary" -timeout=3 -rss_limit_mb=2560 "$input" 2>&1 |
    grep -E '^ +#[0-9]+ 0x' |
    grep -E "($root/[^ ()]*\.(cpp|hpp|h|cc):[0-9]|\(/[^)]*\.so)" |
    grep -v -E '(libclang_rt|libc\.so|libstdc\+\+|libgcc_s|libm\.so)' |
    head -n 1) || true
  case $frame in
    *libhdf5*) echo "libhdf5" ;;
    *libmatio*) echo "matio" ;;
    *libmuparser*) echo "muparser" ;;
    *libz.so*) echo "zlib" ;;
    *"$root/"*) echo "ours" ;;
    *) echo "unclassified" ;;
  esac
}

ours_total=0
total_execs=0
summary=()
for target in "${targets[@]}"; do
  binary=$build/fuzz/fuzz_$target
  [ -x "$binary" ] || { echo "$binary: not built (cmake --build $build --target ocpaudit_fuzzers)" >&2; exit 2; }
  corpus=$runs/corpus/$target
  findings=$runs/findings/$target
  logs=$runs/logs/$target
  mkdir -p "$corpus" "$findings" "$logs"
  # NOTE: -fork=1 runs one fuzzing process at a time (the CPU of -jobs=1
  # -workers=1) and, with -ignore_*, keeps fuzzing after a finding, saving its
  # input: a crash inside libhdf5 on a hostile image would otherwise end the
  # whole run. -timeout: a run of 3 s is a hang, a finding (a valid file reads
  # in milliseconds; hangs inside libhdf5 cost their timeout each); -rss_limit_mb: above the
  # largest allocation read_limits lets a file declare.
  if [ "$seconds" -gt 0 ]; then
    seeds=$(seed_dir "$target")
    dict=()
    [ -f "$root/fuzz/$target.dict" ] && dict=(-dict="$root/fuzz/$target.dict")
    (cd "$logs" && nice -n 10 "$binary" "${dict[@]}" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -max_total_time="$seconds" -timeout=3 -rss_limit_mb=2560 -artifact_prefix="$findings/" \
        "$corpus" "$seeds" >"$logs/run.log" 2>&1) || true
  fi
  last=$(grep -E '^#[0-9]+' "$logs/run.log" | grep 'cov:' | tail -n 1 || true)
  execs=$(sed -E 's/^#([0-9]+).*/\1/' <<<"$last")
  cov=$(sed -E 's/.*cov: ([0-9]+).*/\1/' <<<"$last")
  ft=$(sed -E 's/.*ft: ([0-9]+).*/\1/' <<<"$last")
  execs=${execs:-0}
  total_execs=$((total_execs + execs))
  declare -A classes=()
  list=""
  for f in "$findings"/crash-* "$findings"/leak-* "$findings"/timeout-* "$findings"/oom-* "$findings"/slow-unit-*; do
    [ -f "$f" ] || continue
    class=$(classify "$binary" "$f")
    classes[$class]=$(( ${classes[$class]:-0} + 1 ))
    list+="    $class: $f"$'\n'
    [ "$class" = ours ] || [ "$class" = unclassified ] && ours_total=$((ours_total + 1))
  done
  found="none"
  if [ ${#classes[@]} -gt 0 ]; then
    found=""
    for c in "${!classes[@]}"; do found+="$c ${classes[$c]}, "; done
    found=${found%, }
  fi
  unset classes
  summary+=("$(printf '%-14s %12s %8s %8s   %s' "$target" "$execs" "${cov:-?}" "${ft:-?}" "$found")")
  [ -n "$list" ] && summary+=("${list%$'\n'}")
done

printf '%-14s %12s %8s %8s   %s\n' target executions cov ft findings
printf '%s\n' "${summary[@]}"
echo "total executions: $total_execs in ${#targets[@]} target(s) of $seconds s each"
echo "findings in our code (or unclassified): $ours_total"
[ "$ours_total" -eq 0 ]
