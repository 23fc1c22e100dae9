#!/usr/bin/env python3
"""Counts JUnit results under a directory; prints 'N passed, N failed' last.

Exit status 1 if any test failed or errored, or if no test ran at all (a build that
registered tests but produced no results is a failure, not a success)."""
import pathlib
import sys
import xml.etree.ElementTree as ET


def print_reason(case, max_lines=25):
    """The failure's message and the last lines of its text (a traceback, the assertion with
    its numbers), and the test's captured output, indented under its FAILED line: a CI log
    that shows only this summary still says why."""
    for tag in ("failure", "error"):
        node = case.find(tag)
        if node is None:
            continue
        lines = [f"{tag}: {node.get('message') or ''}".rstrip()]
        lines += (node.text or "").strip().splitlines()[-max_lines:]
        out = case.find("system-out")
        if out is not None and (out.text or "").strip():
            lines.append("captured output:")
            lines += out.text.strip().splitlines()[-max_lines:]
        for line in lines:
            print("    " + line)


def main(root: str) -> int:
    passed = failed = skipped = 0
    files = sorted(pathlib.Path(root).rglob("*.xml"))
    for f in files:
        try:
            tree = ET.parse(f)
        except ET.ParseError as e:
            print(f"unreadable result file {f}: {e}")
            failed += 1
            continue
        for case in tree.iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                failed += 1
                print(f"FAILED: {f.parent.name}/{f.name}: {case.get('classname')}.{case.get('name')}")
                print_reason(case)
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
    if passed + failed == 0:
        print("no test results found: nothing ran")
        failed = 1
    print(f"{len(files)} result files")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else ".build/ws/build/test_results"))
