// What the page says at gimbal lock follows contract v1.2, in English and
// Chinese: at exact lock (intrinsic ZYX 0°, 90°, 0°) the split of the first
// and third angle is not unique; at 89.99999999° (1.7e-10 rad from the lock,
// inside the 1e-7 band) the angles are unique but ill-conditioned. The
// converter's warning, the gimbal's note and Copy as code's comment say so,
// and none says the axes "point the same way" (at +90° for ZYX they point
// opposite ways: the difference θ1 − θ3 is what stays) or that the angles are
// off by 1e-7 rad.
const { useSite, screenshot } = require('./site.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();

const CASES = [
  { name: 'exact', link: 'euler=ZYX:0,90,0' },
  { name: 'near', link: 'euler=ZYX:0,89.99999999,0' },
];

// Every sentence the page shows about the lock, from the converter, the
// gimbal and the scipy snippet.
async function lockTexts(page) {
  await page.waitForSelector('.converter .warning[data-warning="GIMBAL_LOCK"]');
  return page.evaluate(() => ({
    converter: document.querySelector('.converter .warning[data-warning="GIMBAL_LOCK"]').textContent,
    gimbal: document.querySelector('.gimbal .gimbal-lock').textContent,
    gimbalLock: document.querySelector('.widget.gimbal').dataset.lock,
    code: document.querySelector('.code-card[data-lib="scipy"] pre').textContent,
  }));
}

const FALSE = [/point(s|ing)? the same way/i, /1e-7 rad just beside/, /off by up to/];

describe.each(CASES)('$name lock', ({ name, link }) => {
  test('English: the warning, the gimbal and the code say what v1.2 says', async () => {
    const page = await site.open(`index.html#${link}`);
    await mountEverySection(page);
    await page.setViewportSize({ width: 1400, height: 1000 });
    const s = await lockTexts(page);
    expect(s.gimbalLock).toBe('locked');
    for (const text of Object.values(s)) for (const bad of FALSE) expect(text).not.toMatch(bad);
    if (name === 'exact') {
      expect(s.converter).toMatch(/onto one line, pointing opposite ways/);
      expect(s.converter).toMatch(/not unique/);
      expect(s.gimbal).toMatch(/pointing the opposite way/);
      expect(s.gimbal).toMatch(/Only the difference θ1 − θ3 is determined; how it is split between θ1 and θ3 is not unique/);
      expect(s.code).toMatch(
        /# gimbal lock: the first and third axes lie along one line, pointing opposite ways, and only the difference of the first and third angles is determined;/,
      );
      expect(s.code).toMatch(/not unique, and RotLab sets the third to 0/);
    } else {
      expect(s.converter).toMatch(/ill-conditioned/);
      expect(s.converter).toMatch(/the only ones that do/);
      expect(s.converter).not.toMatch(/sets the third angle to 0/);
      expect(s.gimbal).toMatch(
        /^Gimbal lock, within 1e-7 rad: .*only ones that give this rotation, but they are ill-conditioned: .* θ1 − θ3 hardly changes/,
      );
      expect(s.code).toMatch(/# near gimbal lock: these angles are the only ones that give this rotation, but ill-conditioned:/);
      expect(s.code).toMatch(/while the difference hardly changes/);
      expect(s.code).not.toMatch(/not unique/);
    }
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `gimbal-lock-message-${name}-en-1400`, { fullPage: false });
    expect(site.errors).toEqual([]);
    await page.close();
  });

  test('Chinese: the same in Chinese, with no English sentence', async () => {
    const page = await site.open(`index.html#${link}&lang=zh`);
    await mountEverySection(page);
    await page.setViewportSize({ width: 1400, height: 1000 });
    const s = await lockTexts(page);
    // A sentence in English would hold a run of English words.
    for (const text of [s.converter, s.gimbal]) expect(text).not.toMatch(/[A-Za-z]{3,}[ ,][a-z]{2,} [a-z]{2,}/);
    expect(s.code).not.toMatch(/# [a-z]+ [a-z]+ [a-z]+/);
    if (name === 'exact') {
      expect(s.converter).toMatch(/落在同一条直线上/);
      expect(s.converter).toMatch(/并不唯一/);
      expect(s.gimbal).toMatch(/方向相反/);
      expect(s.gimbal).toMatch(/只有 θ1 − θ3 是确定的/);
      expect(s.code).toMatch(/# 万向节死锁：第一个轴和第三个轴落在同一条直线上，方向相反，只有第一个角与第三个角的差是确定的；/);
    } else {
      expect(s.converter).toMatch(/病态/);
      expect(s.gimbal).toMatch(/病态/);
      expect(s.gimbal).toMatch(/θ1 − θ3 几乎不变/);
      expect(s.code).toMatch(/# 接近万向节死锁：只有这组角能给出这个旋转，但它们是病态的：/);
    }
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    await page.evaluate(() => document.getElementById('gimbal').scrollIntoView());
    await screenshot(page, `gimbal-lock-message-${name}-zh-1400`, { fullPage: false });
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

test('screenshots of the converter’s lock warning at 1400 px and 400 px, light and dark, both languages', async () => {
  for (const lang of ['en', 'zh'])
    for (const theme of ['light', 'dark'])
      for (const width of [1400, 400]) {
        const page = await site.open(`index.html#euler=ZYX:0,90,0&lang=${lang}`);
        // As the header's theme button sets it.
        await page.evaluate((v) => (document.documentElement.dataset.theme = v), theme);
        await page.setViewportSize({ width, height: 1000 });
        const warning = page.locator('.converter .warning[data-warning="GIMBAL_LOCK"]');
        await warning.scrollIntoViewIfNeeded();
        await screenshot(page, `gimbal-lock-message-converter-${lang}-${theme}-${width}`);
        await page.close();
      }
  expect(site.errors).toEqual([]);
});
