// --serve: quatcalc as the engine of a front end (the Jupyter kernel, kernel/). It reads one JSON
// request a line on stdin and answers on stdout, in the order of the requests, against one
// Session, so variables persist from request to request:
//
//   {"id": ID, "code": "STATEMENTS"}        one reply a statement: the object --format json writes
//                                            (values and errors alike), with "id" and, for a value,
//                                            "latex" beside its unicode "text"; an error also
//                                            carries "rendered", the diagnostic as the CLI prints
//                                            it (NAME:L:C line, source line, caret line)
//   {"id": ID, "complete": "TEXT", "cursor": N}
//                                            {"id": ID, "matches": [...], "cursor_start": S,
//                                            "cursor_end": E}: what replaces TEXT[S, E); N, S and
//                                            E count code points, as Jupyter does
//   {"id": ID, "inspect": "NAME"}             {"id": ID, "found": true|false, "help": "TEXT"}: :help NAME
//
// and after each request's replies its end marker {"id": ID, "done": true, "errors": N}. ID is
// echoed as it was written (a number or a string). A line that is no such request gets an error
// reply and its end marker, and the next line is read. SIGINT stops the request as Ctrl-C stops
// a REPL entry (the statement running fails with "interrupted", the rest do not run) and the
// session goes on with the next request. The man page's OUTPUT FORMATS has all this.
#pragma once

#include <cstdio>
#include <string_view>

#include "lang/eval/session.hpp"

namespace qc::cli {

// Serves until end of input; returns 0, or 2 when stdout cannot be written.
int serve(lang::Session& session);

// Answers the requests of `input`, one a line, on `out`, as serve() answers stdin's (without its
// SIGINT handler): the fuzz target's way in.
void serve_text(lang::Session& session, std::string_view input, std::FILE* out);

}  // namespace qc::cli
