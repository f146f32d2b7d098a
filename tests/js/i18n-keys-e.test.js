// Every string the lecture widgets show has its Chinese: each t('…') literal
// in their modules is registered with registerZh, with the same
// {placeholders}, so that lang=zh leaves lib/i18n.js `missing` empty.
const { read, loadPage, literals, placeholders } = require('./i18n-check.cjs');

const FILES = [
  'vectors/view',
  'matrixcheck/view',
  'rotvecinterp/view',
  'rotvecinterp/model',
  'explog/view',
  'angvel/view',
  'angvel/model',
  'swingtwist/view',
]
  .map((n) => `web/widgets/${n}.js`)
  .concat(['web/kit/state.js', 'web/kit/controls.js', 'web/kit/sketch.js', 'web/kit/format.js', 'web/kit/play.js']);

const { translator, missing, WIDGETS } = loadPage(FILES, "export { WIDGETS } from './web/lib/widgets.js';");
const zh = translator('zh');

describe.each(FILES)('%s', (file) => {
  const text = read(file);
  const keys = [...new Set(literals(text))];

  test('calls t only with literal strings', () => {
    // t(someVariable) would escape this check.
    const calls = [...text.matchAll(/\bt\(\s*([^'"\s)])/g)].map((m) => m[1]);
    expect(calls).toEqual([]);
  });

  test('every t() string has a Chinese entry with the same placeholders', () => {
    expect(keys.length).toBeGreaterThan(0);
    for (const key of keys) {
      missing.clear();
      const chinese = zh(key);
      expect([key, [...missing]]).toEqual([key, []]);
      expect([key, placeholders(chinese)]).toEqual([key, placeholders(key)]);
    }
  });
});

test('the WIDGETS entries of the lecture widgets have Chinese titles and blurbs', () => {
  const mine = WIDGETS.filter((w) => ['vectors', 'matrixcheck', 'rotvecinterp', 'explog', 'angvel', 'swingtwist'].includes(w.name));
  expect(mine.map((w) => w.name).sort()).toEqual(['angvel', 'explog', 'matrixcheck', 'rotvecinterp', 'swingtwist', 'vectors']);
  for (const w of mine) {
    missing.clear();
    zh(w.title);
    zh(w.blurb);
    expect([w.name, [...missing]]).toEqual([w.name, []]);
    expect(w.keys.length).toBeGreaterThan(0);
  }
});
