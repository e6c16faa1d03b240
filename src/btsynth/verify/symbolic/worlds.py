"""World states and tree memories as BDD variables (CUDD through `dd.cudd`).

World bit i is variable `x{i}`. A tree memory is a dense id (`model.MemoryTable`), held in
the bits `m{j}` (and `n{j}`, the memory after a tick, in tick relations). A set of
configurations is then one BDD over the x and m variables. Counts are exact Python ints
(CUDD's own count is a double, exact only below 2**53): `count` takes CUDD's below that
and walks the diagram itself above.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any, TypeAlias

import dd.cudd as cudd  # type: ignore[import-not-found]  # compiled, no type information

Function: TypeAlias = Any  # dd.cudd.Function: a BDD node (&, |, ~, ==; low, high, level)
and_exists = cudd.and_exists  # (u, v, qvars) -> exists qvars: u and v
_EXACT_DOUBLES = 2 ** 53  # every integer below it is a double
_CUBE_BY_CUBE = 1000  # from_worlds ORs up to this many worlds' cubes (20-60 ms)


class WorldVars:
    """The BDD manager of one verification: world bits, memory bits, cubes, counts."""

    def __init__(self, n_atoms: int, order: Sequence[int] | None = None) -> None:
        self.bdd = cudd.BDD()
        self.bdd.configure(reordering=False)
        self.n_atoms = n_atoms
        self.x = tuple(f"x{i}" for i in range(n_atoms))
        self.bdd.declare(*(self.x[i] for i in (range(n_atoms) if order is None else order)))
        self.true, self.false = self.bdd.true, self.bdd.false
        self._cubes: dict[tuple[int, int], Function] = {}
        self._index = {name: 1 << i for i, name in enumerate(self.x)}
        self.add_memory(0)

    def add_memory(self, memory_bits: int) -> None:
        """Declare the memory bits (once the memories are known), at the top of the
        order: tick relations split on them first."""
        self.memory_bits = memory_bits
        self.m = tuple(f"m{j}" for j in range(memory_bits))
        self.n = tuple(f"n{j}" for j in range(memory_bits))
        pairs = zip(self.m, self.n, strict=True)
        for level, name in enumerate(name for pair in pairs for name in pair):
            self.bdd.insert_var(name, level)
        self.to_next = dict(zip(self.m, self.n, strict=True))
        self.to_current = dict(zip(self.n, self.m, strict=True))
        self._memories: dict[tuple[int, bool], Function] = {}

    # ------------------------------------------------------------------ building

    def cube(self, pos: int, neg: int) -> Function:
        """The worlds where every bit of `pos` is set and no bit of `neg` is."""
        key = (pos, neg)
        found = self._cubes.get(key)
        if found is None:
            assignment = {self.x[i]: True for i in bits(pos)}
            assignment.update({self.x[i]: False for i in bits(neg)})
            found = self._cubes[key] = self.bdd.cube(assignment) if assignment else self.true
        return found

    def world(self, state: int) -> Function:
        """The one world `state`."""
        full = (1 << self.n_atoms) - 1
        return self.cube(state, full & ~state)

    def memory(self, memory_id: int, after: bool = False) -> Function:
        """Memory id `memory_id` in the m bits (the n bits when `after`)."""
        key = (memory_id, after)
        found = self._memories.get(key)
        if found is None:
            names = self.n if after else self.m
            assignment = {name: bool(memory_id >> j & 1) for j, name in enumerate(names)}
            found = self.bdd.cube(assignment) if assignment else self.true
            self._memories[key] = found
        return found

    def from_worlds(self, worlds: Sequence[int]) -> Function:
        """The set of `worlds` (as integers). Many are built in one pass: the worlds' bits
        sorted in the BDD's order, then the diagram from the bottom level up, one node per
        distinct (low, high) pair of a level, so each node is made once (an OR of one cube
        per world rebuilds the diagram once per world). A few are ORed cube by cube:
        importing numpy costs more than that."""
        if len(worlds) <= _CUBE_BY_CUBE:
            out = self.false
            for world in worlds:
                out |= self.world(world)
            return out
        import numpy as np  # only here: a symbolic verification of a small space

        if not self.n_atoms:
            return self.true
        by_level = sorted(range(self.n_atoms), key=lambda i: self.bdd.level_of_var(self.x[i]))
        size = (self.n_atoms + 7) // 8
        raw = np.frombuffer(b"".join(w.to_bytes(size, "little") for w in worlds),
                            dtype=np.uint8).reshape(len(worlds), size)
        rows = np.unpackbits(raw, axis=1, bitorder="little")[:, by_level]
        packed = np.ascontiguousarray(np.packbits(rows, axis=1))  # the topmost level first
        keys = np.unique(packed.view(np.dtype((np.void, packed.shape[1]))).reshape(-1))
        rows = np.unpackbits(keys.view(np.uint8).reshape(len(keys), -1),
                             axis=1)[:, :self.n_atoms]  # distinct worlds, sorted
        # column p of a row is the world bit at the p-th world level; the rows that agree
        # on every column before p are a run, and a row starts a new one when the first
        # column where it differs from the row before it comes before p
        differs = np.empty(len(rows), dtype=np.int64)
        differs[0] = -1
        differs[1:] = np.argmax(rows[1:] != rows[:-1], axis=1)
        nodes: list[Function] = [self.false, self.true]  # node id -> function
        ids = np.ones(len(rows), dtype=np.int64)  # per row: its node below column p
        for p in reversed(range(self.n_atoms)):
            run = np.cumsum(differs < p) - 1  # per row: its run
            low = np.zeros(run[-1] + 1, dtype=np.int64)
            high = np.zeros(run[-1] + 1, dtype=np.int64)
            ones = rows[:, p].astype(bool)
            low[run[~ones]] = ids[~ones]
            high[run[ones]] = ids[ones]
            width = len(nodes)
            pairs, which = np.unique(low * width + high, return_inverse=True)
            var = self.bdd.var(self.x[by_level[p]])
            made = np.empty(len(pairs), dtype=np.int64)
            for k, pair in enumerate(pairs.tolist()):
                lo, hi = divmod(pair, width)
                if lo == hi:
                    made[k] = lo
                else:
                    made[k] = len(nodes)
                    nodes.append(self.bdd.ite(var, nodes[hi], nodes[lo]))
            ids = made[which.reshape(-1)][run]
        return nodes[int(ids[0])]

    def assigned(self, pos: int, neg: int) -> dict[str, bool]:
        """The substitution that sets the bits of `pos` and clears those of `neg`."""
        assignment = {self.x[i]: True for i in bits(pos)}
        assignment.update({self.x[i]: False for i in bits(neg)})
        return assignment

    def mask(self, names) -> int:
        """The world bits of the variables `names` (memory bits are left out)."""
        index = self._index
        return sum(index[name] for name in names if name in index)

    def names(self, mask: int) -> list[str]:
        return [self.x[i] for i in bits(mask)]

    # ------------------------------------------------------------------ reading

    def count(self, u: Function, memory: bool = True) -> int:
        """The exact number of (world, memory) assignments in `u` (only worlds when
        `memory` is False: `u` must then not depend on memory bits)."""
        care = list(self.x) + (list(self.m) if memory else [])
        if u == self.false:
            return 0
        fast = self.bdd.count(u, nvars=len(care))
        if fast < _EXACT_DOUBLES:
            # CUDD counts in doubles: every partial count it adds is at most the total, so
            # below 2**53 all of them, and the total, are exact
            return int(fast)
        levels = sorted(self.bdd.level_of_var(v) for v in care)
        counter = _Counter({level: k for k, level in enumerate(levels)}, len(levels))
        return counter.models(u) << counter.position(u)

    def pick(self, u: Function) -> tuple[int, int]:
        """One (world, memory id) of `u` (u must not be empty)."""
        assignment = self.bdd.pick(u, care_vars=set(self.x) | set(self.m))
        world = sum(1 << i for i, name in enumerate(self.x) if assignment[name])
        memory_id = sum(1 << j for j, name in enumerate(self.m) if assignment[name])
        return world, memory_id

    def members(self, u: Function) -> list[int]:
        """Every world of `u`, a set of worlds (as integers, in no particular order)."""
        index = {name: 1 << i for i, name in enumerate(self.x)}
        return [sum(index[name] for name, value in assignment.items() if value)
                for assignment in self.bdd.pick_iter(u, care_vars=set(self.x))]

    def smallest(self, u: Function, k: int) -> list[int]:
        """The `k` smallest worlds (as integers) of `u`, a set of worlds, ascending."""
        found: list[int] = []
        rest = u
        while rest != self.false and len(found) < k:
            world, part = 0, rest
            for i in reversed(range(self.n_atoms)):
                low = part & ~self.bdd.var(self.x[i])
                if low != self.false:
                    part = low
                else:
                    part &= self.bdd.var(self.x[i])
                    world |= 1 << i
            found.append(world)
            rest &= ~self.world(world)
        return found

    def holds(self, u: Function, world: int, memory_id: int | None = None) -> bool:
        """Whether (world, memory id) is in `u`."""
        point = self.world(world)
        if memory_id is not None:
            point &= self.memory(memory_id)
        return (u & point) != self.false


def bits(mask: int) -> Iterable[int]:
    i = 0
    while mask:
        if mask & 1:
            yield i
        mask >>= 1
        i += 1


class _Counter:
    """Exact model counts over the care variables (`rank`: level -> position among them),
    memoised per node. (A class, not nested closures: closures that hold BDD nodes form
    reference cycles that may outlive the BDD manager.)"""

    def __init__(self, rank: dict[int, int], total: int) -> None:
        self.rank = rank
        self.total = total
        self.memo: dict[int, int] = {}

    def position(self, f: Function) -> int:
        return self.total if f.var is None else self.rank[f.level]

    def models(self, f: Function) -> int:
        """Models of f over the care variables at or below its level."""
        if f.var is None:
            return 0 if f == f.bdd.false else 1
        here = self.rank[f.level]
        if f.negated:  # a complemented edge: low and high are those of ~f
            return (1 << (self.total - here)) - self.models(~f)
        key = int(f)
        found = self.memo.get(key)
        if found is None:
            low, high = f.low, f.high
            found = (self.models(low) << (self.position(low) - here - 1)) + \
                (self.models(high) << (self.position(high) - here - 1))
            self.memo[key] = found
        return found
