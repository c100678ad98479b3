#!/bin/sh
# make-copyright.sh OUT HEAD FILE...: the package's copyright file, our HEAD and then each FILE
# (the Debian copyright files of the libraries compiled into the binary) under a rule naming it.
set -eu
out=$1 head=$2
shift 2
{
  cat "$head"
  for f in "$@"; do
    printf '\n---- %s\n\n' "$f"
    cat "$f"
  done
} >"$out.tmp"
mv "$out.tmp" "$out"
