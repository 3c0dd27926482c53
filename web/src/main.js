// The page of `avdtc serve`: the .scene text beside the settled stage. Typing recompiles after a
// pause; the view keeps the last good stage while the text has errors; picking an object selects
// its line and the reverse; dragging or turning an object writes its pins; a button re-rolls the seed.
import { getScene, putScene, postPin, glbUrl, onVersions } from "./api.js";
import { createEditor } from "./editor.js";
import { createView } from "./view.js";

const PAUSE_MS = 350; // typing pause before a recompile

const state = { version: 0, stageVersion: null, objects: [], pending: null, sending: false, dirty: false };
const status = document.getElementById("status");
const problems = document.getElementById("problems");

function say(text, kind = "") {
  status.textContent = text;
  status.className = kind;
}

const editor = createEditor(document.getElementById("editor"), {
  onEdit(text) {
    state.dirty = true;
    clearTimeout(state.pending);
    state.pending = setTimeout(() => send(text), PAUSE_MS);
    say("editing…");
  },
  onLine(line) {
    const obj = state.objects.find((o) => o.line === line);
    view.select(obj ? obj.key : null);
    showPicked(obj);
  },
});

const view = createView(document.getElementById("stage"), {
  onPick(key) {
    const obj = state.objects.find((o) => o.key === key);
    editor.selectLine(obj ? obj.line : null);
    showPicked(obj);
  },
  async onPin(key, at, yaw) {
    const obj = state.objects.find((o) => o.key === key);
    if (!obj) return;
    const counted = state.objects.filter((o) => o.id === obj.id).length > 1;
    const body = { id: obj.id, at, yaw, version: state.version };
    if (counted) body.instance = obj.instance;
    say(`pinning ${obj.key}…`);
    const { status: code, data } = await postPin(body);
    if (code === 200) {
      show(data, true);
      say(`pinned ${obj.key}`, "ok");
    } else {
      say(`pin refused (${code}): ${data && data.error}`, "error");
      await reload();
    }
  },
});

// The header names the selected object, whichever side selected it (the view or the cursor).
function showPicked(obj) {
  document.getElementById("picked").textContent = obj ? `${obj.key} — ${obj.kind}` : "";
}

// Apply an answer of the server: text (unless the user typed since), diagnostics, stage.
async function show(doc, replaceText) {
  state.version = doc.version;
  state.objects = doc.objects;
  if (replaceText && editor.text() !== doc.text) editor.setText(doc.text);
  editor.setDiagnostics(doc.diagnostics, doc.text);
  const errors = doc.diagnostics.filter((d) => d.severity === "error");
  problems.replaceChildren(...doc.diagnostics.map((d) => {
    const li = document.createElement("li");
    li.className = d.severity;
    li.textContent = `${d.line ? `${d.line}:${d.column}` : "—"} ${d.severity}: ${d.message}`;
    if (d.line) li.onclick = () => editor.selectLine(d.line);
    return li;
  }));
  document.getElementById("version").textContent = `version ${doc.version}` + (doc.compile_ms != null ? ` · ${doc.compile_ms} ms` : "");
  if (doc.stage_version != null && doc.stage_version !== state.stageVersion) {
    state.stageVersion = doc.stage_version;
    try {
      const n = await view.load(glbUrl(doc.stage_version), doc.ground);
      document.body.dataset.stage = String(doc.stage_version); // tests wait for this
      document.body.dataset.objects = String(n);
    } catch (err) {
      say(`cannot load the stage: ${err}`, "error");
    }
  }
  if (errors.length) say(`${errors.length} error(s): the view shows the last version that compiled`, "error");
  else say("up to date", "ok");
}

async function send(text) {
  if (state.sending) { // one request at a time; the newest text goes next
    clearTimeout(state.pending);
    state.pending = setTimeout(() => send(editor.text()), PAUSE_MS);
    return;
  }
  state.sending = true;
  say("compiling…");
  try {
    const { status: code, data } = await putScene(text, state.version);
    if (code === 200) {
      state.dirty = editor.text() !== text;
      await show(data, false);
    } else if (code === 409) {
      say("the file changed on disk: loaded that version (your last edit was not saved)", "error");
      state.dirty = false;
      await reload();
    } else {
      say(`not saved (${code}): ${data && data.error}`, "error");
    }
  } finally {
    state.sending = false;
  }
}

async function reload() {
  const { status: code, data } = await getScene();
  if (code === 200) await show(data, true);
}

// A new seed: the scene line's `seed N` (or a new scene line after the header comments).
document.getElementById("reroll").onclick = () => {
  const seed = Math.floor(Math.random() * 100000);
  const lines = editor.text().split("\n");
  const i = lines.findIndex((l) => /^scene\b/.test(l));
  if (i >= 0) {
    lines[i] = /\bseed\s+\d+/.test(lines[i]) ? lines[i].replace(/\bseed\s+\d+/, `seed ${seed}`)
      : lines[i].replace(/^scene\b(\s+(?!seed|distance|jitter|ground|assets)[^\s#]+)?/, (m) => `${m} seed ${seed}`);
  } else {
    let j = 0;
    while (j < lines.length && lines[j].startsWith("#")) j++;
    lines.splice(j, 0, `scene seed ${seed}`, ...(j < lines.length && lines[j] !== "" ? [""] : []));
  }
  const text = lines.join("\n");
  editor.setText(text);
  clearTimeout(state.pending);
  send(text);
};

const modeButton = document.getElementById("mode");
modeButton.onclick = () => {
  const next = modeButton.dataset.mode === "rotate" ? "translate" : "rotate";
  modeButton.dataset.mode = next;
  modeButton.textContent = next === "rotate" ? "Gizmo: turn" : "Gizmo: move";
  view.setMode(next);
};

document.getElementById("unselect").onclick = () => {
  view.select(null);
  editor.selectLine(null);
  showPicked(null);
};

onVersions(async (version) => {
  if (version > state.version && !state.sending && !state.dirty) await reload();
});

window.avdtc = { state, view, editor, reload }; // for tests and the curious
reload();
