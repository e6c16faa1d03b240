"""BehaviorTree.CPP v4 XML reader (docs/design.md §7): writer output and hand-written trees.

Accepts the compact form (`<RobotAt l="goal"/>`) and the explicit form
(`<Condition ID="RobotAt" l="goal"/>`), attributes in any order, several `<BehaviorTree>`s
with `<SubTree ID=.../>` references (inlined as a SubTree node whose one child is the
referenced tree). Domain nodes must be declared in `<TreeNodesModel>`; every error names the
file and line.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from lxml import etree

from btsynth.bt.codegen import collector_paused
from btsynth.bt.control import MAX_DEPTH
from btsynth.bt.nodes import BUILTINS, Category, Node
from btsynth.errors import InputError
from btsynth.io import read_input
from btsynth.limits import MAX_READ_TREE_NODES

_EXPLICIT_TAGS = {"Action": Category.ACTION, "Condition": Category.CONDITION,
                  "Control": Category.CONTROL, "Decorator": Category.DECORATOR}
_MODEL_CATEGORIES = {"Action": Category.ACTION, "Condition": Category.CONDITION}
_PORT_TAGS = ("input_port", "output_port", "inout_port")
_INTEGER_PORTS = frozenset({"success_count", "failure_count", "num_attempts", "num_cycles"})


@dataclass(frozen=True)
class _Declared:
    category: Category
    ports: tuple[str, ...]


@dataclass(frozen=True)
class _Document:
    filename: str
    trees: dict  # ID -> <BehaviorTree> element
    models: dict  # kind -> _Declared


def _error(filename: str, element, message: str) -> InputError:
    line = getattr(element, "sourceline", None)
    return InputError(message, filename, line)


def _elements(parent) -> list:
    """Child elements, without comments and processing instructions."""
    return [c for c in parent if isinstance(c.tag, str)]


def _read_models(filename: str, root) -> dict:
    models: dict[str, _Declared] = {}
    for block in _elements(root):
        if block.tag != "TreeNodesModel":
            continue
        for decl in _elements(block):
            tag = decl.tag
            if tag not in _MODEL_CATEGORIES and tag not in ("Control", "Decorator", "SubTree"):
                raise _error(filename, decl, f"TreeNodesModel: expected Action, Condition, "
                                             f"Control, Decorator or SubTree, found <{tag}>")
            kind = decl.get("ID")
            if not kind:
                raise _error(filename, decl, f"TreeNodesModel: <{tag}> needs an ID attribute")
            if tag not in _MODEL_CATEGORIES:
                continue  # Groot declares custom controls/subtrees here; we do not run them
            ports = []
            for port in _elements(decl):
                if port.tag not in _PORT_TAGS or not port.get("name"):
                    raise _error(filename, port, f"TreeNodesModel {kind}: expected "
                                                 f"<input_port name=...>, found <{port.tag}>")
                ports.append(port.get("name"))
            if kind in models:
                raise _error(filename, decl, f"TreeNodesModel declares {kind} twice")
            if kind in BUILTINS:
                raise _error(filename, decl, f"TreeNodesModel declares {kind}, "
                                             f"which is a built-in node")
            models[kind] = _Declared(_MODEL_CATEGORIES[tag], tuple(ports))
    return models


def _split_attributes(element, skip: tuple[str, ...]):
    ports, meta, name = [], [], None
    for key, value in element.attrib.items():
        if key in skip:
            continue
        if key == "name":
            name = value
        elif key.startswith("_"):
            meta.append((key, value))
        else:
            ports.append((key, value))
    return ports, tuple(meta), name


# one element to read: (element, the BehaviorTree IDs being expanded around it, its level)
_Visit = tuple[object, tuple[str, ...], int]
# how to make its Node once its children are made, and the children to read first
_Plan = tuple[Callable[[tuple[Node, ...]], Node], list[_Visit]]


class _Reader:
    """Reads elements into Nodes with an explicit stack (a tree 400 levels deep, through
    SubTree references, does not exhaust Python's recursion limit).

    Each BehaviorTree definition is read once: every SubTree reference to it gets the same
    (immutable) Node, so reading takes time and memory proportional to the file, however
    often a definition is referred to (the expanded tree is a DAG of shared Nodes)."""

    def __init__(self, document: _Document):
        self.doc = document
        self.definitions: dict[str, Node] = {}  # BehaviorTree ID -> its root Node, once read

    def error(self, element, message: str) -> InputError:
        return _error(self.doc.filename, element, message)

    def tree(self, tree_id: str, element, active: tuple[str, ...], level: int = 0) -> Node:
        return self.build(self.root_of(tree_id, element, active, level))

    def root_of(self, tree_id: str, element, active: tuple[str, ...], level: int) -> _Visit:
        """The root element of BehaviorTree `tree_id`, referred to by `element`."""
        if tree_id in active:
            raise self.error(element, f"SubTree {tree_id} includes itself "
                                      f"({' -> '.join(active + (tree_id,))})")
        body = self.doc.trees.get(tree_id)
        if body is None:
            known = ", ".join(sorted(self.doc.trees)) or "none"
            raise self.error(element, f"no BehaviorTree with ID {tree_id!r} (found: {known})")
        children = _elements(body)
        if len(children) != 1:
            raise self.error(body, f"BehaviorTree {tree_id} must have exactly one root node, "
                                   f"found {len(children)}")
        return children[0], active + (tree_id,), level

    def build(self, visit: _Visit) -> Node:
        """The Node of `visit`'s element: children are made first, in document order (so a
        child's error is reported before its parent's)."""
        made: list[Node] = []
        stack: list[tuple[_Visit | None, Callable | None, int]] = [(visit, None, 0)]
        while stack:
            pending, make, count = stack.pop()
            if pending is None:
                children = tuple(made[len(made) - count:]) if count else ()
                del made[len(made) - count:]
                made.append(make(children))  # type: ignore[misc]
                continue
            make_node, children_to_read = self.plan(*pending)
            stack.append((None, make_node, len(children_to_read)))
            stack.extend((child, None, 0) for child in reversed(children_to_read))
        return made[0]

    def plan(self, element, active: tuple[str, ...], level: int) -> _Plan:
        if level > MAX_DEPTH:
            raise self.error(element, f"the tree is nested deeper than {MAX_DEPTH} levels")
        tag = element.tag
        skip: tuple[str, ...] = ()
        kind = tag
        if tag in _EXPLICIT_TAGS:
            kind = element.get("ID")
            if not kind:
                raise self.error(element, f"<{tag}> needs an ID attribute")
            skip = ("ID",)
        if kind == "SubTree":
            return self.subtree(element, active, level)
        if kind in BUILTINS:
            return self.builtin(element, kind, skip, active, level)
        declared = self.doc.models.get(kind)
        if declared is None:
            raise self.error(element, f"unknown node {kind}: not a built-in btsynth supports "
                                      f"and not declared in TreeNodesModel")
        leaf = self.domain(element, kind, declared, skip)
        return (lambda _: leaf), []

    def builtin(self, element, kind: str, skip, active, level: int) -> _Plan:
        category, allowed = BUILTINS[kind]
        ports, meta, name = _split_attributes(element, skip)
        order = {k: i for i, (k, _) in enumerate(allowed)}
        for key, value in ports:
            if key not in order:
                expected = ", ".join(k for k, _ in allowed) or "none"
                raise self.error(element, f"{kind} has no port {key!r} (ports: {expected})")
            if key in _INTEGER_PORTS:
                try:
                    int(value)
                except ValueError:
                    raise self.error(element, f"{kind}: port {key} must be an integer, "
                                              f"found {value!r}") from None
        ports.sort(key=lambda kv: order[kv[0]])

        def make(children: tuple[Node, ...]) -> Node:
            if category is Category.DECORATOR and len(children) != 1:
                raise self.error(element, f"decorator {kind} must have exactly one child, "
                                          f"found {len(children)}")
            if category is Category.CONTROL and not children:
                raise self.error(element, f"control node {kind} must have at least one child")
            if category is Category.ACTION and children:
                raise self.error(element, f"{kind} is a leaf; found {len(children)} children")
            return Node(kind, category, children, tuple(ports), name, meta, element.sourceline)

        return make, [(c, active, level + 1) for c in _elements(element)]

    def domain(self, element, kind: str, declared: _Declared, skip) -> Node:
        if _elements(element):
            raise self.error(element, f"{kind} is a {declared.category.value} leaf; "
                                      f"it cannot have children")
        ports, meta, name = _split_attributes(element, skip)
        given = dict(ports)
        extra = [k for k in given if k not in declared.ports]
        if extra:
            raise self.error(element, f"{kind} has no port {extra[0]!r} "
                                      f"(declared: {', '.join(declared.ports) or 'none'})")
        missing = [k for k in declared.ports if k not in given]
        if missing:
            raise self.error(element, f"{kind} is missing port {missing[0]!r} "
                                      f"(declared: {', '.join(declared.ports)})")
        tag = element.tag
        if tag in _EXPLICIT_TAGS and _EXPLICIT_TAGS[tag] is not declared.category:
            raise self.error(element, f"{kind} is declared as a {declared.category.value}, "
                                      f"used as <{tag}>")
        ordered = tuple((k, given[k]) for k in declared.ports)
        return Node(kind, declared.category, (), ordered, name, meta, element.sourceline)

    def subtree(self, element, active, level: int) -> _Plan:
        if _elements(element):
            raise self.error(element, "SubTree cannot have children; it refers to a "
                                      "BehaviorTree by ID")
        tree_id = element.get("ID")
        if not tree_id:
            raise self.error(element, "SubTree needs an ID attribute")
        _, meta, name = _split_attributes(element, ("ID",))
        known = self.definitions.get(tree_id)
        # A definition read before has no cycle under it (reading it would have failed),
        # and _check_expansion has bounded the expanded depth: share its Node.
        root = [] if known is not None else [self.root_of(tree_id, element, active,
                                                          level + 1)]

        def make(children: tuple[Node, ...]) -> Node:
            if known is None:
                self.definitions[tree_id] = children[0]
                return Node("SubTree", Category.SUBTREE, children, (("ID", tree_id),), name,
                            meta, element.sourceline)
            return Node("SubTree", Category.SUBTREE, (known,), (("ID", tree_id),), name, meta,
                        element.sourceline)

        return make, root


def _parse(text: str | bytes, filename: str):
    data = text.encode("utf-8") if isinstance(text, str) else text
    parser = etree.XMLParser(remove_comments=True, resolve_entities=False, no_network=True)
    try:
        return etree.fromstring(data, parser)
    except etree.XMLSyntaxError as error:
        line = error.position[0] if error.position else None
        raise InputError(f"malformed XML: {error.msg}", filename, line) from None


def read_xml_text(text: str | bytes, filename: str = "<string>") -> Node:
    """The main tree of a BehaviorTree.CPP v4 XML document."""
    root = _parse(text, filename)
    if root.tag != "root":
        raise _error(filename, root, f"expected <root> as the document element, "
                                     f"found <{root.tag}>")
    version = root.get("BTCPP_format")
    if version is not None and version != "4":
        raise _error(filename, root, f'expected BTCPP_format="4", found "{version}"')
    trees: dict = {}
    for element in _elements(root):
        if element.tag == "BehaviorTree":
            tree_id = element.get("ID")
            if not tree_id:
                raise _error(filename, element, "<BehaviorTree> needs an ID attribute")
            if tree_id in trees:
                raise _error(filename, element, f"two BehaviorTrees with ID {tree_id!r}")
            trees[tree_id] = element
        elif element.tag not in ("TreeNodesModel", "include"):
            raise _error(filename, element, f"expected <BehaviorTree> or <TreeNodesModel> "
                                            f"under <root>, found <{element.tag}>")
        elif element.tag == "include":
            raise _error(filename, element, "<include> is not supported; put every "
                                            "BehaviorTree in one file")
    if not trees:
        raise _error(filename, root, "no <BehaviorTree> in the file")
    main = root.get("main_tree_to_execute")
    if main is None:
        if len(trees) != 1:
            raise _error(filename, root, f"{len(trees)} BehaviorTrees and no "
                                         f"main_tree_to_execute attribute on <root>")
        main = next(iter(trees))
    document = _Document(filename, trees, _read_models(filename, root))
    _check_expansion(document, main, root)
    with collector_paused():  # a Node per element, none of them garbage
        return _Reader(document).tree(main, root, ())


@dataclass(frozen=True)
class _Body:
    """One BehaviorTree definition before SubTree expansion."""

    size: int  # its own elements, SubTree references included
    depth: int  # its own nesting levels (its root node is level 1)
    references: tuple[tuple[object, str, int], ...]  # (SubTree element, ID, its level)


def _body(element) -> _Body:
    size, depth, references = 0, 0, []
    stack = [(child, 1) for child in _elements(element)]
    while stack:
        node, level = stack.pop()
        size += 1
        depth = max(depth, level)
        kind = node.get("ID") if node.tag in _EXPLICIT_TAGS else node.tag
        if kind == "SubTree" or node.tag == "SubTree":
            references.append((node, node.get("ID") or "", level))
        stack.extend((child, level + 1) for child in _elements(node))
    return _Body(size, depth, tuple(references))


def _check_expansion(document: _Document, main: str, root) -> None:
    """Refuse a tree whose SubTree expansion is larger than MAX_READ_TREE_NODES nodes or deeper
    than MAX_DEPTH levels, before expanding it: each definition's expanded size and depth are
    counted once, from the definitions it refers to (time proportional to the file, however
    often a definition is referred to). A reference to a missing tree or a cycle is left to
    the reader, which names it."""
    expanded: dict[str, tuple[int, int]] = {}  # ID -> (expanded size, expanded depth)
    bodies: dict[str, _Body] = {}
    stack: list[tuple[str, object]] = [(main, root)]
    open_ids: set[str] = set()
    while stack:
        tree_id, where = stack[-1]
        if tree_id in expanded or tree_id not in document.trees:
            stack.pop()
            continue
        body = bodies.get(tree_id)
        if body is None:
            body = bodies[tree_id] = _body(document.trees[tree_id])
        pending = [(ref, element) for element, ref, _ in body.references
                   if ref not in expanded and ref in document.trees]
        if tree_id not in open_ids and pending:
            open_ids.add(tree_id)
            for ref, element in pending:
                if ref in open_ids:
                    return  # a cycle: the reader reports it with the chain of IDs
                stack.append((ref, element))
            continue
        stack.pop()
        open_ids.discard(tree_id)
        size, depth = body.size, body.depth
        for _, ref, level in body.references:
            ref_size, ref_depth = expanded.get(ref, (0, 0))
            size = min(size + ref_size, MAX_READ_TREE_NODES + 1)
            depth = max(depth, level + ref_depth)
        expanded[tree_id] = (size, depth)
        if size > MAX_READ_TREE_NODES:
            raise _error(document.filename, document.trees[tree_id],
                         f"BehaviorTree {tree_id} expands to more than {MAX_READ_TREE_NODES:,} "
                         f"nodes through its SubTree references (the size limit of a tree)")
        if depth > MAX_DEPTH:
            raise _error(document.filename, document.trees[tree_id],
                         f"BehaviorTree {tree_id} is nested deeper than {MAX_DEPTH} levels "
                         f"once its SubTree references are expanded")


def read_xml(path) -> Node:
    """Read a tree file; a missing or unreadable file is an InputError."""
    return read_xml_text(read_input(path), str(path))
