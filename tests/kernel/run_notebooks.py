"""Runs notebooks through the quatcalc kernel with nbclient, as Jupyter would, and checks every
output's text/plain and text/latex.

    run_notebooks.py QUATCALC SOURCE_DIR

The kernel spec is written by `python3 -m quatcalc_kernel install --prefix TMP --binary QUATCALC`
into a temporary Jupyter data directory, so the kernel runs the built binary. Then:
  - a notebook made here: the lecture's Example 1 and Example 2, an error (its line and caret),
    a variable defined in one cell and used in another, :help through the kernel's text stream,
    and the kernel's complete and inspect requests;
  - examples/notebooks/lecture.ipynb: each output must be what the notebook has stored.
Exit status 0 if all holds, 1 otherwise (77 when nbclient or ipykernel is not installed).
"""

import json
import os
import subprocess
import sys
import tempfile
import time

try:
    import nbformat
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError  # noqa: F401
    import ipykernel  # noqa: F401
except ImportError as e:
    print(f"run_notebooks: {e}; skipping", file=sys.stderr)
    sys.exit(77)

failures = []


def check(what, got, want):
    if got != want:
        failures.append(f"{what}:\n  got  {got!r}\n  want {want!r}")


def outputs_of(cell):
    """(kind, text/plain, text/latex) for each output; errors as (ename, traceback)."""
    out = []
    for o in cell.get("outputs", []):
        if o["output_type"] in ("display_data", "execute_result"):
            out.append(("value", o["data"].get("text/plain"), o["data"].get("text/latex")))
        elif o["output_type"] == "error":
            out.append(("error", o["evalue"], "\n".join(o["traceback"])))
        elif o["output_type"] == "stream":
            out.append((o["name"], o["text"], None))
    return out


def run(nb, data_dir):
    client = NotebookClient(nb, kernel_name="quatcalc", timeout=60, allow_errors=False,
                            resources={"metadata": {"path": data_dir}})
    client.execute()
    return nb


def executed(cells, failing, tmp):
    """A notebook of these code cells, run; cell `failing` is expected to raise."""
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(c) for c in cells]
    nb.cells[failing].metadata["tags"] = ["raises-exception"]
    return run(nb, tmp)


def main():
    qc, source_dir = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, PYTHONPATH=os.path.join(source_dir, "kernel"))
        subprocess.run([sys.executable, "-m", "quatcalc_kernel", "install", "--prefix", tmp, "--binary", qc],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        spec_file = os.path.join(tmp, "share", "jupyter", "kernels", "quatcalc", "kernel.json")
        with open(spec_file, encoding="utf-8") as f:
            spec = json.load(f)
        check("the kernel spec's binary", spec.get("env", {}).get("QUATCALC_BINARY"), os.path.abspath(qc))
        # the spec installed from a checkout names the folder of the package: Jupyter starts the
        # kernel with nothing else set (no PYTHONPATH here)
        check("the kernel spec's PYTHONPATH", spec.get("env", {}).get("PYTHONPATH"),
              os.path.abspath(os.path.join(source_dir, "kernel")))
        os.environ["JUPYTER_PATH"] = os.path.join(tmp, "share", "jupyter")
        os.environ.pop("PYTHONPATH", None)
        os.environ["JUPYTER_RUNTIME_DIR"] = os.path.join(tmp, "runtime")
        os.environ["NO_COLOR"] = "1"

        made(tmp)
        teaching(tmp)
        lecture(source_dir, tmp)
        complete_and_inspect(tmp)
    if failures:
        print("run_notebooks: FAILED\n" + "\n".join(failures), file=sys.stderr)
        return 1
    print("run_notebooks: every output holds")
    return 0


def made(tmp):
    cells = [
        # Example 1: x = (1, 0, 0) turned by π/2 about (1/√2, 0, 1/√2)
        "q = rot([1/√2, 0, 1/√2], π/2)\nx = (0, [1, 0, 0])\nq * x * inv(q)",
        # Example 2: x = (3, 1, 0) moved by T = (0, 2, 4)
        "F(trans([0, 2, 4]), [3, 1, 0])",
        # an error in the middle of a cell: later statements still run
        "1 + 2\ninv(0*i)\nr = 5",
        # variables of earlier cells
        "q\nr^2",
        ":help norm",
    ]
    nb = executed(cells, 2, tmp)
    got = [outputs_of(c) for c in nb.cells]
    check("Example 1", got[0], [("value", "(0, (1/2, 1/√2, 1/2))",
                                 "$\\left(0, \\left(\\frac{1}{2}, \\frac{1}{\\sqrt{2}}, \\frac{1}{2}\\right)\\right)$")])
    check("Example 2", got[1], [("value", "(1, 0, 0, (3, 3, 4))", "$\\left(1, 0, 0, \\left(3, 3, 4\\right)\\right)$")])
    check("the error cell", got[2], [
        ("value", "3", "$3$"),
        ("error", "the zero quaternion has no inverse",
         "[3]:2:1: error: the zero quaternion has no inverse\ninv(0*i)\n^~~~~~~~"),
    ])
    check("variables across cells", got[3], [
        ("value", "(1/√2, (1/2, 0, 1/2))",
         "$\\left(\\frac{1}{\\sqrt{2}}, \\left(\\frac{1}{2}, 0, \\frac{1}{2}\\right)\\right)$"),
        ("value", "25", "$25$"),
    ])
    help_text = got[4][0][1] if got[4] and got[4][0][0] == "stdout" else ""
    check(":help norm through the stream", help_text.split("\n")[0][:7], "norm(x)")
    statuses = [c.get("execution_count") for c in nb.cells]
    check("execution counts", statuses, [1, 2, 3, 4, 5])


def teaching(tmp):
    """Steps in order with their numbers, before the value; the last value of a cell its
    execute_result (Out[n]); an assignment's steps under :steps on; :quit said, then a new session."""
    cells = [
        ":steps on\nx = 2 * i\nnorm(x)",
        "y = 5\n:quit",
        "y",
    ]
    nb = executed(cells, 2, tmp)
    outs = nb.cells[0].outputs
    # x = 2 i = (0, (2, 0, 0)), the steps ending with the assignment's name; ‖x‖² = 0² + 2² = 4,
    # ‖x‖ = 2, the steps named by the user's expressions
    check("an assignment's steps", [o["output_type"] for o in outs], ["display_data", "execute_result"])
    check("the assignment's steps, numbered", outs[0]["data"]["text/plain"],
          "  1. 2 * i = (0, (2, 0, 0))\n  2. x = (0, (2, 0, 0))")
    check("steps before the value, numbered, then the value", outs[1]["data"]["text/plain"],
          "  1. ‖x‖² = 4\n  2. ‖x‖ = √(a² + ⟨v, v⟩) = 2\n2")
    check("the value is Out[n]", outs[1].get("execution_count"), 1)
    check("steps in LaTeX as text, not a dict", "{'type'" in outs[1]["data"]["text/latex"], False)
    quit_out = [o for o in nb.cells[1].outputs if o["output_type"] == "stream"]
    check(":quit is said", [o["text"] for o in quit_out],
          ["quatcalc: the session ended (:quit); the next cell starts a new one, without this one's variables\n"])
    errors = [o["evalue"] for o in nb.cells[2].outputs if o["output_type"] == "error"]
    check("after :quit, a new session", len(errors) == 1 and "'y'" in errors[0], True)


def lecture(source_dir, tmp):
    path = os.path.join(source_dir, "examples", "notebooks", "lecture.ipynb")
    stored = nbformat.read(path, as_version=4)
    fresh = nbformat.read(path, as_version=4)
    for c in fresh.cells:
        if c.cell_type == "code":
            c.outputs = []
    run(fresh, tmp)
    n = 0
    for i, (want, got) in enumerate(zip(stored.cells, fresh.cells)):
        if want.cell_type != "code":
            continue
        n += 1
        check(f"lecture.ipynb cell {i + 1}", outputs_of(got), outputs_of(want))
    check("lecture.ipynb has code cells with outputs", n > 0 and all(
        outputs_of(c) for c in stored.cells if c.cell_type == "code"), True)
    values = [o[1] for c in fresh.cells if c.cell_type == "code" for o in outputs_of(c)]
    check("lecture.ipynb reaches Example 1's result", "(0, (1/2, 1/√2, 1/2))" in values, True)
    check("lecture.ipynb reaches Example 2's result", "(1, 0, 0, (3, 3, 4))" in values, True)


def complete_and_inspect(tmp):
    from jupyter_client.manager import start_new_kernel

    km, kc = start_new_kernel(kernel_name="quatcalc")
    try:
        kc.execute_interactive("rotation_axis = [0, 0, 1]", timeout=30)
        reply = kc.complete("norm(rotation_a", 15, reply=True, timeout=30)["content"]
        check("complete a variable", (reply["matches"], reply["cursor_start"], reply["cursor_end"]),
              (["rotation_axis"], 5, 15))
        reply = kc.complete("√sl", 3, reply=True, timeout=30)["content"]
        check("complete after √ (cursor in code points)", (reply["matches"], reply["cursor_start"], reply["cursor_end"]),
              (["slerp("], 1, 3))
        reply = kc.complete(":form", 5, reply=True, timeout=30)["content"]
        check("complete a :command (with the space after it)", reply["matches"], [":format "])
        reply = kc.inspect("q = slerp(a, b, t)", 6, reply=True, timeout=30)["content"]
        check("inspect slerp under the cursor", reply["data"].get("text/plain", "").split("(")[0], "slerp")
        reply = kc.inspect("q = slerp(norm(a), b, t)", 20, reply=True, timeout=30)["content"]
        check("inspect the call the cursor is in", reply["data"].get("text/plain", "").split("(")[0], "slerp")
        reply = kc.inspect("norm(rotation_axis)", 8, reply=True, timeout=30)["content"]
        check("inspect a variable: the call around it", reply["data"].get("text/plain", "").split("(")[0], "norm")
        reply = kc.inspect("nosuchname", 3, reply=True, timeout=30)["content"]
        check("inspect an unknown name", reply["found"], False)
        interrupt(km, kc)
        interrupt_one_operation(km, kc)
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)


# f21(x) sums 2^21 copies of x through user functions: seconds of work, well inside the step limit
SLOW = "\n".join(["f0(x) = x"] + [f"f{n}(x) = f{n - 1}(x) + f{n - 1}(x)" for n in range(1, 22)]
                 + ["f21(rot([1, 2, 3], 1))", "after = 1"])


def interrupt(km, kc):
    """Jupyter's interrupt stops the running cell with quatcalc's "interrupted" at its statement;
    the statements after it do not run, and the session keeps its variables."""
    import time

    outputs = []
    msg_id = kc.execute(SLOW)
    time.sleep(1.0)
    km.interrupt_kernel()
    deadline = time.time() + 30
    while time.time() < deadline:
        msg = kc.get_iopub_msg(timeout=30)
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        if msg["msg_type"] == "error":
            outputs.append((msg["content"]["evalue"], msg["content"]["traceback"][0]))
        if msg["msg_type"] == "status" and msg["content"]["execution_state"] == "idle":
            break
    reply = kc.get_shell_msg(timeout=30)
    while reply["parent_header"].get("msg_id") != msg_id:
        reply = kc.get_shell_msg(timeout=30)
    reply = reply["content"]
    check("an interrupted cell fails", reply["status"], "error")
    check("the interrupted statement", outputs[:1], [("interrupted", "[2]:23:1: error: interrupted")])
    values = []
    kc.execute_interactive("rotation_axis\nafter", timeout=30, output_hook=lambda m: values.append(
        m["content"]["data"]["text/plain"]) if m["msg_type"] in ("display_data", "execute_result") else None)
    check("after the interrupt: the variables kept, the statement after it not run", values, ["(0, 0, 1)"])


# one long operation: the 79th power of an exact quaternion, kept exact by :exact strict past the
# budget, 0.7 s of CPU in one call of the algebra
LONG_BASE = ":exact strict; b = (π, [1, √2, √3]) / (π+√3, [π, √7, √5])"


def cpu_ticks(pid):
    """utime + stime of /proc/PID/stat, in clock ticks."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])


def quatcalc_pid(km):
    """The quatcalc --serve process under the kernel."""
    kernel = km.provisioner.process.pid if getattr(km, "provisioner", None) else km.kernel.pid
    for task in os.listdir(f"/proc/{kernel}/task"):
        with open(f"/proc/{kernel}/task/{task}/children") as f:
            for child in f.read().split():
                with open(f"/proc/{child}/cmdline", "rb") as c:
                    if b"--serve" in c.read():
                        return int(child)
    raise RuntimeError("no quatcalc --serve under the kernel")


def interrupt_one_operation(km, kc):
    """An interrupt while a statement is inside one long operation lands too: the statement fails
    with "interrupted" at its line, its assignment does not happen, the rest of the cell is reported
    as not run. The interrupt goes once the cell has used 2 clock ticks (20 ms) of CPU after its
    first value showed, 35 times less than the power takes: inside it, however fast the machine.
    The kernel holds a value back until the next reply (the last is Out[n]), so the 1 shows when
    the 2 after it has been computed, right before the power."""
    kc.execute_interactive(LONG_BASE, timeout=60)
    pid = quatcalc_pid(km)
    msg_id = kc.execute("1\n2\nx = b^79\nafter2 = 1")
    errors, values, interrupted = [], [], False
    while True:
        msg = kc.get_iopub_msg(timeout=300)
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        if msg["msg_type"] in ("display_data", "execute_result"):
            values.append(msg["content"]["data"]["text/plain"])
            if not interrupted:
                since = cpu_ticks(pid)
                deadline = time.time() + 60
                while cpu_ticks(pid) < since + 2 and time.time() < deadline:
                    time.sleep(0.002)
                km.interrupt_kernel()
                interrupted = True
        if msg["msg_type"] == "error":
            errors.append((msg["content"]["evalue"], msg["content"]["traceback"][0].split(": ", 1)[-1]))
        if msg["msg_type"] == "status" and msg["content"]["execution_state"] == "idle":
            break
    check("the values before the long operation", values, ["1", "2"])
    check("an interrupt inside one operation", errors[:2],
          [("interrupted", "error: interrupted"),
           ("not run: the entry was interrupted before this statement",
            "error: not run: the entry was interrupted before this statement")])
    missing = []
    kc.execute_interactive("x", timeout=30, output_hook=lambda m: missing.append(
        m["content"]["evalue"]) if m["msg_type"] == "error" else None)
    check("the interrupted assignment did not happen", [e.split(";")[0] for e in missing], ["unknown name 'x'"])


if __name__ == "__main__":
    sys.exit(main())
