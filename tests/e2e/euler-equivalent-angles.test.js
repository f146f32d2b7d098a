// Euler angles outside RotLab's ranges (θ2 = 100° for ZYX) or at gimbal
// lock: the converter keeps them as typed (its typedEuler, and the link);
// RotLab's own angles for the same rotation differ — θ1 ± 180°, 180° − θ2,
// θ3 ± 180° out of range, another split of θ1 and θ3 at lock. The gimbal
// turns its rings by the angles typed and says what RotLab's are; Copy as
// code, whose snippets hold RotLab's, says which angles were typed and why
// they differ. In English and Chinese, and nothing is said when the angles
// typed are RotLab's.
const { loadRotLab } = require('../..');
const { useSite, screenshot } = require('./site.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const DEG = Math.PI / 180;
const NAMES = {
  en: { angle: (n) => `Euler angle ${n}`, quat: 'Quaternion w', seq: 'Euler sequence' },
  zh: { angle: (n) => `欧拉角 ${n}`, quat: '四元数 w', seq: '欧拉角顺序' },
};

async function typeAngles(page, lang, angles) {
  for (let i = 0; i < 3; i++) await page.getByLabel(NAMES[lang].angle(i + 1), { exact: true }).fill(String(angles[i]));
}

const notes = (page) =>
  page.evaluate(() => {
    const text = (sel) => {
      const el = document.querySelector(sel);
      return el && !el.hidden ? el.textContent : '';
    };
    return {
      gimbal: text('.gimbal .gimbal-typed'),
      code: text('.code-widget .code-typed'),
      rings: [...document.querySelectorAll('.gimbal .label3d.ring')].map((e) => e.textContent),
      summary: text('.code-widget .code-summary'),
      scipy: document.querySelector('.code-card[data-lib="scipy"] pre').textContent,
      typed: window.rotlabWidgets.converter.typedEuler || null,
    };
  });

// RotLab's angles for the rotation of intrinsic ZYX `degrees`, in degrees
// as the page rounds them, from the core in Node.
function rotlabAngles(seq, degrees) {
  const e = rl.analyze({ euler: { seq, angles: degrees.map((d) => d * DEG) } }, { seq }).euler.angles;
  return e.map((x) => Math.round((x / DEG) * 10) / 10);
}

const SAID = {
  en: {
    gimbalRange:
      'The rings show the angles you entered (72°, 100°, 60°). RotLab’s angles for the same rotation are (-108°, 80°, -120°): RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [-90°, 90°].',
    codeRange:
      'These are RotLab’s Euler angles: the same rotation as the angles you entered (72°, 100°, 60°), for RotLab keeps θ1 and θ3 in (−180°, 180°] and θ2 in [-90°, 90°].',
    gimbalSplit:
      'The rings show the angles you entered (72°, 90°, 60°). RotLab’s angles for the same rotation are (12°, 90°, 0°), another split of θ1 and θ3: at gimbal lock only θ1 − θ3 is determined, and RotLab sets θ3 to 0.',
    codeSplit:
      'These are RotLab’s Euler angles: another split of θ1 and θ3 for the same rotation as the angles you entered (72°, 90°, 60°), for at gimbal lock only θ1 − θ3 is determined, and RotLab sets θ3 to 0.',
  },
  zh: {
    gimbalRange:
      '各环转过的是你输入的角（72°, 100°, 60°）。同一个旋转用 RotLab 的角表示是（-108°, 80°, -120°）：RotLab 把 θ1 和 θ3 限定在 (−180°, 180°]，把 θ2 限定在 [-90°, 90°]。',
    codeRange:
      '这里是 RotLab 的欧拉角：与你输入的角（72°, 100°, 60°）是同一个旋转，因为 RotLab 把 θ1 和 θ3 限定在 (−180°, 180°]，把 θ2 限定在 [-90°, 90°]。',
    gimbalSplit:
      '各环转过的是你输入的角（72°, 90°, 60°）。同一个旋转用 RotLab 的角表示是（12°, 90°, 0°），这是 θ1 和 θ3 的另一种分配：在万向节死锁时只有 θ1 − θ3 是确定的，RotLab 把 θ3 设为 0。',
    codeSplit:
      '这里是 RotLab 的欧拉角：与你输入的角（72°, 90°, 60°）是同一个旋转，只是 θ1 和 θ3 的另一种分配，因为在万向节死锁时只有 θ1 − θ3 是确定的，RotLab 把 θ3 设为 0。',
  },
};

describe.each(['en', 'zh'])('%s', (lang) => {
  test('θ2 = 100° typed for ZYX: the gimbal turns by it and names RotLab’s (−108°, 80°, −120°); the code says why its angles differ', async () => {
    const page = await site.open(`index.html#lang=${lang}`);
    await mountEverySection(page); // lazy sections: the gimbal and the code are below the fold
    await typeAngles(page, lang, [72, 100, 60]);
    expect(rotlabAngles('ZYX', [72, 100, 60])).toEqual([-108, 80, -120]);
    let s = await notes(page);
    expect(s.gimbal).toBe(SAID[lang].gimbalRange);
    expect(s.code).toBe(SAID[lang].codeRange);
    expect(s.rings).toEqual(['Z 72°', 'Y 100°', 'X 60°']);
    expect(s.scipy).toContain("R.from_euler('ZYX', [-108, 80, -120], degrees=True)");
    // The converter's state holds the angles as typed.
    expect(s.typed.seq).toBe('ZYX');
    s.typed.angles.forEach((x, i) => expect(x).toBeCloseTo([72, 100, 60][i] * DEG, 14));
    await page.evaluate(() => document.getElementById('code').scrollIntoView());
    await screenshot(page, `euler-equivalent-angles-code-range-${lang}`);
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `euler-equivalent-angles-gimbal-range-${lang}`);

    // The link keeps the angles as typed, and reopens them.
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toBe(lang === 'zh' ? '#euler=ZYX:72,100,60&lang=zh' : '#euler=ZYX:72,100,60');
    const again = await site.open(`index.html${hash}`);
    await mountEverySection(again); // lazy sections: the gimbal and the code are below the fold
    expect(await again.getByLabel(NAMES[lang].angle(2), { exact: true }).inputValue()).toBe('100');
    expect((await notes(again)).code).toBe(SAID[lang].codeRange);
    await again.close();

    // At the lock, typed (72°, 90°, 60°): RotLab's split is another one.
    await typeAngles(page, lang, [72, 90, 60]);
    expect(rotlabAngles('ZYX', [72, 90, 60])).toEqual([12, 90, 0]);
    s = await notes(page);
    expect(s.rings).toEqual(['Z 72°', 'Y 90°', 'X 60°']);
    expect(s.gimbal).toBe(SAID[lang].gimbalSplit);
    expect(s.code).toBe(SAID[lang].codeSplit);
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `euler-equivalent-angles-gimbal-split-${lang}`);

    // In RotLab's ranges nothing is said; nor after another form is edited
    // (the Euler fields then hold RotLab's angles) or the sequence changed.
    await typeAngles(page, lang, [72, 45, 60]);
    s = await notes(page);
    expect([s.gimbal, s.code]).toEqual(['', '']);
    await typeAngles(page, lang, [72, 100, 60]);
    await page.getByLabel(NAMES[lang].quat, { exact: true }).fill('0.5');
    s = await notes(page);
    expect([s.gimbal, s.code, s.typed]).toEqual(['', '', null]);
    // The rings turn by RotLab's angles then.
    expect(await page.evaluate(() => window.rotlabWidgets.gimbal.drawn.angles)).toEqual(
      await page.evaluate(() => window.rotlabWidgets.converter.analysis.euler.angles),
    );
    await typeAngles(page, lang, [72, 100, 60]);
    await page.getByLabel(NAMES[lang].seq, { exact: true }).selectOption('XYZ');
    s = await notes(page);
    expect([s.gimbal, s.code, s.typed]).toEqual(['', '', null]);
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

test('Copy as code alone reads the angles from its link and says the same', async () => {
  const page = await site.open('embed.html#widget=code&euler=ZYX:72,100,60');
  expect(await page.textContent('.code-widget .code-typed')).toBe(SAID.en.codeRange);
  // Another sequence for the snippets: RotLab's angles of another sequence, nothing to compare.
  await page.getByLabel('Code Euler sequence', { exact: true }).selectOption('XYZ');
  expect(await page.isHidden('.code-widget .code-typed')).toBe(true);
  expect(site.errors).toEqual([]);
  await page.close();
});

test('screenshots: the gimbal’s and the code’s notes at 400 px, light and dark', async () => {
  for (const lang of ['en', 'zh']) {
    const page = await site.open(`index.html#euler=ZYX:72,100,60&lang=${lang}`);
    await mountEverySection(page); // lazy sections: the gimbal and the code are below the fold
    for (const theme of ['light', 'dark']) {
      await page.evaluate((v) => (document.documentElement.dataset.theme = v), theme);
      await page.setViewportSize({ width: 400, height: 1000 });
      for (const id of ['gimbal', 'code']) {
        await page.evaluate((i) => document.getElementById(i).scrollIntoView(), id);
        await screenshot(page, `euler-equivalent-angles-${id}-${lang}-${theme}-400`);
      }
    }
    await page.close();
  }
  expect(site.errors).toEqual([]);
});
