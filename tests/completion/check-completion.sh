#!/bin/bash
# Drives the completion scripts quatcalc writes, in the real shells.
#
#   check-completion.sh bash QUATCALC SCRIPT_DIR
#       sources bash-completion and SCRIPT_DIR/quatcalc (the script the build generated with
#       `quatcalc --completion bash`), sets COMP_WORDS and COMP_CWORD as bash does on Tab, calls
#       the function that `complete -p quatcalc` names and compares COMPREPLY with the candidates
#       expected: options, the words of --format, --exact, --notation (also as --format=), none
#       after -e and --digits, directories and *.qc files for FILE and after --.
#   check-completion.sh zsh|fish QUATCALC SCRIPT_DIR
#       the script parses (zsh -n, fish --no-execute) and names every option of the table (read
#       back from the bash script's option list, which the same table wrote); zsh's Tab is pressed
#       in a real zsh on a pseudo-terminal (zsh-tab.zsh), the script loaded through eval and from
#       $fpath.
#
# Exit status 0 when every check holds, 1 otherwise, 77 (CTest's skip) when the shell or
# bash-completion is not installed.
set -u
shell=$1 qc=$2 dir=$3
status=0
fail() { printf 'check-completion: %s\n' "$*" >&2; status=1; }

# the options the table lists, from the generated script (they are its one compgen -W of options)
options=$(sed -n "s/.*COMPREPLY=(\$(compgen -W '\(-h [^']*\)'.*/\1/p" "$dir/quatcalc")
[ -n "$options" ] || { echo "check-completion: no option list in $dir/quatcalc" >&2; exit 1; }

case $shell in
bash)
  [ -r /usr/share/bash-completion/bash_completion ] || { echo "check-completion: bash-completion is not installed" >&2; exit 77; }
  work=$(mktemp -d "${TMPDIR:-/tmp}/check-completion.XXXXXX") || exit 1
  trap 'rm -rf "$work"' 0
  mkdir -p "$work/lessons" "$work/.hidden"
  : >"$work/one.qc"; : >"$work/two.qc"; : >"$work/notes.txt"; : >"$work/-x.qc"
  cd "$work" || exit 1
  # shellcheck disable=SC1091
  . /usr/share/bash-completion/bash_completion
  # shellcheck disable=SC1091
  . "$dir/quatcalc"
  spec=$(complete -p quatcalc) || { fail "the script registers no completion for quatcalc"; exit 1; }
  func=$(printf '%s\n' "$spec" | sed -n 's/.*-F \([^ ]*\) .*/\1/p')
  [ -n "$func" ] || { fail "complete -p quatcalc names no function: $spec"; exit 1; }

  # expect 'WORD WORD …' 'CANDIDATES': the words of the line, the last one being completed
  expect() {
    local line=$1 want=$2 got
    read -r -a COMP_WORDS <<<"$line"
    [[ $line == *" " ]] && COMP_WORDS+=("")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMP_LINE=$line
    COMP_POINT=${#line}
    COMPREPLY=()
    "$func" quatcalc "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
    got=$(printf '%s\n' "${COMPREPLY[@]}" | sed '/^$/d' | sort | tr '\n' ' ' | sed 's/ $//')
    [ "$got" = "$want" ] || fail "'$line<Tab>' offers '$got', want '$want'"
  }
  expect "quatcalc --f" "--format"
  expect "quatcalc --format " "ascii csv json latex unicode"
  expect "quatcalc --format l" "latex"
  expect "quatcalc --format=" "ascii csv json latex unicode"
  expect "quatcalc --exact " "budget strict"
  expect "quatcalc --exact s" "strict"
  expect "quatcalc --notation " "pair sum"
  expect "quatcalc --angles " "deg rad"
  expect "quatcalc --completion " "bash fish zsh"
  expect "quatcalc --no" "--no-history --no-wrap --notation"
  expect "quatcalc --s" "--serve --steps"
  expect "quatcalc --lesson g" "gimbal-lock"
  expect "quatcalc -e " ""
  expect "quatcalc --digits " ""
  # directories (bash shows them with a slash: _filedir sets -o filenames), *.qc files, not notes.txt
  expect "quatcalc " "-x.qc .hidden lessons one.qc two.qc"
  expect "quatcalc o" "one.qc"
  expect "quatcalc --approx t" "two.qc"
  expect "quatcalc -- -" "-x.qc"
  expect "quatcalc --dump" ""
  # every option of the table, from "-"
  want=$(printf '%s\n' $options | sort | tr '\n' ' ' | sed 's/ $//')
  expect "quatcalc -" "$want"
  for o in --help --version --expression --format --approx --exact --digits --notation --angles --rationalize \
           --no-history --serve --completion --steps --cost --lesson; do
    case " $want " in *" $o "*) ;; *) fail "option $o is not offered" ;; esac
  done
  ;;
zsh)
  command -v zsh >/dev/null 2>&1 || { echo "check-completion: zsh is not installed" >&2; exit 77; }
  zsh -n "$dir/_quatcalc" || fail "zsh -n rejects $dir/_quatcalc"
  head -1 "$dir/_quatcalc" | grep -qx '#compdef quatcalc' || fail "$dir/_quatcalc does not start with #compdef quatcalc"
  for o in $options; do
    grep -qE -e "(^|[{,' ])$o[]}',\[]" "$dir/_quatcalc" || fail "_quatcalc does not name $o"
  done
  grep -q "'(unicode ascii latex json csv)'\|:(unicode ascii latex json csv)" "$dir/_quatcalc" || fail "_quatcalc lacks the words of --format"
  grep -q '_files -g "\*.qc(-.)"' "$dir/_quatcalc" || fail "_quatcalc does not complete *.qc for FILE"
  # Tab in a real zsh, with the script loaded both ways: through eval and as an installed _quatcalc
  zsh -f "$(dirname "$0")/zsh-tab.zsh" eval "$qc" || fail "Tab after eval \"\$(quatcalc --completion zsh)\""
  zsh -f "$(dirname "$0")/zsh-tab.zsh" fpath "$dir" || fail "Tab with _quatcalc on \$fpath"
  ;;
fish)
  command -v fish >/dev/null 2>&1 || { echo "check-completion: fish is not installed" >&2; exit 77; }
  fish --no-execute "$dir/quatcalc.fish" || fail "fish --no-execute rejects $dir/quatcalc.fish"
  # fish itself, asked for its candidates with the script loaded
  got=$(fish --no-config -c "source '$dir/quatcalc.fish'; complete -C 'quatcalc --format '" | cut -f1 | sort | tr '\n' ' ')
  [ "$got" = "ascii csv json latex unicode " ] || fail "fish offers '$got' after --format"
  got=$(fish --no-config -c "source '$dir/quatcalc.fish'; complete -C 'quatcalc --'" | cut -f1 | sort | tr '\n' ' ')
  for o in $options; do
    case $o in --*) case " $got" in *" $o "*) ;; *) fail "fish does not offer $o (got: $got)" ;; esac ;; esac
  done
  ;;
*) echo "usage: check-completion.sh bash|zsh|fish QUATCALC SCRIPT_DIR" >&2; exit 2 ;;
esac
[ "$status" -eq 0 ] && echo "check-completion: $shell holds"
exit "$status"
