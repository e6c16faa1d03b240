"""The text `btsynth validate` prints: what a spec declares and what grounding made of it."""

from __future__ import annotations

from btsynth.common import Regime
from btsynth.domain.model import Parameter, Spec
from btsynth.task.ground import GroundTask


def summary(spec: Spec, task: GroundTask) -> str:
    lines = [f"domain {spec.domain}" + (f" (problem {spec.problem})"
                                        if spec.problem and spec.problem != spec.domain else "")]
    lines += _types(spec) + _objects(spec) + _predicates(spec) + _skills(spec)
    lines += _ground(task) + _contingencies(spec, task) + _disturbances(spec, task)
    lines.append(_verify(spec.verify))
    return "\n".join(lines) + "\n"


def _signature(params: tuple[Parameter, ...]) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in params)


def _types(spec: Spec) -> list[str]:
    shown = [t.name if t.parent is None else f"{t.name} < {t.parent}" for t in spec.types]
    return [f"types ({len(spec.types)}): {', '.join(shown) or '-'}"]


def _objects(spec: Spec) -> list[str]:
    lines = [f"objects ({len(spec.objects)}):"]
    for t in spec.types:
        members = [o.name for o in spec.objects if o.type == t.name]
        if members:
            lines.append(f"  {t.name}: {', '.join(members)}")
    return lines


def _predicates(spec: Spec) -> list[str]:
    lines = [f"predicates ({len(spec.predicates)}):"]
    lines += [f"  {p.name}({_signature(p.parameters)})  node {p.node_id}"
              for p in spec.predicates]
    return lines


def _skills(spec: Spec) -> list[str]:
    lines = [f"skills ({len(spec.skills)}):"]
    for s in spec.skills:
        failures = ", ".join(f.name + (f" p={f.probability:g}" if f.probability is not None
                                       else "") for f in s.failures) or "none"
        lines.append(f"  {s.name}({_signature(s.parameters)})  node {s.node_id}, duration"
                     f" {s.duration}, cost {s.cost:g}, failures: {failures}")
    return lines


def _ground(task: GroundTask) -> list[str]:
    static = sorted(str(a) for a in task.static_true)
    goal = "goal: " + ", ".join(str(lit) for lit in task.spec.goal)
    if task.goal_impossible:
        goal += "  (UNREACHABLE: a goal atom can never take its goal value)"
    return [
        f"ground atoms: {len(task.atoms)} fluent (of {task.stat('candidate_atoms')} mentioned)",
        f"ground skills: {len(task.skills)} reachable (of {task.stat('instantiated_skills')}"
        f" instantiated)",
        f"static atoms: {len(static)} true forever" + (f": {', '.join(static)}" if static else ""),
        "initial: " + task.describe(task.initial), goal]


def _contingencies(spec: Spec, task: GroundTask) -> list[str]:
    active = {c.name for c in task.contingencies}
    lines = [f"contingencies ({len(spec.contingencies)}):"]
    for c in spec.contingencies:
        note = "" if c.name in active else "  (never triggers: its condition is false forever)"
        lines.append(f"  {c.name}: when {', '.join(map(str, c.when))} achieve"
                     f" {', '.join(map(str, c.achieve))}{note}")
    return lines


def _disturbances(spec: Spec, task: GroundTask) -> list[str]:
    lines = [f"disturbances ({len(spec.disturbances)}, {len(task.disturbances)} ground):"]
    for d in spec.disturbances:
        probability = f", p={d.probability:g}" if d.probability is not None else ""
        lines.append(f"  {d.name}({_signature(d.parameters)}){probability}")
    return lines


def _verify(regime: Regime | None) -> str:
    shown = regime or Regime()
    source = "" if regime else "  (defaults)"
    return (f"verify: from {shown.start}, failures {shown.failures}, disturbances"
            f" {shown.disturbances}{source}")
