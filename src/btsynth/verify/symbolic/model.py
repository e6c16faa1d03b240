"""The closed loop as relations over BDDs: ticks, nominal ticks, disturbances, skills.

Every move of the closed loop sets some world bits to constants and leaves the others
alone (an action's effects, a disturbance's, a skill's), so a move is a guard and a pair
of masks (bits set, bits cleared) and needs no primed world variables: its image is
"exists the written bits of (X and guard), then the written bits take their values", its
pre-image "the guard, and Y with the written bits substituted". Moves that write the same
bits the same way are one `Group`, whose guard is the union of theirs. Tick groups also
relate the memory before (m bits) to the memory after (n bits).

The memories are found first, without looking at worlds: from the fresh memory, every
memory a tick can leave in some world (`MemoryTable`); they are few (for a tree of
reactive nodes: which action runs, and its progress).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from btsynth.bt.control import RUNNING
from btsynth.errors import LimitReached
from btsynth.verify.symbolic.tick import Branch, Memory, SymbolicTree
from btsynth.verify.symbolic.worlds import Function, WorldVars, and_exists, bits


@dataclass(frozen=True)
class Group:
    """Moves that set `set` and clear `clear`; `guard` over x (and m, n for ticks)."""

    set: int
    clear: int
    guard: Function


@dataclass(frozen=True)
class MemoryTable:
    memories: tuple[Memory, ...]  # id -> memory; id 0 is the fresh memory
    branches: tuple[tuple[Branch, ...], ...]  # id -> the branches of a tick from it
    targets: tuple[tuple[int, ...], ...]  # id -> per branch: memory id after (-1: ends)


def memory_table(tree: SymbolicTree, deadline: float | None = None) -> MemoryTable:
    """Every memory reachable from the fresh one by ticks (in some world)."""
    ids: dict[Memory, int] = {tree.fresh: 0}
    memories: list[Memory] = [tree.fresh]
    branches: list[tuple[Branch, ...]] = []
    targets: list[tuple[int, ...]] = []
    i = 0
    while i < len(memories):
        check_deadline(deadline, "finding the tree's memories")
        found = tree.branches(memories[i])
        row = []
        for b in found:
            if b.status != RUNNING:
                row.append(-1)
                continue
            j = ids.get(b.after)
            if j is None:
                j = ids[b.after] = len(memories)
                memories.append(b.after)
            row.append(j)
        branches.append(found)
        targets.append(tuple(row))
        i += 1
    return MemoryTable(tuple(memories), tuple(branches), tuple(targets))


def check_deadline(deadline: float | None, doing: str) -> None:
    if deadline is not None and time.monotonic() > deadline:
        raise LimitReached(f"limit reached: `timeout` ran out while {doing}, "
                           "without a verdict", "timeout")


def memory_bits(count: int) -> int:
    return max(1, (count - 1).bit_length())


def grouped(worlds: WorldVars, moves) -> tuple[Group, ...]:
    """Groups of (set, clear, guard) moves, in a fixed order."""
    guards: dict[tuple[int, int], Function] = {}
    for set_, clear, guard in moves:
        key = (set_, clear & ~set_)
        found = guards.get(key)
        guards[key] = guard if found is None else found | guard
    return tuple(Group(s, c, g) for (s, c), g in sorted(guards.items()))


class Model:
    """The tick and disturbance relations of one tree in one task, and world moves."""

    def __init__(self, worlds: WorldVars, table: MemoryTable) -> None:
        self.worlds = worlds
        self.table = table
        moves, nominal = [], []
        for mid, (row, target_row) in enumerate(zip(table.branches, table.targets, strict=True)):
            here = worlds.memory(mid)
            transitions: dict[int, Function] = {}  # target -> memory mid, then target
            for b, target in zip(row, target_row, strict=True):
                if b.status == RUNNING:
                    transition = transitions.get(target)
                    if transition is None:
                        transition = transitions[target] = \
                            here & worlds.memory(target, after=True)
                    move = (b.set, b.clear, b.guard & transition)
                    moves.append(move)
                    if not any(b.choices):
                        nominal.append(move)
        self.ticks = grouped(worlds, moves)
        self.nominal = grouped(worlds, nominal)
        self.memory_vars = set(worlds.m)
        self.next_vars = set(worlds.n)

    # ------------------------------------------------------------------ tick relations

    def tick_image(self, configs: Function, groups: tuple[Group, ...]) -> Function:
        """The configurations one tick (RUNNING) away from `configs`."""
        w = self.worlds
        if configs == w.false:
            return w.false
        out = w.false  # over x and the memory after (n), renamed to m once at the end
        for g in groups:
            qvars = set(w.names(g.set | g.clear)) | self.memory_vars
            step = and_exists(configs, g.guard, qvars)
            if step != w.false:
                out |= step & w.cube(g.set, g.clear)
        return w.bdd.let(w.to_current, out)

    def tick_preimage(self, configs: Function, groups: tuple[Group, ...]) -> Function:
        """The configurations with a tick (RUNNING) into `configs`."""
        w = self.worlds
        out = w.false
        if configs == w.false:
            return out
        after_next = w.bdd.let(w.to_next, configs)  # the memory after, in the n bits
        for g in groups:
            after = w.bdd.let(w.assigned(g.set, g.clear), after_next) if g.set | g.clear \
                else after_next
            if after != w.false:
                out |= and_exists(after, g.guard, self.next_vars)
        return out

    def terminal_sources(self, statuses: tuple[int, ...], after: Function,
                         nominal_only: bool = False) -> dict[tuple[int, ...], Function]:
        """Per choices: the configurations whose tick with those choices ends with a root
        status in `statuses` in a world of `after` (a set of worlds)."""
        w = self.worlds
        out: dict[tuple[int, ...], Function] = {}
        landings: dict[tuple[int, int], Function] = {}  # (set, clear) -> worlds before
        for mid, row in enumerate(self.table.branches):
            here = w.memory(mid)
            for b in row:
                if b.status not in statuses or (nominal_only and any(b.choices)):
                    continue
                landing = landings.get((b.set, b.clear))
                if landing is None:
                    landing = landings[(b.set, b.clear)] = \
                        w.bdd.let(w.assigned(b.set, b.clear), after) if b.set | b.clear \
                        else after
                source = b.guard & landing
                if source != w.false:
                    source &= here
                    out[b.choices] = out.get(b.choices, w.false) | source
        return out

    def edges_by_choices(self) -> dict[tuple[int, ...], Function]:
        """Per choices: the configurations that have a tick with those choices."""
        w = self.worlds
        out: dict[tuple[int, ...], Function] = {}
        for mid, row in enumerate(self.table.branches):
            guards: dict[tuple[int, ...], Function] = {}  # choices -> worlds, from mid
            for b in row:
                guards[b.choices] = guards.get(b.choices, w.false) | b.guard
            here = w.memory(mid)
            for choices, guard in guards.items():
                out[choices] = out.get(choices, w.false) | (guard & here)
        return out


def move_image(worlds: WorldVars, states: Function, groups: tuple[Group, ...]) -> Function:
    """The states one move of `groups` (guards over x only) away from `states`."""
    out = worlds.false
    for g in groups:
        step = and_exists(states, g.guard, set(worlds.names(g.set | g.clear)))
        if step != worlds.false:
            out |= step & worlds.cube(g.set, g.clear)
    return out


def move_preimage(worlds: WorldVars, states: Function, groups: tuple[Group, ...]) -> Function:
    """The states with a move of `groups` into `states`."""
    out = worlds.false
    for g in groups:
        after = worlds.bdd.let(worlds.assigned(g.set, g.clear), states) \
            if g.set | g.clear else states
        out |= g.guard & after
    return out


def closure(worlds: WorldVars, seeds: Function, groups: tuple[Group, ...], backward: bool,
            within: Function | None = None,
            check: Callable[[], None] = lambda: None,
            stage: Callable[[int, int, int, Function], None] = lambda *told: None
            ) -> Function:
    """Everything the moves of `groups` (guards over x only) lead to from `seeds`
    (forward), or that leads to them (backward), within `within`; `check` is called
    before each image (a deadline), and `stage` too, with (stages closed, stages, the
    stage's BDD level, the running set).

    Chaining by levels, a set-level form of saturation: the groups are taken in stages,
    by the topmost BDD level they read or write, deepest first, and each stage closes the
    running set under every group met so far, applying each group to the whole set in
    turn while one may still add states (after a group added some, only the groups that
    do not commute with it). The breadth-first layers of the states within k moves of the
    seeds carry a count of the moves spent and grow wide; closing under the moves of the
    lower variables first keeps every intermediate set closed below, which keeps it small
    (on the household domain a few thousand nodes, where breadth first needs hundreds of
    thousands after six layers). No layers are kept: nobody asks for them here.
    """
    step = move_preimage if backward else move_image
    writes = [g.set | g.clear for g in groups]
    touches = [worlds.mask(worlds.bdd.support(g.guard)) | writes[k]
               for k, g in enumerate(groups)]
    stages: dict[int, list[int]] = {}
    for k, t in enumerate(touches):
        stages.setdefault(_top_level(worlds, t), []).append(k)
    everything = frozenset(range(len(groups)))
    conflicts: dict[int, frozenset[int]] = {}  # k -> the groups that do not commute with k
    cut = within is not None

    def disturbed_by(k: int) -> frozenset[int]:
        """The groups a growth by group k may leave the set not closed under: a group that
        neither reads nor writes what k writes, and writes nothing k reads, commutes with
        k and the set stays closed under it (not so when the images are cut to `within`)."""
        if cut:
            return everything
        known = conflicts.get(k)
        if known is None:
            known = conflicts[k] = frozenset(
                j for j in everything if writes[k] & touches[j] or touches[k] & writes[j]) | {k}
        return known

    found = seeds
    active: list[int] = []  # the groups of this stage and of every deeper one
    dirty: set[int] = set()  # the active groups the running set may not be closed under
    for done, level in enumerate(sorted(stages, reverse=True)):
        active = stages[level] + active
        dirty.update(stages[level])
        while dirty:
            for k in active:
                if k not in dirty:
                    continue
                dirty.discard(k)
                check()
                stage(done, len(stages), level, found)
                moved = step(worlds, found, (groups[k],))
                grown = found | (moved if within is None else moved & within)
                if grown != found:
                    found = grown
                    dirty |= disturbed_by(k)
            dirty &= set(active)
    return found


def _top_level(worlds: WorldVars, touched: int) -> int:
    """The topmost BDD level of the world bits `touched` (below every variable when it
    is empty)."""
    bdd = worlds.bdd
    return min((bdd.level_of_var(worlds.x[i]) for i in bits(touched)), default=len(bdd.vars))


def world_moves(worlds: WorldVars, moves) -> tuple[Group, ...]:
    """Groups of (pre_pos, pre_neg, add, delete) moves."""
    return grouped(worlds, ((add, delete, worlds.cube(pos, neg))
                            for pos, neg, add, delete in moves))


def undone_by(worlds: WorldVars, states: Function, moves, undo) -> bool:
    """Whether every one of `moves` (pre_pos, pre_neg, add, delete) from a state of
    `states` changes nothing or is undone by one move of `undo`: h(g(s)) = s. For a pair
    (g, h) the states s where that holds are a cube, found from the masks alone."""
    adders: dict[int, set[int]] = {}
    deleters: dict[int, set[int]] = {}
    for k, (_, _, add, delete) in enumerate(undo):
        for b in bits(add):
            adders.setdefault(b, set()).add(k)
        for b in bits(delete & ~add):
            deleters.setdefault(b, set()).add(k)
    checks = []
    for pos, neg, add, delete in moves:
        cleared = delete & ~add
        written = add | cleared
        candidates = set(range(len(undo)))
        for b in bits(add & neg):  # set by g for sure: h must clear it
            candidates &= deleters.get(b, set())
        for b in bits(cleared & pos):  # cleared by g for sure: h must set it
            candidates &= adders.get(b, set())
        cubes = [(pos | add, neg | cleared)]  # g changes nothing
        for k in sorted(candidates):
            h_pos, h_neg, h_add, h_delete = undo[k]
            h_cleared = h_delete & ~h_add
            h_written = h_add | h_cleared
            if h_pos & cleared or h_neg & add:
                continue  # h cannot follow g
            need_pos = pos | (h_pos & ~written) | h_add | (add & ~h_written)
            need_neg = neg | (h_neg & ~written) | h_cleared | (cleared & ~h_written)
            cubes.append((need_pos, need_neg))
        cubes = [(p, n) for p, n in cubes if not p & n]
        if not cubes and states & worlds.cube(pos, neg) != worlds.false:
            return False
        checks.append((pos, neg, cubes))
    for pos, neg, cubes in checks:
        undone = ~worlds.cube(pos, neg)
        for p, n in cubes:
            undone |= worlds.cube(p, n)
        if not states <= undone:
            return False
    return True
