"""The cost of an optimal planner's plan, through unified-planning: the reference the
household tests and `benchmarks/household.py` compare a tree's nominal cost with."""

from __future__ import annotations

import os
import sys
import tempfile
import warnings

from btsynth.domain.model import Spec


def optimal_cost(spec: Spec, engine: str, timeout: float) -> float | None:
    """Cost of the plan an optimal unified-planning engine finds (None: none in time)."""
    from unified_planning.engines import PlanGenerationResultStatus
    from unified_planning.model.metrics import MinimizeActionCosts
    from unified_planning.shortcuts import OneshotPlanner

    from btsynth.domain.up_bridge import to_problem

    problem = to_problem(spec)
    expressions = problem.environment.expression_manager
    problem.add_quality_metric(MinimizeActionCosts(
        {problem.action(s.name): _number(expressions, s.cost) for s in spec.skills}))
    problem.environment.credits_stream = None
    costs = {s.name: s.cost for s in spec.skills}
    here = os.getcwd()
    with tempfile.TemporaryDirectory() as scratch, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        os.chdir(scratch)  # the planner writes its files into the working directory
        try:
            with OneshotPlanner(name=engine) as planner:
                result = planner.solve(problem, timeout=timeout)
        finally:
            os.chdir(here)
    if result.status != PlanGenerationResultStatus.SOLVED_OPTIMALLY or result.plan is None:
        print(f"  {engine}: {result.status.name}", file=sys.stderr)
        return None
    return sum(costs[a.action.name] for a in result.plan.actions)


def _number(expressions, value: float):
    """An integer cost as an integer (Fast Downward takes integer costs only)."""
    if float(value).is_integer():
        return expressions.Int(int(value))
    from fractions import Fraction

    return expressions.Real(Fraction(value).limit_denominator(1000))
