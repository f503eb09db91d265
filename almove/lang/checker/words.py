"""How the checker words its hints: counts of things, and the words a misspelt name may have meant."""

from __future__ import annotations

import difflib

from .. import ast

#: Words a misspelt name may have meant, besides the names in scope.
WORDS = {"print", "abort", "return", "pause", "signal", "wait", "affix", "unfix", "units", "move",
         "open", "close", "center", "procedure", "begin", "end", "cobegin", "coend", "while",
         "until", "step", "then", "else"} | {t.value for t in ast.TypeName}


def counted(n: int, noun: str) -> str:
    """``counted(2, "joint value")`` is ``"2 joint values"``."""
    return f"{n} {noun}" + ("" if n == 1 else "s")


def suggest(name: str, candidates, fallback: str) -> str:
    """``did you mean 'NAME'?`` for the candidate nearest ``name``, else ``fallback``."""
    close = difflib.get_close_matches(name, sorted(candidates), n=1, cutoff=0.75)
    return f"did you mean '{close[0]}'?" if close else fallback
