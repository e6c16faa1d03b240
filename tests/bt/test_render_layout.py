"""The tidy layout: no two boxes overlap, parents are centred, the orientation rule holds."""

from __future__ import annotations

import random
from itertools import combinations, pairwise

import pytest

from btsynth.bt.layout import (
    AUTO_ASPECT,
    AUTO_MAX_WIDTH,
    CONTINUED,
    H_GAP,
    LEFT_RIGHT,
    MARGIN,
    RETRY_LABEL,
    TOP_DOWN,
    WRAP_HEIGHT,
    choose_orientation,
    layout,
    prefers_left_right,
)
from btsynth.bt.nodes import Category, Node, control
from btsynth.bt.randtree import random_tree
from btsynth.bt.xml import read_xml
from tests.support.catalogue import REPO

GENERATED = ("warehouse.backchain.xml", "pick_place.planner.xml", "hospital.backchain.xml",
             "doors.backchain.xml")


def leaf(name: str) -> Node:
    return Node("Do", Category.ACTION, name=name)


def wide_tree(leaves: int) -> Node:
    return control("Sequence", *(leaf(f"step_{i:02d}") for i in range(leaves)))


def _rectangles(lay):
    yield from ((b.left, b.top, b.right, b.bottom) for b in lay.boxes + lay.continued)
    yield from ((e.sample.left, e.sample.top, e.text_x + 7 * len(e.text), e.sample.bottom)
                for e in lay.legend)


def _assert_no_overlap(lay):
    rectangles = sorted(_rectangles(lay))
    for a, b in combinations(rectangles, 2):
        disjoint = a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1]
        assert disjoint, f"{a} overlaps {b}"
    for left, top, right, bottom in rectangles:
        assert 0 <= left and right <= lay.width and 0 <= top and bottom <= lay.height


def _assert_shape(lay):
    """Children below (top-down) or right of (left-right) their parent, the parent centred
    over its first and last child, every edge routed from parent to child."""
    children: dict[int, list[int]] = {}
    for parent, child in lay.edges:
        children.setdefault(parent, []).append(child)
    assert len(lay.routes) == len(lay.edges) == len(lay.boxes) - 1
    split = set()  # wrapped: a parent whose later children hang from a continued copy
    for (parent, child), route in zip(lay.edges, lay.routes, strict=True):
        a, b = lay.boxes[parent], lay.boxes[child]
        if lay.orientation == LEFT_RIGHT and route[0] != (a.right, a.y):
            copies = [c for c in lay.continued if route[0] == (c.right, c.y)]
            assert copies and copies[0].label == a.label and copies[0].shape == CONTINUED
            a = copies[0]
            split.add(parent)
        if lay.orientation == TOP_DOWN:
            assert b.top > a.bottom and route[0] == (a.x, a.bottom) and route[-1] == (b.x, b.top)
        else:
            assert b.left > a.right and route[0] == (a.right, a.y) and \
                route[-1] == (b.left, b.y)
    assert len(split) <= 1 and bool(split) == bool(lay.continued)
    breadth = (lambda box: box.x) if lay.orientation == TOP_DOWN else (lambda box: box.y)
    for parent, kids in children.items():
        if parent in split:
            continue
        first, last = breadth(lay.boxes[kids[0]]), breadth(lay.boxes[kids[-1]])
        assert breadth(lay.boxes[parent]) == pytest.approx((first + last) / 2)
        assert [breadth(lay.boxes[k]) for k in kids] == sorted(breadth(lay.boxes[k])
                                                                for k in kids)


@pytest.mark.parametrize("name", GENERATED)
@pytest.mark.parametrize("orientation", (TOP_DOWN, LEFT_RIGHT))
def test_generated_trees_never_overlap(name, orientation):
    lay = layout(read_xml(REPO / "generated" / name), orientation)
    assert lay.orientation == orientation
    _assert_no_overlap(lay)
    _assert_shape(lay)


@pytest.mark.parametrize("seed", (1, 5, 9))
@pytest.mark.parametrize("orientation", (TOP_DOWN, LEFT_RIGHT))
def test_random_trees_never_overlap(seed, orientation):
    lay = layout(random_tree(random.Random(seed), 250), orientation)
    _assert_no_overlap(lay)
    _assert_shape(lay)


def test_subtrees_pack_as_close_as_their_contours_allow():
    # a wide leaf on the left at level 2, a narrow chain on the right whose wide part is at
    # level 3: side by side extents would need both widths, contours let them share columns
    wide_shallow = control("Sequence", leaf("a" * 40))
    narrow_then_wide = control("Sequence", control("Sequence", leaf("b" * 40)))
    lay = layout(control("Fallback", wide_shallow, narrow_then_wide), TOP_DOWN, legend=False)
    widest = max(b.width for b in lay.boxes)
    assert lay.width - 2 * MARGIN < 1.7 * widest  # side by side: 2 * widest + H_GAP
    row3 = [b for b in lay.boxes if b.label == "b" * 40][0]
    row2 = [b for b in lay.boxes if b.label == "a" * 40][0]
    assert row3.left < row2.right  # overlapping columns, on different rows
    # siblings on one row keep exactly the gap where their contours touch
    pair = layout(control("Sequence", leaf("x" * 10), leaf("y" * 10)), TOP_DOWN)
    assert pair.boxes[2].left - pair.boxes[1].right == pytest.approx(H_GAP)


def test_small_subtrees_between_big_ones_are_spread_evenly():
    big = control("Sequence", *(leaf(f"leaf_{i}") for i in range(4)))
    lay = layout(control("Sequence", big, leaf("s1"), leaf("s2"), big), TOP_DOWN, legend=False)
    xs = [lay.boxes[child].x for parent, child in lay.edges if parent == 0]
    gaps = [b - a for a, b in pairwise(xs)]
    assert gaps[0] == pytest.approx(gaps[2]) and gaps[1] > 0


def test_auto_orientation_rule():
    small = wide_tree(5)
    assert choose_orientation(small) == TOP_DOWN == layout(small).orientation
    wide = wide_tree(60)
    assert choose_orientation(wide) == LEFT_RIGHT == layout(wide).orientation
    top_down = layout(wide, TOP_DOWN)
    assert prefers_left_right(top_down.width, top_down.height)
    assert layout(wide, TOP_DOWN).orientation == TOP_DOWN  # the flag overrides
    assert layout(small, LEFT_RIGHT).orientation == LEFT_RIGHT
    assert not prefers_left_right(AUTO_MAX_WIDTH, 10)  # not wider than the limit
    assert not prefers_left_right(3 * AUTO_MAX_WIDTH, 3 * AUTO_MAX_WIDTH / AUTO_ASPECT)
    assert prefers_left_right(AUTO_MAX_WIDTH + 1, 10)
    with pytest.raises(ValueError, match="orientation must be one of"):
        choose_orientation(small, "sideways")


def test_left_right_grows_with_leaves_in_height_not_width():
    narrow, wide = layout(wide_tree(20), LEFT_RIGHT), layout(wide_tree(90), LEFT_RIGHT)
    assert wide.width == narrow.width and wide.strips == 1
    assert wide.height > 4 * narrow.height


def test_a_very_tall_picture_is_wrapped_into_columns():
    tree = control("Fallback", leaf("first"), control("Sequence", *(
        control("Sequence", leaf(f"check_{i:03d}"), leaf(f"step_{i:03d}"))
        for i in range(150))))
    lay = layout(tree, LEFT_RIGHT)
    assert lay.strips >= 2 and len(lay.continued) == lay.strips - 1
    assert lay.height <= WRAP_HEIGHT and lay.width < 2 * lay.height
    assert len(lay.boxes) == sum(1 for _ in tree.walk())  # each node drawn once
    _assert_no_overlap(lay)
    _assert_shape(lay)
    columns = sorted({round(c.left) for c in lay.continued})
    assert len(columns) == lay.strips - 1 and all(c > lay.boxes[0].right for c in columns)


def test_warehouse_planner_picture_stays_readable():
    lay = layout(read_xml(REPO / "generated" / "warehouse.planner.xml"))
    assert lay.strips > 1
    assert lay.height < 6000 and lay.width < 6000  # one column: 1,162 x 19,645 px
    _assert_no_overlap(lay)
    _assert_shape(lay)


def test_retry_and_keep_running_are_drawn_with_what_they_do():
    act = leaf("Grab(cup)")
    retry = control("Inverter", control("KeepRunningUntilFailure", control("Inverter", act)))
    tree = control("Sequence", retry, control("ForceSuccess", leaf("Put(cup)")))
    lay = layout(tree, TOP_DOWN)
    labels = [b.label for b in lay.boxes]
    assert labels == ["→", RETRY_LABEL, "Grab(cup)",
                      "ForceSuccess: a failure counts as success", "Put(cup)"]
    assert "Inverter" not in " ".join(labels)
    assert "KeepRunningUntilFailure" in lay.boxes[1].title


def test_warehouse_backchain_is_drawn_left_right_and_compact():
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    lay = layout(tree)
    assert lay.orientation == LEFT_RIGHT
    assert lay.width < 4000 and lay.height < 5000
