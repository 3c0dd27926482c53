"""English front end: `extract`, the whole of paper §3 from English text to Scene IR.

    text ──parse (spaCy, in chunks)──▶ sentences
         ──mark_relations──▶ relation phrases retagged (Fig. 4)
         ──cut_blocks──▶ blocks ──repair_tags──▶ the model's known mis-tags undone
         ──read_items──▶ noun POSIs (nounphrase)
         ──read_facts──▶ with / of / has facts (constructions), roles and reordering (posi)
         ──join_sentence──▶ coordinated nouns and shared dependents rejoined
         ──Linker.link──▶ objects and relations (Table 1) ──discourse_to_ir──▶ SceneIR

The sentences stream through one `Discourse` state, so memory and time are linear in the text
and a long text's later chunks still refer to objects of the earlier ones. User input never
raises: problems are warnings in the sink, with spans into the English text.
"""

from __future__ import annotations

import itertools
import unicodedata

from ..diagnostics import CompileError, Sink, Source
from ..ir import SceneIR, Span
from ..relations import Registry
from .block_meaning import Fact
from .blocks import cut_blocks
from .both_sides import both_sides_starts, split_both_sides
from .coordination import join_sentence
from .discourse import Discourse
from .dress import continue_outfits
from .link import Linker
from .nounphrase import read_items
from .phrases import PhraseMatcher, mark_relations
from .posi import read_facts
from .possessive import expand_possessive_sides
from .retag import repair_tags
from .room import RoomReader
from .scene_ir import discourse_to_ir, header_line
from .spacy_model import ModelMissing, load_pipeline, parse
from .tokens import Sentence, Word

MAX_FOREIGN_WARNINGS = 10


def extract(source: Source, sink: Sink, registry: Registry) -> SceneIR:
    """English text → Scene IR. Warnings (dropped nouns, negations, …) go to `sink`."""
    if not source.text.strip():
        sink.warning("the text is empty; the scene has no objects", None, code="nlp-empty")  # nothing to point at
        return SceneIR(header=[header_line(source.name)])
    try:
        nlp = load_pipeline()
    except ModelMissing as exc:
        sink.error(str(exc), code="nlp-model")
        raise CompileError() from exc
    matcher = PhraseMatcher(registry)
    state = Discourse(registry)
    linker = Linker(state, sink)
    rooms = RoomReader(sink, registry)
    foreign, blocks = 0, itertools.count()
    for sentence in parse(source.text, nlp):
        expand_possessive_sides(sentence.words, matcher.phrase_set)
        rooms.read(sentence)
        marks = rooms.mark_mounting(sentence.words, mark_relations(sentence.words, matcher), registry)
        if not looks_english(sentence.words):
            foreign += 1
            _warn_foreign(sink, sentence, foreign)
            continue
        linker.start_sentence(sentence.comment)
        for fact in analyse_sentence(sentence, marks, registry, sink, blocks):
            linker.link(fact)
    if not state.objects:
        sink.warning(
            "no objects found in the text; the scene is empty",
            Span(start=0, end=len(source.text)),
            code="nlp-no-objects",
        )
    return rooms.finish(discourse_to_ir(state, source.name))


def analyse_sentence(sentence: Sentence, marks, registry: Registry, sink: Sink, blocks=None) -> list[Fact]:
    """The facts of one sentence, joined across its blocks; construction facts come last.
    `blocks` numbers the blocks through the whole text."""
    by_first = {m.first: m for m in marks}
    blocks = blocks if blocks is not None else itertools.count()
    mains, extras = [], []
    for block in cut_blocks(sentence.words, marks, registry):
        repair_tags(block)
        items = read_items(block.words, by_first, next(blocks))
        main, *more = read_facts(items, block.span, block.has_verb, registry, sentence.words)
        main.after_and = block.after_and
        mains.append(main)
        extras.extend(more)
    mains = continue_outfits(mains, registry)
    facts = split_both_sides(
        join_sentence(mains, extras, sink, registry), both_sides_starts(sentence.words, marks), registry
    )
    lowers = {w.lower for w in sentence.words}
    if "neither" in lowers and "nor" in lowers:  # "Neither the lamp nor the clock is on the desk."
        for fact in facts:
            for r in fact.relations:
                r.negated = True
    return facts


def looks_english(words: list[Word]) -> bool:
    """False for a sentence in another script, or with several words and no English function word."""
    alpha = [w for w in words if any(c.isalpha() for c in w.text)]
    if not alpha:
        return True
    latin = sum(1 for w in alpha if w.text.isascii() or all(_is_latin(c) for c in w.text if c.isalpha()))
    if 2 * latin < len(alpha):
        return False
    return len(alpha) < 4 or any(w.is_stop or w.relation for w in alpha)


def _is_latin(ch: str) -> bool:
    return ch.isascii() or unicodedata.name(ch, "").startswith("LATIN")


def _warn_foreign(sink: Sink, sentence: Sentence, n: int) -> None:
    if n < MAX_FOREIGN_WARNINGS:
        sink.warning("this sentence does not look like English; it is skipped", sentence.span, code="nlp-not-english")
    elif n == MAX_FOREIGN_WARNINGS:
        sink.warning(
            "this sentence does not look like English either; it and any further such "
            "sentences are skipped without more warnings",
            sentence.span,
            code="nlp-not-english",
        )
