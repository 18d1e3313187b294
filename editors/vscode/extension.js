// Starts `sctc lsp` (the command in the `sctc.command` setting) for .sct files.
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const [command, ...args] = vscode.workspace.getConfiguration("sctc").get("command");
  client = new LanguageClient(
    "sctc",
    "sctc language server",
    { command, args },
    { documentSelector: [{ scheme: "file", language: "sct" }] }
  );
  client.start();
  context.subscriptions.push({ dispose: () => client && client.stop() });
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
