// The page's table of contents: the lecture's topics in the lecture's order,
// each linked to the sections (widgets) that show it. A side bar on wide
// screens that marks the section in view; below 1080 px a sticky bar with a
// Contents button that opens the same list as a menu (toc.css).
//
// The page's order is the lecture's too, with one exception: the topic of
// Euler angles comes first, because its sections are the page's centre (the
// converter, which takes a rotation in any form, and the 3D view and the
// gimbal, which draw the converter's rotation and have no input of their own
// on the page, so they belong beside it). The table keeps that topic in its
// place in the lecture.
//
// A section is reached by the page's link: #section=quatcalc&euler=… (the
// key SECTION_KEY, its value a widget's name), next to the state of every
// widget, so that a link to a section keeps what the page shows. Sections
// are found by their id (the widget's name) on the section element, never
// by their widget's content, which may mount later than the section exists.
import { h } from './dom.js';
import { registerZh, translator } from './i18n.js';

registerZh({
  Contents: '目录',
  'Table of contents': '目录',
  'Vectors and products': '向量及其乘积',
  'Rotation between two vectors': '两个向量之间的旋转',
  "Rodrigues' formula": '罗德里格斯公式',
  'Rotation matrices and the axis from R − Rᵀ': '旋转矩阵与由 R − Rᵀ 求转轴',
  'Coordinate transforms': '坐标变换',
  'Euler angles and gimbal lock': '欧拉角与万向节死锁',
  'Rotation vectors and their interpolation': '旋转向量及其插值',
  Quaternions: '四元数',
  'Interpolation of rotations': '旋转的插值',
  // A word joiner on each side of the dash: no line break after it (toc.css keeps 摆动 and 扭转 whole).
  'Exp and log, angular velocity, swing–twist': '指数与对数、角速度、摆动\u2060–\u2060扭转',
  BVH: 'BVH',
  'Copy as code': '复制为代码',
  Converter: '旋转表示转换',
  '3D view': '三维视图',
  Gimbal: '万向节',
  'Exp and log': '指数与对数',
  'Angular velocity': '角速度',
  'Swing–twist': '摆动–扭转',
});

export const SECTION_KEY = 'section';

// The lecture's topics in its order, each with the widgets that show it, in
// the order of the page.
export const TOPICS = [
  { title: 'Vectors and products', widgets: ['vectors'] },
  { title: 'Rotation between two vectors', widgets: ['between'] },
  { title: "Rodrigues' formula", widgets: ['rodrigues'] },
  { title: 'Rotation matrices and the axis from R − Rᵀ', widgets: ['matrixcheck'] },
  { title: 'Coordinate transforms', widgets: ['transform'] },
  { title: 'Euler angles and gimbal lock', widgets: ['converter', 'view3d', 'gimbal'], first: true },
  { title: 'Rotation vectors and their interpolation', widgets: ['rotvecinterp'] },
  { title: 'Quaternions', widgets: ['quatcalc'] },
  { title: 'Interpolation of rotations', widgets: ['interpolation'] },
  { title: 'Exp and log, angular velocity, swing–twist', widgets: ['explog', 'angvel', 'swingtwist'] },
  { title: 'BVH', widgets: ['bvh'] },
  { title: 'Copy as code', widgets: ['code'] },
];
// The table's words for the sections of a topic that has several (its own:
// a widget's module, and its Chinese, may load later than the table).
export const LABELS = {
  converter: 'Converter',
  view3d: '3D view',
  gimbal: 'Gimbal',
  explog: 'Exp and log',
  angvel: 'Angular velocity',
  swingtwist: 'Swing–twist',
};

// The registry's entries in the page's order: the first topic's, then the
// others' in the lecture's order. An entry no topic names comes last, so a
// new widget shows before it has its place in the lecture.
export function pageOrder(entries) {
  const topics = [...TOPICS.filter((x) => x.first), ...TOPICS.filter((x) => !x.first)];
  const names = topics.flatMap((x) => x.widgets);
  const rank = (e) => (names.includes(e.name) ? names.indexOf(e.name) : names.length);
  return [...entries].sort((a, b) => rank(a) - rank(b));
}

// Section elements by name, in the page's order (those that exist).
const sectionsOf = (names) => names.map((n) => document.getElementById(n)).filter(Boolean);

// The list: one item per topic, its link to the topic's first section and,
// for a topic of several sections, a link to each. links[]: {a, name, key,
// topic, own}: `own` is the link that stands for its section (the topic's
// link when the topic has one section, else the section's own).
function buildList(entries) {
  const names = new Set(entries.map((e) => e.name));
  const links = [];
  const link = (name, key, topic, own, cls) => {
    const a = h('a', { href: `#${SECTION_KEY}=${name}`, class: cls, 'data-section': name });
    links.push({ a, name, key, topic, own });
    return a;
  };
  const items = TOPICS.map((topic) => {
    const present = topic.widgets.filter((n) => names.has(n));
    if (!present.length) return null;
    const single = present.length === 1;
    const li = h('li', { class: 'toc-topic' }, link(present[0], topic.title, topic, single, 'toc-topic-link'));
    if (!single) {
      const sub = present.map((n) => h('li', {}, link(n, LABELS[n], topic, true, 'toc-widget-link')));
      li.append(h('ol', { class: 'toc-widgets' }, sub));
    }
    return li;
  });
  return { list: h('ol', { class: 'toc-topics' }, items), links };
}

// The section in view: the last one whose top is above a line a third of
// the way down the viewport (below the sticky bar); at the bottom of the
// page, the last one that shows.
function sectionInView(sections, barHeight) {
  const line = barHeight + (innerHeight - barHeight) / 3;
  const atBottom = scrollY + innerHeight >= document.documentElement.scrollHeight - 2;
  let current = sections[0] || null;
  for (const s of sections) {
    const top = s.getBoundingClientRect().top;
    if (top <= line || (atBottom && top < innerHeight)) current = s;
  }
  return current;
}

// Keeps `el` at the top for a while after a jump: sections above it that
// mount their widget (or grow) move it down, scroll anchoring or not. Stops
// at the first thing the user does to scroll, and after `ms`.
function holdAtTop(el, ms = 15000) {
  const area = document.querySelector('main') || document.body;
  let last = el.getBoundingClientRect().top;
  const observer = new ResizeObserver(() => {
    const top = el.getBoundingClientRect().top;
    if (Math.abs(top - last) > 1) el.scrollIntoView({ block: 'start' });
    last = el.getBoundingClientRect().top;
  });
  const stop = () => {
    observer.disconnect();
    clearTimeout(timer);
    for (const type of USER_SCROLLS) removeEventListener(type, stop, true);
  };
  const timer = setTimeout(stop, ms);
  for (const type of USER_SCROLLS) addEventListener(type, stop, { capture: true, passive: true });
  observer.observe(area);
  return stop;
}
const USER_SCROLLS = ['wheel', 'touchstart', 'keydown', 'pointerdown'];

// Scrolls to the section `name` (no smooth scrolling: passing every section
// on the way would mount them all) and, with focus, puts the keyboard
// there: on its heading. False when there is no such section (yet).
function jumpTo(name, { focus = false } = {}) {
  const el = document.getElementById(name);
  if (!el) return false;
  el.scrollIntoView({ block: 'start', behavior: 'instant' });
  if (focus) {
    const target = el.querySelector('h2') || el;
    if (!target.hasAttribute('tabindex')) target.setAttribute('tabindex', '-1');
    target.focus({ preventScroll: true });
  }
  return true;
}

// mountToc(nav, {entries, onGo, hrefFor}) fills the page's <nav>:
//   entries: the registry (lib/widgets.js): the widgets the page has;
//   onGo(name): a link of the table was followed (the page writes its link);
//   hrefFor(name): the page's link to that section as it is now (the links'
//     href, for opening in a new tab or copying).
// Returns {translate(t), goTo(name)}: goTo scrolls to a section (a link that
// names one) and says whether it exists.
export function mountToc(nav, { entries, onGo, hrefFor }) {
  const { list, links } = buildList(entries);
  const toggle = h('button', { type: 'button', class: 'toc-toggle', 'aria-expanded': 'false', 'aria-controls': 'toc-panel' });
  const current = h('span', { class: 'toc-current' });
  const title = h('h2', { class: 'toc-title', id: 'toc-title' });
  const panel = h('div', { class: 'toc-panel', id: 'toc-panel' }, title, list);
  const bar = h('div', { class: 'toc-bar' }, toggle, current);
  nav.replaceChildren(bar, panel);
  const state = { t: translator('en'), here: null, hold: null };
  const names = pageOrder(entries).map((e) => e.name);

  const isMenu = () => getComputedStyle(bar).display !== 'none';
  const setOpen = (open, { focusTo = null } = {}) => {
    if (open) nav.dataset.open = '';
    else delete nav.dataset.open;
    toggle.setAttribute('aria-expanded', String(open));
    if (focusTo) focusTo.focus();
  };
  const goTo = (name, opts) => {
    if (state.hold) state.hold();
    const ok = jumpTo(name, opts);
    if (ok) state.hold = holdAtTop(document.getElementById(name));
    mark();
    return ok;
  };

  // Marks the section in view: aria-current on the link that stands for
  // it, and its topic's link when the topic has several sections.
  function mark() {
    const el = sectionInView(sectionsOf(names), isMenu() ? bar.getBoundingClientRect().height : 0);
    const name = el ? el.id : null;
    if (name === state.here) return;
    state.here = name;
    let topic = null;
    for (const x of links) {
      const here = x.own && x.name === name;
      if (here) topic = x.topic;
      if (here) x.a.setAttribute('aria-current', 'location');
      else x.a.removeAttribute('aria-current');
    }
    for (const x of links) x.a.classList.toggle('toc-in-topic', !x.own && x.topic === topic);
    current.textContent = topic ? state.t(topic.title) : '';
    const marked = links.find((x) => x.a.hasAttribute('aria-current'));
    keepInSight(panel, marked);
  }
  wire({ nav, toggle, links, isMenu, setOpen, goTo, onGo, hrefFor, mark });

  return {
    goTo,
    translate(t) {
      state.t = t;
      nav.setAttribute('aria-label', t('Table of contents'));
      toggle.replaceChildren(h('span', { 'aria-hidden': 'true', text: '☰ ' }), t('Contents'));
      title.textContent = t('Contents');
      for (const { a, key } of links) a.textContent = t(key);
      state.here = undefined;
      mark();
    },
  };
}

// Scrolls the side bar (not the page) so that the marked link shows.
function keepInSight(panel, entry) {
  if (!entry || panel.scrollHeight <= panel.clientHeight) return;
  const p = panel.getBoundingClientRect();
  const r = entry.a.getBoundingClientRect();
  if (r.top < p.top) panel.scrollTop -= p.top - r.top + 8;
  else if (r.bottom > p.bottom) panel.scrollTop += r.bottom - p.bottom + 8;
}

// The events: a link followed (a plain click or Enter; a click with a
// modifier opens the href elsewhere), the menu's button, Escape, focus or a
// pointer leaving the menu, and scrolling, which moves the mark.
function wire({ nav, toggle, links, isMenu, setOpen, goTo, onGo, hrefFor, mark }) {
  const open = () => nav.hasAttribute('data-open');
  for (const { a, name } of links) {
    a.addEventListener('click', (e) => {
      if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey) return;
      e.preventDefault();
      if (open()) setOpen(false);
      if (goTo(name, { focus: true })) onGo(name);
    });
  }
  toggle.addEventListener('click', () => {
    if (open()) return setOpen(false);
    setOpen(true);
    const here = links.find((x) => x.a.hasAttribute('aria-current')) || links[0];
    here.a.focus();
  });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && open()) setOpen(false, { focusTo: nav.contains(document.activeElement) ? toggle : null });
  });
  nav.addEventListener('focusout', (e) => {
    if (open() && !nav.contains(e.relatedTarget)) setOpen(false);
  });
  document.addEventListener('pointerdown', (e) => {
    if (open() && !nav.contains(e.target)) setOpen(false);
  });
  // The hrefs carry the page's whole link: written when a pointer or the
  // keyboard comes to the table, not on every change of the page.
  const fillHrefs = () => {
    for (const { a, name } of links) a.setAttribute('href', hrefFor(name));
  };
  nav.addEventListener('pointerenter', fillHrefs);
  nav.addEventListener('focusin', fillHrefs);
  let frame = 0;
  const onScroll = () => {
    if (frame) return;
    frame = requestAnimationFrame(() => {
      frame = 0;
      mark();
    });
  };
  addEventListener('scroll', onScroll, { passive: true });
  // Sections that appear, mount their widget or change size move the mark too.
  new ResizeObserver(onScroll).observe(document.querySelector('main') || document.body);
  addEventListener('resize', () => {
    if (open() && !isMenu()) setOpen(false);
    onScroll();
  });
}
