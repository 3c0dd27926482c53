"""Benchmark of the English front end: text → IR throughput beside spaCy's own `nlp.pipe`.

Generates a text of varied descriptive sentences from a small template grammar (seeded, so every
run sees the same text), then measures in one run, alternating, on the same text and the same
pipeline:

* spaCy: `nlp.pipe` over the chunks the front end feeds it, docs consumed;
* avdtc: `nlp.extract` (the same spaCy work, plus phrase marking, blocks, POSIs, linking, IR).

Both run with the cyclic garbage collector paused, as `extract` reads a text (`collector_paused`):
the same spaCy work under the same collector, so that the ratio measures the front end's own work.

It prints sentences per second for both and the ratio spaCy time / avdtc time (target ≥ 0.7:
the analysis after spaCy adds at most 43 % to spaCy's own time), in CPU time of the process
(robust on a shared machine) and in wall time. Not a timed test.

    .venv/bin/python bench/nlp_throughput.py [--sentences 2000] [--repeat 3]
"""

from __future__ import annotations

import argparse
import random
import time

NOUNS = [
    "table",
    "chair",
    "lamp",
    "vase",
    "bowl",
    "box",
    "book",
    "cup",
    "plate",
    "sofa",
    "rug",
    "desk",
    "shelf",
    "bench",
    "tree",
    "bottle",
    "basket",
    "clock",
    "mirror",
    "cushion",
    "stool",
    "crate",
    "coffee table",
    "desk lamp",
    "flower pot",
    "teapot",
    "laptop",
    "monitor",
    "guitar",
    "candle",
]
ADJECTIVES = ["", "", "", "red ", "blue ", "small ", "big ", "green ", "tall ", "wooden ", "little white "]
NUMBERS = ["two", "three", "four", "2", "5", "a dozen", "several"]
RELATIONS = [
    "on",
    "under",
    "beside",
    "next to",
    "behind",
    "in front of",
    "on the left side of",
    "to the right of",
    "above",
    "near",
    "in",
]
VERBS = ["is", "stands", "lies", "sits", "rests", "is placed", "waits", "hangs"]
PLURAL_VERBS = ["are", "stand", "lie", "sit", "rest"]


def _plural(noun: str) -> str:
    if noun.endswith("f"):
        return noun[:-1] + "ves"
    return noun + ("es" if noun.endswith(("s", "x", "ch", "sh")) else "s")


def _np(rng: random.Random, definite: bool) -> str:
    det = "the" if definite else rng.choice(["a", "a", "another"])
    noun = rng.choice(NOUNS)
    text = f"{det} {rng.choice(ADJECTIVES)}{noun}"
    return text.replace("a a", "an a").replace("a e", "an e").replace("a o", "an o")


def sentence(rng: random.Random) -> str:
    """One sentence of a template grammar covering the front end's constructions."""
    rel, verb = rng.choice(RELATIONS), rng.choice(VERBS)
    form = rng.randrange(9)
    if form == 0:
        s = f"{_np(rng, False)} {verb} {rel} {_np(rng, True)}."
    elif form == 1:
        s = f"{rel} {_np(rng, True)} {verb} {_np(rng, False)}."
    elif form == 2:
        things = f"{rng.choice(NUMBERS)} {_plural(rng.choice(NOUNS))}"
        s = f"{things} {rng.choice(PLURAL_VERBS)} {rel} {_np(rng, True)}."
    elif form == 3:
        s = f"{_np(rng, False)} and {_np(rng, False)} {rng.choice(PLURAL_VERBS)} {rel} {_np(rng, True)}."
    elif form == 4:
        s = f"{_np(rng, False)} {verb} {rel} {_np(rng, True)}, {rng.choice(RELATIONS)} {_np(rng, True)}."
    elif form == 5:
        s = f"between {_np(rng, True)} and {_np(rng, True)} {verb} {_np(rng, False)}."
    elif form == 6:
        s = f"{_np(rng, True)} has {_np(rng, False)} on it."
    elif form == 7:
        s = f"{_np(rng, False)} {verb} {rel} {_np(rng, True)}. On it lies {_np(rng, False)}."
    else:
        s = f"{rel} {_np(rng, True)} {verb} {_np(rng, False)} and {rel} {_np(rng, True)} {verb} {_np(rng, False)}."
    return s[0].upper() + s[1:]


def generate(n_sentences: int, seed: int = 7) -> str:
    """A paragraph-structured text of about n_sentences sentences."""
    rng = random.Random(seed)
    paragraphs, count = [], 0
    while count < n_sentences:
        para = []
        for _ in range(rng.randint(3, 8)):
            s = sentence(rng)
            para.append(s)
            count += s.count(". ") + 1
        paragraphs.append(" ".join(para))
    return "\n\n".join(paragraphs) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sentences", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    from avdt_compiler.diagnostics import Sink, Source
    from avdt_compiler.nlp import extract
    from avdt_compiler.nlp.spacy_model import PIPE_BATCH, collector_paused, load_pipeline, split_chunks
    from avdt_compiler.relations import load_registry

    text = generate(args.sentences)
    nlp, registry = load_pipeline(), load_registry()
    counted = []

    def spacy_only() -> None:
        n = 0
        with collector_paused():  # as `extract` runs its spaCy work
            for doc in nlp.pipe((piece for _, piece in split_chunks(text)), batch_size=PIPE_BATCH):
                n += sum(1 for _ in doc.sents)
        counted.append(n)

    def front_end() -> None:
        extract(Source("bench.txt", text), Sink(), registry)

    # Alternate the two and keep the best of each, in CPU time of this process (what other jobs on
    # a shared machine disturb least) and in wall time.
    cpu = {"spacy": float("inf"), "avdtc": float("inf")}
    wall = dict(cpu)
    for _ in range(args.repeat):
        for name, fn in (("spacy", spacy_only), ("avdtc", front_end)):
            c0, w0 = time.process_time(), time.perf_counter()
            fn()
            cpu[name] = min(cpu[name], time.process_time() - c0)
            wall[name] = min(wall[name], time.perf_counter() - w0)
    n = counted[0]
    print(f"text: {len(text):,} characters, {n:,} sentences (spaCy's count), best of {args.repeat}")
    for label, name in (("spaCy nlp.pipe", "spacy"), ("avdtc extract ", "avdtc")):
        print(
            f"{label}: {n / cpu[name]:7.1f} sentences/s CPU ({cpu[name]:.2f} s), "
            f"{n / wall[name]:7.1f} sentences/s wall ({wall[name]:.2f} s)"
        )
    print(
        f"ratio spaCy/avdtc: CPU {cpu['spacy'] / cpu['avdtc']:.2f}, wall {wall['spacy'] / wall['avdtc']:.2f}"
        "  (target >= 0.70)"
    )


if __name__ == "__main__":
    main()
