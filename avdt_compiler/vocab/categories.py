"""Open vocabulary: which nouns are physical objects, places or containers, decided by WordNet.

Every decision weighs a lemma's senses by their tag counts (``Sense.weight``), so the common
reading wins. WordNet's sense 1 of "table" *is* the data table (52 tagged uses against 30 for
the furniture senses), but it is filed under noun.group (an arrangement), which counts for
neither side, so "table" is physical; "hope" is not although one rare sense is a person (2
tagged uses against 49 for the feeling and the cognition senses).

Anchor synsets are named by (lemma, lexicographer file, nth sense of the lemma in that file),
which is stable across table rebuilds, unlike dense ids.
"""

from __future__ import annotations

import functools

from avdt_compiler.vocab.morphy import lookup_senses
from avdt_compiler.vocab.table import Sense, WordNetTable, wordnet

PHYSICAL = "physical"
ABSTRACT = "abstract"
NEUTRAL = "neutral"

PHYSICAL_LEXNAMES = frozenset(
    "noun." + name for name in ("artifact", "animal", "body", "food", "object", "person", "plant", "substance")
)
# Locations are where objects are, not objects: "the corner", "the field" (is_place covers them).
ABSTRACT_LEXNAMES = frozenset(
    "noun." + name
    for name in (
        "act",
        "attribute",
        "cognition",
        "communication",
        "event",
        "feeling",
        "location",
        "motive",
        "phenomenon",
        "possession",
        "process",
        "quantity",
        "relation",
        "shape",
        "state",
        "time",
    )
)
# noun.group (a crowd, a data table, a bunch) names a collection, not one object to place: its
# senses count for neither side. noun.Tops holds the top synsets of both halves ("person",
# "feeling"): those are classified by where they sit in the hierarchy (see _tops_class).

# A noun is abstract only if its abstract senses outweigh its physical ones this many times.
ABSTRACT_ODDS = 6.0
PROMINENT = 0.25  # a tagged sense is a main reading if it weighs this share of the heaviest

# A scene is mostly made of artifacts, plants, animals and food: untagged senses in this order.
LEXNAME_PREFERENCE = {
    "noun.artifact": 0,
    "noun.plant": 1,
    "noun.animal": 2,
    "noun.food": 3,
    "noun.object": 4,
    "noun.person": 5,
    "noun.substance": 6,
    "noun.body": 7,
}
METAPHOR_LEXNAMES = frozenset({"noun.person", "noun.body"})

ARTIFACT = ("artifact", "noun.Tops", 1)
CONTAINERFUL = ("containerful", "noun.quantity", 1)  # mugful, cupful, basketful
PHYSICAL_ENTITY = ("physical entity", "noun.Tops", 1)
ABSTRACTION = ("abstraction", "noun.Tops", 1)
# Filed under physical entity by WordNet, but where things are or what happens, not things.
NOT_THINGS = (("location", "noun.Tops", 1), ("process", "noun.Tops", 1))

# Filed under slope, but the edge of a landscape, not a rise: places (and not grounds, below).
SHORES = (
    ("coast", "noun.object", 1),
    ("bank", "noun.object", 1),  # a river's bank (and "the bank" in a street is mostly the building)
)

PLACE_ROOTS = (
    ("location", "noun.Tops", 1),  # regions, tracts, plots: garden, yard, park, field, lawn
    ("room", "noun.artifact", 1),  # kitchen, bedroom, living room
    ("apartment", "noun.artifact", 1),  # a suite of rooms: an interior like a room
    ("floor", "noun.artifact", 1),  # the floor a room's things stand on
    ("ceiling", "noun.artifact", 1),  # what a lamp hangs from: the room's top, not an object
    ("floor", "noun.artifact", 2),  # the storeys: attic, basement, ground floor
    ("corridor", "noun.artifact", 1),  # hallway, hall
    ("dining area", "noun.artifact", 1),
    ("breakfast area", "noun.artifact", 1),
    ("balcony", "noun.artifact", 1),
    ("balcony", "noun.artifact", 2),
    ("porch", "noun.artifact", 1),
    ("road", "noun.artifact", 1),  # street, avenue, alley, driveway
    ("place of business", "noun.artifact", 1),  # shop, store, market
    ("land", "noun.object", 2),  # the ground itself, forest (as land), plain, marsh, island
    ("geological formation", "noun.object", 1),  # mountain, valley, cliff, shore, cave
    *SHORES,
    ("vegetation", "noun.group", 1),  # forest, jungle, grove (as plant communities)
    ("atmosphere", "noun.object", 1),  # the sky: the backdrop of an outdoor view, not a thing in it
    ("atmospheric phenomenon", "noun.phenomenon", 1),  # clouds, fog, mist: weather, not things
)
# Grounds: a landform that rises from the ground (a hill, a dune, a slope) or a bounded piece of
# ground people stand on (a terrace, a square, a courtyard, a meadow, a beach). They are things
# in the scene with what stands on them, not the area that encloses the whole scene (a garden, a
# park, a yard, a street, a field, a mountain, a valley stay places): docs/architecture.md §6.
GROUND_ROOTS = (
    ("hill", "noun.object", 1),  # hills, hillocks, knolls, tors, buttes
    ("slope", "noun.object", 1),  # slopes, hillsides, banks, ski slopes
    ("dune", "noun.object", 1),
    ("cliff", "noun.object", 1),  # cliffs, bluffs, precipices: a lighthouse on a cliff stands on it
    ("island", "noun.object", 1),  # an island in a lake carries what is on it, like a hill
    ("beach", "noun.object", 1),
    ("patio", "noun.artifact", 1),  # patio, terrace
    ("courtyard", "noun.artifact", 1),
    ("quadrangle", "noun.artifact", 1),  # a college's quad
    ("public square", "noun.location", 1),  # square, plaza, piazza
    ("meadow", "noun.location", 1),
    ("lawn", "noun.location", 1),
    ("schoolyard", "noun.location", 1),  # a paved yard with its edges in view, unlike a backyard
)
# Under "room" WordNet also files compartments: lockers, a car's trunk — objects, not places;
# grounds are objects too, however WordNet files them (the nearest of a root and an exclusion wins,
# so a coast or a bank stays a place although WordNet files it under slope).
PLACE_EXCLUDED = (("compartment", "noun.artifact", 2), *GROUND_ROOTS)

# What holds things inside it, so that "with" or "of" on it reads as `in` (the front end's use).
CONTAINER_ROOTS = (
    ("container", "noun.artifact", 1),  # cups, bowls, boxes, baskets, vases, bottles, bags
    ("cooking utensil", "noun.artifact", 1),  # pots and pans hold food like vessels
    ("sink", "noun.artifact", 1),
    ("storage space", "noun.artifact", 1),  # cupboard, closet, pantry
    ("cabinet", "noun.artifact", 1),
    ("wardrobe", "noun.artifact", 1),
    ("bookcase", "noun.artifact", 1),
    ("refrigerator", "noun.artifact", 1),  # fridge, freezer
    ("oven", "noun.artifact", 1),
    ("microwave", "noun.artifact", 1),
    ("dishwasher", "noun.artifact", 1),
    ("cage", "noun.artifact", 1),
    ("vivarium", "noun.artifact", 1),  # aquarium, terrarium
    ("cart", "noun.artifact", 1),  # open wagons, handcarts, wheelbarrows hold their load
    ("handcart", "noun.artifact", 1),
)
# WordNet files wheeled vehicles (cars, bicycles, prams) under container; they are not vessels.
# Spoons hold food only in passing: nothing is laid out in one. The nearest of a synset's
# roots and exclusions decides, so a handcart (a root below wheeled vehicle) is a container.
CONTAINER_EXCLUDED = (("wheeled vehicle", "noun.artifact", 1), ("spoon", "noun.artifact", 1))

# What people wear: "a girl in a red vest", "a boy wearing a cap and a pullover", "a woman
# wearing a necklace".
CLOTHING_ROOTS = (
    ("clothing", "noun.artifact", 1),  # garments, headdress (hats, caps), neckwear
    ("footwear", "noun.artifact", 1),
    ("footwear", "noun.artifact", 2),  # shoes, boots, sandals
    ("jewelry", "noun.artifact", 1),  # necklaces, earrings, bangles: worn like clothes, not placed
    ("eyeglasses", "noun.artifact", 1),  # sunglasses, spectacles (the catalog's "glasses" is a drinking glass)
)

# What a person can be *in* when the text says so ("a girl in a cloak", "a boy wearing a
# tracksuit"): clothing, and the cloth people wrap themselves in ("in a large pink cloth").
WEARABLE_ROOTS = (*CLOTHING_ROOTS, ("cloth", "noun.artifact", 1))
WEARABLE_SHARE = 0.1  # a wearable sense this share of the heaviest physical sense is a reading
MIN_COMPOUND_PART = 3  # "tracksuit" reads as "suit"; shorter tails ("it", "ot") are no words

# What shows something else: "a picture of a horse", "posters of cats", "a statue of a lion",
# "a map of Peru" — the noun after "of" is what it shows, not a thing in the scene.
DEPICTION_ROOTS = (
    ("representation", "noun.artifact", 1),  # pictures, photos, drawings, maps, models, portraits
    ("fine art", "noun.artifact", 1),  # paintings, prints, murals, statues
    ("visual communication", "noun.communication", 1),  # drawings, diagrams, illustrations
    ("poster", "noun.communication", 1),  # posters, placards
)

# What the description itself looks at, not a thing in it: "a flat landscape with trees", "a view
# with two houses", "background scenery with stones", "a snapshot of a dog" (`is_view`).
SCENERY_ROOTS = (
    ("scenery", "noun.location", 1),  # landscape, seascape: how a stretch of country looks
    ("visual percept", "noun.cognition", 1),  # view, panorama, vista, prospect, scene, background
    ("set", "noun.artifact", 1),  # the stage set: scenery, a backdrop (a painted view)
)
VIEW_ROOTS = (*SCENERY_ROOTS, ("photograph", "noun.artifact", 1))  # photo, snapshot, still, close-up, a shot

# What carries written words or a name, so that the words set after it are what it says, not
# things of the scene: "the letters Dios es amor", "the writing Casa Nueva", "a sign Open Daily".
WRITING_ROOTS = (
    ("written communication", "noun.communication", 1),  # writing, script, text, lettering, inscription
    ("symbol", "noun.communication", 1),  # letters of the alphabet, numerals, logos, labels
    ("language unit", "noun.communication", 1),  # words, names
    ("saying", "noun.communication", 1),  # mottos, slogans
    ("sign", "noun.communication", 2),  # a public display of a message
    ("signboard", "noun.artifact", 1),
)


def is_physical(lemma: str) -> bool:
    """Whether a noun names a physical thing that can be placed in a scene.

    Physical senses (artifact, animal, body, food, object, person, plant, substance, and
    publications, which WordNet files under communication but below artifact) are weighed
    against abstract ones (feeling, cognition, state, time, location, …); group senses count
    for neither. The scales lean towards physical (ABSTRACT_ODDS): dropping a real object loses
    it from the scene, keeping an abstract noun only adds a labelled box; "light" (26 for the lamp
    senses against 92, mostly the radiation) stays, "hope" (2 against 49) goes.

    A noun WordNet does not know ("oldtimer", a brand name) is treated as physical, so that
    the catalog can place a labelled placeholder for it rather than silently drop it.
    A noun known only through group senses ("crowd", "bunch") is not physical.
    """
    senses = lookup_senses(lemma)
    if not senses:
        return True
    weights = _class_weights(senses)
    return weights[PHYSICAL] > 0 and weights[PHYSICAL] * ABSTRACT_ODDS >= weights[ABSTRACT]


def is_place(lemma: str, named: bool = True) -> bool:
    """Whether a noun names a room or place that sets the scene (kitchen, garden, park, yard).

    Place senses (locations, rooms, courtyards, patios, roads, shops, woodland) are weighed
    against the senses that are physical objects; abstract senses do not count, so "yard" is a
    place although its most frequent sense is the unit of length. "bed" (furniture, 52) stays an
    object despite its flower-bed sense (3). A shop is a place to be in ("in the shop" sets the
    scene) but a building to stand in front of: `is_establishment` tells those places apart.
    Unless `named` (the text wrote it with a capital), a named place (WordNet's instances: the
    city of Tyre, China) is no reading of the word: "old tyres", "a china cup".
    """
    senses = lookup_senses(lemma)
    place = obj = 0.0
    table = None if named else wordnet()
    for sense in senses:
        if table is not None and table.is_instance(sense.synset):
            continue
        if _in_subtree(sense.synset, "place"):
            place += sense.weight
        elif sense_class(sense) == PHYSICAL:
            obj += sense.weight
    return place > obj


def is_establishment(lemma: str) -> bool:
    """Whether a place noun's place reading is an establishment: a structure that houses a business
    or an institution (ESTABLISHMENT_ROOTS: a shop, a store, a bakery, a pharmacy, a market), which
    stands in a street as a building, unlike the grounds, roads and regions that are places too
    (a street, a park, a garden, a yard, a field) and the rooms inside a building (a kitchen, a
    library's reading room). Its establishment senses outweigh its other place senses."""
    establishment = other = 0.0
    for sense in lookup_senses(lemma):
        if not _in_subtree(sense.synset, "place"):
            continue
        if _in_subtree(sense.synset, "establishment"):
            establishment += sense.weight
        else:
            other += sense.weight
    return establishment > other


def is_ground(lemma: str) -> bool:
    """Whether a noun's senses are mostly grounds (GROUND_ROOTS: a hill, a terrace, a square, a
    meadow), which are objects that things stand on or in, not places that set the scene."""
    senses = lookup_senses(lemma)
    ground = sum(s.weight for s in senses if _in_subtree(s.synset, "ground"))
    other = sum(s.weight for s in senses if sense_class(s) == PHYSICAL or _in_subtree(s.synset, "place"))
    return ground > 0 and ground >= other - ground


def is_time(lemma: str) -> bool:
    """Whether a noun's readings are mostly times (night, noon, dawn, moment): "at night", "in the
    morning" say when, not where."""
    senses = lookup_senses(lemma)
    total = sum(s.weight for s in senses)
    return total > 0 and sum(s.weight for s in senses if s.lexname == "noun.time") >= 0.5 * total


OCCASION_LEXNAMES = frozenset({"noun.time", "noun.event", "noun.act"})


def is_occasion(lemma: str) -> bool:
    """Whether a noun can name a time or an event ("noon", "the wedding", "the match", "the
    fire"): its time, event and act senses weigh at least PROMINENT of its heaviest sense."""
    return _prominent_in(lemma, OCCASION_LEXNAMES)


CONDITION_LEXNAMES = frozenset({"noun.phenomenon", "noun.state"})


def is_condition(lemma: str) -> bool:
    """Whether a noun can name light or weather one is in ("in the sun", "in the shade", "in the
    rain"): its phenomenon and state senses weigh at least PROMINENT of its heaviest sense."""
    return _prominent_in(lemma, CONDITION_LEXNAMES)


LOOK_LEXNAMES = frozenset({"noun.attribute", "noun.shape"})


def is_look(lemma: str) -> bool:
    """Whether a noun can name how a thing looks ("in the shape of a heart", "in the form of a
    star", "in the style of a castle"): its attribute and shape senses weigh at least PROMINENT of
    its heaviest sense."""
    return _prominent_in(lemma, LOOK_LEXNAMES)


def _prominent_in(lemma: str, lexnames: frozenset[str]) -> bool:
    """Whether a noun's senses filed under `lexnames` weigh at least PROMINENT of its heaviest sense."""
    senses = lookup_senses(lemma)
    top = max((s.weight for s in senses), default=0.0)
    return top > 0 and sum(s.weight for s in senses if s.lexname in lexnames) >= PROMINENT * top


def is_container(lemma: str) -> bool:
    """Whether a noun's main readings are mostly containers (cup, bowl, box, basket, vase, pot).

    The main readings are those of ``readings``: "mug" is the drinking vessel, not the chump
    or the face. Materials do not count, so "glass" is the drinking glass; "car" is not a
    container although WordNet files wheeled vehicles under container.
    """
    main, _fallback = readings(lemma)
    inside = outside = 0.0
    for sense in main:
        if sense.lexname == "noun.substance":
            continue  # a mass noun's material, not the countable thing ("glass" the material)
        if _in_subtree(sense.synset, "container"):
            inside += sense.weight
        else:
            outside += sense.weight
    return inside > outside


def is_clothing(lemma: str) -> bool:
    """Whether a noun's main readings are mostly things people wear (vest, tee-shirt, cap, boots)."""
    main, _fallback = readings(lemma)
    worn = sum(s.weight for s in main if _in_subtree(s.synset, "clothing"))
    return worn > sum(s.weight for s in main) / 2


@functools.cache
def is_wearable(lemma: str) -> bool:
    """Whether a noun can name what a person wears, once the text says they are in it or wear it.

    Weaker than `is_clothing`: a wearable sense counts when it weighs WEARABLE_SHARE of the
    heaviest physical sense, so "cloak" (its garment sense behind the concealing covering) and
    "top" are worn, "ring" (the hoop; the jewel is its eighth sense) is not. A thing named for the
    body part it goes on is worn when the thing can be ("hair band", "headband": a band is also
    a jewel), and a closed compound WordNet lacks reads as its tail ("tracksuit" as a suit)."""
    if _on_body_part(lemma):
        return True
    senses = physical_senses(lemma)
    if not senses:
        tail = _compound_tail(lemma)
        return tail is not None and is_wearable(tail)
    top = senses[0].weight
    return any(_wearable_sense(s) and s.weight >= WEARABLE_SHARE * top for s in senses)


def _wearable_sense(sense: Sense) -> bool:
    return _in_subtree(sense.synset, "wearable")


def _compound_tail(lemma: str) -> str | None:
    """The longest known tail of a closed compound WordNet lacks ("tracksuit" → "suit")."""
    if " " in lemma or "-" in lemma:
        return None
    return next(
        (lemma[k:] for k in range(1, len(lemma) - MIN_COMPOUND_PART + 1) if lookup_senses(lemma[k:])),
        None,
    )


def _on_body_part(lemma: str) -> bool:
    """ "hair band", "headband", "wristband": a body part, then a thing some sense of which is worn."""
    words = lemma.replace("-", " ").split()
    if len(words) == 2:
        pairs = [(words[0], words[1])]
    elif len(words) == 1:
        pairs = [(lemma[:k], lemma[k:]) for k in range(MIN_COMPOUND_PART, len(lemma) - MIN_COMPOUND_PART + 1)]
    else:
        return False
    return any(
        _body_part(body) and any(_wearable_sense(s) for s in physical_senses(thing))
        for body, thing in pairs
        if wordnet().senses(body) and wordnet().senses(thing)
    )


def _body_part(word: str) -> bool:
    main, _ = readings(word)
    return bool(main) and main[0].lexname == "noun.body"


# Drinks and other fluids, filed under food or substance: what a glass is filled with.
LIQUID_ROOTS = (("beverage", "noun.food", 1), ("fluid", "noun.substance", 1))
# WordNet's establishment is "a public or private structure (business or governmental or
# educational) including buildings and equipment": what a place of business is (shops, stores,
# markets, offices), under structure, not under location (regions, tracts) or way (roads).
ESTABLISHMENT_ROOTS = (("establishment", "noun.artifact", 1),)
BUILDING_ROOTS = (("building", "noun.artifact", 1),)  # houses, churches, cathedrals, hotels, palaces
# bricks, planks, concrete, lumber; and masonry, the structure built of stone or brick (brickwork, stonework)
BUILDING_MATERIAL_ROOTS = (("building material", "noun.substance", 1), ("masonry", "noun.artifact", 1))


def is_substance(lemma: str) -> bool:
    """Whether a noun's heaviest reading is a substance or a liquid (water, sand, snow, milk):
    stuff that fills or covers things, not a thing to place ("a glass with water")."""
    main = readings(lemma)[0]
    return bool(main) and (main[0].lexname == "noun.substance" or _in_subtree(main[0].synset, "liquid"))


def is_building_material(lemma: str) -> bool:
    """Whether a noun's heaviest reading is what buildings are built of (brick, plank, concrete,
    lumber): "a house with red bricks" says what the house is made of. Stone is first a rock."""
    main = readings(lemma)[0]
    return bool(main) and _in_subtree(main[0].synset, "building material")


@functools.lru_cache(maxsize=8192)
def is_part_of(part: str, whole: str, every_sense: bool = False, also: tuple[str, ...] = ()) -> bool:
    """Whether WordNet has a reading of `part` as a part or the substance of what `whole` mainly
    means, or of a kind of thing it is ("a tower with three levels": a storey is a part of a
    building; "a mug with a handle", "a car with a window"). `whole`'s main readings and their
    hypernyms count, with the main readings of the nouns in `also` (a kind the catalog files it
    under: a tower is a building); of `part` its main readings, or with `every_sense` all its
    physical senses (a noun the whole picks the sense of: a level of a tower is a storey, not a
    spirit level), and then also what its main readings are kinds of (a mast is a spar, a part of
    a ship). A whole too generic to say what a thing looks like (hypernyms.GENERIC: a whole, an
    object) does not count: every thing has a segment. A closed compound WordNet lacks reads as
    its tail ("glasswindow")."""
    from avdt_compiler.vocab.hypernyms import generic_synsets

    wn = wordnet()
    roots = [s.synset for noun in (whole, *also) for s in readings(noun)[0]]
    wholes = set(roots).union(*(wn.ancestors(r) for r in roots)) - generic_synsets()
    if not lookup_senses(part) and (tail := _compound_tail(part)) is not None:
        part = tail
    main = readings(part)[0]
    synsets = [s.synset for s in (physical_senses(part) if every_sense else main)]
    if every_sense:
        synsets += [h for s in main for h in wn.hypernyms(s.synset)]
    # a part of a part is the whole's too: a headboard is a part of the bedstead, which is the bed's
    holonyms = {h for s in synsets for h in wn.holonyms(s)}
    return bool(holonyms & wholes) or any(h in wholes for p in holonyms for h in wn.holonyms(p))


@functools.lru_cache(maxsize=4096)
def is_kind_of(lemma: str, other: str) -> bool:
    """Whether a reading of `lemma` is a kind of a reading of `other` by WordNet's
    hypernyms ("campfire" of "fire", "armchair" of "chair", "bookshelf" of "shelf"); an
    "ashtray" is no tray, a "ladybird" no bird."""
    if not lookup_senses(lemma):  # a closed compound WordNet lacks reads as its tail ("campfire")
        return _compound_tail(lemma) == other
    wn = wordnet()
    others = {s.synset for s in lookup_senses(other)}
    return bool(others) and any(others & wn.ancestors(s.synset) for s in lookup_senses(lemma))


def is_depiction(lemma: str) -> bool:
    """Whether a noun's main readings, or else all its senses, are mostly things that show something
    (picture, painting, map). All senses count for a noun whose showing sense is not among the
    physical readings: a poster is filed under communication."""

    def mostly(senses) -> bool:
        shows = sum(s.weight for s in senses if _in_subtree(s.synset, "depiction"))
        return shows > sum(s.weight for s in senses) / 2

    return mostly(readings(lemma)[0]) or mostly(wordnet().senses(lemma))


@functools.lru_cache(maxsize=4096)
def is_view(lemma: str) -> bool:
    """Whether a noun mostly names a view, the scenery or a photograph of it rather than a thing in
    it (landscape, scenery, view, panorama, vista, backdrop, snapshot): its view senses (VIEW_ROOTS)
    weigh at least PROMINENT of its heaviest sense and at least as much as its other physical senses
    (a frame is mostly the framework, its film frame a lesser reading; a landscape is mostly the
    scenery, its painting senses lesser ones)."""
    return _mostly_view(lemma, "view")


@functools.lru_cache(maxsize=4096)
def is_scenery(lemma: str) -> bool:
    """Whether a noun mostly names a view as `is_view` does, the scenery itself and not a photograph
    of it (a landscape, a vista, scenery; not a photo or a snapshot, which are things one lists)."""
    return _mostly_view(lemma, "scenery")


def _mostly_view(lemma: str, family: str) -> bool:
    senses = lookup_senses(lemma)
    top = max((s.weight for s in senses), default=0.0)
    view = sum(s.weight for s in senses if _in_subtree(s.synset, family))
    things = sum(s.weight for s in senses if sense_class(s) == PHYSICAL and not _in_subtree(s.synset, family))
    return view > 0 and view >= PROMINENT * top and view >= things


@functools.lru_cache(maxsize=4096)
def bears_writing(lemma: str) -> bool:
    """Whether some reading of a noun is written words, a name or a sign that shows them ("letter",
    "word", "writing", "script", "sign", "logo"): what is set right after it is what it says."""
    return any(_in_subtree(s.synset, "writing") for s in wordnet().senses(lemma))


def sense_class(sense: Sense) -> str:
    """PHYSICAL, ABSTRACT or NEUTRAL for one sense."""
    return _synset_class(sense.synset, sense.lexname)


@functools.cache
def _synset_class(synset: int, lexname: str) -> str:
    if lexname in PHYSICAL_LEXNAMES:
        return PHYSICAL
    wn = wordnet()
    lineage = wn.ancestors(synset)
    if _anchor(wn, CONTAINERFUL) in lineage:
        return NEUTRAL  # "a mugful" only restates the container sense of "mug"
    if lexname == "noun.location" and _in_subtree(synset, "ground"):
        return PHYSICAL  # a square, a meadow, a lawn: WordNet's locations, but ground one stands on
    if lexname in ABSTRACT_LEXNAMES:
        # WordNet files publications under communication but places them below artifact
        # ("dictionary" → reference book → book → publication → … → artifact): a thing you hold.
        return PHYSICAL if _anchor(wn, ARTIFACT) in lineage and lexname != "noun.location" else ABSTRACT
    if lexname == "noun.Tops":
        return _tops_class(synset)
    return NEUTRAL


def physical_senses(lemma: str) -> list[Sense]:
    """The physical senses of a noun, heaviest first (ties keep WordNet's order)."""
    found = [s for s in lookup_senses(lemma) if sense_class(s) == PHYSICAL]
    return sorted(found, key=lambda s: -s.weight)


def readings(lemma: str) -> tuple[list[Sense], list[Sense]]:
    """The physical senses a noun in a scene most likely means, then fallbacks to try after.

    Tagged senses are the evidence: the main ones are those weighing at least PROMINENT of
    the heaviest. Untagged senses carry only WordNet's order, which is weak ("mug": a mugful, a
    chump, a face, then the vessel), so they are ordered by scene likelihood (artifacts first)
    and used only where the noun is the synset's head word (a chump is rarely called a mug);
    as fallbacks after tagged senses, people and body parts are left out too ("lamb" the young
    sheep has a count; the untagged "a sweet innocent person" is a metaphor).
    """
    senses = physical_senses(lemma)
    tagged = [s for s in senses if s.count > 0]
    untagged = sorted((s for s in senses if s.count == 0), key=_scene_order)
    heads = [s for s in untagged if s.head]
    if not tagged:
        return heads or untagged, []
    main = [s for s in tagged if s.weight >= PROMINENT * tagged[0].weight]
    rest = [s for s in tagged if s not in main]
    return main, rest + [s for s in heads if s.lexname not in METAPHOR_LEXNAMES]


def _scene_order(sense: Sense) -> tuple[int, int]:
    return LEXNAME_PREFERENCE.get(sense.lexname, len(LEXNAME_PREFERENCE)), sense.rank


def _class_weights(senses: tuple[Sense, ...]) -> dict[str, float]:
    weights = {PHYSICAL: 0.0, ABSTRACT: 0.0, NEUTRAL: 0.0}
    for sense in senses:
        weights[sense_class(sense)] += sense.weight
    return weights


@functools.cache
def _tops_class(synset: int) -> str:
    """A top synset is physical below "physical entity", except locations and processes
    (which WordNet also files there: "location" is a kind of physical object)."""
    wn = wordnet()
    lineage = wn.ancestors(synset) | {synset}
    if lineage & _anchors(wn, NOT_THINGS):
        return ABSTRACT
    if _anchor(wn, PHYSICAL_ENTITY) in lineage:
        # "object" and "thing" are too generic to be a kind of their own, but they still name
        # something physical ("a thing on the table").
        return PHYSICAL
    return ABSTRACT if _anchor(wn, ABSTRACTION) in lineage else NEUTRAL


def in_subtree(synset: int, family: str) -> bool:
    """Whether synset is in a family of roots (place, ground, container, clothing, …): see _in_subtree."""
    return _in_subtree(synset, family)


@functools.cache
def _in_subtree(synset: int, family: str) -> bool:
    """Whether the nearest root or exclusion of a family at or above synset is a root.

    Breadth-first up the hypernyms; an exclusion met at the same depth as a root wins.
    """
    wn = wordnet()
    roots, excluded = _FAMILIES[family]
    root_ids, excluded_ids = _anchors(wn, roots), _anchors(wn, excluded)
    level, seen = {synset}, {synset}
    while level:
        if level & excluded_ids:
            return False
        if level & root_ids:
            return True
        level = {p for s in level for p in wn.hypernyms(s)} - seen
        seen |= level
    return False


_FAMILIES = {
    "place": (PLACE_ROOTS, PLACE_EXCLUDED),
    "ground": (GROUND_ROOTS, SHORES),
    "container": (CONTAINER_ROOTS, CONTAINER_EXCLUDED),
    "clothing": (CLOTHING_ROOTS, ()),
    "wearable": (WEARABLE_ROOTS, ()),
    "depiction": (DEPICTION_ROOTS, ()),
    "writing": (WRITING_ROOTS, ()),
    "view": (VIEW_ROOTS, ()),
    "scenery": (SCENERY_ROOTS, ()),
    "liquid": (LIQUID_ROOTS, ()),
    "building": (BUILDING_ROOTS, ()),
    "establishment": (ESTABLISHMENT_ROOTS, ()),
    "building material": (BUILDING_MATERIAL_ROOTS, ()),
}


def _anchor(wn: WordNetTable, name: tuple[str, str, int]) -> int:
    return wn.synset_of(*name)


@functools.cache
def _anchors(wn: WordNetTable, names: tuple[tuple[str, str, int], ...]) -> frozenset[int]:
    return frozenset(_anchor(wn, name) for name in names)
