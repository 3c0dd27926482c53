"""English front end: repair the small model's known mis-tags before noun phrases are read (docs/architecture.md §6).

`en_core_web_sm` tags position verbs as nouns when the subject follows the verb or a compound
looks plausible: "in the bowl **lie** 2 apples", "a notebook **lie** on the desk", "a tall lamp
**leans** against the wall". Read as nouns they would glue onto the noun before them ("bowl lie").
A block that has no verb at all but a position-verb word after a noun, followed by what can only
be a noun phrase or a relation phrase, gets that word back as its verb. The opposite trap: "a
trash **can** is behind the mailbox", "a **can** of paint" read as the modal verb; a modal is
followed by a verb in its base form, so a "can" that is not is the noun; and a word after an
article is a noun whatever the model says ("a **bookshelf**" read as a pronoun). "a bungalow
**made** of bricks" with "made" read as the noun and "bungalow" as its adjective is the noun and
its participle; "a steam **locomotive**" read as an adjective after the noun "steam" is the head
of that compound noun; "close" of a lower-case "close-up" opening the text, read as an adverb,
is the first half of the noun WordNet knows. ("left" read as the verb
*leave* in "left to" needs no repair: relation phrases are matched on the text, see `phrases`.)
"""

from __future__ import annotations

import re

from .blocks import Block
from .lexicon import (
    MADE_WORDS,
    MULTIPLIERS,
    POSITION_VERBS,
    color_of,
    has_physical_sense,
    is_being,
    is_verb_lemma,
    is_wordnet_compound,
    kind_like,
    kind_of,
    number_value,
    participle_stem,
    singular_noun,
)
from .tokens import Word

_PHRASE_STARTERS = frozenset({"DET", "NUM", "ADJ", "NOUN", "PROPN", "PRON", "ADV", "ADP"})


_RANGE_WORDS = frozenset({"or", "to", "-", "–", "—"})  # "two or three", "20 to 30", "20-30"
_VAGUE_TAILS = frozenset({"so", "more", "less", "fewer", "odd"})  # "a dozen or so", "ten or more"


def _is_count_word(w: Word) -> bool:
    return (w.pos == "NUM" or number_value(w.lower) is not None or w.lower in MULTIPLIERS) and w.lower not in (
        "a",
        "an",
    )


def mark_approximate_counts(words: list[Word]) -> None:
    """ "twenty or so chairs", "a dozen or more eggs", "20 to 30 people", "3 - 5 apples": the words
    of a count people give roughly are one count of the noun after them, not a coordination of two
    noun phrases ("or" cut the block: "so chairs" lost its number, "dozen" became a noun). The
    first number of a range and the words joining it are marked `approximate` (the noun phrase
    reads the last number, and reports the approximation), and are no cut between blocks."""
    for k in range(len(words) - 2):
        w, joint, nxt = words[k], words[k + 1], words[k + 2]
        if not _is_count_word(w) or joint.relation is not None or nxt.relation is not None:
            continue
        if joint.text == "-" and not w.space_after and not joint.space_after and w.text.isalpha():
            continue  # "twenty-five": one number
        if joint.lower == "or" and nxt.lower in _VAGUE_TAILS:
            marked = (joint, nxt)
        elif joint.lower in _RANGE_WORDS and _is_count_word(nxt) and k + 3 < len(words):
            marked = (w, joint)
        else:
            continue
        after = words[k + 3] if k + 3 < len(words) else None
        if after is None or not (after.is_nounish or after.pos in ("ADJ", "NUM") or _is_count_word(after)):
            continue  # "two or more" said of nothing after it
        for x in marked:
            x.approximate = True
            x.pos, x.tag = "ADJ", "JJ"
        for x in (w, nxt):
            if x.is_nounish and not x.approximate:  # "a dozen or so": the multiplier is no noun here
                x.pos, x.tag = "NUM", "CD"


_TIMES = re.compile(r"[x×](\d{1,6})")


def mark_times(words: list[Word]) -> None:
    """ "a cup x2", "plates x3", "a chair (x4)": a count written after a noun, as lists and
    inventories write it, is that noun's count (`Word.times` on the noun); the "x2" is no noun
    (it glued onto the noun: an unknown "cup x2")."""
    for k, w in enumerate(words):
        m = _TIMES.fullmatch(w.lower)
        if m is None or k == 0:
            continue
        j = k - 1 if words[k - 1].text not in ("(", "[") else k - 2
        if j < 0 or not words[j].is_nounish or words[j].times or _TIMES.fullmatch(words[j].lower):
            continue
        words[j].times = int(m.group(1))
        w.pos, w.tag = "PUNCT", ":"


def fix_modal_nouns(block: Block) -> None:
    """ "a trash can is …": a modal "can" not followed by a base-form verb is a noun."""
    words = block.words
    for n, w in enumerate(words):
        if w.lower == "can" and w.tag == "MD":
            after = next((x for x in words[n + 1 :] if x.pos not in ("ADV", "PART")), None)
            if after is None or after.tag != "VB":
                w.pos, w.tag, w.lemma = "NOUN", "NN", "can"


def repair_tags(block: Block) -> None:
    """Undo the small model's known mis-tags in one block."""
    fix_pronouns_after_articles(block)
    fix_made_of(block)
    fix_modal_nouns(block)
    fix_compound_heads(block)
    fix_hyphened_nouns(block)
    fix_compound_halves_read_as_verbs(block)
    fix_nouns_read_as_verbs(block)
    fix_plural_opening_read_as_verb(block)
    fix_participles_read_as_nouns(block)
    fix_participles_after_things(block)
    fix_participles_between_nouns(block)
    fix_lone_participles(block)
    fix_position_verbs(block)
    fix_measures_before_nouns(block)
    fix_colour_nouns_after_linking_verbs(block)
    fix_irregular_plurals_read_as_adjectives(block)


# Words after which a verb cannot follow: articles, quantifiers, and numbers.
_NOUN_BEFORE = frozenset({"a", "an", "the", "another", "each", "every", "no", "some", "several", "many", "both", "few"})


_ARTICLES = frozenset({"a", "an", "the"})
_ARTICLE_PRONOUNS = frozenset({"one", "ones", "other", "others"})  # "the one", "the others" are pronouns


def fix_pronouns_after_articles(block: Block) -> None:
    """ "a bookshelf stands …" with "bookshelf" read as a pronoun: after an article comes a noun.
    An article itself is never the noun ("the the the", "a an the" in junk text)."""
    words = block.words
    for w in words:
        if w.is_nounish and w.lower in _ARTICLES:
            w.pos, w.tag = "DET", "DT"
    for n in range(1, len(words)):
        w = words[n]
        if (
            w.pos == "PRON"
            and w.relation is None
            and words[n - 1].lower in _ARTICLES
            and w.lower not in _ARTICLE_PRONOUNS
            and w.lower not in _NOUN_BEFORE  # "the the the": a repeated article is no noun
            and w.text.isalpha()
        ):
            w.pos, w.tag = "NOUN", "NN"


def fix_made_of(block: Block) -> None:
    """ "a bungalow made of red bricks" read as the adjective "bungalow" before the noun "made": a
    material participle ("made", "built", "carved" before "of" / "out of") is a verb, and the word
    the model read as its adjective is the noun it describes."""
    words = block.words
    for n in range(1, len(words) - 1):
        w, nxt = words[n], words[n + 1]
        if w.lower not in MADE_WORDS or w.pos not in ("NOUN", "PROPN", "ADJ") or nxt.lower not in ("of", "out"):
            continue
        w.pos, w.tag = "VERB", "VBN"
        before = words[n - 1]
        if before.pos == "ADJ" and before.head == n and before.text.isalpha():
            before.pos, before.tag = "NOUN", "NN"


def fix_compound_heads(block: Block) -> None:
    """ "a steam locomotive with one carriage" with "locomotive" read as an adjective after the
    noun "steam": an adjective that ends a noun phrase right after a noun, when the two are a
    compound noun WordNet knows, is the compound's head ("the floor clean" is no compound)."""
    from ..vocab.morphy import wordnet_lemma

    words = block.words
    for n in range(1, len(words)):
        w, before = words[n], words[n - 1]
        after = words[n + 1] if n + 1 < len(words) else None
        if (
            w.pos == "ADJ"
            and w.relation is None
            and before.pos == "NOUN"
            and w.text.isalpha()
            and (after is None or after.pos not in ("NOUN", "PROPN", "ADJ"))
            and wordnet_lemma(f"{before.lower} {w.lower}") is not None
        ):
            w.pos, w.tag, w.lemma = "NOUN", "NN", w.lower


# What may come before the first half of a compound noun inside its noun phrase (no subject).
_BEFORE_COMPOUND = frozenset({"DET", "NUM", "ADJ", "CCONJ", "PUNCT"})


def fix_compound_halves_read_as_verbs(block: Block) -> None:
    """ "a beach with umbrellas and deck chairs": the first half of a compound noun WordNet knows
    whole, read as a verb in its base form with the compound's head as its object, is part of that
    noun when nothing before it in the block could be the verb's subject (a noun or a pronoun)."""
    words = block.words
    for n in range(len(words) - 1):
        w, head = words[n], words[n + 1]
        if w.pos != "VERB" or w.tag not in ("VB", "VBP") or w.relation is not None or not w.text.isalpha():
            continue
        if head.pos != "NOUN" or head.relation is not None or not head.text.isalpha():
            continue
        if any(x.pos not in _BEFORE_COMPOUND for x in words[:n]):
            continue
        if is_wordnet_compound(f"{w.lower} {head.lemma}"):
            w.pos, w.tag, w.lemma = "NOUN", "NN", w.lower


def fix_hyphened_nouns(block: Block) -> None:
    """ "close-up of a cake", "a pick-up in front of the barn": the first half of a hyphened noun
    WordNet knows as one, read as an adverb, a particle or a verb ("close" opening the sentence),
    is part of that noun, not a word before it (the noun would be "up")."""
    from ..vocab.morphy import wordnet_lemma

    words = block.words
    for n in range(1, len(words) - 1):
        before, hyphen, head = words[n - 1], words[n], words[n + 1]
        if (
            hyphen.text == "-"
            and not before.space_after
            and not hyphen.space_after
            and before.pos in ("ADV", "ADP", "PART", "VERB", "ADJ")
            and before.relation is None
            and head.pos in ("NOUN", "PROPN")
            and before.text.isalpha()
            and wordnet_lemma(f"{before.lower}-{head.lower}") is not None
        ):
            before.pos, before.tag, before.lemma = "NOUN", "NN", before.lower


def fix_nouns_read_as_verbs(block: Block) -> None:
    """ "two rakes lie", "three stands are", "a saw": after an article or a number comes a noun; so
    does it after its own adjective ("blankets and woven bags hanging on a rope" with "bags" read as
    a verb that "woven" modifies: a verb has no adjective of its own)."""
    words = block.words
    for n in range(1, len(words)):
        w, before = words[n], words[n - 1]
        described = before.dep == "amod" and before.head == w.i and w.tag in ("VBZ", "VBP") and w.text.isalpha()
        if (
            w.relation is None
            and w.pos == "VERB"
            and w.tag in ("VBZ", "VBP", "VB", "VBD")
            and (before.pos == "NUM" or before.lower in _NOUN_BEFORE or described)
        ):
            plural = w.lower.endswith("s") and (
                before.pos == "NUM" or before.lower in ("some", "several", "many", "both", "few") or described
            )
            w.pos, w.tag = "NOUN", "NNS" if plural else "NN"
            w.lemma = singular_noun(w.lower) if plural else w.lower
        elif (
            w.relation is None
            and w.tag == "VBG"
            and (before.pos == "NUM" or before.lower in _NOUN_BEFORE)
            and n + 1 < len(words)
            and words[n + 1].is_nounish
        ):
            # "two rocking chairs", "a sleeping dog": an -ing word between a number or an article
            # and a noun describes the noun (the model made "rocking" the verb and lost the count)
            w.pos, w.tag = "ADJ", "JJ"
        elif (
            w.relation is None
            and w.tag == "VBG"
            and before.tag == "NN"
            and before.dep == "compound"
            and kind_of(w.lower)
        ):
            # "an 18 story building with …": the parser's compound before an -ing word the catalog
            # models as a thing (a building, a painting) makes it that thing, the compound's head
            w.pos, w.tag, w.lemma = "NOUN", "NN", w.lower


def fix_plural_opening_read_as_verb(block: Block) -> None:
    """ "streetlamps at the gate", "benches under the trees": a sentence's first word read as a
    verb in -s right before a relation phrase has no subject, so it is a plural noun when its
    singular names a thing or English knows no such verb (a position verb stays: "Stands …")."""
    words = block.words
    if len(words) < 2 or words[0].i != 0:
        return
    w = words[0]
    if not (
        w.pos == "VERB"
        and w.tag == "VBZ"
        and w.relation is None
        and w.text.isalpha()
        and w.lower.endswith("s")
        and w.lower not in POSITION_VERBS
        and words[1].phrase_start
    ):
        return
    one = singular_noun(w.lower)
    if has_physical_sense(one) or not (is_verb_lemma(w.lemma) or is_verb_lemma(one)):
        w.pos, w.tag, w.lemma = "NOUN", "NNS", one


def fix_participles_read_as_nouns(block: Block) -> None:
    """ "the volunteer kneeing in front of him", "a girl smiling at the dog", "a cyclist riding past
    a house" with the -ing word read as a noun (a compound with the person, whose head it would
    be): an -ing word right after a person or an animal is what they do, when it names no thing
    and is a verb's form or no noun English knows ("kneeing", misspelt); "a boy painting on the
    wall" keeps its painting."""
    from ..vocab.morphy import lookup_senses

    words = block.words
    for n in range(1, len(words)):
        w, before = words[n], words[n - 1]
        if not (
            _ing_noun(w)
            # the person may be read as an adjective of the -ing word too ("a cyclist riding")
            and (before.pos == "NOUN" or (before.pos == "ADJ" and before.text.isalpha()))
            and before.relation is None
            and is_being(before.lemma.lower())
            and not has_physical_sense(w.lower)
        ):
            continue
        stem = participle_stem(w.lower)
        if stem is not None or not lookup_senses(w.lower):
            w.pos, w.tag, w.lemma = "VERB", "VBG", stem or w.lower
            if before.pos == "ADJ":
                before.pos, before.tag, before.lemma = "NOUN", "NN", before.lower


def _ing_noun(w: Word) -> bool:
    """A word in -ing the model read as a singular noun and no relation phrase took."""
    return w.pos == "NOUN" and w.tag == "NN" and w.relation is None and w.text.isalpha() and w.lower.endswith("ing")


def _ing_after_a_thing(w: Word, before: Word) -> bool:
    """An -ing word read as a noun right after a noun of no person or animal, with which the model
    made it one compound ("bicycle riding", "table playing")."""
    return (
        _ing_noun(w)
        and before.pos == "NOUN"
        and before.relation is None
        and before.text.isalpha()
        and not is_being(before.lemma.lower())
    )


# WordNet's readings of a noun that is only the doing of a verb ("riding", "sitting"), no thing
_VERBAL_NOUN_LEXNAMES = frozenset({"noun.act", "noun.event", "noun.process", "noun.state"})


def fix_participles_after_things(block: Block) -> None:
    """ "a man on a bicycle riding past the houses", "a scarf hanging on the hook" with the -ing
    word read as the head of a compound with the thing before it ("bicycle riding"): an -ing word
    that ends the noun phrase before a preposition, names no thing the catalog models, makes no
    compound WordNet knows with that noun, and is a verb's form whose noun readings are only the
    doing of it (or a position verb's: "hanging") is the verb; "a wall hanging above the sofa", "a
    summer evening in the park" and "a brick building behind the church" keep their nouns."""
    from ..vocab.morphy import lookup_senses, wordnet_lemma

    words = block.words
    for n in range(1, len(words) - 1):
        w, before, after = words[n], words[n - 1], words[n + 1]
        if not (_ing_after_a_thing(w, before) and (after.phrase_start or after.pos == "ADP")):
            continue
        stem = participle_stem(w.lower)
        if stem is None or kind_of(w.lower) is not None or wordnet_lemma(f"{before.lower} {w.lower}") is not None:
            continue
        verbal = all(sense.lexname in _VERBAL_NOUN_LEXNAMES for sense in lookup_senses(w.lower))
        if verbal or stem in POSITION_VERBS:
            w.pos, w.tag, w.lemma = "VERB", "VBG", stem


def fix_participles_between_nouns(block: Block) -> None:
    """ "two men sitting at a table playing cards", "kids at their desks reading books" with the
    -ing word read inside one compound ("table playing cards"): an -ing word between the landmark
    of a relation phrase and a noun is what the people named before the phrase do, when it is a
    verb's form, names no thing the catalog models and makes no compound WordNet knows with the
    landmark, which is a thing the catalog models ("a kitchen washing machine": a place names
    what the machine is for; "a girl at a dining table" has no noun before the -ing word)."""
    from ..vocab.morphy import wordnet_lemma

    words = block.words
    for n in range(1, len(words) - 1):
        w, before, after = words[n], words[n - 1], words[n + 1]
        if not (_ing_after_a_thing(w, before) and after.pos == "NOUN"):
            continue
        stem = participle_stem(w.lower)
        if stem is None or not is_verb_lemma(stem) or kind_of(w.lower) is not None:
            continue
        if wordnet_lemma(f"{before.lower} {w.lower}") is not None or kind_of(before.lemma.lower()) is None:
            continue  # a place before it ("a kitchen washing machine") names what the thing is for
        k = n - 1  # back to the relation phrase the landmark's noun phrase follows
        while k >= 0 and words[k].relation is None and words[k].pos in ("NOUN", "PROPN", "ADJ", "DET", "NUM"):
            k -= 1
        if k < 0 or words[k].relation is None:
            continue
        if any(x.pos == "NOUN" and x.relation is None and is_being(x.lemma.lower()) for x in words[:k]):
            w.pos, w.tag, w.lemma = "VERB", "VBG", stem


def fix_lone_participles(block: Block) -> None:
    """ "an old woman sitting on a chair in front of her hut, knitting", "…, sewing": an -ing word
    that is a whole block after a comma (with adverbs at most: "still knitting"), read as a bare
    noun, is what the one before does when it is a verb's form and no thing the catalog has ("…,
    a painting", "…, bedding" stay things; so does a word after "and": "chairs and seating")."""
    words = [w for w in block.words if w.pos != "ADV"]
    if len(words) != 1 or block.after_and or block.words[0].i == 0:
        return
    w = words[0]
    if not _ing_noun(w):
        return
    stem = participle_stem(w.lower)
    if stem is not None and is_verb_lemma(stem) and kind_like(w.lower) is None:
        w.pos, w.tag, w.lemma = "VERB", "VBG", stem


MEASURE_UNITS = frozenset({"m", "metre", "metres", "meter", "meters", "cm", "foot", "feet", "ft", "inch", "inches"})
DIMENSION_WORDS = frozenset({"high", "tall", "long", "wide", "deep", "thick"})


def fix_measures_before_nouns(block: Block) -> None:
    """ "in front of a two metre high wall", "a 2 m tall wardrobe": a number, a unit and a
    dimension adjective before a noun say how big the thing is; the unit is no noun of its own (it
    was the landmark, "metre", left out, and the wall lost the relation). The unit and the number
    become modifiers (`nounphrase` reads no count from them)."""
    words = block.words
    for k in range(len(words) - 3):
        number, unit, dim, nxt = words[k], words[k + 1], words[k + 2], words[k + 3]
        if nxt.text == "," and k + 4 < len(words):
            nxt = words[k + 4]  # "an about one metre high, red brick wall"
        if (
            (number.pos == "NUM" or number_value(number.lower) is not None)
            and unit.lower in MEASURE_UNITS
            and dim.lower in DIMENSION_WORDS
            and nxt.pos in ("NOUN", "PROPN", "ADJ")
        ):
            number.pos, number.tag = "ADJ", "JJ"
            unit.pos, unit.tag = "ADJ", "JJ"
            number.measure = unit.measure = True


def fix_position_verbs(block: Block) -> None:
    """Retag a position verb the model read as a noun, when the block has no verb otherwise."""
    if block.has_verb:
        return
    words = block.words
    for n, w in enumerate(words):
        if n > 0 and _is_misread_verb(words, n, block.after_and):
            w.pos = "VERB"
            w.tag = "VBZ" if w.lower.endswith("s") else "VBP"
            return


def _is_misread_verb(words: list[Word], n: int, after_and: bool = False) -> bool:
    w, before = words[n], words[n - 1]
    if w.pos != "NOUN" or w.lower not in POSITION_VERBS:
        return False
    # it must follow a noun phrase; "the aquarium" may itself be read as an adjective
    # (a word the catalog models: "a small tower with pinnacles" has a real adjective and a noun)
    misread_noun = before.pos == "ADJ" and n > 1 and words[n - 2].pos == "DET" and kind_of(before.lower) is not None
    if not (before.is_nounish or before.pos == "PRON" or misread_noun):
        return False
    if counted_compound(words, n) or _modelled_compound_head(words, n) or (not after_and and _disagrees(words, n)):
        return False
    if n + 1 == len(words):
        # "A lamp leans." is a sentence; "On the music stand" (a fronted supporter) is not
        return not any(x.relation for x in words[:n])
    after = words[n + 1]
    return after.relation is not None or after.pos in _PHRASE_STARTERS


def _modelled_compound_head(words: list[Word], n: int) -> bool:
    """ "a church tower behind the trees": the parser's compound of a singular noun and the bare
    form of a word the catalog models as a thing is that thing; as a verb after a singular
    subject it would end in -s ("the church towers over the square")."""
    w, before = words[n], words[n - 1]
    return (
        before.tag == "NN" and before.dep == "compound" and not w.lower.endswith("s") and kind_of(w.lower) is not None
    )


def counted_compound(words: list[Word], n: int) -> bool:
    """ "two bell towers", "two light brown church towers with pinnacles": a number above one before
    a singular noun needs a plural noun after it, which "towers" is; as a verb it would need a plural
    subject ("two bells tower"). A relation phrase after the word makes it a verb after all: "the
    number 9 bus waits beside the kiosk"."""
    before = words[n - 1]
    if n < 2 or before.tag != "NN" or not words[n].lower.endswith("s"):
        return False
    if n + 1 < len(words) and words[n + 1].relation is not None:
        return False
    k = n - 2
    while k >= 0 and words[k].pos in ("ADJ", "NOUN") and words[k].tag != "NNS":
        k -= 1  # the words of the noun phrase between the number and the noun
    count = number_value(words[k].lower) if k >= 0 and words[k].pos == "NUM" else None
    return count is not None and count > 1


_NOUN_PHRASE_STARTERS = frozenset({"DET", "NUM", "ADJ", "NOUN", "PROPN", "PRON"})
_PLURAL_DETS = frozenset({"these", "those", "many", "several", "some", "few", "both", "all", "most", "other"})


def _disagrees(words: list[Word], n: int) -> bool:
    """ "a slender tower with a clock": after a singular noun a present-tense verb ends in -s ("a lamp
    leans"); the bare form is a verb only when its subject follows ("in the bowl lie 2 apples") or
    is more than one noun (a block after "and": "a pen and a notebook lie on the desk")."""
    w, before = words[n], words[n - 1]
    if before.tag != "NN" or w.lower.endswith("s"):
        return False
    if any((x.pos == "NUM" and (number_value(x.lower) or 2) > 1) or x.lower in _PLURAL_DETS for x in words[:n]):
        return False  # "two sheep graze in the meadow": a plural the noun's form does not show
    # a relation phrase after it keeps the verb, which careless English also writes bare ("a dog
    # lie under the table")
    after = words[n + 1] if n + 1 < len(words) else None
    return after is not None and after.relation is None and after.pos not in _NOUN_PHRASE_STARTERS


# Verbs after which a bare colour word says the subject's colour: the linking verbs and the verbs
# of colouring ("the cabinet is painted cream", "the chair is navy", "the door turned olive green").
_COLOURING_VERBS = frozenset("be paint colour color dye stain tint seem look appear turn become remain".split())


def fix_colour_nouns_after_linking_verbs(block: Block) -> None:
    """ "the cabinet is painted cream", "the chair is navy": a colour word the model read as a noun
    (cream, navy, ivory, olive) after a linking or colouring verb, with no article or number and
    no noun after it, is the subject's colour, as "red" is; a noun before it in the same run is
    its shade ("sky blue"). Read as a noun it made an object 'cream' or was dropped."""
    words = block.words
    for n, w in enumerate(words):
        if not (w.is_nounish and w.tag == "NN" and color_of(w.lower) is not None):
            continue
        if n + 1 < len(words) and words[n + 1].is_nounish:
            continue  # "is cream cheese", "painted olive green doors"
        k = n - 1
        while k >= 0 and words[k].pos in ("NOUN", "ADJ", "ADV", "CCONJ", "PUNCT") and words[k].relation is None:
            k -= 1  # "olive green", "light and dark blue", "sky blue"
        if k < 0 or not (words[k].is_verbish and words[k].lemma.lower() in _COLOURING_VERBS):
            continue
        for x in words[k + 1 : n + 1]:
            if x.is_nounish:
                x.pos, x.tag = "ADJ", "JJ"


def fix_irregular_plurals_read_as_adjectives(block: Block) -> None:
    """ "a pond with geese around it", "two mice": an irregular plural WordNet lists as a noun's
    ("geese" → goose) read as an adjective with no noun after it to describe is that noun."""
    from ..vocab.table import wordnet

    words = block.words
    for n, w in enumerate(words):
        if w.pos != "ADJ" or w.relation is not None or not w.text.isalpha():
            continue
        after = words[n + 1] if n + 1 < len(words) else None
        if after is not None and after.pos in ("NOUN", "PROPN", "ADJ", "NUM"):
            continue  # it describes what follows
        base = wordnet().exceptions(w.lower)
        if base and base[0] != w.lower:
            w.pos, w.tag, w.lemma = "NOUN", "NNS", base[0]
