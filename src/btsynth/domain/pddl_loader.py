"""A PDDL domain file and problem file -> Spec, through unified-planning's PDDL reader.

Supported: STRIPS with :typing, :negative-preconditions, :equality and constants, and
:conditional-effects for the one kind of them btsynth models, a `forall` delete
(`(forall (?y - t) (not (p ?x ?y)))`, which PDDL puts under that requirement); a `when`
effect is refused at its line. Every other requirement, and every other feature found in the
parsed problem, is refused by name with its file and line; nothing is silently dropped.
"""

from __future__ import annotations

import re
import warnings

import pyparsing
from unified_planning.exceptions import UPException
from unified_planning.io import PDDLReader

from btsynth import limits
from btsynth.domain.model import Spec, Where, ancestry
from btsynth.domain.source import line_of, read_text
from btsynth.domain.up_bridge import from_problem, not_supported, planning_environment
from btsynth.errors import InputError, excerpt

SUPPORTED_REQUIREMENTS = (":strips", ":typing", ":negative-preconditions", ":equality",
                          ":conditional-effects")
REFUSED_REQUIREMENTS = {
    ":numeric-fluents": "numeric fluents", ":fluents": "numeric fluents",
    ":object-fluents": "object fluents",
    ":existential-preconditions": "existential quantifiers (exists)",
    ":universal-preconditions": "universal quantifiers (forall)",
    ":quantified-preconditions": "quantified preconditions (exists, forall)",
    ":disjunctive-preconditions": "disjunctive preconditions (or, imply)",
    ":adl": "ADL (conditional effects, quantifiers, disjunctions)",
    ":durative-actions": "durative actions", ":duration-inequalities": "durative actions",
    ":continuous-effects": "continuous effects", ":derived-predicates": "derived predicates",
    ":timed-initial-literals": "timed initial literals", ":preferences": "preferences",
    ":constraints": "trajectory constraints", ":action-costs": "action costs",
    ":hierarchy": "hierarchical tasks (HTN)", ":method-preconditions": "hierarchical tasks (HTN)",
    ":non-deterministic": "non-deterministic effects",
    ":probabilistic-effects": "probabilistic effects", ":contingent": "contingent planning",
    ":multi-agent": "multi-agent planning", ":time": "continuous time",
}

# where a refused UP problem-kind feature is most likely written
_FEATURE_PATTERNS = {
    "CONDITIONAL_EFFECTS": r"\(\s*when\b",
    "EXISTENTIAL_CONDITIONS": r"\(\s*exists\b",
    "UNIVERSAL_CONDITIONS": r"\(\s*forall\b",
    "FORALL_EFFECTS": r"\(\s*forall\b",
    "DISJUNCTIVE_CONDITIONS": r"\(\s*(or|imply)\b",
    "INT_FLUENTS": r"\(\s*:functions\b", "REAL_FLUENTS": r"\(\s*:functions\b",
    "NUMERIC_FLUENTS": r"\(\s*:functions\b", "OBJECT_FLUENTS": r"\(\s*:functions\b",
    "INCREASE_EFFECTS": r"\(\s*increase\b", "DECREASE_EFFECTS": r"\(\s*decrease\b",
    "CONTINUOUS_TIME": r"\(\s*:durative-action\b", "DISCRETE_TIME": r"\(\s*:durative-action\b",
    "ACTIONS_COST": r"\(\s*:metric\b", "PLAN_LENGTH": r"\(\s*:metric\b",
    "FINAL_VALUE": r"\(\s*:metric\b", "MAKESPAN": r"\(\s*:metric\b",
    "TIMED_EFFECTS": r"\(\s*at\s+[0-9.]", "TIMED_GOALS": r"\(\s*at\s+[0-9.]",
}


def load_pddl(domain_path: str, problem_path: str) -> Spec:
    domain_text = _without_comments(read_text(domain_path)).lower()
    problem_text = _without_comments(read_text(problem_path)).lower()
    _check_nesting(domain_text, domain_path)
    _check_nesting(problem_text, problem_path)
    _check_size(domain_text, domain_path, problem_text, problem_path)
    _check_requirements(domain_text, domain_path)
    domain = _domain_name(domain_text, domain_path)
    _check_type_hierarchy(domain_text, domain_path)
    reader = PDDLReader(planning_environment())
    # the domain's own errors first, then whether the problem is for this domain at all
    _parse(reader, domain_path, domain_text)
    _check_problem_domain(problem_text, problem_path, domain)
    problem = _parse(reader, problem_path, domain_text, problem_text)

    def locate(kind: str, name: str) -> Where | None:
        return _locate(kind, name, domain_path, domain_text, problem_path, problem_text)

    def locate_feature(feature: str) -> Where | None:
        pattern = _FEATURE_PATTERNS.get(feature)
        for path, text in ((domain_path, domain_text), (problem_path, problem_text)):
            match = re.search(pattern, text) if pattern else None
            if match:
                return Where(path, line_of(text, match.start()))
        return None

    return from_problem(problem, problem_path, domain=domain, locate=locate,
                        locate_feature=locate_feature)


def _without_comments(text: str) -> str:
    """`;` comments blanked out; lines and columns stay where they were."""
    return re.sub(r";[^\n]*", lambda m: " " * len(m.group(0)), text)


MAX_NESTING = 32  # parentheses within each other; unified-planning's reader recurses per level


def _check_nesting(text: str, file: str) -> None:
    depth = 0
    for match in re.finditer(r"[()]", text):
        depth += 1 if match.group(0) == "(" else -1
        if depth > MAX_NESTING:
            raise InputError(f"expected parentheses nested at most {MAX_NESTING} deep, found"
                             f" deeper nesting", file, line_of(text, match.start()))


MAX_OBJECTS = limits.MAX_OBJECTS  # counted in the text, before unified-planning parses it
MAX_INIT_FACTS = limits.MAX_INITIAL_FACTS


def _section(text: str, keyword: str) -> tuple[int, str] | None:
    """(offset, inner text) of the first `(KEYWORD ...)` section, up to its closing `)`."""
    start = re.search(r"\(\s*" + re.escape(keyword) + r"\b", text)
    if start is None:
        return None
    depth = 0
    for match in re.compile(r"[()]").finditer(text, start.start()):
        depth += 1 if match.group(0) == "(" else -1
        if depth == 0:
            return start.start(), text[start.end():match.start()]
    return start.start(), text[start.end():]


def _names_in(declarations: str) -> int:
    """Names declared in `a b - type c - type` (each type after a dash is not a name)."""
    tokens = re.findall(r"[^\s()]+", declarations)
    return len(tokens) - 2 * tokens.count("-")


def _check_size(domain_text: str, domain_path: str, problem_text: str,
                problem_path: str) -> None:
    """Refuse a problem with more than MAX_OBJECTS objects (constants included) or more than
    MAX_INIT_FACTS initial facts, counted in the text before it is parsed."""
    objects = 0
    for text, path, keyword in ((domain_text, domain_path, ":constants"),
                                (problem_text, problem_path, ":objects")):
        section = _section(text, keyword)
        if section is not None:
            objects += _names_in(section[1])
            if objects > MAX_OBJECTS:
                raise InputError(f"more than {MAX_OBJECTS:,} objects (found {objects:,}): the "
                                 f"reading limit on PDDL objects", path,
                                 line_of(text, section[0]))
    section = _section(problem_text, ":init")
    if section is not None:
        facts = len(re.findall(r"\(", section[1])) - len(re.findall(r"\(\s*not\b", section[1]))
        if facts > MAX_INIT_FACTS:
            raise InputError(f"more than {MAX_INIT_FACTS:,} initial facts (found about "
                             f"{facts:,}): the reading limit on PDDL initial facts",
                             problem_path, line_of(problem_text, section[0]))


def _check_requirements(text: str, file: str) -> None:
    for block in re.finditer(r"\(\s*:requirements\b([^)]*)\)", text):
        for token in re.finditer(r"\S+", block.group(1)):
            requirement = token.group(0)
            line = line_of(text, block.start(1) + token.start())
            if requirement in REFUSED_REQUIREMENTS:
                name = REFUSED_REQUIREMENTS[requirement]
                raise InputError(f"{not_supported(f'{name} ({requirement})')}; btsynth reads"
                                 f" STRIPS with {', '.join(SUPPORTED_REQUIREMENTS[1:-1])} and"
                                 f" constants, and {SUPPORTED_REQUIREMENTS[-1]} for forall"
                                 " deletes", file, line)
            if requirement not in SUPPORTED_REQUIREMENTS:
                raise InputError(f"unknown PDDL requirement '{requirement}'; expected some of"
                                 f" {', '.join(SUPPORTED_REQUIREMENTS)}", file, line)


def _declared_types(text: str) -> list[tuple[str, str, int]]:
    """(type, parent, line) of each `(:types a b - parent ...)` declaration; `object` is the
    parent of a type written without one."""
    block = re.search(r"\(\s*:types\b([^()]*)", text)
    if block is None:
        return []
    tokens = [(m.group(0), line_of(text, block.start(1) + m.start()))
              for m in re.finditer(r"[^\s()]+", block.group(1))]
    declared: list[tuple[str, str, int]] = []
    waiting: list[tuple[str, int]] = []
    index = 0
    while index < len(tokens):
        token, line = tokens[index]
        if token == "-" and index + 1 < len(tokens):
            parent = tokens[index + 1][0]
            declared += [(name, parent, where) for name, where in waiting]
            waiting, index = [], index + 2
            continue
        waiting.append((token, line))
        index += 1
    return declared + [(name, "object", where) for name, where in waiting]


def _check_type_hierarchy(text: str, file: str) -> None:
    """Refuse a cycle among the declared types (`a - b`, `b - a`): unified-planning's reader
    recurses along it for ever."""
    lines: dict[str, int] = {}
    parents: dict[str, str | None] = {}
    for name, parent, line in _declared_types(text):
        if name not in parents:
            parents[name], lines[name] = parent, line
    for start in parents:
        chain = ancestry(start, parents)
        if chain[-1] in chain[:-1]:
            cycle = chain[chain.index(chain[-1]):]
            raise InputError(f"the type hierarchy has a cycle: {' - '.join(cycle)} (each "
                             f"type declared a subtype of the next)", file, lines[chain[-1]])


def _domain_name(text: str, file: str) -> str:
    match = re.search(r"\(\s*define\s*\(\s*domain\s+([^\s()]+)", text)
    if match is None:
        raise InputError("expected a PDDL domain, '(define (domain NAME) ...)', found none",
                         file, 1)
    return match.group(1)


def _check_problem_domain(text: str, file: str, domain: str) -> None:
    match = re.search(r"\(\s*:domain\s+([^\s()]+)", text)
    if match is None:
        if re.search(r"\(\s*define\s*\(\s*domain\b", text):
            raise InputError("expected a PDDL problem file after the domain file, found a"
                             " second domain", file, 1)
        raise InputError("expected a PDDL problem with '(:domain NAME)', found none", file, 1)
    if match.group(1) != domain:
        raise InputError(f"the problem is for domain '{match.group(1)}', but the domain file"
                         f" defines '{domain}'", file, line_of(text, match.start(1)))


def _parse(reader: PDDLReader, file: str, domain_text: str, problem_text: str | None = None):
    """UP's reader, with its errors turned into InputErrors at `file:line`."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return reader.parse_problem_string(domain_text, problem_text)
    except pyparsing.ParseBaseException as error:
        text = problem_text if problem_text is not None else domain_text
        unclosed = _unclosed_section(text)
        if unclosed is not None:
            raise InputError(f"PDDL syntax error: section '{unclosed[1]}' is not closed with"
                             f" ')' before the next section starts", file, unclosed[0]) from None
        raise InputError(f"PDDL syntax error: {error.msg} (column {error.col})", file,
                         error.lineno) from None
    except (SyntaxError, UPException, KeyError, ValueError, TypeError, AssertionError,
            IndexError, AttributeError) as error:
        message = str(error) or type(error).__name__
        match = re.search(r"line:?\s*(\d+)", message)
        first = message.split("\n")[0].strip()
        first = first.split("! Different elements")[0]  # UP's advice about its own flags
        if isinstance(error, KeyError):  # unified-planning looked up a name nobody declared
            first = f"unknown name {first}"
        elif isinstance(error, (AttributeError, TypeError, IndexError, AssertionError)):
            first = f"unified-planning's PDDL reader failed ({type(error).__name__}: {first})"
        text = problem_text if problem_text is not None else domain_text
        raise InputError(f"PDDL error: {excerpt(first, 160)}", file,
                         int(match.group(1)) if match else _line_of_named(first, text)) from None


# messages of unified-planning's reader that name the culprit but give no line:
# (pattern, which occurrence in the file is the culprit: declarations come before uses)
_NAMED_IN_MESSAGE = ((r"Name (\S+) already defined", 1),
                     (r"Type (\S+) is declared more than once", 1),
                     (r"unknown name '([^']+)'", 0))


def _line_of_named(message: str, text: str) -> int:
    """The line of the name a line-less message is about, else the line of `(define`."""
    for pattern, occurrence in _NAMED_IN_MESSAGE:
        named = re.search(pattern, message)
        if named is None:
            continue
        hits = list(re.finditer(r"(?<![\w?:-])" + re.escape(named.group(1).lower())
                                + r"(?![\w-])", text))
        if hits:
            return line_of(text, hits[min(occurrence, len(hits) - 1)].start())
    define = re.search(r"\(\s*define\b", text)
    return line_of(text, define.start()) if define else 1


def _unclosed_section(text: str) -> tuple[int, str] | None:
    """(line, keyword) of a section like `(:init` that is still open when the next `(:...`
    section starts: the usual cause of a parse error at the end of a PDDL file."""
    depth, open_section = 0, None
    for match in re.finditer(r"\(\s*(:[a-z-]+)?|\)", text):
        if match.group(0) == ")":
            depth -= 1
            continue
        depth += 1
        if match.group(1) and match.group(1) not in (":requirements",):
            if depth > 2 and open_section is not None:
                return open_section
            if depth == 2:
                open_section = (line_of(text, match.start()), match.group(1))
    return None


def _locate(kind: str, name: str, domain_path: str, domain_text: str, problem_path: str,
            problem_text: str) -> Where | None:
    name_pattern = re.escape(name) + r"(?=[\s()])"
    if kind == "action":
        match = re.search(r"\(\s*:action\s+" + name_pattern, domain_text)
        return Where(domain_path, line_of(domain_text, match.start())) if match else None
    if kind == "predicate":
        section = re.search(r"\(\s*:predicates\b", domain_text)
        start = section.end() if section else 0
        match = re.compile(r"\(\s*" + name_pattern).search(domain_text, start)
        return Where(domain_path, line_of(domain_text, match.start())) if match else None
    if kind == "goal":
        match = re.search(r"\(\s*:goal\b", problem_text)
        return Where(problem_path, line_of(problem_text, match.start())) if match else None
    return None
