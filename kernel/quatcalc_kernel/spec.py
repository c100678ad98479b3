"""The kernel spec, written once here: by ``quatcalc-kernel install`` into a Jupyter data
directory, and by the build (``python3 -m quatcalc_kernel spec``) for the Debian package.
Imports nothing of Jupyter, so the build needs only python3."""

import json

# the environment variable that names the quatcalc binary the kernel runs
BINARY_VARIABLE = "QUATCALC_BINARY"
KERNEL_NAME = "quatcalc"


def kernel_spec(python, binary=None, pythonpath=None):
    """The kernel.json for `python` running this package; with `binary`, the quatcalc it runs;
    with `pythonpath`, the folder the package is imported from (a checkout's kernel/)."""
    spec = {
        "argv": [python, "-m", "quatcalc_kernel", "-f", "{connection_file}"],
        "display_name": "quatcalc",
        "language": "quatcalc",
        "interrupt_mode": "signal",
    }
    env = {}
    if binary:
        env[BINARY_VARIABLE] = binary
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    if env:
        spec["env"] = env
    return spec


def kernel_json(python, binary=None, pythonpath=None):
    return json.dumps(kernel_spec(python, binary, pythonpath), indent=1, ensure_ascii=False) + "\n"
