"""Open vocabulary: the shipped WordNet noun table, loaded lazily once per process.

The table (``data/wordnet-nouns.json.gz``) is derived from Princeton WordNet 3.0 by
``tools/derive_wordnet.py``, which documents its layout. Loading it takes ~0.1 s, so nothing
here runs at import time: the first lookup loads it and every later one reuses it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

TABLE_FORMAT = 4
TABLE_NAME = "wordnet-nouns.json.gz"
LEX_BASE = 48  # must match tools/derive_wordnet.py


@dataclass(frozen=True)
class Sense:
    """One WordNet sense of a lemma: its synset, tag count and 1-based rank in sense order."""

    synset: int
    count: int
    rank: int
    lexname: str  # lexicographer file, e.g. "noun.artifact"
    position: int = 0  # the lemma's place among the synset's words; 0 = its head word

    @property
    def head(self) -> bool:
        """Whether the lemma is the synset's first (head) word, not a marginal synonym."""
        return self.position == 0

    @property
    def weight(self) -> float:
        """Frequency weight: the tag count, plus a prior that decays with the rank.

        Most WordNet senses were never tagged (count 0); WordNet still lists them roughly by
        salience, so the prior (1, 1/4, 1/9, …) lets the first sense of an untagged word
        outweigh all its later ones together, while any real count dominates the prior.
        """
        return self.count + 1.0 / (self.rank * self.rank)


class WordNetTable:
    """Read access to the derived table; synsets are dense integer ids."""

    def __init__(self, raw: dict) -> None:
        if raw.get("format") != TABLE_FORMAT:
            raise ValueError(f"{TABLE_NAME}: format {raw.get('format')!r}, expected {TABLE_FORMAT}")
        self._lexnames: list[str] = raw["lexnames"]
        self._lex: str = raw["lex"]
        self._hyp: list[str] = raw["hyp"].split(";")
        self._instances = frozenset(int(i) for i in raw["inst"].split(",") if i)
        self._lemmas: dict[str, str] = raw["lemmas"]
        self._exceptions: dict[str, list[str]] = raw["exc"]
        self._hol: str = raw["hol"]

    def __contains__(self, lemma: str) -> bool:
        return lemma in self._lemmas

    def __len__(self) -> int:
        return len(self._lemmas)

    @property
    def synset_count(self) -> int:
        return len(self._lex)

    @functools.lru_cache(maxsize=4096)  # noqa: B019 - one table per process, alive as long as it
    def senses(self, lemma: str) -> tuple[Sense, ...]:
        """The noun senses of an exact table lemma, in WordNet's (frequency) order; () if absent."""
        encoded = self._lemmas.get(lemma)
        if not encoded:
            return ()
        numbers = [int(n) for n in encoded.split(",")]
        triples = zip(numbers[0::3], numbers[1::3], numbers[2::3])
        return tuple(
            Sense(s, count, rank, self.lexname(s), position)
            for rank, (s, count, position) in enumerate(triples, start=1)
        )

    def synsets(self, lemma: str) -> tuple[int, ...]:
        return tuple(sense.synset for sense in self.senses(lemma))

    def lexname(self, synset: int) -> str:
        return self._lexnames[ord(self._lex[synset]) - LEX_BASE]

    def is_instance(self, synset: int) -> bool:
        """Whether synset is one named thing, an instance of its hypernym (the Mobile River, Mars,
        Shakespeare), not a kind of thing: the lemmas are all lower case, so only this tells."""
        return synset in self._instances

    def hypernyms(self, synset: int) -> tuple[int, ...]:
        encoded = self._hyp[synset]
        return tuple(int(h) for h in encoded.split(",")) if encoded else ()

    @functools.cached_property
    def _holonyms(self) -> dict[int, tuple[int, ...]]:
        """Synset → what it is a part or the substance of (built on first use, a few ms)."""
        found: dict[int, tuple[int, ...]] = {}
        for entry in self._hol.split(";") if self._hol else ():
            synset, _, wholes = entry.partition(":")
            found[int(synset)] = tuple(int(h) for h in wholes.split(","))
        return found

    def holonyms(self, synset: int) -> tuple[int, ...]:
        """What synset is a part or the substance of (WordNet's part and substance holonyms: a
        storey → building, a car window → car, bus); () for most synsets."""
        return self._holonyms.get(synset, ())

    def exceptions(self, word: str) -> list[str]:
        """Base forms of an irregular plural from WordNet's noun.exc ("mice" → ["mouse"])."""
        return self._exceptions.get(word, [])

    def synset_of(self, lemma: str, lexname: str, nth: int = 1) -> int:
        """The nth synset of lemma in one lexicographer file: a stable way to name an anchor
        synset ("room" in noun.artifact) without shipping WordNet's byte offsets."""
        found = [s.synset for s in self.senses(lemma) if s.lexname == lexname]
        if len(found) < nth:
            raise KeyError(f"WordNet table has no {lexname} sense {nth} of {lemma!r}")
        return found[nth - 1]

    @functools.cached_property
    def children(self) -> dict[int, tuple[int, ...]]:
        """The reverse of the hypernym relation (built on first use, ~0.1 s)."""
        found: dict[int, list[int]] = {}
        for synset, encoded in enumerate(self._hyp):
            if encoded:
                for parent in encoded.split(","):
                    found.setdefault(int(parent), []).append(synset)
        return {parent: tuple(kids) for parent, kids in found.items()}

    @functools.cached_property
    def compounds(self) -> dict[int, tuple[str, ...]]:
        """Synset → its multi-word lemmas ("baby bed"), built on first use (~0.1 s): the open
        vocabulary reads a compound's head word when no kind names the synset itself."""
        found: dict[int, list[str]] = {}
        for lemma, encoded in self._lemmas.items():
            if " " in lemma:
                for synset in encoded.split(",")[0::3]:
                    found.setdefault(int(synset), []).append(lemma)
        return {synset: tuple(lemmas) for synset, lemmas in found.items()}

    @functools.lru_cache(maxsize=8192)  # noqa: B019 - one table per process, alive as long as it
    def ancestors(self, synset: int) -> frozenset[int]:
        """Every hypernym above synset, transitively (excluding synset itself)."""
        found: set[int] = set()
        for parent in self.hypernyms(synset):
            found.add(parent)
            found |= self.ancestors(parent)
        return frozenset(found)


@functools.cache
def wordnet() -> WordNetTable:
    """The process-wide table, loaded on first use."""
    import gzip  # only the first lookup pays for these
    import json
    from importlib import resources

    data = resources.files("avdt_compiler.vocab").joinpath("data", TABLE_NAME).read_bytes()
    return WordNetTable(json.loads(gzip.decompress(data)))
