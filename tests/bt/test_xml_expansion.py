"""SubTree expansion is bounded in size and depth, checked before expanding (time
proportional to the file, not to the expanded tree); a deep tree reads without recursion."""

from __future__ import annotations

import tracemalloc

import pytest

from btsynth.bt import xml_read
from btsynth.bt.control import MAX_DEPTH, compile_program
from btsynth.bt.nodes import Status, depth, size
from btsynth.bt.scripted import _ScriptedBinding, compile_scripted
from btsynth.bt.xml import read_xml_text
from btsynth.errors import InputError


def chain(n: int, wrap: bool = True) -> str:
    """T0 -> T1 -> ... -> T(n-1): each a Sequence around a SubTree of the next (or the bare
    SubTree, `wrap=False`); the last one an AlwaysSuccess."""
    trees = []
    for i in range(n):
        inner = f'<SubTree ID="T{i + 1}"/>' if i + 1 < n else "<AlwaysSuccess/>"
        body = f"<Sequence>{inner}</Sequence>" if wrap else inner
        trees.append(f'<BehaviorTree ID="T{i}">\n{body}\n</BehaviorTree>')
    return f'<root BTCPP_format="4" main_tree_to_execute="T0">{"".join(trees)}</root>'


def diamond(n: int) -> str:
    """n definitions, each a Sequence of two SubTree references to the next: 2^(n-1) leaves."""
    trees = []
    for i in range(n):
        body = (f'<Sequence><SubTree ID="T{i + 1}"/><SubTree ID="T{i + 1}"/></Sequence>'
                if i + 1 < n else "<AlwaysSuccess/>")
        trees.append(f'<BehaviorTree ID="T{i}">\n{body}\n</BehaviorTree>')
    return f'<root BTCPP_format="4" main_tree_to_execute="T0">\n{"".join(trees)}</root>'


@pytest.mark.parametrize("n", [20, 40, 60, 200])
def test_an_exponential_subtree_expansion_is_refused_before_expanding(n):
    with pytest.raises(InputError) as caught:
        read_xml_text(diamond(n), "dag.xml")
    error = caught.value
    assert error.file == "dag.xml" and error.line is not None
    assert f"more than {xml_read.MAX_READ_TREE_NODES:,} nodes" in error.message


def test_a_diamond_under_the_limit_expands_to_its_full_size(monkeypatch):
    tree = read_xml_text(diamond(8), "dag.xml")
    # size(T7) = 1 and size(Ti) = 3 + 2 size(Ti+1) (a Sequence, two SubTree nodes, two copies)
    assert size(tree) == 2 ** 9 - 3
    monkeypatch.setattr(xml_read, "MAX_READ_TREE_NODES", size(tree) - 1)
    with pytest.raises(InputError, match="expands to more than"):
        read_xml_text(diamond(8), "dag.xml")


@pytest.mark.parametrize("n", [330, 5000])
def test_a_subtree_chain_deeper_than_the_limit_is_refused_without_recursion_error(n):
    with pytest.raises(InputError) as caught:
        read_xml_text(chain(n), "chain.xml")
    assert f"nested deeper than {MAX_DEPTH} levels" in caught.value.message
    assert caught.value.line is not None


def test_a_chain_just_under_the_depth_limit_reads():
    tree = read_xml_text(chain(MAX_DEPTH // 2), "chain.xml")  # 400 levels
    assert depth(tree) == MAX_DEPTH
    flat = read_xml_text(chain(MAX_DEPTH, wrap=False), "flat.xml")  # SubTree in SubTree
    assert depth(flat) == MAX_DEPTH
    with pytest.raises(InputError, match="deeper than"):
        read_xml_text(chain(MAX_DEPTH + 1, wrap=False), "flat.xml")


def test_cycles_and_missing_references_are_still_named():
    text = chain(3).replace('<SubTree ID="T3"/>', '<SubTree ID="T0"/>').replace(
        "<AlwaysSuccess/>", '<SubTree ID="T0"/>')
    with pytest.raises(InputError, match="includes itself"):
        read_xml_text(text, "cycle.xml")
    with pytest.raises(InputError, match="no BehaviorTree with ID 'T9'"):
        read_xml_text(chain(3).replace('ID="T2"/>', 'ID="T9"/>'), "missing.xml")


def test_a_definition_referred_to_twice_is_read_once_and_shared():
    tree = read_xml_text(diamond(8), "dag.xml")
    first, second = tree.children  # T0's Sequence: two SubTree references to T1
    assert first.children[0] is second.children[0]


def test_a_large_shared_tree_is_compiled_only_as_far_as_it_is_ticked():
    """2^14 actions through 15 definitions: reading and checking it take time and memory
    in proportion to the file and its leaves; compiling generates a handful of functions,
    and a tick compiles the path it takes."""
    text = diamond(15).replace("<AlwaysSuccess/>", "<A/>").replace(
        "</root>", '<TreeNodesModel><Action ID="A"/></TreeNodesModel></root>')
    tracemalloc.start()
    try:
        tree = read_xml_text(text, "dag.xml")
        program = compile_program(tree, _ScriptedBinding())
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert program.slots == 2 ** 14 + 2 ** 14 - 1  # every action and every Sequence
    assert program.source.count("def ") < 10, program.source
    assert peak < 12_000_000, peak  # compiled at once, it took over 60 MB
    exe = compile_scripted(tree)
    log: list = []
    status, _ = exe.tick(exe.initial_memory, lambda i: Status.RUNNING, log)
    assert status is Status.RUNNING and log == [("start", 0)]
