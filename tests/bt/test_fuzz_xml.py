"""Fuzzing the BehaviorTree.CPP XML reader: mutated shipped and hand-written trees, and random
bytes, are read or refused with an InputError `file:line: message`; and `btsynth verify` on a
mutated tree ends with exit 0, 1 or 2, never with an escaped exception."""

from __future__ import annotations

import contextlib
import io

import pytest
from hypothesis import event, given
from hypothesis import strategies as st

from btsynth.bt.xml import read_xml
from btsynth_cli.main import main
from tests.support.catalogue import REPO, spec_path
from tests.support.mutations import (
    FUZZ_SETTINGS,
    XML_TOKENS,
    mutated_text,
    random_bytes,
    read_or_refuse,
)

TREES = REPO / "tests" / "trees"
GENERATED = REPO / "generated"

HAND_WRITTEN = """<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- explicit form, a SubTree, a retry and metadata -->
  <BehaviorTree ID="Main">
    <Fallback name="top">
      <Condition ID="RobotAt" l="goal" name="at goal"/>
      <SubTree ID="Go" _autoremap="false"/>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="Go">
    <Sequence>
      <Action ID="MoveTo" to="goal" from="origin"/>
      <RetryUntilSuccessful num_attempts="3"><HandEmpty/></RetryUntilSuccessful>
      <Parallel success_count="1" failure_count="1">
        <HandEmpty/><Inverter><HandEmpty/></Inverter>
      </Parallel>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="RobotAt"><input_port name="l" type="std::string"/></Condition>
    <Condition ID="HandEmpty"/>
    <Action ID="MoveTo"><input_port name="from"/><input_port name="to"/></Action>
  </TreeNodesModel>
</root>
"""

BASES = sorted([(p.name, p.read_text(encoding="utf-8")) for p in sorted(TREES.glob("*.xml"))]
               + [(name, (GENERATED / name).read_text(encoding="utf-8"))
                  for name in ("pick_place.planner.xml", "blocksworld-sussman.planner.xml",
                               "doors.planner.xml") if (GENERATED / name).is_file()]
               + [("hand_written.xml", HAND_WRITTEN)])

# trees in tests/trees/ named after the example spec they were made for
VERIFIABLE = [(p.read_text(encoding="utf-8"), spec_path(p.stem.split("_")[0]
                                                        if p.stem.startswith("conflict")
                                                        else "two_rooms"))
              for p in sorted(TREES.glob("*.xml"))]


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz_xml")


def read_or_refuse_tree(path, content) -> None:
    read_or_refuse(lambda: read_xml(path), {str(path): content}, "XML reader")


@FUZZ_SETTINGS
@given(st.data())
def test_mutated_trees_are_read_or_refused_with_a_line(fuzz_dir, data):
    name, base = data.draw(st.sampled_from(BASES), label="base")
    text = data.draw(mutated_text(base, XML_TOKENS), label="text")
    path = fuzz_dir / name
    path.write_text(text, encoding="utf-8")
    read_or_refuse_tree(path, text)


@FUZZ_SETTINGS
@given(random_bytes())
def test_random_bytes_as_a_tree_are_refused_with_a_line(fuzz_dir, data):
    path = fuzz_dir / "random.xml"
    path.write_bytes(data)
    read_or_refuse_tree(path, data)


@FUZZ_SETTINGS
@given(st.data())
def test_verify_on_a_mutated_tree_exits_0_1_or_2(fuzz_dir, data):
    base, spec = data.draw(st.sampled_from(VERIFIABLE), label="tree")
    text = data.draw(mutated_text(base, XML_TOKENS), label="text")
    path = fuzz_dir / "verify.xml"
    path.write_text(text, encoding="utf-8")
    out, err = io.StringIO(), io.StringIO()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(["verify", str(spec), str(path), "--max-configurations", "20000"])
    except Exception as error:  # noqa: BLE001 - the point of the test: report the input
        raise AssertionError(f"{type(error).__name__} escaped `btsynth verify`: {error}\n"
                             f"--- tree ---\n{text!r}") from error
    err = err.getvalue()
    event(f"exit {code}")
    assert code in (0, 1, 2), (code, err)
    assert "Traceback" not in err
    if code == 2:
        assert err.startswith(f"{path}:"), err


@pytest.mark.parametrize("text", [
    '<!DOCTYPE root [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]>\n'
    '<root BTCPP_format="4"><BehaviorTree ID="M"><AlwaysSuccess name="&b;"/></BehaviorTree>'
    '</root>\n',
    '<root BTCPP_format="4">\n<BehaviorTree ID="M">\n<AlwaysSuccess/>\n</BehaviorTree>\n'
    '</root>\n<root/>\n',
    '<?xml version="1.0" encoding="latin-1"?>\n<root>\xe9</root>\n',
    "\ufeff<root/>\n",
])
def test_hostile_xml_corner_cases(fuzz_dir, text):
    path = fuzz_dir / "corner.xml"
    path.write_bytes(text.encode("utf-8"))
    read_or_refuse_tree(path, text.encode("utf-8"))
