"""Names in a spec, and the BehaviorTree.CPP node IDs derived from them (docs/design.md §7)."""

from __future__ import annotations

import re

from btsynth.bt.nodes import BUILTINS
from btsynth.domain.model import Where
from btsynth.errors import InputError, excerpt

NAME = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*")
NODE_ID = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_SEPARATORS = re.compile(r"[_\- ]+")

# Node IDs BehaviorTree.CPP v4 registers itself; a domain node may not take one of them.
RESERVED_NODE_IDS = frozenset(BUILTINS) | frozenset({
    "Root", "BehaviorTree", "TreeNodesModel", "Action", "Condition", "Control", "Decorator",
    "Script", "ScriptCondition", "SetBlackboard", "UnsetBlackboard", "Precondition",
    "Timeout", "Delay", "Sleep", "IfThenElse", "WhileDoElse", "Switch2", "Switch3", "Switch4",
    "Switch5", "Switch6", "RunOnce", "ParallelAll", "SkipUnlessUpdated", "WaitValueUpdate",
    "LoopInt", "LoopDouble", "LoopString", "LoopBool", "EntryUpdated", "WasEntryUpdated",
    "ReactiveFallback", "AlwaysRunning", "KeepRunningUntilFailure", "PopFromQueue",
})


def is_name(text: str) -> bool:
    return NAME.fullmatch(text) is not None


def check_name(text: str, what: str, where: Where | None) -> str:
    """`text` if it is a valid name (a letter, then letters, digits, `_` or `-`)."""
    if not is_name(text):
        raise InputError(f"expected a {what} name (a letter, then letters, digits, '_' or '-'),"
                         f" found '{excerpt(text)}'", where.file if where else None,
                         where.line if where else None)
    return text


def node_id_of(name: str) -> str:
    """UpperCamelCase of `name`, split at `_`, `-` and spaces: `robot_at` -> `RobotAt`."""
    return "".join(part[:1].upper() + part[1:] for part in _SEPARATORS.split(name) if part)


def check_node_id(node_id: str, owner: str, where: Where | None) -> str:
    file, line = (where.file, where.line) if where else (None, None)
    if NODE_ID.fullmatch(node_id) is None:
        raise InputError(f"expected a node ID for {owner} (letters, digits, '_'; not starting"
                         f" with a digit), found '{excerpt(node_id)}'", file, line)
    if node_id in RESERVED_NODE_IDS:
        raise InputError(f"node ID '{node_id}' of {owner} is a BehaviorTree.CPP built-in node;"
                         f" give it another one with node_id:", file, line)
    return node_id


def check_unique_node_ids(owners: list[tuple[str, str, Where | None]]) -> None:
    """Each (owner description, node ID, where): two owners with one node ID is an error."""
    seen: dict[str, str] = {}
    for owner, node_id, where in owners:
        check_node_id(node_id, owner, where)
        if node_id in seen:
            raise InputError(f"{owner} and {seen[node_id]} both have the node ID '{node_id}';"
                             f" rename one or give it a node_id:",
                             where.file if where else None, where.line if where else None)
        seen[node_id] = owner
