"""quatcalc-kernel: run the kernel (what the kernel spec starts, with -f CONNECTION_FILE), or
``quatcalc-kernel install [--user | --sys-prefix | --prefix DIR] [--binary PATH]`` to write the
kernel spec, or ``quatcalc-kernel spec [--python P] [--binary PATH]`` to print it."""

import argparse
import json
import os
import sys
import tempfile

from .spec import KERNEL_NAME, kernel_json


def install(argv):
    parser = argparse.ArgumentParser(prog="quatcalc-kernel install", description="Write the quatcalc kernel spec.")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--user", action="store_true", help="in the user's Jupyter data directory (the default)")
    where.add_argument("--sys-prefix", action="store_true", help="in sys.prefix (a virtual environment)")
    where.add_argument("--prefix", help="under PREFIX/share/jupyter/kernels")
    parser.add_argument("--binary", help="the quatcalc binary the kernel runs (default: $QUATCALC_BINARY, "
                                         "quatcalc on PATH, /usr/bin/quatcalc)")
    args = parser.parse_args(argv)
    from jupyter_client.kernelspec import KernelSpecManager

    binary = os.path.abspath(args.binary) if args.binary else None
    # the folder this package was imported from, so that the kernel finds it when Jupyter starts
    # it with nothing set (installed from a checkout's kernel/, say)
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with tempfile.TemporaryDirectory() as directory:
        with open(os.path.join(directory, "kernel.json"), "w", encoding="utf-8") as f:
            f.write(kernel_json(sys.executable, binary, here))
        prefix = sys.prefix if args.sys_prefix else args.prefix
        path = KernelSpecManager().install_kernel_spec(
            directory, KERNEL_NAME, user=prefix is None, prefix=prefix
        )
    print(f"quatcalc-kernel: installed the kernel spec in {path}")
    return 0


def spec(argv):
    parser = argparse.ArgumentParser(prog="quatcalc-kernel spec", description="Print the kernel spec.")
    parser.add_argument("--python", default=sys.executable)
    parser.add_argument("--binary")
    args = parser.parse_args(argv)
    sys.stdout.write(kernel_json(args.python, args.binary))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["install"]:
        return install(argv[1:])
    if argv[:1] == ["spec"]:
        return spec(argv[1:])
    if argv[:1] in (["-h"], ["--help"]):
        print(__doc__)
        return 0
    from ipykernel.kernelapp import IPKernelApp

    from .kernel import QuatcalcKernel

    IPKernelApp.launch_instance(kernel_class=QuatcalcKernel, argv=argv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
