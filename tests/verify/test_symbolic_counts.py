"""Exact counts of world sets on both sides of 2**53, where CUDD's own count (a double)
stops being exact."""

import pytest

from btsynth.verify.symbolic.worlds import WorldVars


@pytest.mark.parametrize("n_atoms", [52, 53, 54, 70])
def test_every_world_but_one_is_counted_exactly(n_atoms):
    w = WorldVars(n_atoms)
    all_but_one = ~w.world((1 << n_atoms) - 1)
    assert w.count(all_but_one, memory=False) == 2 ** n_atoms - 1
    assert w.count(all_but_one & w.cube(0, 1), memory=False) == 2 ** (n_atoms - 1)
