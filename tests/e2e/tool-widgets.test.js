// The lecture's tool widgets (between, rodrigues, quatcalc, transform) under
// the widget contract (lib/widgets.js), alone on embed.html: settings from
// the fragment and back (getState, the fragment rewritten as one types),
// the host's quaternion order, hostile values (nothing runs, the widget
// opens with its preset and names what it ignored), and Chinese; with
// screenshots of each in en and zh, light and dark, wide and 400 px.
const { useSite, screenshot, allText } = require('./site.cjs');
const { closePage } = require('./harness-site.cjs');
const { installTrap } = require('./hosts.cjs');

const site = useSite();
let page;

// Any script a payload manages to run would set __pwned or open a dialog.
beforeAll(() => installTrap(site.browser.context));

const open = async (fragment) => {
  page = await site.open(`embed.html#${fragment}`);
  return page;
};
afterEach(async () => {
  if (!page) return;
  await closePage(site, page);
  page = null;
});

const field = (label) => page.getByLabel(label, { exact: true });
const value = (label) => field(label).inputValue();
const type = (label, text) => field(label).fill(text);
const values = (labels) => Promise.all(labels.map(value));
const getState = () => page.evaluate(() => Object.values(window.rotlabWidgets)[0].getState());
const fragment = () => page.evaluate(() => decodeURIComponent(location.hash));
const text = () => page.textContent('#app');
const note = () => page.textContent('.link-note');

const XYZ = ['x', 'y', 'z'];
const labels = (prefix) => XYZ.map((c) => `${prefix} ${c}`);

// ---------------------------------------------------------------- state

test('between: a and b from the fragment, and back after typing', async () => {
  await open('widget=between&a=2,0,0&b=0,0,sqrt(2)&rad');
  expect(await values(labels('Between a'))).toEqual(['2', '0', '0']);
  expect(await values(labels('Between b'))).toEqual(['0', '0', 'sqrt(2)']);
  expect(await field('Between angles in deg').isChecked()).toBe(false);
  expect(await text()).toMatch(/1\.570796 rad/);
  expect(await getState()).toEqual([
    ['a', '2,0,0'],
    ['b', '0,0,sqrt(2)'],
    ['rad', ''],
  ]);
  await type('Between b y', '1');
  expect(await getState()).toEqual([
    ['a', '2,0,0'],
    ['b', '0,1,sqrt(2)'],
    ['rad', ''],
  ]);
  expect(await fragment()).toBe('#widget=between&a=2,0,0&b=0,1,sqrt(2)&rad');
  // The preset again: nothing to write.
  for (const [l, v] of [
    ['Between a x', '1'],
    ['Between b y', '1'],
    ['Between b z', '0'],
  ])
    await type(l, v);
  await field('Between angles in deg').check();
  expect(await getState()).toEqual([]);
  expect(await fragment()).toBe('#widget=between');
});

test('between: a link written after typing reopens what was shown', async () => {
  await open('widget=between');
  await type('Between a x', '-1');
  await type('Between a y', '1e-9');
  await type('Between b x', '1');
  await type('Between b y', '0');
  const shown = await text();
  const link = await page.evaluate(() => location.hash);
  await page.close();
  await open(link.slice(1));
  expect(await values(labels('Between a'))).toEqual(['-1', '1e-9', '0']);
  expect(await text()).toBe(shown);
});

test('rodrigues: axis, angle and v from the fragment, in either unit', async () => {
  await open('widget=rodrigues&axis=1,1,0&angle=45&v=0,0,2');
  expect(await values(labels('Rodrigues axis'))).toEqual(['1', '1', '0']);
  expect(await value('Rodrigues angle')).toBe('45');
  expect(await values(labels('Rodrigues v'))).toEqual(['0', '0', '2']);
  await type('Rodrigues angle', '90');
  expect(await getState()).toEqual([
    ['axis', '1,1,0'],
    ['angle', '90'],
    ['v', '0,0,2'],
  ]);
  await field('Rodrigues angles in deg').uncheck();
  expect(await value('Rodrigues angle')).toBe('1.570796');
  expect(await getState()).toEqual([
    ['axis', '1,1,0'],
    ['angle', '1.570796'],
    ['v', '0,0,2'],
    ['rad', ''],
  ]);
  expect(await fragment()).toBe('#widget=rodrigues&axis=1,1,0&angle=1.570796&v=0,0,2&rad');
  await page.close();
  // In radians, the preset angle is 60° written in radians.
  await open('widget=rodrigues&rad&angle=pi/4');
  expect(await value('Rodrigues angle')).toBe('pi/4');
  expect(await text()).toMatch(/θ = 0\.785398 rad/);
});

test('quatcalc: quaternions in the host order, named order in the state', async () => {
  await open('widget=quatcalc&order=xyzw&q1=wxyz:0,0,1,0&q2=ZYX:0,90,0&v=1,2,3');
  // Fields in x, y, z, w order, each showing its component.
  const q1 = await page.$$eval('input[aria-label^="Quaternion 1 "]', (els) => els.map((e) => e.getAttribute('aria-label')));
  expect(q1).toEqual(['Quaternion 1 x', 'Quaternion 1 y', 'Quaternion 1 z', 'Quaternion 1 w']);
  expect(await values(['Quaternion 1 x', 'Quaternion 1 y', 'Quaternion 1 z', 'Quaternion 1 w'])).toEqual(['0', '1', '0', '0']);
  expect(Number(await value('Quaternion 2 y'))).toBeCloseTo(Math.SQRT1_2, 12);
  expect(await getState()).toEqual([
    ['q1', 'xyzw:0,1,0,0'],
    ['q2', `xyzw:0,${await value('Quaternion 2 y')},0,${await value('Quaternion 2 w')}`],
    ['v', '1,2,3'],
  ]);
  await type('Quaternion 1 w', 'cos(pi/8)');
  expect((await getState())[0]).toEqual(['q1', 'xyzw:0,1,0,cos(pi/8)']);
  await page.close();
  // The named order holds when the host's order is the other one.
  await open('widget=quatcalc&q1=xyzw:0,1,0,cos(pi/8)');
  expect(await values(['Quaternion 1 w', 'Quaternion 1 x', 'Quaternion 1 y', 'Quaternion 1 z'])).toEqual(['cos(pi/8)', '0', '1', '0']);
  expect((await getState())[0]).toEqual(['q1', 'wxyz:cos(pi/8),0,1,0']);
});

test('quatcalc: its order switch asks the host, which mounts it again with the same quaternions', async () => {
  await open('widget=quatcalc&q1=wxyz:1,2,3,4');
  await page.getByLabel('Quaternion calculator order', { exact: true }).selectOption('xyzw');
  await page.waitForFunction(() => location.hash.includes('order=xyzw'));
  expect(await values(['Quaternion 1 x', 'Quaternion 1 y', 'Quaternion 1 z', 'Quaternion 1 w'])).toEqual(['2', '3', '4', '1']);
  expect(await fragment()).toBe('#widget=quatcalc&order=xyzw&q1=xyzw:2,3,4,1');
  await page.getByLabel('Quaternion calculator order', { exact: true }).selectOption('wxyz');
  await page.waitForFunction(() => !location.hash.includes('order=xyzw'));
  expect(await values(['Quaternion 1 w', 'Quaternion 1 x', 'Quaternion 1 y', 'Quaternion 1 z'])).toEqual(['1', '2', '3', '4']);
});

test('transform: rotation, translation and the typed point from the fragment', async () => {
  await open('widget=transform&rotation=ZYX:90,0,0&translation=1,2,3&world=4,5,6');
  expect(Number(await value('Transform rotation z'))).toBeCloseTo(Math.SQRT1_2, 12);
  expect(await values(labels('Transform t'))).toEqual(['1', '2', '3']);
  expect(await values(labels('Transform world point'))).toEqual(['4', '5', '6']);
  expect(await text()).toMatch(/You typed p_w/);
  // p_o = Rᵀ (p_w − t) = Rz(−90°) (3, 3, 3) = (3, −3, 3)
  expect((await values(labels('Transform point'))).map(Number)).toEqual([3, -3, 3]);
  const state = await getState();
  expect(state.map(([k]) => k)).toEqual(['rotation', 'translation', 'world']);
  expect(state[2]).toEqual(['world', '4,5,6']);
  await type('Transform point x', '1');
  expect((await getState()).map(([k]) => k)).toEqual(['rotation', 'translation', 'point']);
  expect((await getState())[2]).toEqual(['point', '1,-3,3']);
  const link = await page.evaluate(() => location.hash);
  await page.close();
  await open(link.slice(1));
  expect(await values(labels('Transform point'))).toEqual(['1', '-3', '3']);
  expect(await text()).toMatch(/You typed p_o/);
});

// ---------------------------------------------------------------- hostile

const PAYLOADS = [
  '<img src=x onerror="window.__pwned=1">',
  '"><script>window.__pwned=1</script>',
  "1,0,0'><svg onload=alert(1)>",
  'javascript:alert(1)',
  '1,2,${alert(1)}',
  '{{constructor.constructor("alert(1)")()}}',
  'quat:1,0,0,0)<iframe src=javascript:alert(1)>',
  `${'9'.repeat(400)},0,0`,
  '1,0,0\u202e\u0000',
];
const KEYS = {
  between: ['a', 'b'],
  rodrigues: ['axis', 'angle', 'v'],
  quatcalc: ['q1', 'q2', 'v'],
  transform: ['rotation', 'translation', 'point', 'world'],
};

test.each(Object.keys(KEYS))('%s: hostile values run nothing, open the preset and are named', async (name) => {
  await open(`widget=${name}`);
  const preset = await text();
  const elements = await page.evaluate(() => document.querySelectorAll('img, script, iframe, svg').length);
  await page.close();
  for (const payload of PAYLOADS) {
    const params = new URLSearchParams([['widget', name], ...KEYS[name].map((k) => [k, payload])]);
    await open(params.toString());
    expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
    expect(await page.evaluate(() => document.querySelectorAll('img, script, iframe, svg').length)).toBe(elements);
    // transform: point and world together; one of them is named for that.
    const named = await note();
    for (const k of KEYS[name]) expect(named).toContain(`${k}:`);
    expect(await text()).toBe(preset + named);
    expect(await allText(page)).not.toMatch(/NaN|Infinity/);
    await closePage(site, page);
  }
  page = null;
});

test('values that read but are no direction or no rotation are named too', async () => {
  await open('widget=between&a=0,0,0&b=0,2,0');
  expect(await note()).toMatch(/a: a is the zero vector/);
  expect(await values(labels('Between a'))).toEqual(['1', '0', '0']);
  expect(await values(labels('Between b'))).toEqual(['0', '2', '0']);
  await page.close();
  await open('widget=quatcalc&q2=0,0,0,0');
  expect(await note()).toMatch(/q2: .*the quaternion at column 1 is zero, which is not a rotation/);
  await page.close();
  await open('widget=rodrigues&axis=0,0,0&angle=zzz');
  expect(await note()).toMatch(/axis: axis is the zero vector/);
  expect(await note()).toMatch(/angle: unknown name 'zzz'/);
  expect(await value('Rodrigues angle')).toBe('60');
});

// ---------------------------------------------------------------- Chinese

// Three English words in a row: a sentence left untranslated. Formulas and
// names (rotationBetween, scipy, sqrt) are single words.
const ENGLISH = /\b[A-Za-z]{2,}[ ,]+[A-Za-z]{2,}[ ,]+[A-Za-z]{2,}\b/;

test.each([
  ['between', '两个方向', '1 +'],
  ['rodrigues', '逐步计算', 'sqrt(-1)'],
  ['quatcalc', '顺序很重要', '2 3'],
  ['transform', '一个点，两个坐标系', ')'],
])('%s in Chinese: its strings, the core messages, the ignored settings', async (name, heading, bad) => {
  await open(`widget=${name}&lang=zh&${KEYS[name][0]}=%3Cb%3E,0,0,0`);
  const all = await text();
  expect(all).toContain(heading);
  expect(all).not.toMatch(ENGLISH);
  expect(await note()).toMatch(/^链接中已忽略：/);
  expect(await note()).toMatch(/第 1 列/);
  // The fields' accessible names are Chinese too; a bad entry reads in Chinese.
  const label = await page.$eval('input[type="text"]', (e) => e.getAttribute('aria-label'));
  expect(label).toMatch(/[\u4e00-\u9fff]/);
  const input = page.locator(`input[aria-label="${label}"]`);
  await input.fill(bad);
  expect(await input.getAttribute('aria-invalid')).toBe('true');
  const message = await page.textContent(`#${await input.getAttribute('aria-describedby')}`);
  expect(message).toMatch(/[\u4e00-\u9fff]/);
  expect(message).not.toMatch(ENGLISH);
});

test('a warning of the core in Chinese: a quaternion that is not unit', async () => {
  await open('widget=quatcalc&lang=zh&q1=wxyz:2,0,0,0');
  expect(await text()).toMatch(/这个四元数的长度为 2，不是 1（相差超过 1e-9）。/);
  await page.close();
  await open('widget=transform&lang=zh&rotation=wxyz:0,0,0,3');
  expect(await text()).toMatch(/这个四元数的长度为 3，不是 1（相差超过 1e-9）。/);
  await page.close();
  await open('widget=between&lang=zh&b=-1,0,0');
  expect(await text()).toMatch(/a 和 b 方向相反/);
});

// ---------------------------------------------------------------- pictures

test.each(Object.keys(KEYS))('%s: screenshots in en and zh, light and dark, wide and 400 px', async (name) => {
  await open(`widget=${name}`);
  await screenshot(page, `widget-b-${name}-en`, { fullPage: true });
  await page.close();
  await open(`widget=${name}&lang=zh&theme=dark`);
  await screenshot(page, `widget-b-${name}-zh-dark`, { fullPage: true });
  await page.setViewportSize({ width: 400, height: 900 });
  await page.evaluate(() => (document.documentElement.dataset.theme = 'light'));
  await page.waitForTimeout(100);
  // Nothing wider than the window.
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(400);
  await screenshot(page, `widget-b-${name}-zh-400`, { fullPage: true });
});
