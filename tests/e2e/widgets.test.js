// The other widgets of the page, used as a student would, plus a screenshot
// of each (build/screenshots) to look at.
const { useSite, screenshot, allText } = require('./site.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();
let page;

const type = (label, text) => page.getByLabel(label, { exact: true }).fill(text);
const invalid = (label) => page.getByLabel(label, { exact: true }).getAttribute('aria-invalid');

beforeAll(async () => {
  page = await site.open();
  await mountEverySection(page);
});
afterAll(async () => {
  expect(site.errors).toEqual([]);
  await page.close();
});

async function shootSection(id, name) {
  const box = await page.$eval(`#${id}`, (e) => {
    e.scrollIntoView();
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y + window.scrollY, width: r.width, height: r.height };
  });
  await page.waitForTimeout(300);
  return screenshot(page, name, { clip: box, fullPage: true });
}

test('the 3D view shows the axis and angle of the converter rotation', async () => {
  await page.evaluate(() =>
    window.rotlabWidgets.converter.setEuler('ZYX', [(72 * Math.PI) / 180, (45 * Math.PI) / 180, (60 * Math.PI) / 180]),
  );
  const caption = await page.textContent('#view3d');
  expect(caption).toMatch(/81\.11°/);
  expect(caption).toMatch(/0\.275/);
  expect(await page.$$eval('#view3d canvas', (c) => c.length)).toBeGreaterThan(0);
  await shootSection('view3d', 'widget-view3d');
});

test('the gimbal lights up at gimbal lock and not at 45°', async () => {
  await page.evaluate(() => window.rotlabWidgets.converter.setEuler('XYZ', [0, Math.PI / 2, 0]));
  expect(await page.getAttribute('#gimbal .widget', 'data-lock')).toBe('locked');
  await shootSection('gimbal', 'widget-gimbal-locked');
  await page.evaluate(() => window.rotlabWidgets.converter.setEuler('XYZ', [0, (89 * Math.PI) / 180, 0]));
  expect(await page.getAttribute('#gimbal .widget', 'data-lock')).toBe('near');
  await page.evaluate(() => window.rotlabWidgets.converter.setEuler('XYZ', [0, Math.PI / 4, 0]));
  expect(await page.getAttribute('#gimbal .widget', 'data-lock')).toBe('free');
  await shootSection('gimbal', 'widget-gimbal');
});

test('the interpolation animation advances, and slerp angular speed is flat', async () => {
  const root = page.locator('#interpolation .widget').first();
  await root.scrollIntoViewIfNeeded();
  const t0 = Number(await root.getAttribute('data-t'));
  await page.locator('#interpolation').getByRole('button', { name: /play/i }).click();
  await page.waitForTimeout(700);
  const t1 = Number(await root.getAttribute('data-t'));
  expect(t1).not.toBe(t0);
  await page.locator('#interpolation').getByRole('button', { name: /pause/i }).click();
  const speed = page.getByRole('img', { name: 'Angular speed over t', exact: true });
  const min = Number(await speed.getAttribute('data-slerp-speed-min'));
  const max = Number(await speed.getAttribute('data-slerp-speed-max'));
  expect(min).toBeGreaterThan(0);
  expect((max - min) / max).toBeLessThan(1e-9);
  await page.getByLabel('t', { exact: true }).fill('0.5');
  expect(Number(await root.getAttribute('data-t'))).toBeCloseTo(0.5, 6);
  await shootSection('interpolation', 'widget-interpolation');
});

test('rotation between two vectors, with the opposite case and a bad field', async () => {
  for (const [l, v] of [
    ['Between a x', '1'],
    ['Between a y', '0'],
    ['Between a z', '0'],
    ['Between b x', '0'],
    ['Between b y', '1'],
    ['Between b z', '0'],
  ])
    await type(l, v);
  expect(await page.textContent('#between')).toMatch(/90°/);
  await type('Between b x', '-2');
  await type('Between b y', '0');
  expect(await page.textContent('#between')).toMatch(/180°/);
  expect(await page.textContent('#between')).toMatch(/opposite/i);
  await shootSection('between', 'widget-between-opposite');
  await type('Between b x', '0');
  await type('Between b y', '0');
  expect(await invalid('Between b x')).toBe('true');
  await type('Between b y', 'zzz');
  expect(await invalid('Between b y')).toBe('true');
  await type('Between b y', '1');
  expect(await invalid('Between b y')).toBeNull();
});

test("Rodrigues' formula agrees with the quaternion", async () => {
  await type('Rodrigues axis x', '0');
  await type('Rodrigues axis y', '0');
  await type('Rodrigues axis z', '1');
  await type('Rodrigues angle', '90');
  await type('Rodrigues v x', '1');
  await type('Rodrigues v y', '0');
  await type('Rodrigues v z', '1');
  const text = await page.textContent('#rodrigues');
  expect(text).toMatch(/\(0, 1, 1\)/);
  expect(text).toMatch(/same/i);
  await shootSection('rodrigues', 'widget-rodrigues');
});

test('the quaternion calculator shows q1 q2 ≠ q2 q1', async () => {
  for (const [c, v] of Object.entries({ w: 'sqrt(2)/2', x: 'sqrt(2)/2', y: '0', z: '0' })) await type(`Quaternion 1 ${c}`, v);
  for (const [c, v] of Object.entries({ w: 'sqrt(2)/2', x: '0', y: 'sqrt(2)/2', z: '0' })) await type(`Quaternion 2 ${c}`, v);
  expect(await page.textContent('#quatcalc')).toMatch(/q1 q2 ≠ q2 q1/);
  await shootSection('quatcalc', 'widget-quatcalc');
});

test('object to world and back', async () => {
  for (const [c, v] of Object.entries({ w: 'sqrt(2)/2', x: '0', y: '0', z: 'sqrt(2)/2' })) await type(`Transform rotation ${c}`, v);
  for (const [c, v] of Object.entries({ x: '1', y: '2', z: '0' })) await type(`Transform t ${c}`, v);
  for (const [c, v] of Object.entries({ x: '1', y: '0', z: '0' })) await type(`Transform point ${c}`, v);
  expect(Number(await page.getByLabel('Transform world point y', { exact: true }).inputValue())).toBeCloseTo(3, 9);
  await type('Transform world point x', '1');
  await type('Transform world point y', '2');
  await type('Transform world point z', '0');
  expect(Math.abs(Number(await page.getByLabel('Transform point x', { exact: true }).inputValue()))).toBeLessThan(1e-9);
  await shootSection('transform', 'widget-transform');
});

test('nothing on the page says NaN or Infinity, in light or dark', async () => {
  expect(await allText(page)).not.toMatch(/NaN|Infinity/);
  await page.evaluate(() => (document.documentElement.dataset.theme = 'dark'));
  await screenshot(page, 'page-dark', { fullPage: true });
  await page.evaluate(() => (document.documentElement.dataset.theme = 'light'));
  await screenshot(page, 'page-light', { fullPage: true });
});

test('the site has an ES module that exports loadRotLab (contract v1, browser)', async () => {
  const q = await page.evaluate(async () => {
    const mod = await import(new URL('rotlab.js', location.href).href);
    const rl = await mod.loadRotLab();
    const again = await mod.loadRotLab();
    return { q: rl.quatFromAxisAngle([0, 0, 1], Math.PI / 2), same: rl === again, batch: typeof rl.batch.slerp };
  });
  expect(q.q.w).toBeCloseTo(Math.SQRT1_2, 15);
  expect(q.q.z).toBeCloseTo(Math.SQRT1_2, 15);
  expect(q.same).toBe(true);
  expect(q.batch).toBe('function');
});
