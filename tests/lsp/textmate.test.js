// The TextMate grammar (editors/vscode/syntaxes/btg.tmLanguage.json) tokenises .btg text as
// expected, with the same engine VS Code uses (vscode-textmate + vscode-oniguruma from npm):
// chosen lines get the scopes listed below, and over every .btg file of examples/ and stdlib/,
// every comment is a comment, every declaration keyword a storage type, every quantity a number
// with a unit, and no string or block comment runs past its end.
//
//   BTGC_SOURCE_ROOT=. node tests/lsp/textmate.test.js
'use strict';

const assert = require('assert');
const fs = require('fs');
const path = require('path');
const vsctm = require('vscode-textmate');
const oniguruma = require('vscode-oniguruma');

const root = process.env.BTGC_SOURCE_ROOT;
assert(root, 'set BTGC_SOURCE_ROOT');
const grammarPath = path.join(root, 'editors', 'vscode', 'syntaxes', 'btg.tmLanguage.json');

async function loadGrammar() {
  const wasm = fs.readFileSync(require.resolve('vscode-oniguruma/release/onig.wasm')).buffer;
  await oniguruma.loadWASM(wasm);
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scopeName) => scopeName === 'source.btg'
      ? vsctm.parseRawGrammar(fs.readFileSync(grammarPath, 'utf8'), grammarPath) : null,
  });
  return registry.loadGrammar('source.btg');
}

// [text, scope] for each token of each line (the innermost scope).
function tokenize(grammar, text) {
  let stack = vsctm.INITIAL;
  return text.split('\n').map((line) => {
    const result = grammar.tokenizeLine(line, stack);
    stack = result.ruleStack;
    const tokens = result.tokens.map((t) => ({
      text: line.slice(t.startIndex, t.endIndex), start: t.startIndex,
      scope: t.scopes[t.scopes.length - 1], scopes: t.scopes,
    }));
    tokens.depthAfter = stack.depth;  // 1: back at the top level (no open string or comment)
    return tokens;
  });
}

// The scope of the token holding the first character of `piece` in `line`.
function scopeOf(tokens, line, piece) {
  const at = line.indexOf(piece);
  assert(at >= 0, `'${piece}' not in '${line}'`);
  const token = tokens.find((t) => t.start <= at && at < t.start + t.text.length);
  return token.scope;
}

const EXPECTED = [
  ['// a comment btg-allow(W004)', [['// a', 'punctuation.definition.comment.btg'],
                                    [' a comment', 'comment.line.double-slash.btg'],
                                    ['btg-allow', 'keyword.other.suppression.btg'],
                                    ['W004', 'constant.other.diagnostic-code.btg']]],
  ['domain blocks;', [['domain', 'storage.type.domain.btg'], ['blocks', 'entity.name.namespace.btg']]],
  ['import "std/manipulation.btg";', [['import', 'keyword.control.import.btg'],
                                      ['"std', 'string.quoted.double.btg']]],
  ['type block : movable keypoints(grasp);', [['type', 'storage.type.type.btg'],
                                              ['block', 'entity.name.type.btg'],
                                              ['movable', 'entity.name.type.btg'],
                                              ['keypoints', 'keyword.other.btg']]],
  ['predicate On(x: movable, s: surface) sense resting_on(x, s);',
   [['predicate', 'storage.type.predicate.btg'], ['On', 'entity.name.function.btg'],
    ['x:', 'variable.parameter.btg'], ['movable', 'entity.name.type.btg'],
    ['surface', 'entity.name.type.btg']]],
  ['action Pick(r: arm, x: block, s: surface) {', [['action', 'storage.type.action.btg'],
                                                   ['Pick', 'entity.name.function.btg'],
                                                   ['arm', 'entity.name.type.btg'],
                                                   ['{', 'punctuation.section.block.btg']]],
  ['  pre: HandEmpty(r), not On(x, s), Clear(x);', [['pre', 'keyword.other.clause.btg'],
                                                    ['HandEmpty', 'entity.name.function.call.btg'],
                                                    ['not', 'keyword.operator.logical.btg'],
                                                    ['On', 'entity.name.function.call.btg']]],
  ['  del: ?;', [['del', 'keyword.other.clause.btg'], ['?', 'variable.language.hole.btg']]],
  ['  del: InReach(r, _);', [['_', 'variable.language.wildcard.btg']]],
  ['  policy: top_grasp | side_grasp;', [['policy', 'keyword.other.clause.btg'],
                                         ['|', 'keyword.operator.btg']]],
  ['policy top_grasp(r: arm, x: movable) {', [['policy', 'storage.type.policy.btg'],
                                              ['top_grasp', 'entity.name.function.btg']]],
  ['  param approach: length in [4cm, 20cm] = 10cm;', [['param', 'storage.type.param.btg'],
                                                      ['approach', 'variable.parameter.btg'],
                                                      ['length', 'entity.name.type.btg'],
                                                      ['in', 'keyword.other.btg'],
                                                      ['4', 'constant.numeric.btg'],
                                                      ['cm', 'keyword.other.unit.btg'],
                                                      ['10', 'constant.numeric.btg']]],
  ['  reach(r, above(x.grasp, approach), yaw);', [['reach', 'entity.name.function.call.btg'],
                                                  ['grasp', 'variable.other.property.keypoint.btg']]],
  ['  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.1, 0.42) mass 0.1kg;',
   [['object', 'storage.type.scene-item.btg'], ['a:', 'variable.other.object.btg'],
    ['block', 'entity.name.type.btg'], ['box', 'entity.name.function.call.btg'],
    ['at', 'keyword.other.btg'], ['-0.1', 'constant.numeric.btg'], ['kg', 'keyword.other.unit.btg']]],
  ['tasks Blocks in table_top {', [['tasks', 'storage.type.tasks.btg'],
                                   ['Blocks', 'entity.name.namespace.btg'],
                                   ['in', 'keyword.other.btg']]],
  ['  init: HandEmpty(panda), On(a, table);', [['init', 'keyword.other.clause.btg']]],
  ['  task easy:   goal On(a, b);', [['task', 'storage.type.task.btg'],
                                     ['easy', 'entity.name.function.task.btg'],
                                     ['goal', 'keyword.other.btg']]],
  ['primitive above(p: point, d: length) -> point;', [['primitive', 'storage.type.primitive.btg'],
                                                      ['->', 'keyword.operator.arrow.btg']]],
];

function btgFiles(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    return e.isDirectory() ? btgFiles(p) : p.endsWith('.btg') ? [p] : [];
  });
}

async function main() {
  const grammar = await loadGrammar();
  let checked = 0;
  for (const [line, expectations] of EXPECTED) {
    const [tokens] = tokenize(grammar, line);
    for (const [piece, scope] of expectations) {
      const actual = scopeOf(tokens, line, piece);
      assert.strictEqual(actual, scope, `in '${line}', '${piece}' is ${actual}, not ${scope}`);
      ++checked;
    }
  }

  // Every file of the repository: comments, declaration keywords, quantities, balanced state.
  const files = [...btgFiles(path.join(root, 'examples')), ...btgFiles(path.join(root, 'stdlib'))];
  let comments = 0, keywords = 0, quantities = 0;
  for (const file of files) {
    const text = fs.readFileSync(file, 'utf8');
    const lines = text.split('\n');
    tokenize(grammar, text).forEach((tokens, n) => {
      const line = lines[n];
      const where = `${path.relative(root, file)}:${n + 1}`;
      for (const t of tokens) {
        const inComment = t.scopes.some((s) => s.startsWith('comment.'));
        const inString = t.scopes.some((s) => s.startsWith('string.'));
        if (t.text.startsWith('//') && !inString) {
          assert(inComment, `${where}: '//' is ${t.scope}`);
          ++comments;
        }
        if (inComment || inString) continue;
        const keyword = /^(action|predicate|policy|primitive|sense|scene|tasks|type|domain)$/.exec(t.text);
        const clause = /^\s*:/.test(line.slice(t.start + t.text.length));  // `policy:` in an action
        if (keyword && !clause && /^\s*$/.test(line.slice(0, t.start))) {
          assert(t.scope.startsWith('storage.type.'), `${where}: '${t.text}' is ${t.scope}`);
          ++keywords;
        }
        if (/^[0-9]+(\.[0-9]+)?$/.test(t.text) && /^(cm|mm|m|deg|rad|kg|g|s|ms)\b/.test(line.slice(t.start + t.text.length))) {
          assert.strictEqual(t.scope, 'constant.numeric.btg', `${where}: '${t.text}'`);
          ++quantities;
        }
      }
      // Strings end on their line and block comments where they close: only an open /* may
      // carry state to the next line.
      const openComment = line.lastIndexOf('/*') > line.lastIndexOf('*/');
      assert(tokens.depthAfter === 1 || openComment || tokens.some((t) => t.scope === 'comment.block.btg'),
             `${where}: the line leaves state open (depth ${tokens.depthAfter})`);
    });
  }
  assert(comments > 100 && keywords > 100 && quantities > 100, `${comments} ${keywords} ${quantities}`);
  console.log(`textmate: ${checked} expected scopes; ${files.length} files: ${comments} comments, ` +
              `${keywords} declaration keywords, ${quantities} quantities scoped as expected`);
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
