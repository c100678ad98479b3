#!/bin/sh
# A golden test of one examples/pictures/NAME.qc: run in WORK_DIR by the golden runner (its
# "# expect:" lines), then every SVG it names must be valid XML (xmllint) and the same bytes as
# the one committed beside it — the drawing is deterministic, and the committed pictures are what
# quatcalc draws.
#   check-pictures.sh RUN_EXAMPLE XMLLINT SOURCE_DIR WORK_DIR NAME
set -u
run_example=$1 xmllint=$2 srcdir=$3 work=$4 name=$5
dir="$srcdir/examples/pictures"
mkdir -p "$work" && cd "$work" || exit 1
status=0
"$run_example" "$dir/$name.qc" || status=1
for svg in $(grep -o '"[^"]*\.svg"' "$dir/$name.qc" | tr -d '"'); do
  if [ ! -f "$svg" ]; then
    echo "check-pictures: $name.qc wrote no $svg" >&2
    status=1
    continue
  fi
  "$xmllint" --noout "$svg" || status=1
  if ! cmp "$svg" "$dir/$svg"; then
    echo "check-pictures: $svg differs from examples/pictures/$svg" >&2
    status=1
  fi
done
exit $status
