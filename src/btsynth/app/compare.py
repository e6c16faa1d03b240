"""`btsynth compare`: backward chaining, the planner's RLDC and the good-weather sequence,
side by side.

For one domain, each method's tree is synthesized, measured (nodes, depth, conditions,
actions), verified under four regimes (nominal, declared failures, declared disturbances,
both) and simulated Monte-Carlo (seeded, under both). `compare(...)` returns a frozen
`CompareReport`; `compare_output` turns it into JSON, text, Markdown and a chart, and
answers "which tree should I ship?".
A method that cannot produce a tree (no tree exists, the planner is missing or fails, a
search limit) is reported as unavailable with the reason, not raised.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

from btsynth.bt.nodes import BUILTINS, Category, Node, depth, size
from btsynth.common import LIMIT_REACHED, Disturbances, Failures, Start
from btsynth.errors import BtsynthError, InputError, LimitReached, NoTreeError, ToolError
from btsynth.limits import COMPARE_RUNS, COMPARE_SEED
from btsynth.progress import Progress, Step, silent
from btsynth.sim.montecarlo import OurEngine, simulate
from btsynth.synth.generate import generate
from btsynth.synth.request import Request
from btsynth.synth.result import Synthesis
from btsynth.task.ground import GroundTask
from btsynth.task.regime import Regime, regime_for
from btsynth.verify.verifier import verify

LIMIT = LIMIT_REACHED


@dataclass(frozen=True)
class ComparedRegime:
    """A regime of the report, by name; its runs start where the report says (the mission
    start or the region start), not at `regime.start`."""

    name: str
    regime: Regime

    def starting(self, start: str) -> Regime:
        return replace(self.regime, start=start)


def _compared(name: str, failures: Failures, disturbances: Disturbances) -> ComparedRegime:
    return ComparedRegime(name, Regime(failures=failures, disturbances=disturbances))


# The regimes every method is verified under, in report order.
REGIMES: tuple[ComparedRegime, ...] = (
    _compared("nominal", Failures.NONE, Disturbances.NONE),
    _compared("failures", Failures.DECLARED, Disturbances.NONE),
    _compared("disturbances", Failures.NONE, Disturbances.DECLARED),
    _compared("both", Failures.DECLARED, Disturbances.DECLARED),
)
SIMULATION_REGIME = REGIMES[-1]
START_TEXT: dict[str, str] = {Start.INIT: "the initial state",
                              Start.ALL: "every reachable world state"}


def settings_text(regime: Regime) -> str:
    """A regime's failures and disturbances (its start is the report's)."""
    return f"failures {regime.failures}, disturbances {regime.disturbances}"


@dataclass(frozen=True)
class CompareMethod:
    key: str  # the JSON key
    title: str
    request: Request  # what `btsynth generate` is asked for this tree


# The compared methods, in report order.
COMPARED: tuple[CompareMethod, ...] = (
    CompareMethod("backchain", "backward chaining", Request("backchain")),
    CompareMethod("planner", "planner RLDC", Request("planner", shape="rldc")),
    CompareMethod("planner_robust", "planner RLDC, robust",
                  Request("planner", shape="rldc", robust=True)),
    CompareMethod("backchain_robust_all", "backward chaining, robust from all",
                  Request("backchain", robust=True, start=Start.ALL)),
    CompareMethod("sequence", "good-weather sequence", Request("planner", shape="sequence")),
)


@dataclass(frozen=True)
class RegimeResult:
    """One tree under one regime: the mission's verdict and the region of attraction."""

    regime: str
    verdict: str  # from the mission start: converges | does_not_converge | limit_reached
    worst_case_ticks: int | None  # after the last failure or disturbance; None: no figure
    region_of_attraction: int | None  # start states of the region start that converge
    states_considered: int | None  # start states of the region start
    region_verdict: str  # from the region start


@dataclass(frozen=True)
class TreeFigures:
    nodes: int
    depth: int
    conditions: int
    actions: int


@dataclass(frozen=True)
class MethodReport:
    method: CompareMethod
    reason: str  # why there is no tree; "" when there is one
    synthesis_seconds: float | None = None
    figures: TreeFigures | None = None
    regimes: tuple[RegimeResult, ...] = ()
    success_rate: float | None = None
    mean_ticks: float | None = None  # over the Monte-Carlo runs that reached the goal
    details: tuple[tuple[str, str], ...] = ()

    @property
    def key(self) -> str:
        return self.method.key

    @property
    def title(self) -> str:
        return self.method.title

    @property
    def available(self) -> bool:
        return self.figures is not None

    def regime(self, name: str) -> RegimeResult | None:
        for result in self.regimes:
            if result.regime == name:
                return result
        return None


@dataclass(frozen=True)
class CompareOptions:
    """The one option record of `compare`: the seeded Monte-Carlo runs, and where the region
    of attraction starts (default all: every reachable world state, so that it says more
    than 0/1 or 1/1)."""

    runs: int = COMPARE_RUNS
    seed: int = COMPARE_SEED
    region_start: str = Start.ALL

    def __post_init__(self) -> None:
        if self.runs < 1:
            raise InputError(f"`runs`: expected at least 1 run, found {self.runs}")
        Regime(start=self.region_start)  # refuses a start that is not one


@dataclass(frozen=True)
class Settings:
    """What a report was made under: `declared`, the regime the domain's `verify:` block
    asks for, and the options. The declared start, the mission start (default init), gives
    the verdicts, the worst-case ticks and the Monte-Carlo runs; the declared failures and
    disturbances choose the regime of the recommendation; the region start gives the region
    of attraction."""

    declared: Regime = Regime()
    options: CompareOptions = CompareOptions()

    @property
    def mission_start(self) -> str:
        return self.declared.start

    @property
    def region_start(self) -> str:
        return self.options.region_start

    @property
    def runs(self) -> int:
        return self.options.runs

    @property
    def seed(self) -> int:
        return self.options.seed


@dataclass(frozen=True)
class CompareReport:
    domain: str
    source: str
    settings: Settings
    methods: tuple[MethodReport, ...]


# --------------------------------------------------------------------------- the stages

def synthesize(task: GroundTask, request: Request) -> Synthesis:
    """The tree `btsynth generate` makes for this request (same library call, same bytes)."""
    return generate(task, request)


def tree_figures(tree: Node) -> TreeFigures:
    """Nodes, depth, domain condition nodes and domain action nodes of a tree."""
    nodes = tuple(tree.walk())
    conditions = sum(1 for n in nodes if n.category is Category.CONDITION)
    actions = sum(1 for n in nodes if n.category is Category.ACTION and n.kind not in BUILTINS)
    return TreeFigures(size(tree), depth(tree), conditions, actions)


def verify_under(task: GroundTask, tree: Node, regime: Regime):
    """The verifier's `Verification` of `tree` under `regime`, or None at a search limit."""
    try:
        return verify(task, tree, regime)
    except LimitReached:
        return None


def regime_result(task: GroundTask, tree: Node, settings: Settings,
                  regime: ComparedRegime) -> RegimeResult:
    mission = verify_under(task, tree, regime.starting(settings.mission_start))
    region = mission if settings.region_start == settings.mission_start \
        else verify_under(task, tree, regime.starting(settings.region_start))
    return RegimeResult(
        regime.name,
        verdict=mission.verdict if mission else LIMIT,
        worst_case_ticks=mission.worst_case_ticks if mission else None,
        region_of_attraction=region.region_of_attraction if region else None,
        states_considered=region.states_considered if region else None,
        region_verdict=region.verdict if region else LIMIT)


def monte_carlo(task: GroundTask, tree: Node, regime: Regime, runs: int,
                seed: int) -> tuple[float, float | None]:
    """(success rate, mean ticks of the successful runs) over `runs` seeded runs."""
    report = simulate(OurEngine(tree, task, regime), task, regime, runs=runs, seed=seed)
    return report.success_rate, report.mean_ticks()


STEPS_PER_METHOD = 2 + len(REGIMES)  # synthesize, verify under each regime, simulate


def method_report(task: GroundTask, method: CompareMethod, settings: Settings,
                  progress: Progress = silent, first_step: int = 0,
                  total_steps: int = STEPS_PER_METHOD) -> MethodReport:
    def step(number: int, message: str) -> None:
        progress(Step(first_step + number, total_steps, f"{method.key}: {message}"))

    step(0, f"synthesizing ({method.request.describe()})")
    began = time.perf_counter()
    try:
        synthesis = synthesize(task, method.request)
    except (NoTreeError, ToolError, LimitReached) as error:
        step(0, f"no tree: {error}")
        return MethodReport(method, reason=_reason(error))
    seconds = synthesis.seconds if synthesis.seconds else time.perf_counter() - began
    results = []
    for number, regime in enumerate(REGIMES, 1):
        step(number, f"verifying ({regime.name})")
        results.append(regime_result(task, synthesis.tree, settings, regime))
    step(len(REGIMES) + 1, f"simulating {settings.runs} runs (seed {settings.seed})")
    rate, mean = monte_carlo(task, synthesis.tree,
                             SIMULATION_REGIME.starting(settings.mission_start), settings.runs,
                             settings.seed)
    return MethodReport(method, "", seconds, tree_figures(synthesis.tree),
                        tuple(results), rate, mean, tuple(synthesis.details))


def _reason(error: BtsynthError) -> str:
    kinds = {NoTreeError: "no tree", ToolError: "tool failed", LimitReached: "limit reached"}
    return f"{kinds.get(type(error), 'failed')}: {error}"


def compare(task: GroundTask, options: CompareOptions = CompareOptions(),
            progress: Progress = silent) -> CompareReport:
    """Every method of `COMPARED` on one ground task.

    Verdicts, worst-case ticks and the Monte-Carlo runs start where the domain's `verify:`
    block says (default the initial state); the region of attraction is measured from
    `options.region_start` (default every reachable world state).
    """
    settings = Settings(regime_for(task.spec), options)
    total = STEPS_PER_METHOD * len(COMPARED)
    methods = tuple(method_report(task, m, settings, progress, i * STEPS_PER_METHOD, total)
                    for i, m in enumerate(COMPARED))
    progress(Step(total, total, "done"))
    return CompareReport(task.spec.domain, task.spec.source, settings, methods)
