"""The shipped domains and example specs: they load, ground, are small enough to verify
exhaustively, have the bad weather they claim, and their goals are reachable."""

from __future__ import annotations

import pytest

from tests.support import families
from tests.support.catalogue import (
    ALL_DOMAINS,
    EXAMPLE_SPECS,
    PDDL_PAIRS,
    REPO,
    SHIPPED_YAML,
    domain_id,
    goal_reachable,
    load_task,
    pddl_pair,
    recoverable_states,
    spec_path,
    world_states,
)

MAX_WORLD_STATES = 5000  # exhaustive verification must stay cheap
REQUIRED_YAML = {"pick_place", "doors", "warehouse", "hospital", "assembly_cell"}


def _yaml_id(path):
    return path.stem


def test_catalogue_lists_the_shipped_domains():
    names = {p.stem for p in SHIPPED_YAML}
    assert REQUIRED_YAML <= names
    assert len(SHIPPED_YAML) >= 6
    assert SHIPPED_YAML == sorted(SHIPPED_YAML)
    assert pddl_pair("blocksworld", "sussman") in PDDL_PAIRS
    assert {d.parent.name for d, _ in PDDL_PAIRS} >= {"blocksworld", "gripper", "logistics"}
    assert len(ALL_DOMAINS) == len(SHIPPED_YAML) + len(PDDL_PAIRS)


def test_example_specs_are_listed():
    assert {"two_rooms", "unsolvable", "sussman", "conflict"} <= set(EXAMPLE_SPECS)
    assert spec_path("sussman").name == "sussman.yaml"
    with pytest.raises(KeyError):
        spec_path("no_such_spec")


@pytest.mark.parametrize("path", SHIPPED_YAML, ids=_yaml_id)
def test_shipped_yaml_has_bad_weather_and_a_verify_block(path):
    task = load_task((path,))
    spec = task.spec
    assert spec.contingencies, "no contingencies"
    assert any(s.failures for s in spec.skills), "no declared skill failures"
    assert spec.disturbances, "no disturbances"
    assert spec.verify is not None, "no verify: block"
    assert task.contingencies and task.disturbances
    assert any(s.failures for s in task.skills)


@pytest.mark.parametrize("path", SHIPPED_YAML, ids=_yaml_id)
def test_shipped_yaml_is_small_and_mostly_recoverable(path):
    task = load_task((path,))
    assert not task.goal_holds(task.initial), "the goal already holds at the start"
    assert goal_reachable(task)
    states = world_states(task)
    assert 10 <= len(states) <= MAX_WORLD_STATES
    good = recoverable_states(task, states)
    assert task.initial in good
    assert len(good) >= 0.9 * len(states), f"{len(states) - len(good)} unrecoverable states"


@pytest.mark.parametrize("path", SHIPPED_YAML, ids=_yaml_id)
def test_every_disturbance_and_failure_can_happen(path):
    task = load_task((path,))
    states = world_states(task)
    for disturbance in task.spec.disturbances:
        assert any(d.applicable(s) for d in task.disturbances if d.name == disturbance.name
                   for s in states), f"disturbance {disturbance.name} never applies"
    for skill in task.spec.skills:
        assert any(g.applicable(s) for g in task.skills if g.skill == skill.name
                   for s in states), f"skill {skill.name} never applies"


@pytest.mark.parametrize("paths", PDDL_PAIRS, ids=domain_id)
def test_pddl_pair_loads_and_its_goal_is_reachable(paths):
    task = load_task(paths)
    assert goal_reachable(task)
    assert not task.disturbances and not task.contingencies


@pytest.mark.parametrize("paths", PDDL_PAIRS, ids=domain_id)
def test_fast_downward_solves_pddl_pair(paths):
    plan = _fast_downward_plan(str(paths[0]), str(paths[1]))
    assert plan is not None and len(plan.actions) > 0


def test_yaml_sussman_matches_pddl_sussman():
    yaml_task = load_task((spec_path("sussman"),))
    pddl_task = load_task(pddl_pair("blocksworld", "sussman"))
    # 3 blocks, one hand: 13 arrangements with the hand empty, 9 with a block held
    assert len(world_states(yaml_task)) == len(world_states(pddl_task)) == 22
    assert goal_reachable(yaml_task) and goal_reachable(pddl_task)


def test_two_rooms_is_tiny_and_solvable():
    task = load_task((spec_path("two_rooms"),))
    assert len(world_states(task)) <= 8
    assert goal_reachable(task)
    assert task.contingencies and task.disturbances


def test_unsolvable_goal_is_unreachable():
    task = load_task((spec_path("unsolvable"),))
    assert not goal_reachable(task)
    assert not recoverable_states(task, world_states(task))


def test_conflict_is_solvable_and_orders_place_preconditions_badly():
    task = load_task((spec_path("conflict"),))
    assert goal_reachable(task)
    place = task.spec.skill("Place")
    assert [str(p.atom.predicate) for p in place.preconditions] == ["robot_at", "holding"]


@pytest.mark.parametrize("family,size", [("blocksworld", 3), ("blocksworld", 12),
                                         ("gripper", 2), ("gripper", 20),
                                         ("logistics", 1), ("logistics", 12)])
def test_families_are_deterministic_and_parse(family, size, tmp_path):
    pair = families.FAMILIES[family](size, 7)
    assert pair == families.FAMILIES[family](size, 7)
    domain, problem = families.write_pair(pair, tmp_path)
    from unified_planning.io import PDDLReader

    parsed = PDDLReader().parse_problem(str(domain), str(problem))
    assert parsed.goals


def test_blocksworld_family_varies_with_seed_and_is_solvable(tmp_path):
    problems = {families.blocksworld(6, seed).problem_text for seed in range(5)}
    assert len(problems) == 5
    domain, problem = families.write_pair(families.blocksworld(5, 3), tmp_path)
    assert _fast_downward_plan(str(domain), str(problem)) is not None


@pytest.mark.parametrize("family,size", [("blocksworld", 2), ("blocksworld", 15),
                                         ("gripper", 1), ("gripper", 21), ("logistics", 0)])
def test_families_refuse_sizes_out_of_range(family, size):
    with pytest.raises(ValueError):
        families.FAMILIES[family](size, 0)


def _fast_downward_plan(domain: str, problem: str):
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    parsed = PDDLReader().parse_problem(domain, problem)
    with OneshotPlanner(name="fast-downward") as planner:
        planner_result = planner.solve(parsed)
    return planner_result.plan


def test_yaml_over_pddl_keeps_the_pddl_skills_and_adds_bad_weather():
    plain = load_task(pddl_pair("delivery", "two_packages"))
    annotated = load_task((REPO / "domains" / "office_delivery.yaml",))
    # without battery_drains `charged` is static in the plain pair, so recharge never applies
    extra = {s.name for s in annotated.skills} - {s.name for s in plain.skills}
    assert {s.name for s in plain.skills} <= {s.name for s in annotated.skills}
    assert extra == {"recharge(charger)"}
    assert annotated.spec.skill("drive").duration == 2
    assert [f.name for f in annotated.spec.skill("pick-up").failures] == ["grasp_missed"]
    assert not plain.disturbances and annotated.disturbances
    # the disturbances only add states: everything the plain robot reaches stays reachable
    plain_worlds = {plain.describe(s) for s in world_states(plain)}
    annotated_worlds = {annotated.describe(s) for s in world_states(annotated)}
    assert plain_worlds < annotated_worlds


@pytest.mark.parametrize("family,size", [("blocksworld", 4), ("gripper", 3), ("logistics", 2)])
def test_family_problems_load_and_ground(family, size, tmp_path):
    domain, problem = families.write_pair(families.FAMILIES[family](size, 1), tmp_path)
    task = load_task((domain, problem))
    assert goal_reachable(task)
