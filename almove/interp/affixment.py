"""AL's affixment: frames that move together (docs/language.md, section 7 "Affixment").

``affix A to B`` records A's pose relative to B. When B changes, A follows: A = B * rel. A
``rigid`` affixment works both ways: when A changes, B follows (B = A * inv(rel)). When a
non-rigid part is assigned directly, it stays affixed at its new relative pose. A change
spreads along every affixment exactly once, so chains (C on B on A) move as one.

The nodes are cells (:class:`Cell`): variables, and each arm's tool (:class:`ToolNode`, whose value
is the tool frame), so that a part affixed to an arm is one more link of the forest.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..values.operations import compose, inverse
from ..values.quantities import Frame, Trans


class Cell:
    """A variable's storage: one per declaration executed."""

    __slots__ = ("name", "value")

    def __init__(self, name: str, value: object = None):
        self.name = name
        self.value = value

    def __repr__(self) -> str:
        return f"Cell({self.name!r}, {self.value!r})"


class ToolNode(Cell):
    """An arm's tool as a node of the affixment forest, named as the arm: its value is the tool
    frame in the station, set whenever the arm moves; ``arm`` is the arm (any object)."""

    __slots__ = ("arm",)

    def __init__(self, name: str, arm: object):
        super().__init__(name, None)
        self.arm = arm


@dataclass
class Link:
    part: Cell
    base: Cell
    rel: Trans  # the part's pose relative to the base
    rigid: bool


class AffixmentFault(Exception):
    """An affixment that cannot be made or unmade; the interpreter adds the span."""


class Affixments:
    """The affixment graph of one program run."""

    def __init__(self) -> None:
        self._links: list[Link] = []

    def affix(self, part: Cell, base: Cell, at: Trans | None, rigid: bool) -> None:
        if self._link(part, base) is not None:
            self.unfix(part, base)
        if self._connected(base, part):
            raise AffixmentFault(f"'{part.name}' is already carried by '{base.name}' the other way; "
                                 "affixing it again would make a loop")
        for existing in self._links:
            if existing.part is part:
                raise AffixmentFault(f"'{part.name}' is already affixed to '{existing.base.name}'",)
        if base.value is None:
            raise AffixmentFault(f"'{base.name}' has no value yet")
        if at is None:
            if part.value is None:
                raise AffixmentFault(f"'{part.name}' has no value yet; give its pose with 'at'")
            rel = Trans(*compose(inverse(base.value), part.value))
        else:
            rel = at
            part.value = Frame(*compose(base.value, rel))
        self._links.append(Link(part, base, rel, rigid))
        self._spread(part, {part, base}, skip=None)

    def unfix(self, part: Cell, base: Cell) -> None:
        link = self._link(part, base)
        if link is None:
            raise AffixmentFault(f"'{part.name}' is not affixed to '{base.name}'")
        self._links.remove(link)

    def forget(self, cells: list[Cell]) -> None:
        """Drop the affixments of variables whose block has ended."""
        gone = set(cells)
        self._links = [l for l in self._links if l.part not in gone and l.base not in gone]

    def holder(self, part: Cell) -> tuple[Cell, Trans] | None:
        """What ``part`` is affixed to, and its pose relative to that; None if it is free."""
        return next(((l.base, l.rel) for l in self._links if l.part is part), None)

    def carried_by(self, base: Cell) -> list[tuple[Cell, Trans]]:
        """The parts affixed to ``base`` directly, with their poses relative to it."""
        return [(l.part, l.rel) for l in self._links if l.base is base]

    def assign(self, cell: Cell, value: Frame) -> None:
        """Set a frame variable and move everything affixed to it."""
        cell.value = value
        if not self._links:
            return
        for link in self._links:
            if link.part is cell and not link.rigid and link.base.value is not None:
                link.rel = Trans(*compose(inverse(link.base.value), value))
        self._spread(cell, {cell}, skip=None)

    def _spread(self, moved: Cell, done: set[Cell], skip: Link | None) -> None:
        for link in self._links:
            if link is skip:
                continue
            if link.base is moved and link.part not in done:
                link.part.value = Frame(*compose(moved.value, link.rel))
                done.add(link.part)
                self._spread(link.part, done, link)
            elif link.part is moved and link.rigid and link.base not in done:
                link.base.value = Frame(*compose(moved.value, inverse(link.rel)))
                done.add(link.base)
                self._spread(link.base, done, link)

    def _link(self, part: Cell, base: Cell) -> Link | None:
        for link in self._links:
            if link.part is part and link.base is base:
                return link
        return None

    def _connected(self, a: Cell, b: Cell) -> bool:
        """Is ``a`` carried, directly or through others, by ``b``?"""
        frontier, seen = [a], set()
        while frontier:
            cell = frontier.pop()
            if cell is b:
                return True
            seen.add(cell)
            frontier.extend(l.base for l in self._links if l.part is cell and l.base not in seen)
        return False
