"""World moves over BDDs: which moves are undone by others (the shortcut for recoverability
in state spaces that skills connect both ways)."""

from btsynth.verify.symbolic.model import undone_by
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
