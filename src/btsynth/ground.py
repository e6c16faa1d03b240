"""The ground task (DESIGN §3): atoms numbered, world states as integer bitsets.

Bit i of a state is atom `task.atoms[i]`. Only fluent atoms (changed by some skill or
disturbance, and reachable) get a bit; static atoms are folded: `task.static_true` holds the
ones that are always true, every other atom is always false.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from btsynth.spec.model import Atom, Spec


def _applicable(pre_pos: int, pre_neg: int, state: int) -> bool:
    return state & pre_pos == pre_pos and not state & pre_neg


@dataclass(frozen=True)
class GroundOutcome:
    """One declared failure outcome of a ground skill (FAILURE, with these effects)."""

    name: str
    add: int
    delete: int
    probability: float | None = None

    def apply(self, state: int) -> int:
        return (state & ~self.delete) | self.add


@dataclass(frozen=True)
class GroundSkill:
    skill: str  # the lifted skill's name
    args: tuple[str, ...]
    pre_pos: int
    pre_neg: int
    add: int
    delete: int
    duration: int = 1
    cost: float = 1.0
    failures: tuple[GroundOutcome, ...] = ()

    @property
    def name(self) -> str:
        return f"{self.skill}({', '.join(self.args)})" if self.args else self.skill

    def applicable(self, state: int) -> bool:
        return _applicable(self.pre_pos, self.pre_neg, state)

    def apply(self, state: int) -> int:
        return (state & ~self.delete) | self.add


@dataclass(frozen=True)
class GroundDisturbance:
    name: str  # the lifted disturbance's name
    args: tuple[str, ...]
    pre_pos: int
    pre_neg: int
    add: int
    delete: int
    probability: float | None = None

    @property
    def label(self) -> str:
        return f"{self.name}({', '.join(self.args)})" if self.args else self.name

    def applicable(self, state: int) -> bool:
        return _applicable(self.pre_pos, self.pre_neg, state)

    def apply(self, state: int) -> int:
        return (state & ~self.delete) | self.add


@dataclass(frozen=True)
class GroundContingency:
    name: str
    when_pos: int
    when_neg: int
    achieve_pos: int
    achieve_neg: int

    def triggered(self, state: int) -> bool:
        return _applicable(self.when_pos, self.when_neg, state)


@dataclass(frozen=True)
class GroundTask:
    spec: Spec
    atoms: tuple[Atom, ...]  # bit i <-> atoms[i]
    static_true: frozenset[Atom]
    initial: int
    goal_pos: int
    goal_neg: int
    skills: tuple[GroundSkill, ...]
    disturbances: tuple[GroundDisturbance, ...] = ()
    contingencies: tuple[GroundContingency, ...] = ()
    goal_impossible: bool = False  # the goal needs a static atom with the wrong value
    index: dict[Atom, int] = field(default=None, compare=False, hash=False)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        if self.index is None:
            object.__setattr__(self, "index", {a: i for i, a in enumerate(self.atoms)})

    def bit(self, atom: Atom) -> int | bool:
        """The atom's bit mask if it is a fluent; else its constant truth value."""
        i = self.index.get(atom)
        if i is not None:
            return 1 << i
        return atom in self.static_true

    def holds(self, atom: Atom, state: int) -> bool:
        b = self.bit(atom)
        return bool(state & b) if b is not True and b is not False else b

    def goal_holds(self, state: int) -> bool:
        return not self.goal_impossible and _applicable(self.goal_pos, self.goal_neg, state)

    def true_atoms(self, state: int) -> tuple[Atom, ...]:
        return tuple(a for i, a in enumerate(self.atoms) if state >> i & 1)

    def describe(self, state: int) -> str:
        return ", ".join(str(a) for a in self.true_atoms(state)) or "(nothing true)"

    def skill(self, name: str, args: tuple[str, ...]) -> GroundSkill | None:
        for s in self.skills:
            if s.skill == name and s.args == args:
                return s
        return None


def ground(spec: Spec) -> GroundTask:
    """Ground a spec: numbered fluent atoms, masks, static folding, relaxed reachability."""
    raise NotImplementedError("grounding is being written")
