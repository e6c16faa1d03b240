"""One tick of a tree over a set of worlds at once, computed from the tree's structure.

The tick from one tree memory is a function of the world: every world follows one path
through the tree (for each combination of outcome choices), and a path tests world bits,
applies the effects of the actions that complete, and writes the memory. `branches`
follows all paths at once: a *symbolic state* is (memory, bits set, bits cleared, choices
so far) together with the BDD of the start worlds that are in it; a test splits the BDD,
an effect changes the set / cleared bits, and states that meet again with the same key are
merged (their BDDs OR-ed), so the work grows with the tree, not with the worlds. A
subtree reads and writes only its own memory slots, so its tick from one (own slots, bits
set, bits cleared) is computed once and kept (`_Node.tick`): from the memories of a
reactive tree, which differ only along the path to the running action, most subtrees are
ticked from the same state. A memory lists only its slots that are not 0.

The semantics are the ones of `btsynth.bt.control` and `btsynth.sim.tick`, node kind by
node kind, with the same memory slot values (so the configurations are the same as the
explicit engine's, one to one): a slot per stateful control node in pre-order, a slot per
action leaf; bit 0 means RUNNING. Tests under one parent are not merged here (the explicit
engine merges them into one test, with a different child numbering in the slot: a
renaming of memory values, not a change of behaviour).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from btsynth.bt.control import FAILURE, RUNNING, SUCCESS
from btsynth.bt.nodes import BUILTINS, Category, Node
from btsynth.common import Failures
from btsynth.domain.model import Atom
from btsynth.errors import LimitReached
from btsynth.sim.tick import Executable
from btsynth.task.ground import GroundSkill
from btsynth.verify.symbolic.worlds import Function, WorldVars

Memory = tuple[tuple[int, int], ...]  # (slot, value) for the slots that are not 0, by slot
Key = tuple[Memory, int, int, tuple[int, ...]]  # memory, bits set, bits cleared, choices
States = dict[Key, Function]
NEVER = (-1, 0)  # a test that never holds
_MAX_LOOPS = 4  # passes of a loop decorator in one tick: two ticks of its child, the
# used-up attempts, the end


@dataclass(frozen=True)
class Branch:
    """Every world of `guard` ticked from memory `memory` with these outcome choices ends
    with root `status`, bits `set` set and `clear` cleared, and memory `after`."""

    memory: Memory
    status: int
    after: Memory  # fresh memory unless status is RUNNING
    set: int
    clear: int
    choices: tuple[int, ...]
    guard: Function


@dataclass
class Results:
    """The states a node returns, by status."""

    running: States
    success: States
    failure: States

    def of(self, status: int) -> States:
        if status == RUNNING:
            return self.running
        return self.success if status == SUCCESS else self.failure


def _empty() -> Results:
    return Results({}, {}, {})


def _add(states: States, key: Key, guard: Function) -> None:
    found = states.get(key)
    states[key] = guard if found is None else found | guard


def _get(memory: Memory, slot: int) -> int:
    for s, value in memory:
        if s >= slot:
            return value if s == slot else 0
    return 0


def _put(memory: Memory, slot: int, value: int) -> Memory:
    for i, (s, old) in enumerate(memory):
        if s == slot:
            if old == value:
                return memory
            return memory[:i] + ((slot, value),) * bool(value) + memory[i + 1:]
        if s > slot:
            return memory[:i] + ((slot, value),) + memory[i:] if value else memory
    return memory + ((slot, value),) if value else memory


def _span(memory: Memory, first: int, end: int) -> tuple[int, int]:
    """The positions in `memory` of the slots first..end - 1."""
    i = 0
    while i < len(memory) and memory[i][0] < first:
        i += 1
    j = i
    while j < len(memory) and memory[j][0] < end:
        j += 1
    return i, j


def _with_memory(key: Key, memory: Memory) -> Key:
    return (memory,) + key[1:]


def _write_slot(target: States, states: States, slot: int, value: int) -> None:
    """Add `states` to `target` with `value` written in memory slot `slot`."""
    for key, guard in states.items():
        _add(target, _with_memory(key, _put(key[0], slot, value)), guard)


# one memoised tick of a subtree from one input state: per outcome (status, the subtree's
# slots after, bits set, bits cleared, choices added, the worlds of the input that take it)
Transfer = tuple[tuple[int, Memory, int, int, tuple[int, ...], Function], ...]


class _Context:
    def __init__(self, worlds: WorldVars, deadline: float | None = None) -> None:
        self.worlds = worlds
        self.deadline = deadline  # time.monotonic(): a tick of a large tree takes seconds
        self.splits = 0
        # (subtree, its slots, bits set, bits cleared) -> its tick from that state
        self.transfers: dict[tuple[_Node, Memory, int, int], Transfer] = {}

    def split(self, states: States, test: tuple[int, int]) -> tuple[States, States]:
        """(states where the test holds on the current world, states where it does not)."""
        self.splits += 1
        if self.deadline is not None and not self.splits & 0xFF and \
                time.monotonic() > self.deadline:
            raise LimitReached("limit reached: `timeout` ran out while ticking the tree "
                               "symbolically, without a verdict", "timeout")
        yes: States = {}
        no: States = {}
        pos, neg = test
        for key, guard in states.items():
            _, set_, clear, _ = key
            if pos == -1 or pos & clear or neg & set_:
                _add(no, key, guard)
                continue
            cube = self.worlds.cube(pos & ~set_, neg & ~clear)
            inside, outside = guard & cube, guard & ~cube
            if inside != self.worlds.false:
                _add(yes, key, inside)
            if outside != self.worlds.false:
                _add(no, key, outside)
        return yes, no


class _Node:
    slot: int | None = None
    slots: tuple[int, int] = (0, 0)  # the memory slots of the subtree: [first, end)

    def tick(self, states: States, ctx: _Context) -> Results:
        """The tick of the subtree from every state of `states`. It reads and writes only
        its own slots, and its outcomes are those from the input worlds "true" restricted
        to the input worlds, so one tick per (own slots, bits set, bits cleared) is
        computed (`step`) and kept: across the memories of a tree, most subtrees are
        ticked from the same state again and again."""
        results = _empty()
        first, end = self.slots
        false = ctx.worlds.false
        for (memory, set_, clear, choices), guard in states.items():
            i, j = _span(memory, first, end)
            own = memory[i:j]
            found = ctx.transfers.get((self, own, set_, clear))
            if found is None:
                found = ctx.transfers[(self, own, set_, clear)] = self._transfer(
                    own, set_, clear, ctx)
            for status, after, set_after, clear_after, made, worlds in found:
                inside = guard if worlds == ctx.worlds.true else guard & worlds
                if inside == false:
                    continue
                key = (memory[:i] + after + memory[j:] if after != own else memory,
                       set_after, clear_after, choices + made if made else choices)
                _add(results.of(status), key, inside)
        return results

    def _transfer(self, own: Memory, set_: int, clear: int, ctx: _Context) -> Transfer:
        """The tick from the subtree's own slots `own` alone (it reads no other)."""
        first, end = self.slots
        results = self.step({(own, set_, clear, ()): ctx.worlds.true}, ctx)
        out = []
        for status in (RUNNING, SUCCESS, FAILURE):
            for (after, set_after, clear_after, made), worlds in results.of(status).items():
                if after and (after[0][0] < first or after[-1][0] >= end):
                    raise AssertionError("a subtree wrote a memory slot outside its own")
                out.append((status, after, set_after, clear_after, made, worlds))
        return tuple(out)

    def step(self, states: States, ctx: _Context) -> Results:
        raise NotImplementedError

    def halt(self, memory: Memory) -> Memory:
        return memory

    def running(self, memory: Memory) -> bool:
        return self.slot is not None and bool(_get(memory, self.slot) & 1)


class _Test(_Node):
    def __init__(self, test: tuple[int, int]) -> None:
        self.test = test

    def tick(self, states, ctx):
        yes, no = ctx.split(states, self.test)
        return Results({}, yes, no)


class _Constant(_Node):
    def __init__(self, status: int) -> None:
        self.status = status

    def tick(self, states, ctx):
        results = _empty()
        results.of(self.status).update(states)
        return results


class _Action(_Node):
    """A world action (`btsynth.sim.tick`): slot (progress << 1) | 1 while RUNNING."""

    slot: int

    def __init__(self, slot: int, skill: GroundSkill | None, outcomes) -> None:
        self.slot = self.own_slot = slot
        self.skill = skill
        self.outcomes = outcomes  # (add, delete, status) per outcome, success first

    def step(self, states, ctx):
        results = _empty()
        skill, slot = self.skill, self.own_slot
        if skill is None:  # the ground skill does not exist: it fails at start
            results.failure.update(states)
            return results
        fresh: States = {}
        finishing: States = {}
        for key, guard in states.items():
            v = _get(key[0], slot)
            if not v:
                fresh[key] = guard
            elif v >> 1 < skill.duration:
                _add(results.running, _with_memory(key, _put(key[0], slot, v + 2)), guard)
            else:
                _add(finishing, _with_memory(key, _put(key[0], slot, 0)), guard)
        pre = (skill.pre_pos, skill.pre_neg)
        started, failed = ctx.split(fresh, pre)
        for key, guard in failed.items():
            _add(results.failure, key, guard)
        for key, guard in started.items():
            if skill.duration <= 0:
                _add(finishing, key, guard)
            else:
                _add(results.running, _with_memory(key, _put(key[0], slot, 3)), guard)
        ready, failed = ctx.split(finishing, pre)
        for key, guard in failed.items():
            _add(results.failure, key, guard)
        several = len(self.outcomes) > 1
        for (memory, set_, clear, choices), guard in ready.items():
            for k, (add, delete, status) in enumerate(self.outcomes):
                key = (memory, (set_ & ~delete) | add, (clear | delete) & ~add,
                       choices + (k,) if several else choices)
                _add(results.of(status), key, guard)
        return results

    def halt(self, memory):
        return _put(memory, self.own_slot, 0)


class _Map(_Node):
    """Inverter, ForceSuccess, ForceFailure: the child's status mapped; no slot."""

    def __init__(self, kid: _Node, table: dict[int, int]) -> None:
        self.kid = kid
        self.table = table

    def step(self, states, ctx):
        inner = self.kid.tick(states, ctx)
        results = _empty()
        for status in (RUNNING, SUCCESS, FAILURE):
            target = results.of(self.table[status])
            for key, guard in inner.of(status).items():
                _add(target, key, guard)
        return results

    def halt(self, memory):
        return self.kid.halt(memory)

    def running(self, memory):
        return self.kid.running(memory)


def _halt_child(kid: _Node, memory: Memory) -> Memory:
    return kid.halt(memory) if kid.running(memory) else memory


class _Composite(_Node):
    """A control node whose slot holds (the child it is at << 1) | RUNNING."""

    slot: int
    kids: tuple[_Node, ...]
    keeps_child = False  # SequenceWithMemory: a halt keeps the child it resumes at

    def by_child(self, states: States) -> dict[int, States]:
        """`states` split by the child each one is at."""
        at: dict[int, States] = {}
        for key, guard in states.items():
            at.setdefault(_get(key[0], self.slot) >> 1, {})[key] = guard
        return at

    def halt(self, memory):
        v = _get(memory, self.slot)
        memory = _put(memory, self.slot, v & -2 if self.keeps_child else 0)
        i = v >> 1
        return _halt_child(self.kids[i], memory) if i < len(self.kids) else memory


class _Chain(_Composite):
    """Sequence (go_on SUCCESS) and Fallback (go_on FAILURE): resume at the RUNNING child."""

    def __init__(self, slot: int, kids: tuple[_Node, ...], go_on: int) -> None:
        self.slot, self.kids, self.go_on = slot, kids, go_on

    def step(self, states, ctx):
        results = _empty()
        slot, go_on = self.slot, self.go_on
        resume = self.by_child(states)
        current: States = {}
        for k, kid in enumerate(self.kids):
            for key, guard in resume.get(k, {}).items():
                _add(current, key, guard)
            if not current:
                continue
            inner = kid.tick(current, ctx)
            _write_slot(results.running, inner.running, slot, (k << 1) | 1)
            stop = FAILURE if go_on == SUCCESS else SUCCESS
            _write_slot(results.of(stop), inner.of(stop), slot, 0)
            current = inner.of(go_on)
        _write_slot(results.of(go_on), current, slot, 0)
        return results


class _SequenceWithMemory(_Composite):
    """Keeps its child on FAILURE and on halt; BT.CPP's wake-up yield after a child that
    succeeded without having been RUNNING."""

    keeps_child = True

    def __init__(self, slot: int, kids: tuple[_Node, ...]) -> None:
        self.slot, self.kids = slot, kids

    def step(self, states, ctx):
        results = _empty()
        slot, n = self.slot, len(self.kids)
        resume = self.by_child(states)
        current: States = {}
        for k, kid in enumerate(self.kids):
            for key, guard in resume.get(k, {}).items():
                _add(current, key, guard)
            if not current:
                continue
            was_running = {key: g for key, g in current.items() if kid.running(key[0])}
            was_idle = {key: g for key, g in current.items() if not kid.running(key[0])}
            following: States = {}
            for part, idle in ((was_running, False), (was_idle, True)):
                if not part:
                    continue
                inner = kid.tick(part, ctx)
                _write_slot(results.running, inner.running, slot, (k << 1) | 1)
                _write_slot(results.failure, inner.failure, slot, k << 1)
                if k < n - 1 and idle:  # BT.CPP's wake-up yield
                    _write_slot(results.running, inner.success, slot, ((k + 1) << 1) | 1)
                else:
                    for key, guard in inner.success.items():
                        _add(following, key, guard)
            current = following
        _write_slot(results.success, current, slot, 0)
        return results


class _Reactive(_Composite):
    """ReactiveSequence (go_on SUCCESS) and ReactiveFallback (go_on FAILURE): every tick
    from child 0; the RUNNING child right of the one that stops the node is halted."""

    def __init__(self, slot: int, kids: tuple[_Node, ...], go_on: int) -> None:
        self.slot, self.kids, self.go_on = slot, kids, go_on

    def step(self, states, ctx):
        results = _empty()
        slot, go_on = self.slot, self.go_on
        current = states
        for k, kid in enumerate(self.kids):
            if not current:
                break
            inner = kid.tick(current, ctx)
            for status in (RUNNING, SUCCESS, FAILURE):
                if status == go_on:
                    continue
                value = (k << 1) | 1 if status == RUNNING else 0
                for key, guard in inner.of(status).items():
                    memory = key[0]
                    r = _get(memory, slot) >> 1
                    if r > k:
                        memory = self.kids[r].halt(memory)
                    _add(results.of(status), _with_memory(key, _put(memory, slot, value)),
                         guard)
            current = inner.of(go_on)
        _write_slot(results.of(go_on), current, slot, 0)
        return results


class _Parallel(_Node):
    """The slot holds 1 | succeeded << 1 | failed << (n + 1); during the tick it holds the
    children finished so far (its children never read it)."""

    slot: int

    def __init__(self, slot: int, kids: tuple[_Node, ...], need_success: int,
                 need_failure: int) -> None:
        self.slot = self.own_slot = slot
        self.kids = kids
        self.need_success, self.need_failure = need_success, need_failure

    def _finished(self, memory: Memory) -> tuple[int, int]:
        n = len(self.kids)
        v = _get(memory, self.own_slot)
        return (v >> 1) & ((1 << n) - 1), v >> (n + 1)

    def _halt_unfinished(self, memory: Memory, unfinished: int) -> Memory:
        for k, kid in enumerate(self.kids):
            if unfinished >> k & 1:
                memory = _halt_child(kid, memory)
        return memory

    def _completes(self, memory: Memory) -> int | None:
        n = len(self.kids)
        succeeded, failed = self._finished(memory)
        ns, nf = succeeded.bit_count(), failed.bit_count()
        if ns >= self.need_success:
            return SUCCESS
        if n - nf < self.need_success or nf == self.need_failure:
            return FAILURE
        return None

    def step(self, states, ctx):
        results = _empty()
        n, slot = len(self.kids), self.slot
        full = (1 << n) - 1
        degenerate = self.need_success == 0 or self.need_failure == 0
        current = states
        for k, kid in enumerate(self.kids):
            bit = 1 << k
            done = {key: g for key, g in current.items()
                    if (self._finished(key[0])[0] | self._finished(key[0])[1]) & bit}
            todo = {key: g for key, g in current.items() if key not in done}
            following: States = dict(done)
            if todo:
                inner = kid.tick(todo, ctx)
                for status in (RUNNING, SUCCESS, FAILURE):
                    for key, guard in inner.of(status).items():
                        succeeded, failed = self._finished(key[0])
                        if status == SUCCESS:
                            succeeded |= bit
                        elif status == FAILURE:
                            failed |= bit
                        memory = _put(key[0], slot, 1 | succeeded << 1 | failed << (n + 1))
                        ending = self._completes(memory) \
                            if degenerate or status != RUNNING else None
                        if ending == SUCCESS and not degenerate and status != SUCCESS:
                            ending = None  # only a success meets the success threshold
                        if ending == FAILURE and not degenerate and status != FAILURE:
                            ending = None
                        if ending is None:
                            _add(following, _with_memory(key, memory), guard)
                            continue
                        memory = self._halt_unfinished(_put(memory, slot, 0),
                                                       full & ~(succeeded | failed))
                        _add(results.of(ending), _with_memory(key, memory), guard)
            current = following
        for key, guard in current.items():
            succeeded, failed = self._finished(key[0])
            memory = _put(key[0], slot, 1 | succeeded << 1 | failed << (n + 1))
            _add(results.running, _with_memory(key, memory), guard)
        return results

    def halt(self, memory):
        n = len(self.kids)
        succeeded, failed = self._finished(memory)
        memory = _put(memory, self.slot, 0)
        return self._halt_unfinished(memory, ((1 << n) - 1) & ~(succeeded | failed))


class _Loop(_Node):
    """RetryUntilSuccessful (stop_on SUCCESS) and Repeat (stop_on FAILURE): the slot holds
    (attempts so far << 1) | 1 while RUNNING (no count when unbounded, limit -1)."""

    slot: int

    def __init__(self, slot: int, kid: _Node, stop_on: int, limit: int) -> None:
        self.slot, self.kid, self.stop_on, self.limit = slot, kid, stop_on, limit

    def step(self, states, ctx):
        results = _empty()
        slot, kid, limit = self.slot, self.kid, self.limit
        forever = limit == -1
        exhausted = FAILURE if self.stop_on == SUCCESS else SUCCESS
        looping = exhausted
        # states keyed with the attempt count in the slot while the loop runs
        current = {_with_memory(key, _put(key[0], slot,
                                          0 if forever else _get(key[0], slot) >> 1)): guard
                   for key, guard in states.items()}
        for _ in range(_MAX_LOOPS):
            if not current:
                return results
            ticking = {key: g for key, g in current.items()
                       if forever or _get(key[0], slot) < limit}
            _write_slot(results.of(exhausted),
                        {key: g for key, g in current.items() if key not in ticking}, slot, 0)
            following: States = {}
            for idle in (False, True):
                part = {key: g for key, g in ticking.items() if kid.running(key[0]) != idle}
                if not part:
                    continue
                inner = kid.tick(part, ctx)
                for key, guard in inner.running.items():
                    count = _get(key[0], slot)
                    value = 1 if forever else (count << 1) | 1
                    _add(results.running, _with_memory(key, _put(key[0], slot, value)), guard)
                _write_slot(results.of(self.stop_on), inner.of(self.stop_on), slot, 0)
                for key, guard in inner.of(looping).items():
                    count = _get(key[0], slot) if forever else _get(key[0], slot) + 1
                    if idle and (forever or count < limit):  # BT.CPP's wake-up yield
                        value = 1 if forever else (count << 1) | 1
                        _add(results.running, _with_memory(key, _put(key[0], slot, value)),
                             guard)
                    else:
                        _add(following, _with_memory(key, _put(key[0], slot, count)), guard)
            current = following
        raise AssertionError("a loop decorator ticked its child more often than twice")

    def halt(self, memory):
        memory = _put(memory, self.slot, 0)
        return _halt_child(self.kid, memory)


class _KeepRunningUntilFailure(_Node):
    slot: int

    def __init__(self, slot: int, kid: _Node) -> None:
        self.slot, self.kid = slot, kid

    def step(self, states, ctx):
        results = _empty()
        inner = self.kid.tick(states, ctx)
        _write_slot(results.failure, inner.failure, self.slot, 0)
        for status in (RUNNING, SUCCESS):
            _write_slot(results.running, inner.of(status), self.slot, 1)
        return results

    def halt(self, memory):
        memory = _put(memory, self.slot, 0)
        return _halt_child(self.kid, memory)


_FLIP = {RUNNING: RUNNING, SUCCESS: FAILURE, FAILURE: SUCCESS}
_FORCE_SUCCESS = {RUNNING: RUNNING, SUCCESS: SUCCESS, FAILURE: SUCCESS}
_FORCE_FAILURE = {RUNNING: RUNNING, SUCCESS: FAILURE, FAILURE: FAILURE}
_MAPS = {"Inverter": _FLIP, "ForceSuccess": _FORCE_SUCCESS, "ForceFailure": _FORCE_FAILURE}


def _outcome_effects(skill: GroundSkill, failures: str) -> tuple[tuple[int, int, int], ...]:
    """(add, delete, status) per outcome, success first (as `btsynth.sim.tick` has them)."""
    effects = [(skill.add, skill.delete, SUCCESS)]
    if failures != Failures.NONE:
        effects += [(f.add, f.delete, FAILURE) for f in skill.failures]
    if failures == Failures.ANY:
        effects.append((0, 0, FAILURE))
    return tuple(effects)


def _int_port(node: Node, key: str) -> int:
    return int(node.port(key, dict(BUILTINS[node.kind][1])[key]) or 0)


def _threshold(node: Node, key: str, n: int) -> int:
    value = _int_port(node, key)
    return n + 1 + value if value < 0 else value


class SymbolicTree:
    """A tree compiled for symbolic ticking, from an already compiled explicit `exe` (which
    has checked the tree against the domain and resolved its actions)."""

    def __init__(self, exe: Executable, worlds: WorldVars,
                 deadline: float | None = None) -> None:
        self.exe = exe
        self.ctx = _Context(worlds, deadline)
        self.slots = 0
        self._actions = list(exe.actions)
        self._next_action = 0
        self.root = self._build(exe.tree)
        self.fresh: Memory = ()

    def _slot(self) -> int:
        self.slots += 1
        return self.slots - 1

    def _build(self, node: Node) -> _Node:
        first = self.slots
        built = self._build_node(node)
        built.slots = (first, self.slots)
        return built

    def _build_node(self, node: Node) -> _Node:
        if node.kind not in BUILTINS:
            if node.category is Category.CONDITION:
                return _Test(self._condition(node))
            info = self._actions[self._next_action]
            self._next_action += 1
            if info.node is not node:
                raise AssertionError("the explicit and the symbolic tree disagree on actions")
            skill = info.skill
            outcomes = () if skill is None else _outcome_effects(skill, self.exe.failures)
            return _Action(self._slot(), skill, outcomes)
        kind = node.kind
        build: Callable[[Node], _Node] = self._build
        if kind in _MAPS:
            return _Map(build(node.children[0]), _MAPS[kind])
        if kind == "SubTree":
            return build(node.children[0])
        if kind == "AlwaysSuccess":
            return _Constant(SUCCESS)
        if kind == "AlwaysFailure":
            return _Constant(FAILURE)
        slot = self._slot()  # pre-order, like the explicit engine
        kids = tuple(build(c) for c in node.children)
        if kind in ("Sequence", "Fallback"):
            return _Chain(slot, kids, SUCCESS if kind == "Sequence" else FAILURE)
        if kind in ("ReactiveSequence", "ReactiveFallback"):
            return _Reactive(slot, kids, SUCCESS if kind == "ReactiveSequence" else FAILURE)
        if kind == "SequenceWithMemory":
            return _SequenceWithMemory(slot, kids)
        if kind == "Parallel":
            n = len(kids)
            return _Parallel(slot, kids, _threshold(node, "success_count", n),
                             _threshold(node, "failure_count", n))
        if kind == "RetryUntilSuccessful":
            return _Loop(slot, kids[0], SUCCESS, _int_port(node, "num_attempts"))
        if kind == "Repeat":
            return _Loop(slot, kids[0], FAILURE, _int_port(node, "num_cycles"))
        if kind == "KeepRunningUntilFailure":
            return _KeepRunningUntilFailure(slot, kids[0])
        raise AssertionError(f"no symbolic semantics for the built-in node {kind}")

    def _condition(self, node: Node) -> tuple[int, int]:
        task = self.exe.task
        predicate = next(p for p in task.spec.predicates if p.node_id == node.kind)
        bit = task.bit(Atom(predicate.name, tuple(v for _, v in node.ports)))
        if bit is True:
            return (0, 0)
        if bit is False:
            return NEVER
        return (bit, 0)

    def branches(self, memory: Memory) -> tuple[Branch, ...]:
        """Every outcome of one tick from `memory`, over every world."""
        start: States = {(memory, 0, 0, ()): self.ctx.worlds.true}
        results = self.root.tick(start, self.ctx)
        out = []
        for status in (RUNNING, SUCCESS, FAILURE):
            for (after, set_, clear, choices), guard in results.of(status).items():
                out.append(Branch(memory, status, after if status == RUNNING else self.fresh,
                                  set_, clear, choices, guard))
        return tuple(out)
