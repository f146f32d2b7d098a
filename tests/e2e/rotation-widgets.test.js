// The converter, the 3D view, the gimbal and the interpolation comparison
// under the widget contract (lib/widgets.js): state in and out (opts.state,
// getState, onState, ignored), the host's quaternion order, and both
// languages, with screenshots of each in zh and en, light and dark.
//
// They are mounted by a bare host (harness.js, bundled into a copy of the
// built site by harness-site.cjs), so the contract is tested apart from the page's and the
// embed page's hosts; the embed page is tested too, at the end.
const { loadRotLab } = require('../..');
const messages = require('../../js/messages/index.cjs');
const { harnessSite, closePage } = require('./harness-site.cjs');
const { installTrap, openHtml, coursePage, widgetsSettled } = require('./hosts.cjs');

const { useSite, screenshot, allText } = harnessSite('rotlab-harness-a-');
const site = useSite();

let page;
const open = async (fragment) => {
  page = await site.open(`harness.html#${fragment}`);
  return page;
};
// Every page closes with no console error.
async function close() {
  if (!page) return;
  await closePage(site, page);
  page = null;
}
afterEach(close);

const byLabel = (label) => page.getByLabel(label, { exact: true });
const value = (label) => byLabel(label).inputValue();
const getState = () => page.evaluate(() => window.harness.mounted.getState());
const ignored = () => page.evaluate(() => window.harness.mounted.ignored);
const calls = () => page.evaluate(() => window.harness.calls);
const missing = () => page.evaluate(() => [...window.harness.missing]);
const endSummary = (k) => page.locator('.interp-end-summary').nth(k).innerText();

describe('interpolation: from, to, t, arc, seq, example', () => {
  test('the entry is reachable as slerp and lists its keys', async () => {
    await open('widget=slerp');
    expect(await page.evaluate(() => window.harness.entry)).toEqual({
      name: 'interpolation',
      keys: ['from', 'to', 't', 'arc', 'seq', 'example'],
      aliases: ['slerp'],
    });
    // The preset: the lecture's example, nothing to write.
    expect(await value('Interpolation from')).toBe('XYZ:0,-90,0');
    expect(await value('Interpolation to')).toBe('XYZ:0,90,0');
    expect(await getState()).toEqual([]);
    expect(await ignored()).toEqual([]);
  });

  test('from and to set the ends, in any readRotation notation', async () => {
    await open('widget=slerp&from=XYZ:0,0,0&to=axis:0,1,0:90');
    expect(await value('Interpolation from')).toBe('XYZ:0,0,0');
    expect(await value('Interpolation to')).toBe('axis:0,1,0:90');
    expect(await endSummary(0)).toMatch(/no turn/);
    expect(await endSummary(1)).toMatch(/90° about \(0, 1, 0\)/);
    expect(await byLabel('Interpolation example').inputValue()).toBe('custom');
    expect(await getState()).toEqual([
      ['from', 'XYZ:0,0,0'],
      ['to', 'axis:0,1,0:90'],
    ]);
    // slerp over 90° at constant speed: 90°/t.
    const speed = page.getByRole('img', { name: 'Angular speed over t', exact: true });
    expect(Number(await speed.getAttribute('data-slerp-speed-min')) * (180 / Math.PI)).toBeCloseTo(90, 6);
  });

  test('a quaternion end follows the host order', async () => {
    await open('widget=slerp&order=xyzw&from=quat:0,0,0,1&to=quat:0,0.7071067811865476,0,0.7071067811865476');
    expect(await endSummary(1)).toMatch(/90° about \(0, 1, 0\)/);
    expect(await endSummary(1)).toMatch(/q \(x, y, z, w\) = \(0, 0\.7071, 0, 0\.7071\)/);
    expect(await page.textContent('.interp-example')).toMatch(/quat:x,y,z,w/);
  });

  test('example, t, arc and seq are read and written back', async () => {
    await open('widget=interpolation&example=across-180&t=0.25&arc=longer&seq=zyx');
    expect(await byLabel('Interpolation example').inputValue()).toBe('across-180');
    expect(await value('Interpolation from')).toBe('XYZ:0,0,-170');
    expect(Number(await page.getAttribute('.widget.interpolation', 'data-t'))).toBeCloseTo(0.25, 9);
    expect(await byLabel('Longer arc').isChecked()).toBe(true);
    expect(await byLabel('Euler-lerp axis order').inputValue()).toBe('zyx');
    expect(await getState()).toEqual([
      ['example', 'across-180'],
      ['t', '0.25'],
      ['arc', 'longer'],
      ['seq', 'zyx'],
    ]);
  });

  test('hostile or broken values open the preset and are named, never run', async () => {
    const hostile = new URLSearchParams([
      ['from', '<img src=x onerror="window.__pwned=1">'],
      ['to', 'javascript:window.__pwned=1'],
      ['t', '2'],
      ['arc', '<b onmouseover=alert(1)>'],
      ['seq', 'XXY'],
      ['example', '<script>window.__pwned=1</script>'],
    ]);
    await open(`widget=slerp&${hostile}`);
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.$$('img, b, script:not([src])')).toHaveLength(0);
    const list = await ignored();
    expect(list.map((s) => s.split(':')[0]).sort()).toEqual(['arc', 'example', 'from', 'seq', 't', 'to']);
    for (const s of list) expect(s.length).toBeGreaterThan(10);
    expect(await value('Interpolation from')).toBe('XYZ:0,-90,0');
    expect(await value('Interpolation to')).toBe('XYZ:0,90,0');
    expect(await byLabel('Shorter arc').isChecked()).toBe(true);
    expect(await getState()).toEqual([]);
    expect(await allText(page)).not.toMatch(/NaN|Infinity/);
    for (const bad of ['1e400', 'NaN', '-0.5', 'abc']) {
      await close();
      await open(`widget=slerp&t=${encodeURIComponent(bad)}`);
      expect(await ignored()).toHaveLength(1);
      expect(Number(await page.getAttribute('.widget.interpolation', 'data-t'))).toBe(0.5);
    }
  });

  test('typed ends: a bad one is marked and the last good end stays; getState round-trips', async () => {
    await open('widget=interpolation');
    await byLabel('Interpolation from').fill('quat:0,0,0,0');
    expect(await byLabel('Interpolation from').getAttribute('aria-invalid')).toBe('true');
    const msgId = await byLabel('Interpolation from').getAttribute('aria-describedby');
    expect((await page.textContent(`#${msgId}`)).length).toBeGreaterThan(5);
    expect(await getState()).toEqual([]);
    await byLabel('Interpolation from').fill('ZYX:10,20,30');
    expect(await byLabel('Interpolation from').getAttribute('aria-invalid')).toBeNull();
    // Three angles alone are in the Euler-lerp sequence.
    await byLabel('Euler-lerp axis order').selectOption('zyx');
    await byLabel('Interpolation to').fill('0, 45, 0');
    await byLabel('Longer arc').check();
    await byLabel('t').fill('0.3');
    const state = await getState();
    expect(state).toEqual([
      ['from', 'ZYX:10,20,30'],
      ['to', 'zyx:0, 45, 0'],
      ['t', '0.3'],
      ['arc', 'longer'],
      ['seq', 'zyx'],
    ]);
    expect((await calls()).state).toBeGreaterThanOrEqual(5);
    const summaries = [await endSummary(0), await endSummary(1)];
    await close();
    await open(`widget=interpolation&${new URLSearchParams(state)}`);
    expect(await getState()).toEqual(state);
    expect([await endSummary(0), await endSummary(1)]).toEqual(summaries);
    expect(await ignored()).toEqual([]);
  });

  // showT once hid the translator t under the number t, so this message came
  // out in English on a Chinese page.
  test.each(['en', 'zh'])('when the core refuses the matrices at t, the status says why in %s', async (lang) => {
    const rl = await loadRotLab();
    let refusal;
    try {
      rl.interpolate('slerp', { w: 0, x: 0, y: 0, z: 0 }, { w: 1, x: 0, y: 0, z: 0 }, 0.5);
    } catch (e) {
      refusal = e;
    }
    expect(refusal.code).toBe('ZERO_QUATERNION');
    await open(`widget=interpolation&lang=${lang}&fault=interpolate`);
    const status = await page.locator('.interp-status').innerText();
    expect(status).toBe(messages.render(refusal.code, refusal.params, lang, { withFunction: false }));
    expect(await missing()).toEqual([]);
  });
});

describe('converter: the rotation keys, the host order', () => {
  test('a rotation in the state opens it; getState writes it back', async () => {
    await open('widget=converter&euler=ZYX:72,45,61&deg');
    expect(Number(await value('Angle'))).toBeCloseTo(81.3929, 3);
    expect(await getState()).toEqual([['euler', 'ZYX:72,45,61']]);
    await byLabel('Euler angle 1').fill('10');
    expect(await getState()).toEqual([['euler', 'ZYX:10,45,61']]);
    expect((await calls()).state).toBeGreaterThan(0);
    await byLabel('Degrees').uncheck();
    const state = await getState();
    expect(state.map(([k]) => k)).toEqual(['euler', 'rad']);
    const w = await value('Quaternion w');
    await close();
    await open(`widget=converter&${new URLSearchParams(state)}`);
    expect(await value('Quaternion w')).toBe(w);
    expect(await byLabel('Degrees').isChecked()).toBe(false);
  });

  test('a matrix stays as typed; the preset writes nothing', async () => {
    await open('widget=converter&matrix=2,0,0;0,1,0;0,0,1');
    expect(await value('Matrix row 1 column 1')).toBe('2');
    expect(await getState()).toEqual([['matrix', '2,0,0;0,1,0;0,0,1']]);
    await close();
    await open('widget=converter');
    expect(await getState()).toEqual([]);
  });

  test('bad or doubled rotations are named and ignored', async () => {
    await open(`widget=converter&euler=${encodeURIComponent('<img src=x onerror="window.__pwned=1">')}&quat=1,0,0,0`);
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    const list = await ignored();
    expect(list).toHaveLength(2);
    expect(list.find((s) => s.startsWith('euler: '))).toBeDefined();
    expect(list).toContain('quat: only one rotation per link');
    // The preset stays: the lecture's example, w = cos(81.11°/2).
    expect(Number(await value('Quaternion w'))).toBeCloseTo(0.759765, 5);
  });

  test('the order comes from the host; changing it tells the host', async () => {
    await open('widget=converter&order=xyzw&euler=XYZ:90,0,0');
    expect(await byLabel('Quaternion order').inputValue()).toBe('xyzw');
    expect(await page.$$eval('.quat-row input', (els) => els.map((e) => e.getAttribute('aria-label')))).toEqual([
      'Quaternion x',
      'Quaternion y',
      'Quaternion z',
      'Quaternion w',
    ]);
    await byLabel('Quaternion order').selectOption('wxyz');
    expect((await calls()).order).toEqual(['wxyz']);
    expect(await page.$$eval('.quat-row input', (els) => els[0].getAttribute('aria-label'))).toBe('Quaternion w');
    // The order is the host's setting, not the converter's state.
    expect(await getState()).toEqual([['euler', 'XYZ:90,0,0']]);
  });
});

describe('Chinese', () => {
  test('the converter speaks Chinese, with its own accessible names', async () => {
    await open('widget=converter&lang=zh&euler=ZYX:72,45,60');
    expect(Number(await value('转角'))).toBeCloseTo(81.1131, 3);
    expect(await page.textContent('.converter')).toMatch(/旋转矩阵 R.*欧拉角.*轴角.*旋转向量.*四元数/s);
    expect(await page.textContent('.converter')).toMatch(/内旋 ZYX/);
    await byLabel('欧拉角 1').fill('abc');
    expect(await byLabel('欧拉角 1').getAttribute('aria-invalid')).toBe('true');
    const msgId = await byLabel('欧拉角 1').getAttribute('aria-describedby');
    expect(await page.textContent(`#${msgId}`)).toMatch(/[\u4e00-\u9fff]/);
    // The core's warnings too.
    await byLabel('欧拉角顺序').selectOption('XYZ');
    for (const [n, v] of [
      [1, '0'],
      [2, '90'],
      [3, '0'],
    ])
      await byLabel(`欧拉角 ${n}`).fill(v);
    expect(await page.textContent('[data-warning="GIMBAL_LOCK"]')).toMatch(/万向节死锁/);
    expect(await missing()).toEqual([]);
  });

  test('the interpolation comparison speaks Chinese', async () => {
    await open('widget=slerp&lang=zh&from=XYZ:0,0,0&to=axis:0,1,0:90');
    const text = await page.textContent('.interpolation');
    for (const s of ['起点 q₀', '终点 q₁', '播放', '短弧', '角速度', '绕 (0, 1, 0) 转 90°', '不转动']) expect(text).toContain(s);
    expect(await value('插值起点')).toBe('XYZ:0,0,0');
    await page.getByRole('button', { name: '播放' }).click();
    await page.getByRole('button', { name: '暂停' }).click();
    expect(await ignored()).toEqual([]);
    expect(await missing()).toEqual([]);
    await close();
    // What a link could not set is named in Chinese too.
    await open(`widget=slerp&lang=zh&from=${encodeURIComponent('<b>')}&t=7`);
    const list = await ignored();
    expect(list).toHaveLength(2);
    for (const s of list) expect(s).toMatch(/^(from|t)：.*[\u4e00-\u9fff]/);
    expect(await missing()).toEqual([]);
  });

  test('the gimbal and the 3D view speak Chinese', async () => {
    await open('widget=gimbal&lang=zh&euler=XYZ:0,90,0');
    expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
    expect(await page.textContent('.gimbal')).toMatch(/万向节死锁：外环 X 和中环 Y/);
    expect(await page.textContent('.gimbal')).toMatch(/内旋 XYZ：外环 X θ1 = 0°，中环 Y θ2 = 90°/);
    expect(await page.textContent('.gimbal')).toContain('重置视角');
    expect(await missing()).toEqual([]);
    await close();
    await open('widget=view3d&lang=zh&euler=ZYX:72,45,60');
    expect(await page.textContent('.viewer')).toMatch(/旋转轴 \(0\.275, 0\.83, 0\.485\)，转角 81\.11°/);
    expect(await missing()).toEqual([]);
  });
});

describe('screenshots: zh and en, light and dark, 400 px', () => {
  const cases = [
    ['converter', 'euler=ZYX:72,45,60'],
    ['view3d', 'euler=ZYX:72,45,60'],
    ['gimbal', 'euler=XYZ:20,89,30'],
    ['interpolation', 'example=zyx'],
  ];
  test.each(cases)('%s', async (name, state) => {
    for (const lang of ['en', 'zh']) {
      await open(`widget=${name}&lang=${lang}&${state}`);
      await page.waitForTimeout(300);
      for (const theme of ['light', 'dark']) {
        await page.evaluate((th) => (document.documentElement.dataset.theme = th), theme);
        await page.waitForTimeout(200);
        await screenshot(page, `a-${name}-${lang}-${theme}`, { fullPage: true });
      }
      await page.setViewportSize({ width: 400, height: 900 });
      await page.waitForTimeout(200);
      expect(await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth)).toBeLessThanOrEqual(0);
      await screenshot(page, `a-${name}-${lang}-narrow`, { fullPage: true });
      expect(await missing()).toEqual([]);
      await close();
    }
  });
});

describe('embed.html', () => {
  const embed = async (fragment) => {
    page = await site.open(`embed.html#${fragment}`);
    return page;
  };
  const hash = () => page.evaluate(() => decodeURIComponent(location.hash));

  test('widget=slerp with from and to shows those ends, and the link follows every change', async () => {
    await embed('widget=slerp&from=XYZ:0,0,0&to=axis:0,1,0:90');
    expect(await page.$$('.widget.interpolation')).toHaveLength(1);
    expect(await value('Interpolation from')).toBe('XYZ:0,0,0');
    expect(await endSummary(1)).toMatch(/90° about \(0, 1, 0\)/);
    expect(await hash()).toBe('#widget=slerp&from=XYZ:0,0,0&to=axis:0,1,0:90');
    await byLabel('Interpolation to').fill('ZYX:72,45,60');
    await byLabel('Longer arc').check();
    expect(await hash()).toBe('#widget=slerp&from=XYZ:0,0,0&to=ZYX:72,45,60&arc=longer');
    const link = await hash();
    await close();
    await embed(link.slice(1));
    expect(await value('Interpolation to')).toBe('ZYX:72,45,60');
    expect(await byLabel('Longer arc').isChecked()).toBe(true);
    expect(await page.textContent('.link-note')).toBe('');
  });

  test('hostile from and to open the preset, are named and never run', async () => {
    await embed(
      `widget=slerp&from=${encodeURIComponent('<img src=x onerror="window.__pwned=1">')}&to=${encodeURIComponent('quat:0,0,0,0')}`,
    );
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.$$('img')).toHaveLength(0);
    expect(await value('Interpolation from')).toBe('XYZ:0,-90,0');
    expect(await value('Interpolation to')).toBe('XYZ:0,90,0');
    const note = await page.textContent('.link-note');
    expect(note).toMatch(/Ignored from the link: .*from: .*to: /);
    expect(await allText(page)).not.toMatch(/NaN|Infinity/);
  });

  test('lang=zh: the interpolation, the converter, the gimbal and the 3D view in Chinese', async () => {
    await embed('widget=slerp&lang=zh&from=XYZ:0,0,0&to=axis:0,1,0:90&t=9');
    expect(await value('插值起点')).toBe('XYZ:0,0,0');
    expect(await page.textContent('.interpolation')).toContain('绕 (0, 1, 0) 转 90°');
    expect(await page.textContent('.link-note')).toMatch(/^链接中已忽略：t：/);
    await close();
    await embed('widget=converter&lang=zh&euler=XYZ:0,90,0');
    expect(await page.textContent('[data-warning="GIMBAL_LOCK"]')).toMatch(/万向节死锁/);
    expect(Number(await value('转角'))).toBeCloseTo(90, 9);
    await close();
    await embed('widget=gimbal&lang=zh&euler=XYZ:0,90,0');
    expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
    expect(await page.textContent('.gimbal')).toMatch(/万向节死锁/);
    await close();
    await embed('widget=view3d&lang=zh&euler=ZYX:72,45,60');
    expect(await page.textContent('.viewer')).toMatch(/旋转轴 \(0\.275, 0\.83, 0\.485\)，转角 81\.11°/);
  });

  test('the converter takes the order from the link; its own switch remounts in the new order', async () => {
    await embed('widget=converter&order=xyzw&euler=XYZ:90,0,0');
    expect(await byLabel('Quaternion order').inputValue()).toBe('xyzw');
    expect(await page.$$eval('.quat-row input', (els) => els[0].getAttribute('aria-label'))).toBe('Quaternion x');
    await byLabel('Quaternion order').selectOption('wxyz');
    expect(await page.$$eval('.quat-row input', (els) => els[0].getAttribute('aria-label'))).toBe('Quaternion w');
    expect(await hash()).toBe('#widget=converter&euler=XYZ:90,0,0');
    expect(Number(await value('Angle'))).toBeCloseTo(90, 9);
  });
});

describe('<rotlab-widget>', () => {
  test('name="slerp" with from and to opens the interpolation with those ends, in its language', async () => {
    await installTrap(site.browser.context);
    const html = coursePage(
      '<rotlab-widget id="s" name="slerp" from="XYZ:0,0,0" to="axis:0,1,0:90" lang="zh"></rotlab-widget>' +
        '<rotlab-widget id="h" name="slerp" from="&lt;img src=x onerror=&quot;window.__pwned=1&quot;&gt;"></rotlab-widget>',
    );
    const opened = await openHtml(site.browser.context, `${site.url}course-a.html`, html);
    page = opened.page;
    await widgetsSettled(page, 2);
    const inS = (sel) => page.$eval('#s', (e, q) => e.shadowRoot.querySelector(q).textContent, sel);
    expect(await inS('.interpolation')).toContain('绕 (0, 1, 0) 转 90°');
    await page.locator('#s').scrollIntoViewIfNeeded();
    await page.waitForTimeout(500);
    await screenshot(page, 'a-component-slerp-zh');
    expect(await page.$eval('#s', (e) => e.getState())).toEqual([
      ['from', 'XYZ:0,0,0'],
      ['to', 'axis:0,1,0:90'],
    ]);
    // Typing in the shadow root: the field keeps the text as typed.
    const from = page.locator('#s').getByLabel('插值起点', { exact: true });
    await from.fill('0, 45, 0');
    expect(await from.inputValue()).toBe('0, 45, 0');
    expect(await page.$eval('#s', (e) => e.getState())).toContainEqual(['from', 'XYZ:0, 45, 0']);
    // The hostile one opens the preset and runs nothing.
    expect(await page.locator('#h').getByLabel('Interpolation from', { exact: true }).inputValue()).toBe('XYZ:0,-90,0');
    expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
    expect(opened.errors).toEqual([]);
    site.errors = [];
  });
});
