"""The paper's baselines (§5): NLMaps (:mod:`~clue.baselines.nlmaps`, an open-loop
policy trusting the map's top hit) and DAAAM-style map-then-query
(:mod:`~clue.baselines.daaam`, a task-agnostic captioned survey, then one retrieval).
The registry that runs them beside CLUE and the Oracle is :mod:`clue.app.methods`."""
