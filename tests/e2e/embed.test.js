// embed.html: one widget, no page chrome, state from the fragment.
const { useSite, screenshot } = require('./site.cjs');

const site = useSite();

test.each(['converter', 'view3d', 'gimbal', 'interpolation', 'between', 'rodrigues', 'quatcalc', 'transform'])(
  'embed.html#widget=%s shows that widget alone',
  async (name) => {
    const page = await site.open(`embed.html#widget=${name}&euler=XYZ:0,90,0&deg`);
    expect(await page.$$('.widget')).not.toHaveLength(0);
    expect(await page.$$('.site-header, section.page-section')).toHaveLength(0);
    await screenshot(page, `embed-${name}`, { fullPage: true });
    expect(site.errors).toEqual([]);
    await page.close();
  },
);

test('the fragment sets the rotation: the gimbal locks, the converter shows the lecture example', async () => {
  const gimbal = await site.open('embed.html#widget=gimbal&euler=XYZ:0,90,0&deg');
  expect(await gimbal.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  await gimbal.close();
  const conv = await site.open('embed.html#widget=converter&euler=ZYX:72,45,60&deg');
  expect(Number(await conv.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(81.1131, 3);
  await conv.close();
});

test('an unknown or hostile widget name opens nothing and says which names exist', async () => {
  const page = await site.open('embed.html#widget=<img src=x onerror="window.__pwned=1">');
  expect(await page.textContent('#app')).toMatch(/one of: converter, view3d/);
  expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
  expect(await page.$$('img')).toHaveLength(0);
  await page.close();
});
