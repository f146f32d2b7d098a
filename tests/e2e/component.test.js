// <rotlab-widget>: one widget in any page, from rotlab.js. Several on one page
// keep their own state and language; attributes are data, never markup.
const { useSite, screenshot } = require('./site.cjs');
const { installTrap, openHtml, coursePage, widgetsSettled, escapeAttr, PAYLOADS } = require('./hosts.cjs');

const site = useSite();
let widgets; // [{name, aliases, keys}] as the site has them

beforeAll(async () => {
  await installTrap(site.browser.context);
  const page = await site.open('embed.html#widget=converter');
  widgets = await page.evaluate(() => window.rotlabWidgetList);
  await page.close();
});

const open = async (name, html) => {
  const r = await openHtml(site.browser.context, `${site.url}${name}.html`, html);
  return r;
};
const shadowText = (page, sel) => page.$eval(sel, (e) => e.shadowRoot.textContent);
const stateOf = (page, sel) => page.$eval(sel, (e) => e.getState());

test('import { loadRotLab } stays light: the widgets load only with the first element', async () => {
  const { page, errors } = await open('light', coursePage(''));
  const requests = [];
  page.on('request', (r) => requests.push(new URL(r.url()).pathname));
  await page.waitForFunction(() => customElements.get('rotlab-widget'));
  const q = await page.evaluate(async () => {
    const mod = await import(new URL('rotlab.js', location.href).href);
    const rl = await mod.loadRotLab();
    return rl.quatFromAxisAngle([0, 0, 1], Math.PI / 2);
  });
  expect(q.z).toBeCloseTo(Math.SQRT1_2, 15);
  expect(requests.filter((p) => /component\.js|chunk-/.test(p))).toEqual([]);
  await page.evaluate(() => document.body.append(Object.assign(document.createElement('rotlab-widget'), { id: 'late' })));
  await page.$eval('#late', (e) => e.setAttribute('name', 'converter'));
  await widgetsSettled(page, 1);
  expect(requests.some((p) => p.endsWith('/component.js'))).toBe(true);
  expect(errors).toEqual([]);
  await page.close();
});

test('two elements on one page keep their own state, language and order', async () => {
  const { page, errors } = await open(
    'two',
    coursePage(
      '<rotlab-widget id="a" name="converter" euler="ZYX:72,45,30" lang="zh"></rotlab-widget>' +
        '<rotlab-widget id="b" name="converter" quat="0,0,0,1" order="xyzw"></rotlab-widget>' +
        '<rotlab-widget id="g" name="gimbal" euler="XYZ:0,90,0"></rotlab-widget>',
    ),
  );
  await widgetsSettled(page, 3);
  expect(await stateOf(page, '#a')).toContainEqual(['euler', 'ZYX:72,45,30']);
  // b: x,y,z,w = 0,0,0,1 is the identity.
  expect(
    await page.$eval(
      '#b',
      (e) => e.shadowRoot.querySelector('select[aria-label]') && [...e.shadowRoot.querySelectorAll('select')].map((s) => s.value),
    ),
  ).toContain('xyzw');
  expect(await shadowText(page, '#a')).toMatch(/旋转矩阵/);
  expect(await shadowText(page, '#b')).toMatch(/Rotation matrix/);
  expect(await page.$eval('#g', (e) => e.shadowRoot.querySelector('.widget.gimbal').dataset.lock)).toBe('locked');
  // Typing into one changes that one only, and it says so with an event.
  await page.evaluate(() => {
    window.events = [];
    for (const id of ['a', 'b']) document.getElementById(id).addEventListener('rotlab-state', () => window.events.push(id));
  });
  const before = await stateOf(page, '#b');
  const first = page.locator('#a input[type="text"]').first();
  await first.fill('2');
  expect(await stateOf(page, '#b')).toEqual(before);
  expect(await page.evaluate(() => [...new Set(window.events)])).toEqual(['a']);
  expect(await stateOf(page, '#a')).not.toContainEqual(['euler', 'ZYX:72,45,30']);
  // No id twice in the document or in any shadow root.
  const ids = await page.evaluate(() => {
    const all = [
      ...document.querySelectorAll('[id]'),
      ...[...document.querySelectorAll('rotlab-widget')].flatMap((e) => [...e.shadowRoot.querySelectorAll('[id]')]),
    ];
    return all.map((e) => e.id);
  });
  expect(new Set(ids).size).toBe(ids.length);
  await screenshot(page, 'component-two', { fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('changing lang keeps what the user typed; changing a state attribute sets it', async () => {
  const { page, errors } = await open('change', coursePage('<rotlab-widget id="c" name="converter" euler="XYZ:10,20,30"></rotlab-widget>'));
  await widgetsSettled(page, 1);
  const field = page.locator('#c input[type="text"]').first();
  await field.fill('2');
  const typed = await stateOf(page, '#c');
  expect(typed).toContainEqual(['matrix', expect.stringMatching(/^2,/)]);
  await page.$eval('#c', (e) => e.setAttribute('lang', 'zh'));
  await page.waitForFunction(() => /旋转矩阵/.test(document.getElementById('c').shadowRoot.textContent));
  expect(await stateOf(page, '#c')).toEqual(typed);
  await page.$eval('#c', (e) => e.setAttribute('euler', 'ZYX:72,45,30'));
  await page.waitForFunction(() => JSON.stringify(document.getElementById('c').getState()).includes('ZYX:72,45,30'));
  expect(await shadowText(page, '#c')).toMatch(/旋转矩阵/);
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  expect(errors).toEqual([]);
  await page.close();
});

test('every widget works as an element, and an unknown name says which names exist', async () => {
  const tags = widgets.map((w) => `<h2>${w.name}</h2><rotlab-widget name="${w.name}"></rotlab-widget>`).join('');
  const { page, errors } = await open(
    'every',
    coursePage(`${tags}<rotlab-widget id="nope" name="nope"></rotlab-widget><rotlab-widget id="none"></rotlab-widget>`),
  );
  await widgetsSettled(page, widgets.length + 2);
  for (const w of widgets)
    expect(await page.$eval(`rotlab-widget[name="${w.name}"]`, (e) => [e.dataset.state, !!e.shadowRoot.querySelector('.widget')])).toEqual([
      'ready',
      true,
    ]);
  expect(await shadowText(page, '#nope')).toMatch(/no widget named "nope"\. Use one of: converter, /);
  expect(await shadowText(page, '#none')).toMatch(/Set name= to one of: converter, /);
  expect(
    await page.evaluate(
      () => document.body.innerText + [...document.querySelectorAll('rotlab-widget')].map((e) => e.shadowRoot.textContent).join(''),
    ),
  ).not.toMatch(/NaN|Infinity/);
  await screenshot(page, 'component-every', { fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('theme="dark" and the page around it', async () => {
  const { page, errors } = await open(
    'theme',
    coursePage(
      '<p>Light page text.</p><rotlab-widget id="d" name="between" theme="dark" lang="zh"></rotlab-widget><rotlab-widget id="l" name="between"></rotlab-widget>',
    ),
  );
  await widgetsSettled(page, 2);
  const bg = (id) => page.$eval(id, (e) => getComputedStyle(e.shadowRoot.querySelector('.widget')).backgroundColor);
  expect(await bg('#d')).not.toBe(await bg('#l'));
  await screenshot(page, 'component-theme', { fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('hostile attributes are data: nothing runs, the widget says what it ignored', async () => {
  const attrs = PAYLOADS.map(
    (p, i) =>
      `<rotlab-widget class="bad" name="converter" euler="${escapeAttr(p)}" x${i}="${escapeAttr(p)}" lang="${escapeAttr(p)}"></rotlab-widget>`,
  );
  const names = PAYLOADS.slice(0, 6).map((p) => `<rotlab-widget class="badname" name="${escapeAttr(p)}"></rotlab-widget>`);
  const { page, errors } = await open('hostile', coursePage(attrs.join('') + names.join('')));
  await widgetsSettled(page, attrs.length + names.length);
  const report = await page.evaluate(() => {
    const els = [...document.querySelectorAll('rotlab-widget')];
    return {
      pwned: window.__pwnedHits,
      markup: els.reduce((n, e) => n + e.shadowRoot.querySelectorAll('img, script, [onload], [onerror]').length, 0),
      notes: [...document.querySelectorAll('rotlab-widget.bad')].map((e) => e.shadowRoot.querySelector('.link-note').textContent),
      names: [...document.querySelectorAll('rotlab-widget.badname')].map((e) => e.shadowRoot.textContent),
      text: els.map((e) => e.shadowRoot.textContent).join(''),
    };
  });
  expect(report.pwned).toBe(0);
  expect(report.markup).toBe(0);
  for (const n of report.notes) expect(n).toMatch(/^Ignored attributes: .*euler.*x\d+ \(not a setting of this widget\)/);
  for (const n of report.names) expect(n).toMatch(/There is no widget named/);
  expect(report.text).not.toMatch(/NaN|Infinity/);
  // Messages stay short even for a 20,000-character value.
  expect(Math.max(...report.notes.map((n) => n.length))).toBeLessThan(1500);
  // Setting hostile attributes later changes nothing either.
  await page.$eval('rotlab-widget.bad', (e) => {
    e.setAttribute('euler', '<img src=x onerror="window.__pwned=1">');
    e.setAttribute('name', '"><script>window.__pwned=1</script>');
  });
  await page.waitForFunction(() => /There is no widget named/.test(document.querySelector('rotlab-widget.bad').shadowRoot.textContent));
  expect(await page.evaluate(() => window.__pwnedHits)).toBe(0);
  await screenshot(page, 'component-hostile', { clip: { x: 0, y: 0, width: 1280, height: 900 } });
  expect(errors).toEqual([]);
  await page.close();
});
