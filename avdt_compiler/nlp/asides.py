"""English front end: an aside in brackets or between dashes right after a noun says more about that noun.

People put a description of a thing, or a second word for it, in brackets or dashes right after
it: "a lamp (tall)", "a rug [red]", "a lamp (a tall one)", "a table — a big oak one — stands …",
"a fruit (an orange?) lies …". The brackets and dashes cut blocks (`blocks`), so the aside was read
as a noun phrase of its own: a second lamp, an object "red" or "oak" (the cup "on it" then went on
the oak), or its words were lost without a word ("tall"). Here an aside that is enclosed (its
closing bracket or second dash follows it, a question or exclamation mark before it allowed) and
that comes right after a noun phrase is folded into that noun phrase:

* colour, size and material words (with "a", "one", "very" …) become its attributes, where it
  has none of that kind yet;
* another noun is another word for the same thing: the noun the catalog models is kept (the
  aside's when only the aside's is: "a fruit (an orange?)" is an orange), with a note saying so.

An aside with a relation ("a lamp (on the left)") or a verb is a clause of its own and stays as it is.
"""

from __future__ import annotations

from ..diagnostics import Sink
from . import lexicon as lx
from .block_meaning import Fact
from .blocks import Block
from .nounphrase import NounPosi
from .tokens import Word, span_of

OPENERS = {"(": ")", "[": "]", "{": "}", "—": "—", "–": "–", "--": "--"}
_TRAILING = frozenset({"?", "!", "?!", "!?", "..."})
_FILLERS = frozenset({"a", "an", "one", "very", "quite", "rather", "really", "fairly", "pretty", "so", "and", ","})


def fold_asides(words: list[Word], blocks: list[tuple[Block, Fact]], sink: Sink) -> list[Fact]:
    """The facts of the blocks of one sentence, an enclosed aside folded into the noun phrase
    right before it (its fact left out)."""
    out: list[tuple[Block, Fact]] = []
    for block, fact in blocks:
        antecedent = _antecedent(words, block, out)
        if antecedent is None or fact.relations or block.has_verb or not _fold(antecedent, block, fact, sink):
            out.append((block, fact))
    return [fact for _, fact in out]


def _antecedent(words: list[Word], block: Block, before: list[tuple[Block, Fact]]) -> NounPosi | None:
    """The noun phrase that ends right before the opening mark of this block, when the block is an
    enclosed aside."""
    first, last = block.words[0].i, block.words[-1].i
    if first == 0 or not before:
        return None
    closer = OPENERS.get(words[first - 1].text)
    after = last + 1
    while after < len(words) and words[after].text in _TRAILING:
        after += 1
    if closer is None or after >= len(words) or words[after].text != closer:
        return None
    prev = before[-1][1]
    nps = prev.dependents + prev.standalone + [s for r in prev.relations for s in r.supporters]
    found = [np for np in nps if np.last == first - 2]
    if len(found) != 1 or found[0].drop is not None or found[0].pronoun or found[0].part or not found[0].lemma:
        return None
    return found[0]


def _fold(antecedent: NounPosi, block: Block, fact: Fact, sink: Sink) -> bool:
    """Fold the aside into `antecedent`; False when it is no aside of it (left as it is)."""
    said = [w for w in block.words if w.pos != "PUNCT" and w.lower not in _FILLERS and w.lower not in lx.DEFINITE_DETS]
    content = [w for w in block.words if w.pos != "PUNCT"]
    if not content:
        return False  # "(*)", "(x4)": signs only, nothing to fold
    # "(an orange)" names a thing, "(a tall one)" or "(orange)" describes one
    named = content[-1].lower != "one" and any(w.lower in ("a", "an") for w in content)
    if said and not named and all(lx.describes(w.text) for w in said):  # "(tall)", "— a big oak one —"
        for w in said:
            for key, value in lx.attribute_readings(w.text):
                antecedent.attrs.setdefault(key, value)
                break
        return True
    nps = [np for np in fact.dependents + fact.standalone if not np.pronoun]
    if len(nps) != 1 or len(fact.dependents + fact.standalone) != 1 or nps[0].drop is not None or nps[0].elided:
        return False
    other = nps[0]
    if other.quantity != antecedent.quantity and other.count is not None:
        return False  # "a set (four chairs)": a count of its own
    keep_other = lx.kind_of(other.lemma) is not None and lx.kind_of(antecedent.lemma) is None
    kept = other if keep_other else antecedent
    sink.note(
        f"'{other.lemma}' in the aside is read as another word for '{antecedent.lemma}': one object, "
        f"'{kept.lemma}'" + (" (the word avdtc has a model for)" if keep_other else ""),
        span_of(block.words),
        code="nlp-aside",
    )
    if keep_other:
        antecedent.lemma = other.lemma
    for key, value in other.attrs.items():
        antecedent.attrs.setdefault(key, value)
    return True
