"""BehaviorTree.CPP v4 XML writer (docs/design.md §7): compact form, deterministic bytes.

Layout: `<root BTCPP_format="4" main_tree_to_execute=ID>`, the main `<BehaviorTree>`, one
`<BehaviorTree>` per SubTree ID in order of first use, and a `<TreeNodesModel>` last that
declares every domain Condition and Action node used, sorted by ID. Attributes are written
in a fixed order: ports (in their canonical order), then `name`, then `_` metadata.
"""

from __future__ import annotations

from typing import NamedTuple

from btsynth.bt.nodes import BUILTINS, Category, Node

INDENT = "  "
_MODEL_TAGS = {Category.CONDITION: "Condition", Category.ACTION: "Action"}


def escape_attribute(value: str) -> str:
    return (value.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;").replace("\n", "&#10;").replace("\r", "&#13;")
            .replace("\t", "&#9;"))


class NodeModel(NamedTuple):
    """A domain node's declaration in `<TreeNodesModel>`."""

    kind: str
    category: Category
    ports: tuple[str, ...]


def canonical_ports(node: Node) -> tuple[tuple[str, str], ...]:
    """Built-in ports in BUILTINS order; domain ports as given (parameter order)."""
    builtin = BUILTINS.get(node.kind)
    if builtin is None:
        return node.ports
    order = {name: i for i, (name, _) in enumerate(builtin[1])}
    unknown = [k for k, _ in node.ports if k not in order]
    if unknown:
        raise ValueError(f"{node.kind} has no port {unknown[0]!r}")
    return tuple(sorted(node.ports, key=lambda kv: order[kv[0]]))


def collect_models(tree: Node) -> tuple[NodeModel, ...]:
    """The domain leaves of `tree`, one model per kind, sorted by kind."""
    models: dict[str, NodeModel] = {}
    for node in tree.walk():
        if node.kind in BUILTINS:
            continue
        if node.category not in _MODEL_TAGS:
            raise ValueError(f"node {node.kind} is not a built-in and not a Condition or Action")
        model = NodeModel(node.kind, node.category, tuple(k for k, _ in node.ports))
        known = models.setdefault(node.kind, model)
        if known != model:
            raise ValueError(f"node {node.kind} is used with two different signatures: "
                             f"{known.category.value}{known.ports} and "
                             f"{model.category.value}{model.ports}")
    return tuple(models[k] for k in sorted(models))


def collect_subtrees(tree: Node) -> tuple[tuple[str, Node], ...]:
    """(ID, root) of every SubTree below `tree`, in order of first use (pre-order)."""
    found: dict[str, Node] = {}
    order: list[str] = []
    stack = [tree]
    while stack:
        node = stack.pop()
        if node.kind == "SubTree":
            tree_id = node.port("ID")
            if not tree_id or len(node.children) != 1:
                raise ValueError("a SubTree node needs an ID port and exactly one child")
            if tree_id in found:
                if found[tree_id] != node.children[0]:
                    raise ValueError(f"SubTree {tree_id} is used with two different bodies")
                continue
            found[tree_id] = node.children[0]
            order.append(tree_id)
        stack.extend(reversed(node.children))
    return tuple((k, found[k]) for k in order)


def _attributes(node: Node) -> str:
    parts = [f'{k}="{escape_attribute(v)}"' for k, v in canonical_ports(node)]
    if node.name is not None:
        parts.append(f'name="{escape_attribute(node.name)}"')
    for k, v in node.meta:
        if not k.startswith("_"):
            raise ValueError(f"metadata key {k!r} must start with '_'")
        parts.append(f'{k}="{escape_attribute(v)}"')
    return "".join(" " + p for p in parts)


def _element(node: Node, level: int, out: list[str]) -> None:
    pad = INDENT * level
    attrs = _attributes(node)
    if node.kind == "SubTree" or not node.children:
        out.append(f"{pad}<{node.kind}{attrs}/>")
        return
    out.append(f"{pad}<{node.kind}{attrs}>")
    for child in node.children:
        _element(child, level + 1, out)
    out.append(f"{pad}</{node.kind}>")


def write_xml(tree: Node, tree_id: str = "MainTree") -> str:
    """The tree as BehaviorTree.CPP v4 XML text (deterministic; ends with a newline)."""
    subtrees = collect_subtrees(tree)
    if any(k == tree_id for k, _ in subtrees):
        raise ValueError(f"SubTree ID {tree_id} is also the main tree's ID")
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<root BTCPP_format="4" main_tree_to_execute="{escape_attribute(tree_id)}">']
    for body_id, body in ((tree_id, tree),) + subtrees:
        out.append(f'{INDENT}<BehaviorTree ID="{escape_attribute(body_id)}">')
        _element(body, 2, out)
        out.append(f"{INDENT}</BehaviorTree>")
    models = collect_models(tree)
    if models:
        out.append(f"{INDENT}<TreeNodesModel>")
        for model in models:
            tag = _MODEL_TAGS[model.category]
            if not model.ports:
                out.append(f'{INDENT * 2}<{tag} ID="{escape_attribute(model.kind)}"/>')
                continue
            out.append(f'{INDENT * 2}<{tag} ID="{escape_attribute(model.kind)}">')
            for port in model.ports:
                out.append(f'{INDENT * 3}<input_port name="{escape_attribute(port)}" '
                           f'type="std::string"/>')
            out.append(f"{INDENT * 2}</{tag}>")
        out.append(f"{INDENT}</TreeNodesModel>")
    else:
        out.append(f"{INDENT}<TreeNodesModel/>")
    out.append("</root>")
    return "\n".join(out) + "\n"
