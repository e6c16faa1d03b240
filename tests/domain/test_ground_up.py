"""Our grounding against unified-planning's own grounder ("up_grounder").

Like is compared with like. The UP problem carries neither failure outcomes nor
disturbances, which change atoms (so a predicate static for UP may not be static for us);
both sides therefore ground the spec with failures and disturbances removed. UP's grounder
folds equality and static fluents but does no reachability analysis, so its action set is
compared with our instantiation *before* reachability pruning
(`btsynth.domain.instantiate.instantiate_skills`). Reachability pruning is checked on its
own: every UP-grounded action that applies in some state reached by a breadth-first search
over UP's ground actions must be one of our kept ground skills.
"""

from __future__ import annotations

import warnings
from collections import deque

import pytest
from unified_planning.engines import CompilationKind
from unified_planning.engines.compilers import Grounder
from unified_planning.plans import ActionInstance

from btsynth.domain.instantiate import instantiate_skills
from btsynth.domain.load import load_domain
from btsynth.domain.model import Spec
from btsynth.domain.up_bridge import to_problem
from btsynth.task.ground import ground
from tests.support.catalogue import ALL_DOMAINS, domain_id
from tests.support.spec_examples import blocksworld_yaml, plain


def up_grounding(spec: Spec):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = Grounder().compile(to_problem(spec), CompilationKind.GROUNDING)
    actions = {}
    for action in result.problem.actions:
        original = result.map_back_action_instance(ActionInstance(action))
        key = (original.action.name, tuple(str(p) for p in original.actual_parameters))
        actions[key] = action
    return result.problem, actions


def literals(expressions) -> tuple[frozenset[str], frozenset[str]]:
    pos, neg, stack = set(), set(), list(expressions)
    while stack:
        e = stack.pop()
        if e.is_and():
            stack.extend(e.args)
        elif e.is_not():
            neg.add(str(e.arg(0)))
        elif e.is_fluent_exp():
            pos.add(str(e))
        else:
            assert e.is_true(), f"unexpected precondition {e}"
    return frozenset(pos), frozenset(neg)


def up_applicable_in_reachable_states(problem, actions) -> set:
    ops = []
    for key, action in actions.items():
        pos, neg = literals(action.preconditions)
        add = frozenset(str(e.fluent) for e in action.effects if e.value.is_true())
        delete = frozenset(str(e.fluent) for e in action.effects if e.value.is_false()) - add
        ops.append((key, pos, neg, add, delete))
    start = frozenset(str(k) for k, v in problem.explicit_initial_values.items() if v.is_true())
    seen, queue, applicable = {start}, deque([start]), set()
    while queue:
        state = queue.popleft()
        for key, pos, neg, add, delete in ops:
            if pos <= state and not neg & state:
                applicable.add(key)
                nxt = (state - delete) | add
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append(nxt)
    return applicable


def check_against_up(spec: Spec) -> None:
    spec = plain(spec)
    problem, up_actions = up_grounding(spec)
    ours = {(inst.name, inst.args) for inst in instantiate_skills(spec)}
    assert ours == set(up_actions)
    task = ground(spec)
    kept = {(s.skill, s.args) for s in task.skills}
    assert up_applicable_in_reachable_states(problem, up_actions) <= kept
    assert kept <= ours
    # every fluent atom of ours is changed by some UP ground action
    changed = {str(e.fluent) for a in up_actions.values() for e in a.effects}
    assert {_up_atom(a) for a in task.atoms} <= changed


def _up_atom(atom) -> str:
    return f"{atom.predicate}({', '.join(atom.args)})" if atom.args else atom.predicate


@pytest.mark.parametrize("paths", ALL_DOMAINS, ids=[domain_id(p) for p in ALL_DOMAINS])
def test_shipped_domains_against_up_grounder(paths):
    check_against_up(load_domain([str(p) for p in paths]))


def test_blocksworld_against_up_grounder(tmp_path):
    path = tmp_path / "bw.yaml"
    path.write_text(blocksworld_yaml(4))
    check_against_up(load_domain([str(path)]))
