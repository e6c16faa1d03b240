"""`btsynth compare`: every figure of the JSON report, recomputed independently."""

from __future__ import annotations

import json

import pytest

from btsynth.app import compare as comparison
from btsynth.app import compare_output as output
from btsynth.bt.nodes import BUILTINS, Category
from btsynth.sim.montecarlo import OurEngine, simulate
from btsynth.synth.generate import Request, generate
from btsynth.task.regime import Regime
from btsynth.verify.verifier import verify
from btsynth_cli.main import main
from tests.support.catalogue import load_task, spec_path

RUNS, SEED = 40, 7
REQUESTS = {
    "backchain": Request(method="backchain"),
    "planner": Request(method="planner", shape="rldc"),
    "planner_robust": Request(method="planner", shape="rldc", robust=True),
    "backchain_robust_all": Request(method="backchain", robust=True, start="all"),
    "sequence": Request(method="planner", shape="sequence"),
}
REGIMES = {"nominal": ("none", "none"), "failures": ("declared", "none"),
           "disturbances": ("none", "declared"), "both": ("declared", "declared")}


@pytest.fixture(scope="module")
def two_rooms_json(tmp_path_factory):
    out = tmp_path_factory.mktemp("compare")
    paths = {"json": out / "report.json", "markdown": out / "report.md",
             "plot": out / "report.png"}
    code = main(["compare", str(spec_path("two_rooms")), "--runs", str(RUNS), "--seed",
                 str(SEED), "--quiet", "--json", str(paths["json"]), "--markdown",
                 str(paths["markdown"]), "--plot", str(paths["plot"])])
    assert code == 0
    return json.loads(paths["json"].read_text()), paths


@pytest.fixture(scope="module")
def two_rooms_task():
    return load_task((spec_path("two_rooms"),))


def test_json_has_every_method_and_key(two_rooms_json):
    report, _ = two_rooms_json
    assert report["domain"] == "two_rooms"
    assert (report["mission_start"], report["region_start"]) == ("init", "all")
    assert (report["runs"], report["seed"]) == (RUNS, SEED)
    assert list(report["methods"]) == ["backchain", "planner", "planner_robust",
                                       "backchain_robust_all", "sequence"]
    assert report["recommendation"]["method"] in report["methods"]
    assert report["recommendation"]["reason"].startswith("recommended: ")
    keys = {"synthesis_seconds", "nodes", "depth", "conditions", "actions", "verdicts",
            "region_of_attraction", "states_considered", "worst_case_ticks", "mean_ticks",
            "success_rate"}
    for method in report["methods"].values():
        assert keys <= set(method)
        assert method["available"] is True
        assert list(method["verdicts"]) == list(REGIMES)


@pytest.mark.parametrize("method", list(REQUESTS))
def test_json_figures_match_separately_computed_ones(two_rooms_json, two_rooms_task, method):
    report, _ = two_rooms_json
    got = report["methods"][method]
    tree = generate(two_rooms_task, REQUESTS[method]).tree
    nodes = list(tree.walk())
    assert got["nodes"] == len(nodes)
    assert got["depth"] == _depth(tree)
    assert got["conditions"] == sum(1 for n in nodes if n.category is Category.CONDITION)
    assert got["actions"] == sum(1 for n in nodes if n.category is Category.ACTION
                                 and n.kind not in BUILTINS)
    assert got["synthesis_seconds"] > 0
    for name, (failures, disturbances) in REGIMES.items():
        mission = verify(two_rooms_task, tree, Regime("init", failures, disturbances))
        region = verify(two_rooms_task, tree, Regime("all", failures, disturbances))
        assert got["verdicts"][name] == mission.verdict
        assert got["worst_case_ticks"][name] == mission.worst_case_ticks
        assert got["region_of_attraction"][name] == region.region_of_attraction
        assert got["states_considered"][name] == region.states_considered
        assert got["region_verdicts"][name] == region.verdict
    both = Regime("init", "declared", "declared")  # two_rooms' verify: block starts at init
    runs = simulate(OurEngine(tree, two_rooms_task, both), two_rooms_task, both, runs=RUNS,
                    seed=SEED)
    assert got["success_rate"] == runs.success_rate
    assert got["mean_ticks"] == runs.mean_ticks()


def _depth(node) -> int:
    return 1 + max((_depth(c) for c in node.children), default=0)


def test_sequence_baseline_is_weaker_than_the_robust_trees(two_rooms_json):
    methods = two_rooms_json[0]["methods"]
    assert methods["backchain"]["verdicts"]["both"] == "converges"
    assert methods["sequence"]["verdicts"]["both"] == "does_not_converge"
    assert methods["sequence"]["success_rate"] < methods["backchain"]["success_rate"]


def test_markdown_and_plot_are_written(two_rooms_json):
    _, paths = two_rooms_json
    markdown = paths["markdown"].read_text()
    assert markdown.startswith("# Comparison: two_rooms")
    for title in ("backward chaining", "planner RLDC", "good-weather sequence"):
        assert title in markdown
    assert "| region of attraction (both, from all) |" in markdown
    assert "recommended:" in markdown
    assert paths["plot"].read_bytes().startswith(b"\x89PNG\r\n\x1a\n")


@pytest.fixture(scope="module")
def two_rooms_report(two_rooms_task):
    return comparison.compare(two_rooms_task, comparison.CompareOptions(runs=5, seed=1))


def test_text_fits_100_columns_and_ends_with_a_recommendation(two_rooms_report):
    lines = output.as_text(two_rooms_report).splitlines()
    assert all(len(line) <= output.TEXT_WIDTH for line in lines)
    rule = next(i for i, line in enumerate(lines) if set(line) == {"-", " "})
    header = " ".join(lines[:rule])
    for title in ("backward", "chaining", "RLDC", "sequence"):
        assert title in header
    assert any(line.startswith("  both ") and "converges" in line for line in lines)
    assert "start states from which the tree always reaches the goal" in " ".join(lines)
    last_paragraph = lines[len(lines) - lines[::-1].index(""):]
    recommendation = output.recommend(two_rooms_report)
    assert " ".join(last_paragraph) == recommendation.text
    assert recommendation.text.startswith("recommended: ")


def test_wide_text_has_one_line_per_row(two_rooms_report):
    wide = output.as_text(two_rooms_report, width=None).splitlines()
    assert any("backward chaining, robust from all" in line for line in wide)
    assert max(len(line) for line in wide) > output.TEXT_WIDTH


def test_narrow_text_splits_the_trees_into_blocks(two_rooms_report):
    lines = output.as_text(two_rooms_report, width=60).splitlines()
    assert all(len(line) <= 60 for line in lines)
    assert sum(1 for line in lines if line.startswith("  nodes")) >= 2


def test_recommendation_is_the_smallest_converging_tree_then_fewest_ticks():
    def method(key, nodes, verdict, ticks):
        results = tuple(comparison.RegimeResult(r.name, verdict, ticks, 1, 1, verdict)
                        for r in comparison.REGIMES)
        return comparison.MethodReport(comparison.CompareMethod(key, key, Request()), "", 0.1,
                                       comparison.TreeFigures(nodes, 2, 1, 1),
                                       results, 1.0, 3.0)

    def report(*methods):
        return comparison.CompareReport("d", "d.yaml", comparison.Settings(), methods)

    chosen = output.recommend(report(method("big", 50, "converges", 3),
                                         method("small_slow", 10, "converges", None),
                                         method("small_fast", 10, "converges", 4),
                                         method("tiny_wrong", 3, "does_not_converge", 1)))
    assert chosen.method == "small_fast"
    assert "smallest tree (10 nodes)" in chosen.text and "fewest worst-case ticks" in chosen.text
    assert "failures declared, disturbances declared" in chosen.text
    none = output.recommend(report(method("wrong", 3, "does_not_converge", 1)))
    assert none.method is None and none.text.startswith("recommended: none")


def test_recommendation_follows_the_declared_regime():
    settings = comparison.Settings(Regime(failures="none", disturbances="none"))
    assert output.declared_regime(settings).name == "nominal"
    settings = comparison.Settings(Regime(failures="any", disturbances="declared"))
    assert output.declared_regime(settings).name == "both"


def test_totals_note_says_why_regimes_count_different_states(two_rooms_report):
    counts = {r.regime: r.states_considered for r in two_rooms_report.methods[0].regimes}
    note = output.totals_note(two_rooms_report)
    assert "from init: 1 start state" in note
    for regime, count in counts.items():
        assert f"{count} (" in note and regime in note
    assert ("differ between regimes" in note) == (len(set(counts.values())) > 1)


def test_compare_is_deterministic_apart_from_timings(two_rooms_task):
    first = comparison.compare(two_rooms_task, comparison.CompareOptions(runs=10, seed=3))
    second = comparison.compare(two_rooms_task, comparison.CompareOptions(runs=10, seed=3))
    assert output.table_rows(first, timings=False) == \
        output.table_rows(second, timings=False)


def test_a_method_without_a_tree_is_reported_not_raised(two_rooms_task):
    missing = comparison.CompareMethod(
        "planner", "planner RLDC", Request("planner", engine="no-such-planner"))
    settings = comparison.Settings(options=comparison.CompareOptions(runs=5))
    report = comparison.method_report(two_rooms_task, missing, settings, lambda m: None)
    assert not report.available
    assert "no-such-planner" in report.reason
    as_json = output.as_json(comparison.CompareReport("two_rooms", "x", settings, (report,)))
    assert as_json["methods"]["planner"]["nodes"] is None
    assert as_json["methods"]["planner"]["verdicts"] is None


def test_unsolvable_domain_reports_every_method_and_exits_1(tmp_path, capsys):
    out = tmp_path / "r.json"
    code = main(["compare", str(spec_path("unsolvable")), "--runs", "3", "--quiet", "--json",
                 str(out)])
    assert code == 1
    methods = json.loads(out.read_text())["methods"]
    assert all(not m["available"] and m["reason"] for m in methods.values())
    assert "no tree" in capsys.readouterr().out


def test_progress_goes_to_stderr(tmp_path, capsys):
    assert main(["compare", str(spec_path("two_rooms")), "--runs", "3"]) == 0
    captured = capsys.readouterr()
    assert "compare: [1/30] backchain: synthesizing" in captured.err
    assert "compare:" not in captured.out


@pytest.mark.parametrize("argv, message", [
    (["--plot", "chart.svg"], "--plot: expected a .png"),
    (["--runs", "0"], "--runs: expected at least 1"),
])
def test_bad_options_exit_2(tmp_path, capsys, argv, message):
    assert main(["compare", str(spec_path("two_rooms")), *argv]) == 2
    assert message in capsys.readouterr().err


def test_recommendation_names_a_tree_with_a_wider_region():
    def method(key, nodes, region):
        results = tuple(comparison.RegimeResult(r.name, "converges", 3, region, 10, "x")
                        for r in comparison.REGIMES)
        return comparison.MethodReport(comparison.CompareMethod(key, key, Request()), "", 0.1,
                                       comparison.TreeFigures(nodes, 2, 1, 1),
                                       results, 1.0, 3.0)

    report = comparison.CompareReport("d", "d.yaml", comparison.Settings(),
                                      (method("small", 5, 4), method("universal", 50, 10)))
    text = output.recommend(report).text
    assert text.startswith("recommended: small, because")
    assert text.endswith("If runs may start in any reachable world state: universal reaches "
                         "the goal from 10/10 of them (small: 4/10).")
    same = comparison.CompareReport("d", "d.yaml", comparison.Settings(),
                                    (method("small", 5, 10), method("universal", 50, 10)))
    assert "If runs may start" not in output.recommend(same).text
