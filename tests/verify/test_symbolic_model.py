"""World moves over BDDs: which moves are undone by others (the shortcut for recoverability
in state spaces that skills connect both ways), the closure by levels, and a set of worlds
made a BDD in one pass."""

import random

from btsynth.verify.symbolic import worlds as worlds_module
from btsynth.verify.symbolic.model import closure, undone_by, world_moves
from btsynth.verify.symbolic.worlds import WorldVars

SWITCH_ON = (0, 0b01, 0b01, 0)  # (pre_pos, pre_neg, add, delete): bit 0 off -> on
SWITCH_OFF = (0b01, 0, 0, 0b01)
RAISE = (0, 0, 0b10, 0)  # bit 1 set, whatever it was
LOWER = (0, 0, 0, 0b10)


def test_moves_with_inverses_are_undone():
    w = WorldVars(2)
    assert undone_by(w, w.true, [SWITCH_ON, SWITCH_OFF], [SWITCH_ON, SWITCH_OFF])
    assert undone_by(w, w.true, [RAISE, LOWER], [RAISE, LOWER])


def test_a_move_without_an_inverse_is_not_undone_where_it_changes_something():
    w = WorldVars(2)
    assert not undone_by(w, w.true, [SWITCH_ON], [SWITCH_ON])
    assert not undone_by(w, w.true, [RAISE, LOWER], [RAISE])
    assert undone_by(w, w.cube(0b10, 0), [RAISE], [RAISE])  # already raised: no change
    assert undone_by(w, w.cube(0b01, 0), [SWITCH_ON], [SWITCH_ON])  # never applicable


def _explicit_closure(seeds, moves, backward, within):
    """The closure by enumeration over the 16 worlds of 4 bits (moves as above)."""
    def succ(s):
        return [(s & ~d) | a for p, n, a, d in moves if s & p == p and not s & n]
    edges = [(s, t) for s in range(16) for t in succ(s)]
    found = set(seeds)
    while True:
        new = {t if not backward else s for s, t in edges
               if (s if not backward else t) in found} & within - found
        if not new:
            return found
        found |= new


def test_closure_by_levels_agrees_with_enumeration():
    rng = random.Random(7)
    for case in range(60):
        moves = []
        for _ in range(rng.randint(1, 6)):
            pos, neg = rng.getrandbits(4), rng.getrandbits(4)
            add = rng.getrandbits(4) & rng.getrandbits(4)
            moves.append((pos & ~neg, neg, add, rng.getrandbits(4) & ~add))
        seeds = set(rng.sample(range(16), rng.randint(1, 3)))
        within = set(range(16)) if case % 2 else set(rng.sample(range(16), 10)) | seeds
        w = WorldVars(4, rng.sample(range(4), 4))  # any variable order
        for backward in (False, True):
            seed_set, within_set = w.false, w.false
            for s in seeds:
                seed_set |= w.world(s)
            for s in within:
                within_set |= w.world(s)
            got = closure(w, seed_set, world_moves(w, moves), backward,
                          None if case % 2 else within_set)
            assert sorted(w.members(got)) == sorted(_explicit_closure(seeds, moves, backward,
                                                                      within)), (case, moves)


def test_closure_reapplies_a_group_that_writes_what_a_later_one_reads():
    # SET_0 needs bit 1 off and sets bit 0; RAISE (bit 1 on) is closed over {00, 10} but
    # must run again after SET_0 found 01: 11 is reachable
    set_0 = (0, 0b10, 0b01, 0)
    w = WorldVars(2, [0, 1])  # RAISE touches the deeper bit only: it is closed over first
    got = closure(w, w.world(0), world_moves(w, [set_0, RAISE]), backward=False)
    assert sorted(w.members(got)) == [0b00, 0b01, 0b10, 0b11]


def test_a_set_of_worlds_built_in_one_pass_is_the_union_of_their_cubes(monkeypatch):
    monkeypatch.setattr(worlds_module, "_CUBE_BY_CUBE", 0)  # every set in one pass
    rng = random.Random(11)
    for case in range(200):
        n = rng.randint(0, 12)
        w = WorldVars(n, rng.sample(range(n), n))  # any variable order
        w.add_memory(rng.randint(0, 3))  # memory bits above the world bits
        worlds = [rng.getrandbits(n) if n else 0 for _ in range(rng.randint(0, 40))]
        union = w.false
        for world in worlds:
            union |= w.world(world)
        assert w.from_worlds(worlds) == union, (case, n, worlds)
    w = WorldVars(70)  # beyond 64 bits
    worlds = [1 << 69 | 5, 3, 1 << 64]
    assert sorted(w.members(w.from_worlds(worlds))) == sorted(worlds)


def test_few_worlds_and_many_make_the_same_set():
    rng = random.Random(12)
    w = WorldVars(14, rng.sample(range(14), 14))
    worlds = [rng.getrandbits(14) for _ in range(3000)]  # in one pass
    assert len(worlds) > worlds_module._CUBE_BY_CUBE
    few = w.false
    for part in range(0, len(worlds), worlds_module._CUBE_BY_CUBE):  # cube by cube
        few |= w.from_worlds(worlds[part:part + worlds_module._CUBE_BY_CUBE])
    assert w.from_worlds(worlds) == few
