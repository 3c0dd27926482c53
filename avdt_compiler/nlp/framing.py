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
"""

from __future__ import annotations

from ..ir import ROOM_PARTS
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
        if head in FRAMES and _frames(items, k, words) and not _hung(items, k):
            x.drop = "frame"
            if not any(isinstance(y, NounPosi) for y in items[:k]) and not _nouns_before(words, x.first):
                # "inside photograph", "against-the-light photo": the relation words say what kind of photo
                modifiers += [y for y in items[:k] if isinstance(y, RelationMark)]
        elif head in VIEWERS and k > 0 and _to_viewer(items[k - 1], words):
            x.drop = "frame"
    if modifiers:
        items[:] = [y for y in items if not any(y is m for m in modifiers)]


def _frames(items: list[Item], k: int, words: list[Word]) -> bool:
    if not (k + 1 < len(items) and isinstance(items[k + 1], Word) and items[k + 1].lower == "of"):
        return False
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
        # the phrase matcher retags its words, the fine tag keeps the verb
        verb = words[before.first].tag.startswith("VB")
        return verb and (before.first == before.last or words[before.last].lower in TO_VIEWER)
    return False
