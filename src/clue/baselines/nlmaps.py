"""NLMaps-style baseline (Chen et al., 2023, as the paper evaluates it): the same map and
action space as CLUE, but the map is trusted.

One query, the top result taken as correct, an open-loop plan executed without
replanning: query -> go to the most confident candidate -> inspect it (the reply is
recorded, never acted on) -> grasp it if the task asks to fetch -> answer with it. The
plan is made once, before anything is observed: by an LLM (one call) or, offline, by
the task reading of :mod:`clue.policy.task_reading`. It reads the typed
Observation (candidates' ``confidence`` and ``links``), never its text.
"""

from __future__ import annotations

from typing import Any

from clue.llm.base import LLM, Message, Usage
from clue.policy.actions import Action, Answer, Goto, Grasp, Inspect, Query
from clue.policy.base import PolicyError, PolicyStep
from clue.policy.hypothesis import Confirmed, Hypothesis, Hypothesized
from clue.policy.llm_policy import extract_json
from clue.policy.observation import Observation
from clue.policy.task_reading import read_task

PLAN_PROMPT = """\
You plan for a mobile robot with an arm. It has a language-embedded map of its \
surroundings that you may assume is accurate: querying it for an object category \
returns where that object is. Given the person's task, say which single object \
category to query the map for, and whether the task requires picking the object up \
and keeping it (fetching). Reply with one JSON object and nothing else: \
{"concept": "<short noun phrase>", "fetch": true|false}"""

_PLAN_SCHEMA: dict[str, Any] = {
    "title": "NLMapsPlan", "type": "object",
    "properties": {"concept": {"type": "string"}, "fetch": {"type": "boolean"}},
    "required": ["concept", "fetch"],
}


class NLMapsPolicy:
    """Implements :class:`clue.policy.base.Policy` open loop."""

    def __init__(self, llm: LLM | None = None) -> None:
        self.llm = llm
        self.name = "nlmaps" if llm is None else f"nlmaps:{llm.name}"
        self.reset("")

    def reset(self, task: str) -> None:
        self.concept: str | None = None
        self.fetch = False
        self.target: str | None = None
        self.stage = 0

    def _plan(self, task: str) -> tuple[Usage, int, list[Message], str]:
        if self.llm is None:
            r = read_task(task)
            self.concept = (r.primary or r.secondary or ["object"])[0]
            self.fetch = r.fetch
            return Usage(), 0, [Message("user", "(offline: plan from the rule task reading)")], ""
        msgs = [Message("system", PLAN_PROMPT), Message("user", task)]
        reply = self.llm.complete(msgs, schema=_PLAN_SCHEMA)
        try:
            data = extract_json(reply.text)
            self.concept = str(data["concept"]).strip() or "object"
            self.fetch = bool(data.get("fetch", False))
        except (ValueError, KeyError, TypeError) as e:
            raise PolicyError(f"NLMaps plan reply did not parse: {e}", usage=reply.usage, calls=1,
                              prompt=msgs, reply=reply.text, notes=[]) from None
        return reply.usage, 1, msgs, reply.text

    def step(self, observation: Observation, hypothesis: Hypothesis, task: str) -> PolicyStep:
        obs = observation
        usage, calls, prompt, reply = Usage(), 0, [Message("user", obs.render())], ""
        if self.concept is None:
            usage, calls, prompt, reply = self._plan(task)
        assert self.concept is not None
        action: Action
        if self.stage == 0:
            action = Query(name="query", concept=self.concept)
        else:
            if self.target is None:
                # trust the map: its most confident candidate (weak matches are not results)
                cands = [(n.confidence, n.name) for n in obs.with_role("candidate")
                         if n.confidence is not None]
                if not cands:
                    action = Answer(name="answer", objects=[],
                                    text=f"the map has no {self.concept}")
                    return self._out(action, usage, calls, prompt, reply)
                self.target = max(cands)[1]
            t = self.target
            node = obs.node(t)
            near = [r for r in (node.links if node is not None else ())
                    if (rn := obs.node(r)) is not None and rn.kind == "region"]
            plan: list[Action] = []
            if near:
                plan.append(Goto(name="goto", region=near[0]))
            plan.append(Inspect(name="inspect", object=t,
                                question=f"Describe this {self.concept}."))
            if self.fetch:
                plan.append(Grasp(name="grasp", object=t))
            plan.append(Answer(name="answer", objects=[t], text=f"{t} is the {self.concept}"))
            action = plan[min(self.stage - 1, len(plan) - 1)]
        self.stage += 1
        return self._out(action, usage, calls, prompt, reply)

    def _out(self, action: Action, usage: Usage, calls: int, prompt: list[Message],
             reply: str) -> PolicyStep:
        hyp = Hypothesis(goal=f"go to the map's best '{self.concept}' and answer with it",
                         confirmed=Confirmed(objects=[self.target] if self.target else [],
                                             regions=[]),
                         hypothesized=Hypothesized(entities=[], ruled_out=[]),
                         uncertainties=[])
        return PolicyStep(hypothesis=hyp, action=action, usage=usage, calls=calls,
                          prompt=prompt, reply=reply, notes=["open loop: no replanning"])
