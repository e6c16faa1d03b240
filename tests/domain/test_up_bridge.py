"""Spec -> unified_planning Problem -> PDDL -> Problem round trips, planners on the
problems `to_problem` makes, and `btsynth export-pddl`."""

from __future__ import annotations

import dataclasses
import warnings

import pytest
from unified_planning.io import PDDLWriter
from unified_planning.shortcuts import OneshotPlanner

from btsynth.domain.load import load_domain
from btsynth.domain.model import Atom, TypeDecl, ancestry
from btsynth.domain.pddl_export import export_pddl
from btsynth.domain.up_bridge import ALLOWED_FEATURES, to_problem, up_type_names
from btsynth.errors import InputError
from btsynth.task.ground import ground
from btsynth_cli.main import main
from tests.support.catalogue import ALL_DOMAINS, domain_id, pddl_pair
from tests.support.spec_examples import PICK_AND_PLACE, plain


def written(spec, directory):
    """Write the spec's PDDL as export-pddl does; UP's writer (for its renamings) and the
    paths."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        writer = PDDLWriter(to_problem(spec))
        writer.get_domain(), writer.get_problem()  # the writer names items as it writes
    return writer, export_pddl(spec, str(directory))[0]


def ground_view(task, rename=lambda name: name):
    """A ground task as plain sets of names, `rename` applied to every PDDL name."""

    def atom(a: Atom) -> tuple:
        return (rename(a.predicate),) + tuple(rename(x) for x in a.args)

    def atoms(mask: int) -> frozenset:
        return frozenset(atom(a) for i, a in enumerate(task.atoms) if mask >> i & 1)

    skills = {(rename(s.skill),) + tuple(rename(x) for x in s.args):
              (atoms(s.pre_pos), atoms(s.pre_neg), atoms(s.add), atoms(s.delete))
              for s in task.skills}
    return {"atoms": frozenset(atom(a) for a in task.atoms), "skills": skills,
            "static": frozenset(atom(a) for a in task.static_true),
            "initial": atoms(task.initial), "goal": (atoms(task.goal_pos), atoms(task.goal_neg)),
            "goal_impossible": task.goal_impossible}


def check_round_trip(spec, tmp_path):
    original = plain(spec)
    writer, paths = written(original, tmp_path)
    reread = load_domain(paths)
    assert reread.domain == original.domain.lower()

    def back(name: str) -> str:
        return writer.get_item_named(name).name

    assert ground_view(ground(reread), back) == ground_view(ground(original))
    assert [back(s.name) for s in reread.skills] == [s.name for s in original.skills]
    types = up_type_names(original)
    # the writer may rename parameters
    for before, after in zip(original.skills, reread.skills, strict=True):
        assert [types[p.type] for p in before.parameters] == [p.type for p in after.parameters]
    assert {(back(o.name), o.type) for o in reread.objects} == \
           {(o.name, types[o.type]) for o in original.objects}


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=[domain_id(p) for p in ALL_DOMAINS])
def test_round_trip_of_shipped_domains(paths, tmp_path):
    check_round_trip(load_domain([str(p) for p in paths]), tmp_path)


def test_round_trip_of_design_example(tmp_path):
    path = tmp_path / "pp.yaml"
    path.write_text(PICK_AND_PLACE)
    out = tmp_path / "out"
    out.mkdir()
    check_round_trip(load_domain([str(path)]), out)


def test_problem_kind_is_plain_strips(tmp_path):
    path = tmp_path / "pp.yaml"
    path.write_text(PICK_AND_PLACE)
    problem = to_problem(load_domain([str(path)]))
    assert set(problem.kind.features) <= ALLOWED_FEATURES
    # a spec type called `object` beside other root types is not PDDL's root `object`
    assert sorted(t.name for t in problem.user_types) == ["location", "object_type"]


def test_ancestry_follows_parents_and_stops_at_a_cycle():
    parents = {"seat": "surface", "surface": "place", "place": None, "a": "b", "b": "a",
               "self": "self"}
    assert ancestry("seat", parents) == ("seat", "surface", "place")
    assert ancestry("place", parents) == ("place",)
    assert ancestry("undeclared", parents) == ("undeclared",)
    assert ancestry("a", parents) == ("a", "b", "a")
    assert ancestry("self", parents) == ("self", "self")


def test_user_types_are_made_parents_first_whatever_the_declaration_order(tmp_path):
    path = tmp_path / "pp.yaml"
    path.write_text(PICK_AND_PLACE)
    spec = load_domain([str(path)])
    types = (TypeDecl("seat", "surface"), TypeDecl("surface", "location"), *spec.types)
    fathers = {t.name: t.father.name if t.father else None
               for t in to_problem(dataclasses.replace(spec, types=types)).user_types}
    assert fathers == {"seat": "surface", "surface": "location", "location": None,
                       "object_type": None}


def solve(problem, directory, monkeypatch):
    """Fast Downward's translator writes `output.sas` into the working directory: run it
    in a private one, or concurrent runs read each other's tasks."""
    monkeypatch.chdir(directory)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with OneshotPlanner(name="fast-downward") as planner:
            return planner.solve(problem).plan


def run_plan(task, plan) -> int:
    state = task.initial
    for step in plan.actions:
        skill = task.skill(step.action.name, tuple(str(p) for p in step.actual_parameters))
        assert skill is not None and skill.applicable(state), str(step)
        state = skill.apply(state)
    return state


def test_fast_downward_solves_to_problem_of_a_yaml_spec(tmp_path, monkeypatch):
    path = tmp_path / "pp.yaml"
    path.write_text(PICK_AND_PLACE)
    spec = load_domain([str(path)])
    plan = solve(to_problem(spec), tmp_path, monkeypatch)
    task = ground(spec)
    assert plan is not None and task.goal_holds(run_plan(task, plan))


def test_fast_downward_solves_to_problem_of_a_pddl_pair(tmp_path, monkeypatch):
    spec = load_domain([str(p) for p in pddl_pair("blocksworld", "sussman")])
    task = ground(spec)
    plan = solve(to_problem(spec), tmp_path, monkeypatch)
    assert len(plan.actions) == 6 and task.goal_holds(run_plan(task, plan))


def test_export_pddl_cli(tmp_path, capsys):
    spec_path = tmp_path / "pp.yaml"
    spec_path.write_text(PICK_AND_PLACE)
    out = tmp_path / "pddl"
    assert main(["export-pddl", str(spec_path), "-o", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["domain.pddl", "problem.pddl"]
    first = (out / "domain.pddl").read_text()
    assert "(:action moveto" in first and "(:domain pick_and_place" in \
        (out / "problem.pddl").read_text()
    reread = load_domain([str(out / "domain.pddl"), str(out / "problem.pddl")])
    assert [s.name for s in reread.skills] == ["moveto", "pick", "place", "charge"]
    assert (reread.domain, reread.problem) == ("pick_and_place", "pick_and_place")
    assert main(["export-pddl", str(spec_path), "-o", str(out)]) == 0
    assert (out / "domain.pddl").read_text() == first  # deterministic
    captured = capsys.readouterr()
    assert "wrote" in captured.out and "written as" not in captured.out
    assert "export-pddl: action 'MoveTo' is written as 'moveto'" in captured.err


def test_export_pddl_reports_every_rename(tmp_path):
    spec = load_domain([str(_write(tmp_path, "pp.yaml", PICK_AND_PLACE))])
    paths, renames = export_pddl(spec, str(tmp_path / "pddl"))
    described = {r.describe() for r in renames}
    assert "type 'object' is written as 'object_type'" in described
    assert {("action", s.name, s.name.lower()) for s in spec.skills} <= \
        {(r.kind, r.spec_name, r.pddl_name) for r in renames}
    text = "".join(open(path).read() for path in paths)
    for rename in renames:  # each reported PDDL name is the one written
        assert rename.pddl_name in text
    unchanged = {o.name for o in spec.objects} - {r.spec_name for r in renames}
    assert unchanged and all(name in text for name in unchanged)


def test_export_pddl_of_lower_case_pddl_reports_nothing(tmp_path):
    spec = load_domain([str(p) for p in pddl_pair("blocksworld", "sussman")])
    assert export_pddl(spec, str(tmp_path / "pddl"))[1] == ()


def _write(directory, name, text):
    path = directory / name
    path.write_text(text)
    return path


def test_export_pddl_refuses_a_file_as_directory(tmp_path, capsys):
    spec_path = tmp_path / "pp.yaml"
    spec_path.write_text(PICK_AND_PLACE)
    assert main(["export-pddl", str(spec_path), "-o", str(spec_path)]) == 2
    assert "expected an output directory" in capsys.readouterr().err
    assert spec_path.read_text() == PICK_AND_PLACE


def test_export_pddl_refuses_to_overwrite_its_input(tmp_path):
    domain, problem = (str(p) for p in pddl_pair("blocksworld", "sussman"))
    copy_dir = tmp_path / "bw"
    copy_dir.mkdir()
    (copy_dir / "domain.pddl").write_text(open(domain).read())
    (copy_dir / "problem.pddl").write_text(open(problem).read())
    before = (copy_dir / "domain.pddl").read_text()
    with pytest.raises(InputError):
        export_pddl(load_domain([str(copy_dir / "domain.pddl"), str(copy_dir / "problem.pddl")]),
                    str(copy_dir), inputs=(str(copy_dir / "domain.pddl"),
                                           str(copy_dir / "problem.pddl")))
    assert (copy_dir / "domain.pddl").read_text() == before
