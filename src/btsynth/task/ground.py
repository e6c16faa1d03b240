"""The ground task (docs/design.md §3): atoms numbered, world states as integer bitsets.

Bit i of a state is atom `task.atoms[i]`. Only fluent atoms (changed by some skill or
disturbance, and reachable) get a bit; static atoms are folded: `task.static_true` holds the
ones that are always true, every other atom is always false.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import NamedTuple

from btsynth.domain.instantiate import (
    GroundEffects,
    Instance,
    instantiate_disturbances,
    instantiate_skills,
)
from btsynth.domain.model import EQUALITY, Atom, Spec
from btsynth.errors import InputError


def _applicable(pre_pos: int, pre_neg: int, state: int) -> bool:
    return state & pre_pos == pre_pos and not state & pre_neg


class GroundOutcome(NamedTuple):
    """One declared failure outcome of a ground skill (FAILURE, with these effects)."""

    name: str
    add: int
    delete: int
    probability: float | None = None

    def apply(self, state: int) -> int:
        return (state & ~self.delete) | self.add


class GroundSkill(NamedTuple):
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


class GroundDisturbance(NamedTuple):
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


class GroundContingency(NamedTuple):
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
    index: dict[Atom, int] = field(init=False, compare=False, hash=False)  # atom -> bit number
    # counts along the way, for summaries: ("instantiated_skills", n), ("candidate_atoms", n), ...
    stats: tuple[tuple[str, int], ...] = ()

    def __post_init__(self) -> None:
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

    def literals_mask(self, literals) -> tuple[int, int] | None:
        """(pos_mask, neg_mask) of ground literals over the fluent bits: the state satisfies
        them iff `state & pos == pos and not state & neg`. Static literals are folded; None
        when one of them is false forever (or a literal contradicts another)."""
        pos = neg = 0
        for literal in literals:
            atom = literal.atom
            if atom.predicate == EQUALITY:
                if (atom.args[0] == atom.args[1]) != literal.positive:
                    return None
                continue
            bit = self.bit(atom)
            if isinstance(bit, bool):
                if bit != literal.positive:
                    return None
            elif literal.positive:
                pos |= bit
            else:
                neg |= bit
        if pos & neg:
            return None
        return pos, neg

    def stat(self, key: str, default: int = 0) -> int:
        return dict(self.stats).get(key, default)

    def skill(self, name: str, args: tuple[str, ...]) -> GroundSkill | None:
        for s in self.skills:
            if s.skill == name and s.args == args:
                return s
        return None


def ground(spec: Spec, deadline: float | None = None) -> GroundTask:
    """Ground a spec: numbered fluent atoms, masks, static folding, relaxed reachability.

    1. instantiate every skill and disturbance over the typed objects, deciding equality
       and static-predicate preconditions on the way (`btsynth.domain.instantiate`);
    2. relaxed reachability from the initial state, with skills, their failure outcomes
       and disturbances: which atoms can become true, which can become false, which
       instances can ever apply;
    3. atoms that can be both true and false are the fluents (sorted, one bit each); the
       others are static (true forever: `static_true`; else false forever) and are folded
       out of every mask; instances that can never apply are dropped.

    LimitReached at `deadline` (time.monotonic()) while instantiating.
    """
    _check_lifted_effects(spec)
    skills = instantiate_skills(spec, deadline)
    disturbances = instantiate_disturbances(spec, deadline)
    table = _AtomTable(spec, skills + disturbances)
    reached = _relaxed_reachability(table, skills + disturbances)
    may_be_true, may_be_false = reached.may_be_true, reached.may_be_false
    fluent = may_be_true & may_be_false
    static_true = may_be_true & ~may_be_false
    atoms = tuple(sorted(table.atoms[i] for i in set_bits(fluent)))
    final = {atom: 1 << i for i, atom in enumerate(atoms)}
    remap = _Remap(table, final)
    kept_skills = tuple(_ground_skill(spec, inst, remap)
                        for inst in skills if id(inst) in reached.instances)
    kept_disturbances = tuple(_ground_disturbance(spec, inst, remap)
                              for inst in disturbances if id(inst) in reached.instances)
    task = GroundTask(
        spec=spec, atoms=atoms,
        static_true=frozenset(table.atoms[i] for i in set_bits(static_true)),
        initial=remap.mask(table.initial & fluent), goal_pos=0, goal_neg=0,
        skills=kept_skills, disturbances=kept_disturbances,
        stats=(("candidate_atoms", len(table.atoms)), ("instantiated_skills", len(skills)),
               ("instantiated_disturbances", len(disturbances)),
               ("static_true_atoms", len(set_bits(static_true)))))
    goal = task.literals_mask(spec.goal)
    contingencies = _ground_contingencies(task)
    if goal is None:
        return _replace(task, goal_impossible=True, contingencies=contingencies)
    return _replace(task, goal_pos=goal[0], goal_neg=goal[1], contingencies=contingencies)


def retarget(task: GroundTask, spec: Spec) -> GroundTask:
    """The ground task of `spec`, a spec that differs from `task.spec` in its goal only (a
    task of its task list, `btsynth.domain.tasks.select_task`): atoms, skills and the initial
    state are kept; only the goal masks are computed again."""
    goal = task.literals_mask(spec.goal)
    if goal is None:
        return dataclasses.replace(task, spec=spec, goal_pos=0, goal_neg=0,
                                   goal_impossible=True)
    return dataclasses.replace(task, spec=spec, goal_pos=goal[0], goal_neg=goal[1],
                               goal_impossible=False)


def _replace(task: GroundTask, **changes) -> GroundTask:
    return dataclasses.replace(task, **changes)


def _check_lifted_effects(spec: Spec) -> None:
    for skill in spec.skills:
        for what, effects in [("effects", skill.effects)] + \
                [(f"failure '{f.name}'", f.effects) for f in skill.failures]:
            added = {lit.atom for lit in effects if lit.positive}
            both = sorted(lit.atom for lit in effects if not lit.positive and lit.atom in added)
            if both:
                raise InputError(f"the {what} of skill '{skill.name}' both add and delete"
                                 f" '{both[0]}'", skill.where.file if skill.where else None,
                                 skill.where.line if skill.where else None)


def set_bits(mask: int) -> list[int]:
    """Indices of the set bits of `mask`, ascending."""
    result = []
    while mask:
        low = mask & -mask
        result.append(low.bit_length() - 1)
        mask ^= low
    return result


class _AtomTable:
    """A provisional numbering of every ground atom the task mentions."""

    def __init__(self, spec: Spec, instances: tuple[Instance, ...]):
        found: set[Atom] = set(spec.initial)
        found |= {lit.atom for lit in spec.goal if lit.atom.predicate != EQUALITY}
        for c in spec.contingencies:
            found |= {lit.atom for lit in c.when + c.achieve}
        for inst in instances:
            found.update(inst.pre_pos, inst.pre_neg)
            for effects in (inst.effects,) + inst.failures:
                found.update(effects.add, effects.delete)
        self.atoms: tuple[Atom, ...] = tuple(sorted(found))
        self.index = {atom: i for i, atom in enumerate(self.atoms)}
        self.initial = self.mask(spec.initial)
        self.all = (1 << len(self.atoms)) - 1

    def mask(self, atoms) -> int:
        result = 0
        for atom in atoms:
            result |= 1 << self.index[atom]
        return result


class _Reached(NamedTuple):
    may_be_true: int
    may_be_false: int
    instances: frozenset[int]  # id() of the instances that can apply in some reachable state


def _relaxed_reachability(table: _AtomTable, instances: tuple[Instance, ...]) -> _Reached:
    """Fixpoint of: an instance applies when its positive preconditions may be true and its
    negative ones may be false; its effects (success and every failure) then may happen."""
    ops = [(inst, table.mask(inst.pre_pos), table.mask(inst.pre_neg),
            table.mask(a for e in (inst.effects,) + inst.failures for a in e.add),
            table.mask(a for e in (inst.effects,) + inst.failures for a in e.delete))
           for inst in instances]
    may_true, may_false = table.initial, table.all & ~table.initial
    reached: set[int] = set()
    pending = ops
    changed = True
    while changed:
        changed = False
        waiting = []
        for op in pending:
            inst, pos, neg, add, delete = op
            if may_true & pos == pos and may_false & neg == neg:
                reached.add(id(inst))
                new_true, new_false = may_true | add, may_false | delete
                changed |= new_true != may_true or new_false != may_false
                may_true, may_false = new_true, new_false
            else:
                waiting.append(op)
        pending = waiting
    return _Reached(may_true, may_false, frozenset(reached))


class _Remap:
    """Provisional atom masks -> final fluent masks (static atoms dropped)."""

    def __init__(self, table: _AtomTable, final: dict[Atom, int]):
        self.bit_of = [final.get(atom, 0) for atom in table.atoms]
        self.table = table

    def mask(self, provisional: int) -> int:
        result = 0
        for i in set_bits(provisional):
            result |= self.bit_of[i]
        return result

    def atoms(self, atoms) -> int:
        return self.mask(self.table.mask(atoms))


def _outcome(effects: GroundEffects, remap: _Remap) -> tuple[int, int]:
    return remap.atoms(effects.add), remap.atoms(effects.delete)


def _ground_skill(spec: Spec, inst: Instance, remap: _Remap) -> GroundSkill:
    skill = spec.skills[inst.order]
    add, delete = _outcome(inst.effects, remap)
    failures = tuple(GroundOutcome(mode.name, *_outcome(effects, remap), mode.probability)
                     for mode, effects in zip(skill.failures, inst.failures, strict=True))
    return GroundSkill(skill.name, inst.args, remap.atoms(inst.pre_pos),
                       remap.atoms(inst.pre_neg), add, delete, skill.duration, skill.cost,
                       failures)


def _ground_disturbance(spec: Spec, inst: Instance, remap: _Remap) -> GroundDisturbance:
    disturbance = spec.disturbances[inst.order]
    add, delete = _outcome(inst.effects, remap)
    return GroundDisturbance(disturbance.name, inst.args, remap.atoms(inst.pre_pos),
                             remap.atoms(inst.pre_neg), add, delete, disturbance.probability)


def _ground_contingencies(task: GroundTask) -> tuple[GroundContingency, ...]:
    """Contingencies whose trigger can ever hold; one whose `achieve` is false forever is an
    error (its recovery could never succeed)."""
    result = []
    for c in task.spec.contingencies:
        when = task.literals_mask(c.when)
        if when is None:
            continue  # its trigger is false forever: it never fires
        achieve = task.literals_mask(c.achieve)
        if achieve is None:
            where = c.where
            raise InputError(f"contingency '{c.name}' can never achieve"
                             f" {', '.join(str(lit) for lit in c.achieve)}: no skill makes it"
                             f" hold", where.file if where else None,
                             where.line if where else None)
        result.append(GroundContingency(c.name, when[0], when[1], achieve[0], achieve[1]))
    return tuple(result)
