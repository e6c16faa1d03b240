"""The lifted skill specification: what a domain file (YAML or PDDL) says, as frozen data.

Every loader (YAML, PDDL, YAML with `pddl:` on top) produces a `Spec`; everything after the
loaders (grounding, unified-planning conversion, XML node catalogue) reads only a `Spec`.
`Where` records the file position of each item so later stages can still report
`file:line: message`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

from btsynth.common import Regime

EQUALITY = "="  # predicate name of the built-in equality literal (PDDL `(= ?x ?y)`)
# An effect argument that stands for every object of the predicate parameter's type:
# `not near(r, _)` deletes near(r, y) for every y (PDDL `(forall (?y - t) (not (near ?r ?y)))`).
ANY = "_"


class Where(NamedTuple):
    file: str
    line: int
    column: int = 0

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"


class Atom(NamedTuple):
    """`predicate(arg, ...)`; args are parameter names (lifted) or object names (ground)."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.predicate
        return f"{self.predicate}({', '.join(self.args)})"


@dataclass(frozen=True)
class Literal:
    atom: Atom
    positive: bool = True
    where: Where | None = field(default=None, compare=False, hash=False)

    def __str__(self) -> str:
        if self.atom.predicate == EQUALITY and not self.positive:
            return f"{self.atom.args[0]} != {self.atom.args[1]}"
        return str(self.atom) if self.positive else f"not {self.atom}"

    @property
    def quantified(self) -> bool:
        """Whether some argument is `_` (every object of the parameter's type)."""
        return ANY in self.atom.args


class Parameter(NamedTuple):
    name: str
    type: str


@dataclass(frozen=True)
class Predicate:
    name: str
    parameters: tuple[Parameter, ...]
    node_id: str  # BehaviorTree.CPP node ID of its condition node
    where: Where | None = field(default=None, compare=False, hash=False)


@dataclass(frozen=True)
class FailureMode:
    """A declared outcome of a skill besides success: the skill returns FAILURE with these
    effects."""

    name: str
    effects: tuple[Literal, ...] = ()
    probability: float | None = None  # for Monte-Carlo simulation; None: use the command line's
    where: Where | None = field(default=None, compare=False, hash=False)


@dataclass(frozen=True)
class Skill:
    name: str
    parameters: tuple[Parameter, ...]
    preconditions: tuple[Literal, ...]
    effects: tuple[Literal, ...]
    node_id: str  # BehaviorTree.CPP node ID of its action node
    duration: int = 1  # ticks in simulation
    cost: float = 1.0  # for cost-ordered synthesis
    failures: tuple[FailureMode, ...] = ()
    where: Where | None = field(default=None, compare=False, hash=False)


@dataclass(frozen=True)
class Disturbance:
    """An external agent's event, applied between ticks when its preconditions hold."""

    name: str
    parameters: tuple[Parameter, ...]
    preconditions: tuple[Literal, ...]
    effects: tuple[Literal, ...]
    probability: float | None = None
    where: Where | None = field(default=None, compare=False, hash=False)


@dataclass(frozen=True)
class Contingency:
    """Method step 4: while `when` holds, `achieve` is pursued before the mission."""

    name: str
    when: tuple[Literal, ...]
    achieve: tuple[Literal, ...]
    where: Where | None = field(default=None, compare=False, hash=False)


class TypeDecl(NamedTuple):
    name: str
    parent: str | None = None


def ancestry(name: str, parents: Mapping[str, str | None]) -> tuple[str, ...]:
    """`name`, its parent, the parent's parent, ... up to a type without a declared parent
    (PDDL's `object` is declared by none). A chain that comes back to a type already on it
    ends with that type a second time: the type tree has a cycle there."""
    chain = [name]
    on_chain = {name}
    while (parent := parents.get(chain[-1])) is not None:
        chain.append(parent)
        if parent in on_chain:
            break
        on_chain.add(parent)
    return tuple(chain)


class ObjectDecl(NamedTuple):
    name: str
    type: str


@dataclass(frozen=True)
class Task:
    """One goal of a domain's task list: `tasks: [{name: ..., goal: [...]}, ...]`."""

    name: str
    goal: tuple[Literal, ...]
    where: Where | None = field(default=None, compare=False, hash=False)


@dataclass(frozen=True)
class Spec:
    domain: str
    source: str  # the file it was read from (the YAML file, or the PDDL problem file)
    types: tuple[TypeDecl, ...]
    objects: tuple[ObjectDecl, ...]  # PDDL constants included
    predicates: tuple[Predicate, ...]
    skills: tuple[Skill, ...]
    initial: tuple[Atom, ...]  # sorted, ground, true atoms (closed world)
    goal: tuple[Literal, ...]  # ground
    contingencies: tuple[Contingency, ...] = ()
    disturbances: tuple[Disturbance, ...] = ()
    verify: Regime | None = None  # the regime the domain asks for
    problem: str = ""  # problem name (PDDL problem name, or the domain name for YAML)
    tasks: tuple[Task, ...] = ()  # further goals over the same world (YAML `tasks:`)

    def predicate(self, name: str) -> Predicate:
        for p in self.predicates:
            if p.name == name:
                return p
        raise KeyError(name)

    def skill(self, name: str) -> Skill:
        for s in self.skills:
            if s.name == name:
                return s
        raise KeyError(name)
