"""The offline policy's task reading on the WordNet lexicon (clue.lexicon)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from clue import lexicon
from clue.policy.task_reading import (
    quoted_reading,
    read_instructions,
    read_task,
    reads_as,
    similarity,
    vocabulary,
)

# Tools that cut, as WordNet files them: any of these among the first concepts will do.
_CUTTING = ("edge_tool.n.01", "cutter.n.06", "knife.n.01", "knife.n.02", "cutting_implement.n.01")


def test_lexicon_is_large_and_general() -> None:
    nouns = lexicon.nouns()
    assert len(nouns) > 5000
    for n in ("mop", "blanket", "compost", "fire extinguisher", "hand truck", "tarp",
              "wheelbarrow", "scissors", "tent", "antenna", "ladder", "laptop"):
        assert n in nouns, n
        assert lexicon.gloss(n), n
    assert "vessel" in lexicon.gloss("bucket")
    assert set(vocabulary()) == set(nouns)


def test_occluders_come_from_the_lexicon_structure() -> None:
    occ = set(lexicon.occluders())
    assert len(occ) > 100
    for n in ("tarp", "blanket", "cloth", "sheet", "jacket", "lid", "box", "bucket", "towel",
              "cover"):
        assert n in occ, n
    for n in ("ladder", "laptop", "scissors", "tent pole"):
        assert n not in occ, n


def test_plurals_and_parts_of_speech() -> None:
    assert lexicon.singular("knives") == "knife"
    assert lexicon.singular("boxes") == "box"
    assert lexicon.singular("fire extinguishers") == "fire extinguisher"
    assert "v" in lexicon.lemma_kinds("cross")


def test_modal_verbs_are_not_nouns() -> None:
    r = read_task("Can I cross the bridge?")
    assert r.primary[0] == "bridge"
    assert "can" not in r.primary + r.secondary
    assert "cross" not in r.primary


def test_named_noun_brand_and_fetch() -> None:
    r = read_task("Bring me the Jansport bag")
    assert r.primary[0] == "bag"
    assert r.proper_nouns == ["Jansport"]
    assert r.fetch
    assert not r.functional


def test_compounds_and_plurals_are_found() -> None:
    r = read_task("Which of the fire extinguishers works on electrical fires?")
    assert r.primary[0] == "fire extinguisher"
    r = read_task("Is the mop by the compost heap?")
    assert "mop" in r.primary


def test_place_target() -> None:
    r = read_task("Put the mug next to the printer")
    assert r.primary[0] == "mug"
    assert r.place_target[0] == "printer"
    assert not r.fetch


def test_a_place_to_stay_the_night_is_a_shelter() -> None:
    r = read_task("I need a place to stay the night")
    assert r.functional
    concepts = r.primary + r.secondary
    assert "flashlight" not in concepts
    assert any(lexicon.is_a(c, "shelter.n.01", "housing.n.01", "building.n.01", "tent.n.01")
               for c in r.primary), concepts


def test_something_to_cut_a_zip_tie() -> None:
    r = read_task("I need something I can cut a zip tie with")
    assert r.functional
    assert any(lexicon.is_a(c, *_CUTTING) for c in r.primary), r.primary
    assert not {"zip", "tie"} & set(r.primary + r.secondary)


@pytest.mark.xfail(reason="gloss ranking gives luggage for 'carry': that a robot is heavy, so "
                   "wheels are needed, is not in the sentence", strict=False)
def test_something_to_carry_the_robot_is_a_cart() -> None:
    r = read_task("I need something to carry my robot outside")
    assert r.functional
    assert any(lexicon.is_a(c, "wheeled_vehicle.n.01", "handcart.n.01", "hand_truck.n.01")
               for c in r.primary), r.primary


def test_damaged_communications_tower() -> None:
    r = read_task("Find the damaged communications tower")
    assert "tower" in r.primary
    assert "radio" not in r.primary
    assert "damaged" in r.qualifier


def test_occluders_in_the_reading_are_general_coverings() -> None:
    r = read_task("Find the red toolbox, it may be hidden")
    assert len(r.occluders) >= 4
    assert all(o in lexicon.occluders() for o in r.occluders)
    assert set(r.occluders) - {"tarp", "cover", "sheet"}


def test_instructions_sharpen_the_reading() -> None:
    r = read_task("Bring me the Jansport bag")
    s = read_instructions(r, ['Query "backpack".', "Lift the jacket and place it aside.",
                              "Confirm the logo reads JANSPORT."])
    assert s.primary[0] == "backpack"
    assert s.occluders == ["jacket"]
    assert "JANSPORT" in s.qualifier
    # A cover the steps describe is asked for by its look first, then by its noun.
    t = read_instructions(read_task("Find my phone"), [
        'Query the map for "phone".', "Go to the bed; a crumpled white bath towel lies on it.",
        "Grasp the towel and place it on the floor."])
    assert t.occluders == ["crumpled white bath towel", "towel"]


def test_similarity_is_a_cosine() -> None:
    assert similarity("a red mug", "a red mug") == pytest.approx(1.0, abs=1e-4)
    assert similarity("a mug", "a cup") > similarity("a mug", "a bridge")


@pytest.mark.slow
def test_lexicon_loads_offline(tmp_path: os.PathLike[str]) -> None:
    """A fresh process with the hub switched off reads the lexicon from the wheel's data."""
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "CLUE_CACHE_DIR": str(tmp_path)}
    code = ("from clue import lexicon; n = lexicon.nouns(); "
            "assert len(n) > 5000 and lexicon.gloss('mop'); print(len(n))")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, timeout=240, check=True)
    assert int(out.stdout.strip()) > 5000


# ----------------------------------------------------------- everyday readings


def test_secondaries_and_occluders_are_common_words() -> None:
    """Each query costs the robot an action: no rare senses ("shook", "hogshead",
    "arquebus" for a barrel; "concealment", "remnant" as covers)."""
    r = read_task("Locate the barrel with the hazardous content.")
    assert r.primary[0] == "barrel"
    assert r.qualifier == "hazardous content"
    assert not {"shook", "hogshead", "arquebus"} & set(r.secondary), r.secondary
    assert all(lexicon.count(c) >= 40 for c in r.secondary), r.secondary
    assert not {"concealment", "remnant", "oddment", "wearable"} & set(r.occluders)
    assert {"cover", "lid"} <= set(r.occluders), r.occluders
    assert all(lexicon.cover_count(o) >= 40 for o in r.occluders[:3]), r.occluders


def test_word_counts_are_per_word() -> None:
    # a verb form's counts are not the noun's; a word that is mostly abstract is rare as
    # a thing; a common thing stays common
    assert lexicon.count("shook") < 60
    assert lexicon.cover_count("remnant") < lexicon.cover_count("blanket") / 10
    assert lexicon.count("box") > 1000 and lexicon.count("tank") > 1000


def test_verbs_are_not_qualifiers() -> None:
    r = read_task("Put the mug next to the laptop.")
    assert r.primary[0] == "mug" and r.place_target[0] == "laptop"
    assert "put" not in r.qualifier
    assert "cross" not in read_task("Can I cross the bridge?").qualifier


def test_named_targets_with_qualifiers() -> None:
    r = read_task("Bring me the toolbox with the metric sockets.")
    assert r.primary[0] == "toolbox" and r.fetch
    assert "metric sockets" in r.qualifier
    r = read_task("Find a fire extinguisher that is safe to use on electrical fires")
    assert r.primary[0] == "fire extinguisher"
    assert not r.functional
    assert "electrical fires" in r.qualifier
    r = read_task("Bring me Dana's mug")
    assert r.primary[0] == "mug" and r.proper_nouns == ["Dana"]
    assert read_task("Which barrel is the hazardous one?").primary[0] == "barrel"
    assert "valve" in read_task("find the irrigation valve").primary


def test_something_to_cut_with_is_a_cutter() -> None:
    r = read_task("Bring me something I can cut a zip tie with.")
    assert r.functional and r.fetch
    assert any(lexicon.is_a(c, *_CUTTING) or "cutter" in c or c == "scissors"
               for c in r.primary[:2]), r.primary


def test_where_can_i_charge_a_car() -> None:
    r = read_task("Where can I charge my electric car?")
    assert r.functional
    assert any("charg" in c for c in r.primary[:2]), r.primary


@pytest.mark.xfail(reason="gloss ranking gives restaurants and kitchens: that one eats "
                   "lunch outside at a bench or a picnic table is not in the glosses",
                   strict=False)
def test_a_place_to_sit_and_eat_outside() -> None:
    r = read_task("Is there a place where I can sit and eat lunch outside?")
    assert any(lexicon.is_a(c, "bench.n.01", "table.n.02") or c in ("bench", "table")
               for c in r.primary), r.primary


@pytest.mark.xfail(reason="gloss ranking gives suitcases and ships for 'transport': carts "
                   "are not what the glosses of 'transport' match", strict=False)
def test_something_to_transport_equipment_is_a_cart() -> None:
    r = read_task("I need something to transport equipment for field experiments. "
                  "Ideally with a perch for my laptop.")
    assert r.functional
    assert any(lexicon.is_a(c, "wheeled_vehicle.n.01", "handcart.n.01", "hand_truck.n.01")
               for c in r.primary), r.primary


def test_read_task_is_quick() -> None:
    import time

    read_task("Find the red toolbox")  # the sentence model and the lexicon, loaded once
    t = time.perf_counter()
    read_task("I need something to carry my robot outside")
    assert time.perf_counter() - t < 3.0


def test_the_thing_to_find_is_the_target_wherever_it_stands() -> None:
    """What the task says to find is the target, not the first noun; "somewhere" that
    says where a thing is asks for no purpose; "find it" refers back."""
    r = read_task("The kitchen tap keeps dripping. Find the shut-off valve.")
    assert r.primary[0] == "valve" and not r.functional
    r = read_task("There is a memo somewhere in the kitchen about the party. Find it.")
    assert r.primary[0] == "memo" and not r.functional
    r = read_task("Find me something to sit on.")
    assert r.functional


def test_instructions_name_what_to_lift_and_query_it() -> None:
    """The Oracle queries what the instructions say to query (the task's own reading
    only after), and knows what they say to lift ("grasp the blanket and place it")."""
    r = read_instructions(read_task("Find the red suitcase."), [
        'Query the map for "suitcase".',
        "A grey blanket lies over something by the sofa. Go to it, grasp the blanket and "
        "place it on the floor.",
        "Answer with the suitcase that was under it."])
    # the cover by the look the step gives it first, then by its noun
    assert r.primary == ["suitcase"] and r.occluders == ["grey blanket", "blanket"]
    assert r.lift_named
    r = read_instructions(read_task("Find the red suitcase."), [
        'Query the map for "suitcase".',
        "The sheet beside the sofa covers it; grasp it and place it out of the way."])
    assert r.occluders == ["sheet"]


def test_instructions_that_say_what_it_looks_like_query_that_first() -> None:
    """A map of appearances matches what a thing looks like ("grey posts with small
    screens") where its category ("charging station") may match nothing; a cover the
    steps say to move is no look of the target, and later steps' parts are evidence."""
    r = read_instructions(read_task("Where can I charge my car?"), [
        'Query the map for "charging station".',
        "Two grey posts with small screens stand at the edges of the lot. Inspect both.",
        "Go to the other post; a charging cable hangs from it."])
    assert r.primary == ["grey posts with small screens", "charging station"]
    r = read_instructions(read_task("Find the water valve."), [
        'Query the map for "valve box".',
        "Two black crates lie on the lawn. Go to the one by the tree.",
        "Grasp the crate and place it on the grass."])
    assert r.primary == ["valve box"] and r.occluders == ["crate"]
    r = read_instructions(read_task("Find the lab's van."), [
        'Query the map for "van".', "There is a white van in each row of the car park."])
    assert r.primary == ["white van", "van"]


def test_a_count_that_stands_for_the_things_is_no_look() -> None:
    """"two stand side by side" says how many, not what they look like: no query "two"."""
    r = read_instructions(read_task("Which toolbox has the imperial sockets?"), [
        'Query the map for "toolbox".',
        "Go to the red toolboxes on the workbench and inspect them; two stand side by side.",
        "Three lie on the shelf; the others sit behind."])
    assert r.primary == ["toolbox"]


def test_instructions_say_where_to_put_the_target() -> None:
    """"Place the ladle on the dish rack" makes the rack where it goes, not a rival
    target; a cover put aside on the floor or a table is no destination."""
    r = read_instructions(read_task("That ladle's been washed, put it where things dry."), [
        'Query the map for "ladle".', "Go to the ladle on the prep table. Grasp it.",
        'Query the map for "dish rack"; the dining tables are not it.',
        "Place the ladle on the dish rack and answer with the ladle."])
    assert r.primary == ["ladle"] and r.place_target == ["dish rack", "rack"]
    cover = read_instructions(read_task("Find the probe."), [
        'Query the map for "thermometer".',
        "Grasp the tea towel and place it on the prep table beside where it lay.",
        "Place it on the floor."])
    assert cover.place_target == []
    # the task's own destination stands
    own = read_instructions(read_task("Put a fire extinguisher next to the bench."), [
        'Query the map for "fire extinguisher".', "Place it on the shelf."])
    assert own.place_target[-1] == "bench"


def test_instructions_name_landmarks_to_look_for() -> None:
    """"Go to the grey steel shelving unit against the south wall" names something a map
    finds from afar; the target, its cover, where it goes and rooms are no landmarks."""
    r = read_instructions(read_task("What do I use to neutralise the acid?"), [
        'Query the map for "jar".',
        "Go to the grey steel shelving unit against the south wall of the prep room and "
        "inspect the jars on its bottom shelf.",
        "Go to the supply room, north of the corridor.",
        "Go to the white jars; grasp the tea towel draped over them and place it aside.",
        "Go to the tea towel draped over the bench."])
    assert r.landmarks == ["grey steel shelving unit"]


def test_instructions_quote_the_labels_of_the_target_and_of_the_look_alikes() -> None:
    """What a step quotes of a label (capitals, quotes) is what the target's evidence
    must read, all of it; a clause about the others or a step that rules something out
    quotes what the target does not read."""
    r = read_instructions(read_task("Could you bring me a box of medium gloves?"), [
        'Query the map for "glove box".',
        "The box whose label reads SIZE M (MEDIUM) is the one; the others are SIZE S and "
        "SIZE L.",
        "Inspect the bins; the black one reads GENERAL WASTE, so rule it out.",
        "Its tag reads BED 1, so it is in use; rule it out.",
        'A sticker says "dry use only" and A red box stands there.'])
    assert r.reads == [["size", "m", "medium"], ["dry", "use", "only"]]
    assert r.reads_not == [["general", "waste"], ["bed", "1"]]
    assert reads_as(r.reads[0], "label reads: NITRILE GLOVES — SIZE M (MEDIUM) — 100 PCS")
    assert not reads_as(r.reads[0], "label reads: NITRILE GLOVES — SIZE S (SMALL) — 100 PCS")
    assert quoted_reading("I think A red van and the word LISBOA") == ["lisboa"]
    # a label's own NOT is no negation of the step
    water = read_instructions(read_task("Find the water."), [
        "The bottle whose label reads STERILE WATER — NOT FOR INJECTION is the one."])
    assert water.reads == [["sterile", "water", "not", "for", "injection"]]
    assert water.reads_not == []
    assert not reads_as([], "anything")


def test_instructions_that_send_the_robot_by_compass_give_a_heading() -> None:
    """x is east and y north; the first step that sends the robot somewhere and rules
    nothing out gives the heading, its earlier compass words weighing more."""
    def heading(*steps: str) -> tuple[float, float] | None:
        return read_instructions(read_task("Find the gloves."), list(steps)).heading

    h = heading('Query the map for "glove box".',
                "Inspect the box by the south wall; it reads SIZE S, so rule it out.",
                "Go to the supply room, north of the corridor at its west end; on its east "
                "side a sheet lies.",
                "Then drive to the bench on the east side.")
    assert h is not None and h[1] > 0.8 and h[0] < -0.4  # north first, then west
    assert heading("Go to the north-east corner.") == pytest.approx((2 ** -0.5, 2 ** -0.5))
    assert heading("Go to the shelf in the kitchen.", "Then go to the west wall.") is None
    assert heading("Inspect the shelf in the western room.") is None  # sends it nowhere


def test_where_the_robot_already_is_does_not_qualify_the_target() -> None:
    """"Somewhere on this floor" places the task; a notice about the training does not
    read "floor". A place that tells the target apart ("by the compost heap") stays."""
    r = read_task("There is a notice somewhere on this floor about today's safety training. "
                  "Find it and tell me where the training is.")
    assert "floor" not in r.qualifier.split() and "training" in r.qualifier.split()
    assert "compost" in read_task("Find the mop by the compost heap.").qualifier
    assert "lab" not in read_task("Bring me the toolbox with metric tools in this lab."
                                  ).qualifier


def test_wordnet_synonyms_and_antonyms_of_any_part_of_speech() -> None:
    from clue import lexicon

    assert "exterior" in lexicon.synonyms("outside")
    assert "dangerous" in lexicon.synonyms("hazardous")  # an adjective satellite's head
    assert {"inside", "interior"} <= lexicon.antonyms("outside")
    assert "inside" in lexicon.antonyms("outside", senses=1)
    assert "safe" in lexicon.antonyms("hazardous")
    assert lexicon.synonyms("xyzzy") == {"xyzzy"} and lexicon.antonyms("xyzzy") == frozenset()
