"""`check` prints a livelock's counterexample as a lasso, its loop marked."""

from __future__ import annotations

from btsynth.app.check import counterexample_text
from btsynth.verify.verifier import verify
from tests.support.livelock_cases import load_case


def test_livelock_counterexample_marks_its_loop(tmp_path):
    task, tree = load_case(tmp_path, "exit_on_failure")
    result = verify(task, tree)
    assert result.loop_starts_at == 1
    lines = counterexample_text(result).splitlines()
    marker = lines.index("  -- loop: steps 2-3 repeat forever; every skill succeeded, no "
                         "disturbance fired --")
    assert lines[marker - 2].startswith("    1.") and lines[marker + 1].startswith("    2.")
