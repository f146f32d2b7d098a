// embed.html: one widget, no page chrome, its state, language and order from
// the fragment, the fragment following every change, and its height told to
// the page around it.
const { useSite, screenshot } = require('./site.cjs');
const { installTrap, openHtml, PAYLOADS } = require('./hosts.cjs');

const site = useSite();
let widgets;

beforeAll(async () => {
  await installTrap(site.browser.context);
  const page = await site.open('embed.html');
  widgets = await page.evaluate(() => window.rotlabWidgetList);
  await page.close();
});

const hash = (page) => page.evaluate(() => location.hash);

test('embed.html#widget=<name> shows that widget alone, for every widget and alias', async () => {
  expect(widgets.map((w) => w.name)).toEqual(
    expect.arrayContaining(['converter', 'view3d', 'gimbal', 'interpolation', 'between', 'rodrigues', 'quatcalc', 'transform']),
  );
  for (const { name, aliases } of widgets) {
    for (const as of [name, ...aliases]) {
      const page = await site.open(`embed.html#widget=${as}&euler=XYZ:0,90,0&deg`);
      expect(await page.$$('.widget')).not.toHaveLength(0);
      expect(await page.$$('.site-header, section.page-section')).toHaveLength(0);
      expect(await page.evaluate(() => Object.keys(window.rotlabWidgets))).toEqual([name]);
      expect(await page.evaluate(() => document.body.innerText)).not.toMatch(/NaN|Infinity/);
      if (as === name) await screenshot(page, `embed-${name}`, { fullPage: true });
      expect(site.errors).toEqual([]);
      await page.close();
    }
  }
});

test('the fragment sets the rotation: the gimbal locks, the converter shows the lecture example', async () => {
  const gimbal = await site.open('embed.html#widget=gimbal&euler=XYZ:0,90,0&deg');
  expect(await gimbal.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(await hash(gimbal)).toBe('#widget=gimbal&euler=XYZ:0,90,0');
  await gimbal.close();
  const conv = await site.open('embed.html#widget=converter&euler=ZYX:72,45,60&deg');
  expect(Number(await conv.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(81.1131, 3);
  await conv.close();
});

test('lang and order come from the fragment, and the fragment follows every change', async () => {
  const page = await site.open('embed.html#widget=converter&lang=zh&order=xyzw&quat=0,0,1,0');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
  expect(await page.title()).toMatch(/^RotLab: \S/);
  expect(await page.textContent('#app')).toMatch(/旋转矩阵/);
  expect(await page.$$eval('select', (s) => s.map((x) => x.value))).toContain('xyzw');
  expect(await hash(page)).toMatch(/^#widget=converter&lang=zh&order=xyzw&/);
  const before = await hash(page);
  await page.locator('input[type="text"]').first().fill('2');
  expect(await hash(page)).not.toBe(before);
  expect(await hash(page)).toMatch(/&matrix=2,/);
  // The converter's own order switch mounts it again in that order.
  await page
    .locator('select')
    .filter({ has: page.locator('option[value="xyzw"]') })
    .selectOption('wxyz');
  expect(await hash(page)).toMatch(/^#widget=converter&lang=zh&matrix=2,/);
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  const again = await site.open(`embed.html${await hash(page)}`);
  expect(await again.locator('input[type="text"]').first().inputValue()).toBe('2');
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test('the iframe takes the height of its widget with embed-resize.js', async () => {
  const html =
    '<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><script src="embed-resize.js"></script></head><body>' +
    '<iframe id="small" src="embed.html#widget=between" width="900" height="100"></iframe>' +
    '<iframe id="large" src="embed.html#widget=converter&matrix=2,0,0;0,1,0;0,0,1" width="900" height="100"></iframe></body></html>';
  const { page, errors } = await openHtml(site.browser.context, `${site.url}resize.html`, html);
  const fits = (id) =>
    page.waitForFunction(
      (i) => {
        const f = document.getElementById(i);
        const app = f.contentDocument && f.contentDocument.getElementById('app');
        return (
          app &&
          app.children.length &&
          Math.abs(Number(f.height) - Math.ceil(app.getBoundingClientRect().height)) <= 1 &&
          Number(f.height) > 200
        );
      },
      id,
      { timeout: 30000 },
    );
  await fits('small');
  await fits('large');
  const h0 = await page.$eval('#large', (f) => Number(f.height));
  // A content change: the nearest rotation replaces the typed matrix, and
  // the before/after block goes away.
  await page
    .frameLocator('#large')
    .getByRole('button')
    .filter({ hasText: /nearest/ })
    .click();
  await page.waitForFunction((h) => Number(document.getElementById('large').height) < h, h0, { timeout: 10000 });
  await fits('large');
  await screenshot(page, 'embed-resize', { fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('an unknown or hostile widget name opens nothing and says which names exist', async () => {
  for (const name of ['<img src=x onerror="window.__pwned=1">', 'nope', ...PAYLOADS]) {
    const page = await site.open(`embed.html#widget=${encodeURIComponent(name)}`);
    expect(await page.textContent('#app')).toMatch(/no widget named ".*"\. Use one of: converter, /s);
    expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
    expect(await page.$$('img, #app script')).toHaveLength(0);
    expect(site.errors).toEqual([]);
    await page.close();
  }
  const zh = await site.open('embed.html#widget=nope&lang=zh');
  expect(await zh.textContent('#app')).toMatch(/^没有名为 “nope” 的组件/);
  expect(await zh.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await zh.close();
});

test('what a link had that the widget does not use is named in its language', async () => {
  const page = await site.open('embed.html#widget=gimbal&lang=zh&euler=ABC:1,2,3&zz=1');
  expect(await page.textContent('.link-note')).toBe(
    "链接中已忽略：euler：输入在第 1 列：'ABC' 不是旋转的写法；':' 前面应当是欧拉角顺序（例如 ZYX 或 zyx），或者 quat、wxyz、xyzw、rotvec、axis、matrix；zz（不是这个组件的设置）。",
  );
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await page.close();
});

test.each(PAYLOADS.map((p) => [p.length > 60 ? `${p.slice(0, 60)}…` : p, p]))(
  'a hostile fragment opens the defaults and names what was ignored: %s',
  async (label, p) => {
    const e = encodeURIComponent(p);
    const page = await site.open(`embed.html#widget=gimbal&euler=${e}&${e}=${e}&order=${e}`);
    expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
    expect(await page.$$('img, #app script')).toHaveLength(0);
    const note = await page.textContent('.link-note');
    expect(note).toMatch(/^Ignored from the link: order: ".*" is not a quaternion order .*euler/s);
    expect(note.length).toBeLessThan(1500);
    expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('free');
    expect(await page.evaluate(() => document.body.innerText)).not.toMatch(/NaN|Infinity/);
    expect(site.errors).toEqual([]);
    await page.close();
  },
);
