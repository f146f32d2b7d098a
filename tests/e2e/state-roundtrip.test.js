// Every widget round-trips a NON-default value, in each of its hosts:
//   (a) the full page: index.html#<prefix>.<key>=<value> shows it, and the
//       link the page writes back (once settled) reopens the same in a fresh
//       page;
//   (b) an iframe: embed.html#widget=<name>&<key>=<value>, and the fragment
//       it writes back, in a fresh iframe;
//   (c) a web component: <rotlab-widget name key="value">, whose getState()
//       holds the key and reopens the same in a second element;
//   (d) lang=zh: the full page with every widget, and one widget in three
//       as an iframe, one in three as an element: it opens and shows the
//       same.
// "Shows" is read in the widget: named fields (English accessible names), and
// a signature of everything it displays (every field's value, the gimbal's
// lock, the numbers of the 3D view's caption) that must be the same after
// reopening and in Chinese.
// To stay fast on a loaded machine, each host is loaded once for all
// widgets: one full-page link holding every widget's value, one page of
// iframes, one course page of elements; the tests then check each widget.
const { useSite, screenshot } = require('./site.cjs');
const { openHtml, coursePage, widgetsSettled, escapeAttr } = require('./hosts.cjs');
const { SPECS, readWidget } = require('./state-roundtrip-specs.cjs');
const { mountEverySection } = require('./sections.cjs');

jest.setTimeout(300000);
const site = useSite();

const params = (h) => new URLSearchParams(h.replace(/^#/, ''));
// Link text as a person writes it: , : ; kept, anything else encoded.
const frag = (pairs) =>
  pairs.map(([k, v]) => `${k}=${encodeURIComponent(v).replace(/%2C/g, ',').replace(/%3A/g, ':').replace(/%3B/g, ';')}`).join('&');
// The page rewrites its fragment at most every 50 ms: the fragment once it
// has stopped changing (`where` is a page or a frame).
async function settledHash(where) {
  const hash = () => where.evaluate(() => location.hash);
  let last = await hash();
  for (let i = 0; i < 50; i++) {
    await new Promise((r) => setTimeout(r, 120));
    const now = await hash();
    if (now === last) return now;
    last = now;
  }
  return last;
}
const read = (where, spec, host = null) => where.evaluate(readWidget, { sel: spec.sel, host, labels: spec.fields.map(([l]) => l) });
const pageKey = (spec) => spec.pageKey || `${spec.name}.${spec.key}`;
// lang=zh: the full page for every widget, and one widget in three as an
// iframe, one in three as an element.
const zhInFrame = (i) => i % 3 === 1;
const zhInElement = (i) => i % 3 === 2;

// The named fields show the value (English only: the names are translated).
function expectShown(shown, spec, where) {
  expect({ where, found: shown.found }).toEqual({ where, found: true });
  const got = spec.fields.map(([label]) => [label, shown.fields[label]]);
  expect({ where, fields: got }).toEqual({ where, fields: spec.fields });
  if (spec.extra) spec.extra(shown, where);
}

const got = { page: {}, embed: {}, component: {} };

// (a) One link with every widget's value (view3d, gimbal and converter share
// the converter's euler key), the link it writes, and the same in Chinese.
async function loadPage() {
  const pairs = [];
  for (const s of SPECS) if (!pairs.some(([k]) => k === pageKey(s))) pairs.push([pageKey(s), s.value]);
  const url = `#${frag(pairs)}`;
  const first = await site.open(url);
  await mountEverySection(first);
  const firstErrors = site.errors;
  got.page.url = url;
  got.page.text = await first.evaluate(() => document.body.innerText);
  got.page.first = {};
  for (const s of SPECS) got.page.first[s.name] = await read(first, s);
  got.page.link = await settledHash(first);
  await screenshot(first, 'state-roundtrip-page', { fullPage: true });
  const again = await site.open(got.page.link);
  await mountEverySection(again);
  const againErrors = site.errors;
  got.page.again = {};
  for (const s of SPECS) got.page.again[s.name] = await read(again, s);
  const zh = await site.open(`${url}&lang=zh`);
  await mountEverySection(zh);
  got.page.zhLang = await zh.evaluate(() => document.documentElement.lang);
  got.page.zh = {};
  for (const s of SPECS) got.page.zh[s.name] = await read(zh, s);
  got.page.errors = [...firstErrors, ...againErrors, ...site.errors];
  for (const p of [first, again, zh]) await p.close();
}

// A page of iframes (same origin, the site's CSP), each ready.
async function frames(name, srcs) {
  const html =
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>iframes</title></head><body>` +
    srcs.map((src, i) => `<iframe id="f${i}" src="${escapeAttr(src)}" width="900" height="600"></iframe>`).join('') +
    `</body></html>`;
  const { page, errors } = await openHtml(site.browser.context, `${site.url}${name}.html`, html);
  const list = [];
  for (let i = 0; i < srcs.length; i++) {
    const frame = await (await page.$(`#f${i}`)).contentFrame();
    await frame.waitForSelector('body[data-ready="true"]', { state: 'attached', timeout: 120000 });
    list.push(frame);
  }
  return { page, errors, frames: list };
}

// (b) Every widget (and the alias slerp) in an iframe, one in three in
// Chinese too; then every fragment they wrote, in fresh iframes.
async function loadEmbed() {
  const cases = [];
  SPECS.forEach((s, i) => {
    for (const as of [s.name, ...(s.aliases || [])]) cases.push({ spec: s, as, lang: 'en' });
    if (zhInFrame(i)) cases.push({ spec: s, as: s.name, lang: 'zh' });
  });
  for (const c of cases)
    c.src = `embed.html#${frag([['widget', c.as], [c.spec.key, c.spec.value], ...(c.lang === 'zh' ? [['lang', 'zh']] : [])])}`;
  const first = await frames(
    'rt-frames',
    cases.map((c) => c.src),
  );
  for (let i = 0; i < cases.length; i++) {
    cases[i].text = await first.frames[i].evaluate(() => document.body.innerText);
    cases[i].docLang = await first.frames[i].evaluate(() => document.documentElement.lang);
    cases[i].first = await read(first.frames[i], cases[i].spec);
  }
  for (let i = 0; i < cases.length; i++) cases[i].link = await settledHash(first.frames[i]);
  await screenshot(first.page, 'state-roundtrip-frames', { fullPage: true });
  // A fragment written back exactly as it was opened has been opened
  // already: only the others load again.
  const changed = cases.filter((c) => `embed.html${c.link}` !== c.src);
  for (const c of cases) c.again = c.first;
  got.embed.errors = [...first.errors];
  if (changed.length) {
    const again = await frames(
      'rt-frames-again',
      changed.map((c) => `embed.html${c.link}`),
    );
    for (let i = 0; i < changed.length; i++) changed[i].again = await read(again.frames[i], changed[i].spec);
    got.embed.errors.push(...again.errors);
    await again.page.close();
  }
  got.embed.cases = cases;
  got.embed.reopened = changed.map((c) => c.link);
  await first.page.close();
}

// (c) Every widget as an element, in English and in Chinese (and the alias);
// then a second element from each English one's getState().
async function loadComponents() {
  const el = (id, name, s, extra = '') =>
    `<rotlab-widget id="${id}" name="${name}" ${s.key}="${escapeAttr(s.value)}"${extra}></rotlab-widget>`;
  const html = SPECS.map(
    (s, i) =>
      el(`en-${s.name}`, s.name, s) +
      (zhInElement(i) ? el(`zh-${s.name}`, s.name, s, ' lang="zh"') : '') +
      (s.aliases || []).map((a) => el(`alias-${s.name}`, a, s)).join(''),
  ).join('');
  const { page, errors } = await openHtml(site.browser.context, `${site.url}rt-components.html`, coursePage(html));
  const count = await page.$$eval('rotlab-widget', (e) => e.length);
  await widgetsSettled(page, count);
  for (const [i, s] of SPECS.entries()) {
    const r = { zhToo: zhInElement(i) };
    r.attrs = `${s.key}="${s.value}"`;
    r.readyState = await page.$eval(`#en-${s.name}`, (e) => e.dataset.state);
    r.text = await page.$eval(`#en-${s.name}`, (e) => e.shadowRoot.textContent);
    r.first = await read(page, s, `#en-${s.name}`);
    r.state = await page.$eval(`#en-${s.name}`, (e) => e.getState());
    if (r.zhToo) {
      r.zh = await read(page, s, `#zh-${s.name}`);
      r.zhText = await page.$eval(`#zh-${s.name}`, (e) => e.shadowRoot.textContent);
      r.zhState = await page.$eval(`#zh-${s.name}`, (e) => e.getState());
    }
    if (s.aliases) r.alias = await read(page, s, `#alias-${s.name}`);
    got.component[s.name] = r;
  }
  // Reopen each from its state, attributes set one by one (as data).
  await page.evaluate(
    (list) => {
      for (const [name, state] of list) {
        const e = document.createElement('rotlab-widget');
        e.id = `again-${name}`;
        for (const [k, v] of state) e.setAttribute(k, v);
        e.setAttribute('name', name);
        document.body.append(e);
      }
    },
    SPECS.map((s) => [s.name, got.component[s.name].state]),
  );
  await widgetsSettled(page, count + SPECS.length);
  for (const s of SPECS) got.component[s.name].again = await read(page, s, `#again-${s.name}`);
  await screenshot(page, 'state-roundtrip-components', { fullPage: true });
  got.component.errors = errors;
  await page.close();
}

beforeAll(async () => {
  for (const f of [loadPage, loadEmbed, loadComponents]) {
    const t0 = Date.now();
    await f();
    if (process.env.ROUNDTRIP_TIMING) console.log(`${f.name}: ${Date.now() - t0} ms`);
  }
  if (process.env.ROUNDTRIP_TIMING) {
    console.log(`page link ${got.page.url} -> ${got.page.link}`);
    console.log(`iframes reopened: ${got.embed.reopened.join(' ')}`);
  }
});

test('no console errors in any host', () => {
  expect({ page: got.page.errors, embed: got.embed.errors, component: got.component.errors }).toEqual({
    page: [],
    embed: [],
    component: [],
  });
});

describe.each(SPECS.map((s, i) => [s.name, s, i]))('%s round-trips a non-default value', (name, spec, index) => {
  test(`(a) full page: #${pageKey(spec)}=${spec.value}, its link reopened, and lang=zh`, () => {
    const { url, link } = got.page;
    expectShown(got.page.first[name], spec, `index.html${url}`);
    expect(got.page.text).not.toMatch(/Ignored/);
    expect({ link, value: params(link).get(pageKey(spec)) }).toEqual({ link, value: spec.value });
    expectShown(got.page.again[name], spec, `index.html${link}`);
    expect({ link, signature: got.page.again[name].signature }).toEqual({ link, signature: got.page.first[name].signature });
    expect(got.page.zhLang).toBe('zh-CN');
    expect({ zh: `index.html${url}&lang=zh`, signature: got.page.zh[name].signature }).toEqual({
      zh: `index.html${url}&lang=zh`,
      signature: got.page.first[name].signature,
    });
  });

  test(`(b) iframe: embed.html#widget=${name}&${spec.key}=${spec.value}, its fragment reopened${zhInFrame(index) ? ', lang=zh' : ''}`, () => {
    const cases = got.embed.cases.filter((c) => c.spec === spec);
    const en = cases.find((c) => c.as === name && c.lang === 'en');
    for (const c of cases) {
      expect({ src: c.src, found: c.first.found }).toEqual({ src: c.src, found: true });
      if (c.lang === 'en') {
        expectShown(c.first, spec, c.src);
        expect(c.text).not.toMatch(/Ignored/);
      } else {
        expect({ src: c.src, lang: c.docLang }).toEqual({ src: c.src, lang: 'zh-CN' });
        expect({ src: c.src, signature: c.first.signature }).toEqual({ src: c.src, signature: en.first.signature });
      }
      const p = params(c.link);
      const want = { link: c.link, widget: c.as, value: spec.value, lang: c.lang === 'zh' ? 'zh' : null };
      expect({ link: c.link, widget: p.get('widget'), value: p.get(spec.key), lang: p.get('lang') }).toEqual(want);
      expect({ reopened: `embed.html${c.link}`, signature: c.again.signature }).toEqual({
        reopened: `embed.html${c.link}`,
        signature: c.first.signature,
      });
    }
  });

  test(`(c) web component: <rotlab-widget name="${name}" ${spec.key}="${spec.value}">, getState()${zhInElement(index) ? ', lang="zh"' : ''}`, () => {
    const r = got.component[name];
    const where = `<rotlab-widget name="${name}" ${r.attrs}>`;
    expect({ where, state: r.readyState }).toEqual({ where, state: 'ready' });
    expectShown(r.first, spec, where);
    expect(r.text).not.toMatch(/Ignored/);
    expect({ where, state: r.state }).toEqual({ where, state: expect.arrayContaining([[spec.key, spec.value]]) });
    const again = `<rotlab-widget name="${name}" ${r.state.map(([k, v]) => `${k}="${v}"`).join(' ')}>`;
    expectShown(r.again, spec, again);
    expect({ again, signature: r.again.signature }).toEqual({ again, signature: r.first.signature });
    if (r.alias)
      expect({ alias: spec.aliases, signature: r.alias.signature }).toEqual({ alias: spec.aliases, signature: r.first.signature });
    if (!r.zhToo) return;
    expect(r.zhText).toMatch(/[\u4e00-\u9fff]/);
    expect({ zh: where, signature: r.zh.signature }).toEqual({ zh: where, signature: r.first.signature });
    expect({ zh: where, state: r.zhState }).toEqual({ zh: where, state: expect.arrayContaining([[spec.key, spec.value]]) });
  });
});
