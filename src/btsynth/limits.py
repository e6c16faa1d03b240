"""Every default limit, in one place, under a name that says what it counts.

Each one can be changed where it applies (a function argument, and a command-line option of
the command that hits it); the library's LimitReached errors carry the limit's name here,
which the command line translates to its option (docs/design.md §8).
"""

from __future__ import annotations

MAX_TREE_NODES = 200_000  # nodes of a synthesized tree
MAX_SEARCH_NODES = 500_000  # search nodes backward chaining may expand
MAX_CONFIGURATIONS = 5_000_000  # (world, tree memory) configurations the verifier explores
MAX_ROUNDS = 20  # rounds of robust synthesis after the method's own tree
MAX_TICKS = 1000  # ticks of one simulated run
MAX_COVERED_STATES = 100_000  # reachable world states the planner method covers with plans
MAX_INSTANCES = 100_000  # ground instances of one lifted skill or disturbance
MAX_START_STATES = 1_000_000  # reachable world states `simulate --from all` draws starts from

# Default amounts of work (not limits): the command line states them in --help from here.
COMPARE_RUNS = 200  # seeded Monte-Carlo runs per tree and regime of `compare`
COMPARE_SEED = 1  # the seed of those runs

# Reading limits: an input beyond them is refused as bad input (file:line, exit 2) when it is
# read, before the stages after it spend minutes and gigabytes on it.
MAX_INPUT_BYTES = 16 * 1024 * 1024  # bytes of one input file (spec, PDDL, tree, manifest)
MAX_YAML_NODES = 1_000_000  # nodes of a YAML document once its aliases are expanded
MAX_READ_TREE_NODES = 1_000_000  # nodes of a tree file once its SubTrees are expanded
MAX_OBJECTS = 5_000  # objects of a spec (PDDL: the problem's and the domain's constants)
MAX_INITIAL_FACTS = 5_000  # atoms of a spec's initial state
MAX_SKILL_DURATION = 1_000_000  # ticks one skill may run
MAX_SKILL_COST = 1e9  # cost of one skill (plan costs add skills' costs up)
