"""The kernel spec, written once here: by ``quatcalc-kernel install`` into a Jupyter data
directory, and by the build (``python3 -m quatcalc_kernel spec``) for the Debian package.
Imports nothing of Jupyter, so the build needs only python3."""

import json

# the environment variable that names the quatcalc binary the kernel runs
BINARY_VARIABLE = "QUATCALC_BINARY"
KERNEL_NAME = "quatcalc"


def kernel_spec(python, binary=None):
    """The kernel.json for `python` running this package; with `binary`, the quatcalc it runs."""
    spec = {
        "argv": [python, "-m", "quatcalc_kernel", "-f", "{connection_file}"],
        "display_name": "quatcalc",
        "language": "quatcalc",
        "interrupt_mode": "signal",
    }
    if binary:
        spec["env"] = {BINARY_VARIABLE: binary}
    return spec


def kernel_json(python, binary=None):
    return json.dumps(kernel_spec(python, binary), indent=1, ensure_ascii=False) + "\n"
