#!/bin/sh
# Checks the manual page man/quatcalc.1 against groff and against the real quatcalc binary.
#
#   check-man.sh lint     QUATCALC PAGE SOURCE_DIR
#       groff -man -ww -z reads the page without a single warning (also with -Tutf8, which takes
#       the page's UTF-8 branch, and through man-db when it is installed); the page is ASCII.
#   check-man.sh coverage QUATCALC PAGE SOURCE_DIR
#       the sections are bc's order; every option of `quatcalc --help` is in OPTIONS, every
#       built-in function of `:help functions` has an entry in FUNCTIONS, every constant of
#       `:help constants` one in CONSTANTS and every command of `:help commands` one in COMMANDS,
#       and the page documents nothing the binary does not have (hidden options included); the
#       version in .TH is the binary's.
#   check-man.sh examples QUATCALC PAGE SOURCE_DIR
#       runs every example of the page, as jq runs its manual's. In an .EX block, a line
#       "$ COMMAND" is a shell command (a trailing backslash continues it on the next line), run
#       in SOURCE_DIR with `quatcalc` standing for QUATCALC; the lines after it, up to the next
#       "$ " line or .EE, must be exactly what it writes to stdout and stderr together. Lines
#       "> ENTRY" (continued by "... " lines) are the entries of one session: the block's entries
#       run as one -e program and the other lines are its whole output. Blocks with neither are
#       not examples (the JSON schema, the diagnostic layout). An example in the prose ("π + 1
#       prints 1 + π") is checked by a roff comment under it, '.\" prints: ENTRY => OUTPUT': the
#       entry run as a -e program must print exactly that one line.
#
# Exit status 0 when the check passes, 1 when it fails, 77 (CTest's SKIP_RETURN_CODE) when lint
# finds no groff. POSIX sh, sed and awk only: a fresh Debian machine may have no python3.
set -u

if [ $# -ne 4 ]; then
  echo "usage: check-man.sh lint|coverage|examples QUATCALC PAGE SOURCE_DIR" >&2
  exit 2
fi
mode=$1 qc=$2 page=$3 srcdir=$4
LC_ALL=C
export LC_ALL
status=0
fail() {
  printf 'check-man: %s\n' "$*" >&2
  status=1
}
[ -r "$page" ] || { echo "check-man: cannot read $page" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/check-man.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' 0
trap 'exit 1' HUP INT TERM

# ---- the page as a reader sees it: groff escapes back to the characters they stand for -------
# A backslash the page means literally (\e, \[rs]) becomes the byte 001 until the end, so that a
# backslash left over is an escape this table does not know; `examples` refuses such a line.
bs=$(printf '\001')
cat >"$tmp/unescape.sed" <<EOF
s/\\\\e/$bs/g
s/\\\\\\[rs]/$bs/g
s/\\\\(aq/'/g
s/\\\\\\[aq]/'/g
s/\\\\(dq/"/g
s/\\\\\\[dq]/"/g
s/\\\\-/-/g
s/\\\\&//g
s/\\\\\\[\\*p]/π/g
s/\\\\\\[\\*e]/ε/g
s/\\\\\\[\\*h]/θ/g
s/\\\\\\[sr]/√/g
s/\\\\\\[mu]/×/g
s/\\\\\\[~~]/≈/g
s/\\\\\\[pc]/·/g
s/\\\\\\[de]/°/g
s/\\\\\\[ha]/^/g
s/\\\\\\[ti]/~/g
s/\\\\\\[S2]/²/g
s/\\\\\\[la]/⟨/g
s/\\\\\\[ra]/⟩/g
EOF
sed -f "$tmp/unescape.sed" "$page" >"$tmp/page" || exit 1

# The text of one .SH section of the unescaped page.
section() {
  awk -v name="$1" '
    /^\.SH / { s = substr($0, 5); gsub(/"/, "", s); inside = (s == name); next }
    inside { print }
  ' "$tmp/page"
}

# The words of the tags of the .TP entries in a section (the line after each .TP), without the
# font macro, quotes and commas: ".BI rot( axis ", " θ )" gives "rot(", "axis", "θ", ")".
tag_words() {
  section "$1" | awk '
    after_tp { after_tp = 0; line = $0; sub(/^\.[A-Z]+[ \t]*/, "", line); gsub(/"/, " ", line)
               gsub(/,/, " ", line); gsub(/\\f[BIRP]/, " ", line); n = split(line, w, /[ \t]+/)
               for (i = 1; i <= n; i++) if (w[i] != "") print w[i] }
    /^\.TP/ { after_tp = 1 }
  '
}

in_list() {  # in_list WORD FILE: WORD is one of the lines of FILE
  grep -qxF -e "$1" "$2"
}

# ---- lint -----------------------------------------------------------------------------------
lint() {
  if ! command -v groff >/dev/null 2>&1; then
    echo "check-man: groff is not installed (Debian: groff-base); skipping" >&2
    exit 77
  fi
  if grep -n '[^ -~	]' "$page" >"$tmp/nonascii"; then
    fail "the page must be ASCII (groff reads it without preconv); write other characters as escapes:"
    cat "$tmp/nonascii" >&2
  fi
  for device in "" "-Tutf8"; do
    # shellcheck disable=SC2086
    groff -man -ww -z $device "$page" >/dev/null 2>"$tmp/groff.err"
    if [ -s "$tmp/groff.err" ]; then
      fail "groff -man -ww -z $device $page warns:"
      cat "$tmp/groff.err" >&2
    fi
  done
  # man-db's own pipeline (preconv, tbl, groff) with its warnings on, where man is man-db
  if man --version 2>/dev/null | grep -q '^man [0-9]'; then
    man --warnings -E UTF-8 -l -Tutf8 "$page" >/dev/null 2>"$tmp/man.err"
    if [ -s "$tmp/man.err" ]; then
      fail "man --warnings -E UTF-8 -l -Tutf8 $page warns:"
      cat "$tmp/man.err" >&2
    fi
  fi
}

# ---- coverage -------------------------------------------------------------------------------
coverage() {
  # bc's order of sections (STYLE.md, "Man page and CLI")
  cat >"$tmp/sections.want" <<'EOF'
NAME
SYNOPSIS
DESCRIPTION
OPTIONS
STDIN
STDOUT
STDERR
EXIT STATUS
SYNTAX
TYPES AND PROMOTION
FUNCTIONS
CONSTANTS
COMMANDS
NOTATION AND CONVENTIONS
EXACT AND APPROXIMATE NUMBERS
OUTPUT FORMATS
INTERACTIVE MODE
ENVIRONMENT
FILES
EXAMPLES
SEE ALSO
EOF
  sed -n 's/^\.SH //p' "$tmp/page" | sed 's/"//g' >"$tmp/sections.got"
  if ! cmp -s "$tmp/sections.want" "$tmp/sections.got"; then
    fail "the sections are not bc's order; want, then got:"
    paste "$tmp/sections.want" "$tmp/sections.got" >&2
  fi

  # the version in .TH
  th=$(awk -F'"' '/^\.TH /{ print $4; exit }' "$tmp/page")
  version=$("$qc" --version </dev/null | awk '{ print $1, $2; exit }')
  [ "$th" = "$version" ] || fail ".TH says '$th' but quatcalc --version says '$version'"

  # options: --help against OPTIONS (and no option anywhere in the page that --help lacks)
  "$qc" --help </dev/null >"$tmp/help" || fail "quatcalc --help failed"
  tr -c 'a-zA-Z0-9-' '\n' <"$tmp/help" | grep -E '^--?[a-zA-Z]' | grep -vxF -e '--help-all' |
    sort -u >"$tmp/options"
  [ -s "$tmp/options" ] || fail "found no options in quatcalc --help"
  section OPTIONS >"$tmp/options.section"
  while IFS= read -r opt; do
    grep -qE -e "(^|[^a-zA-Z0-9-])$opt([^a-zA-Z0-9-]|\$)" "$tmp/options.section" ||
      fail "option $opt of quatcalc --help is not in OPTIONS"
  done <"$tmp/options"
  tr -c 'a-zA-Z0-9-' '\n' <"$tmp/page" | grep -E '^--[a-zA-Z]' | sort -u >"$tmp/page.options"
  while IFS= read -r opt; do
    in_list "$opt" "$tmp/options" || fail "the page mentions $opt, which quatcalc --help does not list"
  done <"$tmp/page.options"

  # built-in functions: ":help functions" prints "  name(params)   summary" a line
  "$qc" -e ':help functions' </dev/null | sed -n 's/^  \([A-Za-z_][A-Za-z0-9_]*\)(.*/\1/p' >"$tmp/functions"
  [ -s "$tmp/functions" ] || fail "found no functions in :help functions"
  tag_words FUNCTIONS | sed -n 's/^\([A-Za-z_][A-Za-z0-9_]*\)(.*/\1/p' >"$tmp/functions.page"
  while IFS= read -r f; do
    in_list "$f" "$tmp/functions.page" || fail "function $f has no entry in FUNCTIONS (a .TP tag .BI $f( ...)"
  done <"$tmp/functions"
  while IFS= read -r f; do
    in_list "$f" "$tmp/functions" || fail "FUNCTIONS documents $f, which :help functions does not list"
  done <"$tmp/functions.page"

  # constants: ":help constants" prints "  name   summary" a line, aligned with spaces
  "$qc" -e ':help constants' </dev/null | sed -n 's/^  \([^ ]*\)  .*/\1/p' >"$tmp/constants"
  [ -s "$tmp/constants" ] || fail "found no constants in :help constants"
  tag_words CONSTANTS >"$tmp/constants.page"
  while IFS= read -r c; do
    in_list "$c" "$tmp/constants.page" || fail "constant $c has no entry in CONSTANTS"
  done <"$tmp/constants"
  while IFS= read -r c; do
    in_list "$c" "$tmp/constants" || fail "CONSTANTS documents $c, which :help constants does not list"
  done <"$tmp/constants.page"

  # commands: ":help commands" prints "  :name ARGS   summary" a line
  "$qc" -e ':help commands' </dev/null | sed -n 's/^  :\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' >"$tmp/commands"
  [ -s "$tmp/commands" ] || fail "found no commands in :help commands"
  tag_words COMMANDS | sed -n 's/^:\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' >"$tmp/commands.page"
  while IFS= read -r c; do
    in_list "$c" "$tmp/commands.page" || fail "command :$c has no entry in COMMANDS"
  done <"$tmp/commands"
  while IFS= read -r c; do
    in_list "$c" "$tmp/commands" || fail "COMMANDS documents :$c, which :help commands does not list"
  done <"$tmp/commands.page"
}

# ---- examples -------------------------------------------------------------------------------
# Splits the .EX blocks into cases: $tmp/case.N.kind ("shell" or "session"), .cmd, .exp, .line.
extract_examples() {
  awk -v dir="$tmp" -v bs="$bs" '
    function fail(msg) { printf "check-man: %s:%d: %s\n", page, NR, msg > "/dev/stderr"; bad = 1 }
    function start(kind) {
      if (n > 0) { close(file ".exp"); close(file ".cmd") }
      n++; file = dir "/case." n
      printf "%s\n", kind > (file ".kind"); close(file ".kind")
      printf "%d\n", NR > (file ".line"); close(file ".line")
      printf "" > (file ".exp"); printf "" > (file ".cmd")
    }
    function emit(what, text) { printf "%s\n", text > (file what) }
    /^\.\\" prints: / {                                  # a claim of the prose, checked
      line = $0; sub(/^\.\\" prints: /, "", line)
      p = index(line, " => ")
      if (p == 0) { fail("a \"prints:\" comment without \" => \": " line); next }
      if (index(line, "\\") > 0) { fail("unknown escape in a \"prints:\" comment: " line); next }
      gsub(bs, "\\", line)
      start("session"); emit(".cmd", substr(line, 1, p - 1)); emit(".exp", substr(line, p + 4)); next
    }
    /^\.EX/ { inside = 1; block = ""; continued = 0; next }
    /^\.EE/ { inside = 0; next }
    !inside { next }
    {
      line = $0
      if (index(line, "\\") > 0) { fail("unknown escape in an example: " line); next }
      gsub(bs, "\\", line)
      if (continued) {                                  # the rest of a "$ " command
        emit(".cmd", line); continued = (line ~ /\\$/); next
      }
      if (substr(line, 1, 2) == "$ ") {
        if (block == "session") fail("a block mixes \"$ \" and \"> \" lines")
        if (block == "plain") fail("text before the first \"$ \" line of an example")
        block = "shell"; start("shell")
        rest = substr(line, 3); emit(".cmd", rest); continued = (rest ~ /\\$/); next
      }
      if (substr(line, 1, 2) == "> " || line == ">") {
        if (block == "shell") fail("a block mixes \"$ \" and \"> \" lines")
        if (block == "plain") fail("text before the first \"> \" line of an example")
        if (block != "session") { block = "session"; start("session") }
        emit(".cmd", substr(line, 3)); next
      }
      if (substr(line, 1, 4) == "... " && block == "session") { emit(".cmd", substr(line, 5)); next }
      if (block == "") block = "plain"
      if (block != "plain") emit(".exp", line)
    }
    END { printf "%d\n", n > (dir "/count"); exit bad }
  ' page="$page" "$tmp/page"
}

examples() {
  extract_examples || status=1
  count=$(cat "$tmp/count" 2>/dev/null || echo 0)
  [ "$count" -gt 0 ] || fail "found no examples in $page"
  mkdir -p "$tmp/home" "$tmp/state"
  i=1
  while [ "$i" -le "$count" ]; do
    c=$tmp/case.$i
    kind=$(cat "$c.kind")
    cmd=$(cat "$c.cmd")
    if [ "$kind" = shell ]; then
      (
        cd "$srcdir" || exit 1
        # shellcheck disable=SC2317 # called by the eval below
        quatcalc() { "$qc" "$@"; }
        eval "$cmd"
      ) </dev/null >"$c.out" 2>&1
    else
      "$qc" -e "$cmd" </dev/null >"$c.out" 2>&1
    fi
    if ! cmp -s "$c.exp" "$c.out"; then
      fail "the example at $page:$(cat "$c.line") prints otherwise:"
      printf '%s\n' "$cmd" | sed 's/^/    /' >&2
      if command -v diff >/dev/null 2>&1; then
        diff -u "$c.exp" "$c.out" | sed '1,2d' >&2
      else
        echo "  expected:" >&2; cat "$c.exp" >&2; echo "  got:" >&2; cat "$c.out" >&2
      fi
    fi
    i=$((i + 1))
  done
  [ "$status" -eq 0 ] && echo "check-man: $count examples of $page hold"
}

# Examples and the coverage run the binary in a clean environment: no colour, no history.
NO_COLOR=1 HOME=$tmp/home XDG_STATE_HOME=$tmp/state
export NO_COLOR HOME XDG_STATE_HOME

case $mode in
  lint) lint ;;
  coverage) coverage ;;
  examples) examples ;;
  *) echo "check-man: unknown mode '$mode'" >&2; exit 2 ;;
esac
exit "$status"
