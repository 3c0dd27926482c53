"""English front end: is a sentence, and is the text, English? Offline, from function words.

Every language writes most of its sentences with a few dozen short function words (articles,
prepositions, pronouns, the verbs "is" and "stands"). A sentence is judged by counting the
English ones (spaCy's English stop words) against those of the languages most often pasted into
an English tool by mistake (below; a word that is also English — 'die', 'in', 'an', 'hat', 'son'
— is left out of them), with two fallbacks: a sentence mostly in another script (Cyrillic, CJK,
Greek, Arabic, …) is not English, and a sentence of four or more words, fewer than one in five
of them English function words, none foreign, and almost none known to English WordNet is not
English either (a language the lists lack). Capitalised words
inside a sentence are names as often as not and count for neither side, so a description full of
proper names or unknown nouns ("Grandma's Biedermeier Sekretär beside the Kachelofen") stays English.

A text is not English when most of its sentences are not (docs/architecture.md §6, §11).
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass

# Function words of other languages, lower case; only those that are not English words.
FOREIGN = {
    "German": """der dem den des das ein eine einen einem einer eines und ist sind steht stehen liegt
        liegen hängt hängen sitzt befindet befinden gibt auf im ins mit neben unter über hinter
        zwischen zwei drei vier fünf sechs nicht ich wir sie er es auch noch sehr aber oder wie dort
        hier vom zum zur daneben darauf davor dahinter kein keine einige viele große großer kleine
        kleiner alte alter neue neuer rote roter grüne blaue schwarze weiße""",
    "French": """le la les un une des du au aux et est sont sur dans sous avec devant derrière entre
        il elle ils elles y à ce cette ces qui que ne deux trois quatre cinq se trouve trouvent sa
        ses leur côté près chez dort dorment très petit petite grand grande voici voilà posé posée où""",
    "Spanish": """el los las una unos unas y es está están en sobre debajo encima junto del que
        para tres cuatro cinco se su sus muy entre detrás delante pequeño pequeña rojo roja""",
    "Italian": """il gli una uno è sono sul sulla sui nel nella nei di del della dei sotto sopra
        davanti dietro accanto tra fra che non tre quattro cinque si c'è ci sta stanno trova molto
        piccolo piccola grande""",
    "Portuguese": """os uma umas uns é são está estão há em na nas dos das debaixo ao não dois duas
        três para pela pelo muito pequeno pequena""",
    "Dutch": """de het een en zijn staat staan ligt liggen hangt op onder boven naast achter voor
        tussen met twee drie vier niet ook deze wat hij zij ze wij bij aan uit naar klein kleine
        grote""",
    "Scandinavian": """och og ett et är er på bredvid ved siden med av af til till det som har står
        ligger hänger hænger två tre inte ikke jeg jag vi mellom mellan bak bakom foran framför
        ovanpå også också""",
    "Polish": """na w z jest są stoi leży pod nad obok przed za między się nie dwa dwie trzy ten ta
        jeden jedna jedno oraz od po przy który która które""",
}
# Words of the lists above that English texts use too often to count against them.
SHARED = frozenset(
    "de la le el en die in an is was so hat man son con al lo um o i e a to under van den er til met rote alter "
    "petite grand grande hay non piccolo em dos".split()
)
# A sentence of this many words where fewer than one in five is an English function word is judged by its vocabulary.
BARE_WORDS = 4
_WORD = re.compile(r"[^\W\d_]+(?:['’][^\W\d_]+)?")


@dataclass(frozen=True)
class Verdict:
    """What the test found: English or not, the language or script it looks like ("" when unknown),
    and the evidence counts (English function words, foreign function words)."""

    english: bool
    language: str = ""
    english_words: int = 0
    foreign_words: int = 0


@functools.lru_cache(maxsize=1)
def _tables() -> tuple[frozenset[str], dict[str, tuple[str, ...]]]:
    from spacy.lang.en.stop_words import STOP_WORDS

    english = frozenset(w.replace("’", "'") for w in STOP_WORDS)
    foreign: dict[str, tuple[str, ...]] = {}  # a word → every language it is a function word of
    for language, words in FOREIGN.items():
        for w in words.split():
            if w not in english and w not in SHARED and language not in foreign.get(w, ()):
                foreign[w] = (*foreign.get(w, ()), language)
    return english, foreign


def is_foreign_function_word(word: str) -> bool:
    """A function word of one of the languages above that is no English word ("es", "und", "est")."""
    return word.lower() in _tables()[1]


def judge_words(words: list[str]) -> Verdict:
    """The verdict on one sentence given as its words in order (punctuation may be included)."""
    alpha = [w for w in words if w.isalpha() or any(c.isalpha() for c in w)]  # most words: one C call
    if not alpha:
        return Verdict(True)
    script = _script(alpha)
    if script:
        return Verdict(False, script)
    english, foreign = _tables()
    en, fo, found = 0, 0, {}
    for i, w in enumerate(alpha):
        low = w.lower()
        if "’" in low:
            low = low.replace("’", "'")
        if low in english:
            en += 1
        elif low in foreign and (i == 0 or not w[0].isupper()):
            fo += 1
            for language in foreign[low]:
                found[language] = found.get(language, 0) + 1
    language = max(found, key=found.get) if found else ""
    if fo > en and (fo >= 2 or not _mostly_known(alpha)):
        return Verdict(False, language, en, fo)
    if fo == 0 and len(alpha) >= BARE_WORDS and en * 5 < len(alpha) and not _mostly_known(alpha, 0.3):
        return Verdict(False, "", en, fo)
    return Verdict(True, "", en, fo)


def judge_text(text: str) -> Verdict:
    """The verdict on a piece of raw text (one sentence), split into words by a regular expression."""
    return judge_words(_WORD.findall(text))


def _mostly_known(alpha: list[str], share: float = 0.5) -> bool:
    """Whether at least `share` of the lower-case words (capitalised ones may be names) are nouns
    English WordNet knows or English function words."""
    from ..vocab.morphy import lemmatize_noun, lookup_senses

    english, _ = _tables()
    lower = [w.lower() for i, w in enumerate(alpha) if i == 0 or not w[0].isupper()]
    if not lower:
        return True
    known = sum(1 for w in lower if w in english or lookup_senses(w) or lookup_senses(lemmatize_noun(w)))
    return known >= share * len(lower)


def _script(alpha: list[str]) -> str:
    """The language or script most letters are written in ("Chinese", "Cyrillic script") when that
    is not the Latin script; else ""."""
    if all(w.isascii() for w in alpha):
        return ""  # every letter is Latin: the common case, without a look at each character
    scripts: dict[str, int] = {}
    for w in alpha:
        for c in w:
            if c.isalpha():
                name = "Latin" if c.isascii() else unicodedata.name(c, "").split(" ")[0].title()
                scripts[name] = scripts.get(name, 0) + 1
    latin = scripts.pop("Latin", 0)
    if not scripts or 2 * latin >= latin + sum(scripts.values()):
        return ""
    name = max(scripts, key=scripts.get)
    return {"Cjk": "Chinese", "Hiragana": "Japanese", "Katakana": "Japanese", "Hangul": "Korean"}.get(
        name, f"{name} script"
    )
