// Every string the converter, the 3D view, the gimbal and the interpolation
// comparison pass to t('…') has a Chinese entry (registerZh in the same
// module), with the same {placeholders}; so do their WIDGETS titles and
// blurbs and the interpolation presets' labels. The modules are bundled with
// esbuild into CommonJS and loaded, so the entries are the ones they register.
const { read, loadPage, literals, literalsAfter, placeholders } = require('./i18n-check.cjs');

const FILES = [
  'web/widgets/converter.js',
  'web/widgets/viewer.js',
  'web/widgets/gimbal.js',
  'web/widgets/interpolation.js',
  'web/kit/stage.js',
];
const NAMES = ['converter', 'view3d', 'gimbal', 'interpolation'];

const api = loadPage(FILES, "export { WIDGETS } from './web/lib/widgets.js';");
const zh = api.translator('zh');
const keys = [];
// The literal first arguments of t(…) and the presets' label: '…'.
for (const file of FILES)
  for (const key of [...literals(read(file)), ...literalsAfter(read(file), String.raw`\blabel: `)]) keys.push([file, key]);
for (const w of api.WIDGETS.filter((e) => NAMES.includes(e.name)))
  for (const key of [w.title, w.blurb]) keys.push([`WIDGETS ${w.name}`, key]);

test('the sources have strings to check', () => {
  expect(keys.length).toBeGreaterThan(100);
});

test.each(keys)('%s: %j has a Chinese entry with the same placeholders', (file, key) => {
  api.missing.clear();
  const params = Object.fromEntries(placeholders(key).map((p) => [p, `{${p}}`]));
  const text = zh(key, params);
  expect(api.missing.has(key)).toBe(false);
  expect(placeholders(text)).toEqual(placeholders(key));
  // Chinese, not English left over: a CJK character unless the key is pure punctuation.
  if (/[A-Za-z]{3}/.test(key.replace(/\{\w+\}/g, ''))) expect(text).toMatch(/[\u3000-\u9fff\uff00-\uffef]/);
});
