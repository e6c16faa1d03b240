"""The tree PA-BT grows, as small immutable data, and its tick in the symbolic world.

A mission is a ReactiveSequence of goal literals; each literal is either a plain condition
(`Cond`) or expanded into its PPA (`Ppa`): the literal, then alternatives `Alt` =
ReactiveSequence(preconditions..., action), each precondition again a `Cond` or a `Ppa`.

Paths address the pieces: a sub-goal's path is (i,) in the mission, and `alt path + (j,)`
inside alternative `alt path = sub path + (k,)`. A sequence is addressed by the path of its
owner: () for the mission, an alternative's path for its preconditions.

`tick` evaluates the tree in one world state with instantaneous actions: it returns SUCCESS,
FAILURE (with the unexpanded conditions that failed, in tick order), or the action that runs,
together with the literals that were achieved to its left (the guards) so that the caller
can detect conflicts (Colledanchise & Ögren: an action must not undo what is to its left).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

from btsynth.bt.nodes import Node, Status, control
from btsynth.synth import idioms as build
from btsynth.synth.backchain.literals import GLit, action_node, lit_holds, lit_node, lit_text
from btsynth.task.ground import GroundTask

Path = tuple[int, ...]


class Cond(NamedTuple):
    lit: GLit


class Alt(NamedTuple):
    skill: int  # index into task.skills
    pres: tuple[Sub, ...]


class Ppa(NamedTuple):
    lit: GLit
    alts: tuple[Alt, ...]


Sub = Cond | Ppa
Mission = tuple[Sub, ...]

# a symbolic tick succeeds, fails, or runs an action (instantaneous: ACT is RUNNING)
SUCCESS, FAILURE, ACT = Status.SUCCESS, Status.FAILURE, Status.RUNNING


class Guard(NamedTuple):
    """Literal `lit`, child `left` of sequence `seq`, held when child `right` ran the action."""

    lit: GLit
    seq: Path
    left: int
    right: int


class Failed(NamedTuple):
    """An unexpanded condition that returned FAILURE, with the PPA literals above it."""

    path: Path
    lit: GLit
    ancestors: tuple[GLit, ...]


class Tick(NamedTuple):
    status: Status  # SUCCESS | FAILURE | ACT
    skill: int = -1
    guards: tuple[Guard, ...] = ()
    failed: tuple[Failed, ...] = ()


_Frame = tuple[Path, tuple[Sub, ...], int]  # a sequence, and the child being ticked


def _guards(frames: tuple[_Frame, ...]) -> tuple[Guard, ...]:
    return tuple(Guard(children[i].lit, seq, i, j) for seq, children, j in frames for i in range(j))


def _tick_seq(children: tuple[Sub, ...], seq: Path, state: int, ancestors: tuple[GLit, ...],
              frames: tuple[_Frame, ...]) -> Tick:
    for j, child in enumerate(children):
        result = _tick_sub(child, seq + (j,), state, ancestors, frames + ((seq, children, j),))
        if result.status != SUCCESS:
            return result
    return Tick(SUCCESS)


def _tick_sub(sub: Sub, path: Path, state: int, ancestors: tuple[GLit, ...],
              frames: tuple[_Frame, ...]) -> Tick:
    if lit_holds(sub.lit, state):
        return Tick(SUCCESS)
    if isinstance(sub, Cond):
        return Tick(FAILURE, failed=(Failed(path, sub.lit, ancestors),))
    failed: list[Failed] = []
    inner = ancestors + (sub.lit,)
    for k, alt in enumerate(sub.alts):
        result = _tick_seq(alt.pres, path + (k,), state, inner, frames)
        if result.status == ACT:
            return result
        if result.status == SUCCESS:
            return Tick(ACT, alt.skill, _guards(frames))
        failed.extend(result.failed)
    return Tick(FAILURE, failed=tuple(failed))


def tick(mission: Mission, state: int) -> Tick:
    return _tick_seq(mission, (), state, (), ())


def _update_seq(children: tuple[Sub, ...], seq: Path,
                change: Callable[[tuple[Sub, ...]], tuple[Sub, ...]]) -> tuple[Sub, ...]:
    if not seq:
        return change(children)
    i, k, rest = seq[0], seq[1], seq[2:]
    ppa = children[i]
    assert isinstance(ppa, Ppa)
    alt = ppa.alts[k]
    new_alt = Alt(alt.skill, _update_seq(alt.pres, rest, change))
    new_ppa = Ppa(ppa.lit, ppa.alts[:k] + (new_alt,) + ppa.alts[k + 1:])
    return children[:i] + (new_ppa,) + children[i + 1:]


def replace(mission: Mission, path: Path, new: Sub) -> Mission:
    j = path[-1]
    return _update_seq(mission, path[:-1], lambda seq: seq[:j] + (new,) + seq[j + 1:])


def alt_at(mission: Mission, path: Path) -> Alt:
    """The alternative at an alternative path (sub path + (k,))."""
    children: tuple[Sub, ...] = mission
    alt = None
    for step in range(0, len(path), 2):
        ppa = children[path[step]]
        assert isinstance(ppa, Ppa)
        alt = ppa.alts[path[step + 1]]
        children = alt.pres
    assert alt is not None
    return alt


def enclosing_alts(mission: Mission, path: Path) -> tuple[Alt, ...]:
    """The alternatives a sub-goal at `path` sits in, outermost first."""
    return tuple(alt_at(mission, path[:end]) for end in range(2, len(path), 2))


def raise_priority(mission: Mission, guard: Guard) -> Mission:
    """Move the child that ran the conflicting action to just before the literal it undid."""
    def move(seq: tuple[Sub, ...]) -> tuple[Sub, ...]:
        items = list(seq)
        moved = items.pop(guard.right)
        items.insert(guard.left, moved)
        return tuple(items)
    return _update_seq(mission, guard.seq, move)


def checks_first(mission: Mission, seq: Path) -> Mission:
    """Put the plain conditions of an alternative before its expanded sub-goals.

    A plain condition is a guard: while it fails the alternative is not pursued, so an
    earlier sub-goal's actions do not run for an alternative that cannot run anyway. The
    sub-goals keep their relative order (conflict resolution may have chosen it).
    """
    def partition(children: tuple[Sub, ...]) -> tuple[Sub, ...]:
        return tuple(c for c in children if isinstance(c, Cond)) + \
            tuple(c for c in children if isinstance(c, Ppa))
    return _update_seq(mission, seq, partition) if seq else mission


def size(mission: Mission) -> int:
    def sub_size(sub: Sub) -> int:
        if isinstance(sub, Cond):
            return 1
        return 2 + sum(2 + sum(sub_size(p) for p in alt.pres) for alt in sub.alts)
    return sum(sub_size(s) for s in mission)


def to_node(task: GroundTask, mission: Mission, failures: str) -> Node:
    """The BehaviorTree.CPP tree of the mission (PPA pattern, docs/design.md §4)."""
    subs = [_sub_node(task, s, failures) for s in mission]
    if not subs:  # every goal literal is static and holds: nothing is ever left to do
        return control("AlwaysSuccess", name="goal holds in every state")
    if len(subs) == 1:
        return subs[0]
    text = ", ".join(lit_text(task, s.lit) for s in mission)
    return build.all_of(subs, name="goal", meta=(("_goal", text),))


def _sub_node(task: GroundTask, sub: Sub, failures: str) -> Node:
    check = lit_node(task, sub.lit)
    if isinstance(sub, Cond):
        return check
    text = lit_text(task, sub.lit)
    alternatives = []
    for alt in sub.alts:
        skill = task.skills[alt.skill]
        children = [_sub_node(task, p, failures) for p in alt.pres]
        children.append(action_node(task, alt.skill, failures))
        alternatives.append(build.reactive_sequence(children, name=f"{text} by {skill.name}"))
    return build.reactive_fallback([check] + alternatives, name=f"achieve {text}",
                                   meta=(("_achieves", text),))
