"""From the reply objects of ``quatcalc --serve`` to what Jupyter shows: pure functions, so that
they are tested apart from any process (tests/kernel/test_replies.py).

A value object ({"type", "text", "latex", …}) becomes a display bundle: text/plain is its unicode
text, text/latex its LaTeX between $ signs, image/svg+xml its "svg" when it is a drawing. Steps
({"formula", "value"} each, the value an object of its own) come before the value, numbered as the
terminal numbers them, and a cost object after it, in both text/plain and text/latex. An error becomes Jupyter's (ename, evalue, traceback), the
traceback being the diagnostic as quatcalc prints it: NAME:L:C, the line, the caret.
"""


def _cost_text(cost):
    if isinstance(cost, dict):
        return "cost: " + ", ".join(f"{k} {v}" for k, v in cost.items())
    return f"cost: {cost}"


def _latex_text(text):
    """Text inside \\text{…}: LaTeX's special characters escaped."""
    out = []
    for c in str(text):
        if c == "\\":
            out.append("\\textbackslash{}")
        elif c in "#$%&_{}":
            out.append("\\" + c)
        elif c == "~":
            out.append("\\textasciitilde{}")
        elif c == "^":
            out.append("\\textasciicircum{}")
        else:
            out.append(c)
    return "".join(out)


def _step_value(step, key):
    """A step's value as text ("text") or LaTeX ("latex"); None for a heading (a function's call)."""
    value = step.get("value")
    if isinstance(value, dict):
        return value.get(key, value.get("text"))
    return None if value is None else str(value)


def _step_lines(steps):
    """The steps as the terminal shows them, numbered in order, a function's body indented."""
    lines = []
    for n, step in enumerate(steps, 1):
        line = "  " + "   " * int(step.get("depth", 0)) + f"{n}. {step.get('formula', '')}"
        value = _step_value(step, "text")
        lines.append(line if value is None else f"{line} = {value}")
    return lines


def _step_rows(steps):
    """The steps as LaTeX rows: a value's own LaTeX where the reply has it, else its text."""
    rows = []
    for n, s in enumerate(steps, 1):
        value = s.get("value")
        text = f"{n}. {s.get('formula', '')}"
        if isinstance(value, dict) and "latex" in value:
            rows.append(f"\\text{{{_latex_text(text)}}} = {value['latex']}")
        else:
            shown = _step_value(s, "text")
            rows.append(f"\\text{{{_latex_text(text if shown is None else text + ' = ' + shown)}}}")
    return rows


def trace_bundle(reply):
    """An assignment's steps and cost ({"name", "steps", "cost"}), which shows no value."""
    steps = reply.get("steps") or []
    cost = reply.get("cost")
    plain = _step_lines(steps) + ([_cost_text(cost)] if cost is not None else [])
    rows = _step_rows(steps) + ([f"\\text{{{_latex_text(_cost_text(cost))}}}"] if cost is not None else [])
    return {"text/plain": "\n".join(plain), "text/latex": "$\\begin{array}{l}" + " \\\\ ".join(rows) + "\\end{array}$"}


def value_bundle(reply):
    """The MIME bundle of a value reply: its steps first, numbered, then the value, then the cost."""
    latex = reply.get("latex")
    steps = reply.get("steps") or []
    cost = reply.get("cost")
    plain = _step_lines(steps) + [reply.get("text", "")]
    if cost is not None:
        plain.append(_cost_text(cost))
    data = {"text/plain": "\n".join(plain)}
    if latex is not None:
        if steps or cost is not None:
            rows = _step_rows(steps) + [latex]
            if cost is not None:
                rows.append(f"\\text{{{_latex_text(_cost_text(cost))}}}")
            data["text/latex"] = "$\\begin{array}{l}" + " \\\\ ".join(rows) + "\\end{array}$"
        else:
            data["text/latex"] = f"${latex}$"
    if "svg" in reply:
        data["image/svg+xml"] = reply["svg"]
    return data


def named_bundle(reply):
    """A line of :vars ({"name", "type", "text", …})."""
    data = value_bundle(reply)
    data["text/plain"] = f"{reply['name']} = {data['text/plain']}"
    if "text/latex" in data:
        data["text/latex"] = f"$\\mathrm{{{_latex_text(reply['name'])}}} = {data['text/latex'][1:]}"
    return data


def error_content(reply):
    """Jupyter's error content of an error reply."""
    rendered = reply.get("rendered")
    if not rendered:
        where = ""
        if "line" in reply:
            where = f"{reply.get('source', '')}:{reply['line']}:{reply.get('column', 0)}: "
        rendered = f"{where}error: {reply['error']}\n"
    return {"ename": "error", "evalue": reply["error"], "traceback": rendered.rstrip("\n").split("\n")}


def classify(reply):
    """What a reply is: "done", "value", "named", "trace" (an assignment's steps), "text", "error", "warning", "note", "complete",
    "inspect" or "unknown"."""
    if reply.get("done"):
        return "done"
    if "matches" in reply:
        return "complete"
    if "found" in reply:
        return "inspect"
    for severity in ("error", "warning", "note"):
        if severity in reply:
            return severity
    if "type" in reply:
        return "named" if "name" in reply else "value"
    if "name" in reply and ("steps" in reply or "cost" in reply):
        return "trace"
    if "text" in reply:
        return "text"
    return "unknown"
