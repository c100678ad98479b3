#!/bin/sh
# The Debian packages, end to end, as a user gets them, without touching this machine:
#
#   check-package.sh BUILD_DIR VERSION ARCH
#
# 1. cpack -G DEB builds both packages from BUILD_DIR (a Release build) into a temporary
#    directory; their names carry VERSION (CMake's project(VERSION)) and ARCH;
# 2. lintian finds no error and no warning in them (--fail-on error,warning; its full output is
#    printed); quatcalc's Depends came from dpkg-shlibdeps (libcalcium0, libflint17, libc6 ...);
# 3. dpkg --root installs both into a throwaway root in that directory, never into this
#    machine's /usr: its database starts as a copy of this machine's, so dpkg checks the Depends
#    against the packages installed here and the libraries the binary loads are this machine's.
#    ROOT/usr/bin/quatcalc -e ... prints the exact result, --version says VERSION, man finds and
#    formats the page under ROOT/usr/share/man, the completion scripts are where bash-completion,
#    zsh and fish look (under ROOT), and the installed kernel spec, read from ROOT by Jupyter,
#    starts the installed kernel module, which runs ROOT's quatcalc: a cell prints its value;
# 4. dpkg --root --purge removes both, and ROOT/usr/bin/quatcalc and the page are gone.
#
# Runs as any user (dpkg --force-not-root when not root).
set -u
build=$1 version=$2 arch=$3
status=0
fail() { printf 'check-package: %s\n' "$*" >&2; status=1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/check-package.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' 0
trap 'exit 1' HUP INT TERM

# ---- 1. build ---------------------------------------------------------------------------------
if ! cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1; then
  cat "$tmp/cpack.log" >&2
  echo "check-package: cpack failed" >&2
  exit 1
fi
deb=$tmp/pkg/quatcalc_${version}_${arch}.deb
kernel_deb=$tmp/pkg/quatcalc-jupyter_${version}_all.deb
for f in "$deb" "$kernel_deb"; do
  [ -f "$f" ] || { fail "cpack made no $(basename "$f"); it made: $(ls "$tmp/pkg" | tr '\n' ' ')"; exit 1; }
done
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "the package's version is not $version"
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libc6 libcalcium0 libflint17 libgmp10 libreadline8 libstdc++6; do
  case "$depends" in *"$lib "*|*"$lib,"*|*"$lib") ;; *) fail "Depends lacks $lib (dpkg-shlibdeps): $depends" ;; esac
done

# ---- 2. lintian -------------------------------------------------------------------------------
if command -v lintian >/dev/null 2>&1; then
  lintian --fail-on error,warning --tag-display-limit 0 "$deb" "$kernel_deb" >"$tmp/lintian.log" 2>&1
  lintian_status=$?
  grep -v 'running with root privileges is not recommended' "$tmp/lintian.log" | sed 's/^/lintian: /'
  [ "$lintian_status" -eq 0 ] || fail "lintian found errors or warnings (above)"
else
  fail "lintian is not installed (scripts/install-deps test installs it)"
fi

# ---- 3. install into a throwaway root and use -------------------------------------------------
root=$tmp/root
admin=$root/var/lib/dpkg
mkdir -p "$admin/info" "$admin/updates"
cp /var/lib/dpkg/status "$admin/status"
: >"$admin/available"
not_root=
[ "$(id -u)" -eq 0 ] || not_root=--force-not-root
# --path-include: a machine whose dpkg excludes manual pages and docs (slim images) still gets ours
# (the copied database lists this machine's packages without their file lists: dpkg warns of
# each in the log, which is only shown on failure)
# shellcheck disable=SC2086
if ! dpkg --root="$root" $not_root --path-include='/usr/share/man/man1/quatcalc*' \
     --path-include='/usr/share/doc/quatcalc*' -i "$deb" "$kernel_deb" >"$tmp/dpkg.log" 2>&1; then
  grep -v 'files list file for package' "$tmp/dpkg.log" >&2
  fail "dpkg --root -i failed"
  exit 1
fi
q=$root/usr/bin/quatcalc
got=$("$q" -e 'q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])' -e 'F(trans([0, 2, 4]), [3, 1, 0])' 2>&1)
want='(1/2, 1/√2, 1/2)
(1, 0, 0, (3, 3, 4))'
[ "$got" = "$want" ] || fail "ROOT/usr/bin/quatcalc -e ... printed '$got', want '$want'"
got=$("$q" --version | awk '{ print $1, $2; exit }')
[ "$got" = "quatcalc $version" ] || fail "ROOT/usr/bin/quatcalc --version says '$got'"
page=$(man -M "$root/usr/share/man" -w quatcalc 2>&1)
[ "$page" = "$root/usr/share/man/man1/quatcalc.1.gz" ] || fail "man -w quatcalc says '$page'"
MANWIDTH=80 man -M "$root/usr/share/man" quatcalc 2>/dev/null | grep -q 'quatcalc - ' ||
  fail "man quatcalc does not format the installed page's NAME"
man -M "$root/usr/share/man" -w quatcalc-kernel >/dev/null 2>&1 || fail "man -w quatcalc-kernel finds no page"
for f in /usr/share/bash-completion/completions/quatcalc /usr/share/zsh/vendor-completions/_quatcalc \
         /usr/share/fish/vendor_completions.d/quatcalc.fish /usr/share/doc/quatcalc/copyright \
         /usr/share/doc/quatcalc/examples/document-example-1.qc /usr/share/doc/quatcalc/examples/notebooks/lecture.ipynb; do
  [ -s "$root$f" ] || fail "the package installed no $f"
done
# the completion bash-completion loads on demand is the one the binary writes
"$q" --completion bash | cmp -s - "$root/usr/share/bash-completion/completions/quatcalc" ||
  fail "the installed bash completion is not what quatcalc --completion bash writes"

# The kernel as Jupyter finds it in the root (JUPYTER_PATH): the spec names /usr/bin/python3 and
# /usr/bin/quatcalc, as installed; its module comes from the root's dist-packages, and the
# binary it runs is the root's (the spec's QUATCALC_BINARY, moved into the root).
mkdir -p "$tmp/home"
env -u PYTHONPATH -u JUPYTER_DATA_DIR HOME="$tmp/home" PYDEVD_DISABLE_FILE_VALIDATION=1 PYTHONDONTWRITEBYTECODE=1 \
  JUPYTER_PATH="$root/usr/share/jupyter" JUPYTER_RUNTIME_DIR="$tmp/runtime" QUATCALC_ROOT="$root" \
  /usr/bin/python3 - >"$tmp/kernel.log" 2>&1 <<'PY'
import json, os, sys
from jupyter_client.manager import KernelManager
root = os.environ["QUATCALC_ROOT"]
km = KernelManager(kernel_name="quatcalc")
spec = km.kernel_spec
assert spec.resource_dir == root + "/usr/share/jupyter/kernels/quatcalc", spec.resource_dir
assert spec.argv[:3] == ["/usr/bin/python3", "-m", "quatcalc_kernel"], spec.argv
assert spec.env.get("QUATCALC_BINARY") == "/usr/bin/quatcalc", spec.env
spec.env["QUATCALC_BINARY"] = root + "/usr/bin/quatcalc"
km.start_kernel(env=dict(os.environ, PYTHONPATH=root + "/usr/lib/python3/dist-packages"), cwd=os.environ["HOME"])
kc = km.client()
kc.start_channels()
outputs = []
try:
    kc.wait_for_ready(timeout=60)
    kc.execute_interactive("rot([0, 0, 1], π/2)", timeout=60,
                           output_hook=lambda m: outputs.append(m["content"].get("data", {})) if m["msg_type"] in ("display_data", "execute_result") else None)
finally:
    kc.stop_channels()
    km.shutdown_kernel(now=True)
want = [{"text/plain": "(1/√2, (0, 0, 1/√2))", "text/latex": "$\\left(\\frac{1}{\\sqrt{2}}, \\left(0, 0, \\frac{1}{\\sqrt{2}}\\right)\\right)$"}]
print(json.dumps(outputs, ensure_ascii=False))
sys.exit(0 if outputs == want else 1)
PY
[ $? -eq 0 ] || { cat "$tmp/kernel.log" >&2; fail "the installed kernel did not show rot([0, 0, 1], π/2) as expected"; }

# ---- 4. remove --------------------------------------------------------------------------------
# shellcheck disable=SC2086
dpkg --root="$root" $not_root --purge quatcalc-jupyter quatcalc >"$tmp/dpkg.log" 2>&1 ||
  { grep -v 'files list file for package' "$tmp/dpkg.log" >&2; fail "dpkg --root --purge failed"; }
[ ! -e "$q" ] || fail "ROOT/usr/bin/quatcalc is still there after dpkg --purge"
man -M "$root/usr/share/man" -w quatcalc >/dev/null 2>&1 && fail "man -w quatcalc still finds a page after dpkg --purge"
[ ! -e "$root/usr/share/jupyter/kernels/quatcalc" ] || fail "the kernel spec is still there after dpkg --purge"

[ "$status" -eq 0 ] && echo "check-package: $(basename "$deb") and $(basename "$kernel_deb") build, pass lintian, install into a throwaway root, run and go"
exit "$status"
