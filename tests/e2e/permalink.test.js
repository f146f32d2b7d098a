// The page's link reopens what the student saw: the converter's keys
// unprefixed, every other widget's prefixed with its name, lang and order.
// The header switches language and order without losing anything; every
// widget's Embed panel gives code that reopens it elsewhere; a hostile link
// is data, never markup.
const { useSite, screenshot } = require('./site.cjs');
const { installTrap, openHtml, coursePage, widgetsSettled, PAYLOADS } = require('./hosts.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();

beforeAll(async () => {
  await installTrap(site.browser.context);
  await site.browser.context.grantPermissions(['clipboard-read', 'clipboard-write']);
});

// {name: getState()} of every widget that has one.
const states = (page) =>
  page.evaluate(() =>
    Object.fromEntries(
      Object.entries(window.rotlabWidgets)
        .filter(([, w]) => w && typeof w.getState === 'function')
        .map(([n, w]) => [n, w.getState()]),
    ),
  );
const hash = (page) => page.evaluate(() => location.hash);
// The page rewrites its link at most every 50 ms: the link once it has
// stopped changing.
async function settledHash(page) {
  let last = await hash(page);
  for (let i = 0; i < 50; i++) {
    await page.waitForTimeout(120);
    const now = await hash(page);
    if (now === last) return now;
    last = now;
  }
  return last;
}

test('a link restores the rotation, the unit and the order, and follows every change', async () => {
  const page = await site.open('#euler=ZYX:72,45,60&deg');
  expect(Number(await page.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(81.1131, 3);
  expect(await page.getByLabel('Euler sequence', { exact: true }).inputValue()).toBe('ZYX');
  await page.getByLabel('Euler angle 1', { exact: true }).fill('10');
  expect(await settledHash(page)).toMatch(/^#euler=ZYX:10,45,60(&deg)?$/);
  await page.getByLabel('Degrees', { exact: true }).uncheck();
  expect(await settledHash(page)).toMatch(/^#euler=ZYX:0\.1745329\d*,0\.785398\d*,1\.047197\d*&rad$/);
  // Reopening the written link gives the same quaternion.
  const w = await page.getByLabel('Quaternion w', { exact: true }).inputValue();
  const again = await site.open(await hash(page));
  expect(await again.getByLabel('Quaternion w', { exact: true }).inputValue()).toBe(w);
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test('a typed non-rotation matrix survives the link as typed, and order=xyzw sets the page', async () => {
  const page = await site.open('#matrix=2,0,0;0,1,0;0,0,1&order=xyzw');
  expect(await page.getByLabel('Matrix row 1 column 1', { exact: true }).inputValue()).toBe('2');
  expect(await page.$$eval('[data-warning]', (els) => els.map((e) => e.dataset.warning))).toContain('NOT_ORTHOGONAL');
  expect(await page.getByLabel('Quaternion order', { exact: true }).inputValue()).toBe('xyzw');
  expect(await page.getByLabel('Page quaternion order', { exact: true }).inputValue()).toBe('xyzw');
  expect(await settledHash(page)).toMatch(/^#matrix=2,0,0;0,1,0;0,0,1.*&order=xyzw$/);
  await page.close();
});

test('language and order switches remount every widget with what it shows', async () => {
  const page = await site.open('#euler=ZYX:72,45,60&deg');
  await mountEverySection(page);
  await page.getByLabel('Euler angle 1', { exact: true }).fill('10');
  const before = await states(page);
  expect(before.converter).toContainEqual(['euler', 'ZYX:10,45,60']);
  await screenshot(page, 'page-header-en', { clip: { x: 0, y: 0, width: 1280, height: 200 } });

  await page.getByLabel('Page language', { exact: true }).selectOption('zh');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
  expect(await page.textContent('#tagline')).toMatch(/旋转/);
  expect(await page.textContent('.copy-link')).toBe('复制链接');
  expect(await settledHash(page)).toMatch(/&lang=zh$/);
  expect(await states(page)).toEqual(before);
  await screenshot(page, 'page-header-zh', { clip: { x: 0, y: 0, width: 1280, height: 200 } });

  await page.getByLabel('页面的四元数分量顺序', { exact: true }).selectOption('xyzw');
  expect(await settledHash(page)).toMatch(/&lang=zh&order=xyzw$/);
  expect(await page.$eval('#converter', (s) => [...s.querySelectorAll('select')].map((x) => x.value))).toContain('xyzw');
  expect(await states(page)).toEqual(before);

  // The converter's own order select is the same setting.
  await page
    .locator('#converter select')
    .filter({ has: page.locator('option[value="xyzw"]') })
    .selectOption('wxyz');
  expect(await page.getByLabel('页面的四元数分量顺序', { exact: true }).inputValue()).toBe('wxyz');
  expect(await settledHash(page)).not.toMatch(/order=/);
  expect(await states(page)).toEqual(before);

  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  // Reopening the link gives the same page.
  const again = await site.open(await hash(page));
  await mountEverySection(again);
  expect(await states(again)).toEqual(before);
  expect(await again.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test("every widget's state lives in the page link, prefixed with its name", async () => {
  const page = await site.open();
  await mountEverySection(page);
  const names = await page.evaluate(() => Object.keys(window.rotlabWidgets));
  // Change each widget through its first text field, as a student would.
  for (const name of names) {
    const field = page.locator(`#${name} .section-body input[type="text"]`).first();
    if ((await field.count()) && (await field.isEditable())) await field.fill('0.5');
  }
  const changed = await states(page);
  const link = await hash(page);
  for (const [name, state] of Object.entries(changed)) {
    for (const [k] of state) expect(link).toContain(name === 'converter' ? `${k}` : `${name}.${k}`);
  }
  const again = await site.open(link);
  await mountEverySection(again);
  expect(await states(again)).toEqual(changed);
  expect(await hash(again)).toBe(link);
  expect(await again.textContent('.link-note')).toBe('');
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test('Copy link copies the link, and a link edited by hand reopens the page', async () => {
  const page = await site.open('#euler=ZYX:72,45,60');
  await page.locator('.copy-link').click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(await page.evaluate(() => location.href));
  expect(await page.textContent('.link-note')).toMatch(/^Link copied/);
  await page.evaluate(() => (location.hash = '#euler=XYZ:0,90,0&gimbal.nope=1'));
  await page.waitForFunction(() => /XYZ:0,90,0/.test(JSON.stringify(window.rotlabWidgets.converter.getState())));
  expect(await page.getAttribute('#gimbal .widget', 'data-lock')).toBe('locked');
  expect(await page.textContent('.link-note')).toContain('gimbal.nope (not a setting of this widget)');
  expect(site.errors).toEqual([]);
  await page.close();
  // A section's name alone is an anchor, not a setting.
  const anchored = await site.open('#euler=ZYX:72,45,60&between');
  expect(await anchored.textContent('.link-note')).toBe('');
  expect(await anchored.evaluate(() => Math.abs(document.getElementById('between').getBoundingClientRect().top) < 5)).toBe(true);
  await anchored.close();
});

test('keys nobody has are named: unknown settings, unknown widgets, bad lang and order', async () => {
  const page = await site.open('#euler=ZYX:72,45,60&foo=1&nope.a=1&between.zz=2&lang=fr&order=zyxw');
  const note = await page.textContent('.link-note');
  expect(note).toMatch(/^Ignored from the link: /);
  expect(note).toContain('foo (not a setting RotLab knows)');
  expect(note).toContain('nope.a (no widget of that name)');
  expect(note).toContain('between.zz (not a setting of this widget)');
  expect(note).toContain('lang: "fr" is not a language of RotLab');
  expect(note).toContain('order: "zyxw" is not a quaternion order');
  // The good part of the link still applies; the bad part is dropped from it.
  // (ZYX:72,45,60 is also the converter's preset, which links leave out.)
  expect(await settledHash(page)).toMatch(/^(#euler=ZYX:72,45,60(&deg)?)?$/);
  await page.close();
  const zh = await site.open('#foo=1&lang=zh&order=1&nope.a=1&between.zz=1');
  expect(await zh.textContent('.link-note')).toMatch(/^链接中已忽略：order：“1” 不是四元数分量顺序.*foo（不是 RotLab 的设置）/);
  expect(await zh.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await zh.close();
});

const HOSTILE = [
  '#euler=<img src=x onerror="window.__pwned=1">',
  '#matrix=<script>window.__pwned=1</script>&quat=1,0,0,0',
  '#quat=javascript:window.__pwned=1&x=<b onmouseover=alert(1)>',
  '#rotvec=1e400,0,0',
  ...PAYLOADS.map(
    (p) => `#euler=${encodeURIComponent(p)}&between.a=${encodeURIComponent(p)}&${encodeURIComponent(p)}=1&lang=${encodeURIComponent(p)}`,
  ),
  `#${Array.from({ length: 300 }, (_, i) => `k${i}=<i>${i}`).join('&')}`,
];
test.each(HOSTILE.map((f) => [f.length > 90 ? `${f.slice(0, 90)}…` : f, f]))(
  'a hostile or broken link opens the defaults and says what was ignored: %s',
  async (label, fragment) => {
    const page = await site.open(fragment);
    expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
    const note = await page.textContent('.link-note');
    expect(note).toMatch(/Ignored from the link/);
    expect(note.length).toBeLessThan(2000);
    expect(await page.$$('img[src="x"], b[onmouseover], i, main script')).toHaveLength(0);
    expect(await page.evaluate(() => document.body.innerText)).not.toMatch(/NaN|Infinity/);
    // The page keeps working.
    await page.getByLabel('Euler angle 1', { exact: true }).fill('30');
    expect(await settledHash(page)).toMatch(/^#euler=ZYX:30,45,60/);
    expect(site.errors).toEqual([]);
    await page.close();
  },
);

test("every widget's Embed panel gives an iframe and an element that reopen it as it is", async () => {
  const page = await site.open('#euler=ZYX:72,45,60&deg&lang=zh');
  const names = await page.evaluate(() => Object.keys(window.rotlabWidgets));
  const elements = [];
  const expected = [];
  for (const name of names) {
    const button = page.locator(`#${name} .embed-toggle`);
    await button.click();
    expect(await button.getAttribute('aria-expanded')).toBe('true');
    const [iframe, component] = await page.$$eval(`#${name} .embed-panel pre code`, (els) => els.map((e) => e.textContent));
    expect(iframe).toContain(`<iframe src="${site.url}embed.html#widget=${name}&amp;lang=zh`);
    expect(iframe).toContain(`<script src="${site.url}embed-resize.js"></script>`);
    expect(component).toContain(`<script type="module" src="${site.url}rotlab.js"></script>`);
    expect(component).toContain(`<rotlab-widget name="${name}" lang="zh"`);
    // The iframe opens the widget in the state the page shows, and keeps it.
    const src = iframe.match(/src="([^"]*)"/)[1].replace(/&amp;/g, '&');
    const framed = await site.open(src.slice(site.url.length));
    expect(site.errors).toEqual([]);
    expect(await framed.textContent('.link-note')).toBe('');
    expect(await hash(framed)).toBe(new URL(src).hash);
    // The element too: its state is what the embed page wrote.
    expected.push([...new URLSearchParams(new URL(src).hash.slice(1))].filter(([k]) => !['widget', 'lang', 'order'].includes(k)));
    elements.push(component.split('\n')[1]);
    await framed.close();
  }
  const { page: course, errors } = await openHtml(site.browser.context, `${site.url}course.html`, coursePage(elements.join('\n')));
  await widgetsSettled(course, elements.length);
  const got = await course.$$eval('rotlab-widget', (els) =>
    els.map((e) => [e.dataset.state, e.getState(), e.shadowRoot.querySelector('.link-note').textContent]),
  );
  expect(got).toEqual(expected.map((state) => ['ready', state, '']));
  expect(errors).toEqual([]);
  await course.close();
  // Copy puts the code on the clipboard.
  await page.locator('#converter .copy-code').first().click();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(await page.textContent('#converter .embed-panel pre code'));
  expect(await page.textContent('#converter .embed-status')).toBe('已复制。');
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await page.locator('#converter').scrollIntoViewIfNeeded();
  const box = await page.$eval('#converter', (e) => {
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y + window.scrollY, width: r.width, height: 620 };
  });
  await screenshot(page, 'page-embed-panel', { clip: box, fullPage: true });
  expect(site.errors).toEqual([]);
  await page.close();
});

test('the Embed panel and the header at 400 px, in dark', async () => {
  const page = await site.open('#lang=zh');
  await page.setViewportSize({ width: 400, height: 900 });
  await page.evaluate(() => (document.documentElement.dataset.theme = 'dark'));
  await screenshot(page, 'page-400-dark-header', { clip: { x: 0, y: 0, width: 400, height: 400 } });
  await page.locator('#between .embed-toggle').click();
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  expect(overflow).toBeLessThanOrEqual(0);
  await page.locator('#between').scrollIntoViewIfNeeded();
  await screenshot(page, 'page-400-dark-embed');
  await page.close();
});
