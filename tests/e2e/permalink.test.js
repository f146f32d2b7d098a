// A link reopens what the student saw; a hostile link is data, never markup.
const { useSite } = require('./site.cjs');

const site = useSite();

test('a link restores the rotation, the unit and the order, and follows every change', async () => {
  const page = await site.open('#euler=ZYX:72,45,60&deg');
  expect(Number(await page.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(81.1131, 3);
  expect(await page.getByLabel('Euler sequence', { exact: true }).inputValue()).toBe('ZYX');
  await page.getByLabel('Euler angle 1', { exact: true }).fill('10');
  expect(await page.evaluate(() => location.hash)).toBe('#euler=ZYX:10,45,60&deg');
  await page.getByLabel('Degrees', { exact: true }).uncheck();
  expect(await page.evaluate(() => location.hash)).toMatch(/^#euler=ZYX:0\.1745329\d*,0\.785398\d*,1\.047197\d*&rad$/);
  // Reopening the written link gives the same quaternion.
  const w = await page.getByLabel('Quaternion w', { exact: true }).inputValue();
  const again = await site.open(await page.evaluate(() => location.hash));
  expect(await again.getByLabel('Quaternion w', { exact: true }).inputValue()).toBe(w);
  expect(site.errors).toEqual([]);
  await again.close();
  await page.close();
});

test('a typed non-rotation matrix survives the link as typed', async () => {
  const page = await site.open('#matrix=2,0,0;0,1,0;0,0,1&order=xyzw');
  expect(await page.getByLabel('Matrix row 1 column 1', { exact: true }).inputValue()).toBe('2');
  expect(await page.$$eval('[data-warning]', (els) => els.map((e) => e.dataset.warning))).toContain('NOT_ORTHOGONAL');
  expect(await page.getByLabel('Quaternion order', { exact: true }).inputValue()).toBe('xyzw');
  await page.close();
});

test.each([
  '#euler=<img src=x onerror="window.__pwned=1">',
  '#matrix=<script>window.__pwned=1</script>&quat=1,0,0,0',
  '#quat=javascript:window.__pwned=1&x=<b onmouseover=alert(1)>',
  '#rotvec=1e400,0,0',
])('a hostile or broken link opens the defaults and says what was ignored: %s', async (fragment) => {
  const page = await site.open(fragment);
  expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
  expect(await page.textContent('.link-note')).toMatch(/Ignored from the link/);
  expect(await page.$$('img[src="x"], b[onmouseover]')).toHaveLength(0);
  expect(await page.evaluate(() => document.body.innerText)).not.toMatch(/NaN|Infinity/);
  expect(site.errors).toEqual([]);
  await page.close();
});
