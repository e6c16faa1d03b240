"""Builders: plain functions that return behavior subtrees (docs/design.md §4 patterns).

Every generator (backward chaining, planner shapes, contingencies) composes trees from these
functions only, so that one tree shape means one thing everywhere.
"""

from __future__ import annotations

from collections.abc import Sequence

from btsynth.bt.nodes import Category, Node
from btsynth.domain.model import Atom, Literal, Spec

Meta = tuple[tuple[str, str], ...]
Step = tuple[Sequence[Node], Node]  # (conditions checked first, the action)


def _ports(parameters, args: Sequence[str], what: str) -> tuple[tuple[str, str], ...]:
    if len(parameters) != len(args):
        raise ValueError(f"{what} takes {len(parameters)} arguments, "
                         f"got {len(args)}: {tuple(args)}")
    return tuple((p.name, a) for p, a in zip(parameters, args, strict=True))


def condition(spec: Spec, atom: Atom, meta: Meta = ()) -> Node:
    """The condition node that tests a ground atom, e.g. `<RobotAt l="goal"/>`."""
    predicate = spec.predicate(atom.predicate)
    ports = _ports(predicate.parameters, atom.args, f"predicate {predicate.name}")
    return Node(predicate.node_id, Category.CONDITION, (), ports, str(atom), tuple(meta))


def literal(spec: Spec, lit: Literal, meta: Meta = ()) -> Node:
    """A condition for a positive literal, an Inverter around it for a negative one."""
    test = condition(spec, lit.atom)
    if lit.positive:
        return test if not meta else Node(test.kind, test.category, (), test.ports, test.name,
                                          tuple(meta))
    return Node("Inverter", Category.DECORATOR, (test,), (), f"not {lit.atom}", tuple(meta))


def action(spec: Spec, skill_name: str, args: Sequence[str], meta: Meta = ()) -> Node:
    """The action node that runs a ground skill, e.g. `<MoveTo from="origin" to="goal"/>`."""
    skill = spec.skill(skill_name)
    ports = _ports(skill.parameters, args, f"skill {skill.name}")
    name = f"{skill.name}({', '.join(args)})" if args else skill.name
    if not any(k == "_skill" for k, _ in meta):
        meta = (("_skill", skill.name),) + tuple(meta)
    return Node(skill.node_id, Category.ACTION, (), ports, name, tuple(meta))


def reactive_sequence(children: Sequence[Node], name: str | None = None, meta: Meta = ()) -> Node:
    return Node("ReactiveSequence", Category.CONTROL, tuple(children), (), name, tuple(meta))


def reactive_fallback(children: Sequence[Node], name: str | None = None, meta: Meta = ()) -> Node:
    return Node("ReactiveFallback", Category.CONTROL, tuple(children), (), name, tuple(meta))


def all_of(nodes: Sequence[Node], name: str | None = None, meta: Meta = ()) -> Node:
    """All of `nodes` (a ReactiveSequence), or the node itself when there is only one."""
    nodes = tuple(nodes)
    if not nodes:
        raise ValueError("all_of needs at least one node")
    if len(nodes) == 1 and name is None and not meta:
        return nodes[0]
    return reactive_sequence(nodes, name, meta)


def guarded(step: Step, meta: Meta = ()) -> Node:
    """`ReactiveSequence(conditions..., action)`, or the lone action without conditions."""
    conditions, act = step
    children = tuple(conditions) + (act,)
    if len(children) == 1 and not meta:
        return act
    return reactive_sequence(children, None, meta)


def ppa(postcondition: Node, alternatives: Sequence[Step], name: str | None = None,
        meta: Meta = ()) -> Node:
    """Postcondition-Precondition-Action: `ReactiveFallback(post, RSeq(pre..., act), ...)`."""
    if not alternatives:
        raise ValueError("ppa needs at least one alternative")
    children = (postcondition,) + tuple(guarded(alt) for alt in alternatives)
    return reactive_fallback(children, name, meta)


def rldc(goal_nodes: Sequence[Node], steps: Sequence[Step], name: str | None = None,
         meta: Meta = ()) -> Node:
    """Robust Logical-Dynamical Chain: `ReactiveFallback(G, Seq(c_n, a_n), ..., Seq(c_1, a_1))`.

    `steps` are given last step first, each as (regressed condition nodes c_i, action a_i).
    """
    goal = all_of(goal_nodes) if goal_nodes else None
    children = ((goal,) if goal is not None else ()) + tuple(guarded(s) for s in steps)
    if not children:
        raise ValueError("rldc needs a goal or at least one step")
    return reactive_fallback(children, name, meta)


def with_meta(node: Node, meta: Meta) -> Node:
    """The node with extra `_` metadata appended (keys already present are replaced)."""
    keys = {k for k, _ in meta}
    kept = tuple((k, v) for k, v in node.meta if k not in keys)
    return Node(node.kind, node.category, node.children, node.ports, node.name, kept + tuple(meta))
