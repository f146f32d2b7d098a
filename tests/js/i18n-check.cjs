'use strict';
// What the tests of the page's Chinese share: the page's ES modules bundled
// for Node (one copy of lib/i18n.js, so that the modules' registerZh and the
// translator share their table), the literal strings a source hands to its
// translator, the titles and blurbs of WIDGETS entries, and {placeholders}.
const fs = require('fs');
const path = require('path');
const { buildSync } = require('esbuild');

const ROOT = path.join(__dirname, '..', '..');
const read = (file) => fs.readFileSync(path.join(ROOT, file), 'utf8');

// loadPage(['web/widgets/a.js'], "export { WIDGETS } from './web/lib/widgets.js';")
// → the exports: translator and missing of lib/i18n.js, and those named,
// after the files have run (and registered their Chinese).
function loadPage(files = [], ...exportLines) {
  const contents = [
    ...files.map((f) => `import ${JSON.stringify(`./${f}`)};`),
    "export { translator, missing } from './web/lib/i18n.js';",
    ...exportLines,
  ].join('\n');
  const { outputFiles } = buildSync({
    stdin: { contents, resolveDir: ROOT },
    bundle: true,
    format: 'cjs',
    platform: 'neutral',
    mainFields: ['module', 'main'],
    write: false,
    logLevel: 'error',
  });
  const module = { exports: {} };
  // eslint-disable-next-line no-new-func
  new Function('module', 'exports', outputFiles[0].text)(module, module.exports);
  return module.exports;
}

// A JavaScript string literal ('…', "…" or `…` without ${…}).
const LITERAL = String.raw`('(?:[^'\\\n]|\\.)*'|"(?:[^"\\\n]|\\.)*"|` + '`(?:[^`\\\\]|\\\\.)*`)';
const value = (literal) => {
  if (literal.startsWith('`') && literal.includes('${')) throw new Error(`a translated template literal: ${literal}`);
  // eslint-disable-next-line no-new-func
  return new Function(`return ${literal};`)();
};

// The literal strings that follow `before` (a regular expression's source)
// in a source text: literalsAfter(code, String.raw`\blabel: `).
const literalsAfter = (code, before) => [...code.matchAll(new RegExp(before + LITERAL, 'g'))].map((m) => value(m[1]));

// The literal argument number `arg` (0 or 1) of every call to `fn`:
// literals(code) for t('…'), literals(code, 'new BvhError', 1).
function literals(code, fn = 't', arg = 0) {
  const skip = arg ? String.raw`\s*'[^']*'\s*,` : '';
  return literalsAfter(code, String.raw`\b${fn}\(${skip}\s*`);
}

// The title and blurb of a WIDGETS entry, read from lib/widgets.js.
// An entry is one object literal, on one line or (as Prettier writes a long
// one) on several, up to its closing brace.
function entryTexts(name) {
  const lines = read('web/lib/widgets.js').split('\n');
  const start = lines.findIndex((l) => l.includes(`name: '${name}'`));
  expect(start).toBeGreaterThanOrEqual(0);
  const end = lines.findIndex((l, i) => i >= start && /\}\s*,?\s*$/.test(l));
  const line = lines.slice(start, end + 1).join(' ');
  return ['title', 'blurb'].map((key) => {
    const m = new RegExp(`${key}:\\s*${LITERAL}`).exec(line);
    expect(m).not.toBeNull();
    return value(m[1]);
  });
}

const placeholders = (s) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();

module.exports = { ROOT, read, loadPage, literals, literalsAfter, entryTexts, placeholders };
