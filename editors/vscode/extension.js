// The VS Code client of btgc: starts `btgc lsp` on stdio for .btg files. Everything else
// (diagnostics, hover, navigation, completion, quick fixes, formatting) comes from the server.
'use strict';

const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

let client;

function serverOptions() {
  const config = vscode.workspace.getConfiguration('btgc');
  const command = config.get('path') || 'btgc';
  const args = ['lsp'];
  for (const dir of config.get('importDirs') || []) args.push('-I', dir);
  return { command, args, transport: TransportKind.stdio };
}

async function activate(context) {
  client = new LanguageClient('btgc', 'btgc language server', serverOptions(), {
    documentSelector: [{ language: 'btg' }],
    synchronize: { fileEvents: vscode.workspace.createFileSystemWatcher('**/*.btg') },
  });
  context.subscriptions.push(vscode.commands.registerCommand('btgc.restartServer', () => client.restart()));
  await client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
