"""Fuzzing the PDDL path: mutated shipped domain and problem files, and random bytes, either
load and ground, or are refused with an InputError naming a line of the file at fault."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from btsynth.domain.load import load_domain
from btsynth.errors import InputError
from btsynth.task.ground import ground
from tests.support.catalogue import PDDL_PAIRS
from tests.support.mutations import (
    FUZZ_SETTINGS,
    PDDL_TOKENS,
    mutated_text,
    random_bytes,
    read_or_refuse,
)

PAIRS = [(d.read_text(encoding="utf-8"), p.read_text(encoding="utf-8")) for d, p in PDDL_PAIRS]


@pytest.fixture(scope="module")
def fuzz_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz_pddl")


def load_or_refuse(directory, domain: str | bytes, problem: str | bytes) -> None:
    """Load and ground the pair; an InputError must name a line of one of the two files."""
    files = {}
    for name, content in (("domain.pddl", domain), ("problem.pddl", problem)):
        path = directory / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        files[str(path)] = content
    read_or_refuse(lambda: ground(load_domain(sorted(files))), files, "PDDL reader")


@FUZZ_SETTINGS
@given(st.data())
def test_mutated_pddl_pairs_load_or_are_refused_with_a_line(fuzz_dir, data):
    domain, problem = data.draw(st.sampled_from(PAIRS), label="pair")
    which = data.draw(st.sampled_from(("domain", "problem", "both")), label="mutate")
    if which in ("domain", "both"):
        domain = data.draw(mutated_text(domain, PDDL_TOKENS), label="domain")
    if which in ("problem", "both"):
        problem = data.draw(mutated_text(problem, PDDL_TOKENS), label="problem")
    load_or_refuse(fuzz_dir, domain, problem)


@FUZZ_SETTINGS
@given(st.data())
def test_random_bytes_as_pddl_are_refused_with_a_line(fuzz_dir, data):
    domain, problem = data.draw(st.sampled_from(PAIRS), label="pair")
    garbage = data.draw(random_bytes(), label="bytes")
    if data.draw(st.booleans(), label="garbage domain"):
        load_or_refuse(fuzz_dir, garbage, problem)
    else:
        load_or_refuse(fuzz_dir, domain, garbage)


DUPLICATES = ("(define (domain d)\n (:requirements :strips :typing)\n (:types t)\n"
              " (:predicates (p ?x - t)\n  (p ?x - t))\n (:action a :parameters (?x - t)\n"
              "  :precondition (p ?x) :effect (not (p ?x))))\n")
PROBLEM = ("(define (problem q) (:domain d)\n (:objects o - t)\n (:init (p o)\n  (p o))\n"
           " (:goal (not (p o))))\n")


@pytest.mark.parametrize("domain, problem, bad_file, line", [
    ("(define (domain d)\n (:predicates (p))\n (:action a :parameters ()\n"
     "  :precondition (p) :effect (not (p))))\n", "(define (problem q) (:domain e)\n"
     " (:init (p)) (:goal (not (p))))\n", "problem.pddl", 1),
    ("(define (domain d)\n (:requirements :strips :fluents)\n)\n",
     "(define (problem q) (:domain d) (:init) (:goal (and)))\n", "domain.pddl", 2),
    ("(define (domain d)\n\x00)\n", "(define (problem q) (:domain d))\n", "domain.pddl", 2),
    (DUPLICATES, PROBLEM, "domain.pddl", 5),
    (DUPLICATES.replace("(p ?x)", "(and " * 3000 + "(p ?x)" + ")" * 3000), PROBLEM,
     "domain.pddl", 7),
    (DUPLICATES.replace("(p ?x - t))", "(q ?x - t))").replace("(:types t)", "(:types t\n  t)"),
     PROBLEM, "domain.pddl", 4),
    (DUPLICATES.replace("(p ?x - t))", "(q ?x - t))"), PROBLEM.replace("(p o))", "(p zz))"),
     "problem.pddl", 4),
])
def test_hostile_pddl_corner_cases_name_the_file_and_line(fuzz_dir, domain, problem, bad_file,
                                                          line):
    (fuzz_dir / "domain.pddl").write_text(domain, encoding="utf-8")
    (fuzz_dir / "problem.pddl").write_text(problem, encoding="utf-8")
    with pytest.raises(InputError) as caught:
        ground(load_domain([str(fuzz_dir / "domain.pddl"), str(fuzz_dir / "problem.pddl")]))
    assert caught.value.file == str(fuzz_dir / bad_file), str(caught.value)
    assert caught.value.line == line, str(caught.value)
