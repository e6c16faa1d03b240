"""Backward chaining as a method of the front door (`registry.METHODS`)."""

from __future__ import annotations

from btsynth.errors import InputError
from btsynth.synth.backchain.expander import synthesize
from btsynth.synth.request import Request
from btsynth.synth.result import Synthesis
from btsynth.task.ground import GroundTask


def synthesize_backchain(task: GroundTask, request: Request) -> Synthesis:
    for option, value in (("planner", request.engine), ("shape", request.shape)):
        if value is not None:
            raise InputError(f"`{option}` applies to `method` planner, not `method` backchain")
    return synthesize(task, complete=request.complete, max_nodes=request.max_search_nodes,
                      timeout=request.timeout)
