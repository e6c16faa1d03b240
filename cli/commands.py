"""The commands, in the order `btsynth --help` lists them: each one's name, the module that
registers and runs it, and its one-line summary. `btsynth --help` shows the summaries from
here without importing any command's module (docs/design.md §2: a command imports only
what it uses)."""

from __future__ import annotations

COMMANDS = (
    ("validate", "cmd_validate",
     "check a spec (YAML, or PDDL domain + problem) and print a summary"),
    ("generate", "cmd_generate", "synthesize a behavior tree from a domain"),
    ("verify", "cmd_verify", "prove that a tree converges, or print a counterexample"),
    ("simulate", "cmd_simulate", "Monte-Carlo runs of a tree in the symbolic world"),
    ("compare", "cmd_compare",
     "which tree should I ship? five trees side by side, and a recommendation"),
    ("render", "cmd_render", "draw a tree as SVG or PNG"),
    ("show", "cmd_show", "print a tree as indented text"),
    ("export-pddl", "cmd_export_pddl", "write the spec as a PDDL domain and problem"),
    ("check", "cmd_check",
     "regenerate every tree in DIR from its domain, diff it, verify it (for CI)"),
    ("scaffold", "cmd_scaffold", "write a skills module for `run`, one stub per skill"),
    ("run", "cmd_run", "execute a tree in BehaviorTree.CPP with your skills"),
)

SUMMARY = {name: summary for name, _, summary in COMMANDS}
