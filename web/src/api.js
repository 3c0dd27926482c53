// The page's side of the avdtc serve API (avdt_compiler/serve/app.py): JSON over fetch, and the
// server-sent events that announce each new version.

async function send(method, url, body) {
  const resp = await fetch(url, {
    method,
    headers: body === undefined ? {} : { "Content-Type": "application/json" },
    body: body === undefined ? undefined : JSON.stringify(body),
    cache: "no-store",
  });
  let data = null;
  try {
    data = await resp.json();
  } catch (_) {
    data = null;
  }
  return { status: resp.status, data };
}

export const getScene = () => send("GET", "/api/scene");
export const putScene = (text, version) => send("PUT", "/api/scene", { text, version });
export const postPin = (pin) => send("POST", "/api/pin", pin);
export const glbUrl = (version) => `/api/scene.glb?v=${version}`;

export function onVersions(callback) {
  const source = new EventSource("/api/events");
  source.onmessage = (event) => {
    try {
      callback(JSON.parse(event.data).version);
    } catch (_) {
      /* a malformed event is ignored */
    }
  };
  return source;
}
