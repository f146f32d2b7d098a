// The converter's "Paste a rotation" field, pasted into for real (the
// clipboard, then Control+V): a scipy line from a lab fills every form of
// the converter with that rotation (intrinsic or extrinsic as scipy reads its
// sequence), in English and Chinese; a text that does not read is named at
// the field in the page's language, with the column where reading stopped.
const { useSite, screenshot } = require('./site.cjs');

const site = useSite();
const SCIPY = "r = R.from_euler('zyx', [72, 45, 60], degrees=True)";

async function paste(page, text) {
  const origin = new URL(page.url()).origin;
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin });
  await page.evaluate((t) => navigator.clipboard.writeText(t), text);
  const box = page.locator('.converter .paste-rotation-text');
  await box.click();
  await box.press('Control+A');
  await box.press('Delete');
  await box.press('Control+V');
  expect(await box.inputValue()).toBe(text);
}

// The converter's fields, as numbers.
const fieldValues = (page) =>
  page.evaluate(() => {
    const values = (sel) => [...document.querySelectorAll(sel)].map((i) => Number(i.value));
    return {
      matrix: values('.converter .matrix-grid input'),
      euler: [1, 2, 3].map((n) =>
        Number(document.querySelector(`.converter input[aria-label="Euler angle ${n}"], .converter input[aria-label="欧拉角 ${n}"]`).value),
      ),
      quat: Object.fromEntries(
        ['w', 'x', 'y', 'z'].map((c) => [
          c,
          Number(
            document.querySelector(`.converter input[aria-label="Quaternion ${c}"], .converter input[aria-label="四元数 ${c}"]`).value,
          ),
        ]),
      ),
      rotvec: ['x', 'y', 'z'].map((c) =>
        Number(
          document.querySelector(`.converter input[aria-label="Rotation vector ${c}"], .converter input[aria-label="旋转向量 ${c}"]`).value,
        ),
      ),
      seq: document.querySelector('.converter .scipy').textContent,
    };
  });

for (const lang of ['en', 'zh'])
  test(`${lang}: a pasted scipy line fills every form with scipy's rotation`, async () => {
    const page = await site.open(`index.html#lang=${lang}`);
    await page.setViewportSize({ width: 1400, height: 1000 });
    await paste(page, SCIPY);
    await page.waitForFunction(() => document.querySelector('.converter .scipy').textContent === "'zyx'");
    // The truth from the core itself: scipy's 'zyx' is extrinsic, Rz·Ry·Rx... with its angles.
    const truth = await page.evaluate(async () => {
      const { loadRotLab } = await import('./rotlab.js');
      const rl = await loadRotLab();
      const deg = Math.PI / 180;
      return rl.analyze({ euler: { seq: 'zyx', angles: [72 * deg, 45 * deg, 60 * deg] } }, { seq: 'zyx' });
    });
    const got = await fieldValues(page);
    expect(got.seq).toBe("'zyx'");
    got.matrix.forEach((x, k) => expect(x).toBeCloseTo(truth.matrix[Math.floor(k / 3)][k % 3], 5));
    expect(got.euler[0]).toBeCloseTo(72, 3);
    expect(got.euler[1]).toBeCloseTo(45, 3);
    expect(got.euler[2]).toBeCloseTo(60, 3);
    for (const c of ['w', 'x', 'y', 'z']) expect(got.quat[c]).toBeCloseTo(truth.quat[c], 5);
    got.rotvec.forEach((x, i) => expect(x).toBeCloseTo((truth.rotvec[i] * 180) / Math.PI, 3));
    const status = await page.textContent('.converter .paste-rotation-status');
    expect(status).toBe(lang === 'zh' ? '读作欧拉角 zyx。' : 'Read as Euler angles zyx.');
    expect(await page.getAttribute('.converter .paste-rotation-text', 'aria-invalid')).toBe('false');
    if (lang === 'zh') expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    for (const theme of ['light', 'dark']) {
      await page.evaluate((v) => (document.documentElement.dataset.theme = v), theme);
      for (const width of [1400, 400]) {
        await page.setViewportSize({ width, height: 1000 });
        await page.locator('.converter .paste-rotation').scrollIntoViewIfNeeded();
        await screenshot(page, `paste-rotation-scipy-${lang}-${theme}-${width}`);
      }
    }
    expect(site.errors).toEqual([]);
    await page.close();
  });

test('a line that does not read is named at the field with its column, in the page’s language, and the rotation stays', async () => {
  for (const lang of ['en', 'zh']) {
    const page = await site.open(`index.html#lang=${lang}`);
    const before = await fieldValues(page);
    await paste(page, "R.from_euler('zyx', [72, 45, 60, 10], degrees=True)");
    const box = page.locator('.converter .paste-rotation-text');
    await page.waitForFunction(() => document.querySelector('.converter .paste-rotation-text').getAttribute('aria-invalid') === 'true');
    const message = await page.textContent('.converter .paste-rotation .field-error');
    expect(message).toMatch(lang === 'zh' ? /第 \d+ 列/ : /column \d+/);
    if (lang === 'zh') expect(message).not.toMatch(/[A-Za-z]{4,} [a-z]{3,} [a-z]{3,}/);
    expect(message).not.toMatch(/parseRotation|text:/);
    // The caret sits under where reading stopped.
    const caret = await page.textContent('.converter .paste-rotation-caret');
    expect(caret.split('\n')[1]).toMatch(/^ *\^$/);
    expect(await fieldValues(page)).toEqual(before);
    expect(await box.getAttribute('aria-describedby')).toMatch(/-msg/);
    await screenshot(page, `paste-rotation-error-${lang}`, { clip: await page.locator('.converter .paste-rotation').boundingBox() });
    expect(site.errors).toEqual([]);
    await page.close();
  }
});

test('the degree mode and the quaternion order switch are the unit and the order of a pasted link', async () => {
  const page = await site.open('index.html#rad&order=xyzw');
  await paste(page, 'quat:0,0,sin(pi/4),cos(pi/4)');
  const got = await fieldValues(page);
  expect(got.quat.w).toBeCloseTo(Math.SQRT1_2, 5);
  expect(got.quat.z).toBeCloseTo(Math.SQRT1_2, 5);
  await paste(page, 'rotvec:0,0,pi/2');
  expect((await fieldValues(page)).rotvec[2]).toBeCloseTo(Math.PI / 2, 5);
  expect(site.errors).toEqual([]);
  await page.close();
});
