"""`btsynth scaffold DOMAIN`: a skills module for `btsynth run`, one stub per skill and
predicate, to be filled with calls to the real robot.

Every stub delegates to the sim hook (`btsynth.sim.skills`: the module-level `sim`, which
`run` sets to the spec's symbolic world before the first tick), so the scaffold runs as it
is and reaches the goal where the tree does; a stub replaced by a robot call leaves the
others simulated. The text depends only on the spec and the command shown in it.
"""

from __future__ import annotations

import json

from btsynth.domain.model import Predicate, Skill, Spec
from btsynth.errors import InputError
from btsynth.sim.skills import RESERVED, SIM_HOOK, function_name, python_name

ROBOT_EXAMPLE = '''

# Calling the robot. A skill's start() sends the request and returns RUNNING at once;
# running() is called on every tick after that and reports progress without blocking; halt()
# cancels. For example a ROS 2 action server through rclpy (replace YourAction, the action
# name and the goal fields with yours):
#
#     import rclpy
#     from action_msgs.msg import GoalStatus
#     from rclpy.action import ActionClient
#     from your_interfaces.action import YourAction
#
#     rclpy.init()
#     node = rclpy.create_node("btsynth_skills")
#
#     class {name}:
#         def __init__(self):
#             self.client = ActionClient(node, YourAction, "{action}")
#             self.sent = self.handle = self.result = None
#
#         def start(self{params}):
#             if not self.client.wait_for_server(timeout_sec=1.0):
#                 return FAILURE
#             goal = YourAction.Goal()  # fill it from the arguments
#             self.sent, self.handle, self.result = self.client.send_goal_async(goal), None, None
#             return RUNNING
#
#         def running(self{params}):
#             rclpy.spin_once(node, timeout_sec=0.0)
#             if self.handle is None:
#                 if not self.sent.done():
#                     return RUNNING
#                 self.handle = self.sent.result()
#                 if not self.handle.accepted:
#                     return FAILURE
#                 self.result = self.handle.get_result_async()
#             if not self.result.done():
#                 return RUNNING
#             succeeded = self.result.result().status == GoalStatus.STATUS_SUCCEEDED
#             return SUCCESS if succeeded else FAILURE
#
#         def halt(self{params}):
#             if self.handle is not None and not self.result.done():
#                 self.handle.cancel_goal_async()
#
# A condition asks the robot's state, and must answer at once (it is called on every tick):
#
#     def {predicate}({predicate_params}):
#         return your_world_model.{predicate}({predicate_params})
'''


def scaffold(spec: Spec, command: str) -> str:
    """The skills module's text; `command` is the `btsynth run` line shown in it."""
    _check_names(spec)
    first = spec.skills[0] if spec.skills else None
    first_predicate = spec.predicates[0] if spec.predicates else None
    lines = [f'"""Skills of domain {spec.domain} for `btsynth run`: replace each stub\'s body',
             "by the call to your robot.",
             "",
             "Run a tree with them:",
             "",
             f"    {command}",
             "",
             "Every stub delegates to the spec's symbolic world through the sim hook (`sim`",
             "below: `btsynth run` sets it before the first tick), so this module runs as it",
             "is. Conditions are functions returning True or False; skills are classes, one",
             "instance per action node of the tree, whose start() and running() return",
             "RUNNING, SUCCESS or FAILURE, and whose halt() stops the skill. Arguments come",
             "in the spec's parameter order; a parameter named as a Python keyword gets a",
             "trailing underscore (from -> from_).",
             '"""',
             "",
             'RUNNING, SUCCESS, FAILURE = "RUNNING", "SUCCESS", "FAILURE"',
             "",
             "# The sim hook: the spec's symbolic world (btsynth.sim.skills.SimWorld), set by",
             "# `btsynth run` before the first tick. Delete it when no stub uses it any more.",
             f"{SIM_HOOK} = None",
             ]
    if first is not None and first_predicate is not None:
        lines += ROBOT_EXAMPLE.format(
            name=first.node_id, action=python_name(first.name),
            params=_params(first.parameters, leading=True),
            predicate=function_name(first_predicate),
            predicate_params=_params(first_predicate.parameters)).rstrip("\n").split("\n")
    lines += ["", "", "# " + "-" * 30 + " conditions: one function per predicate"]
    for predicate in spec.predicates:
        lines += ["", ""] + _predicate(predicate)
    lines += ["", "", "# " + "-" * 30 + " skills: one class per skill"]
    for skill in spec.skills:
        lines += ["", ""] + _skill(skill)
    return "\n".join(lines) + "\n"


def _params(parameters, leading: bool = False) -> str:
    names = ", ".join(python_name(p.name, RESERVED) for p in parameters)
    return f", {names}" if leading and names else names


def _signature(parameters) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in parameters)


def _predicate(predicate: Predicate) -> list[str]:
    name = function_name(predicate)
    params = _params(predicate.parameters)
    call = ", ".join([json.dumps(predicate.name)] + [python_name(p.name, RESERVED)
                                               for p in predicate.parameters])
    return [f"def {name}({params}):",
            f'    """{predicate.name}({_signature(predicate.parameters)}): does it hold now?"""',
            f"    return {SIM_HOOK}.holds({call})"]


def _skill(skill: Skill) -> list[str]:
    params = _params(skill.parameters, leading=True)
    args = ", ".join([json.dumps(skill.name)] + [python_name(p.name, RESERVED)
                                           for p in skill.parameters])
    doc = [f'    """{skill.name}({_signature(skill.parameters)}), {skill.duration} tick(s) '
           f'in the spec.',
           "",
           "    preconditions: " + (", ".join(map(str, skill.preconditions)) or "none"),
           "    effects: " + (", ".join(map(str, skill.effects)) or "none")]
    for failure in skill.failures:
        effects = ", ".join(map(str, failure.effects)) or "no effect"
        doc.append(f"    may fail: {failure.name} ({effects})")
    doc.append('    """')
    return [f"class {skill.node_id}:"] + doc + [
        "",
        f"    def start(self{params}):",
        f"        return {SIM_HOOK}.start(self, {args})",
        "",
        f"    def running(self{params}):",
        f"        return {SIM_HOOK}.running(self, {args})",
        "",
        f"    def halt(self{params}):",
        f"        {SIM_HOOK}.halt(self, {args})"]


def _check_names(spec: Spec) -> None:
    """InputError if two predicates or skills would get the same Python name."""
    seen: dict[str, str] = {}
    items = [(function_name(p), f"predicate {p.name}") for p in spec.predicates]
    items += [(s.node_id, f"skill {s.name}") for s in spec.skills]
    for name, what in items:
        if name in seen:
            raise InputError(f"{what} and {seen[name]} would both be called {name} in "
                             f"Python", spec.source)
        seen[name] = what
