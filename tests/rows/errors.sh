#!/bin/sh
# A bad cell and a failing statement each report FILE:LINE:COLUMN; the other rows still run and
# the exit status is 1 at the end. JSON Lines binds arrays: 3 numbers a vector, 4 a quaternion.
set -u
q=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "$*"; exit 1; }
printf 'a,b\n1,2\n3,x7\n4,0\n5,10\n' >"$dir/d.csv"
"$q" --rows "$dir/d.csv" -e 'a / b' >"$dir/out" 2>"$dir/err"
status=$?
[ $status -eq 1 ] || fail "status $status, want 1"
[ "$(cat "$dir/out")" = "$(printf '1/2\n1/2')" ] || fail "values: $(cat "$dir/out")"
grep -q "d.csv:3:3: error: 'x7' is not a number (column 'b')" "$dir/err" || fail "bad cell: $(cat "$dir/err")"
grep -q "d.csv:4:1: error: division by zero (row 3)" "$dir/err" || fail "division: $(cat "$dir/err")"
grep -q -- "-e:1:5: note: in this statement" "$dir/err" || fail "note: $(cat "$dir/err")"
# JSON out: one object a row with the row's number
"$q" --rows "$dir/d.csv" --format json -e 'a / b' >"$dir/out" 2>/dev/null
grep -q '"text": "1/2", "exact": true, "value": 0.5, "index": 4}' "$dir/out" || fail "json: $(cat "$dir/out")"
# JSON Lines in, scalar-last
printf '{"q": [0, 0, 1, 0], "v": [1, 0, 0]}\n{"q": [0, 0, 0, 1], "v": [0, 2, 0]}\n' >"$dir/d.jsonl"
out=$("$q" --rows "$dir/d.jsonl" --order xyzw -e 'R(q, v)') || fail "jsonl status"
[ "$out" = "$(printf '(-1, 0, 0)\n(0, 2, 0)')" ] || fail "jsonl: $out"
# a header that binds a constant stops before any row
printf 'pi,b\n1,2\n' >"$dir/c.csv"
"$q" --rows "$dir/c.csv" -e 'b' >"$dir/out" 2>"$dir/err"
[ $? -eq 1 ] || fail "constant header status"
grep -q "c.csv:1:1: error: the column name 'pi' is a constant" "$dir/err" || fail "header: $(cat "$dir/err")"
echo ok
