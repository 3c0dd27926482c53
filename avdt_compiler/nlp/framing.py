"""English front end: nouns that frame the description instead of naming an object in it.

"Photo of a room with a bed", "interior view of a kitchen", "close-up shot of two cups": the
photo is the picture the text describes, not a thing in the scene; "smiling into the camera",
"posing for the camera": the camera is the viewer. A framing noun frames when it heads the
sentence and "of" follows: the parse's root, "this is a photo of …", or the first noun of the
sentence, whatever its modifiers ("inside photograph of a hall", "backlit photo of a gate") and
whatever verb the parser hangs it on ("photo of a class with kids sitting at desks, others
standing"), unless it is that verb's subject: "a picture of a cat hangs on the wall" is a picture
in the scene, and so is "a picture of a cat on the wall" — what a picture shows is not mounted on
a wall, the picture is. A relation word before the framing noun ("inside photograph") is one of
its modifiers. Framing nouns are dropped with a note, and "X of Y" then reads as Y.

A showing verb frames the same way: "the photo shows two dogs on a sofa", "the painting depicts a
boat under a bridge" describe what is shown as the scene (the dogs are on the sofa), just as "a
photo of two dogs on a sofa" does, when the framing noun opens the sentence and has no relation of
its own. A photo that someone is taking ("a tourist taking a photo of a girl") is no thing of the
scene either (`drop = "taken"`), and what it is of is there. A painting is one of the framing nouns on purpose: a text that opens with what a painting
shows is describing the painting's scene, which is the scene to build. A picture that is itself a
thing of the scene — one with a relation of its own ("the photo on the desk shows two dogs"), or a
depiction that is no framing noun ("a poster shows a horse", a map, a statue) — keeps its object,
and what it shows is depicted, not an object of the scene (like "a poster of a horse").
"""

from __future__ import annotations

from ..ir import ROOM_PARTS
from . import lexicon as lx
from .nounphrase import Item, NounPosi
from .phrases import RelationMark
from .tokens import Word

FRAMES = frozenset(
    {
        "photo",
        "photograph",
        "picture",
        "image",
        "view",
        "scene",
        "shot",
        "snapshot",
        "portrait",
        "panorama",
        "close-up",
        "closeup",
        "depiction",
        "illustration",
        "drawing",
        "painting",
        "rendering",
        "render",
        "sketch",
        "still",
    }
)
VIEWERS = frozenset({"camera", "viewer", "photographer", "lens", "observer", "onlooker"})
# Words before a viewer noun: "into the camera", "at the camera", "for the camera", "towards …"
TO_VIEWER = frozenset({"into", "at", "for", "towards", "toward", "to"})
_INTRO = frozenset({"this", "it", "here", "that"})
_SUBJECTS = frozenset({"nsubj", "nsubjpass"})
_NOUNISH = frozenset({"NOUN", "PROPN", "PRON", "NUM"})


def mark_frames(items: list[Item], words: list[Word]) -> None:
    """Mark framing nouns and the viewer (`drop = "frame"`) among one block's items."""
    modifiers: list[Item] = []
    for k, x in enumerate(items):
        if not isinstance(x, NounPosi) or x.pronoun:
            continue
        head = x.lemma.split()[-1] if x.lemma else ""
        framing = _framing(head, items, k, words)
        if framing and (_frames(items, k, words) or _shown_by_frame(items, k, head)) and not _hung(items, k):
            x.drop = "frame"
            if not any(isinstance(y, NounPosi) for y in items[:k]) and not _nouns_before(words, x.first):
                # "inside photograph", "against-the-light photo": the relation words say what kind of photo
                modifiers += [y for y in items[:k] if isinstance(y, RelationMark)]
        elif head in VIEWERS and k > 0 and _to_viewer(items[k - 1], words):
            x.drop = "frame"
        elif x.drop is None and k > 0 and _taking(items[k - 1]) and lx.is_photograph(head):
            x.drop = "taken"  # "a tourist taking a photo of a girl": the girl is there, no photo
    if modifiers:
        items[:] = [y for y in items if not any(y is m for m in modifiers)]
    _mark_shown(items, words)


def _taking(x: Item) -> bool:
    """A verb of taking a photograph in the active ("taking", "snaps"; not "taken", a photo that is)."""
    return (
        isinstance(x, Word)
        and x.relation is None
        and x.tag.startswith("VB")
        and x.tag != "VBN"
        and x.lemma.lower() in lx.PHOTOGRAPHING_VERBS
    )


def _mark_shown(items: list[Item], words: list[Word]) -> None:
    """ "The photo shows two dogs on a sofa": the framing subject of a showing verb frames; a
    depiction that is a thing of the scene shows what comes after the verb, which is depicted."""
    k = next((n for n, x in enumerate(items) if isinstance(x, NounPosi)), None)
    if k is None or items[k].pronoun or items[k].drop not in (None, "frame"):
        return
    subject = items[k]
    verb = _showing_verb(items, k)
    if verb is None:
        return
    head = subject.lemma.split()[-1] if subject.lemma else ""
    own = any(isinstance(x, RelationMark) for x in items[k + 1 : verb])  # "the photo on the desk shows"
    if head in FRAMES and not own and not _nouns_before(words, subject.first):
        subject.drop = "frame"
        return
    if subject.drop is None and (head in FRAMES or lx.shows_things(subject.lemma)):
        for x in items[verb + 1 :]:
            if isinstance(x, NounPosi) and not x.pronoun and not x.part:
                x.drop = "depicted"


def _showing_verb(items: list[Item], k: int) -> int | None:
    """The index of a showing verb after item k, with only auxiliaries, adverbs and the subject's
    own relation phrases and their nouns between, and a noun after it."""
    for n in range(k + 1, len(items)):
        x = items[n]
        if (
            isinstance(x, Word)
            and x.relation is None
            and x.tag.startswith("VB")
            and x.lemma.lower() in lx.SHOWING_VERBS
        ):
            return n if any(isinstance(y, NounPosi) for y in items[n + 1 :]) else None
        if isinstance(x, Word) and not (x.pos in ("AUX", "ADV", "PART") or x.tag in ("MD", "RB")):
            return None
    return None


def _framing(head: str, items: list[Item], k: int, words: list[Word]) -> bool:
    """Whether noun k is a framing noun by its word and the word after it: a picture or a view
    before "of" ("a photo of a room", "a landscape of rolling hills"); a view, or a framing noun
    that is no picture to hang, before "with" ("a flat landscape with trees", "an exterior shot,
    with grass in the background"), unless what it comes with is a part of it ("a photo with a
    torn corner"): then it is a thing of the scene."""
    link = _link_after(items, k, words)
    if link == "of":
        return head in FRAMES or lx.is_view(head)
    if link == ",":
        # "a snowy landscape, two skiers in the foreground": a view alone in the sentence's first
        # block, what the rest of the sentence shows after it
        return len(items) == 1 and lx.is_scenery(head) and _noun_after(words, items[k].last)
    if link != "with" or not (lx.is_view(head) or (head in FRAMES and not lx.shows_things(head))):
        return False
    held = next((y for y in items[k + 2 :] if isinstance(y, NounPosi)), None)
    return held is None or not (held.drop == "part" or held.part or lx.is_component(held.lemma))


def _link_after(items: list[Item], k: int, words: list[Word]) -> str | None:
    """ "of" or "with" right after noun k, in its block or, when the noun ends its block, after a
    comma that cut the block ("exterior shot, with some grass in the background")."""
    if k + 1 < len(items):
        after = items[k + 1]
        return after.lower if isinstance(after, Word) and after.lower in ("of", "with") else None
    j = items[k].last + 1
    while j < len(words) and words[j].lower in _CUTS:
        j += 1
    if j == items[k].last + 1 or j >= len(words):
        return None
    return "with" if words[j].lower == "with" else ","


_CUTS = frozenset({",", ";", ":", "-", "–", "—"})  # punctuation that cut the block after a noun


def _noun_after(words: list[Word], i: int) -> bool:
    return any(w.pos in ("NOUN", "PROPN") and w.relation is None for w in words[i + 1 :])


def _shown_by_frame(items: list[Item], k: int, head: str) -> bool:
    """ "a view of a landscape with cows": a view right after a framing noun's "of" frames too."""
    return (
        k >= 2
        and lx.is_view(head)
        and isinstance(items[k - 1], Word)
        and items[k - 1].lower == "of"
        and isinstance(items[k - 2], NounPosi)
        and items[k - 2].drop == "frame"
    )


def _frames(items: list[Item], k: int, words: list[Word]) -> bool:
    head = words[items[k].last]
    if head.dep == "ROOT":
        return True
    # "This is a photo of …", "Here is a view of …"
    if head.dep in ("attr", "nsubj") and bool(words) and words[0].lower in _INTRO:
        return True
    # "inside photograph of a hall", "photo of a class with kids sitting …, others standing …"
    return head.dep not in _SUBJECTS and not _nouns_before(words, items[k].first)


def _nouns_before(words: list[Word], i: int) -> bool:
    """Whether a noun or a verb comes before word i of the sentence (the sentence is already
    about something else)."""
    return any(w.pos in _NOUNISH or w.tag.startswith("VB") for w in words[:i] if w.relation is None)


def _hung(items: list[Item], k: int) -> bool:
    """ "a picture of a sunflower on the wall": after "of" and what it shows, a relation to a wall
    (a room part) places the picture, which is then a thing in the scene."""
    if not (k + 4 < len(items) and isinstance(items[k + 2], NounPosi) and isinstance(items[k + 3], RelationMark)):
        return False
    after = items[k + 4]
    return isinstance(after, NounPosi) and (after.part in ROOM_PARTS or after.lemma in ROOM_PARTS)


def _to_viewer(before: Item, words: list[Word]) -> bool:
    if isinstance(before, Word):
        return before.lower in TO_VIEWER
    if isinstance(before, RelationMark):
        if before.first == before.last and words[before.first].lower in TO_VIEWER:
            return True
        # "facing the camera", "looking at the camera", "turned towards the camera": a verb phrase
        # that turns someone to the camera turns them to the viewer ("next to the camera" does not);
        # the phrase matcher retags its words, the fine tag keeps the verb (or its -ing form does,
        # where the small model tagged it as a noun: "a baby pointing at the camera")
        first = words[before.first]
        verb = first.tag.startswith("VB") or (before.last > before.first and first.lower.endswith("ing"))
        return verb and (before.first == before.last or words[before.last].lower in TO_VIEWER)
    return False
