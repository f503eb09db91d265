"""Source text -> :class:`~almove.lang.ast.Program`.

The grammar is ``grammar/al.lark`` (shipped inside the package as ``almove/grammar/al.lark``),
loaded once with Lark's LALR parser. No Lark type leaves this module: syntax errors become
:class:`~almove.errors.ParseError` with a span and, for common mistakes, a hint.
"""

from __future__ import annotations

import difflib
import functools
import math
import sys
from pathlib import Path

import lark
from lark import Token, v_args
from lark.visitors import Transformer_NonRecursive

from ..errors import ParseError, SourceEncodingError, Span
from . import ast

_PACKAGE_DIR = Path(__file__).resolve().parent.parent


def grammar_path() -> Path:
    """Where ``al.lark`` is: inside the installed package, else in the checkout's ``grammar/``."""
    for candidate in (_PACKAGE_DIR / "grammar" / "al.lark", _PACKAGE_DIR.parent / "grammar" / "al.lark"):
        if candidate.is_file():
            return candidate
    raise FileNotFoundError("grammar/al.lark is missing from the almove installation")


@functools.cache
def _lark() -> lark.Lark:
    return lark.Lark.open(str(grammar_path()), parser="lalr", propagate_positions=True,
                          maybe_placeholders=True, lexer="basic", cache=True)


def decode_source(data: bytes) -> str:
    """Program bytes -> text; anything that is not UTF-8 text is a static error."""
    if b"\x00" in data:
        offset = data.index(b"\x00")
        raise SourceEncodingError("this is a binary file, not a program (it contains NUL bytes)",
                                  _offset_span(data, offset))
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SourceEncodingError(f"the file is not valid UTF-8 text (byte 0x{data[e.start]:02x})",
                                  _offset_span(data, e.start),
                                  hint="save the program as UTF-8") from None
    return text.removeprefix("\ufeff")


def _offset_span(data: bytes, offset: int) -> Span:
    line = data.count(b"\n", 0, offset) + 1
    column = offset - (data.rfind(b"\n", 0, offset) + 1) + 1
    return Span(line, column, line, column + 1, offset, offset + 1)


def parse(source: str) -> ast.Program:
    """Parse a whole program (or one REPL input)."""
    try:
        tree = _lark().parse(source)
    except lark.exceptions.UnexpectedInput as e:
        raise _syntax_error(e, source) from None
    try:
        return _ToAst().transform(tree)
    except lark.exceptions.VisitError as e:
        if isinstance(e.orig_exc, ParseError):  # raised by a rule below, with its span
            raise e.orig_exc from None
        raise


def is_incomplete(source: str) -> bool:
    """True if ``source`` is a prefix of a program: it ends in the middle of a statement, a
    block, a comment or a string (the REPL then asks for another line)."""
    try:
        parse(source)
    except ParseError as e:
        return e.at_end
    return False


def needs_more(source: str) -> bool:
    """True if the REPL should read another line before it runs ``source``: the text is a
    prefix of a program (:func:`is_incomplete`), or it parses but its last statement has not
    ended. A statement ends with its ``;``; a block also at its ``end`` (``coend``, or the label
    after ``end``) when nothing but ``;`` could follow: after ``if c then begin ... end`` an
    ``else`` could, after ``do begin ... end`` an ``until``. Text with no statement in it (blank,
    comments) or with a syntax error needs no more: running it shows nothing, or the error."""
    try:
        parse(source)
    except ParseError as e:
        return e.at_end
    tokens = list(_lark().lex(source))
    if not tokens or tokens[-1].type == "SEMICOLON":
        return False
    last = tokens[-2] if tokens[-1].type == "STRING" and len(tokens) > 1 else tokens[-1]
    if last.type not in ("END", "COEND"):
        return True
    interactive = _lark().parse_interactive(source)
    interactive.exhaust_lexer()
    return not interactive.accepts() <= {"SEMICOLON", "STRING", "$END"}


# --- errors --------------------------------------------------------------------------------

_TERMINAL_WORDS = {"NAME": "a name", "NUMBER": "a number", "STRING": "a string", "TYPE": "a type",
                   "ARM_WORD": "'arm'", "HERE": "'here'", "TRUE": "'true'", "FALSE": "'false'"}


def _describe_terminal(name: str) -> str:
    if name in _TERMINAL_WORDS:
        return _TERMINAL_WORDS[name]
    if name == "$END":
        return "the end of the program"
    for term in _lark().terminals:
        if term.name == name:
            return f"'{term.pattern.value}'"
    return name.lower()


def _syntax_error(e: lark.exceptions.UnexpectedInput, source: str) -> ParseError:
    pos = getattr(e, "pos_in_stream", None) or 0
    line, column = getattr(e, "line", 1) or 1, getattr(e, "column", 1) or 1
    hint = None
    at_end = False
    if isinstance(e, lark.exceptions.UnexpectedCharacters):
        char = source[pos] if pos < len(source) else ""
        span = Span(line, column, line, column + 1, pos, pos + 1)
        if char == "{":
            at_end = True
            return _error("this comment is never closed: '{' needs a matching '}'", span, hint, at_end)
        if char == '"':
            rest = source[pos + 1:]
            at_end = '"' not in rest
            return _error("this string is never closed (strings end on the line they start)",
                          span, 'add the closing "', at_end)
        return _error(f"unexpected character {char!r}", span, None, False)
    if isinstance(e, lark.exceptions.UnexpectedToken):
        token = e.token
        expected = sorted({_describe_terminal(t) for t in e.expected})
        if token.type == "$END":
            at_end = True
            end = len(source.rstrip())
            last_line = source.count("\n", 0, end) + 1
            col = end - (source.rfind("\n", 0, end) + 1) + 1
            span = Span(last_line, col, last_line, col + 1, end, end)
            message = "the program ends in the middle of a statement"
            if len(expected) <= 6:
                message += f" (expected {_join(expected)})"
            return _error(message, span, "is a ';', an 'end' or a closing parenthesis missing?", at_end)
        span = _token_span(token)
        text = str(token)
        if token.type == "ELSE":
            hint = "a ';' before 'else' ends the if statement: remove it"
        elif text == "=" and any(t in e.expected for t in _assign_terminals()):
            hint = "assignment is written '<-' (or ':=' or '←'); '=' compares"
        elif token.type == "NAME" and source[:token.start_pos].rstrip(" \t")[-1:].isdigit():
            hint = f"is a '*' missing? A number takes a unit by multiplication: `2*{text}`"
        elif text == "<-":
            hint = "'<-' assigns; to compare with a negative number write '< -'"
        elif token.type == "NAME" and (word := _near_keyword(text, e.expected)):
            hint = f"did you mean '{word}'?"
        elif token.type in ("TYPE", "ARM_WORD") and _in_parameters(source[:token.start_pos]):
            hint = "parameter groups are separated by ';', as in `procedure go(arm a; frame f)`"
        elif token.type in ("NAME", "TYPE", "NUMBER", "STRING") or text.isalpha():
            hint = "is a ';' missing before it?" if e.expected & {"SEMICOLON"} else None
        message = f"unexpected {_describe_token(token)}"
        if len(expected) <= 8:
            message += f"; expected {_join(expected)}"
        return _error(message, span, hint, False)
    return _error(str(e), Span(line, column, line, column + 1, pos, pos + 1), None, False)


def _near_keyword(text: str, expected) -> str | None:
    """The keyword that may come here nearest the name ``text`` (``linear``: ``linearly``)."""
    words = {term.pattern.value for term in _lark().terminals if term.name in expected
             and isinstance(term.pattern, lark.lexer.PatternStr) and term.pattern.value.isalpha()}
    close = difflib.get_close_matches(text.lower(), sorted(words), n=1, cutoff=0.75)
    return close[0] if close else None


def _in_parameters(before: str) -> bool:
    """Whether ``before`` (the text before a token) ends inside a procedure's parameter list
    after a ','."""
    head, word, params = before.lower().rpartition("procedure")
    return bool(word) and "(" in params and ")" not in params and params.rstrip().endswith(",")


@functools.cache
def _assign_terminals() -> frozenset[str]:
    return frozenset(t.name for t in _lark().terminals if t.pattern.value in ("<-", ":=", "←"))


def _describe_token(token: Token) -> str:
    if token.type == "NAME":
        return f"name '{token}'"
    if token.type == "NUMBER":
        return f"number {token}"
    if token.type == "STRING":
        return f"string {token}"
    return f"'{token}'"


def _join(items: list[str]) -> str:
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " or " + items[-1]


def _error(message: str, span: Span, hint: str | None, at_end: bool) -> ParseError:
    error = ParseError(message, span, hint)
    error.at_end = at_end
    return error


ParseError.at_end = False  # type: ignore[attr-defined]


# --- tree -> AST ---------------------------------------------------------------------------


def _token_span(token: Token) -> Span:
    return Span(token.line, token.column, token.end_line, token.end_column, token.start_pos,
                token.end_pos)


def _meta_span(meta) -> Span | None:
    if getattr(meta, "empty", True):
        return None
    return Span(meta.line, meta.column, meta.end_line, meta.end_column, meta.start_pos, meta.end_pos)


def _shortened(text: str, width: int = 24) -> str:
    return text if len(text) <= width else text[:width // 2] + "..." + text[-(width // 2):]


def _ident(token: Token) -> ast.Ident:
    return ast.Ident(str(token).lower(), span=_token_span(token))


def _type(token: Token) -> ast.TypeName:
    return ast.TypeName(str(token).lower())


def _unquote(token: Token) -> str:
    return str(token)[1:-1]


_BINARY = {op.value: op for op in ast.BinaryOp}
_COMPARE = {"=": ast.CompareOp.EQ, "<>": ast.CompareOp.NE, "≠": ast.CompareOp.NE,
            "<": ast.CompareOp.LT, "<=": ast.CompareOp.LE, "≤": ast.CompareOp.LE,
            ">": ast.CompareOp.GT, ">=": ast.CompareOp.GE, "≥": ast.CompareOp.GE}
_RELATION = {"=": ast.Relation.EQ, "<=": ast.Relation.LE, "≤": ast.Relation.LE,
             ">=": ast.Relation.GE, "≥": ast.Relation.GE}


@v_args(meta=True)
class _ToAst(Transformer_NonRecursive):
    """Builds AST nodes bottom-up; each method gets the rule's meta and its children."""

    # -- program and statement lists
    def start(self, meta, children):
        return ast.Program(children[0], span=_meta_span(meta))

    def stmt_list(self, meta, children):
        return tuple(c for c in children if c is not None)

    # -- statements
    def decl(self, meta, c):
        dim, type_token, *names = c
        return ast.Decl(_type(type_token), tuple(_ident(n) for n in names),
                        _ident(dim) if dim is not None else None, span=_meta_span(meta))

    def assign(self, meta, c):
        return ast.Assign(_ident(c[0]), c[2], span=_meta_span(meta))

    def assign_op(self, meta, c):
        return None

    def call_stmt(self, meta, c):
        args = c[1] if len(c) > 1 else None
        return ast.CallStmt(_ident(c[0]), args or (), span=_meta_span(meta))

    def print_stmt(self, meta, c):
        return ast.Print(c[0] or (), span=_meta_span(meta))

    def abort_stmt(self, meta, c):
        return ast.Abort(c[0] or (), span=_meta_span(meta))

    def return_stmt(self, meta, c):
        return ast.Return(c[0], span=_meta_span(meta))

    def units_stmt(self, meta, c):
        return ast.Units(tuple(_ident(n) for n in c), span=_meta_span(meta))

    def pause_stmt(self, meta, c):
        return ast.Pause(c[0], span=_meta_span(meta))

    def signal_stmt(self, meta, c):
        return ast.Signal(_ident(c[0]), span=_meta_span(meta))

    def wait_stmt(self, meta, c):
        return ast.Wait(_ident(c[0]), span=_meta_span(meta))

    def stop_stmt(self, meta, c):
        return ast.Stop(span=_meta_span(meta))

    def rigidity(self, meta, c):
        return str(c[0]).lower() == "rigidly"

    def affix_stmt(self, meta, c):
        part, base, at, rigid = c
        return ast.Affix(part, base, at, bool(rigid), span=_meta_span(meta))

    def unfix_stmt(self, meta, c):
        return ast.Unfix(c[0], c[1], span=_meta_span(meta))

    def arm_decl(self, meta, c):
        _, name, model, *rest = c
        at, start = rest[-2], rest[-1]
        args = tuple(a for a in rest[:-2] if a is not None)
        return ast.ArmDecl(_ident(name), _ident(model), args, at, start, span=_meta_span(meta))

    def keyword_arg(self, meta, c):
        return ast.ModelArg(_ident(c[0]), c[1], span=_meta_span(meta))

    def string_arg(self, meta, c):
        return ast.ModelArg(None, ast.String(_unquote(c[0]), span=_token_span(c[0])),
                            span=_meta_span(meta))

    def move_stmt(self, meta, c):
        mover, target, via, *clauses = c
        return ast.Move(mover, target, via or (), tuple(clauses), span=_meta_span(meta))

    def mover(self, meta, c):
        token = c[0]
        if token.type == "ARM_WORD":
            return ast.Ident("barm", span=_token_span(token))
        return _ident(token)

    def via(self, meta, c):
        return tuple(c)

    def via_point(self, meta, c):
        return ast.ViaPoint(c[0], tuple(c[1:]), span=_meta_span(meta))

    def where_item(self, meta, c):
        return ast.WhereItem(_ident(c[0]), c[1], c[2], span=_meta_span(meta))

    def relop(self, meta, c):
        return _RELATION[str(c[0])]

    def with_clause(self, meta, c):
        return ast.WithClause(_ident(c[0]), c[1], c[2], span=_meta_span(meta))

    def linearly_clause(self, meta, c):
        return ast.FlagClause(ast.Flag.LINEARLY, span=_meta_span(meta))

    def circularly_clause(self, meta, c):
        return ast.FlagClause(ast.Flag.CIRCULARLY, span=_meta_span(meta))

    def directly_clause(self, meta, c):
        return ast.FlagClause(ast.Flag.DIRECTLY, span=_meta_span(meta))

    def monitor_clause(self, meta, c):
        return ast.Monitor(c[0], c[1], span=_meta_span(meta))

    def open_stmt(self, meta, c):
        return ast.Open(c[0], c[1], span=_meta_span(meta))

    def close_stmt(self, meta, c):
        return ast.Close(c[0], c[1], span=_meta_span(meta))

    def center_stmt(self, meta, c):
        return ast.Center(c[0], span=_meta_span(meta))

    def if_stmt(self, meta, c):
        return ast.If(c[0], c[1], c[2], span=_meta_span(meta))

    def while_stmt(self, meta, c):
        return ast.While(c[0], c[1], span=_meta_span(meta))

    def do_stmt(self, meta, c):
        return ast.DoUntil(c[0], c[1], span=_meta_span(meta))

    def for_stmt(self, meta, c):
        var, _, start, step, until, body = c
        return ast.For(_ident(var), start, step, until, body, span=_meta_span(meta))

    def block(self, meta, c):
        label, body, end_label = c
        return ast.Block(body, _unquote(label) if label else None,
                         _unquote(end_label) if end_label else None, span=_meta_span(meta))

    def cobegin(self, meta, c):
        return ast.Cobegin(c[0], span=_meta_span(meta))

    def proc_decl(self, meta, c):
        dim, result_type, name, *rest = c
        body = rest[-1]
        groups = [g for g in rest[:-1] if g is not None]
        params = tuple(p for g in groups for p in g)
        result = None
        if result_type is not None:
            result = ast.ResultType(_type(result_type), _ident(dim) if dim is not None else None,
                                    span=_token_span(result_type))
        return ast.ProcDecl(_ident(name), params, body, result, span=_meta_span(meta))

    def param_group(self, meta, c):
        dim, type_token, *names = c
        return [ast.Param(_ident(n), _type(type_token), _ident(dim) if dim is not None else None,
                          span=_token_span(n)) for n in names]

    def arm_param_group(self, meta, c):
        _, *names = c
        return [ast.Param(_ident(n), ast.TypeName.ARM, span=_token_span(n)) for n in names]

    # -- expressions
    def number(self, meta, c):
        value = float(c[0])
        if not math.isfinite(value):
            raise ParseError(f"the number {_shortened(str(c[0]))} is too large: the largest is about "
                             f"{sys.float_info.max:.3g}", _meta_span(meta),
                             hint="numbers are double-precision floats: is the exponent right?")
        return ast.Number(value, span=_meta_span(meta))

    def string(self, meta, c):
        return ast.String(_unquote(c[0]), span=_meta_span(meta))

    def name(self, meta, c):
        return ast.Name(str(c[0]).lower(), span=_meta_span(meta))

    def arm_word(self, meta, c):
        return ast.Name("barm", span=_meta_span(meta))

    def here(self, meta, c):
        return ast.Here(span=_meta_span(meta))

    def true(self, meta, c):
        return ast.Boolean(True, span=_meta_span(meta))

    def false(self, meta, c):
        return ast.Boolean(False, span=_meta_span(meta))

    def call(self, meta, c):
        return ast.Call(_ident(c[0]), c[1] or (), span=_meta_span(meta))

    def construct(self, meta, c):
        return ast.Construct(_type(c[0]), c[1] or (), span=_meta_span(meta))

    def args(self, meta, c):
        return tuple(c)

    def index(self, meta, c):
        return ast.Index(c[0], c[1], span=_meta_span(meta))

    def magnitude(self, meta, c):
        return ast.Magnitude(c[0], span=_meta_span(meta))

    def negate(self, meta, c):
        return ast.Negate(c[0], span=_meta_span(meta))

    def plus(self, meta, c):
        return c[0]

    def power(self, meta, c):
        return ast.Power(c[0], c[1], span=_meta_span(meta))

    def binary(self, meta, c):
        return ast.Binary(c[1], c[0], c[2], span=_meta_span(meta))

    def add_op(self, meta, c):
        return _BINARY[str(c[0])]

    mul_op = add_op

    def compare(self, meta, c):
        return ast.Compare(c[1], c[0], c[2], span=_meta_span(meta))

    def cmp_op(self, meta, c):
        return _COMPARE[str(c[0])]

    def wrt(self, meta, c):
        return ast.Wrt(c[0], c[1], span=_meta_span(meta))

    def or_op(self, meta, c):
        return ast.Logic(ast.LogicOp.OR, c[0], c[1], span=_meta_span(meta))

    def and_op(self, meta, c):
        return ast.Logic(ast.LogicOp.AND, c[0], c[1], span=_meta_span(meta))

    def not_op(self, meta, c):
        return ast.Not(c[0], span=_meta_span(meta))

