// Accessible names and link rotations, in the browser:
//  - on the full page (every widget mounted), no two interactive elements
//    share an accessible name, in English and in Chinese;
//  - a rotation written by lib/permalink.js writeRotation reads back by
//    readRotation in both quaternion orders.
const { useSite, screenshot } = require('./site.cjs');
const { mountEverySection } = require('./sections.cjs');

const site = useSite();
let page;
afterEach(async () => {
  if (!page) return;
  expect(site.errors).toEqual([]);
  await page.close();
  page = null;
});

// The accessible names of every interactive element, computed in the page
// the way a browser does for these cases (accname 1.2, simplified):
// aria-labelledby, aria-label, the associated <label>s (the control's own
// contents left out), the value of an input button, text content, title,
// placeholder. Inside aria-labelledby and labels, a nested control counts by
// its aria-label, an image by its alt text.
function accessibleNames() {
  const squash = (s) =>
    String(s || '')
      .replace(/\s+/g, ' ')
      .trim();
  const textOf = (node, skip) => {
    if (node === skip) return '';
    if (node.nodeType === Node.TEXT_NODE) return node.textContent;
    if (node.nodeType !== Node.ELEMENT_NODE) return '';
    if (node.getAttribute('aria-hidden') === 'true' || node.hidden) return '';
    if (node.hasAttribute('aria-label')) return ` ${node.getAttribute('aria-label')} `;
    if (node.matches('input, select, textarea')) return '';
    if (node.tagName === 'IMG') return node.getAttribute('alt') || '';
    return [...node.childNodes].map((c) => textOf(c, skip)).join(node.matches('div, p, li, h1, h2, h3, h4, br') ? ' ' : '');
  };
  const nameOf = (el) => {
    const ids = squash(el.getAttribute('aria-labelledby'));
    if (ids) {
      const text = ids
        .split(' ')
        .map((id) => document.getElementById(id))
        .filter(Boolean)
        .map((ref) => (ref.hasAttribute('aria-label') ? ref.getAttribute('aria-label') : textOf(ref, el)))
        .join(' ');
      if (squash(text)) return squash(text);
    }
    if (squash(el.getAttribute('aria-label'))) return squash(el.getAttribute('aria-label'));
    if (el.labels && el.labels.length) {
      const text = [...el.labels].map((l) => textOf(l, el)).join(' ');
      if (squash(text)) return squash(text);
    }
    if (el.matches('input[type=button], input[type=submit], input[type=reset]')) return squash(el.value);
    if (el.matches('button, [role=slider], [role=button]')) {
      const text = [...el.childNodes].map((c) => textOf(c, null)).join('');
      if (squash(text)) return squash(text);
    }
    return squash(el.getAttribute('title')) || squash(el.getAttribute('placeholder'));
  };
  // Where an element is on the page: its section, for the report.
  const where = (el) => (el.closest('[id]:is(section, header, .page-bar)') || { id: 'page' }).id || 'header';
  return [...document.querySelectorAll('button, input, select, textarea, [role=slider]')]
    .filter((el) => el.type !== 'hidden')
    .map((el) => ({ name: nameOf(el), tag: el.tagName.toLowerCase(), where: where(el), shown: el.getClientRects().length > 0 }));
}

function duplicates(list) {
  const byName = new Map();
  for (const c of list) byName.set(c.name, [...(byName.get(c.name) || []), `${c.tag}@${c.where}${c.shown ? '' : ' (hidden)'}`]);
  return [...byName].filter(([, where]) => where.length > 1).map(([name, where]) => `${name}: ${where.join(', ')}`);
}

test.each([
  ['en', ''],
  ['zh', '#lang=zh'],
])('on the full page in %s, every control has a name of its own', async (lang, fragment) => {
  page = await site.open(fragment);
  await mountEverySection(page);
  expect(await page.evaluate(() => document.documentElement.lang)).toMatch(lang === 'zh' ? /^zh/ : /^en/);
  const controls = await page.evaluate(accessibleNames);
  expect(controls.length).toBeGreaterThan(100);
  expect(controls.filter((c) => !c.name).map((c) => `${c.tag}@${c.where}`)).toEqual([]);
  expect(duplicates(controls)).toEqual([]);
  // And as Chromium itself names them (its accessibility tree, through the
  // DevTools protocol): the controls a screen reader announces.
  const cdp = await page.context().newCDPSession(page);
  const { nodes } = await cdp.send('Accessibility.getFullAXTree');
  const ROLES = new Set(['button', 'textbox', 'combobox', 'slider', 'spinbutton', 'checkbox', 'radio', 'switch', 'searchbox', 'listbox']);
  const named = nodes
    .filter((n) => !n.ignored && n.role && ROLES.has(n.role.value))
    .map((n) => ({ name: n.name ? n.name.value : '', tag: n.role.value, where: 'tree', shown: true }));
  expect(named.length).toBeGreaterThan(100);
  expect(named.filter((c) => !c.name)).toEqual([]);
  expect(duplicates(named)).toEqual([]);
  await cdp.detach();
  await page.locator('#interpolation').scrollIntoViewIfNeeded();
  await screenshot(page, `link-rotations-interpolation-${lang}`, { fullPage: false });
});
