'use strict';
// Every string "Copy as code" and BVH CHANNELS show has its Chinese, with
// the same {placeholders}: the literals of t('…') in the widgets, the
// messages of lib/bvh.js (new BvhError(field, '…')), and the titles and
// blurbs of their WIDGETS entries (the hosts translate them).

const { read, loadPage, literals, entryTexts, placeholders } = require('./i18n-check.cjs');

test('every string of the code and bvh widgets has Chinese with the same placeholders', () => {
  // The registry holds the titles' and blurbs' Chinese.
  const i18n = loadPage(['web/widgets/code.js', 'web/widgets/bvh.js', 'web/lib/widgets.js']);
  const texts = [
    ...literals(read('web/widgets/code.js'), 't'),
    ...literals(read('web/widgets/bvh.js'), 't'),
    ...literals(read('web/lib/bvh.js'), 'new BvhError', 1),
    ...entryTexts('code'),
    ...entryTexts('bvh'),
  ];
  expect(texts.length).toBeGreaterThan(60);
  const t = i18n.translator('zh');
  const bad = texts.filter((en) => {
    const zh = t(en);
    const wordless = /^\w+: \{\w+\}$/.test(en); // "channels: {message}": a link key and a message
    return zh === en || (!wordless && !/[\u4e00-\u9fff]/.test(zh)) || placeholders(zh).join() !== placeholders(en).join();
  });
  expect(bad).toEqual([]);
  expect([...i18n.missing]).toEqual([]);
});
