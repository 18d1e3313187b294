"""``sctc lsp``: the language server over stdio (pygls). Diagnostics on open and change with
the CLI's codes and ranges, hover, go to definition, completion, document symbols and
formatting (``sctc fmt``); the knowledge is in :mod:`sctc.lsp.analysis`."""

from __future__ import annotations

from pathlib import Path
from urllib.parse import unquote, urlparse

from sctc.lsp import analysis as AN

_KINDS = {"phase": "Function", "block": "Function", "skill": "Class", "frame": "Variable"}
_COMPLETION = {
    "frame": "Field",
    "phase": "Function",
    "block": "Function",
    "channel": "Variable",
    "role": "Variable",
    "unit": "Unit",
    "keyword": "Keyword",
    "field": "Field",
}


def _path(uri: str) -> str:
    u = urlparse(uri)
    return unquote(u.path) if u.scheme == "file" else uri


def _uri(path: str) -> str:
    return Path(path).resolve().as_uri()


def _range(types, span, lines: list[str] | None = None):
    """An LSP range (0-based) of a 1-based span; a span without an end covers its word."""
    line = max(0, span.line - 1)
    col = max(0, span.column - 1)
    if span.end_line:
        end = types.Position(line=span.end_line - 1, character=max(0, span.end_column - 1))
    else:
        width = 1
        if lines is not None and line < len(lines):
            rest = lines[line][col:]
            m = AN._WORD.match(rest)
            width = len(m.group(0)) if m else max(1, len(rest.rstrip()))
        end = types.Position(line=line, character=col + width)
    return types.Range(start=types.Position(line=line, character=col), end=end)


def build_server():
    """The pygls server with sctc's features registered."""
    from lsprotocol import types
    from pygls.lsp.server import LanguageServer

    from sctc import __version__

    server = LanguageServer("sctc", __version__)
    docs: dict[str, AN.Document] = {}

    def refresh(uri: str) -> AN.Document:
        text = server.workspace.get_text_document(uri).source
        doc = AN.analyse(_path(uri), text)
        docs[uri] = doc
        me = Path(doc.path).resolve()
        out = []
        lines = doc.lines
        for d in doc.diagnostics:
            if d.span is None or Path(d.span.path).resolve() != me:
                continue
            sev = types.DiagnosticSeverity.Error if d.is_error else types.DiagnosticSeverity.Warning
            msg = d.message + (f"\nhint: {d.hint}" if d.hint else "")
            out.append(
                types.Diagnostic(
                    range=_range(types, d.span, lines),
                    message=msg,
                    severity=sev,
                    code=d.code,
                    source="sctc",
                )
            )
        server.text_document_publish_diagnostics(
            types.PublishDiagnosticsParams(uri=uri, diagnostics=out)
        )
        return doc

    def doc_of(uri: str) -> AN.Document:
        return docs.get(uri) or refresh(uri)

    @server.feature(types.TEXT_DOCUMENT_DID_OPEN)
    def did_open(ls, params: types.DidOpenTextDocumentParams):
        refresh(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_CHANGE)
    def did_change(ls, params: types.DidChangeTextDocumentParams):
        refresh(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_DID_SAVE)
    def did_save(ls, params: types.DidSaveTextDocumentParams):
        refresh(params.text_document.uri)

    @server.feature(types.TEXT_DOCUMENT_HOVER)
    def hover(ls, params: types.HoverParams):
        doc = doc_of(params.text_document.uri)
        p = params.position
        text = AN.hover(doc, p.line + 1, p.character + 1)
        if text is None:
            return None
        return types.Hover(contents=types.MarkupContent(kind=types.MarkupKind.Markdown, value=text))

    @server.feature(types.TEXT_DOCUMENT_DEFINITION)
    def definition(ls, params: types.DefinitionParams):
        doc = doc_of(params.text_document.uri)
        p = params.position
        span = AN.definition(doc, p.line + 1, p.character + 1)
        if span is None:
            return None
        return types.Location(uri=_uri(span.path), range=_range(types, span))

    @server.feature(
        types.TEXT_DOCUMENT_COMPLETION, types.CompletionOptions(trigger_characters=["."])
    )
    def completion(ls, params: types.CompletionParams):
        doc = doc_of(params.text_document.uri)
        p = params.position
        # completion runs on the latest text, which may not parse: take the buffer's lines
        text = ls.workspace.get_text_document(params.text_document.uri).source
        doc = AN.Document(doc.path, text, doc.diagnostics, doc.module, doc.modules, doc.roles)
        kinds = types.CompletionItemKind
        items = [
            types.CompletionItem(
                label=label, detail=kind, kind=getattr(kinds, _COMPLETION.get(kind, "Text"))
            )
            for label, kind in AN.completions(doc, p.line + 1, p.character + 1)
        ]
        return types.CompletionList(is_incomplete=False, items=items)

    @server.feature(types.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
    def document_symbol(ls, params: types.DocumentSymbolParams):
        doc = doc_of(params.text_document.uri)
        out = []
        for s in AN.symbols(doc):
            r = _range(types, s.span, doc.lines)
            kind = getattr(types.SymbolKind, _KINDS.get(s.kind, "Variable"))
            out.append(
                types.DocumentSymbol(
                    name=s.name, kind=kind, range=r, selection_range=r, detail=s.detail
                )
            )
        return out

    @server.feature(types.TEXT_DOCUMENT_FORMATTING)
    def formatting(ls, params: types.DocumentFormattingParams):
        doc = refresh(params.text_document.uri)
        new = AN.formatted(doc)
        if new is None or new == doc.text:
            return []
        n = len(doc.lines)
        end = types.Position(line=n + 1, character=0)
        whole = types.Range(start=types.Position(line=0, character=0), end=end)
        return [types.TextEdit(range=whole, new_text=new)]

    return server


def main() -> int:
    """Serve over stdin/stdout until the client exits."""
    build_server().start_io()
    return 0
