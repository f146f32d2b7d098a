// "Copy as code" and BVH CHANNELS in the browser: on the page, following the
// converter and sending to it, and alone under a bare host (harness.js)
// for the contract's options — state, ignored, order — in zh and en, with
// screenshots in light and dark and at 400 px.
const { harnessSite, closePage } = require('./harness-site.cjs');
const { mountEverySection } = require('./sections.cjs');

// The built site, copied, with the harness page next to it: one server and
// one browser for both.
const { useSite, screenshot, allText } = harnessSite('rotlab-code-bvh-');
const site = useSite();

const DEG = Math.PI / 180;
let page;
const byLabel = (label) => page.getByLabel(label, { exact: true });
const code = (lib, scope = '') => page.textContent(`${scope} .code-card[data-lib="${lib}"] pre`);

async function shootSection(id, name) {
  const box = await page.$eval(`#${id}`, (e) => {
    e.scrollIntoView();
    const r = e.getBoundingClientRect();
    return { x: r.x, y: r.y + window.scrollY, width: r.width, height: r.height };
  });
  await page.waitForTimeout(200);
  return screenshot(page, name, { clip: box, fullPage: true });
}
const overflow = () => page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);

describe('on the page', () => {
  beforeAll(async () => {
    page = await site.open();
    await mountEverySection(page);
  });
  afterAll(async () => {
    await closePage(site, page);
  });

  test('Copy as code follows the converter: the lecture example in all four libraries', async () => {
    await page.evaluate((d) => window.rotlabWidgets.converter.setEuler('ZYX', [72 * d, 45 * d, 60 * d]), DEG);
    expect(await code('scipy', '#code')).toContain("r = R.from_euler('ZYX', [72, 45, 60], degrees=True)");
    expect(await code('scipy', '#code')).toMatch(
      /r2 = R\.from_quat\(\[0\.17891711005074\d*, 0\.5396405956138\d*, 0\.3154901289317\d*, 0\.7597648806330\d*\]\)/,
    );
    expect(await code('three', '#code')).toContain(
      "new THREE.Euler(THREE.MathUtils.degToRad(60), THREE.MathUtils.degToRad(45), THREE.MathUtils.degToRad(72), 'ZYX')",
    );
    expect(await code('glm', '#code')).toMatch(/glm::dquat q\(0\.7597648806330\d*, 0\.1789171100507\d*,/);
    expect(await code('eigen', '#code')).toMatch(/Eigen::Quaterniond q\(0\.7597648806330\d*,/);
    expect(await page.textContent('#code .code-summary')).toMatch(/Euler angles ZYX = \(72°, 45°, 60°\)/);
  });

  test('the sequence and unit choices rewrite every snippet', async () => {
    await byLabel('Code Euler sequence').selectOption('zyx');
    expect(await code('scipy', '#code')).toMatch(/R\.from_euler\('zyx', \[/);
    expect(await code('three', '#code')).toMatch(/extrinsic 'zyx' is order 'XYZ'/);
    await byLabel('Code Euler sequence').selectOption('ZXZ');
    expect(await code('three', '#code')).toMatch(/THREE\.Euler has no order 'ZXZ'/);
    await byLabel('Code angle unit').selectOption('rad');
    expect(await code('scipy', '#code')).not.toMatch(/degrees=True/);
    expect(await code('glm', '#code')).not.toMatch(/glm::radians/);
    await byLabel('Code Euler sequence').selectOption('');
    await byLabel('Code angle unit').selectOption('deg');
    expect(await code('scipy', '#code')).toContain("R.from_euler('ZYX', [72, 45, 60], degrees=True)");
  });

  test('Copy puts the snippet on the clipboard; when the browser denies it, the text is shown selected', async () => {
    await site.browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: site.url.replace(/\/$/, '') });
    await page.getByRole('button', { name: 'Copy scipy code', exact: true }).click();
    await page.waitForFunction(() => document.querySelector('#code .code-card[data-lib="scipy"] .copy-status').textContent !== '');
    const status = await page.textContent('#code .code-card[data-lib="scipy"] .copy-status');
    if (status === 'Copied to the clipboard.') {
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(await code('scipy', '#code'));
    } else {
      expect(await byLabel('scipy code to copy').isVisible()).toBe(true);
    }
    // Denied, as in a headless or sandboxed page.
    await page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('denied', 'NotAllowedError'));
    });
    await page.getByRole('button', { name: 'Copy GLM code', exact: true }).click();
    const box = byLabel('GLM code to copy');
    await box.waitFor({ state: 'visible' });
    expect(await box.inputValue()).toBe(await code('glm', '#code'));
    const selection = await box.evaluate((t) => [document.activeElement === t, t.selectionStart, t.selectionEnd, t.value.length]);
    expect(selection).toEqual([true, 0, selection[3], selection[3]]);
    expect(await page.textContent('#code .code-card[data-lib="glm"] .copy-status')).toMatch(/did not allow copying.*Ctrl\+C/);
    await shootSection('code', 'code-copy-denied');
    // A new rotation replaces the stale text.
    await page.evaluate(() => window.rotlabWidgets.converter.setEuler('XYZ', [0, Math.PI / 2, 0]));
    expect(await box.isVisible()).toBe(false);
    expect(await code('scipy', '#code')).toMatch(/gimbal lock/);
  });

  test('BVH: the channel order builds the rotation, and Use in converter sends it', async () => {
    await byLabel('BVH CHANNELS line').fill('CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation');
    await byLabel('BVH frame values').fill('1.5 90 -3 30 -45 60');
    const text = await page.textContent('#bvh');
    expect(text).toContain('R = Rz(30°) · Rx(-45°) · Ry(60°)');
    expect(text).toContain("R.from_euler('ZXY', [30, -45, 60], degrees=True)");
    expect(text).toMatch(/Xposition 1\.5, Yposition 90, Zposition -3/);
    expect(await page.getAttribute('#bvh .widget', 'data-seq')).toBe('ZXY');
    await page.getByRole('button', { name: 'Use in converter', exact: true }).click();
    const [joint, conv] = await page.evaluate(() => [
      window.rotlabWidgets.bvh.joint.analysis.quat,
      window.rotlabWidgets.converter.analysis.quat,
    ]);
    for (const k of ['w', 'x', 'y', 'z']) expect(conv[k]).toBeCloseTo(joint[k], 12);
    expect(await page.textContent('#bvh')).toContain('Sent to the converter.');
    // The code widget follows the converter, so it now shows the joint.
    const q = `R.from_quat([${[conv.x, conv.y, conv.z, conv.w].map((x) => (x === 0 ? '0' : String(x))).join(', ')}])`;
    expect(await code('scipy', '#code')).toContain(q);
    await shootSection('bvh', 'bvh-page');
  });

  test('BVH: bad and hostile lines get a clear message next to the field, and the last rotation stays', async () => {
    const channels = byLabel('BVH CHANNELS line');
    const values = byLabel('BVH frame values');
    await channels.fill('CHANNELS 3 Zrotation Xrotation Yrotation');
    await values.fill('10 20 30');
    const good = await page.textContent('#bvh .formula');
    const cases = [
      ['CHANNELS 3 Zrotation Xrotation', /announces 3 channels, but 2 names follow/],
      ['CHANNELS 3 Zrotation Wrotation Yrotation', /Unknown channel "Wrotation"/],
      ['CHANNELS 3 Zrotation Xrotation Zrotation', /Zrotation appears twice/],
      ['<img src=x onerror="window.__pwned=1">', /Unknown channel "<img/],
      ['CHANNELS 3 Xposition Yposition Zposition', /no rotation channel/],
    ];
    for (const [text, message] of cases) {
      await channels.fill(text);
      expect(await channels.getAttribute('aria-invalid')).toBe('true');
      expect(await page.textContent('#bvh .field-error:not(:empty)')).toMatch(message);
      expect(await page.textContent('#bvh .formula')).toBe(good);
    }
    expect(await page.$$('#bvh img')).toHaveLength(0);
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    await channels.fill('Zrotation Xrotation Yrotation');
    expect(await channels.getAttribute('aria-invalid')).toBeNull();
    await values.fill('10 20');
    expect(await values.getAttribute('aria-invalid')).toBe('true');
    expect(await page.textContent('#bvh')).toMatch(/3 channels need 3 values.*found 2/);
    await values.fill('10 abc 30');
    expect(await page.textContent('#bvh')).toMatch(/Value 2 \(Xrotation\)/);
    await shootSection('bvh', 'bvh-bad-values');
    await values.fill('10 20 30');
    expect(await values.getAttribute('aria-invalid')).toBeNull();
    const all = await allText(page);
    expect(all).not.toMatch(/NaN|Infinity/);
  });

  test('light and dark, and 400 px without overflow', async () => {
    await page.evaluate((d) => window.rotlabWidgets.converter.setEuler('ZYX', [72 * d, 45 * d, 60 * d]), DEG);
    for (const theme of ['light', 'dark']) {
      await page.evaluate((th) => (document.documentElement.dataset.theme = th), theme);
      await shootSection('code', `code-page-${theme}`);
      await shootSection('bvh', `bvh-page-${theme}`);
    }
    await page.setViewportSize({ width: 400, height: 900 });
    await page.waitForTimeout(200);
    expect(await overflow()).toBeLessThanOrEqual(0);
    await shootSection('code', 'code-page-narrow');
    await shootSection('bvh', 'bvh-page-narrow');
    await page.setViewportSize({ width: 1280, height: 900 });
    await page.evaluate(() => (document.documentElement.dataset.theme = 'light'));
  });
});

test('the page in Chinese: both sections, titles and widgets', async () => {
  page = await site.open('#lang=zh&euler=ZYX:72,45,60&deg');
  await mountEverySection(page);
  expect(await page.textContent('#code h2')).toBe('复制为代码');
  expect(await page.textContent('#bvh h2')).toBe('BVH 通道');
  expect(await page.textContent('#code')).toContain("R.from_euler('ZYX', [72, 45, 60], degrees=True)");
  expect(await page.textContent('#bvh')).toContain('在转换器中使用');
  await shootSection('code', 'code-page-zh');
  await shootSection('bvh', 'bvh-page-zh');
  await closePage(site, page);
  page = null;
});

describe('alone, under the widget contract', () => {
  const open = async (fragment) => {
    page = await site.open(`harness.html#${fragment}`);
    return page;
  };
  afterEach(async () => {
    if (!page) return;
    await closePage(site, page);
    page = null;
  });
  const harness = (f) => page.evaluate(f);

  test('code: the rotation from the converter keys, its own seq and unit, getState and ignored', async () => {
    await open('widget=code&euler=ZYX:72,45,60&deg&seq=zyx&unit=rad');
    expect(await code('scipy')).toMatch(/R\.from_euler\('zyx', \[[-\d.e]+, [-\d.e]+, [-\d.e]+\]\)\n/);
    expect(await harness(() => window.harness.mounted.getState())).toEqual([
      ['seq', 'zyx'],
      ['unit', 'rad'],
    ]);
    expect(await harness(() => window.harness.mounted.ignored)).toEqual([]);
    await byLabel('Code angle unit').selectOption('deg');
    expect(await harness(() => window.harness.calls.state)).toBe(1);
    expect(await harness(() => window.harness.mounted.getState())).toEqual([['seq', 'zyx']]);
    await page.close();
    await open('widget=code&seq=<b>x</b>&unit=furlongs');
    expect(await code('scipy')).toContain("R.from_euler('ZYX', [72, 45, 60], degrees=True)"); // the preset
    expect(await harness(() => window.harness.mounted.ignored)).toEqual([
      'seq: "<b>x</b>" is not an Euler sequence (such as ZYX or zyx)',
      'unit: "furlongs" is neither deg nor rad',
    ]);
    expect(await harness(() => window.harness.mounted.getState())).toEqual([]);
    expect(await page.$$('b')).toHaveLength(0);
  });

  test('code: the host quaternion order is used where RotLab shows a quaternion; the snippets keep each library’s', async () => {
    await open('widget=code&order=xyzw&euler=ZYX:72,45,60&deg');
    expect(await page.textContent('.code-summary')).toMatch(/quaternion \(x, y, z, w\) = \(0\.178917, 0\.539641, 0\.31549, 0\.759765\)/);
    expect(await code('glm')).toMatch(/glm::dquat q\(0\.7597648806330\d*,/);
  });

  test('bvh: state in and out, a bad state falls back to the preset and is named, Use in converter', async () => {
    await open(
      `widget=bvh&converter&channels=${encodeURIComponent('CHANNELS 3 Yrotation Xrotation Zrotation')}&values=${encodeURIComponent('10 20 30')}`,
    );
    expect(await page.textContent('.bvh-widget .formula')).toBe('R = Ry(10°) · Rx(20°) · Rz(30°)');
    expect(await harness(() => window.harness.mounted.getState())).toEqual([
      ['channels', 'CHANNELS 3 Yrotation Xrotation Zrotation'],
      ['values', '10 20 30'],
    ]);
    await page.getByRole('button', { name: 'Use in converter', exact: true }).click();
    const [sent, q] = await harness(() => [window.harness.calls.sent, window.harness.mounted.joint.analysis.quat]);
    expect(sent).toEqual([q]);
    await page.close();
    await open(`widget=bvh&channels=${encodeURIComponent('<script>window.__pwned=1</script>')}`);
    expect(await harness(() => window.harness.mounted.ignored)).toEqual([
      expect.stringMatching(/^channels: Unknown channel "<script>window\.__pwned=1…": a BVH channel is one of/),
    ]);
    expect(await page.textContent('.bvh-widget .formula')).toBe('R = Rz(72°) · Ry(45°) · Rx(60°)');
    expect(await harness(() => window.__pwned)).toBeUndefined();
    expect(await harness(() => window.harness.mounted.getState())).toEqual([]);
    expect(await page.$$('.bvh-widget button')).toHaveLength(0); // no converter, no button
  });

  test('bvh: gimbal lock and missing rotation channels are explained', async () => {
    await open('widget=bvh');
    await byLabel('BVH CHANNELS line').fill('CHANNELS 3 Zrotation Yrotation Xrotation');
    await byLabel('BVH frame values').fill('30 90 10');
    const note = page.locator('.bvh-widget .case');
    expect(await note.getAttribute('data-case')).toBe('lock');
    expect(await note.textContent()).toMatch(
      /^Gimbal lock: the second angle is at 90°, so the first and third axes lie along one line, pointing opposite ways, and only the difference/,
    );
    expect(await page.textContent('.bvh-widget')).toContain('(20°, 90°, 0°)');
    await screenshot(page, 'bvh-gimbal-lock', { fullPage: true });
    await byLabel('BVH CHANNELS line').fill('CHANNELS 2 Zrotation Xrotation');
    await byLabel('BVH frame values').fill('200 10');
    expect(await note.textContent()).toBe(
      'The missing rotation channels (Yrotation) count as 0°. RotLab reports the same rotation with its angles in its ranges (first and third in (−180°, 180°], second in [−90°, 90°]).',
    );
    expect(await page.textContent('.bvh-widget .formula')).toBe('R = Rz(200°) · Rx(10°)');
    await byLabel('BVH frame values').fill('20 10');
    expect(await note.isVisible()).toBe(true);
    expect(await note.textContent()).toBe('The missing rotation channels (Yrotation) count as 0°.');
    await byLabel('BVH CHANNELS line').fill('Zrotation Xrotation Yrotation');
    await byLabel('BVH frame values').fill('20 10 5');
    expect(await note.isVisible()).toBe(false);
  });

  test.each(['code', 'bvh'])('%s in Chinese and English, light and dark, 400 px', async (name) => {
    const rotation = name === 'code' ? '&euler=ZYX:72,45,60&deg' : '';
    for (const lang of ['en', 'zh']) {
      await open(`widget=${name}&lang=${lang}${rotation}`);
      if (lang === 'zh') {
        expect(await page.textContent('#app')).toMatch(name === 'code' ? /复制/ : /关节的旋转/);
        if (name === 'bvh') {
          await byLabel('BVH CHANNELS 行').fill('CHANNELS 3 Zrotation Zrotation Yrotation');
          expect(await page.textContent('.field-error:not(:empty)')).toBe('Zrotation 出现了两次：每个关节的每个轴只有一个通道。');
          await byLabel('BVH CHANNELS 行').fill('CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation');
          expect(await page.$$('[aria-invalid="true"]')).toHaveLength(0);
          // The core's message too is in Chinese.
          await byLabel('BVH 帧数值').fill('0 90 0 72 abc 60');
          expect(await page.textContent('.field-error:not(:empty)')).toMatch(/^第 5 个数值（Yrotation）：.*'abc' 未知/);
          await byLabel('BVH 帧数值').fill('0 90 0 72 45 60');
        } else {
          await page.evaluate(() => {
            navigator.clipboard.writeText = () => Promise.reject(new DOMException('denied', 'NotAllowedError'));
          });
          await page.getByRole('button', { name: '复制 Eigen 代码', exact: true }).click();
          expect(await page.textContent('.code-card[data-lib="eigen"] .copy-status')).toMatch(/浏览器不允许复制/);
        }
      }
      for (const theme of ['light', 'dark']) {
        await page.evaluate((th) => (document.documentElement.dataset.theme = th), theme);
        await page.waitForTimeout(100);
        await screenshot(page, `${name}-${lang}-${theme}`, { fullPage: true });
      }
      await page.setViewportSize({ width: 400, height: 900 });
      await page.waitForTimeout(100);
      expect(await overflow()).toBeLessThanOrEqual(0);
      await screenshot(page, `${name}-${lang}-narrow`, { fullPage: true });
      expect(await harness(() => [...window.harness.missing])).toEqual([]);
      expect(await allText(page)).not.toMatch(/NaN|Infinity/);
      await page.close();
      page = null;
    }
  });
});
