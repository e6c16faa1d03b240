"""A domain's task list: several goals over one world (YAML `tasks:`).

    tasks:
      - {name: chips_in_microwave, goal: [in(chips, microwave), switched_on(microwave)]}
      - {name: cup_on_table, goal: [on(cup, table)]}

`read_tasks` reads the list; `select_task(spec, n)` is the spec with the goal of task n
(counted from 1), everything else unchanged, so one grounding serves every task
(`btsynth.task.ground.retarget`).
"""

from __future__ import annotations

import dataclasses

from btsynth.domain import yaml_fields as f
from btsynth.domain.model import Spec, Task
from btsynth.domain.vocabulary import Vocabulary
from btsynth.domain.yaml_tree import YNode
from btsynth.domain.yaml_world import read_ground_literals
from btsynth.errors import InputError

TASK_KEYS = ("name", "goal")


def read_tasks(node: YNode | None, vocabulary: Vocabulary) -> tuple[Task, ...]:
    tasks: list[Task] = []
    first: dict[str, int] = {}
    for item in f.list_or_empty(node, "tasks"):
        f.expect_mapping(item, "an entry of tasks")
        f.check_keys(item, TASK_KEYS, TASK_KEYS, "an entry of tasks")
        name = f.name(item.at("name"), "task")
        if name in first:
            raise InputError(f"task '{name}' declared twice (first at line {first[name]})",
                             item.where.file, item.where.line)
        first[name] = item.where.line
        goal = read_ground_literals(item.get("goal"), f"the goal of task '{name}'", vocabulary,
                                    required=True)
        tasks.append(Task(name, goal, where=item.where))
    return tuple(tasks)


def select_task(spec: Spec, number: int) -> Spec:
    """The spec with task `number`'s goal (1 = the first of `tasks:`)."""
    if not spec.tasks:
        raise InputError("the domain has no task list (a 'tasks:' key); it has only its goal",
                         spec.source)
    if not 1 <= number <= len(spec.tasks):
        raise InputError(f"expected a task number from 1 to {len(spec.tasks)}, found {number}",
                         spec.source)
    task = spec.tasks[number - 1]
    return dataclasses.replace(spec, goal=task.goal, problem=f"{spec.domain}-{task.name}")
