"""`btsynth run` as a real process: Groot2 attaches over ZeroMQ during the run, and Ctrl-C
halts the tree (running skills get their halt call), completes the .btlog and exits 130."""

from __future__ import annotations

import signal
import socket
import struct
import subprocess
import sys
import time

import pytest

from btsynth.bt.xml import read_xml
from btsynth.sim.btcpp import btcpp_xml
from btsynth_cli.main import main
from tests.support.btlog import check_wellformed, read_btlog
from tests.support.catalogue import DOMAINS_DIR, REPO

pytest.importorskip("behaviortreepy")

BTSYNTH = [sys.executable, "-m", "btsynth_cli"]
PICK_PLACE = str(DOMAINS_DIR / "pick_place.yaml")
TREE = str(REPO / "generated" / "pick_place.backchain.xml")
PATIENCE = 120.0  # seconds before a hung process fails the test (never a timing assertion)
GROOT2_PROTOCOL, FULLTREE = 2, ord("T")

# Pick never completes: the run goes on until it is interrupted
ENDLESS_PICK = """

class Pick(Pick):
    def running(self, o, l):
        open({ticking!r}, "w").close()
        return RUNNING

    def halt(self, o, l):
        with open({halted!r}, "w") as mark:
            mark.write(f"{{o}} {{l}}")
"""


def endless_skills(tmp_path) -> tuple[str, object, object]:
    skills = tmp_path / "my_skills.py"
    ticking, halted = tmp_path / "ticking", tmp_path / "halted"
    assert main(["scaffold", PICK_PLACE, "-o", str(skills)]) == 0
    skills.write_text(skills.read_text() + ENDLESS_PICK.format(ticking=str(ticking),
                                                               halted=str(halted)))
    return str(skills), ticking, halted


def start_run(*flags: str) -> subprocess.Popen:
    return subprocess.Popen(BTSYNTH + ["run", PICK_PLACE, TREE, *flags], text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def wait_for(path, process: subprocess.Popen) -> None:
    deadline = time.monotonic() + PATIENCE
    while not path.exists():
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            out, err = process.communicate()
            pytest.fail(f"the run did not start ticking: {out}{err}")
        time.sleep(0.05)


def interrupt(process: subprocess.Popen) -> tuple[int, str, str]:
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=PATIENCE)
    return process.returncode, out, err


def free_port_pair() -> int:
    """A port P with P and P+1 free (Groot2Publisher uses both)."""
    for _ in range(100):
        with socket.socket() as first:
            first.bind(("", 0))
            port = first.getsockname()[1]
            if port >= 65535:
                continue
            with socket.socket() as second:
                try:
                    second.bind(("", port + 1))
                except OSError:
                    continue
            return port
    raise AssertionError("no free pair of ports")


def test_ctrl_c_halts_the_tree_completes_the_btlog_and_exits_130(tmp_path):
    skills, ticking, halted = endless_skills(tmp_path)
    btlog = tmp_path / "run.btlog"
    process = start_run("--skills", skills, "--rate", "200", "--btlog", str(btlog))
    wait_for(ticking, process)
    code, out, err = interrupt(process)
    assert code == 130, out + err
    assert "run: interrupted after" in out and "the tree was halted" in out
    assert "Traceback" not in err
    assert halted.read_text() == "box origin"  # the running skill got its halt call
    log = read_btlog(btlog)
    check_wellformed(log, btcpp_xml(read_xml(TREE))[0])
    pick = next(uid for uid, e in log.nodes().items() if e.get("name") == "Pick(box, origin)")
    assert log.statuses_of(pick) == ["RUNNING", "IDLE"]
    assert (log.transitions[-1].uid, log.transitions[-1].status) == (log.root_uid(), "IDLE")
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_groot2_client_receives_the_tree_during_a_run(tmp_path):
    zmq = pytest.importorskip("zmq")
    skills, ticking, _ = endless_skills(tmp_path)
    port = free_port_pair()
    process = start_run("--skills", skills, "--rate", "50", "--groot", str(port))
    try:
        wait_for(ticking, process)
        context = zmq.Context()
        client = context.socket(zmq.REQ)
        client.setsockopt(zmq.RCVTIMEO, int(PATIENCE * 1000))
        client.setsockopt(zmq.LINGER, 0)
        client.connect(f"tcp://127.0.0.1:{port}")
        request_id = 4242
        client.send(bytes([GROOT2_PROTOCOL, FULLTREE]) + struct.pack("<I", request_id))
        header, tree_xml = client.recv_multipart()
        client.close()
        context.term()
    finally:
        code, out, err = interrupt(process)
    assert code == 130, out + err
    assert header[:2] == bytes([GROOT2_PROTOCOL, FULLTREE])
    assert struct.unpack_from("<I", header, 2)[0] == request_id
    xml = tree_xml.decode()
    assert 'name="Pick(box, origin)"' in xml and 'name="mission with contingencies"' in xml
    assert f"Groot2: the tree is published on port {port}" in err
