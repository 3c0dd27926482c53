// The VS Code client of `avdtc lsp`: starts the server from the configured Python environment
// and hands it every .scene document. All the language smarts live in the server.
"use strict";

const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");

let client;

function serverCommand() {
  const config = vscode.workspace.getConfiguration("avdtc.server");
  const avdtc = config.get("path");
  if (avdtc) {
    return { command: avdtc, args: ["lsp"] };
  }
  const python = config.get("python");
  if (python) {
    return { command: python, args: ["-m", "avdt_compiler", "lsp"] };
  }
  return { command: "avdtc", args: ["lsp"] };
}

async function start() {
  const run = { ...serverCommand(), transport: TransportKind.stdio };
  client = new LanguageClient("avdtc", "avdtc scene language", { run, debug: run }, {
    documentSelector: [{ language: "scene" }],
    synchronize: { fileEvents: vscode.workspace.createFileSystemWatcher("**/{*.scene,assets.toml}") },
  });
  await client.start();
}

async function activate(context) {
  context.subscriptions.push(vscode.workspace.onDidChangeConfiguration(async (event) => {
    if (event.affectsConfiguration("avdtc.server") && client) {
      await client.stop();
      await start();
    }
  }));
  try {
    await start();
  } catch (err) {
    vscode.window.showErrorMessage(`avdtc lsp did not start (${err}); set avdtc.server.path or avdtc.server.python ` +
      "to an environment with `pip install 'avdt-compiler[lsp]'`.");
  }
}

async function deactivate() {
  if (client) {
    await client.stop();
  }
}

module.exports = { activate, deactivate };
