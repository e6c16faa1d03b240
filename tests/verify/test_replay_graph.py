"""`verify --replay btcpp` (counterexamples re-enacted in BehaviorTree.CPP) and
`verify --graph` (the closed loop as GraphML, read back with networkx)."""

from __future__ import annotations

import dataclasses
import json

import networkx as nx
import pytest

from btsynth.errors import EXIT_TOOL_FAILED, ToolError
from btsynth.verify.replay import replay_counterexamples
from btsynth.verify.verifier import LIVELOCK, verify
from btsynth_cli.main import main
from tests.support.catalogue import TREES_DIR, spec_path
from tests.support.livelock_cases import load_case, write_case


def test_replay_confirms_the_lasso_in_btcpp(tmp_path, capsys):
    spec, tree = write_case(tmp_path, "exit_on_failure")
    assert main(["verify", spec, tree, "--replay", "btcpp"]) == 1  # does not converge
    out = capsys.readouterr().out
    assert ("replay in BehaviorTree.CPP: livelock counterexample, 3 step(s), then its loop "
            "of 2 step(s) once more: 5 tick(s), every root status and world state as "
            "verified") in out


def test_replay_of_a_converging_tree_has_nothing_to_do(capsys):
    spec, tree = spec_path("conflict"), TREES_DIR / "conflict_rldc.xml"
    assert main(["verify", str(spec), str(tree), "--replay", "btcpp"]) == 0
    assert "no counterexample to replay (the tree converges)" in capsys.readouterr().out


@pytest.mark.parametrize("tamper", ["status", "world"])
def test_a_replay_difference_is_a_tool_failure_at_its_step(tmp_path, tamper):
    task, tree = load_case(tmp_path, "exit_on_failure")
    result = verify(task, tree)
    livelock = result.violations[0]
    steps = list(livelock.counterexample)
    if tamper == "status":
        steps[1] = dataclasses.replace(steps[1], status="SUCCESS")
    else:
        steps[1] = dataclasses.replace(steps[1], world_after=("g",))
    forged = dataclasses.replace(result, violations=(
        dataclasses.replace(livelock, counterexample=tuple(steps)),))
    with pytest.raises(ToolError) as error:
        replay_counterexamples(task, tree, forged, "btcpp")
    assert error.value.exit_code == EXIT_TOOL_FAILED
    assert "differs at step 2" in str(error.value)


def test_graphml_has_the_counts_the_json_reports(tmp_path):
    spec, tree = str(spec_path("two_rooms")), str(TREES_DIR / "two_rooms_sequence.xml")
    graph_path, json_path = tmp_path / "loop.graphml", tmp_path / "result.json"
    assert main(["verify", spec, tree, "--from", "all", "--graph", str(graph_path),
                 "--json", str(json_path)]) == 1
    data = json.loads(json_path.read_text())
    g = nx.read_graphml(graph_path, force_multigraph=True)
    nodes = dict(g.nodes(data=True))
    configurations = [n for n, a in nodes.items() if a["kind"] == "configuration"]
    edges = [a for _, _, a in g.edges(data=True)]
    assert len(configurations) == data["configurations"] > 10
    assert sum(a["kind"] == "tick" for a in edges) == data["tick_edges"]
    assert sum(a["kind"] == "disturbance" for a in edges) == data["disturbance_edges"] > 0
    assert sum(a["kind"] == "configuration" and a["start"] for a in nodes.values()) \
        == data["states_considered"]
    marked = {a["violation"] for a in nodes.values()} - {""}
    kinds = {v["kind"] for v in data["violations"]}
    assert kinds and {k for k in marked if not k.endswith("_source")} == kinds
    for violation in data["violations"]:
        if violation["kind"] != LIVELOCK:
            sources = sum(a["violation"] == f"{violation['kind']}_source"
                          for a in nodes.values())
            assert sources == violation["count"]
    # every configuration has exactly one nominal tick
    nominal = [u for u, _, a in g.edges(data=True) if a["kind"] == "tick" and a["nominal"]]
    assert sorted(nominal) == sorted(configurations)


def test_graphml_of_a_livelock_marks_its_configurations(tmp_path):
    spec, tree = write_case(tmp_path, "exit_on_failure")
    graph_path, json_path = tmp_path / "loop.graphml", tmp_path / "result.json"
    assert main(["verify", spec, tree, "--graph", str(graph_path),
                 "--json", str(json_path)]) == 1
    data = json.loads(json_path.read_text())
    g = nx.read_graphml(graph_path, force_multigraph=True)
    livelocked = [n for n, a in g.nodes(data=True) if a.get("violation") == LIVELOCK]
    assert len(livelocked) == data["violations"][0]["count"] == 3


def test_graph_above_the_size_limit_is_refused(tmp_path, capsys):
    spec, tree = write_case(tmp_path, "exit_on_failure")
    graph_path = tmp_path / "loop.graphml"
    assert main(["verify", spec, tree, "--graph", str(graph_path),
                 "--graph-max-nodes", "3"]) == 1
    assert "more than the 3 a graph file may hold" in capsys.readouterr().err
    assert not graph_path.exists()


def test_graph_over_an_input_is_refused(tmp_path, capsys):
    spec, tree = write_case(tmp_path, "exit_on_failure")
    before = open(tree).read()
    assert main(["verify", spec, tree, "--graph", tree]) == 2
    assert "is also an input" in capsys.readouterr().err
    assert open(tree).read() == before
