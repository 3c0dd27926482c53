"""English front end: the phenomenon templates filled with many other nouns, so that no mechanism
depends on the nouns of the shared cases (the small model tags some nouns as verbs or adjectives,
or leaves a plural unlemmatised: "the oven" as ADJ, "pianos" as NN, "leaves" as "leave", "rakes"
after a number as a verb)."""

from __future__ import annotations

import pytest

from nlp_helpers import compile_text, counts, triples

NOUNS = [
    "apple",
    "barrel",
    "bicycle",
    "blanket",
    "bucket",
    "camera",
    "chest",
    "cooler",
    "drawer",
    "dresser",
    "easel",
    "fan",
    "globe",
    "guitar",
    "heater",
    "jug",
    "kettle",
    "ladder",
    "lantern",
    "leaf",
    "mailbox",
    "oven",
    "piano",
    "pumpkin",
    "radio",
    "skateboard",
    "stove",
    "suitcase",
    "toaster",
    "trumpet",
    # nouns that are verbs too: "two rakes lie", "three stands are", "a saw"
    "rake",
    "stand",
    "spring",
    "saw",
    "watch",
    "drill",
]
_PLURALS = {"leaf": "leaves", "watch": "watches"}


def plural(noun: str) -> str:
    return _PLURALS.get(noun, noun + ("es" if noun.endswith(("s", "x", "ch", "sh")) else "s"))


TEMPLATES = [
    ("On the table is a {n}.", {"table": 1, "{n}": 1}, [("{n}", "on", "table")]),
    ("A {n} stands beside the wall.", {"{n}": 1}, [("{n}", "beside", "wall")]),
    ("Two {p} lie under the bed.", {"bed": 1, "{n}": 2}, [("{n}", "under", "bed")]),
    ("In front of the {n} sits a girl.", {"girl": 1, "{n}": 1}, [("girl", "in_front_of", "{n}")]),
    (
        "Between the {n} and the sofa stands a lamp.",
        {"lamp": 1, "sofa": 1, "{n}": 1},
        [("lamp", "between", ("{n}", "sofa"))],
    ),
    (
        "A cat and a {n} are left of the door.",
        {"cat": 1, "door": 1, "{n}": 1},
        [("cat", "left_of", "door"), ("{n}", "left_of", "door")],
    ),
    ("Behind the chair lie three {p}.", {"chair": 1, "{n}": 3}, [("{n}", "behind", "chair")]),
    ("The {n} has a cup on it.", {"cup": 1, "{n}": 1}, [("cup", "on", "{n}")]),
    ("A big red {n} is beside the chair.", {"chair": 1, "{n}": 1}, [("{n}", "beside", "chair")]),
    ("There are two {p}. On each {n} stands a candle.", {"candle": 2, "{n}": 2}, [("candle", "on", "{n}")]),
    (
        "Three {p} are on the shelf. On the second {n} is a cat.",
        {"shelf": 1, "cat": 1, "{n}": 3},
        [("{n}", "on", "shelf"), ("cat", "on", "{n}")],
    ),
    (
        "A {n} stands next to the truck. On it lies a towel.",
        {"truck": 1, "towel": 1, "{n}": 1},
        [("{n}", "beside", "truck"), ("towel", "on", "{n}")],
    ),
    ("The {n} is not on the sofa. It is under the sofa.", {"sofa": 1, "{n}": 1}, [("{n}", "under", "sofa")]),
    (
        "A {n} is on the desk, behind the laptop.",
        {"desk": 1, "laptop": 1, "{n}": 1},
        [("{n}", "on", "desk"), ("{n}", "behind", "laptop")],
    ),
    ("Between the two {p} hangs a flag.", {"flag": 1, "{n}": 2}, [("flag", "between", ("{n}", "{n}"))]),
]


def _fill(value, noun):
    if isinstance(value, tuple):
        return tuple(sorted(_fill(v, noun) for v in value))
    return value.replace("{n}", noun)


@pytest.mark.parametrize("noun", NOUNS)
def test_templates_with_other_nouns(noun):
    failures = []
    for template, objects, relations in TEMPLATES:
        text = template.format(n=noun, p=plural(noun))
        ir, _ = compile_text(text)
        want_objects = {_fill(k, noun): v for k, v in objects.items()}
        want = {
            (_fill(d, noun), r, _fill(s, noun) if isinstance(s, tuple) else (_fill(s, noun),)) for d, r, s in relations
        }
        if counts(ir) != want_objects or triples(ir) != want:
            failures.append((text, counts(ir), sorted(triples(ir))))
    assert not failures


_VERB_PHRASES = ("surround", "surrounded", "encircle", "encircled", "surrounding", "encircling", "round")


def _one_place_phrases():
    """Every one-place phrase but the verbs and "on either side of" (one thing on each side,
    tested below)."""
    from avdt_compiler.nlp.both_sides import BOTH

    from nlp_helpers import registry

    return [
        (spec.name, phrase)
        for spec in registry()
        if spec.arity == 1
        for phrase in spec.phrases
        if phrase.split()[0] not in _VERB_PHRASES and phrase not in BOTH
    ]


@pytest.mark.parametrize("phrase", ["on either side of", "on each side of", "on both sides of"])
def test_both_sides_put_one_thing_on_each_side(phrase):
    ir, _ = compile_text(f"A vase stands {phrase} the box.")
    assert triples(ir) == {("vase", "left_of", ("box",)), ("vase", "right_of", ("box",))}
    assert counts(ir) == {"vase": 2, "box": 1} and len(ir.objects) == 3  # two vases, one per side


@pytest.mark.parametrize("form", ["A vase {v} {r} the box.", "{R} the box {v} a vase.", "The vase {v} {r} the box."])
@pytest.mark.parametrize("verb", ["stands", "is placed", "was left"])
def test_every_registry_phrase_in_both_word_orders(form, verb):
    failures = []
    for name, phrase in _one_place_phrases():
        text = form.format(v=verb, r=phrase, R=phrase[0].upper() + phrase[1:])
        ir, _ = compile_text(text)
        if triples(ir) != {("vase", name, ("box",))} or counts(ir) != {"vase": 1, "box": 1}:
            failures.append((text, sorted(triples(ir))))
    assert not failures


@pytest.mark.parametrize(
    "form",
    [
        "A {s} {c} vase is on the table.",
        "On the table is a {s}, {c} vase.",
        "A {c} and white vase stands next to the {s} chair.",
    ],
)
def test_every_colour_with_a_size(form):
    from avdt_compiler.nlp import lexicon as lx

    sizes = ["big", "huge", "small", "little", "tiny", "tall", "giant", "miniature"]
    failures = []
    for i, colour in enumerate(sorted(lx.COLORS)):
        size = sizes[i % len(sizes)]
        ir, _ = compile_text(form.format(s=size, c=colour))
        vase = next((o for o in ir.objects if o.noun == "vase"), None)
        # a metal's name ("bronze", "silver") says the material, whose colour comes with it
        key, value = lx.attribute_readings(colour)[0]
        if (
            vase is None
            or getattr(vase.attributes, key) != value
            or ("{s} {c}" in form or "{s}, {c}" in form)
            and vase.attributes.size != lx.size_of(size)
        ):
            failures.append((colour, size, [(o.noun, o.attributes) for o in ir.objects]))
    assert not failures
