"""English front end: the small curated lexicon (noun classes, adjectives, number and function words).

Everything the front end knows about English words beyond spaCy's tags lives here, behind a
small interface (`is_physical`, `is_place`, `is_part`, `is_container`, `color_of`, `size_of`,
`material_of`, `number_value`, `ordinal_value`), so that the open-vocabulary issue can replace
the noun classes with WordNet without touching the stages. The relation phrases are *not*
here: they live in the relation registry (stdlib_relations/*.py).
"""

from __future__ import annotations

import functools

# ── noun classes ──────────────────────────────────────────────────────────────────────────────

# Which nouns are physical objects, places or containers is WordNet's call (avdt_compiler.vocab:
# lexicographer categories weighted by sense frequency, a table derived from Debian's WordNet 3.0
# and shipped in the package). Only the scene-grammar word classes below stay curated.

# Buildings: a place when something is *in* them ("In the library, a man reads"), an object
# otherwise ("A car stands in front of the garage").
BUILDINGS = frozenset(
    """
    garage shop store restaurant cafe bar library studio school church hotel station museum
    barn shed cabin hut greenhouse gym theater theatre cinema hospital warehouse factory hangar
    stable chapel storehouse depot
""".split()
)

# Bare nouns that, with no determiner, name where someone is by what they do there, not a thing
# to stand by: "a boy is at home", "a girl sits at school", "a man at work" set the scene.
SITUATIONS = frozenset(
    """
    home school work church college university kindergarten hospital sea camp court lunch dinner
    breakfast supper play rest war
""".split()
)

# Parts and regions of a thing ("the left of", "the edge of the desk"): not objects themselves.
PARTS = frozenset(
    """
    left right front back top bottom side middle center centre edge corner rear end surface part
    inside outside interior exterior half foot head tip border rim background foreground distance
""".split()
)

# Components of the thing they come "with" ("a house with a red roof", "a mug with a handle"): a
# part of their holder, not a companion to place beside it. Body parts are WordNet's (noun.body).
# Windows and doors are objects set into what holds them (docs/architecture.md §13), not listed here.
COMPONENTS = frozenset(
    """
    roof column pillar balcony chimney handle wheel drawer lid leg arm collar sleeve
    pocket button zip zipper hood pinnacle spire steeple dome arch porch facade gable tower turret
    wall roofs shutter frame knob spout rim brim sole heel strap buckle stripe pattern trim
""".split()
)


def is_body_part(lemma: str) -> bool:
    """A part of the body ("arm", "lap", "shoulder"): WordNet files every main reading so."""
    return bool(lemma) and _wordnet_is(lemma, ("noun.body",))


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_component(lemma: str) -> bool:
    """A part of what it comes with: a component noun, or a body part ("spread arms", "pigtails")."""
    # the tagger leaves some plurals unlemmatised ("drawers"): their singular is the noun
    head = lemma.split()[-1] if lemma else lemma  # "a straw roof": a roof
    return head in COMPONENTS or singular(head) in COMPONENTS or is_body_part(lemma)


def kind_of(lemma: str):
    """The catalog Kind of a noun the catalog models itself (exact or synonym), else None."""
    return _kind(lemma, modelled=True)


def kind_like(lemma: str):
    """The catalog Kind a noun becomes, also through a hypernym or a compound's head ("school
    desk" is a desk), else None: for what sizes decide."""
    return _kind(lemma)


# Nouns that quantify the noun after "of": "a pair of shoes", "a stack of books"; a measure of a
# mass ("a bar of soap", "a piece of cake", "two slices of bread") is one of it apiece.
QUANTITY_NOUNS = {
    "bar": 1,
    "piece": 1,
    "slice": 1,
    "lump": 1,
    "chunk": 1,
    "pair": 2,
    "couple": 2,
    "trio": 3,
    "dozen": 12,
    "stack": None,
    "pile": None,
    "heap": None,
    "set": None,
    "group": None,
    "row": None,
    "bunch": None,
    "lot": None,
    "lots": None,
    "number": None,
    "handful": None,
    "collection": None,
    "line": None,
    "cluster": None,
    "bundle": None,
    "few": None,
    "circle": None,
}


def _modelled(lemma: str) -> bool:
    """The catalog has a model of this very noun (not one found through a hypernym)."""
    return _kind(lemma, modelled=True) is not None


@functools.lru_cache(maxsize=4096)
def plural_only(noun: str) -> bool:
    """A name written in the plural whose singular names nothing ("trousers", "jeans", "pants",
    "scissors"): one thing, not several."""
    from ..catalog.index import BUILTIN
    from ..vocab.morphy import lemmatize_noun, wordnet_lemma

    if not noun.endswith("s"):
        return False
    # the singular even of a plural WordNet keeps as a noun of its own ("stairs" → stair)
    one = singular_noun(noun) if singular_noun(noun) != noun else singular(noun)
    if noun in BUILTIN.entries:
        return one not in BUILTIN.entries
    # the catalog models the plural name but not its singular: "stairs" (a flight), not three stairs
    from ..catalog import lookup

    if lookup(noun)[1] in ("exact", "synonym") and lookup(one)[1] not in ("exact", "synonym"):
        return True
    # a plural WordNet keeps as its own lemma, whose singular is no noun ("scissors") or one it
    # reads less often ("sunglasses": a sunglass is a burning glass)
    if lemmatize_noun(noun) == noun and (wordnet_lemma(singular(noun)) is None or wordnet_lemma(noun) == noun):
        return True
    # a garment WordNet names in the plural whose singular is no garment: "shorts" (a short is a
    # short circuit or a short film), "briefs"
    return wordnet_lemma(noun) == noun and is_clothing(noun) and not is_clothing(one)


def names_kind(phrase: str) -> bool:
    """A multi-word name of a catalog kind or synonym, as written ("pendant lamp", "rocking chair")."""
    from ..catalog.index import BUILTIN

    return " " in phrase and phrase in BUILTIN.entries


@functools.lru_cache(maxsize=4096)
def is_wordnet_compound(phrase: str) -> bool:
    """A multi-word noun WordNet knows whole ("sleeping bag", "rocking chair")."""
    from ..vocab.morphy import wordnet_lemma

    return " " in phrase and wordnet_lemma(phrase) is not None


# Cached: the answer depends on the lemma alone (the shipped WordNet table and the built-in catalog
# do not change in a process) and the front end asks it for the same few nouns over and over.
@functools.lru_cache(maxsize=8192)
def is_physical(lemma: str) -> bool:
    # A noun the catalog models is an object whatever WordNet's commonest sense ("a sign").
    from ..vocab import is_physical as wordnet_physical

    return bool(lemma) and (_modelled(lemma) or wordnet_physical(lemma))


THING_LEXNAMES = ("noun.artifact", "noun.object", "noun.plant", "noun.animal", "noun.food")


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def has_physical_sense(lemma: str) -> bool:
    """Whether some WordNet reading of a noun is a thing to place (a wrench the tool, a kite the
    toy); a rare person reading of an abstract noun ("hope") is a metaphor, not a thing."""
    from ..vocab.categories import physical_senses

    return bool(lemma) and any(s.lexname in THING_LEXNAMES for s in physical_senses(lemma))


# Cached, like `is_physical`.
@functools.lru_cache(maxsize=8192)
def is_place(lemma: str, named: bool = True) -> bool:
    """A room or a place that sets the scene (`vocab.is_place`; a named place only when `named`)."""
    # WordNet files "fire pit" and "bar" as locations; a noun the catalog models is an object.
    from ..vocab import is_place as wordnet_place

    return bool(lemma) and wordnet_place(lemma, named) and not _modelled(lemma) and not is_part(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_establishment(lemma: str) -> bool:
    """A place whose place reading is an establishment (a shop, a bakery, a pharmacy, a market):
    the scene's setting when one is in or at it, a building in the street otherwise; not a street,
    a park or a garden, which are places whatever their role (docs/architecture.md §6)."""
    from ..vocab import is_place as wordnet_place
    from ..vocab.categories import is_establishment as wordnet_establishment

    return bool(lemma) and wordnet_place(lemma) and wordnet_establishment(lemma)


def is_substance(lemma: str) -> bool:
    """Stuff, not a thing ("with water", "with sand"): WordNet's heaviest reading is a substance or
    a liquid, and the catalog has no model of this very noun (it has paper and glass)."""
    from ..vocab.categories import is_substance as wordnet_substance

    return bool(lemma) and not _modelled(lemma) and wordnet_substance(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_building_material(lemma: str) -> bool:
    """What a building is built of ("bricks", "planks"): WordNet's heaviest reading."""
    from ..vocab.categories import is_building_material as wordnet_building_material

    return bool(lemma) and wordnet_building_material(singular(lemma.split()[-1]))


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_condition(lemma: str) -> bool:
    """Light or weather, not a place to be inside ("in the sun", "in the shade", "in the rain"):
    WordNet reads it so often enough, the catalog has no model of it, and it holds nothing."""
    from ..vocab.categories import is_condition as wordnet_condition

    return bool(lemma) and not _modelled(lemma) and not is_container(lemma) and wordnet_condition(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_look(lemma: str) -> bool:
    """How a thing looks, not a thing ("in the shape of a heart", "in the form of a star"): WordNet
    reads it so often enough, the catalog has no model of it, and it is no light or weather
    ("in the light of the lamp" is `is_condition`'s)."""
    from ..vocab.categories import is_look as wordnet_look

    return bool(lemma) and not _modelled(lemma) and wordnet_look(lemma) and not is_condition(lemma)


# Prepositions that say when as well as where: "before the house" is in front of it, "before
# noon" is a time. The relation phrase is the registry's (in_front_of has "before").
TEMPORAL_PREPOSITIONS = frozenset({"before", "after", "until", "till", "during"})


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_occasion(lemma: str) -> bool:
    """A time or an event one can be before ("the wedding", "the match", "sunrise"): WordNet reads
    it so often enough, and none of the catalog's kinds is called so ("before the fire" is by a fire)."""
    from ..vocab.categories import is_occasion as wordnet_occasion

    return bool(lemma) and not _modelled(lemma) and wordnet_occasion(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_time(lemma: str) -> bool:
    """A time, not a thing ("at night", "at noon"): WordNet's readings are mostly times and none of
    the catalog's kinds is called so."""
    from ..vocab import is_time as wordnet_time

    return bool(lemma) and not _modelled(lemma) and wordnet_time(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_part_of(part: str, whole: str, building: bool = False) -> bool:
    """Whether WordNet reads `part` as a part or the substance of `whole` (a handle of a mug, a
    storey of a building, in any of its senses: the whole picks it, a level of a tower is a
    storey), `building`: `whole` is a building by the catalog (a tower). A noun the catalog
    models is an object of its own ("a computer with a keyboard", which WordNet counts as a part
    of the computer; the catalog's computer is the tower), unless its kind is the whole's (a
    lampshade is the catalog's lamp, a mantelpiece its fireplace)."""
    from ..vocab.categories import is_part_of as wordnet_part_of

    if not part or not whole:
        return False
    if builds_part(whole, part):
        return True  # the catalog's model of the whole has them ("a bookshelf with five shelves")
    own = _kind(part, modelled=True)
    if own is not None and own != _kind(whole):
        return False
    return wordnet_part_of(part, whole, every_sense=own is None, also=("building",) if building else ())


@functools.lru_cache(maxsize=4096)
def builds_part(whole: str, part: str) -> bool:
    """Whether the catalog kind of `whole` builds `part` into its own model: one of its shape
    parameters counts or sizes them ("shelves" of the bookcase, "seats" of a bench), so "a
    bookcase with three shelves" names its shelves, though the catalog has a shelf of its own.
    A yes/no parameter ("books" a bookcase shows) is decoration: the text's books are objects."""
    from ..catalog.index import lookup, spec

    kind, _how = lookup(whole) if whole else (None, "")
    if kind is None or not part:
        return False
    last = part.split()[-1]
    for key, value in spec(kind).params:
        if isinstance(value, bool) or not isinstance(value, int | float) or value <= 0:
            continue
        if key == last or singular_noun(key) == last:
            return True
    return False


@functools.lru_cache(maxsize=4096)
def closed_compound_tail(lemma: str) -> str | None:
    """The known tail of a closed compound that neither WordNet nor the catalog knows
    ("glasswindow" → "window", "tracksuit" → "suit"), else None."""
    from ..vocab.categories import _compound_tail
    from ..vocab.morphy import lookup_senses

    if not lemma or lookup_senses(lemma) or _kind(lemma) is not None:
        return None
    return _compound_tail(lemma)


def is_building(lemma: str) -> bool:
    """Buildings, which are places to be in but objects to stand beside."""
    return bool(lemma) and lemma.split()[-1] in BUILDINGS


@functools.lru_cache(maxsize=4096)
def reads_as_building(lemma: str) -> bool:
    """A building by the list above or by WordNet's main reading ("cathedral", "basilica",
    "palace"): what a name after "of" can be the name of ("the cathedral of Santa Maria")."""
    from ..vocab.categories import in_subtree, readings

    return is_building(lemma) or (bool(lemma) and any(in_subtree(s.synset, "building") for s in readings(lemma)[0]))


def is_part(lemma: str) -> bool:
    """Regions of another thing ("the edge of the desk"), which name no object of their own."""
    return lemma in PARTS


SHALLOW = 0.04  # metres of wall: a tray's rim holds things *on* it, a bowl's wall *in* it


# Cached, like `is_physical`.
@functools.lru_cache(maxsize=8192)
def _kind(lemma: str, modelled: bool = False):
    """The catalog Kind a noun becomes (None for a placeholder or an abstract noun); `modelled`:
    only a kind the catalog has of this very noun (exact or synonym, not through a hypernym)."""
    from ..catalog import lookup
    from ..catalog.index import spec

    kind, how = lookup(lemma) if lemma else (None, "")
    if kind is None or (modelled and how not in ("exact", "synonym")):
        return None
    return spec(kind).kind


# Cached, like `is_physical`.
@functools.lru_cache(maxsize=8192)
def _wordnet_is(lemma: str, lexnames: tuple[str, ...]) -> bool:
    """Whether every main WordNet reading of a noun is filed under one of `lexnames`."""
    from ..vocab.categories import readings

    main = readings(lemma)[0] if lemma else []
    return bool(main) and all(s.lexname in lexnames for s in main)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_container(lemma: str) -> bool:
    """ "with" / "of" on it means `in`. A noun the catalog models answers with its model (open,
    and deeper than a tray's rim); any other noun is WordNet's call (containers, storage)."""
    from ..vocab import is_container as wordnet_container

    if not lemma:
        return False
    k = _kind(lemma, modelled=True)
    if k is not None:
        return k.container and k.dims[2] * (1.0 - k.inner_floor) >= SHALLOW
    return wordnet_container(lemma)


# Words of an `in` phrase that speak of the middle of a top, not of an inside: "in the middle of the bed".
MIDDLE_WORDS = frozenset({"middle", "centre", "center"})
# Words of an `in` phrase that say the thing is within the walls, whatever the model: "inside the toilet".
INTERIOR_WORDS = frozenset({"inside", "within", "into", "enclosed", "contained"})


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def encloses(lemma: str) -> bool:
    """A thing WordNet knows as a container whatever the catalog's model (a fridge, an oven, a
    wardrobe): "in" it is inside, not on its top."""
    from ..vocab import is_container as wordnet_container

    return bool(lemma) and wordnet_container(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def names_species(phrase: str) -> bool:
    """A compound WordNet knows as a plant or an animal ("oak tree", "cherry tree", "silver birch")."""
    from ..vocab.morphy import wordnet_lemma

    lemma = wordnet_lemma(phrase) if " " in phrase else None
    return lemma is not None and _wordnet_is(lemma, ("noun.plant", "noun.animal"))


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_ground_kind(lemma: str) -> bool:
    """A ground the catalog models (a terrace, a meadow, a hill, also through a compound's head):
    it stands on the ground itself, on no one's top."""
    k = _kind(lemma)
    return k is not None and k.ground


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_being(lemma: str) -> bool:
    """A person or an animal (the catalog's kind, else WordNet's main readings)."""
    k = _kind(lemma)
    return k.category in ("person", "animal") if k is not None else _wordnet_is(lemma, ("noun.person", "noun.animal"))


@functools.lru_cache(maxsize=4096)  # cached, like `is_physical`
def is_formation(lemma: str) -> bool:
    """A noun whose first WordNet reading is a formation ("a row", "a line", "a queue") or a shape
    ("a circle", "a semicircle"), not a kind the catalog models: after "in" it says how people or
    things are arranged ("standing in a row"), not a thing they are in."""
    from ..vocab.categories import wordnet

    if not lemma or " " in lemma or _kind(lemma, modelled=True) is not None or is_place(lemma, False):
        return False
    wn = wordnet()
    senses = wn.senses(lemma)
    if not senses:
        return False
    first = max(senses, key=lambda s: s.count) if any(s.count for s in senses) else senses[0]
    if first.lexname == "noun.shape":
        return True
    formation = wn.synset_of("formation", "noun.group", 1)
    return first.lexname == "noun.group" and formation in wn.ancestors(first.synset)


# "a bit shy", "a tad too big": with "a", a degree before an adjective ("a little" is ambiguous:
# "a little red ball" is a small ball)
DEGREE_NOUNS = frozenset({"bit", "tad", "trifle"})


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_person(lemma: str) -> bool:
    k = _kind(lemma)
    return k.category == "person" if k is not None else _wordnet_is(lemma, ("noun.person",))


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_clothing(lemma: str) -> bool:
    """Something people wear: the catalog's clothing, else WordNet's ("a red vest", "a tee-shirt")."""
    from ..vocab.categories import is_clothing as wordnet_clothing

    k = _kind(lemma, modelled=True)
    return k.category == "clothing" if k is not None else bool(lemma) and wordnet_clothing(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def can_wear(lemma: str) -> bool:
    """What a person said to be in it or to wear it wears: clothing, or a noun with a wearable
    reading ("a cloak", "a large cloth", "a hair band", "a tracksuit")."""
    from ..vocab.categories import is_wearable

    return is_clothing(lemma) or (bool(lemma) and is_wearable(lemma))


@functools.lru_cache(maxsize=4096)
def is_artifact_too(lemma: str) -> bool:
    """Whether a noun has a made-thing reading among its physical senses, however minor ("runner",
    "trainer": WordNet's main readings are people): what a wear list can make of it."""
    from ..vocab.categories import physical_senses

    return bool(lemma) and any(s.lexname == "noun.artifact" for s in physical_senses(lemma))


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def shows_things(lemma: str) -> bool:
    """A picture, poster, map or statue: "a painting of a horse" shows the horse (WordNet's call)."""
    from ..vocab.categories import is_depiction

    return bool(lemma) and is_depiction(lemma)


@functools.lru_cache(maxsize=4096)  # cached, like `is_physical`
def is_photograph(lemma: str) -> bool:
    """A noun with a reading that is a photograph ("photo", "picture", "snapshot", "shot"; not a
    painting or a drawing): WordNet's photograph and what is below it."""
    from ..vocab.categories import wordnet

    if not lemma:
        return False
    wn = wordnet()
    photo = wn.synset_of("photograph", "noun.artifact", 1)
    return any(s.synset == photo or photo in wn.ancestors(s.synset) for s in wn.senses(lemma))


@functools.lru_cache(maxsize=4096)  # cached, like `is_physical`
def is_view(lemma: str) -> bool:
    """A view, the scenery or a photograph of it, not a thing in it ("a flat landscape with trees",
    "a view with two houses", "background scenery with stones"): WordNet's call, whatever model
    the catalog has for the noun (its landscape is a painting, the noun's lesser reading)."""
    from ..vocab.categories import is_view as wordnet_view

    return bool(lemma) and wordnet_view(lemma)


@functools.lru_cache(maxsize=4096)  # cached, like `is_physical`
def is_scenery(lemma: str) -> bool:
    """A view that is the scenery itself, not a photograph of it ("a foggy landscape", "a vista";
    a photo is a thing one lists with others: "a photo, a lamp and a clock")."""
    from ..vocab.categories import is_scenery as wordnet_scenery

    return bool(lemma) and wordnet_scenery(lemma)


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def is_worn(lemma: str) -> bool:
    """Headwear: "a girl with a red hat" wears it, on her head (the layout puts `on` things on the
    top of a person's box, which is right for a hat and wrong for a backpack or a shirt)."""
    k = _kind(lemma)
    return k is not None and k.name == "hat"


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def hangs_on_wall(lemma: str) -> bool:
    """A thing hung on a wall, always or when the text says so (a picture, a poster, a clock, a
    mirror, a TV: the catalog's wall-mount and mountable kinds, also through a hypernym or a
    compound's head); a noun the catalog has no kind for, when WordNet reads it as a picture
    ("a map", "a chart", "a drawing")."""
    k = _kind(lemma)
    if k is not None:
        return k.wall_mount or k.mountable
    return shows_things(lemma)


def has_usable_top(lemma: str) -> bool:
    """Whether things stand on this noun's top: a catalog kind with a holding surface (a table, a
    shelf, a tray, a hill; also through a hypernym or a compound's head), not a building, a tree, a
    person, a vehicle or a dam, whose tops hold nothing. An unknown noun is the catalog's
    placeholder box, which has one."""
    k = _kind(lemma)
    return k is None or k.surface


@functools.lru_cache(maxsize=8192)  # cached, like `is_physical`
def holds_on_top(lemma: str) -> bool:
    """A noun the catalog models with a top that holds things but no inside (a table, a bed, an
    armchair, a rug): "in the middle of the table", "in the armchair" put a thing on it. A ground
    keeps the text's `in` ("in the meadow", "in the courtyard"): the layout stands what is in a
    ground on its top (docs/architecture.md §6)."""
    k = _kind(lemma, modelled=True)
    return k is not None and k.surface and not k.container and not k.ground


@functools.lru_cache(maxsize=1)
def _english_words() -> frozenset[str]:
    """Every base form the English model's lemmatizer knows (WordNet's nouns, verbs, adjectives
    and adverbs) and its stop words."""
    from spacy.lang.en.stop_words import STOP_WORDS

    from .spacy_model import load_pipeline

    lookups = load_pipeline().get_pipe("lemmatizer").lookups
    index = lookups.get_table("lemma_index") if "lemma_index" in lookups.tables else {}
    return frozenset(w for pos in index.keys() for w in index[pos]) | frozenset(STOP_WORDS)


@functools.lru_cache(maxsize=1)
def _verb_lemmas() -> frozenset[str]:
    """The base forms the English model's lemmatizer knows as verbs (WordNet's)."""
    from .spacy_model import load_pipeline

    lookups = load_pipeline().get_pipe("lemmatizer").lookups
    index = lookups.get_table("lemma_index") if "lemma_index" in lookups.tables else {}
    return frozenset(index["verb"]) if "verb" in index else frozenset()


def is_verb_lemma(lemma: str) -> bool:
    """Whether English knows `lemma` as the base form of a verb ("bench", "kneel"; not "lamp")."""
    return lemma in _verb_lemmas()


@functools.lru_cache(maxsize=4096)
def participle_stem(word: str) -> str | None:
    """The verb an -ing form is of ("kneeling" → kneel, "squatting" → squat, "smiling" → smile),
    by the regular spelling rules, when the lemmatizer knows that verb; else None."""
    if not word.endswith("ing") or len(word) < 6:
        return None
    stem = word[:-3]
    candidates = [stem, stem + "e"]
    if len(stem) > 2 and stem[-1] == stem[-2]:
        candidates.insert(0, stem[:-1])  # "squatting"
    return next((c for c in candidates if is_verb_lemma(c)), None)


@functools.lru_cache(maxsize=8192)
def is_english_word(lower: str, lemma: str = "") -> bool:
    """Whether English knows a word (lower case), as written or as its lemma: a stop word, a base
    form of the model's lemmatizer or a noun of the shipped WordNet ("higiene", "salud" are not)."""
    from ..vocab.morphy import lookup_senses

    words = _english_words()
    return lower in words or (bool(lemma) and lemma in words) or bool(lookup_senses(lower))


@functools.lru_cache(maxsize=4096)
def is_name_word(lower: str) -> bool:
    """A word (lower case) that names one thing, no kind of thing: no noun WordNet tags in use
    ("sacher", "pietro"), no reading as a thing to place ("bristol", "london"), or a named one
    first ("paris" the city before the plant genus). "bridge", "tower", "duck" are kinds."""
    from ..vocab.morphy import lookup_senses
    from ..vocab.table import wordnet

    senses = lookup_senses(lower)
    if not senses or is_rare_word(lower) or not has_physical_sense(lower):
        return True
    return wordnet().is_instance(senses[0].synset)


@functools.lru_cache(maxsize=4096)
def is_rare_word(lower: str) -> bool:
    """A word with no tagged use as a WordNet noun ("amor", WordNet's god of love; not "bus")."""
    from ..vocab.morphy import lookup_senses

    return not any(s.count for s in lookup_senses(lower))


def bears_writing(lemma: str) -> bool:
    """A noun whose words set after it are what it says ("the letters Dios es amor", "a sign
    Open Daily", "the writing Casa Nueva"): WordNet's writing, symbols, words and signs."""
    from ..vocab.categories import bears_writing as wordnet_writing

    return bool(lemma) and wordnet_writing(lemma)


# ── adjectives ────────────────────────────────────────────────────────────────────────────────

COLORS = frozenset(
    """
    red blue green yellow black white grey gray brown orange pink purple violet beige golden gold
    silver turquoise cyan magenta maroon navy teal olive crimson scarlet ivory cream tan khaki
    lilac lavender indigo amber bronze copper charcoal
""".split()
)
_COLOR_CANON = {"gray": "grey", "gold": "golden"}

_SIZES = {
    "big": "large",
    "large": "large",
    "huge": "large",
    "giant": "large",
    "enormous": "large",
    "massive": "large",
    "gigantic": "large",
    "vast": "large",
    "oversized": "large",
    "great": "large",
    "small": "small",
    "little": "small",
    "tiny": "small",
    "mini": "small",
    "miniature": "small",
    "petite": "small",
    "compact": "small",
    "medium": "medium",
    "tall": "tall",
    "high": "tall",
    "short": "short",
    "low": "short",
    "long": "long",
    "wide": "wide",
    "broad": "wide",
    "narrow": "narrow",
    "thin": "narrow",
}

# Shape words the model may read as compound nouns ("a round table"); not part of the noun.
SHAPES = frozenset(
    {
        "round",
        "square",
        "rectangular",
        "oval",
        "circular",
        "triangular",
        "hexagonal",
        "octagonal",
        "cylindrical",
        "flat",
    }
)

# Adjectives that stand for a noun only with one implied ("the other", "the same").
NOT_HEADS = frozenset(
    {"other", "same", "next", "former", "latter", "left", "right", "whole", "only", "empty", "full", "new", "old"}
)

# Material adjectives, and material nouns when they modify another noun ("a glass vase").
_MATERIALS = {
    "wooden": "wood",
    "wood": "wood",
    "metal": "metal",
    "metallic": "metal",
    "plastic": "plastic",
    "glass": "glass",
    "stone": "stone",
    "marble": "marble",
    "leather": "leather",
    "steel": "steel",
    "iron": "iron",
    "ceramic": "ceramic",
    "porcelain": "porcelain",
    "wicker": "wicker",
    "brass": "brass",
    # a metal's name is its colour too ("a copper pot", "a silver spoon"): `attribute_readings`
    # reads the metal, whose colour comes with it
    "bronze": "bronze",
    "copper": "copper",
    "silver": "silver",
    "gold": "gold",
    "aluminium": "aluminium",
    "aluminum": "aluminium",
    "concrete": "concrete",
    "cardboard": "cardboard",
    "woolen": "wool",
    "woollen": "wool",
    "cotton": "cotton",
    "velvet": "velvet",
    "rubber": "rubber",
    "clay": "clay",
    "bamboo": "bamboo",
    "oak": "oak",
    "pine": "pine",
    "crystal": "crystal",
    "silk": "silk",
}


def describes(word: str) -> bool:
    """A colour, size or material word ("amber", "giant", "wooden"), whatever its tag."""
    return bool(color_of(word) or size_of(word) or material_of(word))


def color_of(word: str) -> str | None:
    """The colour a word names ("grey" for "gray"), a colour with "-ish" too ("bluish",
    "reddish", "purplish": roughly that colour), or None."""
    w = word.lower()
    if w in COLORS:
        return _COLOR_CANON.get(w, w)
    return _ish_colour(w) if w.endswith("ish") else None


def _ish_colour(w: str) -> str | None:
    stem = w[:-3]
    # "reddish" doubles the consonant, "bluish" and "purplish" drop an e (and an l-e)
    for base in (stem, stem + "e", stem[:-1], stem + "le"):
        if base in COLORS:
            return _COLOR_CANON.get(base, base)
    return None


# Words that make a colour darker or lighter ("dark green", "light-blue"); the catalog reads them.
SHADES = frozenset({"dark", "deep", "light", "pale", "bright", "pastel"})


def is_colour_like(word: str) -> bool:
    """A word about colour that names no one colour ("colourful", "multicoloured", "coloured",
    "discoloured"): said, but not a colour attribute avdtc can show."""
    w = word.lower()
    return ("colour" in w or "color" in w) and color_of(w) is None


def attribute_readings(word: str) -> tuple[tuple[str, str], ...]:
    """The (attribute, value) pairs a word can say, colour first, then size, then material; a
    word that names a material and a colour (a metal: "bronze", "copper", "silver") says the
    material first, whose look and colour come with it ("a copper pot" is made of copper)."""
    pairs = tuple(
        (key, value)
        for key, reader in (("color", color_of), ("size", size_of), ("material", material_of))
        if (value := reader(word)) is not None
    )
    if len(pairs) > 1 and pairs[0][0] == "color" and pairs[-1][0] == "material":
        pairs = (pairs[-1], *pairs[:-1])
    return pairs


def size_of(word: str) -> str | None:
    return _SIZES.get(word.lower())


def material_of(word: str) -> str | None:
    return _MATERIALS.get(word.lower())


# ── numbers, ordinals, determiners ────────────────────────────────────────────────────────────

_UNITS = [
    "zero",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
    "thirteen",
    "fourteen",
    "fifteen",
    "sixteen",
    "seventeen",
    "eighteen",
    "nineteen",
]
_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90}
NUMBER_WORDS = {w: i for i, w in enumerate(_UNITS)} | _TENS | {"a": 1, "an": 1, "single": 1}
MULTIPLIERS = {
    "hundred": 100,
    "thousand": 1000,
    "million": 1_000_000,
    "billion": 1_000_000_000,
    "dozen": 12,
    "score": 20,
}

_ORDINALS = {
    "first": 1,
    "second": 2,
    "third": 3,
    "fourth": 4,
    "fifth": 5,
    "sixth": 6,
    "seventh": 7,
    "eighth": 8,
    "ninth": 9,
    "tenth": 10,
    "eleventh": 11,
    "twelfth": 12,
    "last": -1,
}

# Vague plural quantifiers; a bare plural gets DEFAULT_PLURAL too ("Flowers are in the vase").
DEFAULT_PLURAL = 3
VAGUE_QUANTIFIERS = {
    "some": DEFAULT_PLURAL,
    "several": DEFAULT_PLURAL,
    "few": DEFAULT_PLURAL,
    "many": 6,
    "numerous": 6,
    "lots": 6,
    "various": DEFAULT_PLURAL,
}

DEFINITE_DETS = frozenset(
    {"the", "this", "that", "these", "those", "my", "your", "his", "her", "its", "our", "their", "both", "all"}
)
INDEFINITE_DETS = frozenset({"a", "an", "some", "several", "any", "many", "few", "numerous", "various"})
DISTRIBUTIVE_DETS = frozenset({"each", "every"})
NEGATIVE_DETS = frozenset({"no", "neither"})
NEGATIONS = frozenset({"not", "n't", "never", "nowhere", "nor"})
TURNED_AWAY = frozenset({"away"})  # "facing away from": turned the other way
RECIPROCAL = "each other"  # "two sofas face each other", "one another": the pronoun of a reciprocal
PRONOUNS_SINGULAR = frozenset({"it"})
PERSONAL_PRONOUNS = frozenset({"he", "she", "him", "her"})
PRONOUNS_PLURAL = frozenset({"they", "them"})
RELATIVE_PRONOUNS = frozenset({"which", "who", "that"})

# Verbs of position the small model tags as nouns ("in the bowl lie 2 apples").
POSITION_VERBS = frozenset(
    """
    lie lies lay stand stands sit sits rest rests wait waits hang hangs lean leans sleep sleeps
    float floats hover hovers perch perches grow grows stay stays remain remains lurk lurks
    crouch crouches kneel kneels sprawl sprawls loom looms tower towers rise rises park parks
    stretch stretches lounge lounges recline reclines squat squats nestle nestles hide hides
    glow glows shine shines burn burns bloom blooms dangle dangles swing swings sit stand lie
    stick sticks rest rests lean leans swim swims graze grazes play plays run runs flow flows wind winds
""".split()
)

# Spatial prepositions no relation has (yet): their phrase is reported, never dropped silently. The
# one-word phrases of the registered relations are added where it is used (`posi`): such a word the
# phrase matcher left unmarked is no relation there either.
SPATIAL_PREPOSITIONS = frozenset(
    {
        "at",
        "through",
        "across",
        "along",
        "towards",
        "toward",
        "past",
        "from",
        "throughout",
        "alongside",
        "beyond",
        "amid",
        "out",
        "off",  # English words, not relation names (as "outside" below)
        "up",
        "down",
        "onto",
        "into",
        "inside",
        "outside",  # English words, not relation names: reported when no installed relation has them
        "over",
        "near",
        "among",
        "within",
    }
)

# Prepositions of where one goes: "a waiter carrying plates to a table" (the table is not held).
GOAL_PREPOSITIONS = frozenset({"to"})

# Words that make a spatial phrase with "of" / "to" / "from" after them ("out of the box", "parallel
# to the wall"), when no relation has that phrase: reported like the prepositions above.
SPATIAL_HEADS = frozenset(
    {"out", "parallel", "perpendicular", "ahead", "outside", "inside", "clear", "detached"}  # English words
)
SPATIAL_HEAD_LINKS = frozenset({"of", "to", "from"})

# Parts of a thing's top where what stands there is on it: "a cup at the edge of the table".
TOP_EDGES = frozenset({"edge", "corner", "end", "rim", "border", "brink", "lip"})

# Participles before "of" that name a material: "a table made of oak".
MADE_WORDS = frozenset({"made", "built", "carved", "crafted", "cast"})

# Verbs whose subject shows its object: "the painting shows a sunset behind a hill" (what is shown
# is what the relation after it places; a framing subject frames the description, nlp/framing.py).
SHOWING_VERBS = frozenset({"show", "depict", "portray", "picture", "display", "represent", "illustrate", "capture"})
# Verbs that put or keep their object somewhere: a relation after their object places the object,
# not the subject ("a man puts a cup on the table", "a boy carries a bag on his back").
PLACING_VERBS = SHOWING_VERBS | frozenset(
    {"put", "place", "set", "lay", "hang", "lean", "stack", "pile", "arrange", "keep", "store", "hold", "carry"}
    | {"leave", "drop", "throw", "push", "pull", "drag", "park", "plant", "mount", "spread", "feature", "have"}
)

# Verbs of taking a photograph: "a tourist taking a photo of a girl", "snapping a picture": the
# photo is being taken, no object of the scene, and what it is of is there (nlp/framing.py).
PHOTOGRAPHING_VERBS = frozenset({"take", "snap", "shoot"})

# Verbs of eating, drinking and taking: "out of" or "from" after them is what it is done from ("kids
# eating out of bowls", "a girl drinks from a bottle", "takes a cookie out of the jar"), which is
# with the one who does it, not a place the subject is out of.
SOURCE_VERBS = frozenset(
    {"eat", "drink", "sip", "slurp", "gulp", "munch", "nibble", "lap", "dine", "feed", "snack", "spoon"}
    | {"take", "grab", "pick", "scoop", "ladle", "pour", "fetch"}
)

# Verbs of making marks on a surface (or keys): "a teacher is writing on the board", "a woman paints
# on a canvas", "a boy is typing on a keyboard": "on" after them is where the marks go, and the one
# who makes them stands before it, not on it.
WRITING_VERBS = frozenset(
    {"write", "draw", "paint", "sketch", "scribble", "scrawl", "doodle", "chalk", "type", "print", "sign"}
    | {"colour", "color", "trace", "engrave", "carve", "note", "jot", "calculate"}
)

# Verbs whose subject holds their object: "The desk has a monitor (on it)".
HOLDING_VERBS = frozenset({"have", "hold", "contain", "carry", "bear", "house", "feature", "support", "enclose"})
# Of those, the verbs of a person holding a thing in hand, where the person is where the thing is:
# "a girl is holding a balloon beside a bench" (not "have": "two girls have a book on their desk").
HOLDING_IN_HAND = frozenset({"hold", "carry", "bear"})
# Of those, the verbs that say the object is inside the subject, whatever the subject's model.
CONTAINING_VERBS = frozenset({"contain", "enclose"})

# Adjectives and participles between a holder and "with"/"of": "a bowl filled with apples".
FILLING_WORDS = frozenset(
    {
        "full",
        "filled",
        "covered",
        "loaded",
        "stacked",
        "piled",
        "packed",
        "stuffed",
        "topped",
        "decorated",
        "laden",
        "crammed",
        "lined",
        "heaped",
    }
)


# Plurals the model lemmatises wrongly ("leaves" → "leave").
IRREGULAR_PLURALS = {
    "leaves": "leaf",
    "thieves": "thief",
    "scarves": "scarf",
    "wolves": "wolf",
    "calves": "calf",
    "halves": "half",
    "elves": "elf",
    "hooves": "hoof",
    "loaves": "loaf",
    "knives": "knife",
    "wives": "wife",
    "shelves": "shelf",
    "dwarves": "dwarf",
}


def singular(plural: str) -> str:
    """The singular of an English plural noun, by rule: boxes → box, flies → fly, pianos → piano."""
    w = plural.lower()
    if w in IRREGULAR_PLURALS:
        return IRREGULAR_PLURALS[w]
    if w.endswith("ies") and len(w) > 4:
        return w[:-3] + "y"
    if w.endswith(("sses", "xes", "zes", "ches", "shes")):
        return w[:-2]
    if w.endswith("s") and not w.endswith(("ss", "us", "is")):
        return w[:-1]
    return w


@functools.lru_cache(maxsize=4096)
def singular_noun(plural: str) -> str:
    """The singular of a noun written in the plural, the lexicon's first: WordNet's morphy
    ("taxis" → taxi, where the model keeps "taxis", WordNet's word for a movement), a plural
    WordNet keeps as its own noun stays ("clothes", "species"), else the English rules."""
    from ..vocab.morphy import SUPPLETIVE, lemmatize_noun, wordnet_lemma

    w = plural.lower()
    if w in IRREGULAR_PLURALS:
        return IRREGULAR_PLURALS[w]
    if w in SUPPLETIVE:
        return w  # "people" is the noun people write, a lemma of its own (not "person")
    lemma = lemmatize_noun(w)
    if lemma != w and " " not in lemma:
        return lemma
    return w if wordnet_lemma(w) == w else singular(w)


def is_worn_plural(written: str) -> bool:
    """A plural WordNet has as a noun of its own that one wears, whose singular is no such thing:
    "glasses" (spectacles; a glass is drunk from)."""
    one = singular(written)
    return one != written and is_noun_of_its_own(written) and can_wear(written) and not can_wear(one)


def keeps_plural(plural: str) -> bool:
    """A plural the lexicon keeps as a noun of its own ("sunglasses", "clothes", "binoculars")."""
    return singular_noun(plural) == plural.lower()


@functools.lru_cache(maxsize=4096)
def reads_as_plural(word: str) -> bool:
    """Whether WordNet's morphy reads a word as the plural of a commoner noun ("taxis" → taxi,
    "buses" → bus), not as a noun of its own ("bus", "lens", "news", "species")."""
    from ..vocab.morphy import lemmatize_noun, wordnet_lemma

    lemma = lemmatize_noun(word)
    return lemma != word and wordnet_lemma(lemma) == lemma


def is_noun_of_its_own(word: str) -> bool:
    """Whether WordNet has this very word as a noun lemma ("bus", "data"), not only as an
    inflected form of another ("cacti")."""
    from ..vocab.morphy import wordnet_lemma

    return wordnet_lemma(word) == word


def number_value(word: str) -> int | None:
    """The value of a number word or numeral ("three", "12", "1,000"), else None."""
    w = word.lower().replace(",", "")
    if w.isdigit():
        return int(w)
    return NUMBER_WORDS.get(w)


def ordinal_value(word: str) -> int | None:
    """1 for "first" or "1st", ..., -1 for "last"; None for other words."""
    w = word.lower()
    value = _ORDINALS.get(w)
    if value is not None:
        return value
    if len(w) > 2 and w[-2:] in ("st", "nd", "rd", "th") and w[:-2].isdigit():
        return int(w[:-2])
    return None
