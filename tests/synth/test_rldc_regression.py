"""RLDC regression, chaining and the parallel partial order, on hand-made ground skills."""

from btsynth.synth.planner import rldc
from btsynth.task.ground import GroundSkill

A, B, C, D, E = (1 << i for i in range(5))


def skill(name, pre_pos=0, pre_neg=0, add=0, delete=0):
    return GroundSkill(name, (), pre_pos, pre_neg, add, delete)


# a chain: a1 needs A, makes B, deletes A; a2 needs B, makes C; goal C and not A
A1 = skill("a1", pre_pos=A, add=B, delete=A)
A2 = skill("a2", pre_pos=B, add=C)
GOAL = (C, A)


def test_regression_is_pre_union_condition_minus_add():
    assert rldc.regress(A2, (C | D, 0)) == (B | D, 0)
    assert rldc.regress(A1, (B | D, A)) == (A | D, 0)  # a1 deletes A: "not A" is its doing


def test_regressed_conditions_end_with_the_goal():
    conditions = rldc.regressed_conditions((A1, A2), GOAL)
    assert conditions == ((A, 0), (B, A), GOAL)


def test_chain_steps_closest_to_goal_first_with_one_based_numbers():
    steps = rldc.chain_steps((A1, A2), GOAL)
    assert [(s.rank, s.skills[0].skill, s.numbers) for s in steps] == [(1, "a2", (2,)),
                                                                      (2, "a1", (1,))]
    assert steps[0].condition == (B, A)


def test_good_weather_end_skips_done_steps_and_detects_dead_ends():
    steps = rldc.chain_steps((A1, A2), GOAL)
    assert rldc.good_weather_end(steps, GOAL, A) == C | B
    assert rldc.good_weather_end(steps, GOAL, B) == B | C  # a1 skipped
    assert rldc.good_weather_end(steps, GOAL, D) is None  # no step applies


def test_merge_chains_orders_by_rank_and_drops_repeats():
    other = (skill("b1", pre_pos=D, add=B), A2)
    merged = rldc.merge_chains([rldc.chain_steps((A1, A2), GOAL), rldc.chain_steps(other, GOAL)])
    assert [s.skills[0].skill for s in merged] == ["a2", "a1", "b1"]
    assert rldc.good_weather_end(merged, GOAL, D) == B | C | D


def test_partial_order_links_and_threats():
    mover = skill("move", pre_pos=A, add=B, delete=A)
    light = skill("light", pre_neg=D, add=D)
    user = skill("use", pre_pos=B | D, add=C)
    assert rldc.partial_order((mover, light, user)) == ((0, 2), (1, 2))
    assert rldc.layers((mover, light, user)) == ((0, 1), (2,))
    thief = skill("steal", pre_pos=B, delete=B)  # deletes what `use` reads: a threat
    assert (0, 1) in rldc.partial_order((user, thief))


def test_parallel_steps_regress_through_whole_layers():
    mover = skill("move", pre_pos=A, add=B, delete=A)
    light = skill("light", pre_neg=D, add=D)
    user = skill("use", pre_pos=B | D, add=C)
    steps = rldc.parallel_steps((mover, light, user), (C, 0))
    assert [s.numbers for s in steps] == [(3,), (1, 2)]
    assert steps[0].condition == (B | D, 0)
    assert steps[1].condition == (A, D)
    assert steps[1].frame == (0, 0)
