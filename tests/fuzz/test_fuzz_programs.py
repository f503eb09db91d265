"""Mutated programs never crash almove: `check` and `run` end with 0, 65 or 70 and a diagnostic,
never a Python traceback (docs/errors.md)."""

from __future__ import annotations

import io
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from almove.cli import main

PROGRAMS = sorted((Path(__file__).resolve().parents[2] / "programs").rglob("*.al"))
SOURCES = [p.read_text(encoding="utf-8", errors="replace") for p in PROGRAMS
           if "step_limit" not in p.name]
TOKENS = ["begin", "end", ";", "(", ")", ",", "<-", "=", "*", "/", "+", "-", "^", "|", "cm", "deg",
          "seconds", "frame", "vector", "joints", "move", "barm", "to", "via", "with", "where",
          "duration", "linearly", "circularly", "1e300", "0", "-1", "nan", "pi", "here", "print(",
          "if", "then", "else", "while", "do", "until", "cobegin", "coend", "wait", "signal", "{", "}",
          '"', "--", "arm", "a", "=", "planar2r", "affix", "to", "unfix", "from", "1/0", "stop", "abort"]

FUZZ = settings(max_examples=120, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])


def outcome(tmp_path: Path, source: str, *args: str) -> tuple[int, str]:
    path = tmp_path / "fuzz.al"
    path.write_text(source, encoding="utf-8")
    out, err = io.StringIO(), io.StringIO()
    code = main([*args, str(path), "--max-steps", "20000"] if args[0] == "run" else [*args, str(path)],
                stdout=out, stderr=err)
    return code, err.getvalue()


@st.composite
def mutated(draw) -> str:
    source = draw(st.sampled_from(SOURCES))
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "insert", "duplicate", "swap"]))
        if not source:
            break
        i = draw(st.integers(0, len(source) - 1))
        j = min(len(source), i + draw(st.integers(1, 40)))
        if kind == "delete":
            source = source[:i] + source[j:]
        elif kind == "insert":
            source = source[:i] + " " + draw(st.sampled_from(TOKENS)) + " " + source[i:]
        elif kind == "duplicate":
            source = source[:j] + source[i:j] + source[j:]
        else:
            k = draw(st.integers(0, len(source) - 1))
            source = source[:i] + source[k:k + (j - i)] + source[j:]
    return source


@FUZZ
@given(source=mutated())
def test_mutated_programs_end_cleanly(tmp_path_factory, source):
    tmp = tmp_path_factory.mktemp("fuzz")
    for command in ("check", "run"):
        code, err = outcome(tmp, source, command)
        assert code in (0, 65, 70), (command, code, err)
        assert "Traceback" not in err
        if code:
            assert ": error: " in err
