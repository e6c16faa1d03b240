"""How a node is called in pictures and text views: symbols and readable labels."""

from __future__ import annotations

from btsynth.bt.nodes import Category, Node

SYMBOLS = {
    "Sequence": "→",
    "SequenceWithMemory": "M→",
    "ReactiveSequence": "R→",
    "Fallback": "?",
    "ReactiveFallback": "R?",
    "Parallel": "⇉",
}
DECORATOR_SYMBOL = "◇"


def leaf_text(node: Node) -> str:
    """`robot_at(goal)` for a named leaf, else `RobotAt(l=goal)`."""
    if node.name:
        return node.name
    if not node.ports:
        return node.kind
    return f"{node.kind}({', '.join(f'{k}={v}' for k, v in node.ports)})"


def is_negation(node: Node) -> bool:
    """An Inverter directly over a condition: shown as `not condition`."""
    return (node.kind == "Inverter" and len(node.children) == 1
            and node.children[0].category is Category.CONDITION)


def retried(node: Node) -> Node | None:
    """A in the retry pattern `Inverter(KeepRunningUntilFailure(Inverter(A)))` (A runs again
    each time it fails, until it succeeds); None for any other node."""
    chain = [node]
    for kind in ("Inverter", "KeepRunningUntilFailure", "Inverter"):
        current = chain[-1]
        if current.kind != kind or len(current.children) != 1:
            return None
        chain.append(current.children[0])
    return chain[-1]


RETRY_LABEL = "retry until it succeeds"
# decorators whose name says little to a reader of the picture: what they do
DECORATOR_LABELS = {
    "ForceSuccess": "ForceSuccess: a failure counts as success",
    "KeepRunningUntilFailure": "KeepRunningUntilFailure: run again after each success",
}


def port_text(node: Node) -> str:
    return ", ".join(f"{k}={v}" for k, v in node.ports)


def composite_text(node: Node) -> str:
    """`R? ReactiveFallback "goal"` / `◇ RetryUntilSuccessful(num_attempts=3)`."""
    symbol = SYMBOLS.get(node.kind, DECORATOR_SYMBOL if node.category is not Category.CONTROL
                         else "•")
    if node.kind == "SubTree":
        text = f"{DECORATOR_SYMBOL} SubTree {node.port('ID')}"
    else:
        ports = port_text(node)
        text = f"{symbol} {node.kind}" + (f"({ports})" if ports else "")
    if node.name:
        text += f' "{node.name}"'
    return text


def short_symbol(node: Node) -> str:
    """The symbol alone (pictures): →, R→, ?, R?, ⇉; decorators by name."""
    if node.kind in SYMBOLS:
        return SYMBOLS[node.kind]
    if node.kind == "SubTree":
        return f"SubTree {node.port('ID')}"
    ports = port_text(node)
    return node.kind + (f"({ports})" if ports else "")
