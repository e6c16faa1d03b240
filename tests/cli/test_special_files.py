"""Special files as outputs and inputs: a FIFO, a character device or `-` is written to (never
renamed over), a directory or an over-long name is a clear error, an input that is not a
regular file is refused without waiting on it, and a signal during a write leaves no
temporary file."""

from __future__ import annotations

import os
import signal
import stat
import subprocess
import sys
import textwrap
import threading

import pytest

from btsynth import io as btio
from btsynth.bt.xml import read_xml_text
from btsynth.errors import InputError
from btsynth_cli.main import main
from tests.support.catalogue import spec_path

OLD = "old content\n" * 100


def run_cli(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def leftovers(directory) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


# -- outputs -------------------------------------------------------------------------------

def test_generate_into_a_fifo_writes_to_it_and_leaves_it_a_fifo(tmp_path, capsys):
    fifo = tmp_path / "tree.fifo"
    os.mkfifo(fifo)
    received: list[bytes] = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()), daemon=True)
    reader.start()
    code, out, err = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", fifo)
    reader.join(timeout=60)
    assert code == 0, err
    assert not reader.is_alive()
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    read_xml_text(received[0], "from the fifo")  # the whole tree went through the pipe
    assert leftovers(tmp_path) == []


def test_a_character_device_output_is_written_to_not_replaced(tmp_path, capsys):
    null = tmp_path / "null"
    try:
        os.mknod(null, stat.S_IFCHR | 0o666, os.makedev(1, 3))  # a /dev/null of our own
    except PermissionError:
        pytest.skip("creating a device node needs root")
    code, _, err = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", null)
    assert code == 0, err
    assert stat.S_ISCHR(os.stat(null).st_mode)
    assert leftovers(tmp_path) == []


def test_dash_writes_the_tree_to_standard_output(tmp_path, capsys):
    code, out, err = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", "-")
    assert code == 0, err
    read_xml_text(out, "stdout")
    assert "backchain:" in err  # the summary goes to stderr, out of the tree's way
    assert not (tmp_path / "-").exists()


def test_a_directory_as_output_is_refused_before_any_work(tmp_path, capsys):
    code, _, err = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", tmp_path)
    assert code == 2 and "expected an output file, found a directory" in err, err


@pytest.mark.parametrize("command", [
    ("generate", str(spec_path("two_rooms")), "-o"),
    ("export-pddl", str(spec_path("two_rooms")), "-o"),
    ("render", "tests/trees/two_rooms_rldc.xml", "-o"),
])
def test_a_name_over_255_bytes_is_a_clear_error(tmp_path, capsys, command):
    long_name = tmp_path / ("t" * 300 + ".svg")
    code, _, err = run_cli(capsys, *command, long_name)
    assert code == 2 and "file name too long: 304 bytes, at most 255" in err, err
    assert "Traceback" not in err and list(tmp_path.iterdir()) == []


def test_a_name_near_the_limit_is_written(tmp_path, capsys):
    name = tmp_path / ("t" * 251 + ".xml")  # 255 bytes: its temporary file's name is shorter
    code, _, err = run_cli(capsys, "generate", spec_path("two_rooms"), "-o", name)
    assert code == 0, err
    assert name.is_file() and leftovers(tmp_path) == []


def test_a_socket_is_not_an_output(tmp_path):
    import socket

    path = tmp_path / "s"
    server = socket.socket(socket.AF_UNIX)
    server.bind(str(path))
    try:
        with pytest.raises(InputError, match="found a socket"):
            btio.check_output(path)
    finally:
        server.close()


SIGNAL_SCRIPT = textwrap.dedent("""
    import os, signal, sys
    from btsynth import io as btio
    target, number = sys.argv[1], int(sys.argv[2])
    # as in a terminal: a process started in the background inherits SIGINT ignored
    signal.signal(signal.SIGINT, signal.default_int_handler)
    real_fsync = os.fsync

    def fsync(fd):  # the signal arrives while the temporary file is being written
        os.kill(os.getpid(), number)
        real_fsync(fd)

    os.fsync = fsync
    btio.write_atomic(target, "new content\\n" * 1000)
    print("the signal did not stop the process")
""")


@pytest.mark.parametrize("name", ["SIGTERM", "SIGINT", "SIGHUP"])
def test_a_signal_during_the_write_leaves_no_temporary_file(tmp_path, name):
    target = tmp_path / "out.xml"
    target.write_text(OLD)
    number = getattr(signal, name)
    done = subprocess.run([sys.executable, "-c", SIGNAL_SCRIPT, str(target), str(number)],
                          capture_output=True, text=True, timeout=120)
    assert "did not stop" not in done.stdout, done  # the signal did take effect
    assert done.returncode != 0
    assert leftovers(tmp_path) == []
    assert target.read_text() in (OLD, "new content\n" * 1000)  # old or new, never half


# -- inputs --------------------------------------------------------------------------------

def test_a_character_device_as_spec_is_refused(capsys):
    code, _, err = run_cli(capsys, "validate", "/dev/zero")
    assert code == 2 and "/dev/zero: expected a regular file, found a character device" in err


@pytest.mark.parametrize("command", ["validate", "show"])
def test_a_directory_as_input_is_refused(tmp_path, capsys, command):
    code, _, err = run_cli(capsys, command, tmp_path)
    assert code == 2 and f"{tmp_path}: expected a regular file, found a directory" in err, err


def test_a_manifest_that_is_a_fifo_or_a_directory_is_refused(tmp_path, capsys):
    os.mkfifo(tmp_path / "manifest.yaml")
    code, _, err = run_cli(capsys, "check", tmp_path)
    assert code == 2 and "manifest.yaml: expected a regular file, found a FIFO" in err, err
    (tmp_path / "manifest.yaml").unlink()
    (tmp_path / "manifest.yaml").mkdir()
    code, _, err = run_cli(capsys, "check", tmp_path)
    assert code == 2 and "manifest.yaml: expected a regular file, found a directory" in err


def test_a_fifo_as_input_is_refused_without_waiting_for_a_writer(tmp_path):
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    done = subprocess.run([sys.executable, "-m", "btsynth_cli", "validate", str(fifo)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, done
    assert "expected a regular file, found a FIFO" in done.stderr
    tree = subprocess.run([sys.executable, "-m", "btsynth_cli", "show", str(fifo)],
                          capture_output=True, text=True, timeout=120)
    assert tree.returncode == 2 and "found a FIFO" in tree.stderr


def test_an_input_over_the_size_limit_is_refused(tmp_path, capsys):
    big = tmp_path / "big.yaml"
    with open(big, "wb") as handle:
        handle.truncate(btio.MAX_INPUT_BYTES + 1)  # sparse: costs no disk
    code, _, err = run_cli(capsys, "validate", big)
    assert code == 2 and "larger than the input size limit (16,777,216 bytes)" in err, err
    with pytest.raises(InputError, match="larger than the input size limit"):
        btio.read_input(spec_path("two_rooms"), limit=10)


def test_dash_as_input_reads_standard_input(tmp_path):
    spec = spec_path("two_rooms").read_text()
    done = subprocess.run([sys.executable, "-m", "btsynth_cli", "validate", "-"], input=spec,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.startswith("domain two_rooms"), done
    tree = subprocess.run([sys.executable, "-m", "btsynth_cli", "generate",
                           str(spec_path("two_rooms")), "-o", "-"],
                          capture_output=True, text=True, timeout=120)
    verified = subprocess.run([sys.executable, "-m", "btsynth_cli", "verify",
                               str(spec_path("two_rooms")), "-"], input=tree.stdout,
                              capture_output=True, text=True, timeout=120)
    assert verified.returncode == 0 and "verdict: converges" in verified.stdout, verified
