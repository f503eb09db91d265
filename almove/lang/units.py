"""The units a program is written in, for output that shows its numbers (``--plot``).

A ``units`` statement holds to the end of its block (docs/language.md section 4), so a program
may name several. The program's units are those of its outermost ``units`` statement for each
dimension: the least nested one, the first in the source among equally nested ones.
"""

from __future__ import annotations

import dataclasses
import functools
import typing
from collections import deque

from ..values.dimension import ANGLE, LENGTH
from ..values.units import UNIT_WORDS
from . import ast

#: The units of a program that names none: SI.
SI_UNITS = {"length": "m", "angle": "rad"}

_KEYS = {LENGTH: "length", ANGLE: "angle"}
#: Nodes with no statement inside: expressions and names are not searched.
_LEAVES = typing.get_args(ast.Expr) + (ast.Ident,)


def program_units(program: ast.Program) -> dict[str, str]:
    """``{"length": WORD, "angle": WORD}``: the unit words of the program's outermost ``units``
    statement for lengths and for angles (a checked program's words are unit words of these
    dimensions), ``"m"`` and ``"rad"`` where it names none. Breadth first and without recursion,
    so that no nesting depth is too deep; expressions, which hold no statements, are skipped."""
    found: dict[str, str] = {}
    queue: deque = deque([program])
    while queue and len(found) < len(_KEYS):
        node = queue.popleft()
        if isinstance(node, ast.Units):
            here: dict[str, str] = {}
            for unit in node.units:  # within one statement a later word replaces an earlier one
                entry = UNIT_WORDS.get(unit.name)
                if entry is not None and entry[1] in _KEYS:
                    here[_KEYS[entry[1]]] = unit.name
            for key, word in here.items():
                found.setdefault(key, word)
            continue
        for name in _fields(type(node)):
            values = [getattr(node, name)]
            while values:  # the field's nodes, in source order, through nested tuples
                value = values.pop()
                if isinstance(value, (tuple, list)):
                    values.extend(reversed(value))
                elif _fields(type(value)):
                    queue.append(value)
    return {**SI_UNITS, **found}


@functools.cache
def _fields(cls: type) -> tuple[str, ...]:
    """The fields to search in a node of class ``cls``: none for what is not a syntax-tree node
    or cannot hold a statement."""
    if cls.__module__ != ast.__name__ or not dataclasses.is_dataclass(cls) or issubclass(cls, _LEAVES):
        return ()
    return tuple(f.name for f in dataclasses.fields(cls))
