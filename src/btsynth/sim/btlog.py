"""Groot2 replay files (`.btlog`), written by BehaviorTree.CPP's own FileLogger2.

The layout (BehaviorTree.CPP v4, `bt_file_logger_v2`): the 18 bytes `BTCPP4-FileLogger2` and
one protocol byte; a little-endian uint32 N and N bytes of the tree as XML (every node with
its `_uid`); a little-endian int64, the first timestamp in microseconds since the epoch; then
one 9-byte record per status transition: 6 bytes of microseconds since that first timestamp,
a uint16 node UID and one byte, the node's new status (0 IDLE, 1 RUNNING, 2 SUCCESS,
3 FAILURE, 4 SKIPPED), all little-endian.

FileLogger2 writes from a thread of its own and may drop the transitions still queued when
it is destroyed, so `BtlogRecorder.finish` first waits until the file holds the root's
return to IDLE: the end of a run that completed or was halted. It only reads the file
meanwhile: the logger's own flush() touches the stream the writer thread is writing (older
BehaviorTree.CPP releases hold no lock there), which garbled a record now and then.
"""

from __future__ import annotations

import os
import shutil
import struct
import tempfile
import time
from collections.abc import Sequence

from btsynth.bt.nodes import Node
from btsynth.common import StepKind
from btsynth.errors import InputError, ToolError
from btsynth.io import check_output, write_atomic
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime

HEADER = b"BTCPP4-FileLogger2"
RECORD_SIZE = 9
IDLE = 0
WAIT_SECONDS = 10.0  # for the logger's thread to write the last transitions


class BtlogRecorder:
    """A FileLogger2 on a BehaviorTree.CPP tree, writing `path` atomically when finished."""

    def __init__(self, bt, tree, path: str, inputs: tuple[str, ...] = ()):
        check_output(path, inputs)
        directory = os.path.dirname(path) or "."
        if not os.path.isdir(directory):
            raise InputError(f"cannot write {path}: directory {directory} does not exist", path)
        self.path = path
        self.inputs = inputs
        self._scratch = tempfile.mkdtemp(prefix="btsynth-btlog-")
        self._file = os.path.join(self._scratch, "run.btlog")
        self._root_uid = tree.root_node().uid()
        self._logger = bt.FileLogger(tree, self._file)

    def finish(self, ticked: bool) -> None:
        """Wait for the logger's last transition (the root back to IDLE, if the tree was
        ticked), close it and write the file. The caller halts the tree first."""
        try:
            data = self._wait(ticked)
            del self._logger
            write_atomic(self.path, data, self.inputs)
        finally:
            self.discard()

    def discard(self) -> None:
        """Close the logger and write nothing."""
        if hasattr(self, "_logger"):
            del self._logger
        shutil.rmtree(self._scratch, ignore_errors=True)

    def _wait(self, ticked: bool) -> bytes:
        deadline = time.monotonic() + WAIT_SECONDS
        while True:  # the writer thread flushes after every batch; calling the logger's
            # flush() from here would race with that thread on the same stream
            with open(self._file, "rb") as handle:
                data = handle.read()
            if _complete(data, self._root_uid if ticked else None):
                return data
            if time.monotonic() > deadline:
                raise ToolError("BehaviorTree.CPP's file logger did not write the whole run "
                                f"within {WAIT_SECONDS:.0f} s")
            time.sleep(0.002)


def _complete(data: bytes, root_uid: int | None) -> bool:
    """The file holds the header, the tree, the first timestamp and whole records, among
    them the root's return to IDLE (no record at all when `root_uid` is None). The root
    returns to IDLE only when the run is over (it completed, or was halted), and the logger
    writes transitions in order, so every earlier transition is in the file then."""
    start = len(HEADER) + 1
    if len(data) < start + 4:
        return False
    (size,) = struct.unpack_from("<I", data, start)
    base = start + 4 + size + 8
    if len(data) < base or (len(data) - base) % RECORD_SIZE:
        return False
    if root_uid is None:
        return len(data) == base
    records = (data[i:i + RECORD_SIZE] for i in range(base, len(data), RECORD_SIZE))
    return any(int.from_bytes(r[6:8], "little") == root_uid and r[8] == IDLE for r in records)


def world_of(task: GroundTask, atoms: Sequence[str]) -> int:
    """The world state in which exactly `atoms` (written as `str(atom)`) are true."""
    bits = {str(a): i for i, a in enumerate(task.atoms)}
    return sum(1 << bits[a] for a in atoms if a in bits)


def record_replay(tree: Node, task: GroundTask, regime: Regime, start: int, steps,
                  path: str, inputs: tuple[str, ...] = ()) -> None:
    """Re-enact a recorded run in BehaviorTree.CPP, with its recorded outcome choices and
    disturbances, and save it as a Groot2 replay at `path`; the tree is halted at the end.

    `steps` are a verifier counterexample's steps or `montecarlo.recorded_steps(run)`.
    ToolError if BehaviorTree.CPP does not take the recorded run's path (root statuses).
    """
    from btsynth.sim.btcpp import BtcppEngine
    from btsynth.sim.montecarlo import replay_in_session

    session = BtcppEngine(tree, task, regime).session()
    recorder = BtlogRecorder(session.bt, session.tree, path, inputs)
    try:
        try:
            replayed = replay_in_session(session, task, start, steps)
        except ValueError as error:
            raise ToolError(f"BehaviorTree.CPP did not re-enact the recorded run: "
                            f"{error}") from None
        for number, (step, done) in enumerate(zip(steps, replayed, strict=True), 1):
            if step.status != done.status:
                raise ToolError(f"BehaviorTree.CPP did not re-enact the recorded run: step "
                                f"{number} ends {done.status or 'a disturbance'}, recorded "
                                f"{step.status or 'a disturbance'}")
        session.halt()
    except BaseException:
        recorder.discard()
        raise
    recorder.finish(ticked=any(step.event == StepKind.TICK for step in steps))
