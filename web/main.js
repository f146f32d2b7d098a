// The playground page: loads the core and mounts every widget. Each widget is
// its own module, mountable on any element; this file only wires them: the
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
  text('footer-text', "All numbers come from RotLab's C++ core (GLM, double precision) compiled to WebAssembly. Angles in the API are radians.");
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
    }
    else if (v === '' && k !== CONVERTER.name && findWidget(k)) anchor = findWidget(k).name; // #gimbal: go to that section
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
  const button = h('button', { type: 'button', class: 'embed-toggle', 'aria-expanded': 'false', 'aria-controls': id, 'aria-label': t('Embed: {title}', { title }), text: t('Embed') });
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
      t('The iframe tells the page its height; embed-resize.js, included once, applies it. The attributes of <rotlab-widget> are the same keys as the link: see'),
      ' ',
      h('a', { href: 'embedding.html', text: t('every widget with its embed code') }),
    ),
    status,
  );
  const fill = () => {
    if (panel.hidden) return;
    const handle = page.handles.find((x) => x.entry === entry);
    if (!handle) return;
    const base = new URL('./', location.href).href;
    const height = Math.ceil((body.getBoundingClientRect().height + 40) / 10) * 10;
    const s = snippets({ base, name: entry.name, title, pairs: embedPairs(handle), lang: page.lang, order: page.order, height, t });
    blocks.code.iframe.textContent = s.iframe;
    blocks.code.component.textContent = s.component;
  };
  page.afterWrite.push(fill);
  button.addEventListener('click', () => {
    panel.hidden = !panel.hidden;
    button.setAttribute('aria-expanded', String(!panel.hidden));
    status.textContent = '';
    fill();
  });
  return { button, panel };
}

function section(entry, t) {
  const body = h('div', { class: 'section-body' });
  const el = h('section', { id: entry.name, class: 'page-section' });
  const embed = embedPanel(entry, body, t);
  el.append(h('div', { class: 'section-head' }, h('h2', { text: t(entry.title) }), embed.button));
  if (entry.blurb) el.append(h('p', { class: 'blurb', text: t(entry.blurb) }));
  el.append(embed.panel, body);
  return { el, body };
}

// Mounts every widget with its state (a Map name → URLSearchParams); the
// others follow the converter's rotation. Returns what was ignored.
function render(states) {
  const t = translator(page.lang);
  page.t = t;
  for (const handle of page.handles) handle.destroy();
  page.handles = [];
  page.afterWrite = [];
  app.replaceChildren();
  const ignored = [];
  const followers = [];
  window.rotlabWidgets = {};
  const common = { lang: page.lang, order: page.order, onState: linkChanged, onOrder: (order) => changeSettings({ order }) };

  let converter = null;
  for (const entry of pageOrder(WIDGETS)) {
    const s = section(entry, t);
    app.append(s.el);
    const isConverter = entry === CONVERTER;
    const opts = isConverter
      ? {
          ...common,
          state: states.get(entry.name),
          unknownText: '{key} (not a setting RotLab knows)',
          onChange: (a, typedEuler) => {
            for (const f of followers) f(a, typedEuler);
            linkChanged();
          },
        }
      : { ...common, state: states.get(entry.name), prefix: `${entry.name}.`, follow: false, converter, onChange: linkChanged };
    let handle;
    try {
      handle = mountWidget(entry, s.body, page.rl, opts);
    } catch (e) {
      s.body.replaceChildren(h('p', { class: 'fatal', role: 'alert', text: failureText(e, t) }));
      continue;
    }
    page.handles.push(handle);
    ignored.push(...handle.ignored);
    window.rotlabWidgets[entry.name] = handle.mounted;
    if (isConverter) converter = handle.mounted;
    else if (typeof handle.mounted.show === 'function' && converter && converter.analysis) {
      const w = handle.mounted;
      followers.push((a, typedEuler) => w.show(a, typedEuler));
      w.show(converter.analysis, converter.typedEuler);
    }
  }
  return ignored;
}

// The current state of every widget, to mount them again.
function currentStates() {
  const states = new Map(WIDGETS.map((w) => [w.name, new URLSearchParams()]));
  for (const handle of page.handles) states.set(handle.entry.name, new URLSearchParams(handle.state()));
  return states;
}

// A new language or quaternion order: every widget is mounted again with
// what it shows now, so nothing typed is lost.
function changeSettings({ lang = page.lang, order = page.order }) {
  if (lang === page.lang && order === page.order) return;
  const states = currentStates();
  const y = window.scrollY;
  page.lang = lang;
  page.order = order;
  const t = translator(lang);
  translateChrome(t);
  page.copy.textContent = t('Copy link');
  page.note.textContent = '';
  render(states);
  writeLinkNow();
  window.scrollTo(0, y);
}

// Opens the page as the link says; what the link had that nothing uses is
// named under the header.
function load(hash) {
  const { host, per, unknown, anchor, badSection } = splitLink(hash);
  const browserLang = /^zh\b/i.test(navigator.language || '') ? 'zh' : 'en';
  const first = readHostSettings((k) => host.get(k), (s) => s, { lang: browserLang });
  const t = translator(first.lang);
  const settings = readHostSettings((k) => host.get(k), t, { lang: browserLang });
  page.lang = settings.lang;
  page.order = settings.order;
  translateChrome(t);
  page.copy.textContent = t('Copy link');
  const ignored = [...settings.ignored, ...unknown.map((k) => t('{key} (no widget of that name)', { key: short(k) }))];
  if (badSection !== null) ignored.push(t('section: "{value}" is not a section of the page', { value: short(badSection, 20) }));
  ignored.push(...render(per));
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
  page.rl = await loadRotLab();
  document.getElementById('lang').addEventListener('change', (e) => changeSettings({ lang: e.target.value }));
  document.getElementById('order').addEventListener('change', (e) => changeSettings({ order: e.target.value }));
  // A link edited by hand in the address bar.
  window.addEventListener('hashchange', () => {
    if (location.hash !== page.written) load(location.hash);
  });
  load(location.hash);
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  const t = translator(page.lang);
  app.replaceChildren(h('p', { class: 'fatal', text: t('RotLab could not start: {reason}', { reason: e.message }) }));
  document.body.dataset.ready = 'true';
});
