"""Task lists (`tasks:`): read with their lines, selected by number, one grounding for all."""

from __future__ import annotations

import pytest

from btsynth.domain.load import load_domain
from btsynth.domain.tasks import select_task
from btsynth.errors import InputError
from btsynth.task.ground import ground, retarget
from btsynth_cli.main import main
from tests.support.spec_examples import SMALL

TASKS = """\
tasks:
  - {name: cup_in_b, goal: [has(cup, b)]}
  - name: back_home
    goal: [at(a), has(cup, a)]
"""


def spec_of(tmp_path, text: str):
    path = tmp_path / "spec.yaml"
    path.write_text(text)
    return load_domain([str(path)]), path


def test_tasks_are_read_in_order_with_their_goals(tmp_path):
    spec, _ = spec_of(tmp_path, SMALL + TASKS)
    assert [t.name for t in spec.tasks] == ["cup_in_b", "back_home"]
    assert [str(lit) for lit in spec.tasks[1].goal] == ["at(a)", "has(cup, a)"]
    chosen = select_task(spec, 2)
    assert chosen.goal == spec.tasks[1].goal and chosen.skills == spec.skills


def test_a_retargeted_task_equals_a_fresh_grounding(tmp_path):
    spec, _ = spec_of(tmp_path, SMALL + TASKS)
    world = ground(spec)
    for number in (1, 2):
        fresh = ground(select_task(spec, number))
        again = retarget(world, select_task(spec, number))
        assert (again.atoms, again.skills, again.initial) == \
            (fresh.atoms, fresh.skills, fresh.initial)
        assert (again.goal_pos, again.goal_neg, again.goal_impossible) == \
            (fresh.goal_pos, fresh.goal_neg, fresh.goal_impossible)


@pytest.mark.parametrize("tasks, line, fragment", [
    ("tasks:\n  - {name: t, goal: [has(mug, b)]}\n", 17, "unknown object 'mug'"),
    ("tasks:\n  - {name: t, goal: []}\n", 17, "expected at least one literal"),
    ("tasks:\n  - {name: t, goal: [at(a)]}\n  - {name: t, goal: [at(b)]}\n", 18,
     "task 't' declared twice"),
    ("tasks:\n  - {goal: [at(a)]}\n", 17, "missing required key 'name'"),
])
def test_bad_tasks_are_reported_at_their_line(tmp_path, tasks, line, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(SMALL + tasks)
    with pytest.raises(InputError) as caught:
        load_domain([str(path)])
    assert (caught.value.file, caught.value.line) == (str(path), line), str(caught.value)
    assert fragment in caught.value.message


def test_a_task_number_out_of_range_is_refused(tmp_path):
    spec, _ = spec_of(tmp_path, SMALL + TASKS)
    with pytest.raises(InputError, match="from 1 to 2, found 3"):
        select_task(spec, 3)
    plain, _ = spec_of(tmp_path, SMALL)
    with pytest.raises(InputError, match="no task list"):
        select_task(plain, 1)


def test_generate_and_verify_take_a_task_number(tmp_path, capsys):
    _, path = spec_of(tmp_path, SMALL + TASKS)
    tree = tmp_path / "t2.xml"
    assert main(["generate", str(path), "--task", "2", "-o", str(tree)]) == 0
    assert main(["verify", str(path), str(tree), "--task", "2"]) == 0
    assert main(["verify", str(path), str(tree)]) == 1  # the default goal is another one
    assert main(["generate", str(path), "--task", "9", "-o", str(tmp_path / "x.xml")]) == 2
    assert not (tmp_path / "x.xml").exists()
    assert "from 1 to 2, found 9" in capsys.readouterr().err
