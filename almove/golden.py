"""Golden-output tests: ``NAME.golden`` beside ``NAME.al`` holds the exact stdout, stderr and
exit status of ``almove run NAME.al`` run in the program's own directory.

The file reads as::

    == exit 65
    == stdout (1 line)
    hello
    == stderr (3 lines)
    bad.al:2:7: error: ...
    ...

``almove test`` and the pytest suite run every pair; ``--update`` rewrites the files after a
deliberate change.
"""

from __future__ import annotations

import difflib
import io
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from .errors import EXIT_NOINPUT
from .runner import run_program

_HEADER = re.compile(r"^== (stdout|stderr) \((\d+) lines?\)( no final newline)?$")


@dataclass(frozen=True)
class Outcome:
    exit: int
    stdout: str
    stderr: str

    def render(self) -> str:
        parts = [f"== exit {self.exit}\n"]
        for label, text in (("stdout", self.stdout), ("stderr", self.stderr)):
            lines = text.splitlines()
            final = "" if not text or text.endswith("\n") else " no final newline"
            plural = "line" if len(lines) == 1 else "lines"
            parts.append(f"== {label} ({len(lines)} {plural}){final}\n")
            parts.extend(line + "\n" for line in lines)
        return "".join(parts)


def run_for_golden(program: Path) -> Outcome:
    """Run ``program`` as ``almove run NAME.al`` from its own directory, in this process."""
    out, err = io.StringIO(), io.StringIO()
    cwd = os.getcwd()
    os.chdir(program.parent)
    try:
        code = run_program(program.name, out, err)
    finally:
        os.chdir(cwd)
    return Outcome(code, out.getvalue(), err.getvalue())


def golden_path(program: Path) -> Path:
    return program.with_suffix(".golden")


def find_programs(paths: list[str]) -> list[Path]:
    found: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found.extend(sorted(p.rglob("*.al")))
        elif p.exists():
            found.append(p)
        else:
            raise FileNotFoundError(str(p))
    return found


def compare(program: Path) -> tuple[bool, str]:
    """(passed, a unified diff of expected against actual)."""
    actual = run_for_golden(program).render()
    expected = golden_path(program).read_text(encoding="utf-8")
    if actual == expected:
        return True, ""
    diff = difflib.unified_diff(expected.splitlines(keepends=True), actual.splitlines(keepends=True),
                                fromfile=f"{golden_path(program)} (expected)",
                                tofile=f"{program} (actual)")
    return False, "".join(diff)


def run_golden_tests(paths: list[str], *, update: bool, stdout: TextIO, stderr: TextIO) -> int:
    try:
        programs = find_programs(paths)
    except FileNotFoundError as e:
        stderr.write(f"almove: error: no such file or directory: '{e}'\n")
        return EXIT_NOINPUT
    passed = failed = skipped = 0
    for program in programs:
        golden = golden_path(program)
        if update:
            golden.write_text(run_for_golden(program).render(), encoding="utf-8")
            stdout.write(f"updated {golden}\n")
            passed += 1
            continue
        if not golden.exists():
            skipped += 1
            stdout.write(f"SKIP {program}: no golden file (create it with --update)\n")
            continue
        ok, diff = compare(program)
        if ok:
            passed += 1
        else:
            failed += 1
            stdout.write(f"FAIL {program}\n{diff}")
    summary = f"{passed} passed, {failed} failed"
    if skipped:
        summary += f", {skipped} skipped"
    stdout.write(summary + "\n")
    return 1 if failed else 0
