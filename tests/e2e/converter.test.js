// The converter as a student uses it: type into a form, read the others.
const { useSite, screenshot, allText } = require('./site.cjs');

const site = useSite();
let page;

const value = (label) => page.getByLabel(label, { exact: true }).inputValue();
const num = async (label) => Number(await value(label));
const type = (label, text) => page.getByLabel(label, { exact: true }).fill(text);
const warningCodes = () => page.$$eval('[role="status"] [data-warning]', (els) => els.map((e) => e.dataset.warning));

async function matrixValues() {
  const m = [];
  for (let i = 1; i <= 3; i++) {
    const row = [];
    for (let j = 1; j <= 3; j++) row.push(await num(`Matrix row ${i} column ${j}`));
    m.push(row);
  }
  return m;
}

function expectClose(a, b, tol = 1e-4) {
  expect(Math.abs(a - b)).toBeLessThan(tol);
}

// Each test starts from the identity in XYZ (the page's preset is the
// lecture's example ZYX 72°, 45°, 60°: the first test checks it).
beforeEach(async () => {
  page = await site.open('#euler=XYZ:0,0,0');
});
afterEach(async () => {
  expect(site.errors).toEqual([]);
  await page.close();
});

test('the page opens on the lecture example, left out of its link', async () => {
  const preset = await site.open();
  expect(await preset.getByLabel('Euler sequence', { exact: true }).inputValue()).toBe('ZYX');
  expect(await preset.getByLabel('Intrinsic', { exact: true }).isChecked()).toBe(true);
  for (const [n, v] of [
    [1, 72],
    [2, 45],
    [3, 60],
  ])
    expectClose(Number(await preset.getByLabel(`Euler angle ${n}`, { exact: true }).inputValue()), v, 1e-9);
  expect(await preset.evaluate(() => location.hash)).toBe('');
  await preset.close();
});

test('the lecture example: intrinsic ZYX [72°, 45°, 60°] is 81.11° about (0.275, 0.830, 0.485)', async () => {
  await page.getByLabel('Euler sequence', { exact: true }).selectOption('ZYX');
  await type('Euler angle 1', '72');
  await type('Euler angle 2', '45');
  await type('Euler angle 3', '60');
  expectClose(await num('Angle'), 81.1131, 1e-3);
  expectClose(await num('Axis x'), 0.275, 1e-3);
  expectClose(await num('Axis y'), 0.83, 1e-3);
  expectClose(await num('Axis z'), 0.485, 1e-3);
  // The quaternion agrees: w = cos(81.11°/2).
  expectClose(await num('Quaternion w'), Math.cos((81.1131 / 2) * (Math.PI / 180)), 1e-5);
  await screenshot(page, 'converter-lecture-zyx');
});

test('axis-angle typed gives the matrix, quaternion and rotation vector', async () => {
  await type('Axis x', '0');
  await type('Axis y', '0');
  await type('Axis z', '2'); // any non-zero length
  await type('Angle', '90');
  const m = await matrixValues();
  const expected = [
    [0, -1, 0],
    [1, 0, 0],
    [0, 0, 1],
  ];
  m.forEach((row, i) => row.forEach((x, j) => expectClose(x, expected[i][j], 1e-6)));
  expectClose(await num('Rotation vector z'), 90, 1e-4);
  expectClose(await num('Quaternion z'), Math.SQRT1_2, 1e-6);
  expect(await num('Axis z')).toBe(2); // the form being typed stays as typed
});

test('a quaternion typed is normalised, with NOT_UNIT, and x,y,z,w order is offered', async () => {
  await type('Quaternion w', '2');
  await type('Quaternion x', '0');
  await type('Quaternion y', '0');
  await type('Quaternion z', '2');
  expect(await warningCodes()).toContain('NOT_UNIT');
  expectClose(await num('Angle'), 90, 1e-4);
  await page.getByLabel('Quaternion order', { exact: true }).selectOption('xyzw');
  // Same fields, reordered: w is now last.
  const order = await page.$$eval('.quat-row input', (els) => els.map((e) => e.getAttribute('aria-label')));
  expect(order).toEqual(['Quaternion x', 'Quaternion y', 'Quaternion z', 'Quaternion w']);
});

test('rotation vector in degrees (scipy degrees=True) and radians', async () => {
  await type('Rotation vector x', '0');
  await type('Rotation vector y', '90');
  await type('Rotation vector z', '0');
  expectClose(await num('Angle'), 90, 1e-4);
  expectClose(await num('Axis y'), 1, 1e-9);
  await page.getByLabel('Degrees', { exact: true }).uncheck();
  expectClose(await num('Rotation vector y'), Math.PI / 2, 1e-5);
  expectClose(await num('Angle'), Math.PI / 2, 1e-5);
});

test('degree mode: 90 and pi/2 rad agree', async () => {
  await type('Euler angle 1', '90');
  const a = await value('Quaternion x');
  await type('Euler angle 1', 'pi/2 rad');
  expect(await value('Quaternion x')).toBe(a);
  await type('Euler angle 1', '(45+45)deg');
  expect(await value('Quaternion x')).toBe(a);
});

test('gimbal lock appears for intrinsic XYZ [0, 90°, 0] and disappears at [0, 45°, 0]', async () => {
  await type('Euler angle 1', '0');
  await type('Euler angle 2', '90');
  await type('Euler angle 3', '0');
  expect(await warningCodes()).toContain('GIMBAL_LOCK');
  const message = await page.textContent('[data-warning="GIMBAL_LOCK"]');
  expect(message).toMatch(/X/);
  expect(message).toMatch(/Z/);
  expect(message).toMatch(/sum|difference/);
  await screenshot(page, 'converter-gimbal-lock');
  await type('Euler angle 2', '89');
  expect(await warningCodes()).toContain('NEAR_GIMBAL_LOCK');
  await type('Euler angle 2', '45');
  const codes = await warningCodes();
  expect(codes).not.toContain('GIMBAL_LOCK');
  expect(codes).not.toContain('NEAR_GIMBAL_LOCK');
});

test('changing the sequence or intrinsic/extrinsic keeps the rotation', async () => {
  await page.getByLabel('Euler sequence', { exact: true }).selectOption('ZYX');
  await type('Euler angle 1', '72');
  await type('Euler angle 2', '45');
  await type('Euler angle 3', '60');
  const q = await value('Quaternion w');
  await page.getByLabel('Euler sequence', { exact: true }).selectOption('XYZ');
  expect(await value('Quaternion w')).toBe(q);
  expect(await num('Euler angle 1')).not.toBeCloseTo(72, 3);
  await page.getByLabel('Extrinsic', { exact: true }).check();
  expect(await page.textContent('.scipy')).toBe("'xyz'");
  expect(await value('Quaternion w')).toBe(q);
  // Intrinsic ZYX [72, 45, 60] = Rz(72) Ry(45) Rx(60) = extrinsic xyz [60, 45, 72].
  await page.getByLabel('Euler sequence', { exact: true }).selectOption('XYZ');
  expectClose(await num('Euler angle 1'), 60, 1e-3);
  expectClose(await num('Euler angle 2'), 45, 1e-3);
  expectClose(await num('Euler angle 3'), 72, 1e-3);
});

test('a matrix typed cell by cell stays as typed; the nearest rotation is offered and written', async () => {
  await type('Matrix row 1 column 1', '2');
  expect(await value('Matrix row 1 column 1')).toBe('2');
  expect(await warningCodes()).toContain('NOT_ORTHOGONAL');
  const button = page.getByRole('button', { name: 'Use the nearest rotation' });
  await expect(button.isVisible()).resolves.toBe(true);
  await screenshot(page, 'converter-not-orthogonal');
  await button.click();
  expectClose(await num('Matrix row 1 column 1'), 1, 1e-9);
  expect(await warningCodes()).not.toContain('NOT_ORTHOGONAL');
  await expect(button.isVisible()).resolves.toBe(false);
});

test('a reflection is named as such', async () => {
  await type('Matrix row 3 column 3', '-1');
  expect(await warningCodes()).toContain('REFLECTION');
});

test('a pasted matrix block fills every cell (rows on lines, brackets, numpy)', async () => {
  const cell = page.getByLabel('Matrix row 1 column 1', { exact: true });
  for (const text of ['0 -1 0\n1 0 0\n0 0 1', '[[0,-1,0],[1,0,0],[0,0,1]]', 'np.array([[0, -1, 0],\n [1, 0, 0],\n [0, 0, 1]])']) {
    await type('Matrix row 1 column 1', '1');
    await cell.focus();
    await page.evaluate((t) => {
      const dt = new DataTransfer();
      dt.setData('text/plain', t);
      document.activeElement.dispatchEvent(new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true }));
    }, text);
    expect(await num('Matrix row 1 column 2')).toBe(-1);
    expect(await num('Matrix row 2 column 1')).toBe(1);
    expectClose(await num('Angle'), 90, 1e-4);
  }
});

test('bad input of every kind: a clear message next to the field, the rest keeps the last rotation', async () => {
  await type('Angle', '30');
  const before = await value('Quaternion w');
  for (const bad of [
    'abc',
    '1/0',
    '1e400',
    '',
    'sqrt(-1)',
    '<img src=x onerror=alert(1)>',
    '1,2',
    'NaN',
    'Infinity',
    '((((1',
    '9'.repeat(400),
  ]) {
    await type('Angle', bad);
    const angle = page.getByLabel('Angle', { exact: true });
    expect(await angle.getAttribute('aria-invalid')).toBe('true');
    const msgId = await angle.getAttribute('aria-describedby');
    const msg = await page.textContent(`#${msgId}`);
    expect(msg.length).toBeGreaterThan(5);
    expect(await value('Quaternion w')).toBe(before);
  }
  const text = await allText(page);
  expect(text).not.toMatch(/NaN|Infinity/);
  await screenshot(page, 'converter-bad-input');
  await type('Angle', '60');
  expect(await page.getByLabel('Angle', { exact: true }).getAttribute('aria-invalid')).toBeNull();
  expect(await value('Quaternion w')).not.toBe(before);
});

test('a zero quaternion or a zero axis is refused with a message', async () => {
  for (const c of ['w', 'x', 'y', 'z']) await type(`Quaternion ${c}`, '0');
  expect(await page.getByLabel('Quaternion w', { exact: true }).getAttribute('aria-invalid')).toBe('true');
  for (const c of ['x', 'y', 'z']) await type(`Axis ${c}`, '0');
  expect(await page.getByLabel('Axis x', { exact: true }).getAttribute('aria-invalid')).toBe('true');
  expect(await allText(page)).not.toMatch(/NaN|Infinity/);
});

test('every form updates within 100 ms of an input event', async () => {
  const ms = await page.evaluate(() => {
    const input = document.querySelector('[aria-label="Euler angle 1"]');
    const out = document.querySelector('[aria-label="Quaternion x"]');
    const before = out.value;
    const t0 = performance.now();
    input.value = '33';
    input.dispatchEvent(new Event('input', { bubbles: true }));
    if (out.value === before) return -1;
    return performance.now() - t0;
  });
  expect(ms).toBeGreaterThanOrEqual(0);
  expect(ms).toBeLessThan(100);
});

test('narrow screen and dark theme render without overflow', async () => {
  await page.setViewportSize({ width: 400, height: 900 });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  expect(overflow).toBeLessThanOrEqual(0);
  await screenshot(page, 'converter-narrow', { fullPage: false });
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.evaluate(() => (document.documentElement.dataset.theme = 'dark'));
  await screenshot(page, 'converter-dark');
});

test('huge and tiny matrix entries: a clear warning, never NaN or Infinity', async () => {
  for (const v of ['1e200', '1e-200', '1.7e308']) {
    await type('Matrix row 1 column 1', v);
    expect(await page.getByLabel('Matrix row 1 column 1', { exact: true }).getAttribute('aria-invalid')).toBeNull();
    expect(await warningCodes()).toContain('NOT_ORTHOGONAL');
    expect(await allText(page)).not.toMatch(/NaN|Infinity/);
  }
  await type('Matrix row 1 column 1', '1');
  expect(await warningCodes()).not.toContain('NOT_ORTHOGONAL');
});
