"""Progress on stderr: a line per step when stderr is not a terminal, a rich bar when it is,
nothing with --quiet; never on stdout."""

from __future__ import annotations

import io

from btsynth.progress import Step
from btsynth_cli.progress import progress_display


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _run(stream, quiet=False) -> None:
    with progress_display("work", quiet=quiet, stream=stream) as progress:
        for done in range(3):
            progress(Step(done, 3, f"item {done}"))
        progress(Step(3, 3, "done"))


def test_a_line_per_step_when_not_a_terminal(capsys):
    stream = io.StringIO()
    _run(stream)
    assert stream.getvalue().splitlines() == ["work: [1/3] item 0", "work: [2/3] item 1",
                                              "work: [3/3] item 2"]
    assert capsys.readouterr().out == ""


def test_quiet_shows_nothing():
    stream = Terminal()
    _run(stream, quiet=True)
    assert stream.getvalue() == ""


def test_a_bar_on_a_terminal(capsys):
    stream = Terminal()
    _run(stream)
    assert "work" in stream.getvalue()
    assert "work: [1/3]" not in stream.getvalue()
    assert capsys.readouterr().out == ""


def test_simulate_draws_a_bar_for_a_long_batch_on_a_terminal(monkeypatch, capsys):
    from btsynth_cli.main import main
    from tests.support.catalogue import TREES_DIR, spec_path

    paths = [str(spec_path("two_rooms")), str(TREES_DIR / "two_rooms_rldc.xml")]
    for runs, drawn in (("250", True), ("20", False)):
        terminal = Terminal()
        monkeypatch.setattr("sys.stderr", terminal)
        main(["simulate", *paths, "--runs", runs])
        assert ("simulate" in terminal.getvalue()) is drawn
        assert capsys.readouterr().out.startswith("engine: ours")  # the report alone
    piped = io.StringIO()
    monkeypatch.setattr("sys.stderr", piped)
    main(["simulate", *paths, "--runs", "250"])
    assert piped.getvalue() == ""  # not a terminal: no line per run
