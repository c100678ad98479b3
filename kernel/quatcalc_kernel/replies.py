"""From the reply objects of ``quatcalc --serve`` to what Jupyter shows: pure functions, so that
they are tested apart from any process (tests/kernel/test_replies.py).

A value object ({"type", "text", "latex", …}) becomes a display bundle: text/plain is its unicode
text, text/latex its LaTeX between $ signs, image/svg+xml its "svg" when it is a drawing. Steps
({"formula", "value"} each) and a cost object, when the value carries them, follow the value in
both text/plain and text/latex. An error becomes Jupyter's (ename, evalue, traceback), the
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


def value_bundle(reply):
    """The MIME bundle of a value reply."""
    plain = [reply.get("text", "")]
    latex = reply.get("latex")
    steps = reply.get("steps") or []
    cost = reply.get("cost")
    for step in steps:
        plain.append(f"  {step.get('formula', '')} = {step.get('value', '')}")
    if cost is not None:
        plain.append("  " + _cost_text(cost))
    data = {"text/plain": "\n".join(plain)}
    if latex is not None:
        if steps or cost is not None:
            rows = [latex] + [
                f"\\text{{{_latex_text(s.get('formula', ''))} = {_latex_text(s.get('value', ''))}}}" for s in steps
            ]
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
    """What a reply is: "done", "value", "named", "text", "error", "warning", "note", "complete",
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
    if "text" in reply:
        return "text"
    return "unknown"
