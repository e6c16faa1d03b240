"""A large search reports how far it got through the progress callback, and the verdict does
not depend on it."""

from __future__ import annotations

from btsynth.bt.xml import read_xml
from btsynth.progress import Step
from btsynth.synth.generate import Request, generate
from btsynth.task import statespace
from btsynth.task.regime import Regime
from btsynth.verify import explore
from btsynth.verify.verifier import verify
from tests.support.catalogue import DOMAINS_DIR, REPO, load_task
from tests.support.families import blocksworld, write_pair


def test_the_search_reports_configurations_explored(monkeypatch):
    task = load_task((DOMAINS_DIR / "warehouse.yaml",))
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    regime = Regime(start="all")
    quiet = verify(task, tree, regime)
    assert quiet.configurations > 4096 > quiet.states_considered
    monkeypatch.setattr(explore, "PROGRESS_EVERY", 1)  # at every check (each 4,096)
    steps: list[Step] = []
    heard = verify(task, tree, regime, progress=steps.append)
    assert (heard.verdict, heard.configurations) == (quiet.verdict, quiet.configurations)
    starts = quiet.states_considered
    expected = [starts] + [c for c in range(4096, quiet.configurations, 4096)]
    assert [s.done for s in steps] == expected
    assert steps[0].message == f"{starts:,} start configurations"
    assert all(s.total == 0 and s.message == f"{s.done:,} configurations explored"
               for s in steps[1:])


def test_enumerating_the_start_states_reports_the_world_states_found(monkeypatch, tmp_path):
    task = load_task(write_pair(blocksworld(6), tmp_path / "blocks"))
    tree = generate(task, Request(method="backchain")).tree
    regime = Regime(start="all")
    quiet = verify(task, tree, regime)
    assert quiet.states_considered > 4096
    monkeypatch.setattr(statespace, "PROGRESS_EVERY", 1)  # at every check (each 4,096 expanded)
    monkeypatch.setattr(explore, "PROGRESS_EVERY", 1)  # and the search's reports too
    steps: list[Step] = []
    heard = verify(task, tree, regime, progress=steps.append)
    assert (heard.verdict, heard.configurations, heard.region_of_attraction) == (
        quiet.verdict, quiet.configurations, quiet.region_of_attraction)
    found = [s for s in steps if s.message.endswith(" world states enumerated")]
    assert len(found) >= 2 and found[0].done == 1  # the first check sees the initial state
    assert [s.done for s in found] == sorted({s.done for s in found})
    assert all(s.total == 0 and s.message == f"{s.done:,} world states enumerated"
               and s.done <= quiet.states_considered for s in found)
    # all of them before the search of the configurations, which reports after them
    assert steps[:len(found)] == found
    assert steps[len(found)].message == f"{quiet.states_considered:,} start configurations"


def test_a_small_search_reports_nothing():
    task = load_task((DOMAINS_DIR / "warehouse.yaml",))
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    steps: list[Step] = []
    verify(task, tree, Regime(start="all"), progress=steps.append)
    assert steps == []


def test_the_symbolic_engine_reports_each_fixpoint_as_it_grows(monkeypatch):
    from btsynth.verify.symbolic import engine
    from btsynth.verify.symbolic.engines import verify_with

    task = load_task((DOMAINS_DIR / "warehouse.yaml",))
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    regime = Regime(start="all")
    monkeypatch.setattr(engine, "_ENUMERATED", 0)  # the start states closed by images
    quiet = verify_with("symbolic", task, tree, regime)
    assert quiet.engine == "symbolic"
    monkeypatch.setattr(engine, "PROGRESS_SECONDS", 0.0)  # every report is told
    steps: list[Step] = []
    heard = verify_with("symbolic", task, tree, regime, progress=steps.append).verification
    assert (heard.verdict, heard.configurations, heard.region_of_attraction) == (
        quiet.verification.verdict, quiet.verification.configurations,
        quiet.verification.region_of_attraction)
    stages = [s for s in steps if s.message.startswith("enumerating the start states, ")]
    assert stages and all(s.message.endswith(" BDD nodes") for s in stages)
    done = [s.done for s in stages]  # told before each image: each stage one or more times
    assert done == sorted(done) and set(done) == set(range(stages[0].total))
    depths = [s.done for s in steps if s.message.startswith("exploring the configurations")]
    assert depths == list(range(1, len(depths) + 1)) and len(depths) > 1
    closures = [s for s in steps if ", stage by stage, " in s.message]
    assert all(s.total == 0 for s in steps if s not in closures)


def test_a_run_shorter_than_the_report_interval_reports_nothing(monkeypatch):
    from btsynth.verify.symbolic import engine
    from btsynth.verify.symbolic.engines import verify_with

    task = load_task((DOMAINS_DIR / "warehouse.yaml",))
    tree = read_xml(REPO / "generated" / "warehouse.backchain.xml")
    monkeypatch.setattr(engine, "_ENUMERATED", 0)  # closures, layers: many chances to report
    # an interval no run here reaches, however loaded the machine (the default is 1 s)
    monkeypatch.setattr(engine, "PROGRESS_SECONDS", 3600.0)
    steps: list[Step] = []
    verify_with("symbolic", task, tree, Regime(start="all"), progress=steps.append)
    assert steps == []
