"""The six behaviours of §4.4 as typed actions, and the graph-level grounding check.

An action is one JSON object whose ``name`` picks the behaviour; its arguments are
names of observation-graph nodes (plus free text where a behaviour needs it):

=========  ===========================  ==============================================
name       arguments                    what it does
=========  ===========================  ==============================================
goto       region                       drive to a region node
inspect    object, question             ask the VLM a question about an object in view
grasp      object                       pick an object up (robot must be near it)
place      object, target               put the held object at/on another node
query      concept                      search the language-embedded map (§4.3)
answer     text, objects                end the episode, naming the nodes meant
=========  ===========================  ==============================================

``answer`` names the graph nodes its text refers to so that the benchmark can grade
success against ground truth without parsing prose.

``validate_against_graph`` is the part of the paper's grounding check that needs only
the graph (unknown names, wrong node types, empty arguments). The episode runner adds
the physical checks (reachability, grasp feasibility) on top; either way a rejection
is a sentence that becomes the next observation.
"""

from __future__ import annotations

import difflib
from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter

from clue.graph import NAME, quote_scene_text, show_name

if TYPE_CHECKING:
    from clue.graph import Graph, NodeKind


class _Action(BaseModel):
    # Strict: an unexpected argument means the model misunderstood the behaviour.
    # ``json_schema_serialization_defaults_required`` lets the output schema mark the
    # ``name`` tag as required (strict structured output wants every key required)
    # while Python callers may still write ``Goto(region="x")``.
    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)
    # The system prompt's entry for the behaviour: its JSON form and what it does. The
    # prompt's action space is made of these, in ACTION_TYPES order, so it lists exactly
    # the actions there are. "{query_hint}" and "{recheck}" are filled in by the prompt.
    PROMPT: ClassVar[str]


class Goto(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "goto", "region": R}: drive to region node R (a viewpoint, a frontier, '
        'a door, a place, a drop spot, the person, or something seen in the distance: '
        'the robot then drives towards it, however far, and stops short of it; at a '
        'frontier, a place or a thing seen in the distance the robot looks all round on '
        'arrival). Objects are not drive targets: to '
        'approach barrel_1, go to the region linked to it, e.g. {"name": "goto", '
        '"region": "near_barrel_1"}.')

    name: Literal["goto"] = "goto"
    region: str = Field(description="a region node of the graph")

    def __str__(self) -> str:
        return f"goto({show_name(self.region)})"


class Inspect(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "inspect", "object": O, "question": Q}: turn and tilt the camera to O, '
        'mark O in the image and ask a vision-language model question Q about the marked '
        'object, e.g. "is there a hazard label on it?". The VLM sees only what the camera '
        'sees: fine details (labels, text, brands) are readable only from close by (about '
        "2.5 m) and only if nothing covers the object, so go to O's viewpoint first. The "
        'reply says what the marker landed on (an object, a wall, the floor or nothing: '
        "seen from the candidate's viewpoint, it was then a false match; the reply says "
        'when the robot looked from elsewhere, where something may stand between), what the '
        'marked object is and reads, and the other objects in view. O may also be a '
        'frontier, a door or a place: the robot turns towards it and the VLM describes '
        'the view that way (no marker), with any text it can read; what it reports '
        'becomes object nodes.')

    name: Literal["inspect"] = "inspect"
    object: str = Field(description="an object node of the graph, in view from where the robot "
                                    "is; or a frontier, door or place to look towards")
    question: str = Field(description="the question the VLM should answer about it")

    def __str__(self) -> str:
        return f"inspect({show_name(self.object)}, {_s(self.question)})"


class Grasp(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "grasp", "object": O}: pick up object O. The robot must be at a region '
        "near O, O must be graspable and the robot's hand must be empty.")

    name: Literal["grasp"] = "grasp"
    object: str = Field(description="an object node within reach of the robot")

    def __str__(self) -> str:
        return f"grasp({show_name(self.object)})"


class Place(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "place", "object": O, "target": T}: put the held object O down at region '
        'T or next to object T (the robot must be near T). Use it to put something where '
        'the task says, to hand it to the person (target "person"; this works while '
        'standing there), or to clear an occlusion: grasp the occluder (e.g. a tarp), then '
        'place it at a drop spot, not onto another candidate. "Bring me X" is done when the '
        'robot holds X at the end (wherever it stands) or has placed it at the person.')

    name: Literal["place"] = "place"
    object: str = Field(description="the object node the robot is holding")
    target: str = Field(description="the graph node (region or object) to put it at or on")

    def __str__(self) -> str:
        return f"place({show_name(self.object)}, {show_name(self.target)})"


class Query(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "query", "concept": C}: search the language-embedded map for concept C, a '
        'short noun phrase. Each matching object becomes (or, if already known, updates) '
        'one object node with a viewpoint{query_hint}; matches far weaker than the best one '
        'are listed as weak, and when nothing passes the confidence threshold the best few '
        'matches are, unless even those are too faint (the result then gives the best '
        'confidence, and which way and how far that match lies). The map has coarse '
        'semantics only: it knows "bag" but not brands or fine attributes, it gives false '
        'positives among similar things, and it contains '
        'only what the camera has seen so far. After a goto, grasp or place the runner asks '
        'the map again for your first query and your latest {recheck} queries that found '
        'nothing (no object '
        'matched them on the map or was named so by the VLM), or only what you have since '
        'ruled out, and the result lists what they match now: you need not repeat those '
        'queries yourself. An older one that would qualify is named once, when it is no '
        'longer asked again.')

    name: Literal["query"] = "query"
    concept: str = Field(description="a short noun phrase to look for in the map, e.g. 'barrel'")

    def __str__(self) -> str:
        return f"query({_s(self.concept)})"


class Answer(_Action):
    PROMPT: ClassVar[str] = (
        '{"name": "answer", "text": A, "objects": [...]}: end the episode with answer A to '
        'the person, listing in "objects" the graph node(s) the answer refers to (the '
        'object found, the object delivered, the place meant). If nothing satisfies the '
        'task after a real search, say so with an empty "objects" list. A task to find or '
        'point out something ("find", "where is", "which") is done by an answer naming its '
        'node; it need not be fetched unless the task asks to bring it. This is your last '
        'action.')

    name: Literal["answer"] = "answer"
    text: str = Field(description="the answer to the user")
    objects: list[str] = Field(description="the graph nodes the answer refers to")

    def __str__(self) -> str:
        return f"answer({_s(self.text)}, [{', '.join(map(show_name, self.objects))}])"


# Regions an inspect may look towards: the VLM describes the view that way.
LOOK_ROLES = ("frontier", "door", "place")

Action = Annotated[Goto | Inspect | Grasp | Place | Query | Answer, Field(discriminator="name")]
ACTION_TYPES: tuple[type[_Action], ...] = (Goto, Inspect, Grasp, Place, Query, Answer)
_ADAPTER: TypeAdapter[Action] = TypeAdapter(Action)


def parse_action(data: dict[str, Any] | str) -> Action:
    """An action from a dict or a JSON string; raises ``pydantic.ValidationError``."""
    if isinstance(data, str):
        return _ADAPTER.validate_json(data)
    return _ADAPTER.validate_python(data)


def validate_against_graph(action: Action, graph: Graph) -> str | None:
    """The rejection sentence for an action the graph cannot ground, or None if the
    graph-level checks pass."""
    problem = _problem(action, graph)
    return None if problem is None else f"{action} was rejected: {problem}"


def _problem(action: Action, graph: Graph) -> str | None:
    match action:
        case Goto(region=region):
            if (p := _need(graph, region, "region")) is not None:
                if region in graph:  # an object: point at the regions linked to it
                    near = [n for n in graph.neighbors(region) if graph[n].kind == "region"]
                    hint = (f"try {' or '.join(near)}, linked to it" if near
                            else "no region is linked to it yet")
                    return f"{p} goto needs a region node; {hint}."
                return p
        case Inspect(object=obj, question=q):
            node = graph.get(obj)
            if node is not None and node.kind == "region" and node.role not in LOOK_ROLES:
                return (f"{obj} is a {node.role or 'region'}; inspect looks at an object, or "
                        "towards a frontier, a door or a place.")
            if (node is None or node.kind != "region") \
                    and (p := _need(graph, obj, "object")) is not None:
                return p
            if not q.strip():
                return "the question is empty; say what the VLM should look for."
        case Grasp(object=obj):
            return _need(graph, obj, "object")
        case Place(object=obj, target=target):
            if (p := _need(graph, obj, "object")) is not None:
                return p
            if (p := _need(graph, target, None)) is not None:
                return p
            if obj == target:
                return f"cannot place {obj} on itself; name a different target node."
        case Query(concept=concept):
            if not concept.strip():
                return "the concept is empty; name what to look for in the map, e.g. 'bag'."
        case Answer(text=text, objects=objects):
            # An empty list is allowed: "I could not find it" is an honest answer (it
            # is graded as a failure when the task needs a referent).
            for name in objects:
                if (p := _need(graph, name, None)) is not None:
                    return p
            if not text.strip():
                return "the answer text is empty."
    return None


def _need(graph: Graph, name: str, kind: NodeKind | None) -> str | None:
    """Why ``name`` is not a node of ``kind`` (any kind if None), or None if it is."""
    node = graph.get(name)
    if node is None:
        pool = [n.name for n in graph if kind is None or n.kind == kind]
        what = f"{kind} node" if kind else "node"
        close = difflib.get_close_matches(name, pool, n=3, cutoff=0.6)
        if close:
            hint = f" Did you mean {' or '.join(close)}?"
        elif pool:
            shown = ", ".join(pool[:10]) + (", …" if len(pool) > 10 else "")
            hint = f" Known {what}s: {shown}."
        else:
            hint = f" The graph has no {what}s yet; query the map or explore first."
        shown = f"'{name}'" if NAME.fullmatch(name) else show_name(name)
        return f"there is no {what} named {shown} in the observation graph.{hint}"
    if kind is not None and node.kind != kind:
        return f"{name} is {_a(node.kind)}, not {_a(kind)}."
    return None


def _a(kind: str) -> str:
    return f"an {kind}" if kind[0] in "aeiou" else f"a {kind}"


def _s(text: str) -> str:
    """Free text the LLM wrote, quoted and escaped exactly like scene text: it is shown
    back to the LLM in the next prompt."""
    return quote_scene_text(text)
