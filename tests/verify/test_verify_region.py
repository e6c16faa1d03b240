"""Recoverability asked in bulk (as the analysis does) agrees with asking state by state."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.task.ground import ground
from btsynth.task.statespace import Recoverability, state_space
from tests.support.catalogue import ALL_DOMAINS, domain_id


@pytest.mark.parametrize("paths", ALL_DOMAINS[:3], ids=[domain_id(p) for p in ALL_DOMAINS[:3]])
def test_bulk_recoverability_agrees_with_one_by_one(paths):
    task = ground(load_domain([str(p) for p in paths]))
    space = state_space(task, "declared", False)
    everything = state_space(task, "declared", True).states  # some lie outside `space`
    for with_space in (space, None):
        bulk = Recoverability(task, with_space).of(everything)
        single = Recoverability(task, with_space)
        assert bulk == {w: single.recoverable(w) for w in everything}
    assert any(bulk.values()) and set(everything) - set(space.states)
