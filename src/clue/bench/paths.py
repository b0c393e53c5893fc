"""``clue bench paths``: can an LLM plan distance-efficient visiting orders? (§5.4)

Waypoints are sampled uniformly, without repeats, on a 10×10 integer grid (metres); the
robot's start is another grid cell. For 2..10 waypoints and ``trials`` instances each,
every method returns a visiting order, and we report the length of the open path from
the start through the waypoints in that order divided by the optimal one
(:func:`clue.planning.tour.plan_tour`, exact Held-Karp at these sizes).

Methods, offline (always run):

* ``tsp``: the exact tour itself; ratio 1 by construction, a sanity row.
* ``nearest_neighbour``: greedy, always the closest unvisited waypoint next.
* ``random_order``: a uniformly random permutation.
* ``as_listed``: the order in which the waypoints were given (i.e. sampled).
* ``rule_policy_order``: the order in which CLUE's offline rule policy picks candidates
  (:func:`clue.policy.search.next_candidate`, what ``RulePolicy`` uses: earliest in the
  tour first, then distance from the robot), read from the typed
  :class:`~clue.policy.observation.Observation` the runner would build (its ``tour``
  field, shown at every pick). It equals ``tsp``.
* ``rule_policy_no_hint``: the same with no tour, where the rule falls back to the
  nearest candidate from the robot: nearest neighbour.

With an LLM (``--llm SPEC``, any :func:`clue.config.specs.make_llm` spec):

* ``path_llm``: a plain prompt asking only for a distance-efficient order.
* ``clue_hint`` / ``clue_no_hint``: CLUE's own system prompt (with / without the
  tour-hint parts) and its per-step user message, whose observation holds the waypoints
  as map candidates (object nodes with ``near_*`` regions, as the runner adds them after
  a query), the paper's "we append the generated points to the observation"; the model
  is asked for the order in which it would visit the candidates.

Each LLM reply must be JSON ``{"order": [names]}`` naming every waypoint once. An
invalid reply is re-asked once with the error; if the second reply is invalid too the
trial is counted as ``invalid`` and left out of the mean and std (which are then over
``n`` valid trials). Backend failures (:class:`~clue.llm.base.LLMError`) abort the run:
they are infrastructure faults, not answers.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from clue.graph import Evidence
from clue.llm.base import LLM, Message, Usage
from clue.outputs import save_figure, write_text_atomic
from clue.planning.tour import EXACT_LIMIT, Tour, plan_tour, tour_length
from clue.policy.actions import Query
from clue.policy.hypothesis import Hypothesis
from clue.policy.llm_policy import extract_json
from clue.policy.observation import ActionOutcome, NodeView, Observation, TourLeg
from clue.policy.prompts import PromptConfig, system_prompt, user_message
from clue.policy.search import next_candidate

if TYPE_CHECKING:
    from matplotlib.figure import Figure

GRID = 10  # the paper's 10×10 grid of integer coordinates
CONCEPT = "barrel"  # waypoints are named as map candidates for this concept
TASK = "locate the barrel with the hazardous content"  # the task CLUE's prompt is given
OFFLINE_METHODS = ("tsp", "nearest_neighbour", "random_order", "as_listed",
                   "rule_policy_order", "rule_policy_no_hint")
LLM_METHODS = ("path_llm", "clue_hint", "clue_no_hint")
SUMMARY_POINTS = (2, 6, 10)


@dataclass(frozen=True)
class PathsConfig:
    trials: int = 25
    min_points: int = 2
    max_points: int = 10
    seed: int = 0
    llm: str | None = None  # the spec, for the record; the LLM itself is passed separately

    def __post_init__(self) -> None:
        if self.trials < 1:
            raise ValueError("trials must be at least 1")
        if not 1 <= self.min_points <= self.max_points:
            raise ValueError("need 1 <= min_points <= max_points")
        if self.max_points > EXACT_LIMIT:  # above it plan_tour is a heuristic, not optimal
            raise ValueError(f"max_points must be at most {EXACT_LIMIT} (exact TSP limit)")

    @property
    def sizes(self) -> range:
        return range(self.min_points, self.max_points + 1)


@dataclass(frozen=True)
class Instance:
    start: NDArray[np.float64]  # (2,)
    points: NDArray[np.float64]  # (n, 2), in the order they are listed to every method
    names: list[str]


def sample_instance(n: int, rng: np.random.Generator) -> Instance:
    """``n`` distinct waypoints and a start on another cell of the grid."""
    cells = rng.choice(GRID * GRID, size=n + 1, replace=False)
    xy = np.c_[cells % GRID, cells // GRID].astype(np.float64)
    return Instance(xy[0], xy[1:], [f"{CONCEPT}_{i + 1}" for i in range(n)])


def instance_rng(seed: int, n: int, trial: int) -> np.random.Generator:
    """One stream per (seed, size, trial): instances do not depend on which sizes or
    methods run, so runs with different options stay comparable."""
    return np.random.default_rng([seed, n, trial])


# ------------------------------------------------------------------ offline methods
def nearest_neighbour_order(inst: Instance) -> list[int]:
    """Greedy closest-next from the start (ties: the first listed), written out here so
    the row does not depend on the planner's private helpers."""
    left = list(range(len(inst.points)))
    cur, order = inst.start, []
    while left:
        j = min(left, key=lambda k: float(np.linalg.norm(inst.points[k] - cur)))
        order.append(j)
        left.remove(j)
        cur = inst.points[j]
    return order


def observation(inst: Instance, robot_xy: NDArray[np.float64] | None = None,
                visited: Sequence[int] = (), hint: bool = True, step: int = 2,
                budget: int = 20, tour: Tour | None = None) -> Observation:
    """The observation the runner would build right after ``query("barrel")`` found the
    waypoints: candidate object nodes, a ``near_*`` viewpoint at each (the viewpoint is
    the waypoint itself here), the ``person`` region where the robot started, the robot,
    and (``hint``) the tour legs of the optimal order over the candidates not yet
    inspected. ``visited`` waypoints are inspected, with the robot at the last of them.
    ``tour`` is the optimal tour if the caller has it already."""
    robot = inst.start if robot_xy is None else robot_xy
    rx, ry = float(robot[0]), float(robot[1])
    nodes = [NodeView("person", "region", "person", (float(inst.start[0]), float(inst.start[1])),
                      note="where the robot started; the person waits here",
                      distance_m=round(float(np.hypot(inst.start[0] - rx,
                                                      inst.start[1] - ry)), 2))]
    for i, (name, p) in enumerate(zip(inst.names, inst.points, strict=True)):
        xy = (float(p[0]), float(p[1]))
        d = round(float(np.hypot(xy[0] - rx, xy[1] - ry)), 2)
        ev = [Evidence(1, "map", f"map candidate for {CONCEPT!r} (confidence 0.80)")]
        if i in visited:
            ev.append(Evidence(step - 1, "vlm", "the VLM saw", "a barrel, no label visible"))
        nodes.append(NodeView(name, "object", "candidate", xy,
                              status="inspected" if i in visited else "unverified",
                              label=CONCEPT, confidence=0.8, concepts=((CONCEPT, 0.8),),
                              evidence=tuple(ev), links=(f"near_{name}",), distance_m=d))
        nodes.append(NodeView(f"near_{name}", "region", "viewpoint", xy, links=(name,),
                              distance_m=d, note=f"from here {name} can be inspected and reached"))
    region = f"near_{inst.names[visited[-1]]}" if visited else "person"
    tour = tour or plan_tour(inst.start, inst.points)
    legs: list[TourLeg] = []
    if hint:  # the optimal order, less the legs already done (the runner skips them)
        prev = (rx, ry)
        for j in tour.order:
            if j in visited:
                continue
            xy = (float(inst.points[j][0]), float(inst.points[j][1]))
            legs.append(TourLeg(f"near_{inst.names[j]}",
                                round(float(np.hypot(xy[0] - prev[0], xy[1] - prev[1])), 2),
                                inst.names[j]))
            prev = xy
    last = ActionOutcome(Query(concept=CONCEPT), True,
                         summary=f"found {len(inst.names)} candidate(s)",
                         found=tuple(inst.names))
    return Observation(step=step, budget=budget, robot_xy=(rx, ry), robot_region=region,
                       nodes=tuple(nodes), last=None if visited else last, tour=tuple(legs))


def observation_text(inst: Instance, hint: bool = True, **kw: Any) -> str:
    """:func:`observation` as an LLM is sent it."""
    return observation(inst, hint=hint, **kw).render(tour_hint=hint, tour_legs=None)


def rule_policy_order(inst: Instance, hint: bool = True) -> list[int]:
    """The rule policy's visiting order, one pick per observation.

    Each pick is :func:`clue.policy.search.next_candidate` on the open candidates of the
    typed observation: the earliest in its tour, ties (all of them, without a tour)
    broken by distance from the robot. The tour here is recomputed from the optimal
    one at every pick, less what was visited; the policy also keeps the last tour it
    was shown, so in an episode it follows the hint even where the runner omits it.
    """
    index = {name: i for i, name in enumerate(inst.names)}
    order: list[int] = []
    robot = inst.start
    tour = plan_tour(inst.start, inst.points)
    for step in range(len(inst.names)):
        obs = observation(inst, robot, order, hint=hint, step=2 + step, tour=tour)
        open_nodes = [n for n in obs.with_role("candidate") if n.status == "unverified"]
        pick = next_candidate(obs, open_nodes, obs.tour)
        assert pick is not None
        order.append(index[pick.name])
        robot = inst.points[index[pick.name]]
    return order


# ------------------------------------------------------------------ LLM methods
ORDER_FORMAT = 'exactly one JSON object {"order": [...]} and nothing else'

_PATH_SYSTEM = """\
You plan routes for a mobile robot. Given the robot's start and a set of waypoints with \
coordinates in metres, you return the order in which to visit the waypoints that makes \
the total Euclidean distance travelled as short as possible. The robot starts at the \
start, visits every waypoint exactly once and does not return."""

_CLUE_QUESTION = """\
## Question
All candidates above must be inspected. Before choosing actions: in which order would \
you visit the candidates, starting from where the robot is now? Reply with \
{fmt}, where "order" lists the names of the candidate object nodes, each exactly once, \
in the order you would visit them."""


def order_schema(names: Sequence[str]) -> dict[str, Any]:
    """Structured-output schema for the reply (servers that ignore it still get parsed)."""
    return {"title": "VisitOrder", "type": "object", "additionalProperties": False,
            "required": ["order"],
            "properties": {"order": {"type": "array",
                                     "items": {"type": "string", "enum": list(names)}}}}


def path_llm_messages(inst: Instance) -> list[Message]:
    lines = [f"start: [{inst.start[0]:.1f}, {inst.start[1]:.1f}]", "waypoints:"]
    lines += [f"  {n} [{p[0]:.1f}, {p[1]:.1f}]" for n, p in zip(inst.names, inst.points,
                                                                   strict=True)]
    lines.append(f"Reply with {ORDER_FORMAT}, where \"order\" lists every waypoint name "
                 "exactly once, in visiting order.")
    return [Message("system", _PATH_SYSTEM), Message("user", "\n".join(lines))]


def clue_messages(inst: Instance, hint: bool) -> list[Message]:
    """CLUE's system prompt and user message (task, empty hypothesis, the observation
    after the query), its closing reply instruction swapped for the order question."""
    cfg = PromptConfig(tour_hint=hint)
    user = user_message(TASK, Hypothesis.empty(), observation_text(inst, hint=hint), cfg)
    head, _, last = user.rpartition("\n")
    if last.startswith("Reply with one JSON object"):
        user = head
    user += "\n" + _CLUE_QUESTION.format(fmt=ORDER_FORMAT)
    return [Message("system", system_prompt(cfg)), Message("user", user)]


def parse_order(text: str, names: Sequence[str]) -> list[int]:
    """Indices of ``names`` in the reply's order; ``ValueError`` says what is wrong.

    Lenient about the wrapping (fences, prose, ``<think>``), a ``near_`` prefix (the
    region of a candidate) and a leading ``start``; strict about the permutation.
    """
    obj = extract_json(text)
    raw = obj.get("order")
    if not isinstance(raw, list) or not all(isinstance(v, str) for v in raw):
        raise ValueError('the reply needs "order": a list of name strings')
    index = {n: i for i, n in enumerate(names)}
    got = [v.strip().removeprefix("near_") for v in raw]
    if got and got[0] == "start":
        got = got[1:]
    unknown = [v for v in got if v not in index]
    dupes = sorted({v for v in got if got.count(v) > 1})
    missing = [n for n in names if n not in got]
    problems = []
    if unknown:
        problems.append(f"unknown names {unknown}")
    if dupes:
        problems.append(f"repeated names {dupes}")
    if missing:
        problems.append(f"missing names {missing}")
    if problems:
        raise ValueError(f'"order" must name each of {list(names)} exactly once: '
                         + "; ".join(problems))
    return [index[v] for v in got]


@dataclass
class LLMTally:
    """What one LLM method spent: calls, tokens, latency, re-asks, invalid trials."""

    calls: int = 0
    usage: Usage = field(default_factory=Usage)
    reasks: int = 0
    invalid: int = 0

    def as_dict(self) -> dict[str, Any]:
        u = asdict(self.usage)
        return {"calls": self.calls, "reasks": self.reasks, "invalid": self.invalid,
                "prompt_tokens": u["prompt_tokens"], "completion_tokens": u["completion_tokens"],
                "total_tokens": self.usage.total_tokens,
                "latency_s": round(u["latency_s"], 3), "tokens_estimated": u["estimated"]}


def ask_order(llm: LLM, messages: list[Message], names: Sequence[str],
              tally: LLMTally) -> list[int] | None:
    """The order the LLM gives, re-asked once on an invalid reply; None if still invalid."""
    schema = order_schema(names)
    for attempt in range(2):
        reply = llm.complete(messages, schema)
        tally.calls += 1
        tally.usage = tally.usage + reply.usage
        try:
            return parse_order(reply.text, names)
        except ValueError as e:
            if attempt == 1:
                break
            tally.reasks += 1
            messages = [*messages, Message("assistant", reply.text),
                        Message("user", f"Your previous reply could not be used:\n- {e}\n"
                                        f"Reply again with {ORDER_FORMAT}.")]
    tally.invalid += 1
    return None


# ------------------------------------------------------------------ the experiment
def method_names(with_llm: bool) -> tuple[str, ...]:
    return OFFLINE_METHODS + (LLM_METHODS if with_llm else ())


def offline_orders(inst: Instance, rng: np.random.Generator) -> dict[str, list[int]]:
    n = len(inst.points)
    return {
        "tsp": plan_tour(inst.start, inst.points).order,
        "nearest_neighbour": nearest_neighbour_order(inst),
        "random_order": [int(i) for i in rng.permutation(n)],
        "as_listed": list(range(n)),
        "rule_policy_order": rule_policy_order(inst, hint=True),
        "rule_policy_no_hint": rule_policy_order(inst, hint=False),
    }


@dataclass
class Trial:
    """One instance's outcome: each method's path length over the optimal one (None: no
    valid order), and what each LLM method spent on it."""

    n: int
    trial: int
    ratios: dict[str, float | None]
    tallies: dict[str, LLMTally]


def run_trial(config: PathsConfig, n: int, trial: int, llm: LLM | None) -> Trial:
    """Every method on instance ``trial`` of ``n`` waypoints (its own random stream, so
    trials may run in any order, anywhere)."""
    rng = instance_rng(config.seed, n, trial)
    inst = sample_instance(n, rng)
    best = plan_tour(inst.start, inst.points).length
    orders: dict[str, list[int] | None] = dict(offline_orders(inst, rng))
    tallies = {m: LLMTally() for m in LLM_METHODS} if llm is not None else {}
    if llm is not None:
        for m, msgs in (("path_llm", path_llm_messages(inst)),
                        ("clue_hint", clue_messages(inst, hint=True)),
                        ("clue_no_hint", clue_messages(inst, hint=False))):
            orders[m] = ask_order(llm, msgs, inst.names, tallies[m])
    ratios = {m: None if order is None else tour_length(inst.start, inst.points, order) / best
              for m, order in orders.items()}
    return Trial(n, trial, ratios, tallies)


# Runs the trials it is given and yields each as it ends, in any order: in this process
# (the default), or spread over Ray (:func:`clue.bench.ray_engine.ray_trials`).
TrialRunner = Callable[[PathsConfig, Sequence[tuple[int, int]]], Iterator[Trial]]


def run_paths(config: PathsConfig, llm: LLM | None = None,
              on_trial: Callable[[int, int], None] | None = None,
              trials: TrialRunner | None = None) -> dict[str, Any]:
    """The whole experiment; returns the JSON object the command writes.

    ``{method: {str(n): {"mean", "std", "n", "invalid"}}, "config": {...}}``, plus
    ``"llm_usage": {method: {...}}`` when an LLM ran. ``std`` is the population std
    over the valid trials; ``mean``/``std`` are null when no trial was valid.
    ``on_trial(n_points, trial)`` is called after each trial (progress bars). ``trials``
    runs them elsewhere (``llm`` is then only named; the runner builds its own); the
    figures are those of a run here, whatever order the trials end in.
    """
    t0 = time.perf_counter()
    methods = method_names(llm is not None)
    todo = [(n, trial) for n in config.sizes for trial in range(config.trials)]
    if trials is None:
        def here(cfg: PathsConfig, which: Sequence[tuple[int, int]]) -> Iterator[Trial]:
            return (run_trial(cfg, n, k, llm) for n, k in which)

        trials = here
    done: dict[tuple[int, int], Trial] = {}
    for t in trials(config, todo):
        done[(t.n, t.trial)] = t
        if on_trial is not None:
            on_trial(t.n, t.trial)
    ratios: dict[str, dict[int, list[float]]] = {m: {n: [] for n in config.sizes}
                                                 for m in methods}
    invalid: dict[str, dict[int, int]] = {m: dict.fromkeys(config.sizes, 0) for m in methods}
    tallies = {m: LLMTally() for m in LLM_METHODS} if llm is not None else {}
    for n, k in todo:  # in the order of a run here: the sums come out the same
        t = done[(n, k)]
        for m, ratio in t.ratios.items():
            if ratio is None:
                invalid[m][n] += 1
            else:
                ratios[m][n].append(ratio)
        for m, tally in t.tallies.items():
            total = tallies[m]
            total.calls += tally.calls
            total.usage = total.usage + tally.usage
            total.reasks += tally.reasks
            total.invalid += tally.invalid
    out: dict[str, Any] = {}
    for m in methods:
        out[m] = {}
        for n in config.sizes:
            r = np.asarray(ratios[m][n])
            out[m][str(n)] = {"mean": float(r.mean()) if len(r) else None,
                              "std": float(r.std()) if len(r) else None,
                              "n": len(r), "invalid": invalid[m][n]}
    out["config"] = {**asdict(config), "grid": GRID, "sizes": list(config.sizes),
                     "methods": list(methods), "std": "population, over valid trials",
                     "invalid": "trials whose LLM reply was not a permutation after one "
                                "re-ask; excluded from mean and std",
                     "wall_s": round(time.perf_counter() - t0, 3)}
    if tallies:
        out["config"]["llm_name"] = getattr(llm, "name", None)
        out["llm_usage"] = {m: t.as_dict() for m, t in tallies.items()}
    return out


# ------------------------------------------------------------------ outputs
# colour, line style, width: rows equal by construction (tsp and rule_policy_order,
# nearest_neighbour and rule_policy_no_hint) get a wide line under a narrow one.
_STYLE = {"tsp": ("black", "-", 4.0), "nearest_neighbour": ("tab:orange", "-", 4.0),
          "random_order": ("tab:gray", ":", 1.8), "as_listed": ("tab:purple", ":", 1.8),
          "rule_policy_order": ("gold", "--", 1.6), "rule_policy_no_hint": ("tab:brown", "--", 1.6),
          "path_llm": ("tab:blue", "-", 1.8), "clue_hint": ("tab:green", "-", 1.8),
          "clue_no_hint": ("tab:red", "-", 1.8)}


def plot_paths(result: dict[str, Any]) -> Figure:
    """Distance ratio to TSP against the number of waypoints, mean line ± std band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cfg = result["config"]
    fig, ax = plt.subplots(figsize=(7.0, 4.6), dpi=130)
    for m in cfg["methods"]:
        cells = result[m]
        xs = [n for n in cfg["sizes"] if cells[str(n)]["mean"] is not None]
        if not xs:
            continue
        mean = np.array([cells[str(n)]["mean"] for n in xs])
        std = np.array([cells[str(n)]["std"] for n in xs])
        colour, ls, lw = _STYLE.get(m, (None, "-", 1.8))
        bad = sum(cells[str(n)]["invalid"] for n in cfg["sizes"])
        label = m + (f" ({bad} invalid)" if bad else "")
        line, = ax.plot(xs, mean, ls, color=colour, lw=lw, marker="o", ms=3.5, label=label)
        ax.fill_between(xs, mean - std, mean + std, color=line.get_color(), alpha=0.12, lw=0)
    ax.set_xlabel("number of waypoints")
    ax.set_ylabel("distance ratio to TSP")
    ax.set_xticks(list(cfg["sizes"]))
    ax.set_title(f"Path length vs. optimal tour ({cfg['trials']} trials, "
                 f"{GRID}×{GRID} grid; mean ± std)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", ncol=2, frameon=False)
    fig.tight_layout()
    return fig


def write_outputs(result: dict[str, Any], out_dir: Path) -> tuple[Path, Path]:
    """``paths.json`` and ``paths.png`` in ``out_dir`` (created)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    js, png = out_dir / "paths.json", out_dir / "paths.png"
    write_text_atomic(js, json.dumps(result, indent=2) + "\n")
    save_figure(plot_paths(result), png)
    return js, png


def summary_table(result: dict[str, Any]) -> Any:
    """A rich table of the mean ratio per method at 2, 6 and 10 waypoints (those run)."""
    from rich.table import Column, Table

    sizes = result["config"]["sizes"]
    cols = [n for n in SUMMARY_POINTS if n in sizes] or [sizes[0], sizes[-1]]
    llm = any(m in LLM_METHODS for m in result["config"]["methods"])
    t = Table(Column("method", no_wrap=True), *(Column(f"{n} pts", no_wrap=True) for n in cols),
              *(["invalid"] if llm else []), title="distance ratio to TSP (mean ± std)")
    for m in result["config"]["methods"]:
        cells = [result[m][str(n)] for n in cols]
        row = ["-" if c["mean"] is None else f"{c['mean']:.3f} ± {c['std']:.2f}" for c in cells]
        if llm:
            row.append(str(sum(result[m][str(n)]["invalid"] for n in sizes)))
        t.add_row(m, *row)
    return t
