"""Bounded work (docs/design.md §8): synthesis and verification stop at their limits with exit 1
("limit reached", with the figures reached) and leave no output file; the verifier's memory
per stored configuration stays small.

Limits on the command line: `generate --timeout`, `generate --max-nodes`,
`verify --max-configurations`, `verify --timeout`. The backward-chaining search-node limit
exists in the library (`synthesize(max_nodes=...)`) and is tested there."""

from __future__ import annotations

import re
import subprocess
import sys
import time
import tracemalloc

import pytest

from btsynth.bt.xml import read_xml
from btsynth.domain.load import load_domain
from btsynth.errors import EXIT_NEGATIVE, LimitReached
from btsynth.synth.backchain.expander import synthesize
from btsynth.task.ground import ground
from btsynth.task.regime import regime_for
from btsynth.verify.verifier import verify
from btsynth_cli.main import main
from tests.support.catalogue import DOMAINS_DIR, REPO, load_task

HOSPITAL = DOMAINS_DIR / "hospital.yaml"
WAREHOUSE = DOMAINS_DIR / "warehouse.yaml"


def run_cli(capsys, *argv) -> tuple[int, str]:
    code = main([str(a) for a in argv])
    return code, capsys.readouterr().err


def test_generate_timeout_is_limit_reached_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "tree.xml"
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", "backchain",
                        "--timeout", "1e-9", "-o", out)
    assert code == EXIT_NEGATIVE, err
    assert "limit reached" in err and re.search(r"\d", err), err
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_generate_planner_timeout_is_a_tool_timeout_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "tree.xml"
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", "planner",
                        "--timeout", "1e-9", "-o", out)
    assert code == 3 and "timed out" in err, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("value", ["0", "-5"])
def test_generate_refuses_a_timeout_that_is_not_positive(tmp_path, capsys, value):
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", "planner", "--timeout", value,
                        "-o", tmp_path / "tree.xml")
    assert code == 2, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("method", ["backchain", "planner"])
def test_generate_tree_size_limit_is_limit_reached_and_writes_nothing(tmp_path, capsys, method):
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", method, "--max-nodes", "20",
                        "-o", tmp_path / "tree.xml")
    assert code == EXIT_NEGATIVE, err
    assert re.search(r"limit reached: .* tree of [\d,]+ nodes, more than --max-nodes 20", err), err
    assert list(tmp_path.iterdir()) == []


def test_robust_generate_checks_the_size_of_a_tree_that_needs_no_round(tmp_path, capsys):
    # backward chaining's hospital tree converges at once (0 rounds): still bounded
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", "backchain", "--robust",
                        "--max-nodes", "100", "-o", tmp_path / "tree.xml")
    assert code == EXIT_NEGATIVE, err
    assert "more than --max-nodes 100" in err, err
    assert list(tmp_path.iterdir()) == []


def test_robust_generate_stops_at_the_tree_size_limit(tmp_path, capsys):
    code, err = run_cli(capsys, "generate", HOSPITAL, "--method", "planner", "--robust",
                        "--max-nodes", "130", "-o", tmp_path / "tree.xml")
    assert code == EXIT_NEGATIVE, err
    assert "limit reached: robust round" in err and "--max-nodes 130" in err, err
    assert list(tmp_path.iterdir()) == []


def test_verify_configuration_limit_is_limit_reached_with_figures(tmp_path, capsys):
    report = tmp_path / "report.json"
    code, err = run_cli(capsys, "verify", HOSPITAL, REPO / "generated" / "hospital.backchain.xml",
                        "--max-configurations", "100", "--json", report)
    assert code == EXIT_NEGATIVE, err
    assert "limit reached" in err and "100 configurations" in err, err
    assert not report.exists()


@pytest.mark.parametrize("value", ["0", "-1"])
def test_verify_refuses_a_configuration_limit_below_one(tmp_path, capsys, value):
    code, err = run_cli(capsys, "verify", HOSPITAL, REPO / "generated" / "hospital.backchain.xml",
                        "--max-configurations", value)
    assert code == 2 and "--max-configurations" in err, err


def blowup_spec(directory, objects: int = 40):
    """A skill with five parameters over `objects` objects: objects**5 ground instances."""
    names = ", ".join(f"o{i}" for i in range(objects))
    five = "{a: thing, b: thing, c: thing, d: thing, e: thing}"
    path = directory / "blowup.yaml"
    path.write_text(f"domain: blowup\ntypes: [thing]\nobjects:\n  thing: [{names}]\n"
                    f"predicates:\n  p: {five}\n  q: {{}}\nskills:\n  S:\n"
                    f"    parameters: {five}\n    preconditions: [q]\n"
                    f"    effects: [p(a, b, c, d, e)]\ninitial: [q]\n"
                    f"goal: [p(o1, o2, o3, o4, o5)]\n")
    return path


@pytest.mark.parametrize("command", ["validate", "generate"])
def test_grounding_limit_is_limit_reached_with_figures(tmp_path, capsys, command):
    spec = blowup_spec(tmp_path)
    out = tmp_path / "tree.xml"
    argv = [command, spec] + (["-o", out] if command == "generate" else [])
    code, err = run_cli(capsys, *argv)
    assert code == EXIT_NEGATIVE, err
    assert "grounding limit reached" in err and "102400000 bindings" in err, err
    assert not out.exists()


def test_backchain_node_limit_is_limit_reached_with_figures():
    task = load_task((WAREHOUSE,))
    with pytest.raises(LimitReached, match=r"limit reached.*\b1\b"):
        synthesize(task, max_nodes=1)


def test_verifier_memory_per_configuration_stays_small():
    """Peak traced memory of one verification over R, divided by the configurations stored:
    a few hundred bytes today; 2 KB would mean the default limit of 5 million
    configurations needs 10 GB."""
    spec = load_domain([str(WAREHOUSE)])
    task = ground(spec)
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    regime = regime_for(spec, "all", "any", "declared")
    tracemalloc.start()
    try:
        result = verify(task, tree, regime)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert result.configurations > 5000
    assert peak / result.configurations < 2000, (peak, result.configurations)


SWITCHES = """\
domain: switches
types: [switch]
objects:
  switch: [{switches}]
predicates:
  lit: {{s: switch}}
skills:
  TurnOn: {{parameters: {{s: switch}}, preconditions: [not lit(s)], effects: [lit(s)]}}
  TurnOff: {{parameters: {{s: switch}}, preconditions: [lit(s)], effects: [not lit(s)]}}
initial: []
goal: [lit(s1)]
"""


@pytest.fixture
def many_states(tmp_path):
    """22 independent switches: 4 million world states, a tree of 6 nodes."""
    spec = tmp_path / "switches.yaml"
    spec.write_text(SWITCHES.format(switches=", ".join(f"s{i}" for i in range(1, 23))))
    tree = tmp_path / "tree.xml"
    assert main(["generate", str(spec), "-o", str(tree)]) == 0
    return spec, tree


def test_verify_from_all_is_bounded_by_the_configuration_limit(many_states, capsys):
    spec, tree = many_states
    code, err = run_cli(capsys, "verify", spec, tree, "--from", "all",
                        "--max-configurations", "1000")
    assert code == EXIT_NEGATIVE, err
    assert "limit reached: more than 1,000 reachable world states" in err, err


def test_verify_timeout_is_limit_reached_with_figures(many_states, capsys):
    spec, tree = many_states
    code, err = run_cli(capsys, "verify", spec, tree, "--from", "all", "--timeout", "0.2")
    assert code == EXIT_NEGATIVE, err
    assert re.search(r"limit reached: --timeout ran out after enumerating [\d,]+ world states",
                     err), err


@pytest.mark.parametrize("value", ["0", "-3", "soon"])
def test_verify_refuses_a_timeout_that_is_not_positive(capsys, value):
    code, err = run_cli(capsys, "verify", HOSPITAL, REPO / "generated" / "hospital.backchain.xml",
                        "--timeout", value)
    assert code == 2 and "--timeout" in err, err


def _many_references(tree: str, copies: int) -> str:
    """A tree file whose main tree is a ReactiveFallback of `copies` SubTree references to
    the main tree of `tree` (a generated file): about `copies` times its size, expanded."""
    head, rest = tree.split('<BehaviorTree ID="MainTree">', 1)
    body, tail = rest.split("</BehaviorTree>", 1)
    main_tree = ('<BehaviorTree ID="MainTree"><ReactiveFallback>'
                 + '<SubTree ID="Body"/>' * copies + "</ReactiveFallback></BehaviorTree>")
    return f'{head}{main_tree}<BehaviorTree ID="Body">{body}</BehaviorTree>{tail}'


@pytest.mark.slow
def test_verify_of_a_million_node_tree_spends_its_time_on_what_it_ticks(tmp_path, capsys):
    """Nearly a million nodes once expanded (the reading limit), of which the search ticks
    the first copy: read, checked and verified in seconds (it took over two minutes and
    1.9 GB when every copy was read and compiled)."""
    source = (REPO / "generated" / "pick_place.backchain.xml").read_text(encoding="utf-8")
    tree = tmp_path / "many.xml"
    tree.write_text(_many_references(source, 10_900), encoding="utf-8")
    started = time.monotonic()
    code, err = run_cli(capsys, "verify", DOMAINS_DIR / "pick_place.yaml", tree,
                        "--max-configurations", "1000")
    assert code == 0, err
    assert time.monotonic() - started < 40


def test_simulate_from_all_is_bounded_by_its_state_limit(many_states, capsys):
    spec, tree = many_states
    code, err = run_cli(capsys, "simulate", spec, tree, "--from", "all", "--runs", "3",
                        "--max-states", "1000")
    assert code == EXIT_NEGATIVE, err
    assert "limit reached: more than 1,000 reachable world states to draw start states " \
           "from (raise --max-states, or start --from init)" in err, err


def test_simulate_timeout_bounds_drawing_the_start_states(many_states, capsys):
    """From all, 4 million reachable states: --timeout stops their enumeration, not the
    state limit (1,000,000 by default) seconds later."""
    spec, tree = many_states
    began = time.monotonic()
    code, err = run_cli(capsys, "simulate", spec, tree, "--from", "all", "--runs", "3",
                        "--timeout", "0.2")
    assert code == EXIT_NEGATIVE, err
    assert re.search(r"limit reached: --timeout ran out after enumerating [\d,]+ world states",
                     err), err
    assert time.monotonic() - began < 0.2 + 1.0


def test_simulate_timeout_bounds_the_runs_and_prints_no_report(capsys):
    code = main(["simulate", str(HOSPITAL), str(REPO / "generated" / "hospital.backchain.xml"),
                 "--runs", "10000000", "--timeout", "1"])  # enough for compiling on a busy machine
    out, err = capsys.readouterr()
    assert code == EXIT_NEGATIVE, err
    assert re.search(r"limit reached: --timeout ran out after [\d,]+ run\(s\) of 10,000,000$",
                     err.strip()), err
    assert out == ""


@pytest.mark.parametrize("value", ["0", "-3", "soon"])
def test_simulate_refuses_a_timeout_that_is_not_positive(capsys, value):
    code, err = run_cli(capsys, "simulate", HOSPITAL,
                        REPO / "generated" / "hospital.backchain.xml", "--timeout", value)
    assert code == 2 and "--timeout" in err, err


@pytest.mark.slow
def test_generate_planner_stops_at_its_timeout_counted_from_the_command_start(tmp_path):
    """In a process of its own: importing unified-planning and every planner call draw on the
    one --timeout, and the engine is stopped when it ends (the warehouse takes seconds)."""
    budget = 1.5
    # what the interpreter takes, on this machine's load, to start and import the planners
    # (drawn on the budget, but not interruptible): the bound below allows it once more
    began = time.monotonic()
    subprocess.run([sys.executable, "-c", "import unified_planning.shortcuts, up_fast_downward"],
                   check=True, timeout=120)
    loading = time.monotonic() - began
    began = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "btsynth_cli", "generate", str(WAREHOUSE),
                           "--method", "planner", "--timeout", str(budget),
                           "-o", str(tmp_path / "tree.xml")],
                          capture_output=True, text=True, timeout=120, check=False)
    took = time.monotonic() - began
    assert done.returncode == 3 and "--timeout budget" in done.stderr, done.stderr
    assert took < budget + loading + 1.0, (took, loading)  # start-up and exit, on a busy machine
    assert list(tmp_path.iterdir()) == []
