// The playground page: loads the core and mounts each widget when it comes
// near the viewport (or the link has its state). Each widget is its own
// module, loaded then, mountable on any element; this file only wires them: the
// page's settings (language, quaternion order, theme), the link that holds
// the state of every widget, and the Embed panel of each widget.
//
// The link: the converter's keys unprefixed (#euler=ZYX:72,45,60&deg), every
// other widget's keys prefixed with its name (&between.a=1,0,0), and the
// page's settings (&lang=zh&order=xyzw), and the section a link of the
// table of contents went to (#section=quatcalc&…, lib/toc.js). Read on load
// and on hashchange, rewritten on every change.
import { loadRotLab } from './rotlab.js';
import { h, uniqueId } from './lib/dom.js';
import { missing, registerZh, translator } from './lib/i18n.js';
import { WIDGETS } from './lib/widgets.js';
import { SECTION_KEY, mountToc, pageOrder } from './lib/toc.js';
import {
  HOST_KEYS,
  ROTATION_KEYS,
  failureText,
  findWidget,
  listText,
  mountWidget,
  pairsOf,
  readHostSettings,
  short,
  snippetBlocks,
  snippets,
  writePairs,
} from './lib/host.js';

registerZh({
  'RotLab — a playground for 3D rotations': 'RotLab —— 三维旋转演练场',
  'Type a rotation in any form and see every other form, what is singular, and how interpolation behaves.':
    '用任意一种形式输入旋转，查看它的其他所有表示、哪里出现奇异，以及各种插值的表现。',
  "All numbers come from RotLab's C++ core (GLM, double precision) compiled to WebAssembly. Angles in the API are radians.":
    '所有数值都来自 RotLab 的 C++ 内核（GLM，双精度），编译为 WebAssembly。API 中的角度都用弧度。',
  'Every widget with its embed code': '所有组件及其嵌入代码',
  'Loading the rotation core…': '正在加载旋转内核……',
  Language: '语言',
  'Page language': '页面语言',
  Quaternions: '四元数',
  'Page quaternion order': '页面的四元数分量顺序',
  'Switch light or dark': '切换浅色或深色',
  'Copy link': '复制链接',
  'Link copied: it reopens everything as it is now.': '链接已复制：打开它就能恢复现在的全部状态。',
  'Copy this link: {url}': '请复制这个链接：{url}',
  Embed: '嵌入',
  'Embed: {title}': '嵌入：{title}',
  'Put this widget, as it is now, into another page.': '把这个组件按现在的状态放进另一个网页。',
  'The iframe tells the page its height; embed-resize.js, included once, applies it. The attributes of <rotlab-widget> are the same keys as the link: see':
    'iframe 会把自己的高度告诉所在的网页，只需引入一次 embed-resize.js 就会自动调整高度。<rotlab-widget> 的属性和链接中的键相同，详见',
  'every widget with its embed code': '所有组件及其嵌入代码',
  'section: "{value}" is not a section of the page': 'section：“{value}” 不是本页的章节',
});

const CONVERTER = findWidget('converter') || WIDGETS[0];
const app = document.getElementById('app');
const bar = document.getElementById('page-bar');

// The page: its settings, the mounted widgets (handles of lib/host.js) and
// the link last written.
const page = { rl: null, lang: 'en', order: 'wxyz', handles: [], written: '', note: null, t: translator('en'), section: null, toc: null };
// The sections (name → {entry, el, body, handle, mounting}), in page order;
// each render is a new generation, and a widget whose module arrives for
// an older one is not mounted.
page.sections = new Map();
page.generation = 0;
page.followers = [];

function setupTheme() {
  const button = document.getElementById('theme');
  // Storage may be blocked (a sandboxed iframe): then the choice is not kept.
  const store = {
    get: () => {
      try {
        return localStorage.getItem('rotlab-theme');
      } catch {
        return null;
      }
    },
    set: (v) => {
      try {
        localStorage.setItem('rotlab-theme', v);
      } catch {
        /* not kept */
      }
    },
  };
  const saved = store.get();
  if (saved === 'dark' || saved === 'light') document.documentElement.dataset.theme = saved;
  button.addEventListener('click', () => {
    const dark = document.documentElement.dataset.theme
      ? document.documentElement.dataset.theme === 'dark'
      : matchMedia('(prefers-color-scheme: dark)').matches;
    document.documentElement.dataset.theme = dark ? 'light' : 'dark';
    store.set(document.documentElement.dataset.theme);
  });
}

// The page's own strings, in its language.
function translateChrome(t) {
  document.documentElement.lang = t.lang === 'zh' ? 'zh-CN' : 'en';
  document.title = t('RotLab — a playground for 3D rotations');
  const text = (id, en) => {
    const el = document.getElementById(id);
    if (el) el.textContent = t(en);
  };
  text('tagline', 'Type a rotation in any form and see every other form, what is singular, and how interpolation behaves.');
  text(
    'footer-text',
    "All numbers come from RotLab's C++ core (GLM, double precision) compiled to WebAssembly. Angles in the API are radians.",
  );
  text('embedding-link', 'Every widget with its embed code');
  text('loading', 'Loading the rotation core…');
  text('lang-label', 'Language');
  text('order-label', 'Quaternions');
  document.getElementById('lang').setAttribute('aria-label', t('Page language'));
  document.getElementById('order').setAttribute('aria-label', t('Page quaternion order'));
  document.getElementById('theme').setAttribute('aria-label', t('Switch light or dark'));
  document.getElementById('lang').value = t.lang;
  document.getElementById('order').value = page.order;
  if (page.toc) page.toc.translate(t);
}

// A link's keys by widget: unprefixed ones are the converter's, "name.key"
// another widget's (aliases work), lang and order the page's, section= (or
// a widget's name alone, #…&gimbal) the section to go to.
function splitLink(hash) {
  const per = new Map(WIDGETS.map((w) => [w.name, new URLSearchParams()]));
  const host = new URLSearchParams();
  const unknown = [];
  let anchor = null;
  let badSection = null;
  for (const [k, v] of pairsOf(hash)) {
    const dot = k.indexOf('.');
    if (HOST_KEYS.includes(k)) host.append(k, v);
    else if (k === SECTION_KEY) {
      if (findWidget(v)) anchor = findWidget(v).name;
      else badSection = v;
    } else if (v === '' && k !== CONVERTER.name && findWidget(k))
      anchor = findWidget(k).name; // #gimbal: go to that section
    else if (dot < 0) per.get(CONVERTER.name).append(k, v);
    else {
      const entry = findWidget(k.slice(0, dot));
      if (entry) per.get(entry.name).append(k.slice(dot + 1), v);
      else unknown.push(k);
    }
  }
  return { host, per, unknown, anchor, badSection };
}

// The link of the page as it is now, going to section `to`.
function currentLink(to = page.section) {
  const pairs = to ? [[SECTION_KEY, to]] : [];
  for (const handle of page.handles) {
    const prefix = handle.entry === CONVERTER ? '' : `${handle.entry.name}.`;
    for (const [k, v] of handle.state()) pairs.push([prefix + k, v]);
  }
  if (page.lang !== 'en') pairs.push(['lang', page.lang]);
  if (page.order !== 'wxyz') pairs.push(['order', page.order]);
  return pairs.length ? `#${writePairs(pairs)}` : '';
}

// Every change rewrites the link, at most every 50 ms (browsers throttle
// history.replaceState when called too often, e.g. while an animation plays).
let lastWrite = 0;
let pending = null;
function writeLinkNow() {
  pending = null;
  lastWrite = Date.now();
  const hash = currentLink();
  page.written = hash;
  history.replaceState(null, '', hash || location.pathname + location.search);
  for (const f of page.afterWrite) f();
}
page.afterWrite = [];
function linkChanged() {
  if (pending) return;
  const wait = lastWrite + 50 - Date.now();
  if (wait <= 0) writeLinkNow();
  else pending = setTimeout(writeLinkNow, wait);
}

function setupBar() {
  const copy = h('button', { type: 'button', class: 'copy-link' });
  const note = h('p', { class: 'link-note', role: 'status' });
  bar.replaceChildren(h('div', { class: 'link-bar' }, copy, note));
  page.note = note;
  page.copy = copy;
  copy.addEventListener('click', async () => {
    const t = page.t;
    try {
      await navigator.clipboard.writeText(location.href);
      note.textContent = t('Link copied: it reopens everything as it is now.');
    } catch {
      note.textContent = t('Copy this link: {url}', { url: location.href });
    }
  });
}

// The state a copy of `handle` elsewhere needs: its own, and for a widget
// that follows the converter, the converter's rotation.
function embedPairs(handle) {
  const own = handle.state();
  if (handle.entry === CONVERTER || typeof handle.mounted.show !== 'function') return own;
  const conv = page.handles.find((x) => x.entry === CONVERTER);
  const rotation = conv ? conv.state().filter(([k]) => ROTATION_KEYS.includes(k)) : [];
  return [...rotation, ...own];
}

// The Embed button of a section and its panel: the iframe and the
// <rotlab-widget> code for this widget as it is now, each with Copy.
function embedPanel(entry, body, t) {
  const title = t(entry.title);
  const id = uniqueId('embed');
  const button = h('button', {
    type: 'button',
    class: 'embed-toggle',
    'aria-expanded': 'false',
    'aria-controls': id,
    'aria-label': t('Embed: {title}', { title }),
    text: t('Embed'),
  });
  const panel = h('div', { class: 'embed-panel', id, hidden: true });
  const status = h('p', { class: 'embed-status', role: 'status' });
  const blocks = snippetBlocks(t, title, status);
  panel.append(
    h('p', { class: 'note', text: t('Put this widget, as it is now, into another page.') }),
    blocks.iframe,
    blocks.component,
    h(
      'p',
      { class: 'note' },
      t(
        'The iframe tells the page its height; embed-resize.js, included once, applies it. The attributes of <rotlab-widget> are the same keys as the link: see',
      ),
      ' ',
      h('a', { href: 'embedding.html', text: t('every widget with its embed code') }),
    ),
    status,
  );
  const fill = () => {
    if (panel.hidden) return;
    // Not mounted yet: the widget's preset, so no state (mounting fills again).
    const { handle } = page.sections.get(entry.name) || {};
    const base = new URL('./', location.href).href;
    const height = Math.ceil((body.getBoundingClientRect().height + 40) / 10) * 10;
    const s = snippets({
      base,
      name: entry.name,
      title,
      pairs: handle ? embedPairs(handle) : [],
      lang: page.lang,
      order: page.order,
      height,
      t,
    });
    blocks.code.iframe.textContent = s.iframe;
    blocks.code.component.textContent = s.component;
  };
  page.afterWrite.push(fill);
  button.addEventListener('click', () => {
    panel.hidden = !panel.hidden;
    button.setAttribute('aria-expanded', String(!panel.hidden));
    status.textContent = '';
    fill();
    // A widget not mounted yet mounts now, and its code follows it.
    mountSection(page.sections.get(entry.name)).then(fill);
  });
  return { button, panel };
}

// The place a widget keeps until it mounts: about its height, in a wide or
// a narrow window, so that the page does not jump when it comes.
function placeholderHeight(entry) {
  const [wide, narrow] = entry.height || [400, 800];
  return matchMedia('(max-width: 700px)').matches ? narrow : wide;
}

// A section of the page: its heading (an anchor: #between) and the box its
// widget mounts in, for now a placeholder.
function section(entry, t) {
  const body = h('div', { class: 'section-body', 'data-pending': '' });
  body.style.minHeight = `${placeholderHeight(entry)}px`;
  const el = h('section', { id: entry.name, class: 'page-section' });
  const embed = embedPanel(entry, body, t);
  el.append(h('div', { class: 'section-head' }, h('h2', { text: t(entry.title) }), embed.button));
  if (entry.blurb) el.append(h('p', { class: 'blurb', text: t(entry.blurb) }));
  el.append(embed.panel, body);
  return { entry, el, body, handle: null, mounting: null };
}

// The options a widget is mounted with on the page: the converter tells the
// widgets that follow it (show(analysis)) every new rotation.
function widgetOptions(entry, state) {
  const common = { lang: page.lang, order: page.order, state, onState: linkChanged, onOrder: (order) => changeSettings({ order }) };
  if (entry !== CONVERTER) return { ...common, prefix: `${entry.name}.`, follow: false, converter: page.converter, onChange: linkChanged };
  return {
    ...common,
    unknownText: '{key} (not a setting RotLab knows)',
    onChange: (a, typedEuler) => {
      for (const f of page.followers) f(a, typedEuler);
      linkChanged();
    },
  };
}

// The mount functions of the widget modules loaded so far (entry → function):
// a widget whose module is here mounts at once, in the same task (when the
// language changes, or the link is edited), with no moment without it.
const loadedMounts = new Map();
async function loadMount(entry) {
  if (!loadedMounts.has(entry)) loadedMounts.set(entry, await entry.load());
  return loadedMounts.get(entry);
}

// Loads the widget of a section and mounts it with `state` (once; later
// calls get the same promise). Every widget but the converter waits for the
// converter, whose rotation it may follow. Resolves to what was ignored.
function mountSection(rec, state = new URLSearchParams()) {
  if (rec.mounting) return rec.mounting;
  const mount = loadedMounts.get(rec.entry);
  if (mount && (rec.entry === CONVERTER || page.converter)) rec.mounting = Promise.resolve(mountLoaded(rec, mount, state));
  else rec.mounting = mountLater(rec, state, page.generation);
  return rec.mounting;
}

async function mountLater(rec, state, generation) {
  let mount;
  try {
    [mount] = await Promise.all([loadMount(rec.entry), rec.entry === CONVERTER ? null : page.converterMounted]);
  } catch (e) {
    if (generation === page.generation) failed(rec.body, e, page.t);
    return [];
  }
  // The page was rendered anew meanwhile: that render mounts its own.
  return generation === page.generation ? mountLoaded(rec, mount, state) : [];
}

// A widget that could not load or start says so in its place.
function failed(body, e, t) {
  delete body.dataset.pending;
  body.style.minHeight = '';
  body.replaceChildren(h('p', { class: 'fatal', role: 'alert', text: failureText(e, t) }));
}

function mountLoaded(rec, mount, state) {
  const { entry, body } = rec;
  delete body.dataset.pending;
  body.style.minHeight = '';
  try {
    rec.handle = mountWidget(entry, mount, body, page.rl, widgetOptions(entry, state));
  } catch (e) {
    failed(body, e, page.t);
    return [];
  }
  page.handles = [...page.sections.values()].filter((x) => x.handle).map((x) => x.handle);
  const w = rec.handle.mounted;
  window.rotlabWidgets[entry.name] = w;
  if (entry === CONVERTER) page.converter = w;
  else if (typeof w.show === 'function' && page.converter && page.converter.analysis) {
    page.followers.push((a, typedEuler) => w.show(a, typedEuler));
    w.show(page.converter.analysis, page.converter.typedEuler);
  }
  return rec.handle.ignored;
}

// Within a screen of the viewport: mounted now rather than when scrolled to.
function nearViewport(el) {
  const r = el.getBoundingClientRect();
  return r.bottom > -innerHeight && r.top < 2 * innerHeight;
}

// Mounts each widget whose section comes within a screen of the viewport.
function watchSections() {
  if (page.observer) page.observer.disconnect();
  page.observer = new IntersectionObserver(
    (seen) => {
      for (const e of seen) {
        if (!e.isIntersecting) continue;
        page.observer.unobserve(e.target);
        mountSection(page.sections.get(e.target.id));
      }
    },
    { rootMargin: '100% 0px' },
  );
  for (const rec of page.sections.values()) if (!rec.mounting) page.observer.observe(rec.el);
}

// Lays out every section and mounts, with their state (a Map name →
// URLSearchParams), the converter, the widgets the link has state for,
// those in `also` (names) and those near the viewport; the others mount
// when they come near it. Resolves to what the mounted ones ignored.
async function render(states, also = new Set()) {
  const t = translator(page.lang);
  page.t = t;
  for (const handle of page.handles) handle.destroy();
  page.generation += 1;
  page.handles = [];
  page.afterWrite = [];
  page.followers = [];
  page.converter = null;
  window.rotlabWidgets = {};
  page.sections = new Map(pageOrder(WIDGETS).map((entry) => [entry.name, section(entry, t)]));
  app.replaceChildren(...[...page.sections.values()].map((rec) => rec.el));
  const converter = page.sections.get(CONVERTER.name);
  page.converterMounted = mountSection(converter, states.get(CONVERTER.name));
  const now = [page.converterMounted];
  for (const rec of page.sections.values()) {
    const state = states.get(rec.entry.name);
    if (rec !== converter && ((state && [...state].length) || also.has(rec.entry.name) || nearViewport(rec.el)))
      now.push(mountSection(rec, state));
  }
  watchSections();
  return (await Promise.all(now)).flat();
}

// The current state of every mounted widget, to mount them again.
function currentStates() {
  const states = new Map(WIDGETS.map((w) => [w.name, new URLSearchParams()]));
  for (const handle of page.handles) states.set(handle.entry.name, new URLSearchParams(handle.state()));
  return states;
}

// A new language or quaternion order: every mounted widget is mounted again
// with what it shows now, so nothing typed is lost.
async function changeSettings({ lang = page.lang, order = page.order }) {
  if (lang === page.lang && order === page.order) return;
  const states = currentStates();
  const mounted = new Set(page.handles.map((x) => x.entry.name));
  const y = window.scrollY;
  page.lang = lang;
  page.order = order;
  const t = translator(lang);
  translateChrome(t);
  page.copy.textContent = t('Copy link');
  page.note.textContent = '';
  await render(states, mounted);
  writeLinkNow();
  window.scrollTo(0, y);
}

// Opens the page as the link says; what the link had that nothing uses is
// named under the header. An anchor (#between) mounts its widget and goes
// there.
async function load(hash) {
  const { host, per, unknown, anchor, badSection } = splitLink(hash);
  const browserLang = /^zh\b/i.test(navigator.language || '') ? 'zh' : 'en';
  const first = readHostSettings(
    (k) => host.get(k),
    (s) => s,
    { lang: browserLang },
  );
  const t = translator(first.lang);
  const settings = readHostSettings((k) => host.get(k), t, { lang: browserLang });
  page.lang = settings.lang;
  page.order = settings.order;
  translateChrome(t);
  page.copy.textContent = t('Copy link');
  const ignored = [...settings.ignored, ...unknown.map((k) => t('{key} (no widget of that name)', { key: short(k) }))];
  if (badSection !== null) ignored.push(t('section: "{value}" is not a section of the page', { value: short(badSection, 20) }));
  ignored.push(...(await render(per, new Set(anchor ? [anchor] : []))));
  page.note.textContent = ignored.length ? t('Ignored from the link: {list}.', { list: listText(ignored, t) }) : '';
  page.section = anchor;
  writeLinkNow();
  if (anchor) page.toc.goTo(anchor);
}

// For the browser tests and the console: the widgets' names, aliases, keys.
window.rotlabWidgetList = WIDGETS.map(({ name, aliases = [], keys = null }) => ({ name, aliases, keys }));
// The English strings shown without Chinese so far (the tests want none).
window.rotlabMissing = missing;

async function main() {
  setupTheme();
  setupBar();
  const onGo = (name) => {
    page.section = name;
    writeLinkNow();
  };
  page.toc = mountToc(document.getElementById('toc'), { entries: WIDGETS, onGo, hrefFor: currentLink });
  translateChrome(translator(page.lang));
  // The converter's module loads while the core does.
  [page.rl] = await Promise.all([loadRotLab(), loadMount(CONVERTER)]);
  document.getElementById('lang').addEventListener('change', (e) => changeSettings({ lang: e.target.value }));
  document.getElementById('order').addEventListener('change', (e) => changeSettings({ order: e.target.value }));
  // A link edited by hand in the address bar.
  window.addEventListener('hashchange', () => {
    if (location.hash !== page.written) load(location.hash);
  });
  // Ready: the widgets near the viewport and those the link has state for are mounted.
  await load(location.hash);
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  const t = translator(page.lang);
  app.replaceChildren(h('p', { class: 'fatal', text: t('RotLab could not start: {reason}', { reason: e.message }) }));
  document.body.dataset.ready = 'true';
});
