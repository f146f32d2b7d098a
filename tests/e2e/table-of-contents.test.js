// The page's table of contents: the lecture's topics in the lecture's order,
// a side bar at 1400 px that marks the section in view, a menu at 400 px
// that the keyboard opens and closes, and links to a section that keep the
// page's state (#section=quatcalc&euler=…), in English and Chinese.
const { useSite, screenshot } = require('./site.cjs');

const site = useSite();

const TOPICS = {
  en: [
    'Vectors and products',
    'Rotation between two vectors',
    "Rodrigues' formula",
    'Rotation matrices and the axis from R − Rᵀ',
    'Coordinate transforms',
    'Euler angles and gimbal lock',
    'Rotation vectors and their interpolation',
    'Quaternions',
    'Interpolation of rotations',
    'Exp and log, angular velocity, swing–twist',
    'BVH',
    'Copy as code',
  ],
  zh: [
    '向量及其乘积',
    '两个向量之间的旋转',
    '罗德里格斯公式',
    '旋转矩阵与由 R − Rᵀ 求转轴',
    '坐标变换',
    '欧拉角与万向节死锁',
    '旋转向量及其插值',
    '四元数',
    '旋转的插值',
    '指数与对数、角速度、摆动\u2060–\u2060扭转',
    'BVH',
    '复制为代码',
  ],
};
// The section each topic's link goes to: its first.
const TARGETS = [
  'vectors',
  'between',
  'rodrigues',
  'matrixcheck',
  'transform',
  'converter',
  'rotvecinterp',
  'quatcalc',
  'interpolation',
  'explog',
  'bvh',
  'code',
];
const SUBSECTIONS = {
  en: ['Converter', '3D view', 'Gimbal', 'Exp and log', 'Angular velocity', 'Swing–twist'],
  zh: ['旋转表示转换', '三维视图', '万向节', '指数与对数', '角速度', '摆动–扭转'],
};
const PAGE_ORDER = [
  'converter',
  'view3d',
  'gimbal',
  'vectors',
  'between',
  'rodrigues',
  'matrixcheck',
  'transform',
  'rotvecinterp',
  'quatcalc',
  'interpolation',
  'explog',
  'angvel',
  'swingtwist',
  'bvh',
  'code',
];
const CONTENTS = { en: 'Contents', zh: '目录' };
const langKey = (lang) => (lang === 'zh' ? '&lang=zh' : '');

async function open(fragment, width = 1400, height = 900) {
  const page = await site.open(fragment);
  await page.setViewportSize({ width, height });
  return page;
}
const top = (page, id) => page.evaluate((x) => document.getElementById(x).getBoundingClientRect().top, id);
const linkParams = (page) => page.evaluate(() => [...new URLSearchParams(location.hash.slice(1))]);
// The name of the section whose link is marked as the one in view.
const marked = (page) =>
  page.evaluate(() => [...document.querySelectorAll('#toc a[aria-current="location"]')].map((a) => a.dataset.section));
const waitMarked = (page, name) =>
  page.waitForFunction(
    (n) => [...document.querySelectorAll('#toc a[aria-current="location"]')].map((a) => a.dataset.section).join() === n,
    name,
  );
const focusedIn = (page) => page.evaluate(() => document.activeElement.closest('section, nav')?.id || document.activeElement.tagName);

describe.each(['en', 'zh'])('in %s', (lang) => {
  test('the table lists the lecture’s topics in its order, and the page has the Euler angles first, then the same order', async () => {
    const page = await open(`#euler=ZYX:72,45,60${langKey(lang)}`);
    const topics = await page.$$eval('#toc .toc-topic-link', (as) => as.map((a) => [a.textContent, a.dataset.section]));
    expect(topics).toEqual(TOPICS[lang].map((title, i) => [title, TARGETS[i]]));
    expect(await page.$$eval('#toc .toc-widget-link', (as) => as.map((a) => a.textContent))).toEqual(SUBSECTIONS[lang]);
    expect(await page.$$eval('#app > section', (s) => s.map((x) => x.id))).toEqual(PAGE_ORDER);
    // The side bar shows, the menu's button does not; at the top the converter is in view.
    expect(await page.isVisible('#toc .toc-topics')).toBe(true);
    expect(await page.isVisible('#toc .toc-toggle')).toBe(false);
    expect(await page.getAttribute('#toc', 'aria-label')).toBe(lang === 'zh' ? '目录' : 'Table of contents');
    expect(await marked(page)).toEqual(['converter']);
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });

  test('a click on an entry goes to its section, marks it, and writes it into the link beside the state', async () => {
    const page = await open(`#euler=ZYX:10,20,30&between.a=0,0,1${langKey(lang)}`);
    await page.getByRole('link', { name: TOPICS[lang][7], exact: true }).click();
    expect(Math.abs(await top(page, 'quatcalc'))).toBeLessThan(5);
    const params = await linkParams(page);
    expect(params[0]).toEqual(['section', 'quatcalc']);
    expect(params).toEqual(
      expect.arrayContaining([['euler', 'ZYX:10,20,30'], ['between.a', '0,0,1'], ...(lang === 'zh' ? [['lang', 'zh']] : [])]),
    );
    await waitMarked(page, 'quatcalc');
    // The keyboard goes on from the section's heading.
    expect(await focusedIn(page)).toBe('quatcalc');
    // Scrolling by hand moves the mark; the link keeps the section last chosen.
    await page.evaluate(() => document.getElementById('rodrigues').scrollIntoView());
    await waitMarked(page, 'rodrigues');
    expect((await linkParams(page))[0]).toEqual(['section', 'quatcalc']);
    // A section of a topic with several: its own entry is marked.
    await page.getByRole('link', { name: SUBSECTIONS[lang][4], exact: true }).click();
    expect(Math.abs(await top(page, 'angvel'))).toBeLessThan(5);
    await waitMarked(page, 'angvel');
    expect(await page.$eval('#toc a.toc-in-topic', (a) => a.dataset.section)).toBe('explog');
    // An entry's href is the page's link to that section, state included
    // (to open it in another tab, or copy it).
    await page.hover('#toc .toc-title');
    const href = await page.getByRole('link', { name: 'BVH', exact: true }).getAttribute('href');
    expect(new URLSearchParams(href.slice(1)).get('section')).toBe('bvh');
    expect(new URLSearchParams(href.slice(1)).get('euler')).toBe('ZYX:10,20,30');
    expect(site.errors).toEqual([]);
    await page.close();
  });

  test('a link with a section and a state opens at that section with both', async () => {
    const page = await open(`#section=interpolation&euler=ZYX:10,20,30&interpolation.t=0.25${langKey(lang)}`);
    await page.waitForFunction(() => Math.abs(document.getElementById('interpolation').getBoundingClientRect().top) < 5);
    expect(await page.evaluate(() => window.rotlabWidgets.converter.getState())).toContainEqual(['euler', 'ZYX:10,20,30']);
    expect(await page.evaluate(() => window.rotlabWidgets.interpolation.getState())).toContainEqual(['t', '0.25']);
    expect(await page.textContent('.link-note')).toBe('');
    await waitMarked(page, 'interpolation');
    expect((await linkParams(page))[0]).toEqual(['section', 'interpolation']);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe(lang === 'zh' ? 'zh-CN' : 'en');

    // The same, from the address bar: an alias names its widget's section;
    // a widget's name alone (the older anchor) is written back as section=.
    const follow = async (fragment, id) => {
      await page.evaluate((f) => (location.hash = f), fragment);
      await page.waitForFunction((x) => Math.abs(document.getElementById(x).getBoundingClientRect().top) < 5, id);
      expect((await linkParams(page))[0]).toEqual(['section', id]);
    };
    await follow(`#section=slerp${langKey(lang)}`, 'interpolation');
    await follow(`#euler=ZYX:72,45,60&between${langKey(lang)}`, 'between');

    // A section nobody has is named, and the page stays where it is.
    await page.evaluate(() => scrollTo(0, 0));
    await page.evaluate((f) => (location.hash = f), `#section=nowhere&euler=ZYX:72,45,60${langKey(lang)}`);
    const note = lang === 'zh' ? 'section：“nowhere” 不是本页的章节' : 'section: "nowhere" is not a section of the page';
    await page.waitForFunction((x) => document.querySelector('.link-note').textContent.includes(x), note);
    expect(await page.evaluate(() => scrollY)).toBe(0);
    expect((await linkParams(page)).map(([k]) => k)).not.toContain('section');
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });

  test('at 400 px the menu opens and closes by keyboard, and an entry chosen by keyboard goes to its section', async () => {
    const page = await open(`#euler=ZYX:72,45,60${langKey(lang)}`, 400, 800);
    const toggle = page.locator('#toc .toc-toggle');
    const panel = page.locator('#toc-panel');
    // Its name is the word alone (the ☰ is not read out).
    expect(await page.getByRole('button', { name: CONTENTS[lang], exact: true }).getAttribute('aria-controls')).toBe('toc-panel');
    expect(await toggle.getAttribute('aria-expanded')).toBe('false');
    expect(await toggle.getAttribute('aria-controls')).toBe('toc-panel');
    expect(await panel.isVisible()).toBe(false);

    await toggle.focus();
    await page.keyboard.press('Enter');
    expect(await toggle.getAttribute('aria-expanded')).toBe('true');
    expect(await panel.isVisible()).toBe(true);
    // The focus goes to the entry of the section in view.
    expect(await page.evaluate(() => document.activeElement.dataset.section)).toBe('converter');
    await page.keyboard.press('Escape');
    expect(await toggle.getAttribute('aria-expanded')).toBe('false');
    expect(await panel.isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement.classList.contains('toc-toggle'))).toBe(true);

    await page.keyboard.press('Space');
    expect(await panel.isVisible()).toBe(true);
    // Converter → 3D view → Gimbal → topic 7.
    for (let i = 0; i < 3; i++) await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement.dataset.section)).toBe('rotvecinterp');
    await page.keyboard.press('Enter');
    expect(await panel.isVisible()).toBe(false);
    expect(await toggle.getAttribute('aria-expanded')).toBe('false');
    // The section's heading sits just below the sticky bar, which says where we are.
    const barBottom = await page.evaluate(() => document.querySelector('#toc').getBoundingClientRect().bottom);
    const sectionTop = await top(page, 'rotvecinterp');
    expect(sectionTop).toBeGreaterThanOrEqual(barBottom - 1);
    expect(sectionTop).toBeLessThan(barBottom + 20);
    expect((await linkParams(page))[0]).toEqual(['section', 'rotvecinterp']);
    expect(await focusedIn(page)).toBe('rotvecinterp');
    await waitMarked(page, 'rotvecinterp');
    expect(await page.textContent('#toc .toc-current')).toBe(TOPICS[lang][6]);

    // The focus leaving the open menu closes it; so does a click elsewhere.
    await toggle.click();
    expect(await panel.isVisible()).toBe(true);
    await page.locator('#toc a').last().focus();
    await page.keyboard.press('Tab');
    expect(await panel.isVisible()).toBe(false);
    expect(await page.evaluate(() => document.getElementById('toc').contains(document.activeElement))).toBe(false);
    await toggle.click();
    await page.mouse.click(200, 700);
    expect(await panel.isVisible()).toBe(false);
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

test('a jump holds its section at the top while the sections above it grow, as widgets that mount late do', async () => {
  const page = await open('#euler=ZYX:72,45,60');
  // No help from the browser's scroll anchoring; the sections exist, their
  // widgets are taken out (kept to put back) and hold a place of 300 px.
  await page.evaluate(() => {
    for (const el of [document.documentElement, document.body]) el.style.overflowAnchor = 'none';
    window.kept = [...document.querySelectorAll('#app > section')].map((s) => {
      const body = s.querySelector('.section-body');
      const f = document.createDocumentFragment();
      f.append(...body.childNodes);
      body.style.minHeight = '300px';
      return [body, f];
    });
  });
  await page.getByRole('link', { name: 'Swing–twist', exact: true }).click();
  expect(Math.abs(await top(page, 'swingtwist'))).toBeLessThan(5);
  // The 13 sections above it get their widgets back in three steps.
  const grown = await page.evaluate(async () => {
    const tops = [];
    const frame = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const above = window.kept.slice(
      0,
      window.kept.findIndex(([body]) => body.closest('section').id === 'swingtwist'),
    );
    for (const step of [above.slice(0, 5), above.slice(5, 10), above.slice(10)]) {
      for (const [body, f] of step) {
        body.append(f);
        body.style.minHeight = '';
      }
      await frame();
      tops.push(Math.abs(Math.round(document.getElementById('swingtwist').getBoundingClientRect().top)));
    }
    return { above: above.length, tops, height: document.documentElement.scrollHeight };
  });
  expect(grown.above).toBe(13);
  expect(grown.height).toBeGreaterThan(8000);
  expect(grown.tops).toEqual([0, 0, 0]);
  expect(site.errors).toEqual([]);
  await page.close();
});

test('looks: 1400 px and 400 px (menu closed and open), light and dark, English and Chinese', async () => {
  for (const lang of ['en', 'zh']) {
    const page = await open(`#section=quatcalc${langKey(lang)}`);
    for (const theme of ['light', 'dark']) {
      await page.evaluate((x) => (document.documentElement.dataset.theme = x), theme);
      await page.setViewportSize({ width: 1400, height: 900 });
      await page.getByRole('link', { name: TOPICS[lang][7], exact: true }).click();
      await screenshot(page, `toc-1400-${theme}-${lang}`);
      await page.setViewportSize({ width: 400, height: 800 });
      await page.evaluate(() => document.getElementById('quatcalc').scrollIntoView());
      await waitMarked(page, 'quatcalc');
      await screenshot(page, `toc-400-${theme}-${lang}-closed`);
      await page.locator('#toc .toc-toggle').click();
      expect(await page.isVisible('#toc-panel')).toBe(true);
      await screenshot(page, `toc-400-${theme}-${lang}-open`);
      await page.keyboard.press('Escape');
    }
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    await page.close();
  }
  expect(site.errors).toEqual([]);
});
