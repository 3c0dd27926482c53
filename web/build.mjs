// Bundles src/main.js (three.js, CodeMirror 6) into ../avdt_compiler/serve/static/app.js and lists
// the licences of every npm package that went into it in ../avdt_compiler/serve/static/LICENSES.txt.
import * as esbuild from "esbuild";
import fs from "node:fs";
import path from "node:path";

const out = path.resolve("../avdt_compiler/serve/static");
const result = await esbuild.build({
  entryPoints: ["src/main.js"],
  bundle: true,
  minify: true,
  format: "esm",
  target: "es2020",
  legalComments: "none",
  metafile: true,
  outfile: path.join(out, "app.js"),
});

const packages = new Map();
for (const input of Object.keys(result.metafile.inputs)) {
  const m = input.match(/node_modules\/((?:@[^/]+\/)?[^/]+)\//);
  if (m) packages.set(m[1], path.join("node_modules", m[1]));
}
const lines = ["Licences of the npm packages bundled into app.js (built by `make web` from web/package.json).", ""];
for (const [name, dir] of [...packages].sort()) {
  const meta = JSON.parse(fs.readFileSync(path.join(dir, "package.json"), "utf8"));
  const file = fs.readdirSync(dir).find((f) => /^(licen[cs]e|copying)/i.test(f));
  lines.push(`${"=".repeat(78)}`, `${name} ${meta.version} — ${meta.license}`, `${"=".repeat(78)}`);
  lines.push(file ? fs.readFileSync(path.join(dir, file), "utf8").trim() : `(no licence file; package.json says ${meta.license})`, "");
}
fs.writeFileSync(path.join(out, "LICENSES.txt"), lines.join("\n") + "\n");
console.log(`app.js ${(fs.statSync(path.join(out, "app.js")).size / 1024).toFixed(0)} KiB from ${packages.size} packages`);
