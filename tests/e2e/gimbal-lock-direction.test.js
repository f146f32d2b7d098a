// At gimbal lock the second rotation brings the first and third axes onto
// one line: at one lock they point the same way (the sum θ1 + θ3 is what is
// determined), at the other opposite ways (the difference). Every sentence
// of the page says which — the converter's warning, the gimbal's note, Copy
// as code's comment, in English and Chinese — and for all 24 sequences at
// both locks it agrees with the axes themselves: the first and third
// rotation axes in world axes, from the core's matrices, have dot product +1
// or −1. The gimbal shows it: its sliders and Gimbal lock button set the
// converter's angles on the page (and its own alone), and "Turn θ1, then θ3"
// turns the ring of θ1 and then the ring of θ3 by the amounts that move the
// airplane alike (+ and + where the axes point the same way, + and −
// where they point opposite ways).
const { loadRotLab } = require('../..');
const { useSite, screenshot } = require('./site.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

const AXIS = { X: 0, Y: 1, Z: 2 };
const column = (m, j) => [m[0][j], m[1][j], m[2][j]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

// The world axes of the first and third rotations. Intrinsic ABC,
// R = R_A(θ1) R_B(θ2) R_C(θ3): the first is e_A, the third R_A(θ1) R_B(θ2) e_C.
// Extrinsic abc, R = R_C(θ3) R_B(θ2) R_A(θ1): the first is R_C(θ3) R_B(θ2) e_A,
// the third e_C. Each product is the core's matrix for the angles applied.
function worldAxes(seq, [a, b, c]) {
  const [first, , third] = [...seq.toUpperCase()].map((l) => AXIS[l]);
  const unit = (j) => column(rl.matrixFromEuler(seq, [0, 0, 0]), j);
  if (seq === seq.toUpperCase()) return [unit(first), column(rl.matrixFromEuler(seq, [a, b, 0]), third)];
  return [column(rl.matrixFromEuler(seq, [0, b, c]), first), unit(third)];
}

// The 48 locks: every sequence at its lock and its other lock.
function locks() {
  return rl.playground.eulerSequences().flatMap((k) => [k.lockAngle, k.otherLock].map((second) => ({ seq: k.seq, second })));
}

const WAYS = {
  en: {
    converter: {
      same: /onto one line, pointing the same way: the first and the third angle turn the object about that line in the same sense\. Only the sum/,
      opposite:
        /onto one line, pointing opposite ways: the first and the third angle turn the object about that line in opposite senses\. Only the difference/,
    },
    gimbal: {
      same: /pointing the same way\..*Only the sum θ1 \+ θ3 is determined/,
      opposite: /pointing the opposite way\..*Only the difference θ1 − θ3 is determined/,
    },
    code: {
      same: /# gimbal lock: the first and third axes lie along one line, pointing the same way, and only the sum/,
      opposite: /# gimbal lock: the first and third axes lie along one line, pointing opposite ways, and only the difference/,
    },
  },
  zh: {
    converter: {
      same: /落在同一条直线上，而且方向相同：第一个角和第三个角绕这条直线朝同一方向转动物体。只有第一个角与第三个角之和是确定的/,
      opposite: /落在同一条直线上，而且方向相反：第一个角和第三个角绕这条直线朝相反方向转动物体。只有第一个角与第三个角之差是确定的/,
    },
    gimbal: { same: /方向相同。.*只有 θ1 \+ θ3 是确定的/, opposite: /方向相反。.*只有 θ1 − θ3 是确定的/ },
    code: {
      same: /# 万向节死锁：第一个轴和第三个轴落在同一条直线上，方向相同，只有第一个角与第三个角的和是确定的；/,
      opposite: /# 万向节死锁：第一个轴和第三个轴落在同一条直线上，方向相反，只有第一个角与第三个角的差是确定的；/,
    },
  },
};

// What the page says at one lock, set through the converter.
async function lockTexts(page, seq, angles) {
  await page.evaluate(([s, a]) => window.rotlabWidgets.converter.setEuler(s, a), [seq, angles]);
  return page.evaluate(() => ({
    converter: (document.querySelector('.converter .warning[data-warning="GIMBAL_LOCK"]') || {}).textContent || '',
    gimbal: document.querySelector('.gimbal .gimbal-lock').textContent,
    code: document.querySelector('.code-card[data-lib="scipy"] pre').textContent,
    lock: document.querySelector('.widget.gimbal').dataset.lock,
  }));
}

describe.each(['en', 'zh'])('%s', (lang) => {
  test('all 24 sequences at both locks: the page says "same way" exactly where the first and third world axes have dot product +1', async () => {
    const page = await site.open(`index.html#lang=${lang}`);
    await mountEverySection(page); // lazy sections: the gimbal and the code are below the fold
    const wrong = [];
    let same = 0;
    for (const { seq, second } of locks()) {
      const angles = [0.3, second, 0.2];
      const [first, third] = worldAxes(seq, angles);
      const d = dot(first, third);
      expect(Math.abs(Math.abs(d) - 1)).toBeLessThan(1e-12);
      const way = d > 0 ? 'same' : 'opposite';
      if (way === 'same') same += 1;
      const other = way === 'same' ? 'opposite' : 'same';
      const s = await lockTexts(page, seq, angles);
      expect([seq, second, s.lock]).toEqual([seq, second, 'locked']);
      for (const where of ['converter', 'gimbal', 'code']) {
        const says = WAYS[lang][where];
        if (!says[way].test(s[where]) || says[other].test(s[where])) wrong.push(`${seq} θ2 = ${second} (${way}) ${where}: ${s[where]}`);
      }
    }
    // Half the locks of each kind each way: the test can tell them apart.
    expect(same).toBe(24);
    expect(wrong).toEqual([]);
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

const gimbalNames = {
  en: { slider: (n) => `Gimbal angle ${n} slider`, lock: 'Gimbal lock', demo: 'Turn θ1, then θ3' },
  zh: { slider: (n) => `万向节角 ${n} 滑块`, lock: '万向节死锁', demo: '先转 θ1，再转 θ3' },
};
// The page's link: English is the default and left out.
const link = (lang, rest) => (lang === 'zh' ? `#${rest}&lang=zh` : `#${rest}`);

// The plan of the demo the gimbal last ran, and whether its two turns move
// the airplane alike: the rotation with θ1 turned by the first phase's
// amount equals the one with θ3 turned by the second's, at every fraction.
function checkDemo(demo, seq) {
  const [p1, p3] = demo.phases;
  expect([p1.index, p3.index]).toEqual([0, 2]);
  expect(Math.abs(p1.delta)).toBeCloseTo((40 * Math.PI) / 180, 12);
  for (const f of [0.25, 0.5, 1]) {
    const a = [...demo.angles];
    const b = [...demo.angles];
    a[0] += f * p1.delta;
    b[2] += f * p3.delta;
    const gap = Math.max(
      ...rl
        .matrixFromEuler(seq, a)
        .flat()
        .map((x, i) => Math.abs(x - rl.matrixFromEuler(seq, b).flat()[i])),
    );
    expect(gap).toBeLessThan(1e-12);
  }
  return Math.sign(p1.delta) === Math.sign(p3.delta) ? 'same' : 'opposite';
}

async function playDemo(page, lang) {
  const gimbal = page.locator('.widget.gimbal');
  await page.getByRole('button', { name: gimbalNames[lang].demo, exact: true }).click();
  const seen = [];
  for (const phase of ['first', 'third', '']) {
    await page.waitForSelector(`.widget.gimbal[data-demo="${phase}"]`, { timeout: 20000 });
    seen.push(await gimbal.getAttribute('data-demo'));
  }
  return seen;
}

describe.each(['en', 'zh'])('the page’s gimbal (%s)', (lang) => {
  test('its sliders and Gimbal lock button set the converter; the lock demo turns θ1, then θ3, the way the message says', async () => {
    const page = await site.open(`index.html#lang=${lang}`);
    await mountEverySection(page); // lazy sections: the gimbal and the code are below the fold
    const names = gimbalNames[lang];
    const demoButton = page.getByRole('button', { name: names.demo, exact: true });
    expect(await demoButton.isDisabled()).toBe(true); // the preset is no lock
    // A slider sets the converter's Euler angle as typed; the link follows.
    await page.getByLabel(names.slider(1), { exact: true }).fill('30');
    expect(await page.getByLabel(lang === 'zh' ? '欧拉角 1' : 'Euler angle 1', { exact: true }).inputValue()).toBe('30');
    expect(await page.evaluate(() => location.hash)).toBe(link(lang, 'euler=ZYX:30,45,60'));
    // Gimbal lock: θ2 = 90°, where the Z and X axes of ZYX point opposite ways.
    const lockButton = page.locator('#gimbal .gimbal-lock-button');
    expect(await lockButton.textContent()).toBe(names.lock);
    await lockButton.click();
    expect(await page.evaluate(() => location.hash)).toBe(link(lang, 'euler=ZYX:30,90,60'));
    expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
    expect(await page.textContent('.gimbal .gimbal-lock')).toMatch(WAYS[lang].gimbal.opposite);
    expect(await demoButton.isDisabled()).toBe(false);
    expect(await playDemo(page, lang)).toEqual(['first', 'third', '']);
    const demo = await page.evaluate(() => window.rotlabWidgets.gimbal.lockDemo);
    expect(checkDemo(demo, 'ZYX')).toBe('opposite');
    expect(await page.textContent('.gimbal-demo')).toMatch(
      lang === 'zh'
        ? /θ3 转 −40° 再转回.*方向相反。只有 θ1 − θ3 起作用/
        : /θ3 by −40° and back: the airplane makes the same turn both times, because the Z and X axes point opposite ways\. Only θ1 − θ3 counts/,
    );
    // The demo comes back where it started and changes nothing else.
    expect(await page.evaluate(() => window.rotlabWidgets.gimbal.drawn.angles.map((x) => Math.round((x * 180) / Math.PI)))).toEqual([
      30, 90, 60,
    ]);
    expect(await page.evaluate(() => location.hash)).toBe(link(lang, 'euler=ZYX:30,90,60'));
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `gimbal-lock-direction-page-opposite-${lang}`);
    // Again: the other lock, θ2 = −90°, where they point the same way.
    await lockButton.click();
    expect(await page.evaluate(() => location.hash)).toBe(link(lang, 'euler=ZYX:30,-90,60'));
    expect(await page.textContent('.gimbal .gimbal-lock')).toMatch(WAYS[lang].gimbal.same);
    expect(await page.textContent('.converter .warning[data-warning="GIMBAL_LOCK"]')).toMatch(WAYS[lang].converter.same);
    await playDemo(page, lang);
    expect(checkDemo(await page.evaluate(() => window.rotlabWidgets.gimbal.lockDemo), 'ZYX')).toBe('same');
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `gimbal-lock-direction-page-same-${lang}`);
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

test('alone, the gimbal’s sliders write its fields, and the lock and the demo work for an extrinsic proper Euler sequence', async () => {
  const page = await site.open('embed.html#widget=gimbal&euler=zxz:10,20,30');
  await page.getByLabel('Gimbal angle 3 slider', { exact: true }).fill('-45');
  expect(await page.getByLabel('Gimbal angle 3', { exact: true }).inputValue()).toBe('-45');
  expect(await page.evaluate(() => location.hash)).toBe('#widget=gimbal&euler=zxz:10,20,-45');
  // Proper Euler: the lock at 0 (same way), then at 180° (opposite ways).
  await page.getByRole('button', { name: 'Gimbal lock', exact: true }).click();
  expect(await page.getByLabel('Gimbal angle 2', { exact: true }).inputValue()).toBe('0');
  expect(await page.textContent('.gimbal .gimbal-lock')).toMatch(WAYS.en.gimbal.same);
  await playDemo(page, 'en');
  expect(checkDemo(await page.evaluate(() => window.rotlabWidgets.gimbal.lockDemo), 'zxz')).toBe('same');
  await page.getByRole('button', { name: 'Gimbal lock', exact: true }).click();
  expect(await page.getByLabel('Gimbal angle 2', { exact: true }).inputValue()).toBe('180');
  expect(await page.textContent('.gimbal .gimbal-lock')).toMatch(WAYS.en.gimbal.opposite);
  await playDemo(page, 'en');
  expect(checkDemo(await page.evaluate(() => window.rotlabWidgets.gimbal.lockDemo), 'zxz')).toBe('opposite');
  // In radians a slider writes its degrees with their unit, so the lock stays exact.
  await page.getByLabel('Gimbal angles in degrees', { exact: true }).uncheck();
  await page.getByLabel('Gimbal angle 2 slider', { exact: true }).fill('0');
  expect(await page.getByLabel('Gimbal angle 2', { exact: true }).inputValue()).toBe('0°');
  expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(site.errors).toEqual([]);
  await page.close();
});

test('screenshots: the gimbal at lock with the demo’s sentence, 1400 px and 400 px, light and dark, both languages', async () => {
  for (const lang of ['en', 'zh']) {
    const page = await site.open(`index.html#euler=ZYX:30,90,60&lang=${lang}`);
    await mountEverySection(page); // lazy sections: the gimbal and the code are below the fold
    for (const theme of ['light', 'dark'])
      for (const width of [1400, 400]) {
        await page.evaluate((v) => (document.documentElement.dataset.theme = v), theme);
        await page.setViewportSize({ width, height: 1000 });
        await page.getByRole('button', { name: gimbalNames[lang].demo, exact: true }).click();
        await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
        await page.waitForSelector('.widget.gimbal[data-demo="third"]', { timeout: 20000 });
        await page.waitForTimeout(900); // about the middle of the second turn
        await screenshot(page, `gimbal-lock-direction-${lang}-${theme}-${width}`);
      }
    await page.close();
  }
  expect(site.errors).toEqual([]);
}, 300000); // 8 shots, each waiting for the demo's second turn
