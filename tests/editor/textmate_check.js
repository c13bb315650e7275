// grammar/weld.tmLanguage.json as an editor uses it: VS Code's own TextMate tokenizer
// (vscode-textmate, with vscode-oniguruma's regular expressions) reads every .weld file of the
// repository without an error, every comment line is a comment to its end, and chosen tokens
// of the standard library have the scopes an editor colours them by.
//
//   node tests/editor/textmate_check.js TOOLS_NODE_MODULES
'use strict';
const fs = require('fs');
const path = require('path');

const root = path.resolve(__dirname, '..', '..');
const modules = process.argv[2];
const vsctm = require(path.join(modules, 'vscode-textmate'));
const oniguruma = require(path.join(modules, 'vscode-oniguruma'));

let failures = 0;
function fail(message) {
  console.error(`FAIL: ${message}`);
  ++failures;
}

function weldFiles(dir) {
  const out = [];
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) out.push(...weldFiles(full));
    else if (entry.name.endsWith('.weld')) out.push(full);
  }
  return out.sort();
}

async function main() {
  const wasm = fs.readFileSync(path.join(modules, 'vscode-oniguruma', 'release', 'onig.wasm'));
  await oniguruma.loadWASM(wasm.buffer.slice(wasm.byteOffset, wasm.byteOffset + wasm.byteLength));
  const grammarPath = path.join(root, 'grammar', 'weld.tmLanguage.json');
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (s) => new oniguruma.OnigString(s),
    }),
    loadGrammar: async (scope) =>
      scope === 'source.weld' ? vsctm.parseRawGrammar(fs.readFileSync(grammarPath, 'utf8'), grammarPath) : null,
  });
  const grammar = await registry.loadGrammar('source.weld');

  // Every line's tokens, by file.
  const tokenized = new Map();
  for (const dir of ['stdlib', 'examples', 'tests/cases']) {
    for (const file of weldFiles(path.join(root, dir))) {
      const lines = fs.readFileSync(file, 'utf8').split('\n');
      let stack = vsctm.INITIAL;
      const tokens = [];
      for (const line of lines) {
        const result = grammar.tokenizeLine(line, stack);
        tokens.push(result.tokens);
        stack = result.ruleStack;
      }
      tokenized.set(path.relative(root, file), { lines, tokens });
      lines.forEach((line, n) => {
        const start = line.search(/\S/);
        if (start < 0 || !line.startsWith('//', start)) return;
        for (const t of tokens[n]) {
          if (t.endIndex > start && !t.scopes.includes('comment.line.double-slash.weld')) {
            fail(`${path.relative(root, file)}:${n + 1}: '${line.slice(t.startIndex, t.endIndex)}' of a comment line is ${t.scopes.join(' ')}`);
          }
        }
      });
    }
  }

  // The innermost scope of the token that starts with `text` on the first line containing `context`.
  function scopeOf(file, context, text) {
    const { lines, tokens } = tokenized.get(file);
    const n = lines.findIndex((l) => l.includes(context));
    if (n < 0) return `no line with '${context}'`;
    const at = lines[n].indexOf(text, lines[n].indexOf(context));
    const token = tokens[n].find((t) => t.startIndex <= at && at < t.endIndex);
    if (!token) return `no token at '${text}'`;
    if (lines[n].slice(token.startIndex, token.endIndex).trim() !== text) {
      return `the token is '${lines[n].slice(token.startIndex, token.endIndex)}', not '${text}'`;
    }
    return token.scopes[token.scopes.length - 1];
  }

  const program = 'stdlib/programs/vertical_fillet.weld';
  const section = 'stdlib/sections/boxing.weld';
  const robot = 'stdlib/robots/cart01.weld';
  const model = 'stdlib/robots/mini6.weld';
  const block = 'examples/blocks/B21P.weld';
  const orders = 'tests/cases/blocks/ok_orders.weld';
  const precedence = 'tests/cases/blocks/fail_precedence_order.weld';
  const expected = [
    [program, '// The standard program', '// The standard program of the vertical fillet: proven on the standard member below, taught', 'comment.line.double-slash.weld'],
    [program, 'import rules', 'import', 'keyword.declaration.weld'],
    [program, 'program vertical_fillet_std', 'program', 'keyword.declaration.weld'],
    [program, 'program vertical_fillet_std', 'vertical_fillet_std', 'entity.name.type.weld'],
    [program, '"vertical-up fillet', 'vertical-up fillet, weaving, touches at foot and top', 'string.quoted.double.weld'],
    [program, 'depth = 330 mm', '330', 'constant.numeric.weld'],
    [program, 'depth = 330 mm', 'mm', 'keyword.other.unit.weld'],
    [program, 'T01 at H1', 'T01', 'variable.other.teaching-point.weld'],
    [program, 'T01 at H1', 'at', 'keyword.other.weld'],
    [program, 'T01 at H1', 'H1', 'variable.other.h-point.weld'],
    [program, 'T01 at H1', 'joints', 'support.function.weld'],
    [program, 'T01 at H1', 'deg', 'keyword.other.unit.weld'],
    [program, 'condition vup', 'vup', 'entity.name.variable.weld'],
    [program, 'speed = 12 cm/min', 'cm/min', 'keyword.other.unit.weld'],
    [program, 'home 1 speed 20 %', 'home', 'keyword.control.weld'],
    [program, 'home 1 speed 20 %', '%', 'keyword.other.unit.weld'],
    [program, 'touch -y speed 10 mm/s within 50 mm -> P30', 'mm/s', 'keyword.other.unit.weld'],
    [program, 'touch -y speed 10 mm/s within 50 mm -> P30', 'within', 'keyword.control.weld'],
    [program, 'touch -y speed 10 mm/s within 50 mm -> P30', '->', 'keyword.operator.weld'],
    [program, 'touch -y speed 10 mm/s within 50 mm -> P30', 'P30', 'variable.other.position.weld'],
    [program, 'arc off end 2', 'off', 'keyword.control.weld'],
    [section, 'param depth', 'param', 'keyword.other.weld'],
    [section, 'param depth', 'depth', 'entity.name.variable.weld'],
    [section, 'param depth', '..', 'keyword.operator.weld'],
    [robot, 'calibrated 2026-11-02', '2026-11-02', 'constant.other.date.weld'],
    [robot, 'system cart01', 'cart01', 'entity.name.type.weld'],
    // An import's path is one token, not a keyword and an operator.
    [program, 'import rules/vertical_fillet', 'rules/vertical_fillet', 'string.unquoted.import-path.weld'],
    // A block section's robot and program are names used, not declared.
    [block, 'section S45FG :', 'S45FG', 'entity.name.type.weld'],
    [block, 'section S45FG :', 'robot', 'keyword.other.weld'],
    [block, 'section S45FG :', 'cart01', 'variable.other.robot.weld'],
    [program, 'taught on mini6', 'mini6', 'variable.other.robot.weld'],
    // A condition's fields alike, `speed` as `current` and `voltage`.
    [program, 'condition vup', 'current', 'variable.other.property.weld'],
    [program, 'condition vup', 'voltage', 'variable.other.property.weld'],
    [program, 'speed = 12 cm/min', 'speed', 'variable.other.property.weld'],
    [program, 'home 1 speed 20 %', 'speed', 'keyword.control.weld'],
    // A volume's ends alike, `from` as `to`.
    [model, 'volume link 1', 'from', 'variable.other.property.weld'],
    [model, 'volume link 1', 'to', 'variable.other.property.weld'],
    [robot, 'calibrated 2026-11-02', 'from', 'keyword.declaration.weld'],
    // A block's layout: its cells, a section's cell and order, the moves, a precedence.
    [block, 'cell B45G  {', 'cell', 'keyword.declaration.weld'],
    [block, 'cell B45G  {', 'B45G', 'entity.name.variable.weld'],
    [block, 'section S45FG :', 'cell', 'keyword.other.weld'],
    [block, 'section S45FG :', 'B45G', 'variable.other.cell.weld'],
    [orders, 'moves {', 'moves', 'keyword.other.weld'],
    [orders, 'section S001', 'order', 'keyword.other.weld'],
    [orders, 'section S001', '2', 'constant.numeric.weld'],
    [precedence, 'weld S002 before S001', 'weld', 'keyword.other.weld'],
    [precedence, 'weld S002 before S001', 'S002', 'variable.other.section.weld'],
    [precedence, 'weld S002 before S001', 'before', 'keyword.other.weld'],
  ];
  for (const [file, context, text, scope] of expected) {
    const got = scopeOf(file, context, text);
    if (got !== scope) fail(`${file}: '${text}' in '${context}' is ${got}, not ${scope}`);
  }
  let lines = 0;
  for (const { tokens } of tokenized.values()) lines += tokens.length;
  console.log(`${tokenized.size} files, ${lines} lines tokenized; ${expected.length} chosen tokens checked; ${failures} failures`);
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
