"""A small pick-and-place spec and ground task built by hand (no loader, no grounder), and
the XML of a small tree over it, shared by the behavior-tree, engine and synthesis tests."""

from __future__ import annotations

from btsynth.domain.model import (
    Atom,
    FailureMode,
    Literal,
    ObjectDecl,
    Parameter,
    Predicate,
    Skill,
    Spec,
    TypeDecl,
)
from btsynth.task.ground import GroundOutcome, GroundSkill, GroundTask


def lit(text: str) -> Literal:
    """`robot_at(goal)` / `not hand_empty` -> Literal."""
    positive = not text.startswith("not ")
    body = text[4:] if not positive else text
    if "(" in body:
        name, rest = body.split("(", 1)
        args = tuple(a.strip() for a in rest.rstrip(")").split(","))
    else:
        name, args = body, ()
    return Literal(Atom(name, args), positive)


def lits(*texts: str) -> tuple[Literal, ...]:
    return tuple(lit(t) for t in texts)


def _params(**types: str) -> tuple[Parameter, ...]:
    return tuple(Parameter(k, v) for k, v in types.items())


def pick_place_spec() -> Spec:
    move = Skill("MoveTo", _params(**{"from": "location", "to": "location"}),
                 lits("robot_at(from)"), lits("robot_at(to)", "not robot_at(from)"), "MoveTo",
                 duration=2)
    pick = Skill("Pick", _params(o="object", l="location"),
                 lits("robot_at(l)", "object_at(o, l)", "hand_empty"),
                 lits("holding(o)", "not object_at(o, l)", "not hand_empty"), "Pick",
                 duration=1, failures=(FailureMode("grasp_missed"),
                                       FailureMode("dropped", lits("object_at(o, l)")),))
    place = Skill("Place", _params(o="object", l="location"), lits("robot_at(l)", "holding(o)"),
                  lits("object_at(o, l)", "hand_empty", "not holding(o)"), "Place", duration=0)
    return Spec(
        domain="pick_place", source="pick_place.yaml",
        types=(TypeDecl("location"), TypeDecl("object")),
        objects=(ObjectDecl("origin", "location"), ObjectDecl("goal", "location"),
                 ObjectDecl("box", "object")),
        predicates=(Predicate("robot_at", _params(l="location"), "RobotAt"),
                    Predicate("object_at", _params(o="object", l="location"), "ObjectAt"),
                    Predicate("holding", _params(o="object"), "Holding"),
                    Predicate("hand_empty", (), "HandEmpty"),
                    Predicate("battery_ok", (), "BatteryOk")),
        skills=(move, pick, place),
        initial=tuple(sorted(a.atom for a in lits("robot_at(origin)", "object_at(box, origin)",
                                                  "hand_empty", "battery_ok"))),
        goal=lits("object_at(box, goal)"),
    )


ATOMS = tuple(lit(t).atom for t in ("robot_at(origin)", "robot_at(goal)",
                                    "object_at(box, origin)", "object_at(box, goal)",
                                    "holding(box)", "hand_empty"))


STATIC_TRUE = frozenset({Atom("battery_ok")})


GROUND_SKILLS = (("MoveTo", ("origin", "goal")), ("MoveTo", ("goal", "origin")),
                 ("Pick", ("box", "origin")), ("Pick", ("box", "goal")),
                 ("Place", ("box", "origin")), ("Place", ("box", "goal")))


def mask(index: dict, literals, positive: bool) -> int:
    return sum(1 << index[x.atom] for x in literals
               if x.positive == positive and x.atom in index)


def substitute(literals, binding: dict) -> tuple[Literal, ...]:
    return tuple(Literal(Atom(x.atom.predicate, tuple(binding.get(a, a) for a in x.atom.args)),
                         x.positive) for x in literals)


def pick_place_task() -> GroundTask:
    spec = pick_place_spec()
    index = {a: i for i, a in enumerate(ATOMS)}
    skills = []
    for name, args in GROUND_SKILLS:
        skill = spec.skill(name)
        binding = dict(zip((p.name for p in skill.parameters), args, strict=True))
        pre = substitute(skill.preconditions, binding)
        eff = substitute(skill.effects, binding)
        failures = tuple(GroundOutcome(f.name, mask(index, substitute(f.effects, binding), True),
                                       mask(index, substitute(f.effects, binding), False))
                         for f in skill.failures)
        skills.append(GroundSkill(name, args, mask(index, pre, True), mask(index, pre, False),
                                  mask(index, eff, True), mask(index, eff, False),
                                  skill.duration, skill.cost, failures))
    initial = mask(index, [Literal(a) for a in spec.initial], True)
    goal = spec.goal
    return GroundTask(spec, ATOMS, STATIC_TRUE, initial, mask(index, goal, True),
                      mask(index, goal, False), tuple(skills))


def state(task: GroundTask, *atoms: str) -> int:
    return sum(task.bit(lit(a).atom) for a in atoms)


# The XML `write_xml` gives for the small tree of tests/bt/test_xml.py (`small_tree`).
PICK_PLACE_XML = """<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveFallback>
      <RobotAt l="goal" name="robot_at(goal)"/>
      <ReactiveSequence>
        <RobotAt l="origin" name="robot_at(origin)"/>
        <Inverter name="not holding(box)">
          <Holding o="box" name="holding(box)"/>
        </Inverter>
        <MoveTo from="origin" to="goal" name="MoveTo(origin, goal)" _skill="MoveTo" _goal="robot_at(goal)"/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="Holding">
      <input_port name="o" type="std::string"/>
    </Condition>
    <Action ID="MoveTo">
      <input_port name="from" type="std::string"/>
      <input_port name="to" type="std::string"/>
    </Action>
    <Condition ID="RobotAt">
      <input_port name="l" type="std::string"/>
    </Condition>
  </TreeNodesModel>
</root>
"""  # noqa: E501 (the expected XML, verbatim)
