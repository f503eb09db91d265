"""Static checks: names, scopes, types and dimensions, before anything runs.

:class:`Checker` walks a parsed program in text order with ALGOL block scopes, gives every
expression a static type (:mod:`almove.lang.types`) and returns the program with
:class:`~almove.lang.ast.Coerce` nodes where a bare number takes the unit of a ``units``
statement. Every problem is a :class:`~almove.errors.StaticError` with the span of the
offending text; nothing runs until the whole program passes.

The dimension rule (docs/language.md, section 3 "Values, types and dimensions"): a scalar or
vector declared with a dimension word has that dimension; one declared without takes the
dimension of the first value assigned to it in the program text, and every later assignment
must agree.

One room per job, each a part of :class:`Checker`: :mod:`.scope` (symbols, scopes, declaring
and looking up names), :mod:`.statements`, :mod:`.moves` (the move statement and its clauses),
:mod:`.arm_decls` (arm declarations, read by :mod:`almove.lang.arms`, and values per joint),
:mod:`.dimensions`, :mod:`.expressions` and :mod:`.builtins`; :mod:`.words` words the hints.
"""

from __future__ import annotations

import copy
from dataclasses import replace
from pathlib import Path

from ...errors import Span
from .. import ast
from ..arms import ModelCatalog
from .arm_decls import ArmDeclarations
from .builtins import Builtins
from .dimensions import Dimensions
from .expressions import Expressions
from .moves import MoveClauses
from .scope import Context, Names, Scope, prelude_scope
from .statements import Statements

__all__ = ["Checker"]


class Checker(Statements, MoveClauses, ArmDeclarations, Expressions, Builtins, Dimensions, Names):
    """Checks programs against one persistent global scope (a session's: the REPL's inputs
    see the declarations of earlier ones)."""

    def __init__(self, models: ModelCatalog | None = None, default_robot: str | None = None) -> None:
        """``models`` describes arm models; without it, programs cannot use arms.
        ``default_robot`` is the model of ``barm`` when a program declares no arm."""
        self.models = models
        default = models.describe(default_robot) if models is not None and default_robot else None
        self.globals = Scope(parent=prelude_scope(default))
        #: Where relative URDF paths are found: the program's directory.
        self.base_dir = Path(".")
        self.generation = 0
        # The scope of the expression being checked; coercions read the units in force there.
        self._scope = self.globals
        #: The span of the statement or expression being checked (where a nesting too deep to
        #: check is reported).
        self.current: Span | None = None

    def check(self, program: ast.Program, *, commit: bool = True) -> ast.Program:
        """Check ``program`` in the global scope. Its declarations stay in the scope if
        ``commit`` and the check passes; otherwise the scope is left as it was."""
        self.generation += 1
        saved_symbols = {k: copy.copy(v) for k, v in self.globals.symbols.items()}
        saved_units = dict(self.globals.units)
        try:
            body = self._stmts(program.body, self.globals, Context())
        except BaseException:
            self.globals.symbols, self.globals.units = saved_symbols, saved_units
            raise
        if not commit:
            self.globals.symbols, self.globals.units = saved_symbols, saved_units
        return replace(program, body=body)
