#!/usr/bin/env bash
# run_example.sh DOC NAME KIND OCPAUDIT CASE CSV: runs the example NAME of DOC
# (the code between "<!-- example: NAME -->" and "<!-- /example -->", fences
# dropped) with KIND's interpreter on CSV, then audits what it wrote with
# CASE; exit 0 when the audit passes, 77 (skipped) when the interpreter is
# missing, 1 otherwise.
set -uo pipefail
doc=$1 name=$2 kind=$3 ocpaudit=$4 case_file=$5 csv=$6
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
awk -v start="<!-- example: $name -->" '
  $0 == start { inside = 1; next }
  $0 == "<!-- /example -->" { inside = 0 }
  inside && !/^```/ { print }' "$doc" > "$dir/example"
if [ ! -s "$dir/example" ]; then echo "no example '$name' in $doc"; exit 1; fi
case $kind in
  python)
    python=${OCPAUDIT_PYTHON:-}
    if [ -z "$python" ]; then echo "SKIP: no python3 with h5py (Debian python3-h5py)"; exit 77; fi
    out="$dir/solution.h5"
    "$python" "$dir/example" "$csv" "$out" || exit 1 ;;
  octave|octave-h5)
    if ! command -v octave > /dev/null; then echo "SKIP: no octave (Debian octave)"; exit 77; fi
    if [ "$kind" = octave-h5 ]; then
      has=$(octave --no-gui --quiet --no-window-system --eval "disp(exist('h5create') > 0 && exist('h5writeatt') > 0)" 2>/dev/null | head -1)
      if [ "$has" != 1 ]; then echo "SKIP: this octave has no h5create/h5write/h5writeatt (MATLAB's; Octave 7 lacks them)"; exit 77; fi
      out="$dir/solution.h5"
    else
      out="$dir/solution.mat"
    fi
    # NOTE: the example is a function file (MATLAB has no argv): saved under its
    # function's name and called with the CSV and the output path.
    fn=$(sed -n 's/^function *\([A-Za-z_0-9]*\)(.*/\1/p' "$dir/example" | head -1)
    if [ -z "$fn" ]; then echo "the example '$name' is not a function file"; exit 1; fi
    cp "$dir/example" "$dir/$fn.m"
    (cd "$dir" && octave --no-gui --quiet --no-window-system --eval "$fn('$csv', '$out')") || true
    if [ ! -s "$out" ]; then echo "the example wrote nothing to $out"; exit 1; fi ;;
  *) echo "unknown kind $kind"; exit 1 ;;
esac
"$ocpaudit" check "$out" --case "$case_file"
status=$?
echo "ocpaudit check exited $status"
[ $status -eq 0 ] || exit 1
