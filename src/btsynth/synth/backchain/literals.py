"""Ground literals as (atom index, truth) pairs, and the tree nodes that stand for them.

The synthesis searches work on bit positions of a `GroundTask`; this module is the one place
that turns those back into the spec's atoms, condition nodes and action nodes.
"""

from __future__ import annotations

from btsynth.bt.nodes import Node, control
from btsynth.common import Failures
from btsynth.domain.model import EQUALITY, Atom, Literal
from btsynth.synth import idioms as build
from btsynth.task.ground import GroundSkill, GroundTask, set_bits

GLit = tuple[int, bool]  # (atom index in task.atoms, value the literal asks for)



def bits(mask: int) -> tuple[int, ...]:
    """The set bit positions of `mask`, lowest first."""
    return tuple(set_bits(mask))


def lit_holds(lit: GLit, state: int) -> bool:
    index, positive = lit
    return bool(state >> index & 1) == positive


def lits_of(pos: int, neg: int) -> tuple[GLit, ...]:
    """The literals of a conjunction given as two masks, ordered by atom index."""
    return tuple(sorted([(i, True) for i in bits(pos)] + [(i, False) for i in bits(neg)]))


def lit_text(task: GroundTask, lit: GLit) -> str:
    atom = str(task.atoms[lit[0]])
    return atom if lit[1] else f"not {atom}"


def conjunction_text(task: GroundTask, lits: tuple[GLit, ...]) -> str:
    return ", ".join(lit_text(task, lit) for lit in lits) or "true"


def makes_true(skill: GroundSkill, lit: GLit) -> bool:
    """Whether the skill's success effect makes the literal true."""
    index, positive = lit
    return bool((skill.add if positive else skill.delete) >> index & 1)


def achievers(task: GroundTask, lit: GLit) -> tuple[int, ...]:
    """Indices of the ground skills that achieve `lit`, cheapest first (ties: task order)."""
    found = [k for k, s in enumerate(task.skills) if makes_true(s, lit)]
    return tuple(sorted(found, key=lambda k: (task.skills[k].cost, k)))


def _ground_atom(atom: Atom, binding: dict[str, str]) -> Atom:
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


def skill_preconditions(task: GroundTask, skill: GroundSkill) -> tuple[GLit, ...]:
    """The ground skill's fluent preconditions, in the order the spec writes them.

    Static preconditions are folded away by grounding and do not appear. Any precondition bit
    the lifted skill does not explain (it should not happen) is appended in atom order, so the
    result always covers the skill's whole precondition.
    """
    ordered: list[GLit] = []
    try:
        lifted = task.spec.skill(skill.skill)
    except KeyError:
        lifted = None
    if lifted is not None and len(lifted.parameters) == len(skill.args):
        binding = {p.name: a for p, a in zip(lifted.parameters, skill.args, strict=True)}
        for lit in lifted.preconditions:
            if lit.atom.predicate == EQUALITY:
                continue
            index = task.index.get(_ground_atom(lit.atom, binding))
            if index is None:
                continue
            glit = (index, lit.positive)
            mask = skill.pre_pos if lit.positive else skill.pre_neg
            if mask >> index & 1 and glit not in ordered:
                ordered.append(glit)
    for glit in lits_of(skill.pre_pos, skill.pre_neg):
        if glit not in ordered:
            ordered.append(glit)
    return tuple(ordered)


def lit_node(task: GroundTask, lit: GLit) -> Node:
    """`<P .../>` for a positive literal, `<Inverter><P .../></Inverter>` for a negative one."""
    return build.literal(task.spec, Literal(task.atoms[lit[0]], lit[1]))


def conjunction_node(task: GroundTask, lits: tuple[GLit, ...], name: str | None = None) -> Node:
    """All of the literals (one condition, or a ReactiveSequence of them)."""
    if not lits:
        return control("AlwaysSuccess", name=name or "true")
    return build.all_of([lit_node(task, lit) for lit in lits], name=name if len(lits) > 1 else None)


def needs_retry(skill: GroundSkill, failures: str) -> bool:
    """Whether the skill may fail under the failure regime (none | declared | any)."""
    if failures == Failures.ANY:
        return True
    if failures == Failures.DECLARED:
        return bool(skill.failures)
    return False


def action_node(task: GroundTask, k: int, failures: str = Failures.DECLARED) -> Node:
    """The ground skill's action node; wrapped to retry when it may fail.

    A failing action becomes RUNNING (`Inverter(KeepRunningUntilFailure(Inverter(A)))`), so the
    reactive guards around it are checked again on the next tick: a failure that left the
    preconditions true is retried, one that broke them sends the tree to another branch.
    """
    skill = task.skills[k]
    act = build.action(task.spec, skill.skill, skill.args)
    if not needs_retry(skill, failures):
        return act
    inner = control("Inverter", act, name=f"{skill.name} did not succeed")
    keep = control("KeepRunningUntilFailure", inner, name=f"retry {skill.name} while it fails")
    return control("Inverter", keep, name=f"{skill.name}, retried on failure",
                   meta=(("_retry", skill.name),))
