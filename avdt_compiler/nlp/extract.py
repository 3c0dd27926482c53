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

from ..diagnostics import CompileError, Sink, Source
from ..ir import SceneIR, Span
from ..relations import Registry
from . import lexicon as lx
from .asides import fold_asides
from .block_meaning import Fact
from .blocks import cut_blocks
from .both_sides import both_sides_starts, split_both_sides
from .constructions import continue_depicted
from .coordination import join_sentence
from .discourse import Discourse
from .dress import (
    continue_held_outfits,
    continue_outfits,
    hand_worn_relations,
    on_worn_clothes,
    share_dressed_predicate,
    wear_layers,
)
from .language import Verdict, judge_words
from .link import Linker
from .nounphrase import read_items
from .phrases import PhraseMatcher, mark_relations
from .plain import plain_text
from .posi import read_facts
from .possessive import expand_possessive_sides
from .retag import mark_approximate_counts, mark_times, repair_tags
from .room import RoomReader
from .scene_ir import discourse_to_ir, header_line
from .spacy_model import ModelMissing, collector_paused, load_pipeline, parse
from .tokens import Sentence
from .written import mark_writing, report_writing

MAX_FOREIGN_WARNINGS = 10
LANG_CHECKS = ("error", "warn", "off")  # --lang-check (docs/architecture.md §11)


def extract(source: Source, sink: Sink, registry: Registry, lang_check: str = "error") -> SceneIR:
    """English text → Scene IR. Warnings (dropped nouns, negations, …) go to `sink`.

    `lang_check` says what a text that is not English is (nlp/language.py): "error" (the
    default) reports one error and raises CompileError, "warn" skips its non-English sentences
    with a warning each, "off" reads every sentence as English. Non-English sentences of an
    English text are skipped with a warning under "error" and "warn"."""
    with collector_paused():
        return _extract(source, sink, registry, lang_check)


def _extract(source: Source, sink: Sink, registry: Registry, lang_check: str) -> SceneIR:
    if not source.text.strip():
        sink.warning("the text is empty; the scene has no objects", None, code="nlp-empty")  # nothing to point at
        return SceneIR(header=[header_line(source.name)])
    try:
        nlp = load_pipeline()
    except ModelMissing as exc:
        sink.error(str(exc), code="nlp-model")
        raise CompileError() from exc
    matcher = PhraseMatcher.of(registry)
    state = Discourse(registry)
    linker = Linker(state, sink)
    rooms = RoomReader(sink, registry)
    foreign: list[tuple[Sentence, Verdict]] = []
    sentences, blocks = 0, itertools.count()
    for sentence in parse(plain_text(source.text, sink), nlp):
        sentences += 1
        verdict = judge_words([w.text for w in sentence.words])
        if lang_check != "off" and not verdict.english:  # the option's value, not the relation `off`
            foreign.append((sentence, verdict))
            continue
        expand_possessive_sides(sentence.words, matcher.phrase_set)
        rooms.read(sentence)
        marks = rooms.mark_mounting(sentence.words, mark_relations(sentence.words, matcher), registry)
        linker.start_sentence(sentence.comment)
        for fact in analyse_sentence(sentence, marks, registry, sink, blocks, verdict.english):
            linker.link(fact)
        linker.end_sentence()
    if foreign:
        _report_foreign(sink, foreign, sentences, lang_check)
    if not state.objects:
        sink.warning(
            "no objects found in the text; the scene is empty",
            Span(start=0, end=len(source.text)),
            code="nlp-no-objects",
        )
    return rooms.finish(discourse_to_ir(state, source.name))


def analyse_sentence(
    sentence: Sentence, marks, registry: Registry, sink: Sink, blocks=None, english: bool = True
) -> list[Fact]:
    """The facts of one sentence, joined across its blocks; construction facts come last.
    `blocks` numbers the blocks through the whole text. In an `english` sentence, words of another
    language are foreign words (nlp/written.py); a sentence read as English by --lang-check off
    that is not has its words read as English ones."""
    by_first = {m.first: m for m in marks}
    blocks = blocks if blocks is not None else itertools.count()
    report_writing(mark_writing(sentence.words, foreign=english), sentence.words, sink)
    read, extras = [], []
    mark_approximate_counts(sentence.words)
    mark_times(sentence.words)
    for block in cut_blocks(sentence.words, marks, registry):
        repair_tags(block)
        items = read_items(block.words, by_first, next(blocks))
        main, *more = read_facts(items, block.span, block.has_verb, registry, sentence.words)
        main.after_and, main.and_right_before = block.after_and, block.and_right_before
        main.opens_with = bool(block.words) and block.words[0].lower == "with"
        read.append((block, main))
        extras.extend(more)
    mains = fold_asides(sentence.words, read, sink)
    mains = continue_held_outfits(
        continue_outfits(continue_depicted(mains, extras, sentence.words), registry, sentence.words), extras
    )
    mains = hand_worn_relations(mains, registry)
    wear_layers(mains, extras, registry)
    on_worn_clothes(mains, extras, registry)
    mains = share_dressed_predicate(mains, registry, sentence.words)
    facts = split_both_sides(
        join_sentence(mains, extras, sink, registry), both_sides_starts(sentence.words, marks), registry
    )
    facts = _with_lists_before_their_pronouns(facts)
    lowers = {w.lower for w in sentence.words}
    if "neither" in lowers and "nor" in lowers:  # "Neither the lamp nor the clock is on the desk."
        for fact in facts:
            for r in fact.relations:
                r.negated = True
    return facts


def _with_lists_before_their_pronouns(facts: list[Fact]) -> list[Fact]:
    """ "a long table with benches, and people sitting at them": construction facts come last, so
    "them" in a later block would find only the table; the construction fact of the nearest plural
    written before the pronoun ("benches") is moved right before the fact that says it."""
    out = list(facts)
    for fact in list(out):
        pronoun = next(
            (s for r in fact.relations for s in r.supporters if s.pronoun in lx.PRONOUNS_PLURAL and not s.lemma), None
        )
        if pronoun is None:
            continue
        at = out.index(fact)
        if any(_plural_before(f, pronoun.first) for f in out[:at]):
            continue  # a plural said before it is seen already
        later = [f for f in out[at + 1 :] if f.span.end <= pronoun.span.start and _plural_before(f, pronoun.first)]
        if not later:
            continue
        nearest = max(later, key=lambda f: max(np.last for np in f.dependents))
        out.remove(nearest)
        out.insert(at, nearest)
    return out


def _plural_before(fact: Fact, first: int) -> bool:
    return any((np.plural or (np.count or 1) > 1) and np.last < first and not np.pronoun for np in fact.dependents)


def _report_foreign(sink: Sink, foreign: list[tuple[Sentence, Verdict]], sentences: int, lang_check: str) -> None:
    """An error when most sentences are not English and `lang_check` is "error" (raises
    CompileError); else a warning per skipped sentence, the tenth saying that more go unsaid."""
    if lang_check == "error" and 2 * len(foreign) > sentences:
        languages = [v.language for _, v in foreign if v.language]
        like = f" (it looks like {max(set(languages), key=languages.count)})" if languages else ""
        first = foreign[0][0]
        sink.error(
            f"the text is not English{like}: {len(foreign)} of its {sentences} sentences are not; avdtc reads "
            "English descriptions (--lang-check warn skips the sentences that are not English instead)",
            Span(start=first.start, end=foreign[-1][0].end),
            code="nlp-not-english",
        )
        raise CompileError()
    for n, (sentence, verdict) in enumerate(foreign, 1):
        like = f" (it looks like {verdict.language})" if verdict.language else ""
        if n < MAX_FOREIGN_WARNINGS:
            sink.warning(
                f"this sentence does not look like English{like}; it is skipped", sentence.span, code="nlp-not-english"
            )
        elif n == MAX_FOREIGN_WARNINGS:
            sink.warning(
                f"this sentence does not look like English either{like}; it and {len(foreign) - n} more such "
                "sentences are skipped without more warnings",
                sentence.span,
                code="nlp-not-english",
            )
