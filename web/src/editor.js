// The .scene text in CodeMirror 6: highlighting of the scene language, the server's diagnostics on
// their lines, and the line of the cursor reported so that the view can select its object.
import { basicSetup } from "codemirror";
import { EditorView, Decoration } from "@codemirror/view";
import { EditorState, StateEffect, StateField, Annotation } from "@codemirror/state";
import { setDiagnostics, lintGutter } from "@codemirror/lint";
import { StreamLanguage, HighlightStyle, syntaxHighlighting } from "@codemirror/language";
import { tags } from "@lezer/highlight";

const KEYWORDS = new Set(["scene", "seed", "distance", "jitter", "ground", "assets", "color", "colour", "size",
  "dims", "material", "model", "at", "yaw"]);

// A line-oriented tokenizer: comments, the keywords, numbers with units, the id at the line start.
const sceneLanguage = StreamLanguage.define({
  startState: () => ({}),
  token(stream) {
    if (stream.eatSpace()) return null;
    if (stream.peek() === "#") {
      stream.skipToEnd();
      return "comment";
    }
    if (stream.match(/^"(?:[^"\\]|\\.)*"?/)) return "string";
    if (stream.match(/^x\d+\b/)) return "number";
    if (stream.match(/^[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?(?:m|cm|mm|deg|°)?/i)) return "number";
    const atStart = stream.sol() || stream.string.slice(0, stream.pos).trim() === "";
    if (stream.match(/^[^\W\d]\w*/u)) {
      const word = stream.current();
      if (KEYWORDS.has(word)) return "keyword";
      return atStart ? "variableName.definition" : "variableName";
    }
    stream.next();
    return null;
  },
});

const highlight = HighlightStyle.define([
  { tag: tags.comment, color: "#6a737d", fontStyle: "italic" },
  { tag: tags.keyword, color: "#8250df" },
  { tag: tags.number, color: "#0550ae" },
  { tag: tags.string, color: "#0a3069" },
  { tag: tags.definition(tags.variableName), color: "#953800", fontWeight: "bold" },
]);

// The line of the object selected in the view, shown as a highlighted line.
const setSelectedLine = StateEffect.define();
const selectedLine = StateField.define({
  create: () => Decoration.none,
  update(deco, tr) {
    deco = deco.map(tr.changes);
    for (const e of tr.effects) {
      if (e.is(setSelectedLine)) {
        deco = e.value == null ? Decoration.none
          : Decoration.set([Decoration.line({ class: "cm-picked" }).range(tr.state.doc.line(e.value).from)]);
      }
    }
    return deco;
  },
  provide: (f) => EditorView.decorations.from(f),
});

export const fromServer = Annotation.define(); // a change the server made: not sent back

export function createEditor(parent, { onEdit, onLine }) {
  let lastLine = null;
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc: "",
      extensions: [
        basicSetup,
        lintGutter(),
        sceneLanguage,
        syntaxHighlighting(highlight),
        selectedLine,
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !u.transactions.some((t) => t.annotation(fromServer))) onEdit(u.state.doc.toString());
          if (u.selectionSet && u.transactions.some((t) => t.isUserEvent("select"))) {
            const line = u.state.doc.lineAt(u.state.selection.main.head).number;
            if (line !== lastLine) {
              lastLine = line;
              onLine(line);
            }
          }
        }),
      ],
    }),
  });

  return {
    view,
    text: () => view.state.doc.toString(),
    // Take the server's version of the text: only the changed middle is replaced, so the cursor,
    // the scroll position and the picked line stay where they were.
    setText(text) {
      const old = view.state.doc.toString();
      if (old === text) return;
      let a = 0;
      while (a < old.length && a < text.length && old[a] === text[a]) a++;
      let b = 0;
      while (b < old.length - a && b < text.length - a && old[old.length - 1 - b] === text[text.length - 1 - b]) b++;
      view.dispatch({
        changes: { from: a, to: old.length - b, insert: text.slice(a, text.length - b) },
        annotations: fromServer.of(true),
      });
    },
    setDiagnostics(diagnostics, text) {
      const doc = view.state.doc;
      const toUnits = codePointsToUnits(text);
      const items = diagnostics.map((d) => {
        let from = d.start != null ? toUnits(d.start) : 0;
        let to = d.end != null ? toUnits(d.end) : from;
        from = Math.min(from, doc.length);
        to = Math.max(from, Math.min(to, doc.length));
        return { from, to, severity: d.severity === "note" ? "info" : d.severity, message: d.message };
      });
      view.dispatch(setDiagnostics(view.state, items));
    },
    selectLine(line) {
      if (line == null || line < 1 || line > view.state.doc.lines) {
        view.dispatch({ effects: setSelectedLine.of(null) });
        return;
      }
      const l = view.state.doc.line(line);
      lastLine = line;
      view.dispatch({ effects: [setSelectedLine.of(line), EditorView.scrollIntoView(l.from, { y: "center" })] });
    },
  };
}

// The server counts code points; CodeMirror counts UTF-16 units.
function codePointsToUnits(text) {
  const units = [];
  let u = 0;
  for (const ch of text) {
    units.push(u);
    u += ch.length;
  }
  units.push(u);
  return (cp) => units[Math.max(0, Math.min(cp, units.length - 1))];
}
