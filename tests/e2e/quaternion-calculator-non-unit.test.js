// The quaternion calculator with a quaternion that is not of length 1:
// q v q* turns v and scales it by ‖q‖² (q1 = (1, 1, 0, 0), v = (0, 1, 0):
// q1 v q1* = (0, 0, 2)), while q v q⁻¹ only turns it, as q / ‖q‖ does
// ((0, 0, 1)). Each quaternion's card shows both, numbers from the core's
// products; the rows of "Products as rotations", which turn v as q / ‖q‖
// does, are labelled q v q⁻¹ then, and q v q* for unit quaternions; no
// sentence says that q v q* acts as q / ‖q‖. In English and Chinese.
const { loadRotLab } = require('../..');
const { useSite, screenshot } = require('./site.cjs');

const site = useSite();
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// "(x, y, z)" → numbers.
const numbers = (text) => text.replace(/[()]/g, '').split(',').map(Number);

// The rows of a card as [term, value] pairs.
const rows = (page, sel) =>
  page.$$eval(`${sel} .pair`, (els) => els.map((e) => [e.querySelector('dt').textContent, e.querySelector('dd').textContent]));

// q v r for r the conjugate or the inverse of q, from the core in Node.
function sandwich(q, v, r) {
  const out = rl.quatMultiply(rl.quatMultiply(q, { w: 0, x: v[0], y: v[1], z: v[2] }), r);
  return [out.x, out.y, out.z];
}

const TEXT = {
  en: {
    note: 'Its inverse is not its conjugate: q1 v q1* turns v and multiplies its length by ‖q1‖² = 2, while q1 v q1⁻¹ only turns it, as q1 / ‖q1‖ does.',
    rows: ['q1 v q1⁻¹ (v turned by q1)', 'q2 (q1 v q1⁻¹) q2⁻¹ (then by q2)', '(q2 q1) v (q2 q1)⁻¹', '(q1 q2) v (q1 q2)⁻¹ (q2 first)'],
    unitRows: ['q1 v q1* (v turned by q1)', 'q2 (q1 v q1*) q2* (then by q2)', '(q2 q1) v (q2 q1)*', '(q1 q2) v (q1 q2)* (q2 first)'],
    inverse:
      'q1 or q2 is not a unit quaternion, so these rows use q⁻¹: q v q⁻¹ turns v as q / ‖q‖ does, while q v q* would also scale it by ‖q‖².',
    cards: ['Products as rotations', 'q1 on its own'],
  },
  zh: {
    note: '它的逆不等于它的共轭：q1 v q1* 既转动 v，又把 v 的长度乘以 ‖q1‖² = 2；q1 v q1⁻¹ 只转动 v，作用和 q1 / ‖q1‖ 相同。',
    rows: ['q1 v q1⁻¹（v 被 q1 转动）', 'q2 (q1 v q1⁻¹) q2⁻¹（再被 q2 转动）', '(q2 q1) v (q2 q1)⁻¹', '(q1 q2) v (q1 q2)⁻¹（先 q2）'],
    unitRows: ['q1 v q1*（v 被 q1 转动）', 'q2 (q1 v q1*) q2*（再被 q2 转动）', '(q2 q1) v (q2 q1)*', '(q1 q2) v (q1 q2)*（先 q2）'],
    inverse: 'q1 或 q2 不是单位四元数，所以这几行用 q⁻¹：q v q⁻¹ 转动 v 的效果和 q / ‖q‖ 相同，而 q v q* 还会把 v 的长度乘以 ‖q‖²。',
    cards: ['乘积作为旋转', '单独看 q1'],
  },
};

const card = (title) => `.tool-quatcalc section.card:has(> h3:text-is("${title}"))`;

describe.each(['en', 'zh'])('%s', (lang) => {
  test('q1 = (1, 1, 0, 0), v = (0, 1, 0): q1 v q1* = (0, 0, 2) and q1 v q1⁻¹ = (0, 0, 1), each labelled as what it is', async () => {
    const page = await site.open(`embed.html#widget=quatcalc&q1=wxyz:1,1,0,0&v=0,1,0&lang=${lang}`);
    const said = TEXT[lang];
    const q1 = { w: 1, x: 1, y: 0, z: 0 };
    const star = sandwich(q1, [0, 1, 0], rl.quatConjugate(q1));
    const inverse = sandwich(q1, [0, 1, 0], rl.quatInverse(q1));
    [0, 0, 2].forEach((x, i) => expect(star[i]).toBeCloseTo(x, 14));
    [0, 0, 1].forEach((x, i) => expect(inverse[i]).toBeCloseTo(x, 14));

    const note = await page.textContent(`${card(said.cards[1])} .note`);
    expect(note).not.toMatch(/q v q\*\) it acts as|（q v q\*），它的作用和/);
    expect(note).toContain(said.note);
    const own = Object.fromEntries(await rows(page, card(said.cards[1])));
    expect(Object.keys(own)).toEqual(expect.arrayContaining(['q1 v q1*', 'q1 v q1⁻¹']));
    numbers(own['q1 v q1*']).forEach((x, i) => expect(x).toBeCloseTo(star[i], 6));
    numbers(own['q1 v q1⁻¹']).forEach((x, i) => expect(x).toBeCloseTo(inverse[i], 6));

    // The products' rows turn v as q / ‖q‖ does: q v q⁻¹, and say so.
    const products = await rows(page, card(said.cards[0]));
    expect(products.map(([term]) => term)).toEqual(said.rows);
    numbers(products[0][1]).forEach((x, i) => expect(x).toBeCloseTo(rl.rotateVector(q1, [0, 1, 0])[i], 6));
    numbers(products[0][1]).forEach((x, i) => expect(x).toBeCloseTo(inverse[i], 6));
    expect(await page.textContent(`${card(said.cards[0])} .comp-inverse`)).toBe(said.inverse);
    expect(await page.textContent(`${card(said.cards[0])} .verdict:not([role])`)).toBe('✓ q2 (q1 v q1⁻¹) q2⁻¹ = (q2 q1) v (q2 q1)⁻¹');
    await page.locator(card(said.cards[1])).scrollIntoViewIfNeeded();
    await screenshot(page, `quaternion-calculator-non-unit-${lang}`, { fullPage: true });

    // Unit quaternions: q⁻¹ = q*, the rows say q v q*, and both rows of a card agree.
    await page.getByLabel(lang === 'zh' ? '四元数 1 w' : 'Quaternion 1 w', { exact: true }).fill('sqrt(2)/2');
    await page.getByLabel(lang === 'zh' ? '四元数 1 x' : 'Quaternion 1 x', { exact: true }).fill('sqrt(2)/2');
    expect((await rows(page, card(said.cards[0]))).map(([term]) => term)).toEqual(said.unitRows);
    expect(await page.isHidden(`${card(said.cards[0])} .comp-inverse`)).toBe(true);
    const unit = Object.fromEntries(await rows(page, card(said.cards[1])));
    expect(unit['q1 v q1*']).toBe(unit['q1 v q1⁻¹']);
    numbers(unit['q1 v q1*']).forEach((x, i) => expect(x).toBeCloseTo([0, 0, 1][i], 6));
    expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
    expect(site.errors).toEqual([]);
    await page.close();
  });
});

test('screenshots: the non-unit case at 1400 px and 400 px, light and dark', async () => {
  for (const lang of ['en', 'zh']) {
    const page = await site.open(`embed.html#widget=quatcalc&q1=wxyz:1,1,0,0&v=0,1,0&lang=${lang}`);
    for (const theme of ['light', 'dark'])
      for (const width of [1400, 400]) {
        await page.evaluate((v) => (document.documentElement.dataset.theme = v), theme);
        await page.setViewportSize({ width, height: 1000 });
        await screenshot(page, `quaternion-calculator-non-unit-${lang}-${theme}-${width}`, { fullPage: true });
      }
    await page.close();
  }
  expect(site.errors).toEqual([]);
});
