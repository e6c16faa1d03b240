"""Every limit a message of `generate` names can be set on `generate` under that name."""

from __future__ import annotations

from btsynth.errors import EXIT_NEGATIVE
from btsynth_cli.main import main
from tests.support.catalogue import REPO, spec_path

PICK_PLACE = str(REPO / "domains" / "pick_place.yaml")


def test_max_search_nodes_bounds_backward_chaining(tmp_path, capsys):
    out = tmp_path / "t.xml"
    code = main(["generate", PICK_PLACE, "--max-search-nodes", "1", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == EXIT_NEGATIVE, err
    assert "more than 1 search nodes (raise --max-search-nodes)" in err, err
    assert not out.exists()


def test_max_search_nodes_leaves_a_tree_that_fits_unchanged(tmp_path, capsys):
    default, bounded = tmp_path / "default.xml", tmp_path / "bounded.xml"
    spec = str(spec_path("two_rooms"))
    assert main(["generate", spec, "-o", str(default)]) == 0
    assert main(["generate", spec, "--max-search-nodes", "10000", "-o", str(bounded)]) == 0
    assert bounded.read_bytes() == default.read_bytes()


def test_robust_max_configurations_bounds_each_verification(tmp_path, capsys):
    out = tmp_path / "t.xml"
    code = main(["generate", PICK_PLACE, "--robust", "--from", "all",
                 "--max-configurations", "3", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == EXIT_NEGATIVE, err
    assert "--max-configurations" in err and "max_configurations" not in err, err
    assert not out.exists()


def test_max_configurations_applies_to_robust_only(tmp_path, capsys):
    code = main(["generate", PICK_PLACE, "--max-configurations", "3",
                 "-o", str(tmp_path / "t.xml")])
    assert code == 2 and "applies to generate --robust" in capsys.readouterr().err
