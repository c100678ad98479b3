"""The kernel's mapping from replies to Jupyter's outputs, on the replies this build's
``quatcalc --serve`` writes: the kernel's own Engine runs the binary named by $QUATCALC_BINARY (CTest
passes the one it built) in a scratch directory, and each reply goes through classify and the
bundles the kernel sends. The expected values are the lecture's (Example 1: R(x) = (1/2, 1/√2, 1/2))
or worked by hand (rot([0, 0, 1], π/2) = (cos π/4, sin π/4 (0, 0, 1)))."""

import os
import tempfile
import unittest

from quatcalc_kernel.kernel import Engine
from quatcalc_kernel.replies import classify, error_content, named_bundle, trace_bundle, value_bundle


class Serve(unittest.TestCase):
    def setUp(self):
        binary = os.environ["QUATCALC_BINARY"]
        self.assertTrue(os.access(binary, os.X_OK), binary)
        self.scratch = tempfile.TemporaryDirectory(prefix="quatcalc-kernel-")
        self.previous = os.getcwd()
        os.chdir(self.scratch.name)  # where draw(...) writes its file, and the engine runs
        self.engine = Engine(binary)

    def tearDown(self):
        self.engine.stop()
        self.engine.process.stdout.close()
        os.chdir(self.previous)
        self.scratch.cleanup()

    def replies(self, **request):
        """The (kind, reply) pairs of one request, and its end marker."""
        out = []
        generator = self.engine.request(**request)
        while True:
            try:
                reply = next(generator)
            except StopIteration as end:
                return out, end.value
            out.append((classify(reply), reply))

    def test_values_errors_and_variables(self):
        out, done = self.replies(code="q = rot([1/√2, 0, 1/√2], π/2); R(q, [1, 0, 0])\ninv(0*i)\n:vars")
        self.assertEqual(done, {"id": 1, "done": True, "errors": 1})
        self.assertEqual([kind for kind, _ in out], ["value", "error", "named"])
        self.assertEqual(value_bundle(out[0][1]), {
            "text/plain": "(1/2, 1/√2, 1/2)",
            "text/latex": "$\\left(\\frac{1}{2}, \\frac{1}{\\sqrt{2}}, \\frac{1}{2}\\right)$",
        })
        self.assertEqual(error_content(out[1][1]), {
            "ename": "error", "evalue": "the zero quaternion has no inverse",
            "traceback": ["[1]:2:1: error: the zero quaternion has no inverse", "inv(0*i)", "^~~~~~~~"]})
        # cos π/4 = sin π/4 = 1/√2: q = (1/√2, 1/√2 (1/√2, 0, 1/√2))
        self.assertEqual(named_bundle(out[2][1])["text/plain"], "q = (1/√2, (1/2, 0, 1/2))")

    def test_a_drawing_is_svg_and_its_file(self):
        out, done = self.replies(code='draw(rot([0, 0, 1], π/2), [1, 0, 0], "turn.svg")')
        self.assertEqual(done["errors"], 0)
        self.assertEqual([kind for kind, _ in out], ["value"])
        bundle = value_bundle(out[0][1])
        self.assertEqual(bundle["text/plain"], '"turn.svg"')
        svg = bundle["image/svg+xml"]
        self.assertTrue(svg.startswith('<?xml version="1.0" encoding="UTF-8"?>\n'
                                       '<svg xmlns="http://www.w3.org/2000/svg"'))
        self.assertIn("<title>The rotation q = (1/√2, (0, 0, 1/√2))", svg)
        # the file is written where quatcalc runs, with the same bytes
        with open(os.path.join(self.scratch.name, "turn.svg"), encoding="utf-8") as f:
            self.assertEqual(f.read(), svg)

    def test_a_value_without_a_drawing_has_no_svg(self):
        out, _ = self.replies(code="2i*3j")
        self.assertEqual(value_bundle(out[0][1]), {"text/plain": "(0, (0, 0, 6))",
                                                   "text/latex": "$\\left(0, \\left(0, 0, 6\\right)\\right)$"})

    def test_a_warning_then_its_value(self):
        # a quarter turn about y: pitch π/2, the first and third axes of ZYX line up
        out, _ = self.replies(code='euler(rot([0, 1, 0], π/2), "ZYX")')
        self.assertEqual([kind for kind, _ in out], ["warning", "value"])
        self.assertTrue(out[0][1]["rendered"].startswith("[1]:1:1: warning: gimbal lock"))
        self.assertEqual(value_bundle(out[1][1])["text/plain"], "(0, π/2, 0)")

    def test_help_is_text_and_inspect(self):
        out, _ = self.replies(code=":help norm")
        self.assertEqual([kind for kind, _ in out], ["text"])
        self.assertTrue(out[0][1]["text"].startswith("norm(x) — norm ‖x‖"))
        out, _ = self.replies(inspect="norm", cursor=2)
        self.assertEqual([kind for kind, _ in out], ["inspect"])
        self.assertTrue(out[0][1]["found"])
        self.assertIn("definition: ‖q‖ = √(a² + ⟨v, v⟩)", out[0][1]["help"])
        out, _ = self.replies(inspect="nonsense", cursor=2)
        self.assertEqual(out, [("inspect", {"id": 3, "found": False, "help": ""})])

    def test_steps_of_a_value_and_of_an_assignment(self):
        # 2i · 3j = (0, (0, 0, 6)): the steps come numbered before the value, as text, and an
        # assignment's steps come as a trace of their own (:steps on, through the real --serve)
        out, done = self.replies(code=":steps on\nx = 2*[1, 0, 0]\n2i*3j")
        self.assertEqual(done["errors"], 0)
        kinds = [kind for kind, _ in out]
        self.assertIn("trace", kinds)
        self.assertEqual(kinds[-1], "value")
        trace = trace_bundle(out[kinds.index("trace")][1])["text/plain"]
        self.assertTrue(trace.startswith("  1. "), trace)
        self.assertIn("(2, 0, 0)", trace)
        plain = value_bundle(out[-1][1])["text/plain"]
        self.assertTrue(plain.startswith("  1. "), plain)
        self.assertTrue(plain.endswith("(0, (0, 0, 6))"), plain)
        self.assertNotIn("{'type'", plain + trace)
        self.assertIn("\\begin{array}{l}", value_bundle(out[-1][1])["text/latex"])

    def test_completion(self):
        out, _ = self.replies(complete="nor", cursor=3)
        self.assertEqual(out, [("complete", {"id": 1, "matches": ["norm", "norm2"],
                                             "cursor_start": 0, "cursor_end": 3})])


if __name__ == "__main__":
    unittest.main()
