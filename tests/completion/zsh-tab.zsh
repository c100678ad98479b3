#!/bin/zsh -f
# Presses Tab in a real interactive zsh on a pseudo-terminal (zsh/zpty), with quatcalc's
# completion loaded one of the two ways users load it:
#
#   zsh-tab.zsh eval QUATCALC        eval "$(QUATCALC --completion zsh)" after compinit (README)
#   zsh-tab.zsh fpath SCRIPT_DIR     SCRIPT_DIR/_quatcalc on $fpath, autoloaded by compinit
#
# and checks that `quatcalc --form<Tab>` becomes `quatcalc --format` and that loading printed no
# error. Each wait is for an event (some output) with a 30 s deadline. Exit status 0 or 1.
emulate -L zsh
setopt extendedglob
mode=$1 arg=$2
zmodload zsh/zpty || { print -u2 "zsh-tab: no zsh/zpty"; exit 1 }
home=$(mktemp -d "${TMPDIR:-/tmp}/zsh-tab.XXXXXX") || exit 1
trap 'zpty -d qz 2>/dev/null; rm -rf $home' EXIT

# what to run before Tab, in the child zsh
if [[ $mode == eval ]]; then
  mkdir -p $home/bin && ln -s ${arg:A} $home/bin/quatcalc
  setup="path=($home/bin \$path); autoload -Uz compinit; compinit -u -d $home/compdump; eval \"\$(quatcalc --completion zsh)\""
else
  setup="fpath=(${arg:A} \$fpath); autoload -Uz compinit; compinit -u -d $home/compdump"
fi

output=
# waits until the output so far matches the pattern $1
wait_for() {
  local chunk deadline=$(( SECONDS + 30 ))
  while (( SECONDS < deadline )); do
    if zpty -r -t qz chunk; then
      output+=$chunk
      [[ $output == $~1 ]] && return 0
    else
      sleep 0.05
    fi
  done
  print -u2 -r -- "zsh-tab ($mode): no '$1' within 30 s; the terminal showed: ${(q+)output}"
  return 1
}

HOME=$home TERM=dumb zpty qz zsh -f -i || exit 1
zpty -w qz "PS1='ready> '; $setup; print loaded-\$?"
wait_for '*loaded-<->*ready> *' || exit 1
if [[ $output != *loaded-0* || $output == *(can only be called|command not found|no such)* ]]; then
  print -u2 -r -- "zsh-tab ($mode): loading the completion printed an error: ${(q+)output}"
  exit 1
fi
output=
zpty -w -n qz $'quatcalc --form\t'
wait_for '*--format*' || exit 1
print -r -- "zsh-tab: $mode completes --format"
exit 0
