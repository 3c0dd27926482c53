"""Build tool (open vocabulary): derive the compact WordNet noun table shipped in avdt_compiler/vocab/data.

WordNet cannot be downloaded when avdtc runs, so the few facts the run-time lookup needs are
derived once from the Princeton WordNet 3.0 database files and committed with the package:

* every noun lemma (multi-word lemmas with spaces), its synsets in WordNet's sense order
  (which is frequency order) and each sense's tag count from the SemCor-based counts;
* every noun synset's lexicographer file (noun.artifact, noun.feeling, ...) and its hypernyms
  (class and instance hypernyms), as dense ids, so the run-time walks up to a catalog kind;
* which synsets are instances (proper names: the Mobile River, Paris, Shakespeare): the table
  writes every lemma in lower case, so only this mark tells "mobile" the river from a mobile;
* the noun morphological exception list (noun.exc) for plural → singular;
* every noun synset's part and substance holonyms (what it is a part of, what it is the stuff
  of: a storey → building, a window → building, car, bus), so the run-time tells a part of the
  thing a noun comes "with" from a companion.

Regenerate (CI never needs to: the output is committed):

    apt-get install -y wordnet-base wordnet-sense-index   # Debian: /usr/share/wordnet
    python tools/derive_wordnet.py           # writes avdt_compiler/vocab/data/wordnet-nouns.json.gz

The output is deterministic: the same WordNet files give the same bytes (sorted keys, a gzip
header without a timestamp or file name).
"""

from __future__ import annotations

import argparse
import gzip
import io
import json
import re
import sys
from pathlib import Path
from typing import NamedTuple

FORMAT = 4
DEFAULT_WORDNET = Path("/usr/share/wordnet")
INPUTS = ("data.noun", "index.noun", "index.sense", "noun.exc")
DEFAULT_OUTPUT = Path(__file__).resolve().parents[1] / "avdt_compiler/vocab/data/wordnet-nouns.json.gz"

# WordNet 3.0's lexnames file (not shipped by Debian): lexicographer file number → name.
LEXNAMES = (
    "adj.all adj.pert adv.all noun.Tops noun.act noun.animal noun.artifact noun.attribute "
    "noun.body noun.cognition noun.communication noun.event noun.feeling noun.food noun.group "
    "noun.location noun.motive noun.object noun.person noun.phenomenon noun.plant "
    "noun.possession noun.process noun.quantity noun.relation noun.shape noun.state "
    "noun.substance noun.time"
).split()

HYPERNYM_POINTERS = {"@", "@i"}  # class and instance hypernyms ("Eiffel Tower" → tower)
INSTANCE_POINTER = "@i"
HOLONYM_POINTERS = {"#p", "#s"}  # part and substance holonyms (member holonyms are groups: a flock)

# Table layout (format 4), synset ids dense 0..n-1 in data.noun offset order:
#   lex     one character per synset: chr(LEX_BASE + lexicographer file number)
#   hyp     per synset, its hypernym ids joined by ","; synsets joined by ";"
#   inst    the ids of instance synsets (an instance hypernym: "Mobile River" → river), ascending, joined by ","
#   lemmas  lemma → "id,count,position,id,count,position,…" in WordNet's sense order;
#           position = the lemma's index among the synset's words (0 = head word)
#   exc     inflected form → [base forms]
#   hol     "id:holonym,holonym;id:…" for the synsets that are a part or the substance of others, ascending
LEX_BASE = 48  # "0"; the 29 file numbers map to printable ASCII


def database_lines(path: Path) -> list[str]:
    """The data lines of a WordNet file; its licence header lines start with two spaces."""
    text = path.read_text(encoding="utf-8")
    return [line for line in text.splitlines() if line and not line.startswith("  ")]


class Synset(NamedTuple):
    lexfile: int  # lexicographer file number (index into LEXNAMES)
    hypernyms: list[int]  # offsets
    words: list[str]  # lower case, underscores
    gloss: str
    instance: bool = False  # an instance of its hypernym (a proper name), not a kind of thing
    holonyms: tuple[int, ...] = ()  # offsets of what it is a part or the substance of


def parse_data_noun(path: Path) -> dict[int, Synset]:
    """data.noun: synset offset → its lexicographer file, hypernyms, words and gloss."""
    synsets: dict[int, Synset] = {}
    for line in database_lines(path):
        head, _, gloss = line.partition(" | ")
        fields = head.split()
        offset, lexfile = int(fields[0]), int(fields[1])
        word_count = int(fields[3], 16)
        words = [fields[4 + 2 * i].lower() for i in range(word_count)]
        at = 4 + 2 * word_count  # skip the (word, lex_id) pairs
        pointer_count = int(fields[at])
        hypernyms, instance, holonyms = [], False, []
        for i in range(pointer_count):
            symbol, target, pos = fields[at + 1 + 4 * i : at + 4 + 4 * i]
            if symbol in HYPERNYM_POINTERS and pos == "n":
                hypernyms.append(int(target))
                instance = instance or symbol == INSTANCE_POINTER
            elif symbol in HOLONYM_POINTERS and pos == "n" and int(target) not in holonyms:
                holonyms.append(int(target))
        synsets[offset] = Synset(lexfile, hypernyms, words, gloss.strip(), instance, tuple(holonyms))
    return synsets


def parse_index_noun(path: Path) -> dict[str, list[int]]:
    """index.noun: lemma → synset offsets in sense order (most frequent first)."""
    lemmas: dict[str, list[int]] = {}
    for line in database_lines(path):
        fields = line.split()
        synset_count, pointer_count = int(fields[2]), int(fields[3])
        offsets = fields[6 + pointer_count : 6 + pointer_count + synset_count]
        lemmas[fields[0]] = [int(o) for o in offsets]
    return lemmas


def parse_index_sense(path: Path) -> dict[tuple[str, int], int]:
    """index.sense: (noun lemma, synset offset) → tag count."""
    counts: dict[tuple[str, int], int] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        key, offset, _sense_number, tag_count = line.split()
        lemma, lex_sense = key.split("%", 1)
        if lex_sense.startswith("1:"):  # synset type 1 = noun
            counts[(lemma, int(offset))] = int(tag_count)
    return counts


def parse_exceptions(path: Path) -> dict[str, list[str]]:
    """noun.exc: irregular inflected form → base forms ("mice" → ["mouse"])."""
    exceptions: dict[str, list[str]] = {}
    for line in path.read_text(encoding="utf-8").splitlines():
        inflected, *bases = line.split()
        exceptions[spaced(inflected)] = [spaced(b) for b in bases]
    return exceptions


# Glosses of young animals: "young domestic cat", "young of domestic cattle", "a young pig".
YOUNG_GLOSS = re.compile(r"\byoung (?:of )?(?:(?:any of )?various |certain |domestic (?=cattle))?([a-z -]+)")
YOUNG_STOP = {"under", "that", "not", "up", "especially", "such", "or", "e.g.", "with", "and", "who"}
ANIMAL_LEXFILE = LEXNAMES.index("noun.animal")


def young_animal_links(synsets: dict[int, Synset], index: dict[str, list[int]]) -> dict[int, list[int]]:
    """Extra hypernyms for young animals, read from their glosses: kitten → domestic cat.

    WordNet files kitten, lamb, piglet, foal only under "young mammal", so no walk from them
    reaches cat, sheep, pig or horse; their glosses name the adult animal, which becomes a
    second hypernym (the run-time reads it like any other).
    """
    young = [o for o in index["young"] if synsets[o].lexfile == ANIMAL_LEXFILE]
    children: dict[int, list[int]] = {}
    for offset, synset in synsets.items():
        for parent in synset.hypernyms:
            children.setdefault(parent, []).append(offset)
    links: dict[int, list[int]] = {}
    stack = [c for o in young for c in children.get(o, [])]
    while stack:
        offset = stack.pop()
        stack += children.get(offset, [])
        adult = adult_animal(synsets[offset].gloss.split(";")[0], synsets, index)
        if adult is not None and adult not in synsets[offset].hypernyms and adult != offset:
            links[offset] = [adult]
    return links


def adult_animal(gloss: str, synsets: dict[int, Synset], index: dict[str, list[int]]) -> int | None:
    """The animal synset a "young …" gloss names: its longest trailing lemma with an animal sense."""
    match = YOUNG_GLOSS.search(gloss)
    if match is None:
        return None
    words: list[str] = []
    for word in match.group(1).split():
        if word in YOUNG_STOP:
            break
        words.append(word)
    for start in range(len(words)):
        phrase = "_".join(words[start:])
        for lemma in (phrase, phrase[:-1] if phrase.endswith("s") else phrase):
            animals = [o for o in index.get(lemma, []) if synsets[o].lexfile == ANIMAL_LEXFILE]
            if animals:
                return animals[0]
    return None


def position(lemma: str, words: list[str]) -> int:
    """Where lemma stands among its synset's words: 0 is the synset's head word.

    Untagged senses carry no count; a lemma listed late in a synset is a marginal name for
    it ("mug" last in chump/fool/gull/…/mug), which the run-time uses to rank such senses.
    """
    return words.index(lemma) if lemma in words else len(words)


def spaced(lemma: str) -> str:
    """WordNet writes multi-word lemmas with underscores; avdtc nouns use spaces."""
    return lemma.replace("_", " ")


def build_table(wordnet: Path) -> dict:
    """The derived table as a JSON-ready dict; synset ids are dense, in offset order."""
    synsets = parse_data_noun(wordnet / "data.noun")
    index = parse_index_noun(wordnet / "index.noun")
    counts = parse_index_sense(wordnet / "index.sense")
    young_of = young_animal_links(synsets, index)
    ordered = sorted(synsets)
    dense = {offset: i for i, offset in enumerate(ordered)}
    hypernyms = {o: s.hypernyms + young_of.get(o, []) for o, s in synsets.items()}
    lemmas = {}
    for lemma, offsets in index.items():
        senses = (f"{dense[o]},{counts.get((lemma, o), 0)},{position(lemma, synsets[o].words)}" for o in offsets)
        lemmas[spaced(lemma)] = ",".join(senses)
    # Strings rather than nested lists: json.loads builds 200k fewer objects, which halves
    # the run-time load (~0.1 s); the run-time splits one entry when it is looked up.
    return {
        "format": FORMAT,
        "source": "Princeton WordNet 3.0 (Debian wordnet-base): data.noun, index.noun, index.sense, noun.exc",
        "lexnames": LEXNAMES,
        "lex": "".join(chr(LEX_BASE + synsets[o].lexfile) for o in ordered),
        "hyp": ";".join(",".join(str(dense[h]) for h in hypernyms[o]) for o in ordered),
        "inst": ",".join(str(dense[o]) for o in ordered if synsets[o].instance),
        "lemmas": lemmas,
        "exc": parse_exceptions(wordnet / "noun.exc"),
        "hol": ";".join(
            f"{dense[o]}:{','.join(str(dense[h]) for h in synsets[o].holonyms)}" for o in ordered if synsets[o].holonyms
        ),
    }


def encode(table: dict) -> bytes:
    """Deterministic gzip'd JSON: sorted keys, no whitespace, no timestamp or name in the header."""
    payload = json.dumps(table, sort_keys=True, separators=(",", ":"), ensure_ascii=False).encode()
    buffer = io.BytesIO()
    with gzip.GzipFile(filename="", mode="wb", fileobj=buffer, compresslevel=9, mtime=0) as out:
        out.write(payload)
    return buffer.getvalue()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wordnet", type=Path, default=DEFAULT_WORDNET, help="folder of data.noun etc.")
    parser.add_argument("-o", "--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args(argv)
    missing = [name for name in INPUTS if not (args.wordnet / name).is_file()]
    if missing:
        print(
            f"derive_wordnet: {args.wordnet} lacks {', '.join(missing)} (apt-get install wordnet-base wordnet-sense-index)",
            file=sys.stderr,
        )
        return 1
    data = encode(build_table(args.wordnet))
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_bytes(data)
    print(f"derive_wordnet: wrote {args.output} ({len(data):,} bytes)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
