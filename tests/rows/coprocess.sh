#!/bin/sh
# A producer that writes one row and waits for its answer before it writes the next: quatcalc
# must answer each row as it arrives (line by line, flushed), not when its input ends. A hang
# fails by CTest's timeout (120 s, far beyond an answer's milliseconds).
set -eu
q=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkfifo "$dir/in" "$dir/out" "$dir/in2" "$dir/out2"
"$q" --rows - -e 'x * 2' <"$dir/in" >"$dir/out" &
exec 3>"$dir/in" 4<"$dir/out"
echo x >&3
echo 3 >&3
read -r a <&4 || { echo "no answer to the first row"; exit 1; }
[ "$a" = 6 ] || { echo "first row: got '$a', want 6"; exit 1; }
echo 0.25 >&3
read -r b <&4 || { echo "no answer to the second row"; exit 1; }
[ "$b" = 1/2 ] || { echo "second row: got '$b', want 1/2"; exit 1; }
# statements on a pipe are answered as they arrive too
exec 3>&- 4<&-
"$q" <"$dir/in2" >"$dir/out2" &
exec 5>"$dir/in2" 6<"$dir/out2"
echo 'q = rot([0, 0, 1], π/2)' >&5
echo 'R(q, [1, 0, 0])' >&5
read -r c <&6 || { echo "no answer to the statement"; exit 1; }
[ "$c" = "(0, 1, 0)" ] || { echo "statement: got '$c', want (0, 1, 0)"; exit 1; }
exec 5>&- 6<&-
wait
echo ok
