"""Where the interchangeable parts live: readers, synthesis methods, planner shapes and
simulation engines, each a table of name -> "module:attribute", imported on first use.

The tables are the one place to look up (and grep for) what implements a name, and they keep
the heavy parts out of the commands that do not use them: unified-planning and its planners
are imported only to read PDDL, for `--method planner`, and by `export-pddl`, so `--help`,
`show`, `render` and the backward-chaining method on YAML start without them. The registry
names later stages only as strings; nothing here imports them until asked (see
docs/design.md §2).
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping

from btsynth.errors import InputError

TYPE_CHECKING = False  # `typing` is not imported at run time for one annotation: start-up
if TYPE_CHECKING:
    from typing import Any

# load(paths...) -> Spec
READERS: Mapping[str, str] = {
    "yaml": "btsynth.domain.yaml_loader:load_yaml",
    "pddl": "btsynth.domain.pddl_loader:load_pddl",
}

# (task, request) -> Synthesis
METHODS: Mapping[str, str] = {
    "backchain": "btsynth.synth.backchain.method:synthesize_backchain",
    "planner": "btsynth.synth.planner.method:synthesize_planner",
}

# RobustMethod: how robust synthesis grows each method's tree
ROBUST_METHODS: Mapping[str, str] = {
    "backchain": "btsynth.synth.robust.backchain:METHOD",
    "planner": "btsynth.synth.robust.planner:METHOD",
}

# (task, goal, goal mask, plans) -> the mission's tree, for the planner method
SHAPES: Mapping[str, str] = {
    "rldc": "btsynth.synth.planner.rldc:rldc_tree",
    "sequence": "btsynth.synth.planner.rldc:sequence_shape",
    "parallel": "btsynth.synth.planner.rldc:parallel_shape",
}

# (tree, task, regime, probabilities) -> a simulation engine (`btsynth.sim.montecarlo.Engine`)
ENGINES: Mapping[str, str] = {
    "ours": "btsynth.sim.montecarlo:OurEngine",
    "btcpp": "btsynth.sim.btcpp:BtcppEngine",
}


class UnknownName(InputError):
    """A name that is not in its table; `option` says which table ("method", "shape"...)."""

    def __init__(self, option: str, name: str, names: tuple[str, ...]):
        self.option, self.name, self.names = option, name, names
        super().__init__(f"{option} must be one of {', '.join(names)}, found '{name}'")


def load(table: Mapping[str, str], name: str, option: str) -> Any:
    """The object `table` names for `name`, its module imported now if it was not yet."""
    target = table.get(name)
    if target is None:
        raise UnknownName(option, name, tuple(table))
    module, _, attribute = target.partition(":")
    return getattr(importlib.import_module(module), attribute)
