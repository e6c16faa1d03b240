"""Size limits of a spec, the same for YAML and PDDL: a larger spec is refused when it is
read (file:line, exit 2), before unified-planning's reader (seconds per thousand objects or
facts) or grounding spends minutes and gigabytes on it."""

from __future__ import annotations

MAX_OBJECTS = 5_000  # objects (PDDL: of the problem and the domain's constants)
MAX_INITIAL_FACTS = 5_000  # atoms of the initial state
