"""The kernel: ipykernel's Kernel over one ``quatcalc --serve`` process."""

import json
import os
import re
import shutil
import signal
import subprocess

from ipykernel.kernelbase import Kernel

from .replies import classify, error_content, named_bundle, trace_bundle, value_bundle
from .spec import BINARY_VARIABLE


def quatcalc_binary():
    """$QUATCALC_BINARY, else quatcalc on PATH, else /usr/bin/quatcalc."""
    return os.environ.get(BINARY_VARIABLE) or shutil.which("quatcalc") or "/usr/bin/quatcalc"


class Engine:
    """The quatcalc process and its line protocol."""

    def __init__(self, binary):
        self.binary = binary
        self.next_id = 0
        self.process = None
        self.start()

    def start(self):
        self.process = subprocess.Popen(
            [self.binary, "--serve"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            encoding="utf-8",
            bufsize=1,
            # its own SIGINT is sent by interrupt(), not by Jupyter's to the kernel's group
            start_new_session=True,
        )

    def alive(self):
        return self.process is not None and self.process.poll() is None

    def request(self, **fields):
        """Sends one request; yields its reply objects up to (not including) the end marker, which
        is returned as the generator's value. Raises EOFError if quatcalc went away."""
        self.next_id += 1
        fields["id"] = self.next_id
        self.process.stdin.write(json.dumps(fields, ensure_ascii=False) + "\n")
        self.process.stdin.flush()
        while True:
            line = self.process.stdout.readline()
            if not line:
                raise EOFError("quatcalc stopped")
            reply = json.loads(line)
            if reply.get("id") != self.next_id:
                continue
            if reply.get("done"):
                return reply
            yield reply

    def interrupt(self):
        if self.alive():
            self.process.send_signal(signal.SIGINT)

    def stop(self):
        if self.process is None:
            return
        try:
            self.process.stdin.close()
            self.process.wait(timeout=5)
        except (OSError, subprocess.TimeoutExpired):
            self.process.kill()
            self.process.wait()


class QuatcalcKernel(Kernel):
    implementation = "quatcalc_kernel"
    implementation_version = ""  # quatcalc's own, read from the binary (`quatcalc --version`)
    language = "quatcalc"
    language_info = {
        "name": "quatcalc",
        "mimetype": "text/x-quatcalc",
        "file_extension": ".qc",
        "pygments_lexer": "text",
    }
    banner = "quatcalc: exact quaternions and dual quaternions. :help for help."

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        binary = quatcalc_binary()
        try:
            version = subprocess.run([binary, "--version"], capture_output=True, encoding="utf-8", timeout=10).stdout
            self.implementation_version = (version.split() + ["", ""])[1]
        except (OSError, subprocess.TimeoutExpired):
            pass
        self.engine = Engine(binary)

    def _requests(self, **fields):
        """The replies of one request, then ("done", marker); restarts quatcalc if it stopped."""
        if not self.engine.alive():
            self.engine.start()
        generator = self.engine.request(**fields)
        while True:
            try:
                reply = next(generator)
            except StopIteration as end:
                yield "done", end.value
                return
            yield classify(reply), reply

    def _stream(self, name, text):
        self.send_response(self.iopub_socket, "stream", {"name": name, "text": text})

    def _flush_value(self, last):
        """Sends the value held back: the cell's last value is its execute_result (Out[n])."""
        if self._held is None:
            return
        data, self._held = self._held, None
        if last:
            self.send_response(self.iopub_socket, "execute_result",
                               {"data": data, "metadata": {}, "execution_count": self.execution_count})
        else:
            self.send_response(self.iopub_socket, "display_data", {"data": data, "metadata": {}})

    def _show(self, kind, reply):
        """Sends one reply of a code request to the front end; returns its error content if it is
        an error. A value is held back until the next reply, so that the last one is the result."""
        self._flush_value(False)
        if kind == "value":
            self._held = value_bundle(reply)
        elif kind in ("named", "trace"):
            data = named_bundle(reply) if kind == "named" else trace_bundle(reply)
            self.send_response(self.iopub_socket, "display_data", {"data": data, "metadata": {}})
        elif kind == "text":
            self._stream("stdout", reply["text"])
        elif kind == "error":
            content = error_content(reply)
            self.send_response(self.iopub_socket, "error", content)
            return content
        elif kind in ("warning", "note"):
            self._stream("stderr", reply.get("rendered") or f"{kind}: {reply[kind]}\n")
        return None

    _held = None  # a value not sent yet (_show)

    def do_execute(self, code, silent, store_history=True, user_expressions=None, allow_stdin=False):
        errors = []
        self._held = None
        try:
            for kind, reply in self._requests(code=code):
                if kind != "done" and not silent:
                    errors.append(self._show(kind, reply))
        except KeyboardInterrupt:
            # quatcalc stops the request at its next step ("interrupted"); its last replies follow
            self.engine.interrupt()
            for reply in self._drain():
                if not silent:
                    errors.append(self._show(classify(reply), reply))
            errors.append({"ename": "interrupted", "evalue": "interrupted", "traceback": ["interrupted"]})
        except EOFError:
            content = {
                "ename": "quatcalc stopped",
                "evalue": "the quatcalc process stopped; it is started again, without the variables",
                "traceback": ["quatcalc stopped; it is started again, without the session's variables"],
            }
            self.send_response(self.iopub_socket, "error", content)
            errors.append(content)
            self.engine.start()
        if not silent:
            self._flush_value(True)
        # :quit ends quatcalc: said now, and the next cell starts a fresh session
        if ":quit" in code and self.engine.process is not None:
            try:
                self.engine.process.wait(timeout=0.2)
            except subprocess.TimeoutExpired:
                pass
        if not self.engine.alive() and not silent:
            self._stream("stderr", "quatcalc: the session ended (:quit); the next cell starts a new one, "
                                   "without this one's variables\n")
        errors = [e for e in errors if e is not None]
        if errors:
            return {"status": "error", "execution_count": self.execution_count, **errors[0]}
        return {"status": "ok", "execution_count": self.execution_count, "payload": [], "user_expressions": {}}

    def _drain(self):
        """The rest of the current request's replies, after an interrupt."""
        while True:
            line = self.engine.process.stdout.readline()
            if not line:
                return
            reply = json.loads(line)
            if reply.get("id") != self.engine.next_id:
                continue
            if reply.get("done"):
                return
            yield reply

    def do_complete(self, code, cursor_pos):
        matches, start, end = [], cursor_pos, cursor_pos
        try:
            for kind, reply in self._requests(complete=code, cursor=cursor_pos):
                if kind == "complete":
                    matches, start, end = reply["matches"], reply["cursor_start"], reply["cursor_end"]
        except EOFError:
            self.engine.start()
        return {"status": "ok", "matches": matches, "cursor_start": start, "cursor_end": end, "metadata": {}}

    # a name, or a :command
    _name = re.compile(r":?[A-Za-z_][A-Za-z0-9_]*")

    @classmethod
    def names_at(cls, code, cursor_pos):
        """The names to look up for the cursor, best first: the name under it, then the functions
        whose calls it is inside, innermost first (so `slerp(a, |b, t)` finds slerp)."""
        found = [m.group(0) for m in cls._name.finditer(code) if m.start() <= cursor_pos <= m.end()]
        depth = 0
        for i in range(min(cursor_pos, len(code)) - 1, -1, -1):
            if code[i] == ")":
                depth += 1
            elif code[i] == "(":
                if depth > 0:
                    depth -= 1
                    continue
                callee = [m for m in cls._name.finditer(code[:i].rstrip()) if m.end() == len(code[:i].rstrip())]
                if callee:
                    found.append(callee[-1].group(0))
        return found

    def do_inspect(self, code, cursor_pos, detail_level=0, omit_sections=()):
        data, found = {}, False
        try:
            for name in self.names_at(code, cursor_pos):
                for kind, reply in self._requests(inspect=name.lstrip(":")):
                    if kind == "inspect" and reply["found"] and not found:
                        found, data = True, {"text/plain": reply["help"]}
                if found:
                    break
        except EOFError:
            self.engine.start()
        return {"status": "ok", "found": found, "data": data, "metadata": {}}

    def do_shutdown(self, restart):
        self.engine.stop()
        if restart:
            self.engine.start()
        return {"status": "ok", "restart": restart}
