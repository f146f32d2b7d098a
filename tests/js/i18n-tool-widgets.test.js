'use strict';
// Every string the tool widgets (between, rodrigues, quatcalc, transform)
// pass to their translator has a Chinese entry: the literals of t('…')
// (tr('…') in transform, where t is the translation) are read from the
// sources, and the widgets' modules, bundled for Node, must know each one.
// The titles and blurbs of their WIDGETS entries too (the hosts translate
// them).

const { read, loadPage, literals, entryTexts } = require('./i18n-check.cjs');

const FILES = [
  'web/widgets/between/view.js',
  'web/widgets/rodrigues/view.js',
  'web/widgets/rodrigues/plane.js',
  'web/widgets/quatcalc.js',
  'web/widgets/transform.js',
  'web/kit/state.js',
];
const NAMES = ['between', 'rodrigues', 'quatcalc', 'transform'];

// The registry (lib/widgets.js) holds the titles' and blurbs' Chinese.
const load = () => loadPage([...FILES, 'web/lib/widgets.js']);
// The first argument of every t('…') / tr('…') call with a literal.
const translated = (file) => [...literals(read(file)), ...literals(read(file), 'tr')];

test('every t() literal of the tool widgets, and their titles and blurbs, have Chinese', () => {
  const { translator, missing } = load();
  const zh = translator('zh');
  const all = [...FILES.flatMap(translated), ...NAMES.flatMap(entryTexts)];
  // (toolstate's own "write four numbers" sentences went: the core's
  // parseRotation says what is wrong.)
  expect(all.length).toBeGreaterThan(90);
  missing.clear();
  for (const text of all) zh(text, {});
  expect([...missing]).toEqual([]);
});

test('the Chinese keeps every {placeholder} of the English', () => {
  const { translator } = load();
  const zh = translator('zh');
  for (const f of FILES) {
    for (const text of translated(f)) {
      const names = [...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
      const params = Object.fromEntries(names.map((n) => [n, `<${n}>`]));
      const out = zh(text, params);
      for (const n of names) expect(out).toContain(`<${n}>`);
      expect(out).not.toMatch(/\{\w+\}/);
    }
  }
});
