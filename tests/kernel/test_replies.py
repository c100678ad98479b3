"""The kernel's mapping from quatcalc --serve replies to Jupyter's outputs, on hand-made replies:
the fields other parts of quatcalc add ("svg" of a drawing, "steps" and "cost" of a value) are
shown the way the kernel promises, whether or not this build's quatcalc writes them yet."""

import unittest

from quatcalc_kernel.replies import classify, error_content, named_bundle, trace_bundle, value_bundle


class ValueBundle(unittest.TestCase):
    def test_plain_and_latex(self):
        reply = {"id": 1, "type": "vector", "text": "(1/2, 1/√2, 1/2)", "exact": True,
                 "value": [0.5, 0.7071067811865476, 0.5],
                 "latex": "\\left(\\frac{1}{2}, \\frac{1}{\\sqrt{2}}, \\frac{1}{2}\\right)"}
        self.assertEqual(classify(reply), "value")
        self.assertEqual(value_bundle(reply), {
            "text/plain": "(1/2, 1/√2, 1/2)",
            "text/latex": "$\\left(\\frac{1}{2}, \\frac{1}{\\sqrt{2}}, \\frac{1}{2}\\right)$",
        })

    def test_a_drawing_is_svg(self):
        svg = '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><line x1="0" y1="0" x2="9" y2="9"/></svg>'
        reply = {"id": 2, "type": "quaternion", "text": "(1, (0, 0, 0))", "latex": "\\left(1, \\left(0, 0, 0\\right)\\right)",
                 "svg": svg}
        bundle = value_bundle(reply)
        self.assertEqual(bundle["image/svg+xml"], svg)
        self.assertEqual(bundle["text/plain"], "(1, (0, 0, 0))")
        self.assertEqual(bundle["text/latex"], "$\\left(1, \\left(0, 0, 0\\right)\\right)$")

    def test_no_svg_without_a_drawing(self):
        self.assertNotIn("image/svg+xml", value_bundle({"type": "scalar", "text": "1", "latex": "1"}))

    def test_steps_numbered_before_the_value_and_the_cost_after(self):
        # as --serve sends them: each step's value an object of its own
        reply = {"type": "quaternion", "text": "(-1/2, (1/√2, 1/2, 0))", "latex": "L",
                 "steps": [{"formula": "a₁a₂ − v₁·v₂", "value": {"type": "scalar", "text": "-1/2"}},
                           {"formula": "f(x)", "value": None},
                           {"formula": "a₁v₂ + a₂v₁ + v₁ × v₂", "depth": 1,
                            "value": {"type": "vector", "text": "(1/√2, 1/2, 0)"}}],
                 "cost": {"mul": 16, "add": 12}}
        bundle = value_bundle(reply)
        self.assertEqual(bundle["text/plain"],
                         "  1. a₁a₂ − v₁·v₂ = -1/2\n"
                         "  2. f(x)\n"
                         "     3. a₁v₂ + a₂v₁ + v₁ × v₂ = (1/√2, 1/2, 0)\n"
                         "(-1/2, (1/√2, 1/2, 0))\n"
                         "cost: mul 16, add 12")
        self.assertNotIn("{'type'", bundle["text/plain"])
        self.assertEqual(bundle["text/latex"],
                         "$\\begin{array}{l}\\text{1. a₁a₂ − v₁·v₂ = -1/2} \\\\ \\text{2. f(x)} \\\\ "
                         "\\text{3. a₁v₂ + a₂v₁ + v₁ × v₂ = (1/√2, 1/2, 0)} \\\\ L \\\\ "
                         "\\text{cost: mul 16, add 12}\\end{array}$")

    def test_an_assignments_steps(self):
        reply = {"name": "x", "steps": [{"formula": "s v", "value": {"type": "vector", "text": "(2, 0, 0)"}}]}
        self.assertEqual(classify(reply), "trace")
        self.assertEqual(trace_bundle(reply), {"text/plain": "  1. s v = (2, 0, 0)",
                                               "text/latex": "$\\begin{array}{l}\\text{1. s v = (2, 0, 0)}\\end{array}$"})

    def test_latex_specials_in_steps_are_escaped(self):
        bundle = value_bundle({"type": "scalar", "text": "1", "latex": "1",
                               "steps": [{"formula": "a_1 & {b}", "value": {"text": "50%"}}]})
        self.assertIn("\\text{1. a\\_1 \\& \\{b\\} = 50\\%}", bundle["text/latex"])

    def test_named_value(self):
        reply = {"name": "q", "type": "scalar", "text": "√2", "latex": "\\sqrt{2}"}
        self.assertEqual(classify(reply), "named")
        self.assertEqual(named_bundle(reply), {"text/plain": "q = √2", "text/latex": "$\\mathrm{q} = \\sqrt{2}$"})


class Errors(unittest.TestCase):
    def test_the_line_and_caret(self):
        reply = {"id": 3, "error": "division by zero", "source": "[2]", "line": 1, "column": 3,
                 "rendered": "[2]:1:3: error: division by zero\n1/0\n  ^\n"}
        self.assertEqual(classify(reply), "error")
        self.assertEqual(error_content(reply), {
            "ename": "error", "evalue": "division by zero",
            "traceback": ["[2]:1:3: error: division by zero", "1/0", "  ^"]})

    def test_without_rendered_text(self):
        self.assertEqual(error_content({"error": "bad", "source": "[1]", "line": 2, "column": 5})["traceback"],
                         ["[1]:2:5: error: bad"])

    def test_kinds(self):
        self.assertEqual(classify({"id": 1, "done": True, "errors": 0}), "done")
        self.assertEqual(classify({"warning": "gimbal lock", "line": 1}), "warning")
        self.assertEqual(classify({"text": "help\n"}), "text")
        self.assertEqual(classify({"matches": [], "cursor_start": 0, "cursor_end": 0}), "complete")
        self.assertEqual(classify({"found": False, "help": ""}), "inspect")


if __name__ == "__main__":
    unittest.main()
