// What the three hosts of a widget share: the page (main.js), the embed page
// (embed.js) and <rotlab-widget> (component.js). Finding a widget by name,
// the host's own settings (lang, order), mounting a widget with its state
// and naming what was ignored, writing state as a readable link, and the
// snippets that embed a widget elsewhere. Widgets follow the contract at the
// top of lib/widgets.js; one without getState() yet is simply left out of
// links.
import { errorText, h } from './dom.js';
import { normalizeLang, registerZh, translator } from './i18n.js';
import { ignoredText, readLink, writeLink } from './permalink.js';
import { WIDGETS } from './widgets.js';

// The page's one rotation: the converter's keys, which the widgets that
// follow it (show(analysis)) take too.
export const ROTATION_KEYS = ['euler', 'quat', 'matrix', 'rotvec', 'axis', 'angle', 'deg', 'rad'];
// The host's own settings, never passed to a widget as state.
export const HOST_KEYS = ['lang', 'order'];
export const ORDERS = ['wxyz', 'xyzw'];

registerZh({
  'Ignored from the link: {list}.': '链接中已忽略：{list}。',
  'Ignored attributes: {list}.': '已忽略的属性：{list}。',
  '{key} (not a setting of this widget)': '{key}（不是这个组件的设置）',
  '{key} (no widget of that name)': '{key}（没有这个名字的组件）',
  'lang: "{value}" is not a language of RotLab (en, zh)': 'lang：“{value}” 不是 RotLab 支持的语言（en、zh）',
  'order: "{value}" is not a quaternion order (wxyz, xyzw)': 'order：“{value}” 不是四元数分量顺序（wxyz、xyzw）',
  'and {n} more': '以及另外 {n} 项',
  '; ': '；',
  'There is no widget named "{name}". Use one of: {names}.': '没有名为 “{name}” 的组件。可用的名字：{names}。',
  'This widget could not start: {reason}': '这个组件无法启动：{reason}',
  'RotLab could not start: {reason}': 'RotLab 无法启动：{reason}',
  'once per page: the iframes take the height of their widget': '每个网页引入一次即可：iframe 会取得组件的高度',
  iframe: 'iframe',
  'Web component': 'Web 组件',
  Copy: '复制',
  'Copy the iframe code: {title}': '复制 iframe 代码：{title}',
  'Copy the web component code: {title}': '复制 Web 组件代码：{title}',
  'Copied.': '已复制。',
  'Select the code and copy it.': '请选中代码后复制。',
});

// Text from a link or an attribute, cut to a length a message can show.
export function short(text, n = 40) {
  const chars = Array.from(String(text));
  return chars.length > n ? `${chars.slice(0, n).join('')}…` : chars.join('');
}

// "a; b; c and 7 more": a list of ignored things that stays readable when a
// link carries hundreds of keys.
export function listText(items, t, max = 8) {
  const shown = items.slice(0, max).map((s) => short(s, 160));
  if (items.length > max) shown.push(t('and {n} more', { n: items.length - max }));
  return shown.join(t('; '));
}

export function findWidget(name) {
  const n = String(name ?? '');
  return WIDGETS.find((w) => w.name === n || (w.aliases || []).includes(n)) || null;
}

export function widgetNames() {
  return WIDGETS.map((w) => w.name).join(', ');
}

// lang and order from a fragment's or an element's settings; a missing one
// takes the fallback, a bad one is named. `get(key)` → text or null.
export function readHostSettings(get, t, { lang: langFallback = 'en', order: orderFallback = 'wxyz' } = {}) {
  const ignored = [];
  let lang = normalizeLang(langFallback);
  let order = ORDERS.includes(orderFallback) ? orderFallback : 'wxyz';
  const l = get('lang');
  if (l !== null && l !== undefined) {
    if (/^(en|zh)([-_][a-z0-9-]*)?$/i.test(l)) lang = normalizeLang(l);
    else ignored.push(t('lang: "{value}" is not a language of RotLab (en, zh)', { value: short(l, 20) }));
  }
  const o = get('order');
  if (o !== null && o !== undefined) {
    if (ORDERS.includes(o)) order = o;
    else ignored.push(t('order: "{value}" is not a quaternion order (wxyz, xyzw)', { value: short(o, 20) }));
  }
  return { lang, order, ignored };
}

// [[key, value], ...] of a "k=v&k2" text, as URLSearchParams reads it.
export const pairsOf = (text) => [...new URLSearchParams(String(text || '').replace(/^#/, ''))];

// A readable link text: ZYX:72,45,60 stays as it is, a key without a value
// is written bare (&deg), and only what would change the meaning (& = # %
// + spaces, non-ASCII) is percent-encoded.
const KEEP = /%(3A|2C|3B|2F|40|5B|5D|24)/gi;
const encode = (s) => encodeURIComponent(s).replace(KEEP, (m) => decodeURIComponent(m));
export function writePairs(pairs) {
  return pairs.map(([k, v]) => (v === '' || v === undefined || v === null ? encode(k) : `${encode(k)}=${encode(v)}`)).join('&');
}

// The rotation keys of `params` read as the converter reads them, the
// rotation analysed, and the pairs that write it back (lib/permalink.js).
function readRotationKeys(params, rl, order) {
  const text = new URLSearchParams(params);
  if (order === 'xyzw') text.set('order', 'xyzw');
  const link = readLink(text.toString(), rl);
  if (!link.input) return { ignored: link.ignored, analysis: null, pairs: [] };
  const analysis = rl.analyze(link.input, { seq: link.seq || 'XYZ' });
  // Euler angles stay as given, as in the converter (typedEuler).
  const typedEuler = link.input.euler || null;
  const angles = typedEuler ? typedEuler.angles : analysis.euler.angles;
  const written = writeLink({ seq: analysis.euler.seq, angles, matrix: link.input.matrix || null, degrees: link.degrees });
  // Degrees are the default: left out, as the converter leaves them out.
  return { ignored: link.ignored, analysis, typedEuler, pairs: pairsOf(written).filter(([k]) => k !== 'deg') };
}

// Mounts `entry` on `root` by `mount`, its module's mount function (what
// `await entry.load()` gives), with its state (URLSearchParams of its own,
// unprefixed keys). Returns {entry, mounted, ignored, state(), destroy()}:
// `ignored` lists, translated, every key that was not used (named with
// `prefix`, 'between.' on the page); state() is what a link or an attribute
// list needs to reopen what the user sees. unknownText: the message for a
// key the widget does not have. A widget without getState() has
// no state of its own in links yet.
export function mountWidget(entry, mount, root, rl, opts = {}) {
  const {
    lang = 'en',
    order = 'wxyz',
    state = new URLSearchParams(),
    prefix = '',
    follow = true,
    unknownText = '{key} (not a setting of this widget)',
    ...rest
  } = opts;
  const t = translator(lang);
  const keys = new Set(entry.keys || (entry.name === 'converter' ? ROTATION_KEYS : []));
  const own = new URLSearchParams();
  const rotation = new URLSearchParams();
  const unknown = [];
  for (const [k, v] of state) {
    if (HOST_KEYS.includes(k)) continue;
    if (keys.has(k)) own.append(k, v);
    else if (ROTATION_KEYS.includes(k) && follow) rotation.append(k, v);
    else unknown.push(k);
  }
  const mounted = mount(root, rl, { ...rest, lang, order, state: own }) || {};
  const ignored = (mounted.ignored || []).map((s) => `${prefix}${s}`);
  // A widget that follows the page's rotation takes the converter's keys
  // when it is alone (embed.html, <rotlab-widget>); on the page the
  // converter has them.
  let rotationPairs = [];
  if ([...rotation].length) {
    if (typeof mounted.show === 'function') {
      const r = readRotationKeys(rotation, rl, order);
      for (const x of r.ignored) ignored.push(prefix + ignoredText(x, t));
      if (r.analysis) {
        mounted.show(r.analysis, r.typedEuler);
        rotationPairs = r.pairs;
      }
    } else {
      unknown.push(...rotation.keys());
    }
  }
  for (const k of new Set(unknown)) ignored.push(t(unknownText, { key: short(prefix + k) }));
  return {
    entry,
    mounted,
    ignored,
    state() {
      const mine = typeof mounted.getState === 'function' ? mounted.getState().filter(([k]) => !HOST_KEYS.includes(k)) : [];
      if (rotationPairs.length && !mine.some(([k]) => ROTATION_KEYS.includes(k))) return [...rotationPairs, ...mine];
      return mine;
    },
    destroy() {
      if (typeof mounted.destroy === 'function') mounted.destroy();
      else if (mounted.el) mounted.el.remove();
    },
  };
}

// Why a widget failed, for the message in its place.
export const failureText = (e, t) => t('This widget could not start: {reason}', { reason: short(errorText(e, t), 300) });

const attr = (s) => String(s).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
// An element attribute must be a name HTML keeps as it is (it lowercases).
const ATTR_NAME = /^[a-z][a-z0-9-]*$/;

// The two ways to put a widget into another page, as text to copy.
//   base: the site's address (ends with /); name: the widget's name;
//   pairs: its state; lang, order: the host's settings; height: px;
//   t: the language of the comment in the code (the page's).
export function snippets({ base, name, title, pairs, lang = 'en', order = 'wxyz', height = 480, t = translator(lang) }) {
  const host = [];
  if (lang !== 'en') host.push(['lang', lang]);
  if (order !== 'wxyz') host.push(['order', order]);
  const src = `${base}embed.html#${writePairs([['widget', name], ...host, ...pairs])}`;
  const iframe =
    `<iframe src="${attr(src)}" title="${attr(`RotLab: ${title}`)}" width="100%" height="${Math.round(height)}" loading="lazy"></iframe>\n` +
    `<!-- ${t('once per page: the iframes take the height of their widget')} -->\n` +
    `<script src="${attr(`${base}embed-resize.js`)}"></script>`;
  const attrs = [['name', name], ...host, ...pairs.filter(([k]) => ATTR_NAME.test(k.toLowerCase()))]
    .map(([k, v]) => (v === '' ? ` ${k.toLowerCase()}` : ` ${k.toLowerCase()}="${attr(v)}"`))
    .join('');
  const component = `<script type="module" src="${attr(`${base}rotlab.js`)}"></script>\n<rotlab-widget${attrs}></rotlab-widget>`;
  return { iframe, component, src };
}

// Copies `text`, or selects the code so that the user can.
async function copyText(text, code, status, t) {
  try {
    await navigator.clipboard.writeText(text);
    status.textContent = t('Copied.');
  } catch {
    const range = document.createRange();
    range.selectNodeContents(code);
    getSelection().removeAllRanges();
    getSelection().addRange(range);
    status.textContent = t('Select the code and copy it.');
  }
}

// The two code blocks of a widget's embed snippets (the page's Embed panel,
// embedding.html): iframe and <rotlab-widget>, each with its Copy button,
// which reports in `status`. code.iframe and code.component take the texts.
export function snippetBlocks(t, title, status) {
  const code = { iframe: h('code'), component: h('code') };
  const block = (kind, heading, copyLabel) => {
    const copy = h('button', { type: 'button', class: 'copy-code', text: t('Copy'), 'aria-label': copyLabel });
    copy.addEventListener('click', () => copyText(code[kind].textContent, code[kind], status, t));
    return h(
      'div',
      { class: 'snippet-block' },
      h('div', { class: 'snippet-head' }, h('h3', { text: heading }), copy),
      h('pre', { class: 'snippet' }, code[kind]),
    );
  };
  return {
    code,
    iframe: block('iframe', t('iframe'), t('Copy the iframe code: {title}', { title })),
    component: block('component', t('Web component'), t('Copy the web component code: {title}', { title })),
  };
}
