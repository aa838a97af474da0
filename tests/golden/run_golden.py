#!/usr/bin/env python3
"""Golden tests for the scene-language interpreter: #debug output and error positions.

Usage:
    run_golden.py --povtrace PATH FILE...   check povtrace against the expectations
    run_golden.py --povray FILE...          check the expectations against POV-Ray itself
    (--povray-binary PATH picks another povray; -v prints the #debug text of passing files too)

Each golden scene (tests/golden/<area>/<name>.pov) states what it must print, in Wren's style:

    #debug "hello\n"          // expect: hello
    #declare A = 1 + ;        // expect error: 3:18 expression

* `// expect: TEXT` is one line of #debug output. TEXT is everything after "// expect: " up to the
  end of the line, verbatim (leading and trailing blanks count); "// expect:" alone is an empty line.
  The expect comments may sit anywhere (after code or on their own line); their order is the order of
  the output. The whole #debug output of the scene must equal the expect lines, each followed by "\n".
* `// expect error: LINE:COL [WORDS]` (at most one per file) says that parsing must fail at LINE and
  COL (1-based) of this very file. For povtrace: exit status 1..125 (not a crash) and a diagnostic
  `NAME:LINE:COL: error: MESSAGE` on stderr whose NAME has this file's basename; WORDS, if given, must
  occur in MESSAGE (case-insensitive). For POV-Ray: a non-zero exit status and
  `File 'BASENAME' line LINE: Parse Error:` (POV-Ray reports no columns and its wording differs, so
  neither COL nor WORDS is checked against it). The #debug text printed before the error is compared
  too. Without an expect error line the scene must parse and the program must exit with status 0.

How a run is made: from the scene's folder, with stdin from /dev/null and a 30 s limit,
    povtrace +INAME -D +W8 +H8 -F -GS
    povray   +INAME -D +W8 +H8 -F -GS +GD<file>
How the #debug text is told apart from the rest of stderr:
* povtrace prints #debug text verbatim on stderr, mixed with its own messages, which are
    - lines that start with "povtrace:" (messages without a source position), and
    - diagnostics: a header `FILE:LINE:COL: SEVERITY: MESSAGE` (SEVERITY is warning, error or note;
      FILE:LINE: without a column is accepted too), then the source line (when a line is given), then
      a caret line made only of blanks and one "^" (when a column is given), then any number of lines
      starting with "  included from ".
  Everything else on stderr is #debug text. (A #debug string that does not end in "\n" directly before a
  diagnostic would glue the two together; POV-Ray drops an unfinished last line anyway, so golden scenes
  always end their output with "\n".)
* POV-Ray mixes its console output with warnings that wrap at 80 columns, so the runner does not parse
  the console at all: it sends the debug stream to a file with +GD. POV-Ray only writes such files into
  its current folder, so the whole tree of golden scenes (this script's folder) is copied to a scratch
  folder first and POV-Ray runs there, in the copy of the scene's folder; include files resolve alike.
  The error line is read from the console, after undoing POV-Ray's line wrapping.
  Quirks of POV-Ray's debug stream that scenes must avoid: lines longer than 80 characters are wrapped,
  "\r" comes out as a line break, and an unfinished last line is never printed.

Exit status: 0 when every file passes, 1 when any fails, 2 on bad usage.
"""

import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

TIMEOUT_S = 30
SWITCHES = ["-D", "+W8", "+H8", "-F", "-GS"]  # -GS: no render statistics among the #debug text
HERE = os.path.dirname(os.path.abspath(__file__))

EXPECT_RE = re.compile(r"// expect:(?: (.*)|)$")
EXPECT_ERROR_RE = re.compile(r"// expect error:\s*(\d+):(\d+)\s*(.*?)\s*$")
DIAGNOSTIC_RE = re.compile(r"^(.+?):(\d+)(?::(\d+))?: (warning|error|note): (.*)$")
CARET_RE = re.compile(r"^[ \t]*\^[~]*$")
POVRAY_ERROR_RE = re.compile(r"File '([^']*)' line (\d+): Parse Error:")


class Expectation:
    def __init__(self, lines, error):
        self.lines = lines  # list of str
        self.error = error  # None or (line, column, words)

    @property
    def text(self):
        return "".join(line + "\n" for line in self.lines)


def read_expectation(path):
    lines = []
    error = None
    problems = []
    with open(path, encoding="utf-8", newline="") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\r\n")
            m = EXPECT_ERROR_RE.search(line)
            if m:
                if error is not None:
                    problems.append(f"line {number}: a second 'expect error'")
                error = (int(m.group(1)), int(m.group(2)), m.group(3))
                continue
            m = EXPECT_RE.search(line)
            if m:
                text = m.group(1) or ""
                if len(text) > 80:
                    problems.append(f"line {number}: expected line longer than 80 characters "
                                    "(POV-Ray wraps those)")
                lines.append(text)
    return Expectation(lines, error), problems


def run(command, cwd):
    """Runs command; returns (status or None on timeout, stdout+stderr text, stderr text)."""
    try:
        done = subprocess.run(command, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode("utf-8", "replace")
        err = (e.stderr or b"").decode("utf-8", "replace")
        return None, out + err, err
    out = done.stdout.decode("utf-8", "replace")
    err = done.stderr.decode("utf-8", "replace")
    return done.returncode, out + err, err


def split_povtrace_stderr(stderr):
    """Returns (#debug text, list of diagnostics as (name, line, column, severity, message))."""
    debug = []
    diagnostics = []
    lines = stderr.splitlines(keepends=True)
    i = 0
    while i < len(lines):
        line = lines[i]
        bare = line.rstrip("\r\n")
        if bare.startswith("povtrace:"):
            i += 1
            continue
        m = DIAGNOSTIC_RE.match(bare)
        if m:
            name, lno, col, severity, message = m.groups()
            diagnostics.append((name, int(lno), int(col) if col else None, severity, message))
            i += 1
            if i < len(lines):  # the source line
                i += 1
            if col and i < len(lines) and CARET_RE.match(lines[i].rstrip("\r\n")):
                i += 1
            while i < len(lines) and lines[i].startswith("  included from "):
                i += 1
            continue
        debug.append(line)
        i += 1
    return "".join(debug), diagnostics


def check_povtrace(povtrace, path, expectation):
    """Returns (ok, list of report lines, actual #debug text)."""
    folder = os.path.dirname(os.path.abspath(path))
    name = os.path.basename(path)
    status, _, stderr = run([povtrace, "+I" + name] + SWITCHES, folder)
    debug, diagnostics = split_povtrace_stderr(stderr)
    report = []
    if status is None:
        report.append(f"povtrace ran longer than {TIMEOUT_S} s")
    elif status < 0 or status > 125:
        report.append(f"povtrace crashed (status {status})")
    elif expectation.error is None:
        if status != 0:
            report.append(f"povtrace failed (status {status}) but no error was expected")
    else:
        line, column, words = expectation.error
        if status == 0:
            report.append(f"povtrace succeeded but an error at {line}:{column} was expected")
        else:
            errors = [d for d in diagnostics if d[3] == "error"]
            match = [d for d in errors
                     if os.path.basename(d[0]) == name and d[1] == line and d[2] == column]
            if not match:
                got = ", ".join(f"{os.path.basename(d[0])}:{d[1]}:{d[2]}" for d in errors) or "none"
                report.append(f"expected an error at {name}:{line}:{column}; errors reported: {got}")
            elif words and not any(words.lower() in d[4].lower() for d in match):
                report.append(f"the error at {line}:{column} does not mention '{words}': "
                              + match[0][4])
    if debug != expectation.text:
        report.append("#debug output differs:")
        report.extend(unified_diff(expectation.text, debug))
    if report and stderr:
        report.append("stderr was:")
        report.extend("  | " + l for l in stderr.splitlines())
    return not report, report, debug


def run_povray(povray, path):
    """Runs POV-Ray on path in a scratch copy of the golden tree.

    Returns (status or None on timeout, console text with wrapping undone, #debug text)."""
    source = os.path.abspath(path)
    root = HERE if os.path.commonpath([HERE, source]) == HERE else os.path.dirname(source)
    with tempfile.TemporaryDirectory(prefix="golden-povray-") as scratch:
        copy = os.path.join(scratch, "tree")
        shutil.copytree(root, copy, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        folder = os.path.join(copy, os.path.relpath(os.path.dirname(source), root))
        debug_name = "golden-debug-output.txt"
        status, console, _ = run([povray, "+I" + os.path.basename(source)] + SWITCHES
                                 + ["+GD" + debug_name], folder)
        debug_path = os.path.join(folder, debug_name)
        debug = ""
        if os.path.exists(debug_path):
            with open(debug_path, encoding="utf-8", errors="replace", newline="") as f:
                debug = f.read()
    # POV-Ray wraps console lines at 80 columns, continuing with a blank: undo that for error lines.
    unwrapped = re.sub(r"\n (?=\S)", " ", console)
    return status, unwrapped, debug


def check_povray(povray, path, expectation):
    name = os.path.basename(path)
    status, console, debug = run_povray(povray, path)
    report = []
    errors = POVRAY_ERROR_RE.findall(console)
    if status is None:
        report.append(f"POV-Ray ran longer than {TIMEOUT_S} s")
    elif expectation.error is None:
        if status != 0:
            report.append(f"POV-Ray failed (status {status}) but no error was expected")
    else:
        line = expectation.error[0]
        if status == 0:
            report.append(f"POV-Ray succeeded but an error at line {line} was expected")
        elif (name, str(line)) not in errors:
            got = ", ".join(f"{n} line {l}" for n, l in errors) or "none"
            report.append(f"expected POV-Ray to fail at {name} line {line}; it reported: {got}")
    if debug != expectation.text:
        report.append("#debug output differs:")
        report.extend(unified_diff(expectation.text, debug))
    if report:
        parsing = console.find("==== [Parsing")
        tail = console[parsing:] if parsing >= 0 else console[-3000:]
        report.append("POV-Ray's console (from parsing on) was:")
        report.extend("  | " + l for l in tail.splitlines()[:60])
    return not report, report, debug


def unified_diff(expected, actual):
    diff = difflib.unified_diff(expected.splitlines(keepends=True), actual.splitlines(keepends=True),
                                "expected", "actual", lineterm="")
    out = []
    for line in diff:
        text = line.rstrip("\n")
        if not line.endswith("\n") and line[:1] in "+- " and not line.startswith(("---", "+++")):
            text += "  (no newline at end)"
        out.append("  " + text)
    return out


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--povtrace", metavar="PATH", help="povtrace executable to test")
    parser.add_argument("--povray", action="store_true",
                        help="check the expectations against the real POV-Ray instead")
    parser.add_argument("--povray-binary", metavar="PATH", default="povray",
                        help="POV-Ray executable for --povray (default: povray)")
    parser.add_argument("-v", "--verbose", action="store_true", help="report passing files too")
    parser.add_argument("files", nargs="+", metavar="FILE")
    args = parser.parse_args(argv)
    if bool(args.povtrace) == bool(args.povray):
        parser.error("give exactly one of --povtrace PATH and --povray")
    if args.povtrace and not os.access(args.povtrace, os.X_OK):
        parser.error(f"{args.povtrace} is not an executable")
    povtrace = os.path.abspath(args.povtrace) if args.povtrace else None

    failed = 0
    for path in args.files:
        expectation, problems = read_expectation(path)
        if problems:
            ok, report = False, problems
        elif povtrace:
            ok, report, _ = check_povtrace(povtrace, path, expectation)
        else:
            ok, report, _ = check_povray(args.povray_binary, path, expectation)
        if ok:
            if args.verbose or len(args.files) > 1:
                print(f"PASS {path}")
        else:
            failed += 1
            print(f"FAIL {path}")
            for line in report:
                print("  " + line)
    if len(args.files) > 1:
        print(f"{len(args.files) - failed} of {len(args.files)} passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
