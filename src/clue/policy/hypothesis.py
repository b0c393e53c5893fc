"""The hypothesis state of §4.2: the policy's running, symbolic stand-in for a belief.

Its fields follow the paper's condensed schema and the three kinds of contextual
uncertainty: what the task is (``goal``), what has been seen (``confirmed``), what is
suspected or already excluded (``hypothesized``), and what is still open
(``uncertainties``). The LLM rewrites it every iteration; carrying ``ruled_out``
forward is what stops it from re-checking the same candidate.

Every field is required and extra keys are rejected, so a malformed reply fails
validation (and is re-asked) instead of silently dropping state; the same strictness
keeps the JSON schema usable for strict structured-output APIs.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Confirmed(_Strict):
    objects: list[str] = Field(description="graph object nodes verified by observation")
    regions: list[str] = Field(description="graph region nodes known to be relevant")


class Hypothesized(_Strict):
    entities: list[str] = Field(
        description="candidate or inferred entities not yet verified (graph nodes or concepts)")
    ruled_out: list[str] = Field(
        description="hypotheses already checked and rejected, with a short reason")


class Hypothesis(_Strict):
    goal: str = Field(description="what the task requires, in your own words")
    confirmed: Confirmed
    hypothesized: Hypothesized
    uncertainties: list[str] = Field(description="open questions that still matter for the task")

    @classmethod
    def empty(cls) -> Hypothesis:
        """h_0 of Algorithm 1: nothing known yet."""
        return cls(goal="", confirmed=Confirmed(objects=[], regions=[]),
                   hypothesized=Hypothesized(entities=[], ruled_out=[]), uncertainties=[])

    def summary(self, width: int = 60) -> str:
        """One line for live traces."""
        parts = [f"goal: {_cut(self.goal, width) or '?'}"]
        for label, items in (("confirmed", self.confirmed.objects + self.confirmed.regions),
                             ("suspects", self.hypothesized.entities),
                             ("ruled out", self.hypothesized.ruled_out)):
            if items:
                parts.append(f"{label}: {_cut(', '.join(items), width)}")
        parts.append(f"open: {len(self.uncertainties)}")
        return " | ".join(parts)


def _cut(text: str, width: int) -> str:
    text = " ".join(text.split())
    return text if len(text) <= width else text[: width - 1] + "…"
