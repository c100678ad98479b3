#!/bin/sh
# The Debian packages, end to end, as a user gets them:
#
#   check-package.sh BUILD_DIR VERSION ARCH
#
# 1. cpack -G DEB builds both packages from BUILD_DIR (a Release build) into a temporary
#    directory; their names carry VERSION (CMake's project(VERSION)) and ARCH;
# 2. lintian finds no error and no warning in them (--fail-on error,warning; its full output is
#    printed); quatcalc's Depends came from dpkg-shlibdeps (libcalcium0, libflint17, libc6 ...);
# 3. dpkg -i installs both on this machine: /usr/bin/quatcalc -e ... prints the exact result,
#    quatcalc --version says VERSION, man -w quatcalc finds the page, the completion scripts are
#    where bash-completion, zsh and fish look, and the installed kernel spec runs
#    /usr/bin/quatcalc: Jupyter starts the kernel from it and a cell prints its value;
# 4. dpkg --purge removes both, and /usr/bin/quatcalc and the page are gone.
#
# Needs root (dpkg -i); exit 77 (CTest's skip) when not root, or when a quatcalc package is
# installed already (this test does not replace one it did not install).
set -u
build=$1 version=$2 arch=$3
status=0
fail() { printf 'check-package: %s\n' "$*" >&2; status=1; }

if [ "$(id -u)" -ne 0 ]; then
  echo "check-package: dpkg -i needs root; skipping" >&2
  exit 77
fi
for p in quatcalc quatcalc-jupyter; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'installed'; then
    echo "check-package: the package $p is installed already; skipping rather than replacing it" >&2
    exit 77
  fi
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/check-package.XXXXXX") || exit 1
installed=0
cleanup() {
  [ "$installed" -eq 1 ] && dpkg --purge quatcalc-jupyter quatcalc >/dev/null 2>&1
  rm -rf "$tmp"
}
trap cleanup 0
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
  fail "lintian is not installed (scripts/install-deps installs it)"
fi

# ---- 3. install and use -----------------------------------------------------------------------
# --path-include: a machine whose dpkg excludes manual pages and docs (slim images) still gets ours
if ! dpkg --path-include='/usr/share/man/man1/quatcalc*' --path-include='/usr/share/doc/quatcalc*' \
     -i "$deb" "$kernel_deb" >"$tmp/dpkg.log" 2>&1; then
  installed=1
  cat "$tmp/dpkg.log" >&2
  fail "dpkg -i failed"
  exit 1
fi
installed=1
got=$(/usr/bin/quatcalc -e 'q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])' -e 'F(trans([0, 2, 4]), [3, 1, 0])' 2>&1)
want='(1/2, 1/√2, 1/2)
(1, 0, 0, (3, 3, 4))'
[ "$got" = "$want" ] || fail "/usr/bin/quatcalc -e ... printed '$got', want '$want'"
got=$(/usr/bin/quatcalc --version | awk '{ print $1, $2; exit }')
[ "$got" = "quatcalc $version" ] || fail "/usr/bin/quatcalc --version says '$got'"
page=$(man -w quatcalc 2>&1)
[ "$page" = /usr/share/man/man1/quatcalc.1.gz ] || fail "man -w quatcalc says '$page'"
man -w quatcalc-kernel >/dev/null 2>&1 || fail "man -w quatcalc-kernel finds no page"
for f in /usr/share/bash-completion/completions/quatcalc /usr/share/zsh/vendor-completions/_quatcalc \
         /usr/share/fish/vendor_completions.d/quatcalc.fish /usr/share/doc/quatcalc/copyright \
         /usr/share/doc/quatcalc/examples/document-example-1.qc /usr/share/doc/quatcalc/examples/notebooks/lecture.ipynb; do
  [ -s "$f" ] || fail "the package installed no $f"
done
# the completion bash-completion loads on demand is the one the binary writes
/usr/bin/quatcalc --completion bash | cmp -s - /usr/share/bash-completion/completions/quatcalc ||
  fail "the installed bash completion is not what quatcalc --completion bash writes"

# the kernel, as Jupyter finds it on this machine: no user or test spec in the way
mkdir -p "$tmp/home"
env -u PYTHONPATH -u JUPYTER_PATH -u JUPYTER_DATA_DIR HOME="$tmp/home" PYDEVD_DISABLE_FILE_VALIDATION=1 \
  JUPYTER_RUNTIME_DIR="$tmp/runtime" /usr/bin/python3 - >"$tmp/kernel.log" 2>&1 <<'PY'
import json, sys
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import start_new_kernel
spec = KernelSpecManager().get_kernel_spec("quatcalc")
assert spec.resource_dir == "/usr/share/jupyter/kernels/quatcalc", spec.resource_dir
assert spec.env.get("QUATCALC_BINARY") == "/usr/bin/quatcalc", spec.env
km, kc = start_new_kernel(kernel_name="quatcalc")
outputs = []
try:
    kc.execute_interactive("rot([0, 0, 1], π/2)", timeout=30,
                           output_hook=lambda m: outputs.append(m["content"].get("data", {})) if m["msg_type"] == "display_data" else None)
finally:
    kc.stop_channels()
    km.shutdown_kernel(now=True)
want = [{"text/plain": "(1/√2, (0, 0, 1/√2))", "text/latex": "$\\left(\\frac{1}{\\sqrt{2}}, \\left(0, 0, \\frac{1}{\\sqrt{2}}\\right)\\right)$"}]
print(json.dumps(outputs, ensure_ascii=False))
sys.exit(0 if outputs == want else 1)
PY
[ $? -eq 0 ] || { cat "$tmp/kernel.log" >&2; fail "the installed kernel did not show rot([0, 0, 1], π/2) as expected"; }

# ---- 4. remove --------------------------------------------------------------------------------
dpkg --purge quatcalc-jupyter quatcalc >"$tmp/dpkg.log" 2>&1 || { cat "$tmp/dpkg.log" >&2; fail "dpkg --purge failed"; }
installed=0
[ ! -e /usr/bin/quatcalc ] || fail "/usr/bin/quatcalc is still there after dpkg --purge"
man -w quatcalc >/dev/null 2>&1 && fail "man -w quatcalc still finds a page after dpkg --purge"
[ ! -e /usr/share/jupyter/kernels/quatcalc ] || fail "the kernel spec is still there after dpkg --purge"

[ "$status" -eq 0 ] && echo "check-package: $(basename "$deb") and $(basename "$kernel_deb") build, pass lintian, install, run and go"
exit "$status"
