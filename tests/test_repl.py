"""The REPL's reading of its input (almove/repl.py, docs/language.md section 9): an input runs
only once its last statement has ended with its ';', commands are read at any prompt, Ctrl-C
drops a half-typed input, and piped input ends with the status of the last error."""

from __future__ import annotations

import builtins
import io

import pytest

from almove import repl as repl_module
from almove.lang.parser import needs_more
from almove.repl import Repl, run_repl


@pytest.mark.parametrize("source, more", [
    ("move barm to here + 5*zhat*cm\n", True),  # 'linearly' or 'with' could follow
    ("move barm to here + 5*zhat*cm\nlinearly;\n", False),
    ("print(1)", True),  # a statement ends with its ';'
    ("print(1);", False),
    ("print(1); -- a comment", False),
    ("print(1", True),
    ("{ a comment not yet closed", True),
    ("begin print(1);", True),
    ("begin print(1); end", False),  # a block runs at its 'end'
    ('begin "b" print(1); end "b"', False),
    ("cobegin move barm to here; coend", False),
    ("procedure p; begin end", False),
    ("if true then begin print(1); end", True),  # an 'else' could follow
    ("if true then print(1)\nelse print(2);", False),
    ("do begin end", True),  # an 'until' must follow
    ("", False), ("  { only a comment }  ", False),
    ("print(1));", False),  # a syntax error: running it reports it
])
def test_needs_more(source, more):
    assert needs_more(source) is more


def _repl() -> tuple[Repl, io.StringIO, io.StringIO]:
    out, err = io.StringIO(), io.StringIO()
    return Repl(out, err, max_steps=5000, robot="puma560"), out, err


def _feed(repl: Repl, *lines: str) -> None:
    for line in lines:
        assert repl.feed(line + "\n")


def test_a_line_without_its_semicolon_waits_for_the_rest_of_the_statement():
    repl, out, err = _repl()
    _feed(repl, "move barm to here + 5*zhat*cm")
    assert out.getvalue() == "" and repl.pending  # nothing ran: 'linearly' may follow
    _feed(repl, "linearly;")
    assert out.getvalue().startswith("move barm (line 1): cartesian space")  # one straight-line move
    assert err.getvalue() == "" and not repl.pending


def test_an_if_line_then_an_else_line_is_one_statement():
    repl, out, err = _repl()
    _feed(repl, "if false then print(1)", "else print(2);")
    assert (out.getvalue(), err.getvalue()) == ("2\n", "")  # no hint about a ';' that is not there


def test_save_writes_whole_inputs_never_a_half_typed_one(tmp_path):
    repl, out, err = _repl()
    saved = tmp_path / "s.al"
    _feed(repl, "move barm to here + 5*zhat*cm", "linearly;", 'print("half', f":save {saved}")
    assert saved.read_text() == "move barm to here + 5*zhat*cm\nlinearly;\n"
    assert repl.pending == ['print("half\n']  # the command left the half-typed input as it was


def test_commands_are_read_at_any_prompt():
    repl, out, err = _repl()
    _feed(repl, "print(1 +", ":where")
    assert "time 0 s" in out.getvalue() and repl.pending == ["print(1 +\n"]
    _feed(repl, "2);")
    assert out.getvalue().endswith("3\n")
    _feed(repl, "print(", ":reset")
    assert not repl.pending  # a new session forgets the half-typed input too
    _feed(repl, "print(")
    assert repl.feed(":quit\n") is False and not repl.pending
    assert err.getvalue() == ""


def test_quit_in_the_middle_of_an_input_leaves_without_running_it():
    out, err = io.StringIO(), io.StringIO()
    status = run_repl(io.StringIO('print("a");\nprint("b"\n:quit\nprint("c");\n'), out, err, max_steps=5000)
    assert (status, out.getvalue(), err.getvalue()) == (0, "a\n", "")


def test_colon_equals_at_the_start_of_a_line_is_an_assignment():
    repl, out, err = _repl()
    _feed(repl, "scalar s; s", ":= 4;", "print(s);")
    assert (out.getvalue(), err.getvalue()) == ("4\n", "")


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_ctrl_c_at_a_prompt_drops_the_half_typed_input(monkeypatch):
    typed = iter(["move barm to here + 5*zhat*cm", KeyboardInterrupt, 'print("fresh");', EOFError])
    prompts: list[str] = []

    def fake_input(prompt: str) -> str:
        prompts.append(prompt)
        line = next(typed)
        if isinstance(line, type):
            raise line
        return line

    monkeypatch.setattr(builtins, "input", fake_input)
    monkeypatch.setattr(repl_module, "_readline", lambda repl: None)
    out, err = _Terminal(), io.StringIO()
    assert run_repl(_Terminal(), out, err, max_steps=5000) == 0
    assert prompts == ["al> ", "... ", "al> ", "al> "]  # a fresh prompt after Ctrl-C
    assert out.getvalue() == repl_module.BANNER + "\n" + "fresh\n" + "\n"  # no move ran
    assert err.getvalue() == ""


@pytest.mark.parametrize("script, status", [
    ("print(1);\n:load {dir}/missing.al\nprint(2);\n", 66),  # a file that cannot be read
    ("print(1);\n:save {dir}/no/such/dir/x.al\n", 73),  # a file that cannot be written
    (":save\n", 2), (":load\n", 2), (":frobnicate\n", 2),  # a command used wrongly
    (":load {dir}/latin1.al\n", 65),  # not UTF-8 text
    ("print(1/0);\n:save {dir}/ok.al\n", 70),  # the last error, even when a command follows
    (":load {dir}/missing.al\nprint(nosuch);\n", 65),
    (":save {dir}/ok.al\n:load {dir}/ok.al\n", 0),
])
def test_piped_input_exits_with_the_status_of_the_last_error(script, status, tmp_path):
    (tmp_path / "latin1.al").write_bytes(b'print("caf\xe9");\n')
    out, err = io.StringIO(), io.StringIO()
    assert run_repl(io.StringIO(script.format(dir=tmp_path)), out, err, max_steps=5000) == status
    assert "Traceback" not in err.getvalue()
