// Typesets every LaTeX string quatcalc prints with KaTeX (Debian's libjs-katex), throwOnError and
// strict, and fails on the first string KaTeX rejects. The strings: every line quatcalc writes to
// stdout in --format latex, under --steps and --cost, in pair and sum notation, for every example
// and lesson and for the expressions of latex-expressions.qc (every operation with steps of its
// own and every kind of value); in latex format every line of stdout is one LaTeX string.
//
//   node katex_check.js QUATCALC SOURCE_DIR [KATEX_JS]
'use strict';
const { execFileSync } = require('child_process');
const fs = require('fs');
const path = require('path');

const [quatcalc, sourceDir, katexPath = '/usr/share/javascript/katex/katex.js'] = process.argv.slice(2);
if (!quatcalc || !sourceDir) {
  console.error('usage: node katex_check.js QUATCALC SOURCE_DIR [KATEX_JS]');
  process.exit(2);
}
const katex = require(katexPath);
const options = { throwOnError: true, strict: 'error', displayMode: true };

// The checker must be able to fail: KaTeX rejects a broken string and a Unicode glyph in math.
for (const bad of ['\\frac{1}{', '\\|q\\|^{2', 'a \\undefinedmacro b', '‖q‖']) {
  let threw = false;
  try { katex.renderToString(bad, options); } catch (e) { threw = true; }
  if (!threw) { console.error(`katex: the checker accepted a broken string: ${bad}`); process.exit(1); }
}

function files(dir) {
  let out = [];
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, entry.name);
    if (entry.isDirectory()) out = out.concat(files(p));
    else if (entry.name.endsWith('.qc')) out.push(p);
  }
  return out.sort();
}

// the examples run in a scratch folder: those that draw write their SVG files there
const scratch = fs.mkdtempSync(path.join(require('os').tmpdir(), 'quatcalc-katex-'));
const inputs = files(path.join(sourceDir, 'examples')).concat([path.join(sourceDir, 'tests/teaching/latex-expressions.qc')]);
let strings = 0, blocks = 0;
for (const file of inputs) {
  for (const notation of ['pair', 'sum']) {
    let stdout;
    try {
      // a file that switches :format itself (examples/symbols/formats.qc) is run without those
      // lines, so that all it prints is LaTeX
      const text = fs.readFileSync(file, 'utf8').split('\n').filter((l) => !/^\s*:format\b/.test(l)).join('\n');
      stdout = execFileSync(quatcalc, ['--format', 'latex', '--steps', '--cost', '--notation', notation, '-'],
                            { encoding: 'utf8', input: text, stdio: ['pipe', 'pipe', 'ignore'], cwd: scratch });
    } catch (e) {
      stdout = e.stdout;  // an example that expects an error exits 1; its output is still checked
    }
    for (const line of stdout.split('\n')) {
      if (line === '') continue;
      try {
        katex.renderToString(line, options);
      } catch (e) {
        console.error(`katex: ${path.relative(sourceDir, file)} (${notation}): ${e.message}\n  ${line}`);
        process.exit(1);
      }
      ++strings;
      if (line.startsWith('\\begin{aligned}')) ++blocks;
    }
  }
}
// nothing typeset is no pass
if (blocks < 50 || strings < 500) {
  console.error(`katex: only ${strings} strings (${blocks} step blocks) were checked`);
  process.exit(1);
}
fs.rmSync(scratch, { recursive: true, force: true });
console.log(`katex: ${strings} LaTeX strings typeset (${blocks} step blocks) from ${inputs.length} files, 0 failed`);
