#!/usr/bin/env python3
"""Derives the expectations of golden scenes from the real POV-Ray 3.7.

Usage:
    make_expectations.py FILE...            print, for each scene, what POV-Ray's #debug stream
                                            printed as "// expect: " lines, and POV-Ray's parse error
    make_expectations.py --update FILE...   also write them into the scene: when it has no
                                            "// expect:" lines yet they are appended as a block at the
                                            end; when it has as many as POV-Ray printed lines, each is
                                            replaced in place (so inline comments stay where they are);
                                            otherwise the file is left alone and reported.

POV-Ray runs exactly as `run_golden.py --povray` runs it (see that script for how). An
"// expect error: LINE:COL" line is never written by this script: POV-Ray reports only the line, so
the column (where the offending token starts) has to be added by hand; the script prints POV-Ray's
error to help, and flags a scene whose expect error line disagrees with it.
Afterwards, `run_golden.py --povray FILE...` must pass.
"""

import argparse
import os
import re
import sys

sys.dont_write_bytecode = True  # keep __pycache__ out of the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_golden  # noqa: E402


def update(path, lines):
    with open(path, encoding="utf-8", newline="") as f:
        text = f.read()
    source = text.splitlines(keepends=True)
    slots = [i for i, l in enumerate(source)
             if run_golden.EXPECT_RE.search(l.rstrip("\r\n"))
             and not run_golden.EXPECT_ERROR_RE.search(l)]
    if not slots:
        if source and not source[-1].endswith("\n"):
            source[-1] += "\n"
        source += ["// expect: " + l + "\n" if l else "// expect:\n" for l in lines]
    elif len(slots) == len(lines):
        for i, l in zip(slots, lines):
            raw = source[i]
            ending = raw[len(raw.rstrip("\r\n")):]
            m = run_golden.EXPECT_RE.search(raw.rstrip("\r\n"))
            source[i] = raw[:m.start()] + ("// expect: " + l if l else "// expect:") + ending
    else:
        return (f"has {len(slots)} expect lines but POV-Ray printed {len(lines)}; "
                "edit it by hand (or remove its expect lines and run again)")
    new = "".join(source)
    if new != text:
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(new)
        return "updated"
    return "unchanged"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--update", action="store_true", help="write the expect lines into the files")
    parser.add_argument("--povray-binary", metavar="PATH", default="povray")
    parser.add_argument("files", nargs="+", metavar="FILE")
    args = parser.parse_args(argv)
    trouble = 0
    for path in args.files:
        status, console, debug = run_golden.run_povray(args.povray_binary, path)
        lines = debug.split("\n")
        unfinished = lines.pop()  # "" when the output ends with a newline
        print(f"== {path}: POV-Ray exit status {status}")
        for l in lines:
            print("// expect: " + l if l else "// expect:")
        if unfinished:
            print(f"   (an unfinished last line was not printed by POV-Ray: {unfinished!r})")
        too_long = [l for l in lines if len(l) > 80]
        if too_long or "\r" in debug:
            print("   warning: lines over 80 characters or \\r: POV-Ray reformats those")
            trouble += 1
        if any(l != l.rstrip(" \t") for l in lines):
            print("   warning: a line ends in blanks, which editors tend to strip from the expect comment")
            trouble += 1
        errors = re.findall(r"File '[^']*' line \d+: Parse Error: .*", console)
        expectation, _ = run_golden.read_expectation(path)
        for e in errors:
            print("   POV-Ray: " + e)
        if status != 0 and not errors:
            print("   POV-Ray failed without a parse error")
        if expectation.error:
            line = expectation.error[0]
            name = os.path.basename(path)
            if not any(e.startswith(f"File '{name}' line {line}:") for e in errors):
                print(f"   warning: the scene expects an error at line {line}, POV-Ray disagrees")
                trouble += 1
        elif status != 0:
            print("   warning: POV-Ray failed but the scene has no 'expect error' line")
            trouble += 1
        if args.update:
            result = update(path, lines)
            print(f"   {result}")
            if result not in ("updated", "unchanged"):
                trouble += 1
    return 1 if trouble else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
