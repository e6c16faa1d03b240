"""The shared catalogue of domains and example specs that every test reuses.

- `SHIPPED_YAML`: the YAML domains shipped in domains/ (sorted paths), except the
  benchmark-scale ones in `SCALE_DOMAINS` (`HOUSEHOLD`), which have tests of their own.
- `PDDL_PAIRS`: the shipped classical PDDL (domain, problem) pairs.
- `ALL_DOMAINS`: every shipped domain as the tuple of paths `load_domain` accepts.
- `spec_path(name)`: a small example spec under tests/specs/ (`two_rooms`, `unsolvable`,
  `sussman`, `conflict`); `EXAMPLE_SPECS` lists their names; hand-written trees are in
  `TREES_DIR` (tests/trees/).
- `world_states(task, ...)`, `goal_reachable(task, state)`: a plain breadth-first search over
  a `GroundTask`, independent of the library's own state-space code, for cross-checks.
"""

from __future__ import annotations

from collections import deque
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent.parent
TESTS_DIR = REPO / "tests"
DOMAINS_DIR = REPO / "domains"
PDDL_DIR = DOMAINS_DIR / "pddl"
SPECS_DIR = TESTS_DIR / "specs"
TREES_DIR = TESTS_DIR / "trees"

# Domains at benchmark scale (a thousand ground skills, a task list): their own tests
# (tests/synth/test_household.py) rather than every per-domain test of the catalogue.
HOUSEHOLD = DOMAINS_DIR / "household.yaml"
SCALE_DOMAINS: list[Path] = [HOUSEHOLD]

SHIPPED_YAML: list[Path] = sorted(p for p in DOMAINS_DIR.glob("*.yaml") if p not in SCALE_DOMAINS)


def _pddl_pairs() -> list[tuple[Path, Path]]:
    pairs = []
    for domain in sorted(PDDL_DIR.glob("*/domain.pddl")):
        for problem in sorted(domain.parent.glob("*.pddl")):
            if problem.name != "domain.pddl":
                pairs.append((domain, problem))
    return pairs


PDDL_PAIRS: list[tuple[Path, Path]] = _pddl_pairs()

ALL_DOMAINS: list[tuple[Path, ...]] = [(p,) for p in SHIPPED_YAML] + list(PDDL_PAIRS)

EXAMPLE_SPECS: list[str] = sorted(p.stem for p in SPECS_DIR.glob("*.yaml"))


def spec_path(name: str) -> Path:
    """The example spec tests/specs/NAME.yaml (KeyError naming the known ones if absent)."""
    path = SPECS_DIR / f"{name}.yaml"
    if not path.is_file():
        raise KeyError(f"no example spec {name!r}; known: {', '.join(EXAMPLE_SPECS)}")
    return path


def pddl_pair(family: str, problem: str) -> tuple[Path, Path]:
    """A shipped PDDL pair by family and problem stem, e.g. ("blocksworld", "sussman")."""
    pair = (PDDL_DIR / family / "domain.pddl", PDDL_DIR / family / f"{problem}.pddl")
    if pair not in PDDL_PAIRS:
        raise KeyError(f"no shipped PDDL pair {family}/{problem}")
    return pair


def domain_id(paths: tuple[Path, ...]) -> str:
    """A readable pytest id for a domain tuple: `pick_place` or `blocksworld/sussman`."""
    if len(paths) == 1:
        return paths[0].stem
    return f"{paths[1].parent.name}/{paths[1].stem}"


def _changes(task, failures: bool, disturbances: bool) -> list[tuple[int, int, int, int]]:
    """Every way the world can change, as (pre_pos, pre_neg, add, delete)."""
    changes = [(s.pre_pos, s.pre_neg, s.add, s.delete) for s in task.skills]
    if failures:
        changes += [(s.pre_pos, s.pre_neg, f.add, f.delete)
                    for s in task.skills for f in s.failures]
    if disturbances:
        changes += [(d.pre_pos, d.pre_neg, d.add, d.delete) for d in task.disturbances]
    return changes


def _bfs(start: int, changes: list[tuple[int, int, int, int]], stop=None) -> set[int]:
    seen = {start}
    queue = deque([start])
    while queue:
        state = queue.popleft()
        if stop is not None and stop(state):
            return seen
        for pre_pos, pre_neg, add, delete in changes:
            if state & pre_pos == pre_pos and not state & pre_neg:
                nxt = (state & ~delete) | add
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append(nxt)
    return seen


def world_states(task, failures: bool = True, disturbances: bool = True) -> set[int]:
    """The world states reachable from the initial state by skills (success outcomes), and
    optionally declared failure outcomes and disturbances."""
    return _bfs(task.initial, _changes(task, failures, disturbances))


def goal_reachable(task, state: int | None = None) -> bool:
    """Whether the goal can be reached from `state` (default: the initial state) with the
    skills' success outcomes alone."""
    start = task.initial if state is None else state
    found = []

    def stop(s: int) -> bool:
        if task.goal_holds(s):
            found.append(s)
            return True
        return False

    _bfs(start, _changes(task, False, False), stop)
    return bool(found)


def recoverable_states(task, states: set[int]) -> set[int]:
    """The states among `states` from which the goal is reachable with skill successes.

    `states` must be closed under skill successes (as `world_states` is)."""
    changes = _changes(task, False, False)
    predecessors: dict[int, list[int]] = {s: [] for s in states}
    for state in states:
        for pre_pos, pre_neg, add, delete in changes:
            if state & pre_pos == pre_pos and not state & pre_neg:
                predecessors[(state & ~delete) | add].append(state)
    good = {s for s in states if task.goal_holds(s)}
    queue = deque(good)
    while queue:
        for before in predecessors[queue.popleft()]:
            if before not in good:
                good.add(before)
                queue.append(before)
    return good


def load_task(paths: tuple[Path, ...]):
    """Load and ground a domain given as a tuple of paths (as in `ALL_DOMAINS`)."""
    from btsynth.domain.load import load_domain
    from btsynth.task.ground import ground

    return ground(load_domain([str(p) for p in paths]))
