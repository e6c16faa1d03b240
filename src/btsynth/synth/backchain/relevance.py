"""The part of the world a goal needs: skills over the objects a relaxed plan uses.

From the goal backwards, each atom that does not hold initially is supported by its cheapest
achiever under the delete relaxation (h_add from the initial state, computed once per world by
`WorldAnalysis`), whose preconditions are supported in turn: a relaxed plan. The objects the
goal and that relaxed plan mention are the relevant objects; the relevant skills are the
ground skills whose arguments are all relevant objects. A search restricted to them finds
plans that are plans of the whole task (the skills are the same ground skills); when it finds
none, the caller searches the whole task.
"""

from __future__ import annotations

from btsynth.synth.backchain.analysis import WorldAnalysis
from btsynth.synth.backchain.literals import bits
from btsynth.synth.backchain.reachability import INF
from btsynth.task.ground import GroundTask


def relaxed_plan(task: GroundTask, analysis: WorldAnalysis, goal_pos: int) -> tuple[int, ...]:
    """Skills of a relaxed plan from the initial state to the goal's positive atoms, found
    backwards from the goal through cheapest achievers (sorted skill indices)."""
    costs = analysis.costs_from(task.initial)
    chosen: set[int] = set()
    supported: set[int] = set()
    pending = [i for i in bits(goal_pos) if not task.initial >> i & 1]
    while pending:
        atom = pending.pop()
        if atom in supported:
            continue
        supported.add(atom)
        best, best_cost = None, INF
        for k in analysis.adders[atom]:
            pre = analysis.preconditions(k)
            total = task.skills[k].cost + sum(costs[p] for p in pre)
            if total < best_cost:
                best, best_cost = k, total
        if best is None:
            continue  # unreachable; the caller's proofs report it
        chosen.add(best)
        pending.extend(p for p in analysis.preconditions(best)
                       if not task.initial >> p & 1 and p not in supported)
    return tuple(sorted(chosen))


def relevant_skills(task: GroundTask, analysis: WorldAnalysis) -> frozenset[int]:
    """Ground skills whose arguments are all among the relevant objects: those of the goal,
    of every skill that achieves a goal literal, and of a relaxed plan for the preconditions
    of each of those skills (so each way of achieving a goal literal can be completed)."""
    goal = task.goal_pos | task.goal_neg
    objects = {arg for i in bits(goal) for arg in task.atoms[i].args}
    first = {k for i in bits(task.goal_pos) if not task.initial >> i & 1
             for k in analysis.adders[i]}
    first |= {k for i in bits(task.goal_neg) if task.initial >> i & 1
              for k in analysis.deleters[i]}
    needed = 0
    for k in first:
        objects.update(task.skills[k].args)
        needed |= task.skills[k].pre_pos
    for k in relaxed_plan(task, analysis, needed | task.goal_pos):
        objects.update(task.skills[k].args)
    return frozenset(k for k, args in enumerate(analysis.skill_objects) if args <= objects)
