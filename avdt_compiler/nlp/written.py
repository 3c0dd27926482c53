"""English front end: written text, names and foreign words, which are no nouns of the scene.

People describe what is written where: "the letters Dios es amor between the clock and the
board", "a sign with the words Open Daily", "the writing Casa Nueva above the blackboard", "a cap
with the script NY", and they name things: "the dog Rex". The parser reads the words set after
the noun as more nouns (compounds, appositions, a foreign word as X or even as a verb), so they
would become objects ("amor between clock board", "letters dios"). Here they are found before
the noun phrases are read, sentence by sentence, and each word gets its `Writing`:

* after a noun that bears writing (WordNet's writing, symbols, words and signs: `bears_writing`),
  the words that are not plain English (capitalised inside the sentence, foreign by the tagger,
  unknown to the lexicon, function words of another language, numerals, a quotation), and the
  lower-case nouns between them, are what the noun says (kind "text");
* after any other common noun, capitalised words are its name (kind "name");
* elsewhere, two or more words that are no English (a foreign function word or a foreign tag among
  them) are foreign words where a noun would be (kind "foreign"): after writing earlier in the
  sentence they are more of it ("…, and higiene es salud on the side wall": more letters),
  else they are left out with a warning (`coordination`), never a silent object.

The noun phrase reader (`nounphrase`) skips the words of a text or a name and keeps the noun that
says it, which is then a thing of the scene (lettering on a wall is); avdtc does not model the
text itself, so the text is reported in a note (docs/architecture.md §6).
"""

from __future__ import annotations

from ..diagnostics import Sink
from . import lexicon as lx
from .holding import is_building_kind
from .language import is_foreign_function_word
from .tokens import Word, Writing, make_span

QUOTES = frozenset({'"', "“", "”", "'", "‘", "’", "«", "»"})
BRIDGES = frozenset({"-", "&", "'", "’"})  # inside a name: "Casa Parroquial - Amor de Dios"
_NOT_IN_TEXT = frozenset({"VERB", "AUX", "ADP", "CCONJ", "SCONJ", "DET", "PRON", "PART", "PUNCT"})
MAX_NAME_GLUE = 2  # "Cruz del Sur", "Puerto de la Cruz"
MAX_GLUE_LETTERS = 3
SAY_VERBS = frozenset({"say", "read"})  # "a sign saying …", "a banner that reads …"
MIN_FOREIGN = 2  # a single unknown word is an unknown noun (placed as a box, with a warning)
MIN_UNMARKED = 3  # foreign words without a foreign function word or tag among them


def mark_writing(words: list[Word], foreign: bool = True) -> list[Writing]:
    """The writings of one sentence; each of their words (and each owner) gets `Word.writing`.
    Without `foreign` (a sentence that is not English, read as English), no foreign runs."""
    found: list[Writing] = []
    k = 0
    while k < len(words):
        w = words[k]
        writing = _after_owner(words, k) or _name_tail(words, k) or (_foreign_run(words, k, found) if foreign else None)
        if writing is None:
            k += 1
            continue
        found.append(writing)
        for x in words[writing.first : writing.last + 1]:
            x.writing = writing
        if writing.owner is not None:
            w.writing = writing
        k = writing.last + 1
    return found


def report_writing(writings: list[Writing], words: list[Word], sink: Sink) -> None:
    """A note for each text and name (avdtc does not model them); foreign words left out are
    warned about where their noun phrase is dropped (`coordination`)."""
    for wr in writings:
        first = wr.first + (_saying(words, wr.first) if wr.owner is not None else 0)  # the text, not "saying"
        first += 1 if wr.kind == "name" and words[first].lower == "of" else 0  # the name, not its "of"
        span = make_span(words[first].start, words[wr.last].end)
        if wr.kind == "text":
            noun = words[wr.owner].lower
            say = "say" if words[wr.owner].tag in ("NNS", "NNPS") else "says"
            sink.note(
                f"'{wr.text}' is what the {noun} {say}: written text, not an object; avdtc does not model text, "
                "it is left out",
                span,
                code="nlp-text",
            )
        elif wr.kind == "name" and words[wr.owner].text[:1].isupper() and wr.text.split()[0] == words[wr.owner].text:
            head = words[wr.owner].text
            sink.note(
                f"'{wr.text}' is one name: the words after '{head}' are no object of their own; they are left out",
                span,
                code="nlp-name",
            )
        elif wr.kind == "name":
            noun = words[wr.owner].lower
            sink.note(f"'{wr.text}' is the name of the {noun}, not an object; it is left out", span, code="nlp-name")
        elif wr.again:
            sink.note(
                f"'{wr.text}' is not English: more writing, like the text of the {wr.again} before it; read "
                f"as '{wr.again}', the text left out",
                span,
                code="nlp-text",
            )


def owner_lemma(w: Word) -> str:
    return lx.singular_noun(w.lower) if w.tag in ("NNS", "NNPS") else w.lemma.lower()


def _after_owner(words: list[Word], k: int) -> Writing | None:
    """The text or name right after the common noun at k, if one is there."""
    w = words[k]
    if k + 1 >= len(words):
        return None
    if _titled_common_noun(words, k):
        return _name_after(words, k, k + 1) or _name_of(words, k)
    if not _common_noun(words, k):
        return None
    said = _saying(words, k + 1)
    if said:  # "a sign saying Open Daily", "a banner that reads "Happy Birthday"", "a shirt saying I love NY"
        j = k + 1 + said
        end = (_quoted(words, j) or _text_run(words, j)) if j < len(words) else 0
        if end <= j:
            return None
        return Writing(k + 1, end - 1, _text_of(words[j:end]), "text", owner=k)
    if lx.bears_writing(owner_lemma(w)):
        end = _quoted(words, k + 1) or _text_run(words, k + 1)
        kind = "text"
    elif k > 0 and _determined(words, k) and lx.is_physical(owner_lemma(w)):
        end = _name_run(words, k + 1)  # "the dog Rex", not a heading "Living Room"
        kind = "name"
    else:
        return _name_of(words, k)
    if end <= k + 1:
        return _name_of(words, k) if kind == "name" else None
    return Writing(k + 1, end - 1, _text_of(words[k + 1 : end]), kind, owner=k)


def _titled_common_noun(words: list[Word], k: int) -> bool:
    """ "the Hotel Bristol", "in front of Museum Folkwang": a common noun written with a capital
    inside the sentence, as the first word of a name, after a determiner or a preposition."""
    w = words[k]
    if not (w.is_nounish and w.relation is None and w.part is None and w.text.isalpha() and _inside(words, k)):
        return False
    if w.text.isupper() or not (_determined(words, k) or words[k - 1].pos == "ADP" or words[k - 1].relation):
        return False
    lower = owner_lemma(w)
    if w.tag == "NNPS" or lx.reads_as_plural(w.lower):
        return False  # "a poster of Bugs Bunny": a plural opens no "the Hotel X"
    return lx.is_physical(lower) and not lx.is_name_word(lower)


def _name_after(words: list[Word], k: int, j: int) -> Writing | None:
    """The name that starts at j, of the noun at k: capitalised words with a name among them
    ("Hotel Bristol", "Church San Pietro"); "Tower Bridge" is a bridge, its last word a kind."""
    end = _name_run(words, j)
    if end <= j or not any(lx.is_name_word(x.lower) for x in words[j:end]):
        return None
    return Writing(j if j == k + 1 else k + 1, end - 1, _text_of(words[j:end]), "name", owner=k)


def _name_of(words: list[Word], k: int) -> Writing | None:
    """ "the church of San Marco", "the Palace of Westminster": a name after "of" and a building
    (or a place) named in the singular is that building's name, no second thing."""
    w = words[k]
    if k + 2 >= len(words) or words[k + 1].lower != "of" or words[k + 1].relation is not None:
        return None
    lemma = owner_lemma(w)
    if w.tag not in ("NN", "NNP") or not (is_building_kind(lemma) or lx.reads_as_building(lemma) or lx.is_place(lemma)):
        return None
    if not (_inside(words, k + 2) and words[k + 2].text.isalpha()):
        return None
    return _name_after(words, k, k + 2)


def _name_tail(words: list[Word], k: int) -> Writing | None:
    """ "the Plaza de Armas", "a bus of Cruz del Sur": a capitalised noun, a short lower-case word
    that is no English function word, and capitalised words again are one name; its tail is no
    second noun phrase."""
    w = words[k]
    if not (w.is_nounish and w.relation is None and w.text[:1].isupper() and w.text.isalpha()):
        return None
    j = k + 1
    while j < len(words) and j - k <= MAX_NAME_GLUE and _name_glue(words[j]):
        j += 1
    if j == k + 1 or j >= len(words) or not (_inside(words, j) and words[j].is_nounish):
        return None
    end = _name_run(words, j)
    return Writing(k + 1, end - 1, _text_of(words[k:end]), "name", owner=k)


def _name_glue(w: Word) -> bool:
    """ "de", "del", "la", "van": a short lower-case word inside a name, no English function word."""
    return (
        w.relation is None
        and w.text.isalpha()
        and w.text.islower()
        and len(w.text) <= MAX_GLUE_LETTERS
        and not w.is_stop
        and not w.is_verbish
    )


def _saying(words: list[Word], j: int) -> int:
    """How many words from j say that a text follows: "saying", "reading", "that says", "which reads"."""
    n = 1 if j < len(words) and words[j].lower in ("that", "which") else 0
    verb = words[j + n] if j + n < len(words) else None
    if verb is None or verb.relation is not None or not verb.is_verbish or verb.lemma.lower() not in SAY_VERBS:
        return 0
    return n + 1


def _common_noun(words: list[Word], k: int) -> bool:
    w = words[k]
    return (
        w.pos == "NOUN"
        and w.relation is None
        and w.part is None
        and w.text.isalpha()
        and (k == 0 or not w.text[0].isupper())
    )


def _determined(words: list[Word], k: int) -> bool:
    """The noun at k ends a noun phrase that opens with a determiner ("the dog", "my old friend")."""
    j = k - 1
    while j >= 0 and (words[j].pos in ("ADJ", "NOUN", "ADV") or words[j].text == "-"):
        j -= 1
    return j >= 0 and (words[j].pos in ("DET", "NUM") or words[j].tag in ("PRP$", "POS"))


def _inside(words: list[Word], k: int) -> bool:
    """A capitalised word inside the sentence is a name or a title, not the sentence's first word."""
    w = words[k]
    return k > 0 and w.text[:1].isupper() and words[k - 1].text not in (".", "!", "?")


def _texty(words: list[Word], k: int) -> bool:
    """A word that is not plain English: capitalised inside the sentence, foreign by the tagger,
    unknown to the lexicon, a function word of another language, or a numeral."""
    w = words[k]
    if w.relation is not None or not any(c.isalnum() for c in w.text):
        return False
    if w.text.isdigit() or _inside(words, k) or w.pos == "X":
        return True
    return _foreign_word(w)


def _foreign_word(w: Word) -> bool:
    """Foreign by the tagger, a function word of another language, or a word English does not know."""
    if w.is_stop or not w.text.isalpha():
        return False  # an English function word (the lists of other languages leave them out)
    return w.pos == "X" or is_foreign_function_word(w.lower) or not lx.is_english_word(w.lower, w.lemma.lower())


def _text_run(words: list[Word], j: int) -> int:
    """One past the last word of the text that starts at j (j itself when none does): words that
    are not plain English, the lower-case nouns between and after them ("Dios es amor"), and one
    bridge between two of them ("Parroquial - Amor")."""
    if not _texty(words, j):
        return j
    end = m = j + 1
    while m < len(words):
        w = words[m]
        if _texty(words, m) or _lower_noun_in_text(w, words[m - 1]):
            m += 1
            end = m
            continue
        if m + 1 < len(words) and _bridge(w) and _texty(words, m + 1):
            m += 1
            continue
        break
    return end


def _lower_noun_in_text(w: Word, before: Word) -> bool:
    """A lower-case noun or adjective inside a text: a rare one ("amor" is in WordNet, a name of no
    tagged use) or one after a function word of another language ("Hola y adios"), not a common
    one after a name or a number ("the number 7 bus": the bus)."""
    return (
        w.relation is None
        and w.text.isalpha()
        and not w.is_stop
        and w.pos in ("NOUN", "PROPN", "X", "NUM", "ADJ")
        and (lx.is_rare_word(w.lower) or is_foreign_function_word(before.lower))
    )


def _bridge(w: Word) -> bool:
    return w.relation is None and (w.text in BRIDGES or (w.text.isalpha() and w.text.islower() and not w.is_stop))


def _quoted(words: list[Word], j: int) -> int:
    """One past the closing quotation mark of a quotation opening at j; 0 when none opens there."""
    if words[j].text not in QUOTES:
        return 0
    close = next((m for m in range(j + 1, len(words)) if words[m].text in QUOTES), None)
    return close + 1 if close is not None and close > j + 1 else 0


def _name_run(words: list[Word], j: int) -> int:
    """One past the last capitalised word of the name that starts at j ("the dog Rex")."""
    m = j
    while m < len(words) and words[m].is_nounish and words[m].text.isalpha() and _inside(words, m):
        if words[m].relation is not None or _modelled_acronym(words[m]):
            break
        m += 1
    return m


def _modelled_acronym(w: Word) -> bool:
    """ "a flat screen TV": a word in capitals that names a thing the catalog models is the noun
    itself, written as its abbreviation, not a name."""
    return len(w.text) > 1 and w.text.isupper() and lx.kind_of(w.lower) is not None


def _foreign_run(words: list[Word], k: int, found: list[Writing]) -> Writing | None:
    """Two or more foreign words from k where a noun would be (no determiner before them), with a
    function word of another language or a foreign tag among them, or all in lower case (a name
    or a brand is capitalised); one short English word may stand between two ("bienvenidos a casa")."""
    if k > 0 and (words[k - 1].pos in ("DET", "NUM") or words[k - 1].tag in ("PRP$", "POS")):
        return None  # "a Kachelofen", "the Biedermeier Sekretär": unknown nouns of a noun phrase
    if not _foreign_at(words, k):
        return None
    m = end = k + 1
    while m < len(words):
        if _foreign_at(words, m):
            m += 1
            end = m
        elif m + 1 < len(words) and words[m].relation is None and len(words[m].text) <= 3 and _foreign_at(words, m + 1):
            m += 1
        else:
            break
    run = [w for w in words[k:end] if _foreign_word(w)]
    marked = any(is_foreign_function_word(w.lower) or w.pos == "X" for w in run)
    # unmarked, three words in lower case at least ("bienvenidos a casa"; "riding tuk tuks" names a thing)
    if len(run) < MIN_FOREIGN or not (marked or (end - k >= MIN_UNMARKED and all(w.text.islower() for w in run))):
        return None
    texts = [wr for wr in found if wr.kind == "text" and wr.owner is not None]
    again = owner_lemma(words[texts[-1].owner]) if texts else ""
    return Writing(k, end - 1, _text_of(words[k:end]), "foreign", again=again)


def _foreign_at(words: list[Word], k: int) -> bool:
    w = words[k]
    return w.relation is None and w.text.isalpha() and _foreign_word(w)


def _text_of(words: list[Word]) -> str:
    out = ""
    for n, w in enumerate(words):
        glue = n == 0 or w.text in QUOTES and n == len(words) - 1 or words[n - 1].text in QUOTES and n == 1
        out += w.text if glue or not words[n - 1].space_after else " " + w.text
    return out.strip("\"“”'‘’«» ")
