// The lecture widgets (vectors, matrixcheck, rotvecinterp, explog, angvel,
// swingtwist), used as a student would: on the full page (index.html), alone
// in embed.html#widget=<name>&<state>, and under a bare host
// (harness.js) that reports the contract's details: getState,
// ignored, onState, and the strings that had no Chinese. Each widget shows
// the lecture's example first, then its singular cases and hostile input;
// screenshots of each (light, dark, zh, 400 px) go to build/screenshots.
const { harnessSite, closePage } = require('./harness-site.cjs');
const { mountEverySection } = require('./sections.cjs');

// The built site plus the harness, served together.
const { useSite, screenshot, allText } = harnessSite('rotlab-lecture-');
const site = useSite();

let page;
async function open(where) {
  if (page) await close();
  page = await site.open(where);
  return page;
}
// Every page closes with no console error.
async function close() {
  if (!page) return;
  await closePage(site, page);
  page = null;
}
afterEach(close);

const harness = (fragment) => open(`harness.html#${fragment}`);
const byLabel = (label) => page.getByLabel(label, { exact: true });
const type = (label, text) => byLabel(label).fill(text);
const value = (label) => byLabel(label).inputValue();
const invalid = (label) => byLabel(label).getAttribute('aria-invalid');
const getState = () => page.evaluate(() => window.harness.mounted.getState());
const ignored = () => page.evaluate(() => window.harness.mounted.ignored);
const stateCalls = () => page.evaluate(() => window.harness.calls.state);
const missing = () => page.evaluate(() => [...window.harness.missing]);
const widgetText = (sel = '.widget') => page.locator(sel).first().innerText();
const dataset = (key, sel = '.widget') => page.locator(sel).first().getAttribute(`data-${key}`);
async function typeAll(pairs) {
  for (const [label, text] of pairs) await type(label, text);
}
// The text of a result line: the term and its value.
const line = async (term) => {
  const pairs = await page.locator('.widget .pair').allInnerTexts();
  const found = pairs.find((p) => p.replace(/\s+/g, ' ').startsWith(term));
  if (!found) throw new Error(`no result line "${term}" in:\n${pairs.join('\n')}`);
  return found.replace(/\s+/g, ' ');
};
// Nothing executed, no element came from the payload, no NaN or Infinity.
async function expectInert() {
  expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
  expect(await page.$$('img[src="x"], script:not([src]), svg[onload], b[onmouseover], iframe')).toHaveLength(0);
  expect(await allText(page)).not.toMatch(/NaN|Infinity/);
}
const HOSTILE = '<img src=x onerror="window.__pwned=1">';
const HOSTILE_URL = encodeURIComponent(HOSTILE);

// Screenshots of one widget under the harness: light, dark, 400 px wide, zh.
async function shoot(name, fragment = '') {
  const extra = fragment ? `&${fragment}` : '';
  for (const [suffix, frag, width] of [
    ['light', '', 1280],
    ['dark', '&theme=dark', 1280],
    ['400px', '', 400],
    ['zh', '&lang=zh', 1280],
  ]) {
    await harness(`widget=${name}${frag}${extra}`);
    await page.setViewportSize({ width, height: 900 });
    await page.waitForTimeout(150);
    expect(await page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth)).toBe(true);
    await screenshot(page, `lecture-${name}-${suffix}`, { fullPage: true });
  }
}

// Mounting with a widget's own getState() shows the same thing again.
async function roundTrip(name, fragment, sel = '.widget .results') {
  await harness(`widget=${name}&${fragment}`);
  const shown = await page.locator(sel).allInnerTexts();
  const state = await getState();
  expect(state.length).toBeGreaterThan(0);
  const again = new URLSearchParams(state).toString();
  await harness(`widget=${name}&${again}`);
  expect(await ignored()).toEqual([]);
  expect(await page.locator(sel).allInnerTexts()).toEqual(shown);
  expect(await getState()).toEqual(state);
  return state;
}

describe('on the full page (index.html)', () => {
  test('each lecture widget has its section, shows the lecture example and follows typing', async () => {
    await open('');
    await mountEverySection(page);
    for (const id of ['vectors', 'matrixcheck', 'rotvecinterp', 'explog', 'angvel', 'swingtwist'])
      expect(await page.$$(`#${id} .widget`)).toHaveLength(1);
    const section = (id) => page.locator(`#${id}`).innerText();

    expect(await section('vectors')).toMatch(/\s45°/);
    await typeAll([
      ['Vectors a x', '1'],
      ['Vectors a y', '0'],
      ['Vectors a z', '0'],
      ['Vectors b x', '1'],
      ['Vectors b y', '2'],
      ['Vectors b z', '2'],
    ]);
    expect(await section('vectors')).toMatch(/70\.5288°/);

    expect(await section('matrixcheck')).toMatch(/120°/);
    await type('Matrix check row 3 column 3', '-1');
    expect(await page.getAttribute('#matrixcheck .widget', 'data-verdict')).toBe('not-orthogonal');

    expect(await page.getAttribute('#rotvecinterp .widget', 'data-case')).toBe('long-way');
    await type('Rotvec interpolation r1 z', '100');
    expect(await page.getAttribute('#rotvecinterp .widget', 'data-case')).toBe('same');

    expect(await section('explog')).toMatch(/0\.7071/);
    await type('Exp-log r z', '180');
    expect(await page.getAttribute('#explog .widget', 'data-case')).toBe('half-turn');

    expect(await section('angvel')).toMatch(/\(0, 0, 180\)°\/s/);
    await type('Angular velocity dt', '1');
    expect(await section('angvel')).toMatch(/\(0, 0, 90\)°\/s/);

    expect(await section('swingtwist')).toMatch(/90°/);
    await typeAll([
      ['Swing-twist q w', '0'],
      ['Swing-twist q x', '1'],
      ['Swing-twist q y', '0'],
      ['Swing-twist q z', '0'],
    ]);
    expect(await page.getAttribute('#swingtwist .widget', 'data-case')).toBe('half-swing');
    expect(await allText(page)).not.toMatch(/NaN|Infinity/);
    for (const id of ['vectors', 'swingtwist']) {
      const box = await page.$eval(`#${id}`, (e) => {
        e.scrollIntoView();
        const r = e.getBoundingClientRect();
        return { x: r.x, y: r.y + window.scrollY, width: r.width, height: r.height };
      });
      await screenshot(page, `lecture-page-${id}`, { clip: box, fullPage: true });
    }
  });

  test('in Chinese (lang=zh): the lecture widgets speak Chinese and leave no string untranslated', async () => {
    await open('#lang=zh');
    await mountEverySection(page);
    expect(await page.locator('#vectors').innerText()).toMatch(/点积/);
    expect(await page.locator('#matrixcheck').innerText()).toMatch(/行列式/);
    expect(await page.locator('#rotvecinterp').innerText()).toMatch(/分量插值/);
    expect(await page.locator('#explog').innerText()).toMatch(/对数/);
    expect(await page.locator('#angvel').innerText()).toMatch(/世界坐标系/);
    expect(await page.locator('#swingtwist').innerText()).toMatch(/扭转/);
    await type('向量 b x', 'x y');
    expect(await invalid('向量 b x')).toBe('true');
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    for (const name of ['vectors', 'matrixcheck', 'rotvecinterp', 'explog', 'angvel', 'swingtwist']) {
      await open(`embed.html#widget=${name}&lang=zh`);
      expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    }
  });
});

describe('vectors', () => {
  test('the lecture example: dot, cross, angle by atan2, projection and rejection', async () => {
    await harness('widget=vectors');
    expect(await value('Vectors a x')).toBe('2');
    expect(await line('a · b')).toMatch(/ 5$/);
    expect(await line('a × b')).toMatch(/\(0, 0, 5\)$/);
    expect(await line('‖a‖')).toMatch(/ 2\.236068$/);
    expect(await line('‖b‖')).toMatch(/ 3\.162278$/);
    expect(await line('angle θ')).toMatch(/ 45°$/);
    expect(await line('projection')).toMatch(/\(0\.5, 1\.5, 0\)$/);
    expect(await line('rejection')).toMatch(/\(1\.5, -0\.5, 0\)$/);
    expect(await widgetText()).toMatch(/arccos/);
    expect(await getState()).toEqual([]);
    expect(await ignored()).toEqual([]);
    await byLabel('Vectors angles in deg').uncheck();
    expect(await line('angle θ')).toMatch(/0\.785398 rad$/);
    expect(await getState()).toEqual([['rad', '']]);
  });

  test('parallel, opposite, perpendicular and zero vectors', async () => {
    await harness('widget=vectors');
    await typeAll([
      ['Vectors a x', '1'],
      ['Vectors a y', '2'],
      ['Vectors a z', '3'],
      ['Vectors b x', '2'],
      ['Vectors b y', '4'],
      ['Vectors b z', '6'],
    ]);
    expect(await dataset('case')).toBe('parallel');
    expect(await line('angle θ')).toMatch(/ 0°$/);
    expect(await line('rejection')).toMatch(/\(0, 0, 0\)$/);
    await typeAll([
      ['Vectors b x', '-1e-3'],
      ['Vectors b y', '-2e-3'],
      ['Vectors b z', '-3e-3'],
    ]);
    expect(await dataset('case')).toBe('opposite');
    expect(await line('angle θ')).toMatch(/180°$/);
    await typeAll([
      ['Vectors b x', '3'],
      ['Vectors b y', '0'],
      ['Vectors b z', '-1'],
    ]);
    expect(await dataset('case')).toBe('perpendicular');
    expect(await line('projection')).toMatch(/\(0, 0, 0\)$/);
    await typeAll([
      ['Vectors b x', '0'],
      ['Vectors b z', '0'],
    ]);
    expect(await dataset('case')).toBe('zero');
    expect(await line('angle θ')).toMatch(/undefined$/);
    // atan2 keeps a tiny angle that arccos would round to 0.
    await typeAll([
      ['Vectors a x', '1'],
      ['Vectors a y', '0'],
      ['Vectors a z', '0'],
      ['Vectors b x', '1'],
      ['Vectors b y', '1e-9'],
      ['Vectors b z', '0'],
    ]);
    await byLabel('Vectors angles in deg').uncheck();
    expect(await line('angle θ')).toMatch(/ 0 rad$/); // 1e-9 rad prints as 0 at 6 decimals
    expect(await dataset('case')).toBe('general');
    await expectInert();
    await screenshot(page, 'lecture-vectors-near-parallel', { fullPage: true });
  });

  test('text and HTML typed into a field: a message, the last result stays, nothing runs', async () => {
    await harness('widget=vectors');
    await type('Vectors a x', HOSTILE);
    expect(await invalid('Vectors a x')).toBe('true');
    expect(await line('a · b')).toMatch(/ 5$/);
    await type('Vectors b y', 'two');
    expect(await invalid('Vectors b y')).toBe('true');
    await expectInert();
    await type('Vectors a x', '2');
    await type('Vectors b y', '3');
    expect(await invalid('Vectors a x')).toBeNull();
    expect(await line('a · b')).toMatch(/ 5$/);
  });

  test('state: from the fragment, hostile values named and ignored, getState round trip', async () => {
    await harness('widget=vectors&a=1,1,0&b=sqrt(2),0,0');
    expect(await value('Vectors b x')).toBe('sqrt(2)');
    expect(await line('angle θ')).toMatch(/45°$/);
    expect(await getState()).toEqual([
      ['a', '1,1,0'],
      ['b', 'sqrt(2),0,0'],
    ]);
    await type('Vectors a z', '1');
    expect(await stateCalls()).toBeGreaterThan(0);
    expect(await getState()).toEqual([
      ['a', '1,1,1'],
      ['b', 'sqrt(2),0,0'],
    ]);

    await harness(`widget=vectors&a=${HOSTILE_URL}&b=1,2`);
    const why = await ignored();
    expect(why).toHaveLength(2);
    expect(why[0]).toMatch(/^a: /);
    expect(why[1]).toMatch(/^b: .*three numbers/);
    expect(await value('Vectors a x')).toBe('2');
    expect(await line('a · b')).toMatch(/ 5$/);
    await expectInert();

    await roundTrip('vectors', 'a=atan2(1,2),-1,0.5&b=0,0,3&rad');
  });

  test('embed.html: the state from the link, a hostile link named, the link follows typing', async () => {
    await open('embed.html#widget=vectors&a=1,1,0&b=1,0,0');
    expect(await page.locator('.widget').innerText()).toMatch(/45°/);
    await type('Vectors b y', '1');
    await page.waitForFunction(() => location.hash.includes('b=1,1,0'));
    const hash = await page.evaluate(() => location.hash);
    const shown = await page.locator('.widget .results').innerText();
    await open(`embed.html${hash}`);
    expect(await page.locator('.widget .results').innerText()).toBe(shown);

    await open(`embed.html#widget=vectors&a=${HOSTILE_URL}&b=<script>window.__pwned=1</script>`);
    expect(await page.textContent('.link-note')).toMatch(/a: .*b: /s);
    await expectInert();
  });

  test('the sketch turns when dragged or with the arrow keys, and keeps its numbers', async () => {
    await harness('widget=vectors');
    const sketch = page.locator('svg.sketch');
    const ends = () =>
      page.$$eval('svg.sketch line.vec', (ls) => ls.map((l) => [l.getAttribute('x2'), l.getAttribute('y2')].join(',')).join(' '));
    const before = await ends();
    const box = await sketch.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 20, { steps: 4 });
    await page.mouse.up();
    const dragged = await ends();
    expect(dragged).not.toBe(before);
    await sketch.focus();
    await page.keyboard.press('ArrowLeft');
    expect(await ends()).not.toBe(dragged);
    expect(await line('angle θ')).toMatch(/ 45°$/);
    await screenshot(page, 'lecture-vectors-turned', { fullPage: true });
  });

  test('zh: every string in Chinese, the fields named in Chinese', async () => {
    await harness('widget=vectors&lang=zh');
    expect(await value('向量 a x')).toBe('2');
    expect(await widgetText()).toMatch(/点积/);
    await type('向量 b x', 'abc');
    expect(await invalid('向量 b x')).toBe('true');
    await type('向量 b x', '0');
    await type('向量 b y', '0');
    expect(await dataset('case')).toBe('zero');
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('vectors'));
});

describe('matrixcheck', () => {
  test('the lecture example: a rotation, its axis and angle from R − Rᵀ', async () => {
    await harness('widget=matrixcheck');
    expect(await value('Matrix check row 1 column 3')).toBe('1');
    expect(await dataset('verdict')).toBe('rotation');
    expect(await line('orthogonality error')).toMatch(/ 0$/);
    expect(await line('determinant')).toMatch(/ 1$/);
    expect(await line('angle θ')).toMatch(/120°$/);
    expect(await line('axis u')).toMatch(/\(0\.5774, 0\.5774, 0\.5774\)$/);
    expect(await line('cos θ')).toMatch(/-0\.5$/);
    expect(await getState()).toEqual([]);
  });

  test('a reflection, a matrix that is not orthogonal, and the nearest rotation', async () => {
    await harness('widget=matrixcheck&matrix=1,0,0;0,1,0;0,0,-1');
    expect(await dataset('verdict')).toBe('reflection');
    expect(await line('determinant')).toMatch(/ -1$/);
    await harness('widget=matrixcheck&matrix=2,0,0;0,1,0;0,0,1');
    expect(await dataset('verdict')).toBe('not-orthogonal');
    expect(await line('orthogonality error')).toMatch(/ 3$/);
    expect(await page.locator('.widget .mat').first().innerText()).toMatch(/^1\s+0\s+0\s+0\s+1\s+0\s+0\s+0\s+1$/);
  });

  test('0° and 180°: R − Rᵀ vanishes and the axis needs another way', async () => {
    await harness('widget=matrixcheck&matrix=-1,0,0;0,-1,0;0,0,1');
    expect(await dataset('axis')).toBe('half-turn');
    expect(await line('angle θ')).toMatch(/180°$/);
    expect(await line('axis u')).toMatch(/none/);
    expect(await page.locator('.case').innerText()).toMatch(/\(0, 0, 1\)/);
    await screenshot(page, 'lecture-matrixcheck-half-turn', { fullPage: true });
    await harness('widget=matrixcheck&matrix=1,0,0;0,1,0;0,0,1');
    expect(await dataset('axis')).toBe('identity');
    expect(await line('angle θ')).toMatch(/ 0°$/);
  });

  test('hostile fields and links', async () => {
    await harness('widget=matrixcheck&matrix=<svg onload=window.__pwned=1>');
    expect((await ignored())[0]).toMatch(/^matrix: .*three rows/);
    expect(await dataset('verdict')).toBe('rotation');
    await type('Matrix check row 2 column 2', HOSTILE);
    expect(await invalid('Matrix check row 2 column 2')).toBe('true');
    expect(await line('angle θ')).toMatch(/120°$/);
    await expectInert();
    await harness('widget=matrixcheck&matrix=1,0,0;0,1,0;0,0,1e400');
    expect((await ignored())[0]).toMatch(/^matrix: /);
    await expectInert();
  });

  test('getState round trip, embed.html and zh', async () => {
    const state = await roundTrip('matrixcheck', 'matrix=cos(30°),-sin(30°),0;sin(30°),cos(30°),0;0,0,1&rad');
    expect(state).toEqual([
      ['matrix', 'cos(30°),-sin(30°),0;sin(30°),cos(30°),0;0,0,1'],
      ['rad', ''],
    ]);
    await open('embed.html#widget=matrixcheck&matrix=0,-1,0;1,0,0;0,0,1');
    expect(await page.locator('.widget').innerText()).toMatch(/90°/);
    await harness('widget=matrixcheck&lang=zh&matrix=-1,0,0;0,-1,0;0,0,1');
    expect(await value('矩阵检验 第 1 行第 1 列')).toBe('-1');
    expect(await widgetText()).toMatch(/旋转矩阵/);
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('matrixcheck'));
});

describe('rotvecinterp', () => {
  test('the lecture example: near 180° component-wise goes the long way', async () => {
    await harness('widget=rotvecinterp');
    expect(await value('Rotvec interpolation r0 z')).toBe('170');
    expect(await dataset('case')).toBe('long-way');
    expect(await line('component-wise r_t')).toMatch(/\(0, 0, 0\)°$/);
    expect(await line('offset')).toMatch(/\(0, 0, -?180\)°$/);
    expect(await line('angle between')).toMatch(/180°$/);
    expect(await line('component-wise: turned')).toMatch(/340°$/);
    expect(await line('offset: turned')).toMatch(/ 20°$/);
    expect(await line('offset: angular speed')).toMatch(/constant/);
    await byLabel('Rotvec interpolation t').fill('0');
    expect(await line('component-wise r_t')).toMatch(/\(0, 0, 170\)°$/);
    expect(await getState()).toEqual([['t', '0']]);
    await byLabel('Rotvec interpolation angles in deg').uncheck();
    expect(await value('Rotvec interpolation r0 z')).toMatch(/^2\.96705972/);
    expect(await line('component-wise r_t')).toMatch(/\(0, 0, 2\.96706\) rad$/);
  });

  test('close rotations agree; a general pair differs in speed', async () => {
    await harness('widget=rotvecinterp&from=rotvec:0,0,10&to=rotvec:0,0,40&t=0.25');
    expect(await dataset('case')).toBe('same');
    expect(await line('component-wise r_t')).toMatch(/\(0, 0, 17\.5\)°$/);
    await harness('widget=rotvecinterp&from=rotvec:150,0,0&to=rotvec:0,150,0');
    expect(await dataset('case')).not.toBe('same');
    expect(await line('component-wise: angular speed')).not.toMatch(/constant/);
  });

  test('play advances t; hostile fields and links', async () => {
    await harness(`widget=rotvecinterp&from=${HOSTILE_URL}&to=ZYX:0,0,0&t=2`);
    const why = await ignored();
    expect(why).toHaveLength(2);
    expect(why[0]).toMatch(/^from: /);
    expect(why[1]).toMatch(/^t: .*0 to 1/);
    expect(await value('Rotvec interpolation r0 z')).toBe('170');
    expect(await value('Rotvec interpolation r1 z')).toBe('0');
    const t0 = Number(await dataset('t'));
    await page.getByRole('button', { name: 'Play', exact: true }).click();
    await page.waitForTimeout(600);
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    expect(Number(await dataset('t'))).not.toBe(t0);
    await type('Rotvec interpolation r1 x', HOSTILE);
    expect(await invalid('Rotvec interpolation r1 x')).toBe('true');
    await expectInert();
  });

  test('getState round trip, embed.html and zh', async () => {
    const state = await roundTrip('rotvecinterp', 'from=rotvec:90,0,0&to=ZYX:0,0,120&t=0.3');
    expect(state).toEqual([
      ['from', 'rotvec:90,0,0'],
      ['to', 'rotvec:120,0,0'],
      ['t', '0.3'],
    ]);
    await open('embed.html#widget=rotvecinterp&from=rotvec:0,0,10&to=rotvec:0,0,40&t=0.25');
    expect(await page.locator('.widget').innerText()).toMatch(/17\.5/);
    await harness('widget=rotvecinterp&lang=zh');
    expect(await value('旋转向量插值 r0 z')).toBe('170');
    expect(await widgetText()).toMatch(/分量插值/);
    await page.getByRole('button', { name: '播放', exact: true }).click();
    await page.getByRole('button', { name: '暂停', exact: true }).click();
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('rotvecinterp'));
});

describe('explog', () => {
  test('the lecture example: exp of 90° about z, the log back, the half angle', async () => {
    await harness('widget=explog');
    expect(await value('Exp-log r z')).toBe('90');
    expect(await page.locator('.widget .mat').nth(1).innerText()).toMatch(/^0\s+-1\s+0\s+1\s+0\s+0\s+0\s+0\s+1$/);
    expect(await line('log R, as a rotation vector')).toMatch(/\(0, 0, 90\)°$/);
    expect(await line('q = exp(v)')).toMatch(/\(0\.7071, 0, 0, 0\.7071\)$/);
    expect(await line('2 log q')).toMatch(/\(0, 0, 90\)°$/);
    expect(await line('2 log(−q)')).toMatch(/\(0, 0, -270\)°$/);
    expect(await dataset('case')).toBe('same');
  });

  test('180°: the two-valued log; beyond 180°: log returns the shorter vector', async () => {
    await harness('widget=explog&r=0,0,180');
    expect(await dataset('case')).toBe('half-turn');
    expect(await line('2 log q')).toMatch(/\(0, 0, 180\)°$/);
    expect(await line('2 log(−q)')).toMatch(/\(0, 0, -180\)°$/);
    await screenshot(page, 'lecture-explog-half-turn', { fullPage: true });
    await type('Exp-log r z', '270');
    expect(await dataset('case')).toBe('wrapped');
    expect(await line('log R, as a rotation vector')).toMatch(/\(0, 0, -90\)°$/);
    await type('Exp-log r z', '0');
    expect(await dataset('case')).toBe('identity');
  });

  test('the host order, hostile input, getState round trip, zh', async () => {
    await harness('widget=explog&order=xyzw');
    expect(await line('q = exp(v)')).toMatch(/\(0, 0, 0\.7071, 0\.7071\)$/);
    await harness(`widget=explog&r=${HOSTILE_URL}`);
    expect((await ignored())[0]).toMatch(/^r: /);
    await type('Exp-log r x', '</code><script>window.__pwned=1</script>');
    expect(await invalid('Exp-log r x')).toBe('true');
    await expectInert();
    await roundTrip('explog', 'r=pi/4,0,pi/4&rad');
    await open('embed.html#widget=explog&r=0,0,180');
    expect(await page.locator('.widget').innerText()).toMatch(/180/);
    await harness('widget=explog&lang=zh&r=0,0,180');
    expect(await widgetText()).toMatch(/两个值/);
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('explog'));
});

describe('angvel', () => {
  test('the lecture example: world and body angular velocity', async () => {
    await harness('widget=angvel');
    expect(await value('Angular velocity q0 w')).toBe('sqrt(1/2)');
    expect(await line('ω = 2 log(q1 q0*)')).toMatch(/\(0, 0, 180\)°\/s$/);
    expect(await line('ω_b = 2 log(q0* q1)')).toMatch(/\(0, 180, 0\)°\/s$/);
    expect(await line('check: R0ᵀ ω')).toMatch(/\(0, 180, 0\)°\/s$/);
    expect(await line('angle turned θ')).toMatch(/ 90°$/);
    expect(await line('speed')).toMatch(/180°\/s$/);
    await byLabel('Angular velocity angles in deg').uncheck();
    expect(await line('ω = 2 log(q1 q0*)')).toMatch(/\(0, 0, 3\.1416\) rad\/s$/);
  });

  test('the far side of the sphere, the same orientation, a half turn, a bad dt', async () => {
    await harness('widget=angvel');
    await typeAll([
      ['Angular velocity q1 w', '-0.5'],
      ['Angular velocity q1 x', '-0.5'],
      ['Angular velocity q1 y', '-0.5'],
      ['Angular velocity q1 z', '-0.5'],
    ]);
    expect(await dataset('case')).toBe('far-side');
    expect(await line('ω = 2 log(q1 q0*)')).toMatch(/\(0, 0, 180\)°\/s$/);
    await typeAll([
      ['Angular velocity q1 w', '1'],
      ['Angular velocity q1 x', '1'],
      ['Angular velocity q1 y', '0'],
      ['Angular velocity q1 z', '0'],
    ]);
    expect(await dataset('case')).toBe('still');
    await typeAll([
      ['Angular velocity q1 w', '0'],
      ['Angular velocity q1 x', '0'],
      ['Angular velocity q1 y', '1'],
      ['Angular velocity q1 z', '1'],
    ]);
    expect(await dataset('case')).toBe('half-turn');
    await type('Angular velocity dt', '0');
    expect(await invalid('Angular velocity dt')).toBe('true');
    await type('Angular velocity dt', HOSTILE);
    expect(await invalid('Angular velocity dt')).toBe('true');
    await expectInert();
  });

  test('the host order, hostile links, getState round trip, zh', async () => {
    await harness('widget=angvel&order=xyzw&from=quat:0,0,0,1&to=quat:0,0,sqrt(1/2),sqrt(1/2)&dt=2');
    expect(await value('Angular velocity q0 w')).toBe('1');
    expect(await value('Angular velocity q1 z')).toBe('sqrt(1/2)');
    expect(await line('ω = 2 log(q1 q0*)')).toMatch(/\(0, 0, 45\)°\/s$/);
    const first = await page.locator('.widget .vec').first().innerText();
    expect(first.replace(/\s+/g, ' ').trim().startsWith('x y z w')).toBe(true);
    await harness(`widget=angvel&from=${HOSTILE_URL}&dt=-1`);
    const why = await ignored();
    expect(why[0]).toMatch(/^from: /);
    expect(why[1]).toMatch(/^dt: .*positive/);
    await expectInert();
    const state = await roundTrip('angvel', 'from=ZYX:30,0,0&to=rotvec:0,90,0&dt=0.1');
    expect(state.map(([k]) => k)).toEqual(['from', 'to', 'dt']);
    // The state does not depend on the order: mounted again in x,y,z,w, ω is the same.
    const omega = [await line('ω = 2 log(q1 q0*)'), await line('ω_b = 2 log(q0* q1)')];
    await harness(`widget=angvel&order=xyzw&${new URLSearchParams(state)}`);
    expect([await line('ω = 2 log(q1 q0*)'), await line('ω_b = 2 log(q0* q1)')]).toEqual(omega);
    await open('embed.html#widget=angvel&dt=1');
    expect(await page.locator('.widget').innerText()).toMatch(/\(0, 0, 90\)°\/s/);
    await harness('widget=angvel&lang=zh');
    expect(await value('角速度 dt')).toBe('0.5');
    expect(await widgetText()).toMatch(/世界坐标系/);
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('angvel'));
});

describe('swingtwist', () => {
  test('the lecture example: 90° about z, then 90° about x, split again', async () => {
    await harness('widget=swingtwist');
    expect(await value('Swing-twist q y')).toBe('-0.5');
    expect(await line('twist = ')).toMatch(/\(0\.7071, 0, 0, 0\.7071\)$/);
    expect(await line('twist angle')).toMatch(/ 90°$/);
    expect(await line('swing = ')).toMatch(/\(0\.7071, 0\.7071, 0, 0\)$/);
    expect(await line('swing angle')).toMatch(/ 90°$/);
    expect(await line('swing as a rotation')).toMatch(/90° about \(1, 0, 0\)$/);
    expect(await line('check')).toMatch(/\(0\.5, 0\.5, -0\.5, 0\.5\)$/);
    expect(await dataset('case')).toBe('general');
  });

  test('the singular half-turn swing, a pure twist, a pure swing, a zero axis', async () => {
    await harness('widget=swingtwist&q=quat:0,1,0,0');
    expect(await dataset('case')).toBe('half-swing');
    expect(await line('twist = ')).toMatch(/\(1, 0, 0, 0\)$/);
    await screenshot(page, 'lecture-swingtwist-half-swing', { fullPage: true });
    await harness('widget=swingtwist&q=axis:0,0,1:50');
    expect(await dataset('case')).toBe('twist-only');
    expect(await line('twist angle')).toMatch(/ 50°$/);
    await harness('widget=swingtwist&q=axis:1,1,0:50');
    expect(await dataset('case')).toBe('swing-only');
    await typeAll([
      ['Swing-twist axis x', '0'],
      ['Swing-twist axis y', '0'],
      ['Swing-twist axis z', '0'],
    ]);
    expect(await invalid('Swing-twist axis x')).toBe('true');
    await expectInert();
  });

  test('hostile links, getState round trip, embed.html and zh', async () => {
    await harness(`widget=swingtwist&q=${HOSTILE_URL}&axis=0,0,0`);
    const why = await ignored();
    expect(why).toHaveLength(2);
    expect(why[0]).toMatch(/^q: /);
    expect(why[1]).toMatch(/^axis: /);
    expect(await value('Swing-twist q y')).toBe('-0.5');
    await expectInert();
    await roundTrip('swingtwist', 'q=ZYX:40,30,20&axis=1,1,0');
    await open('embed.html#widget=swingtwist&q=quat:0,1,0,0');
    expect(await page.locator('.widget').innerText()).toMatch(/half turn/);
    await harness('widget=swingtwist&lang=zh&q=quat:0,1,0,0');
    expect(await value('摆动扭转 轴 z')).toBe('1');
    expect(await widgetText()).toMatch(/扭转/);
    expect(await missing()).toEqual([]);
  });

  test('screenshots', () => shoot('swingtwist'));
});
