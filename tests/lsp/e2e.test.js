// End-to-end: a real LSP client (vscode-languageserver-protocol over vscode-jsonrpc, from npm)
// drives `btgc lsp` as a subprocess through a realistic session on examples/blocks.btg: open,
// edit into an error, see the diagnostic, apply its quick fix, see it clear, hover, go to
// definition, rename, format. Then the latency of diagnostics on a 5,000-line domain.
//
//   BTGC=build/btgc BTGC_SOURCE_ROOT=. node tests/lsp/e2e.test.js
'use strict';

const assert = require('assert');
const childProcess = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const lsp = require('vscode-languageserver-protocol/node');

const btgc = process.env.BTGC;
const root = process.env.BTGC_SOURCE_ROOT;
assert(btgc && root, 'set BTGC (the btgc executable) and BTGC_SOURCE_ROOT');

const uriOf = (file) => 'file://' + file.split(path.sep).map(encodeURIComponent).join('/');

// The position of the `occurrence`-th `needle` in `text` (ASCII texts: characters are bytes).
function positionOf(text, needle, occurrence = 0) {
  let at = -1;
  for (let i = 0; i <= occurrence; ++i) {
    at = text.indexOf(needle, at + 1);
    assert(at >= 0, `'${needle}' #${occurrence} is not in the text`);
  }
  const before = text.slice(0, at);
  const line = before.split('\n').length - 1;
  return { line, character: at - (before.lastIndexOf('\n') + 1) };
}
function offsetOf(text, position) {
  const lines = text.split('\n');
  let offset = 0;
  for (let i = 0; i < position.line; ++i) offset += lines[i].length + 1;
  return offset + position.character;
}
// Applies LSP TextEdits (non-overlapping) to a text.
function applyEdits(text, edits) {
  const sorted = [...edits].sort((a, b) => offsetOf(text, b.range.start) - offsetOf(text, a.range.start));
  for (const e of sorted)
    text = text.slice(0, offsetOf(text, e.range.start)) + e.newText + text.slice(offsetOf(text, e.range.end));
  return text;
}

async function main() {
  const server = childProcess.spawn(btgc, ['lsp'], { stdio: ['pipe', 'pipe', 'inherit'] });
  const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
  const connection = lsp.createProtocolConnection(
    new lsp.StreamMessageReader(server.stdout), new lsp.StreamMessageWriter(server.stdin));

  // Every publishDiagnostics, and a way to wait for the one of a given version.
  const published = [];
  const waiters = [];
  connection.onNotification(lsp.PublishDiagnosticsNotification.type, (params) => {
    published.push({ params, at: process.hrtime.bigint() });
    for (const w of waiters.splice(0)) w();
  });
  async function diagnosticsOf(uri, version, timeoutMs = 10000) {
    const deadline = Date.now() + timeoutMs;
    for (;;) {
      const found = published.find((p) => p.params.uri === uri && p.params.version === version);
      if (found) return found;
      if (Date.now() > deadline) throw new Error(`no diagnostics for ${uri} version ${version}`);
      await new Promise((resolve) => { waiters.push(resolve); setTimeout(resolve, 50); });
    }
  }
  connection.listen();

  const init = await connection.sendRequest(lsp.InitializeRequest.type, {
    processId: process.pid, rootUri: uriOf(root), capabilities: {}, workspaceFolders: null });
  assert.strictEqual(init.capabilities.textDocumentSync.change, lsp.TextDocumentSyncKind.Incremental);
  assert(init.capabilities.hoverProvider && init.capabilities.renameProvider);
  await connection.sendNotification(lsp.InitializedNotification.type, {});

  // ---- open: a clean file
  const file = path.join(root, 'examples', 'blocks.btg');
  const uri = uriOf(file);
  let text = fs.readFileSync(file, 'utf8');
  let version = 1;
  await connection.sendNotification(lsp.DidOpenTextDocumentNotification.type,
    { textDocument: { uri, languageId: 'btg', version, text } });
  assert.deepStrictEqual((await diagnosticsOf(uri, version)).params.diagnostics, []);

  // ---- edit into an error: Clear(x) -> Cleer(x) in Pick's precondition
  const typo = positionOf(text, 'Clear(x)');
  const change = (range, newText) => {
    text = text.slice(0, offsetOf(text, range.start)) + newText + text.slice(offsetOf(text, range.end));
    return connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
      { textDocument: { uri, version: ++version }, contentChanges: [{ range, text: newText }] });
  };
  await change({ start: { line: typo.line, character: typo.character + 3 },
                 end: { line: typo.line, character: typo.character + 4 } }, 'e');
  const broken = (await diagnosticsOf(uri, version)).params.diagnostics;
  assert.strictEqual(broken.length, 1, JSON.stringify(broken));
  assert.strictEqual(broken[0].code, 'E032');
  assert.strictEqual(broken[0].severity, lsp.DiagnosticSeverity.Error);
  assert.match(broken[0].message, /unknown predicate 'Cleer'[\s\S]*did you mean 'Clear'/);
  assert.deepStrictEqual(broken[0].range.start, typo);

  // ---- its quick fix, applied as the editor would
  const actions = await connection.sendRequest(lsp.CodeActionRequest.type,
    { textDocument: { uri }, range: broken[0].range, context: { diagnostics: broken } });
  const fix = actions.find((a) => a.kind === 'quickfix' && a.title.includes("'Clear'"));
  assert(fix, JSON.stringify(actions));
  const [edit] = fix.edit.changes[uri];
  await change(edit.range, edit.newText);
  assert.deepStrictEqual((await diagnosticsOf(uri, version)).params.diagnostics, []);
  assert.strictEqual(text, fs.readFileSync(file, 'utf8'));

  // ---- hover: the action with its pre/add/del and its doc comment
  const hover = await connection.sendRequest(lsp.HoverRequest.type,
    { textDocument: { uri }, position: positionOf(text, 'Pick(') });
  assert.match(hover.contents.value, /pre: HandEmpty\(r\), On\(x, s\), Clear\(x\);/);
  assert.match(hover.contents.value, /add: Holding\(r, x\), Clear\(s\);/);
  assert.match(hover.contents.value, /Pick a clear block up/);

  // ---- definition: a predicate of the stdlib
  const definition = await connection.sendRequest(lsp.DefinitionRequest.type,
    { textDocument: { uri }, position: positionOf(text, 'HandEmpty(r)') });
  assert.match(definition.uri, /stdlib\/std\/manipulation\.btg$/);
  const stdlib = fs.readFileSync(path.join(root, 'stdlib', 'std', 'manipulation.btg'), 'utf8');
  assert.deepStrictEqual(definition.range.start, positionOf(stdlib, 'HandEmpty(r: arm)'));

  // ---- rename: the object d, in the scene and in every task literal (not the comments)
  const objectD = positionOf(text, 'object d:');
  objectD.character += 'object '.length;
  const renamed = await connection.sendRequest(lsp.RenameRequest.type,
    { textDocument: { uri }, position: objectD, newName: 'block_d' });
  const renameEdits = renamed.changes[uri];
  const code = text.split('\n').filter((l) => !l.trimStart().startsWith('//')).join('\n');
  assert.strictEqual(renameEdits.length, code.match(/\bd\b/g).length, JSON.stringify(renameEdits));
  const renamedText = applyEdits(text, renameEdits);
  assert.match(renamedText, /object block_d: block/);
  assert.match(renamedText, /On\(block_d, table\)/);
  assert.match(renamedText, /On\(b, block_d\)/);
  assert.doesNotMatch(renamedText, /[(, ]d[,)]/);
  await connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
    { textDocument: { uri, version: ++version }, contentChanges: [{ text: renamedText }] });
  text = renamedText;
  assert.deepStrictEqual((await diagnosticsOf(uri, version)).params.diagnostics, []);

  // ---- format: a mangled layout comes back to the canonical one
  const mangled = text.split('\n').map((l) => l.trimStart().startsWith('//') ? l
    : l.replace(/^  /, '').replace(/, /g, ',').replace(/: /g, ':')).join('\n');
  await connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
    { textDocument: { uri, version: ++version }, contentChanges: [{ text: mangled }] });
  const formatEdits = await connection.sendRequest(lsp.DocumentFormattingRequest.type,
    { textDocument: { uri }, options: { tabSize: 2, insertSpaces: true } });
  assert(formatEdits.length > 10);
  assert.strictEqual(applyEdits(mangled, formatEdits), text);
  const cli = childProcess.spawnSync(btgc, ['fmt', file], { encoding: 'utf8' });
  assert.strictEqual(cli.status, 0);
  assert.strictEqual(cli.stdout, fs.readFileSync(file, 'utf8'));  // the CLI agrees

  // ---- latency: diagnostics of a 5,000-line domain after an edit
  const big = makeBigDomain(5000);
  const bigFile = path.join(os.tmpdir(), `btgc-lsp-e2e-${process.pid}`, 'big.btg');
  const bigUri = uriOf(bigFile);
  let bigVersion = 1;
  await connection.sendNotification(lsp.DidOpenTextDocumentNotification.type,
    { textDocument: { uri: bigUri, languageId: 'btg', version: bigVersion, text: big } });
  await diagnosticsOf(bigUri, bigVersion, 30000);
  // Alternately into an error (P0 -> Q0: E032, so lint does not run) and back (the whole front
  // end: parse, check and lint); then a space typed and deleted again in the first action, which
  // moves every declaration after it (the model stays clean, so lint runs). 20 edits of each.
  const pre = positionOf(big, '  pre: HandEmpty(r), P0(x, s)');
  const name = { start: { line: pre.line, character: 21 }, end: { line: pre.line, character: 22 } };
  const gap = { line: pre.line, character: 20 };  // before P0
  const latencies = { error: [], clean: [], moving: [] };
  async function timed(kind, change, wantsError) {
    const sent = process.hrtime.bigint();
    await connection.sendNotification(lsp.DidChangeTextDocumentNotification.type,
      { textDocument: { uri: bigUri, version: ++bigVersion }, contentChanges: [change] });
    const got = await diagnosticsOf(bigUri, bigVersion, 30000);
    assert.strictEqual(got.params.diagnostics.some((d) => d.code === 'E032'), wantsError);
    latencies[kind].push(Number(got.at - sent) / 1e6);
  }
  const edits = 20;
  for (let i = 0; i < edits; ++i) {
    await timed('error', { range: name, text: 'Q' }, true);
    await timed('clean', { range: name, text: 'P' }, false);
  }
  for (let i = 0; i < edits; ++i) {
    const inserted = i % 2 === 0;
    await timed('moving', inserted ? { range: { start: gap, end: gap }, text: ' ' }
                                    : { range: { start: gap, end: { line: gap.line, character: gap.character + 1 } }, text: '' },
                false);
  }
  const lines = big.split('\n').length;
  for (const [kind, what] of [['error', 'into an error (parse + check)'],
                              ['clean', 'back to a clean model (parse + check + lint)'],
                              ['moving', 'that moves every later declaration (parse + check + lint)']]) {
    const ms = latencies[kind].sort((x, y) => x - y);
    const median = (ms[(ms.length - 1) >> 1] + ms[ms.length >> 1]) / 2;
    console.log(`diagnostics of a ${lines}-line domain after an edit ${what}: median ` +
                `${median.toFixed(1)} ms, min ${ms[0].toFixed(1)} ms, max ${ms[ms.length - 1].toFixed(1)} ms ` +
                `over ${ms.length} edits (30 ms of it is the debounce)`);
    // A loose bound: the machine running CI may be loaded; the numbers above are the measurement.
    assert(median < 2000, `diagnostics took ${median} ms`);
  }

  // ---- shutdown and exit
  await connection.sendRequest(lsp.ShutdownRequest.type);
  await connection.sendNotification(lsp.ExitNotification.type);
  assert.strictEqual(await exited, 0);
  connection.dispose();
  console.log('e2e: ok');
}

// A valid domain of about `lines` lines: predicates, actions over them, and a task set.
function makeBigDomain(lines) {
  const out = ['domain big;', 'import "std/manipulation.btg";', ''];
  let n = 0;
  while (out.length < lines - 8) {
    out.push(`predicate P${n}(x: movable, s: surface) sense resting_on(x, s);`);
    out.push(`action A${n}(r: arm, x: block, s: surface) {`);
    out.push(`  pre: HandEmpty(r), P${n}(x, s), Clear(x);`);
    out.push(`  add: Holding(r, x), P${n + 1}(x, s);`);
    out.push(`  del: HandEmpty(r), P${n}(x, s);`);
    out.push('  policy: top_grasp;');
    out.push('}');
    ++n;
  }
  out.push(`predicate P${n}(x: movable, s: surface) sense resting_on(x, s);`);
  out.push('tasks T {', '  objects panda: arm;', '  objects a, b: block;',
           '  init: HandEmpty(panda), P0(a, b), Clear(a);', `  task t: goal P${n}(a, b);`, '}');
  return out.join('\n') + '\n';
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
