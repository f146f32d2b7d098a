// Widgets alone and their hosts' details: the gimbal and the 3D view alone
// show the lecture's example and the gimbal has its own controls; the
// converter's preset is the lecture's example; embed.html follows an edited
// fragment and has "Copy link"; the snippets' comments and the BVH formula in
// Chinese; the pages carry their CSP in a meta tag; quatcalc fields at 400 px.
const { useSite, screenshot } = require('./site.cjs');
const { openHtml, coursePage, widgetsSettled } = require('./hosts.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();
const hash = (page) => page.evaluate(() => location.hash);
const ready = (page) => page.waitForSelector('body[data-ready="true"]', { state: 'attached' });

test('the gimbal alone shows the lecture example ZYX 72, 45, 60 with its own controls, and the Gimbal lock button locks it', async () => {
  const page = await site.open('embed.html#widget=gimbal');
  expect(await page.getByLabel('Gimbal Euler sequence', { exact: true }).inputValue()).toBe('ZYX');
  expect(await page.getByLabel('Gimbal intrinsic or extrinsic', { exact: true }).inputValue()).toBe('intrinsic');
  for (const [n, v] of [
    [1, '72'],
    [2, '45'],
    [3, '60'],
  ])
    expect(await page.getByLabel(`Gimbal angle ${n}`, { exact: true }).inputValue()).toBe(v);
  expect(await page.textContent('.gimbal-status')).toMatch(/Intrinsic ZYX: outer ring Z θ1 = 72°/);
  expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('free');
  expect(await hash(page)).toBe('#widget=gimbal');
  await screenshot(page, 'widgets-alone-gimbal-alone-en', { fullPage: true });

  await page.getByRole('button', { name: 'Gimbal lock', exact: true }).click();
  expect(await page.getByLabel('Gimbal angle 2', { exact: true }).inputValue()).toBe('90');
  expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(await hash(page)).toBe('#widget=gimbal&euler=ZYX:72,90,60');
  // The rings show the angles as set, not the core's equivalent ones at the lock.
  expect(await page.textContent('.gimbal-status')).toMatch(/Z θ1 = 72°, middle ring Y θ2 = 90°, inner ring X θ3 = 60°/);

  await page.getByLabel('Gimbal intrinsic or extrinsic', { exact: true }).selectOption('extrinsic');
  await page.getByLabel('Gimbal Euler sequence', { exact: true }).selectOption('XZX');
  await page.getByLabel('Gimbal angle 1', { exact: true }).fill('pi/4');
  expect(await hash(page)).toBe('#widget=gimbal&euler=xzx:pi/4,90,60');
  expect(await page.textContent('.gimbal-status')).toMatch(/^Extrinsic xzx/);
  await page.getByLabel('Gimbal angle 3', { exact: true }).fill('abc');
  expect(await page.getAttribute('[aria-label="Gimbal angle 3"]', 'aria-invalid')).toBe('true');
  expect(await hash(page)).toBe('#widget=gimbal&euler=xzx:pi/4,90,60');
  await page.getByLabel('Gimbal angle 3', { exact: true }).fill('10');

  // The link reopens what is shown, radians too.
  const again = await site.open(`embed.html${await hash(page)}`);
  expect(await again.getByLabel('Gimbal Euler sequence', { exact: true }).inputValue()).toBe('XZX');
  expect(await again.getByLabel('Gimbal intrinsic or extrinsic', { exact: true }).inputValue()).toBe('extrinsic');
  expect(await again.getByLabel('Gimbal angle 1', { exact: true }).inputValue()).toBe('pi/4');
  await again.getByLabel('Gimbal angles in degrees', { exact: true }).uncheck();
  expect(Number(await again.getByLabel('Gimbal angle 2', { exact: true }).inputValue())).toBeCloseTo(Math.PI / 2, 5);
  expect(await hash(again)).toMatch(/&rad$/);
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test('the gimbal alone in Chinese, and bad euler= is named and the preset stays', async () => {
  const page = await site.open('embed.html#widget=gimbal&lang=zh&euler=<img src=x onerror=alert(1)>:1,2,3');
  expect(await page.getByLabel('万向节欧拉角顺序', { exact: true }).inputValue()).toBe('ZYX');
  expect(await page.getByLabel('万向节角 2', { exact: true }).inputValue()).toBe('45');
  // The core's reader names where reading stopped, in Chinese only.
  const note = await page.textContent('.link-note');
  // The parser's own code (PARSE_UNEXPECTED): the column, what was expected and what was found.
  expect(note).toMatch(/^链接中已忽略：euler：第 1 列应为数、名字或 '\('，实际是'<'/);
  expect(note).not.toMatch(/expected|found/);
  expect(await page.textContent('.gimbal-status')).toMatch(/^内旋 ZYX/);
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await screenshot(page, 'widgets-alone-gimbal-alone-zh', { fullPage: true });
  const three = await site.open('embed.html#widget=gimbal&euler=ZYX:1,2');
  expect(await three.textContent('.link-note')).toMatch(/euler: the input: expected 3 angles, found 2: the list ends at column 8/);
  await three.close();
  expect(site.errors).toEqual([]);
  await page.close();
});

test('embed.html: the 3D view without a rotation shows the preset, the identity says so, a bad key leaves the preset; a quaternion sets the gimbal', async () => {
  const page = await site.open('embed.html#widget=view3d');
  expect(await page.textContent('.viewer-caption')).toMatch(/^axis \(.+\), angle 81\.11°/);
  await page.close();
  const id = await site.open('embed.html#widget=view3d&euler=XYZ:0,0,0');
  expect(await id.textContent('.viewer-caption')).toBe('angle 0°: no rotation, so no axis');
  await id.close();
  const bad = await site.open('embed.html#widget=view3d&euler=XYZ:<b>,0,0');
  expect(await bad.textContent('.viewer-caption')).toMatch(/angle 81\.11°/);
  expect(await bad.textContent('.link-note')).toMatch(/^Ignored from the link: euler/);
  await bad.close();
  const q = await site.open('embed.html#widget=gimbal&quat=0.7071067811865476,0,0.7071067811865476,0');
  expect(await q.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(await q.getByLabel('Gimbal angle 2', { exact: true }).inputValue()).toBe('90');
  await q.close();
  expect(site.errors).toEqual([]);
});

test('<rotlab-widget name="gimbal"> and name="view3d" with no rotation show the preset; the gimbal’s own keys as attributes', async () => {
  const html = coursePage(
    '<rotlab-widget id="g" name="gimbal"></rotlab-widget><rotlab-widget id="v" name="view3d"></rotlab-widget><rotlab-widget id="l" name="gimbal" euler="XYZ:0,90,0" lang="zh"></rotlab-widget>',
  );
  const { page, errors } = await openHtml(site.browser.context, `${site.url}gimbal-course.html`, html);
  await widgetsSettled(page, 3);
  const text = (id, sel) => page.$eval(id, (e, s) => e.shadowRoot.querySelector(s).textContent, sel);
  expect(await text('#g', '.gimbal-status')).toMatch(/^Intrinsic ZYX: outer ring Z θ1 = 72°/);
  expect(await text('#v', '.viewer-caption')).toMatch(/angle 81\.11°/);
  expect(await page.$eval('#l', (e) => e.shadowRoot.querySelector('.widget.gimbal').dataset.lock)).toBe('locked');
  expect(await text('#l', '.gimbal-status')).toMatch(/^内旋 XYZ/);
  expect(await page.$eval('#l', (e) => e.getState())).toEqual([['euler', 'XYZ:0,90,0']]);
  expect(await page.$eval('#g', (e) => e.getState())).toEqual([]);
  expect(errors).toEqual([]);
  await page.close();
});

test('rotlab.js says it could not load the widgets in the element’s language', async () => {
  const html = coursePage(
    '<div lang="zh-CN"><rotlab-widget id="z" name="gimbal"></rotlab-widget></div><rotlab-widget id="e" name="gimbal"></rotlab-widget>',
  );
  const { page } = await openHtml(site.browser.context, `${site.url}broken-course.html`, html);
  await page.route('**/component.js', (route) => route.abort());
  await page.reload();
  await page.waitForFunction(() => ['z', 'e'].every((id) => document.getElementById(id).shadowRoot?.querySelector('[role="alert"]')));
  const alert = (id) => page.$eval(id, (e) => e.shadowRoot.querySelector('[role="alert"]').textContent);
  expect(await alert('#z')).toMatch(/^RotLab 无法加载：/);
  expect(await alert('#e')).toMatch(/^RotLab could not load: /);
  await page.close();
});

test('the converter opens on the lecture example, intrinsic ZYX (72°, 45°, 60°), and leaves it out of the link', async () => {
  const page = await site.open('');
  expect(await page.getByLabel('Euler sequence', { exact: true }).inputValue()).toBe('ZYX');
  expect(Number(await page.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(81.1131, 3);
  expect(await page.evaluate(() => window.rotlabWidgets.converter.getState())).toEqual([]);
  await screenshot(page, 'widgets-alone-converter-preset', { clip: { x: 0, y: 0, width: 1280, height: 900 } });
  expect(site.errors).toEqual([]);
  await page.close();
});

test('embed.html follows an edited fragment, and Copy link copies the embed link or shows it selected', async () => {
  const page = await site.open('embed.html#widget=between&a=1,0,0');
  await page.evaluate(() => {
    location.hash = '#widget=gimbal&lang=zh&euler=XYZ:0,90,0';
  });
  await page.waitForFunction(() => document.querySelector('.widget.gimbal'));
  await ready(page);
  expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(await page.$$('.tool-between')).toHaveLength(0);
  expect(await page.getByRole('button', { name: '复制链接', exact: true }).count()).toBe(1);
  await page.close();

  const copy = await site.open('embed.html#widget=gimbal&euler=XYZ:10,20,30');
  await copy.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: site.url });
  await copy.getByRole('button', { name: 'Copy link', exact: true }).click();
  await copy.waitForFunction(() => document.querySelector('.copy-note').textContent !== '');
  expect(await copy.evaluate(() => navigator.clipboard.readText())).toBe(`${site.url}embed.html#widget=gimbal&euler=XYZ:10,20,30`);
  await screenshot(copy, 'widgets-alone-embed-copy-link', { fullPage: true });
  await copy.context().clearPermissions();
  await copy.evaluate(() => {
    navigator.clipboard.writeText = () => Promise.reject(new Error('denied'));
  });
  await copy.getByRole('button', { name: 'Copy link', exact: true }).click();
  const text = copy.getByLabel('The link to this widget', { exact: true });
  await text.waitFor();
  expect(await text.inputValue()).toBe(`${site.url}embed.html#widget=gimbal&euler=XYZ:10,20,30`);
  expect(
    await copy.evaluate(() => [
      document.activeElement.selectionStart,
      document.activeElement.selectionEnd,
      document.activeElement.value.length,
    ]),
  ).toEqual([0, expect.any(Number), expect.any(Number)]);
  expect(await copy.evaluate(() => document.activeElement.selectionEnd === document.activeElement.value.length)).toBe(true);
  expect(site.errors).toEqual([]);
  await copy.close();
});

test('zh: the snippets’ comments and the BVH formula are Chinese, the code stays', async () => {
  const page = await site.open('#lang=zh');
  await mountEverySection(page);
  const code = await page.textContent('.code-widget');
  expect(code).toMatch(/R\.from_euler\('ZYX'/);
  expect(code).toMatch(/# 'ZYX' 大写：内旋/);
  expect(await page.textContent('#app')).toMatch(/R = R_第一 · R_第二 · R_第三/);
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  expect(site.errors).toEqual([]);
  await page.close();
});

test('the pages carry the CSP in a meta tag and work under it', async () => {
  for (const path of ['', 'embed.html#widget=gimbal', 'embedding.html']) {
    const page = await site.open(path);
    const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    expect(csp).toBe("default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:");
    expect(site.errors).toEqual([]);
    await page.close();
  }
});

test('quatcalc fields show sqrt(2)/2 whole at 400 px, alone and on the page', async () => {
  for (const path of ['embed.html#widget=quatcalc', '#quatcalc']) {
    const page = await site.open(path);
    await page.setViewportSize({ width: 400, height: 900 });
    const clipped = await page.$$eval('.tool-quatcalc input[type="text"]', (inputs) =>
      inputs.filter((i) => i.scrollWidth > i.clientWidth).map((i) => [i.getAttribute('aria-label'), i.value]),
    );
    expect(clipped).toEqual([]);
    await page.locator('.tool-quatcalc').scrollIntoViewIfNeeded();
    await screenshot(page, `widgets-alone-quatcalc-400${path.startsWith('#') ? '-page' : ''}`);
    await page.close();
  }
});
