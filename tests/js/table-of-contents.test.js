// The page's table of contents (web/lib/toc.js): the lecture's topics in
// the lecture's order, every widget of the registry in exactly one of them,
// the page's order (the Euler angles' sections first, then the lecture's),
// and Chinese for every word the table shows.
const { read, loadPage, literals, placeholders } = require('./i18n-check.cjs');

const { translator, missing, TOPICS, LABELS, pageOrder, WIDGETS } = loadPage(
  ['web/lib/toc.js'],
  "export { TOPICS, LABELS, pageOrder } from './web/lib/toc.js';",
  "export { WIDGETS } from './web/lib/widgets.js';",
);

test('the topics follow the lecture, each naming the widgets that show it', () => {
  expect(TOPICS.map((x) => [x.title, x.widgets])).toEqual([
    ['Vectors and products', ['vectors']],
    ['Rotation between two vectors', ['between']],
    ["Rodrigues' formula", ['rodrigues']],
    ['Rotation matrices and the axis from R − Rᵀ', ['matrixcheck']],
    ['Coordinate transforms', ['transform']],
    ['Euler angles and gimbal lock', ['converter', 'view3d', 'gimbal']],
    ['Rotation vectors and their interpolation', ['rotvecinterp']],
    ['Quaternions', ['quatcalc']],
    ['Interpolation of rotations', ['interpolation']],
    ['Exp and log, angular velocity, swing–twist', ['explog', 'angvel', 'swingtwist']],
    ['BVH', ['bvh']],
    ['Copy as code', ['code']],
  ]);
});

test('every widget of the registry is in exactly one topic, and every topic names only widgets that exist', () => {
  const named = TOPICS.flatMap((x) => x.widgets);
  expect([...named].sort()).toEqual(WIDGETS.map((w) => w.name).sort());
  expect(new Set(named).size).toBe(named.length);
});

test('a topic of several sections has a label for each', () => {
  for (const topic of TOPICS.filter((x) => x.widgets.length > 1))
    for (const name of topic.widgets) expect([name, typeof LABELS[name]]).toEqual([name, 'string']);
});

test('the page shows the Euler angles first (the converter, then what draws its rotation), then the lecture in its order', () => {
  expect(pageOrder(WIDGETS).map((w) => w.name)).toEqual([
    'converter',
    'view3d',
    'gimbal',
    'vectors',
    'between',
    'rodrigues',
    'matrixcheck',
    'transform',
    'rotvecinterp',
    'quatcalc',
    'interpolation',
    'explog',
    'angvel',
    'swingtwist',
    'bvh',
    'code',
  ]);
});

test('a widget no topic names yet comes last, and the registry is left as it was', () => {
  const entries = [{ name: 'newcomer' }, ...WIDGETS];
  const ordered = pageOrder(entries);
  expect(ordered[ordered.length - 1].name).toBe('newcomer');
  expect(ordered[0].name).toBe('converter');
  expect(entries[0].name).toBe('newcomer');
});

test('every word of the table has its Chinese, with the same placeholders', () => {
  const zh = translator('zh');
  const keys = [...TOPICS.map((x) => x.title), ...Object.values(LABELS), ...literals(read('web/lib/toc.js'))];
  expect(keys.length).toBeGreaterThan(TOPICS.length);
  for (const key of keys) {
    missing.clear();
    const text = zh(key);
    expect([key, [...missing]]).toEqual([key, []]);
    expect([key, placeholders(text)]).toEqual([key, placeholders(key)]);
  }
});
