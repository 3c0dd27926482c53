"""Stage lsp: the pygls server — maps each request to a function of document, completion, hover, navigation, edits.

Documents sync incrementally; each version is analysed once, on demand, by the code `avdtc
check` runs (`document.analyse`). Diagnostics are pushed on open and after every change, a
moment after the last keystroke so that a burst of typing is analysed once.
"""

from __future__ import annotations

import asyncio
import os

from lsprotocol import types as t
from pygls.exceptions import JsonRpcException
from pygls.lsp.server import LanguageServer

from .. import __version__
from ..diagnostics import Diagnostic, Severity, Sink
from ..ir import Span
from . import completion, edits, hover, navigation
from .document import Analysis, analyse

DEBOUNCE = 0.05  # seconds after the last change before diagnostics are computed and pushed
SOURCE = "avdtc"
_SEVERITY = {
    Severity.ERROR: t.DiagnosticSeverity.Error,
    Severity.WARNING: t.DiagnosticSeverity.Warning,
    Severity.NOTE: t.DiagnosticSeverity.Information,
}
_KINDS = {
    "keyword": t.CompletionItemKind.Keyword,
    "relation": t.CompletionItemKind.Function,
    "id": t.CompletionItemKind.Variable,
    "part": t.CompletionItemKind.Constant,
    "noun": t.CompletionItemKind.Class,
    "value": t.CompletionItemKind.Value,
    "file": t.CompletionItemKind.File,
}


class RequestFailed(JsonRpcException):
    """LSP's RequestFailed (-32803): a request the server understood and refuses (a bad rename)."""

    CODE = -32803


class SceneServer(LanguageServer):
    """The server's state: the pipeline context (registry) and one analysis per open document."""

    def __init__(self) -> None:
        super().__init__("avdtc", __version__, text_document_sync_kind=t.TextDocumentSyncKind.Incremental)
        from ..pipeline import Context

        self.ctx = Context()
        self._analyses: dict[str, tuple[int | None, str, Analysis]] = {}  # uri → (version, text, analysis)
        self._pending: dict[str, asyncio.TimerHandle] = {}
        self._catalogs: dict[tuple, object] = {}

    def analysis(self, uri: str) -> Analysis:
        doc = self.workspace.get_text_document(uri)
        cached = self._analyses.get(uri)
        if cached is None or cached[0] != doc.version or cached[1] != doc.source:
            negotiated = self.workspace.position_encoding
            encoding = str(getattr(negotiated, "value", negotiated) or "utf-16")
            self._analyses[uri] = (doc.version, doc.source, analyse(doc.source, _path(doc), self.ctx, encoding))
        return self._analyses[uri][2]

    def catalog(self, analysis: Analysis):
        """The catalog a compile would use (the scene's asset folders over the built-ins), cached."""
        from ..catalog import Catalog, load_catalog
        from ..diagnostics import CompileError

        key = (tuple(analysis.ir.settings.assets), analysis.base_dir)
        if key not in self._catalogs:
            try:
                self._catalogs[key] = load_catalog((), list(key[0]), Sink(), analysis.base_dir)
            except CompileError:
                self._catalogs[key] = Catalog(base_dir=analysis.base_dir)
        return self._catalogs[key]

    def publish(self, uri: str) -> None:
        self._pending.pop(uri, None)
        if uri not in self.workspace.text_documents:
            return
        a = self.analysis(uri)
        self.text_document_publish_diagnostics(
            t.PublishDiagnosticsParams(
                uri=uri, version=self._analyses[uri][0], diagnostics=[to_lsp(d, a, uri) for d in a.diagnostics]
            )
        )

    def publish_soon(self, uri: str) -> None:
        if (handle := self._pending.pop(uri, None)) is not None:
            handle.cancel()
        self._pending[uri] = asyncio.get_running_loop().call_later(DEBOUNCE, self.publish, uri)


def _path(doc) -> str:
    """The file name diagnostics carry: the document's path, or its URI when it is not a file."""
    return doc.path if doc.uri.startswith("file:") else doc.uri


def rng(a: Analysis, span: Span | None) -> t.Range:
    if span is None:
        return t.Range(t.Position(0, 0), t.Position(0, 0))
    end = span.end if span.end > span.start else min(span.start + 1, len(a.text))
    (l1, c1), (l2, c2) = a.lines.position(span.start), a.lines.position(end)
    return t.Range(t.Position(l1, c1), t.Position(l2, c2))


def offset_of(a: Analysis, pos: t.Position) -> int:
    return a.lines.offset(pos.line, pos.character)


def to_lsp(d: Diagnostic, a: Analysis, uri: str) -> t.Diagnostic:
    """One checker diagnostic as the protocol's: notes with a span become related information."""
    related = [t.DiagnosticRelatedInformation(t.Location(uri, rng(a, n.span)), n.message) for n in d.notes if n.span]
    message = d.message + "".join(f"\nnote: {n.message}" for n in d.notes if n.span is None)
    return t.Diagnostic(
        range=rng(a, d.span),
        message=message,
        severity=_SEVERITY[d.severity],
        code=d.code or None,
        source=SOURCE,
        related_information=related or None,
    )


def edit(a: Analysis, e: navigation.Edit) -> t.TextEdit:
    return t.TextEdit(
        range=rng(a, Span(start=e.start, end=e.end))
        if e.end > e.start
        else t.Range(*[t.Position(*a.lines.position(e.start))] * 2),
        new_text=e.text,
    )


server = SceneServer()


@server.feature(t.INITIALIZED)
def initialized(ls: SceneServer, params: t.InitializedParams) -> None:
    # The first unknown noun loads WordNet (a second or more); do it now, not on the first keystroke.
    from ..catalog.index import lookup

    ls.thread_pool.submit(lookup, "avdtc warm up")


@server.feature(t.TEXT_DOCUMENT_DID_OPEN)
def did_open(ls: SceneServer, params: t.DidOpenTextDocumentParams) -> None:
    ls.publish(params.text_document.uri)


@server.feature(t.TEXT_DOCUMENT_DID_CHANGE)
def did_change(ls: SceneServer, params: t.DidChangeTextDocumentParams) -> None:
    ls.publish_soon(params.text_document.uri)


@server.feature(t.TEXT_DOCUMENT_DID_SAVE)
def did_save(ls: SceneServer, params: t.DidSaveTextDocumentParams) -> None:
    ls._catalogs.clear()  # an asset manifest or model file beside it may have changed too
    ls.publish(params.text_document.uri)


@server.feature(t.TEXT_DOCUMENT_DID_CLOSE)
def did_close(ls: SceneServer, params: t.DidCloseTextDocumentParams) -> None:
    uri = params.text_document.uri
    ls._analyses.pop(uri, None)
    if (handle := ls._pending.pop(uri, None)) is not None:
        handle.cancel()
    ls.text_document_publish_diagnostics(t.PublishDiagnosticsParams(uri=uri, diagnostics=[]))


@server.feature(t.TEXT_DOCUMENT_COMPLETION, t.CompletionOptions(trigger_characters=[":", " ", '"']))
def complete(ls: SceneServer, params: t.CompletionParams) -> t.CompletionList:
    a = ls.analysis(params.text_document.uri)
    offset = offset_of(a, params.position)
    ctx, found = completion.items(a, offset, ls.ctx.registry, ls.catalog(a))
    replace = (
        rng(a, Span(start=ctx.start, end=offset)) if offset > ctx.start else t.Range(params.position, params.position)
    )
    return t.CompletionList(
        is_incomplete=False,
        items=[
            t.CompletionItem(
                label=i.label,
                kind=_KINDS[i.kind],
                detail=i.detail or None,
                sort_text=f"{n:05d}",
                filter_text=i.insert or i.label,
                text_edit=t.TextEdit(replace, i.insert or i.label),
            )
            for n, i in enumerate(found)
        ],
    )


@server.feature(t.TEXT_DOCUMENT_HOVER)
def on_hover(ls: SceneServer, params: t.HoverParams) -> t.Hover | None:
    a = ls.analysis(params.text_document.uri)
    found = hover.hover_text(a, offset_of(a, params.position), ls.ctx.registry, ls.catalog(a))
    if found is None:
        return None
    word, text = found
    return t.Hover(contents=t.MarkupContent(kind=t.MarkupKind.Markdown, value=text), range=rng(a, word.span))


@server.feature(t.TEXT_DOCUMENT_DEFINITION)
def on_definition(ls: SceneServer, params: t.DefinitionParams) -> t.Location | None:
    a = ls.analysis(params.text_document.uri)
    span = navigation.definition(a, offset_of(a, params.position))
    return None if span is None else t.Location(params.text_document.uri, rng(a, span))


@server.feature(t.TEXT_DOCUMENT_REFERENCES)
def on_references(ls: SceneServer, params: t.ReferenceParams) -> list[t.Location]:
    a = ls.analysis(params.text_document.uri)
    spans = navigation.references(a, offset_of(a, params.position), params.context.include_declaration)
    return [t.Location(params.text_document.uri, rng(a, s)) for s in spans]


@server.feature(t.TEXT_DOCUMENT_PREPARE_RENAME)
def on_prepare_rename(ls: SceneServer, params: t.PrepareRenameParams):
    a = ls.analysis(params.text_document.uri)
    word = navigation.prepare_rename(a, offset_of(a, params.position))
    if word is None:
        return None
    return t.PrepareRenamePlaceholder(range=rng(a, word.span), placeholder=word.name)


@server.feature(t.TEXT_DOCUMENT_RENAME, t.RenameOptions(prepare_provider=True))
def on_rename(ls: SceneServer, params: t.RenameParams) -> t.WorkspaceEdit:
    a = ls.analysis(params.text_document.uri)
    try:
        found = navigation.rename(a, offset_of(a, params.position), params.new_name, ls.ctx.registry)
    except navigation.RenameRefused as exc:
        raise RequestFailed(str(exc)) from None
    return t.WorkspaceEdit(changes={params.text_document.uri: [edit(a, e) for e in found]})


@server.feature(t.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
def on_symbols(ls: SceneServer, params: t.DocumentSymbolParams) -> list[t.DocumentSymbol]:
    a = ls.analysis(params.text_document.uri)
    return [
        t.DocumentSymbol(
            name=s.name,
            detail=s.detail,
            kind=t.SymbolKind.Object,
            range=rng(a, s.line),
            selection_range=rng(a, s.selection),
        )
        for s in navigation.symbols(a)
    ]


@server.feature(t.TEXT_DOCUMENT_FORMATTING)
def on_formatting(ls: SceneServer, params: t.DocumentFormattingParams) -> list[t.TextEdit] | None:
    a = ls.analysis(params.text_document.uri)
    new = edits.formatted(a.text, a.path, ls.ctx)
    if new is None:  # like `avdtc fmt`: a file with a syntax error is never rewritten
        return None
    return [edit(a, e) for e in edits.formatting_edits(a.text, new, a.lines)]


@server.feature(t.TEXT_DOCUMENT_CODE_ACTION, t.CodeActionOptions(code_action_kinds=[t.CodeActionKind.QuickFix]))
def on_code_action(ls: SceneServer, params: t.CodeActionParams) -> list[t.CodeAction]:
    a = ls.analysis(params.text_document.uri)
    uri, out = params.text_document.uri, []
    for d in params.context.diagnostics:
        if d.source != SOURCE:
            continue
        start, end = offset_of(a, d.range.start), offset_of(a, d.range.end)
        for fix in edits.quick_fixes(a, start, end, d.message, str(d.code or ""), ls.ctx.registry):
            out.append(
                t.CodeAction(
                    title=fix.title,
                    kind=t.CodeActionKind.QuickFix,
                    diagnostics=[d],
                    is_preferred=fix.preferred or None,
                    edit=t.WorkspaceEdit(changes={uri: [edit(a, e) for e in fix.edits]}),
                )
            )
    return out


def main() -> int:
    """Serve over standard input and output until the client says exit."""
    os.environ.setdefault("MUJOCO_GL", "egl")  # never needed; set so an accidental import cannot open a display
    server.start_io()
    return 0
